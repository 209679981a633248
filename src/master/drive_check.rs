//! What a change of robofmu's drive gains (`--set`, `--params`) must not do silently:
//! leave the integral's start value xi0 of the old gains, which then kicks the arm
//! (the old Ki xi0 held it against gravity), or put the separate PiDrive + Manipulator
//! pair past its co-simulation step limit.

use super::Scheme;
use super::component::{Component, ValueType};
use super::parameters::Assignment;
use crate::bounded_file::read_text;
use crate::contract::{CheckedResources, Start, URDF_FILE, UnitKind, pi_totals};
use crate::defaults::StepLimits;
use crate::model::Robot;
use crate::model::input_limits::{MAX_INPUT_FILE_BYTES, MAX_URDF_BYTES};
use crate::workspace::Workspace;

/// The last value `assignments` give `name` of component c.
fn value(components: &[Component], assignments: &[Assignment], c: usize, name: &str) -> Option<f64> {
    let k = components[c].model.index(name)?;
    assignments
        .iter()
        .rev()
        .find(|a| a.component == c && a.variable == k)
        .and_then(|a| match a.value {
            Start::Real(x) => Some(x),
            Start::Integer(k) => Some(k as f64),
            Start::Boolean(_) => None,
        })
}

fn is_unit(component: &Component, kinds: &[UnitKind]) -> bool {
    component
        .model
        .settings
        .as_ref()
        .is_some_and(|s| kinds.contains(&s.unit))
}

/// For every joint of a robofmu drive whose gains the overrides (`assignments[first..]`)
/// change but whose xi0 they do not set: xi0 such that Ki xi0, the torque the integral
/// starts with (g(q0) in an export), is what the system's own files gave.
pub fn integral_starts(
    components: &[Component],
    assignments: &[Assignment],
    first: usize,
) -> Vec<Assignment> {
    let mut out = Vec::new();
    for (c, component) in components.iter().enumerate() {
        if !is_unit(component, &[UnitKind::PiDrive, UnitKind::DrivenManipulator]) {
            continue;
        }
        for i in 1.. {
            let name = |base: &str| format!("{base}[{i}]");
            let Some(xi0) = component.model.index(&name("xi0")) else {
                break;
            };
            let set_by_overrides = |base: &str| {
                let k = component.model.index(&name(base));
                assignments[first..]
                    .iter()
                    .any(|a| a.component == c && Some(a.variable) == k)
            };
            if set_by_overrides("xi0") || !["kp", "ki", "gamma"].iter().any(|b| set_by_overrides(b)) {
                continue;
            }
            let gains = |list: &[Assignment]| {
                let get = |base: &str| value(components, list, c, &name(base));
                Some((get("kp")?, get("ki")?, get("gamma")?))
            };
            let (Some(old), Some(new), Some(start)) = (
                gains(&assignments[..first]),
                gains(assignments),
                value(components, &assignments[..first], c, &name("xi0")),
            ) else {
                continue;
            };
            let ki_old = pi_totals(old.0, old.1, old.2).1;
            let ki_new = pi_totals(new.0, new.1, new.2).1;
            if ki_new > 0.0 && ki_new.is_finite() {
                out.push(Assignment {
                    component: c,
                    variable: xi0,
                    value: Start::Real(start * ki_old / ki_new),
                    source: format!(
                        "the start of '{}.{}' for its new gains (Ki xi0 kept)",
                        component.name,
                        name("xi0")
                    ),
                });
            }
        }
    }
    out
}

/// Reads the n Reals `base[1..n]` of component c.
fn reals(component: &mut Component, base: &str, n: usize) -> Result<Vec<f64>, String> {
    let vrs: Vec<u32> = (1..=n)
        .map(|i| {
            let k = component
                .model
                .index(&format!("{base}[{i}]"))
                .ok_or_else(|| format!("component '{}' has no {base}[{i}]", component.name))?;
            let variable = &component.model.variables[k];
            (variable.value_type == ValueType::Real)
                .then_some(variable.vr)
                .ok_or_else(|| format!("'{}.{base}[{i}]' is not a Real", component.name))
        })
        .collect::<Result<_, _>>()?;
    let mut values = vec![0.0; n];
    component
        .get_real(&vrs, &mut values)
        .map_err(|e| format!("component '{}': {} failed", component.name, e.call))?;
    Ok(values)
}

/// What the step-limit check keeps between the runs of one system: the plant's robot,
/// read once from its resources, and the last values checked with their verdict (a study
/// that varies no gain computes the limit once).
#[derive(Default)]
pub struct StepLimitMemo {
    robot: Option<Robot>,
    last: Option<(Vec<f64>, Option<String>)>,
}

/// The robot of the plant's resources, with its drive trains.
fn plant_robot(plant: &Component) -> Result<Robot, String> {
    let resources = plant.directory.join("resources");
    let read = |file: &str, limit| {
        read_text(&resources.join(file), limit)
            .map_err(|e| format!("component '{}': cannot read resources/{file}: {e}", plant.name))
    };
    let checked = CheckedResources::read(
        &read(crate::contract::SETTINGS_FILE, MAX_INPUT_FILE_BYTES)?,
        &read(URDF_FILE, MAX_URDF_BYTES)?,
    )?;
    let mut robot = checked.robot;
    robot
        .set_drives(&checked.settings.drives)
        .map_err(|e| e.to_string())?;
    Ok(robot)
}

/// After initialization: whether a system's robofmu PiDrive and Manipulator, with the
/// values they now hold, are inside the step limit of `scheme` at `step` at q0; if not,
/// the message that says so and names the joint whose own loop is fastest.
pub fn step_limit_violation(
    components: &mut [Component],
    step: f64,
    scheme: Scheme,
    memo: &mut StepLimitMemo,
) -> Result<Option<String>, String> {
    let find = |kind| components.iter().position(|c| is_unit(c, &[kind]));
    let (Some(drive), Some(plant)) = (find(UnitKind::PiDrive), find(UnitKind::Manipulator)) else {
        return Ok(None);
    };
    if memo.robot.is_none() {
        memo.robot = Some(plant_robot(&components[plant])?);
    }
    let mut robot = memo.robot.clone().expect("read above");
    let n = robot.dof();
    let q = reals(&mut components[plant], "q", n)?;
    let armature = reals(&mut components[plant], "armature", n)?;
    let viscous = reals(&mut components[plant], "viscous", n)?;
    let kp = reals(&mut components[drive], "kp", n)?;
    let ki = reals(&mut components[drive], "ki", n)?;
    let gamma = reals(&mut components[drive], "gamma", n)?;
    let checked: Vec<f64> = [&q, &armature, &viscous, &kp, &ki, &gamma]
        .into_iter()
        .flatten()
        .copied()
        .chain([step, scheme as u8 as f64])
        .collect();
    if let Some((values, verdict)) = &memo.last
        && values
            .iter()
            .map(|v| v.to_bits())
            .eq(checked.iter().map(|v| v.to_bits()))
    {
        return Ok(verdict.clone());
    }
    let verdict = violation(
        &mut robot,
        step,
        scheme,
        [&q, &armature, &viscous, &kp, &ki, &gamma],
    );
    memo.last = Some((checked, verdict.clone()));
    Ok(verdict)
}

/// The step-limit check of `robot` with the plant's and drive's values.
fn violation(robot: &mut Robot, step: f64, scheme: Scheme, values: [&Vec<f64>; 6]) -> Option<String> {
    let [q, armature, viscous, kp, ki, gamma] = values;
    let n = robot.dof();
    for (i, joint) in robot.joints.iter_mut().enumerate() {
        joint.drive.armature = armature[i];
        joint.drive.viscous = viscous[i];
    }
    let kp_total: Vec<f64> = (0..n).map(|i| pi_totals(kp[i], ki[i], gamma[i]).0).collect();
    let mut ws = Workspace::new(robot);
    let limits = match StepLimits::of(robot, &mut ws, std::slice::from_ref(q), &kp_total) {
        Ok(limits) => limits,
        Err(e) => {
            return Some(format!(
                "the step limit of the drive gains cannot be computed: {e}"
            ));
        }
    };
    let limit = match scheme {
        Scheme::GaussSeidel => limits.gauss_seidel,
        Scheme::Jacobi => limits.jacobi,
    };
    if step < limit {
        return None;
    }
    let mass = crate::dynamics::crba(robot, &mut ws, q);
    let rate = |i: usize| (kp_total[i] - viscous[i]).max(0.0) / mass[(i, i)];
    let fastest = (0..n).max_by(|&a, &b| rate(a).total_cmp(&rate(b))).unwrap_or(0);
    // The Gauss-Seidel limit is exact; the Jacobi one only sufficient (see step_limit.rs).
    let verdict = match scheme {
        Scheme::GaussSeidel => "so the loop is unstable",
        Scheme::Jacobi => {
            "where the loop is no longer shown stable (the Jacobi limit is sufficient, P < I: exact for one joint without friction, below the true limit otherwise)"
        }
    };
    Some(format!(
        "the drive gains put the separate PiDrive + Manipulator pair past its step limit: h = {step} s >= {limit:.3e} s ({} master, at q0), {verdict}; joint '{}' (Kp[{}] = {:.4e} against M_ii = {:.3e}) has the fastest velocity loop. Lower its gain, shorten the step, or run the DrivenSystem, whose plant integrates the drive inside",
        scheme.name(),
        robot.joints[fastest].name,
        fastest + 1,
        kp_total[fastest],
        mass[(fastest, fastest)]
    ))
}
