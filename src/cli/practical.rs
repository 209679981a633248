//! `robofmu tune --practical`: gains a real drive can run, judged against the
//! paper's guarantee and against the closed loop itself.
//!
//! The drive gets one velocity-loop bandwidth b on every joint, as industrial drives
//! are tuned (Kp_i = b max M_ii + viscous_i / 2 over the trajectory's configurations,
//! see `robofmu::defaults`), with b the smaller of --bandwidth and what the separate
//! PiDrive + Manipulator pair allows at --step; alpha = ki/kp and the task gain K sit
//! at a quarter of the slowest velocity mode. The report gives the peak torque the
//! trajectory needs against tau_max, the step limits, whether the paper's conditions
//! hold for these gains, the gamma the paper's procedure would need on top of them,
//! and what the exported closed loop does when run natively at --step.

use super::bounds::{RegionInput, TerminalProgress, row, significant};
use super::certificate::{Beside, certificate_json};
use super::export::{ClosedLoopExport, default_stop_time, read_library};
use super::tune::start_on_trajectory;
use crate::master::{self, Scheme, Tracking};
use robofmu::contract::identifier;
use robofmu::contract::{DesignFile, DesignTarget};
use robofmu::contract::{DriveGains, LoopParameters};
use robofmu::defaults::{DriveDefaults, StepLimits, drive_defaults};
use robofmu::dynamics::gravity;
use robofmu::package::PlatformLibrary;
use robofmu::tuning::certificate::GainPattern;
use robofmu::tuning::{
    GainChoice, Region, Sampling, TuneError, TuneProblem, Tuned, ki_max, nominal_peak_torque, region_bounds,
    tune,
};
use robofmu::{Robot, Workspace};
use serde_json::{Value, json};
use std::f64::consts::TAU;
use std::path::Path;

/// Configurations of one pass the gains are made for.
const TRAJECTORY_SAMPLES: usize = 64;
/// theta of (57) for the paper's guarantee of the chosen gains.
const THETA: f64 = 0.5;
/// ki / ki_max when the chosen ki breaks (40): the paper's own default (GainChoice::Diagonal).
const LOWERED_KI_FRACTION: f64 = 0.5;

/// What the practical design is and how it does.
pub struct Practical {
    pub parameters: LoopParameters,
    pub drive: DriveDefaults,
    /// max over the pass of |tau_i| the trajectory itself needs.
    pub nominal_torque: Vec<f64>,
    /// The drive trains' torque limits (infinite: none).
    pub torque_limits: Vec<f64>,
    pub step_limits: StepLimits,
    pub conditions: Conditions,
    /// The paper's procedure (in its self-consistency loop) for these kp, alpha and K,
    /// or why it has none.
    pub guarantee: Result<Tuned, TuneError>,
    /// When (40) fails for the chosen ki: the procedure with ki = 0.5 ki_max instead.
    pub guarantee_lowered_ki: Option<Result<Tuned, TuneError>>,
    /// The sharper certificate for these gains (gamma = 0), or why there is none.
    pub certificate: Result<Beside, String>,
    /// The exported System run at --step (None: the run was skipped).
    pub run: Option<Observed>,
}

/// The paper's conditions for diagonal gains with one alpha, at kp = min_i Kp_i.
pub struct Conditions {
    pub kp_min: f64,
    pub kp_max: f64,
    pub ki: f64,
    /// (39): lambda_min{P1} > 0.
    pub lambda1_paper: f64,
    /// (40): ki < ki_max.
    pub ki_max: f64,
    /// (46): lambda_min{K} > kJ^2 / (4 kp).
    pub task_gain: f64,
    pub task_gain_min: f64,
}

/// The closed loop as it ran.
pub struct Observed {
    pub step: f64,
    pub stop: f64,
    pub tracking: Tracking,
    pub failure: Option<String>,
}

/// The practical design for `input` at communication step `step` with the velocity
/// loops at most `bandwidth_hz`.
pub fn practical(
    input: &RegionInput,
    tube: f64,
    z0: f64,
    step: f64,
    bandwidth_hz: f64,
    progress: &mut TerminalProgress,
) -> Result<Practical, String> {
    let robot = &input.robot;
    let (n, m) = (robot.dof(), input.space.dim());
    let (q0, qd0) = start_on_trajectory(input)?;
    let mut ws = Workspace::new(robot);
    let region = Region::new(
        robot,
        &mut ws,
        input.space,
        &input.trajectory,
        tube,
        &q0,
        TRAJECTORY_SAMPLES,
    )
    .map_err(|e| e.to_string())?;
    let configurations: Vec<Vec<f64>> = region.centre.iter().map(|p| p.q.clone()).collect();
    let drive = drive_defaults(robot, &mut ws, &configurations, step, TAU * bandwidth_hz);
    let gains = &drive.gains;
    let nominal_torque = nominal_peak_torque(robot, &mut ws, input.space, &input.trajectory, &region.centre)?;
    if let Some(i) = (0..n).find(|&i| nominal_torque[i] > robot.joints[i].drive.torque_limit) {
        let joint = &robot.joints[i];
        return Err(format!(
            "the trajectory itself needs {:.4} at joint '{}', above its torque limit {} (tau_max[{}]): slow it down or make it smaller",
            nominal_torque[i],
            joint.name,
            joint.drive.torque_limit,
            i + 1
        ));
    }
    let step_limits = StepLimits::of(robot, &mut ws, &configurations, &gains.kp);
    let bounds = region_bounds(
        robot,
        input.space,
        &input.trajectory,
        tube,
        &q0,
        &Sampling::default(),
        progress,
    )
    .map_err(|e| e.to_string())?;
    let task_gain = drive.task_gain;
    let alpha = gains.ki[0] / gains.kp[0];
    let kp_min = gains.kp.iter().copied().fold(f64::INFINITY, f64::min);
    let kp_max = gains.kp.iter().copied().fold(0.0, f64::max);
    let ki_max = ki_max(&bounds, kp_min);
    let ki = alpha * kp_min;
    let paper = |ki: Option<f64>, progress: &mut TerminalProgress| {
        let problem = TuneProblem {
            robot,
            space: input.space,
            trajectory: &input.trajectory,
            q0: q0.clone(),
            z0,
            tube_radius: tube,
            sampling: Sampling::default(),
            gains: GainChoice::Diagonal {
                kp: kp_min,
                kp_max,
                ki,
                task_gain,
                theta: THETA,
            },
        };
        tune(&problem, progress)
    };
    let guarantee = paper(Some(ki), progress);
    let guarantee_lowered_ki = (ki >= ki_max).then(|| paper(None, progress));
    let lambda1_paper = lambda1_paper(alpha, kp_min, bounds.mass_min.value);
    let pattern = GainPattern {
        kp: gains.kp.clone(),
        alpha,
        task_gain,
    };
    let certificate = Beside::compute(input, tube, pattern, &vec![0.0; n], z0, None, progress);
    let conditions = Conditions {
        kp_min,
        kp_max,
        ki,
        lambda1_paper,
        ki_max,
        task_gain,
        task_gain_min: bounds.jacobian.value.powi(2) / (4.0 * kp_min),
    };
    let g = gravity(robot, &mut ws, &q0).clone();
    let parameters = LoopParameters {
        qd0,
        drive: DriveGains {
            kp: gains.kp.clone(),
            ki: gains.ki.clone(),
            gamma: vec![0.0; n],
            xi0: (0..n).map(|i| g[i] / gains.ki[i]).collect(),
        },
        task_gain: vec![task_gain; m],
        null_space_gain: if n > m { task_gain } else { 0.0 },
        q_rest: q0.clone(),
        trajectory: input.trajectory.clone(),
        q0,
    };
    Ok(Practical {
        parameters,
        drive,
        nominal_torque,
        torque_limits: robot.joints.iter().map(|j| j.drive.torque_limit).collect(),
        step_limits,
        conditions,
        guarantee,
        guarantee_lowered_ki,
        certificate,
        run: None,
    })
}

/// lambda_min{P1} of (38), the paper's (39), when the procedure stopped before it.
fn lambda1_paper(alpha: f64, kp: f64, lmin: f64) -> f64 {
    nalgebra::Matrix3::new(
        0.5,
        0.0,
        0.0,
        0.0,
        alpha * kp + 0.5 * alpha * alpha * lmin,
        -0.5 * alpha * lmin,
        0.0,
        -0.5 * alpha * lmin,
        0.5 * lmin,
    )
    .symmetric_eigenvalues()
    .min()
}

impl Practical {
    /// Exports the closed loop into a temporary folder and runs its System natively
    /// (Gauss-Seidel) at `step` up to `stop` (default: the ramp and two turns).
    pub fn run_closed_loop(
        &mut self,
        input: &RegionInput,
        step: f64,
        stop: Option<f64>,
        library: Option<&Path>,
    ) -> Result<(), String> {
        let libraries = [PlatformLibrary {
            platform: "linux64",
            extension: "so",
            bytes: read_library(library)?,
        }];
        let folder = tempfile::tempdir().map_err(|e| format!("cannot make a temporary folder: {e}"))?;
        let name = identifier(&input.robot.name);
        let stop = stop.unwrap_or_else(|| default_stop_time(&self.parameters));
        ClosedLoopExport {
            robot: &input.robot,
            urdf_text: &input.urdf_text,
            task: input.space,
            parameters: &self.parameters,
            guarantee: None,
            name: &name,
            step,
            stop,
            force: false,
        }
        .write(&libraries, folder.path())?;
        let system = folder.path().join(format!("{name}_System.ssp"));
        let report = master::simulate(&master::Request {
            system: &system,
            scheme: Scheme::GaussSeidel,
            step: Some(step),
            stop: Some(stop),
            design: None,
            settings: &[],
            record_every: None,
            settle: None,
            progress: None,
        })?;
        let tracking = report
            .tracking
            .ok_or("the exported system has no closed-loop annotation")?;
        self.run = Some(Observed {
            step,
            stop,
            tracking,
            failure: report.failure.map(|f| f.to_string()),
        });
        Ok(())
    }

    pub fn design_file(&self, input: &RegionInput) -> DesignFile {
        DesignFile {
            target: DesignTarget::of(&input.robot, &input.urdf_text, input.space),
            parameters: self.parameters.clone(),
            guarantee: None,
        }
    }
}

/// The report as a table.
pub fn table(robot: &Robot, practical: &Practical, bandwidth_hz: f64, step: f64) -> String {
    use std::fmt::Write;
    let p = practical;
    let d = &p.drive;
    let gains = &p.parameters.drive;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "practical gains for {} ({} DoF), h = {step} s, velocity loops at most {bandwidth_hz} Hz",
        robot.name,
        robot.dof()
    );
    let _ = writeln!(
        out,
        "  bandwidth b = {} rad/s ({:.1} Hz): the smaller of {bandwidth_hz} Hz and the step limit's 0.4 / (h lambda_max(M^-1 D)) (inertia coupling {:.3})",
        significant(d.bandwidth),
        d.bandwidth / TAU,
        d.coupling
    );
    let _ = writeln!(
        out,
        "  Kp_i = b max M_ii + viscous_i / 2, Ki_i = alpha Kp_i, alpha = {} 1/s, K = {} 1/s (a quarter of the slowest velocity mode {} rad/s), gamma = 0",
        significant(gains.ki[0] / gains.kp[0]),
        significant(d.task_gain),
        significant(d.slowest_mode)
    );
    let _ = writeln!(
        out,
        "  {:<3} {:<24} {:>12} {:>12} {:>12} {:>14} {:>10}",
        "#", "joint", "Kp", "Ki", "max M_ii", "peak torque", "tau_max"
    );
    for (i, joint) in robot.joints.iter().enumerate() {
        let _ = writeln!(
            out,
            "  {:<3} {:<24} {:>12} {:>12} {:>12} {:>14} {:>10}",
            i + 1,
            joint.name,
            significant(gains.kp[i]),
            significant(gains.ki[i]),
            significant(d.inertia[i]),
            significant(p.nominal_torque[i]),
            joint.drive.torque_limit
        );
    }
    let _ = writeln!(
        out,
        "  (peak torque: what following the trajectory exactly takes, M qdd + C qd + g + friction, over the pass)"
    );
    let _ = writeln!(
        out,
        "step limits of the separate PiDrive + Manipulator pair: h < {} s (Gauss-Seidel), h < {} s (Jacobi): {}",
        significant(p.step_limits.gauss_seidel),
        significant(p.step_limits.jacobi),
        if step < p.step_limits.jacobi {
            "h is inside both"
        } else {
            "h is NOT inside the Jacobi limit"
        }
    );
    let c = &p.conditions;
    let holds = |ok: bool| if ok { "holds" } else { "FAILS" };
    let _ = writeln!(
        out,
        "the paper's conditions for these gains (diagonal, one alpha: kp = min Kp_i = {}, ki = alpha kp = {}):",
        significant(c.kp_min),
        significant(c.ki)
    );
    let _ = writeln!(
        out,
        "  (39) lambda_min{{P1}} = {} > 0: {}",
        significant(c.lambda1_paper),
        holds(c.lambda1_paper > 0.0)
    );
    let _ = writeln!(
        out,
        "  (40) ki = {} < ki_max = {}: {}",
        significant(c.ki),
        significant(c.ki_max),
        holds(c.ki < c.ki_max)
    );
    let _ = writeln!(
        out,
        "  (46) lambda_min{{K}} = {} > kJ^2 / (4 kp) = {}: {}",
        significant(c.task_gain),
        significant(c.task_gain_min),
        holds(c.task_gain > c.task_gain_min)
    );
    let guarantee_lines = |out: &mut String, tuned: &Tuned, what: &str| {
        let g = &tuned.design;
        let _ = writeln!(
            out,
            "the paper's guarantee for {what} needs gamma = {} on every joint: Kp = kp + gamma is {} times the chosen min Kp_i",
            significant(g.gamma),
            significant((c.kp_min + g.gamma) / c.kp_min)
        );
        row(out, "sigma", g.sigma, "|z(t)| <= sigma, with that gamma");
        row(out, "c", g.c, "|z(t)| <= c after T, with that gamma");
        row(out, "T", g.settling_time_sublevel, "s");
        row(
            out,
            "rho",
            tuned.bounds.tube_radius,
            "the tube its bounds hold in (sigma <= rho)",
        );
    };
    match &p.guarantee {
        Ok(g) => guarantee_lines(&mut out, g, "these kp, alpha and K"),
        Err(e) => {
            let _ = writeln!(
                out,
                "the paper's procedure gives no guarantee for these gains: {e}"
            );
        }
    }
    match &p.guarantee_lowered_ki {
        Some(Ok(g)) => guarantee_lines(
            &mut out,
            g,
            &format!(
                "these kp and K with ki lowered to {LOWERED_KI_FRACTION} ki_max = {}",
                significant(g.design.ki)
            ),
        ),
        Some(Err(e)) => {
            let _ = writeln!(out, "  nor with ki = {LOWERED_KI_FRACTION} ki_max: {e}");
        }
        None => {}
    }
    match &p.certificate {
        Ok(b) => out += &b.summary("these gains (gamma = 0)"),
        Err(e) => {
            let _ = writeln!(out, "the sharper certificate: {e}");
        }
    }
    if let Some(run) = &p.run {
        let t = &run.tracking;
        let _ = writeln!(
            out,
            "the closed loop (the exported System, Gauss-Seidel, h = {} s, {} s):{}",
            run.step,
            run.stop,
            run.failure
                .as_ref()
                .map(|f| format!(" STOPPED: {f}"))
                .unwrap_or_default()
        );
        row(&mut out, "max |x~| (position)", t.position.max, "m");
        row(
            &mut out,
            "ultimate |x~|",
            t.position.max_settled,
            "m, max over the last quarter",
        );
        if let Some(o) = &t.orientation {
            row(&mut out, "max |x~| (orientation)", o.max, "rad");
        }
        if let Some(z) = &t.z {
            let beside = match &p.guarantee {
                Ok(g) => format!(
                    " (the guarantee at its gamma: sigma = {})",
                    significant(g.design.sigma)
                ),
                Err(_) => String::new(),
            };
            row(&mut out, "max |z|", z.max, &format!("|(x~, xi, v~)|{beside}"));
            let beside = match &p.guarantee {
                Ok(g) => format!(" (the guarantee at its gamma: c = {})", significant(g.design.c)),
                Err(_) => String::new(),
            };
            row(
                &mut out,
                "ultimate |z|",
                z.max_settled,
                &format!("max over the last quarter{beside}"),
            );
        }
        if let Some(peak) = &t.torque_peak {
            for (i, joint) in robot.joints.iter().enumerate() {
                let limit = joint.drive.torque_limit;
                row(
                    &mut out,
                    &format!("peak |tau[{}]|", i + 1),
                    peak[i],
                    &format!(
                        "tau_max = {limit}: {}",
                        if peak[i] <= limit { "within" } else { "EXCEEDS" }
                    ),
                );
            }
        }
    }
    out
}

fn guarantee_json(guarantee: &Result<Tuned, TuneError>, kp_min: f64) -> Value {
    match guarantee {
        Ok(tuned) => {
            let g = &tuned.design;
            json!({
                "gamma": g.gamma, "ratio": (kp_min + g.gamma) / kp_min, "ki": g.ki, "sigma": g.sigma, "c": g.c,
                "T": g.settling_time_sublevel, "rho": tuned.bounds.tube_radius,
            })
        }
        Err(e) => json!({"error": e.to_string()}),
    }
}

/// The report as JSON.
pub fn to_json(practical: &Practical) -> Value {
    let p = practical;
    let c = &p.conditions;
    let gains = &p.parameters.drive;
    json!({
        "bandwidth_rad_s": p.drive.bandwidth,
        "kp": gains.kp,
        "ki": gains.ki,
        "alpha": gains.ki[0] / gains.kp[0],
        "K": p.drive.task_gain,
        "k0": p.parameters.null_space_gain,
        "max_M_ii": p.drive.inertia,
        "peak_torque": p.nominal_torque,
        "tau_max": p.torque_limits.iter().map(|&t| crate::cli::finite_or_null(t)).collect::<Vec<_>>(),
        "h_max_gauss_seidel": p.step_limits.gauss_seidel,
        "h_max_jacobi": p.step_limits.jacobi,
        "conditions": {
            "kp_min": c.kp_min,
            "kp_max": c.kp_max,
            "ki": c.ki,
            "39": {"lambda1_paper": c.lambda1_paper, "holds": c.lambda1_paper > 0.0},
            "40": {"ki_max": c.ki_max, "holds": c.ki < c.ki_max},
            "46": {"lambda_K": c.task_gain, "required": c.task_gain_min, "holds": c.task_gain > c.task_gain_min},
        },
        "guarantee": guarantee_json(&p.guarantee, c.kp_min),
        "guarantee_lowered_ki": p.guarantee_lowered_ki.as_ref().map(|g| guarantee_json(g, c.kp_min)),
        "certificate": match &p.certificate {
            Ok(b) => certificate_json(&b.bounds, &b.run),
            Err(e) => json!({"error": e}),
        },
        "observed": p.run.as_ref().map(|run| {
            let t = &run.tracking;
            json!({
                "step": run.step, "stop": run.stop, "failure": run.failure,
                "max_position_error": t.position.max,
                "ultimate_position_error": t.position.max_settled,
                "max_orientation_error": t.orientation.as_ref().map(|o| o.max),
                "max_z": t.z.as_ref().map(|z| z.max),
                "ultimate_z": t.z.as_ref().map(|z| z.max_settled),
                "peak_torque": t.torque_peak,
            })
        }),
    })
}
