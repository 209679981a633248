//! Gains a real drive can run, judged against the paper's guarantee and against the
//! closed loop itself.
//!
//! The drive gets one velocity-loop bandwidth b on every joint, as industrial drives
//! are tuned (Kp_i = b max M_ii + viscous_i / 2 over the trajectory's configurations,
//! see [`crate::defaults`]), with b the smaller of the given bandwidth and what the
//! separate PiDrive + Manipulator pair allows at the step; alpha = ki/kp and the task
//! gain K sit at a quarter of the slowest velocity mode. The design gives the peak torque
//! the trajectory needs against tau_max, the step limits, whether the paper's conditions
//! hold for these gains, the gamma the paper's procedure would need on top of them, and
//! what the exported closed loop does when run natively at the step.

use super::certificate::{CertificateRequest, FREE_JOINT_BOX, RegionCertificate};
use super::export_plan::default_stop_time;
use super::input::DesignInput;
use super::json::finite_or_null;
use super::start::start_on_trajectory;
use crate::Workspace;
use crate::contract::identifier;
use crate::contract::{DesignFile, DesignTarget};
use crate::contract::{DriveGains, LoopParameters};
use crate::defaults::{DriveDefaults, IntegralRule, StepLimits, drive_defaults};
use crate::dynamics::gravity;
use crate::master::{self, Scheme, Tracking};
use crate::package::{ClosedLoopExport, FmiVersion, PlatformLibrary};
use crate::progress::Progress;
use crate::tuning::certificate::GainPattern;
use crate::tuning::{
    GainChoice, Region, Sampling, TuneError, TuneProblem, Tuned, ki_max, lambda1_paper, nominal_peak_torque,
    region_bounds, task_gain_min, tune,
};
use serde_json::{Value, json};
use std::f64::consts::TAU;

/// Configurations of one pass the gains are made for.
const TRAJECTORY_SAMPLES: usize = 64;
/// theta of (57) for the paper's guarantee of the chosen gains.
const THETA: f64 = 0.5;
/// ki / ki_max when the chosen ki breaks (40): the paper's own default (GainChoice::Diagonal).
pub const LOWERED_KI_FRACTION: f64 = 0.5;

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
    pub certificate: Result<RegionCertificate, String>,
    /// The exported System run at --step (None: the run was skipped).
    pub run: Option<Observed>,
}

/// The paper's conditions for diagonal gains with one alpha, at kp = min_i Kp_i.
pub struct Conditions {
    pub kp_min: f64,
    pub kp_max: f64,
    pub ki: f64,
    /// lambda_min{M} and lambda_max{M} over the region.
    pub mass_min: f64,
    pub mass_max: f64,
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

/// The practical design for `input` from |z(t0)| = `z0` at communication step `step`
/// with the velocity loops at most `bandwidth_hz`.
pub fn practical(
    input: &DesignInput,
    z0: f64,
    step: f64,
    bandwidth_hz: f64,
    progress: &mut dyn Progress,
) -> Result<Practical, String> {
    let robot = &input.robot;
    let tube = input.tube;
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
    // The paper's procedure takes one alpha for every joint.
    let drive = drive_defaults(
        robot,
        &mut ws,
        &configurations,
        step,
        TAU * bandwidth_hz,
        IntegralRule::Uniform,
    )
    .map_err(|e| e.to_string())?;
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
    let step_limits =
        StepLimits::of(robot, &mut ws, &configurations, &gains.kp).map_err(|e| e.to_string())?;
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
    let paper = |ki: Option<f64>, progress: &mut dyn Progress| {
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
            first_bounds: Some(&bounds),
        };
        tune(&problem, progress)
    };
    let guarantee = paper(Some(ki), progress);
    let guarantee_lowered_ki = (ki >= ki_max).then(|| paper(None, progress));
    let lambda1_paper = lambda1_paper(alpha, kp_min, bounds.mass_min.value, bounds.mass_max.value)
        .map_err(|e| e.to_string())?;
    let request = CertificateRequest {
        tube,
        free_joint_radius: FREE_JOINT_BOX,
        pattern: GainPattern {
            kp: gains.kp.clone(),
            alpha,
            task_gain,
            proportional: false,
        },
        gammas: vec![vec![0.0; n]],
        z0,
        target: None,
    };
    let certificate = RegionCertificate::compute(input, &request, progress);
    let conditions = Conditions {
        kp_min,
        kp_max,
        ki,
        mass_min: bounds.mass_min.value,
        mass_max: bounds.mass_max.value,
        lambda1_paper,
        ki_max,
        task_gain,
        task_gain_min: task_gain_min(bounds.jacobian.value, kp_min),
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

impl Practical {
    /// Exports the closed loop with `library` into a temporary folder and runs its System
    /// natively (Gauss-Seidel) at `step` up to `stop` (default: [`default_stop_time`]).
    pub fn run_closed_loop(
        &mut self,
        input: &DesignInput,
        step: f64,
        stop: Option<f64>,
        library: PlatformLibrary,
        progress: &mut dyn Progress,
    ) -> Result<(), String> {
        progress.begin("exporting the closed loop", 1);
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
            versions: &[FmiVersion::Fmi2],
        }
        .write(&[library], folder.path())?;
        let system = folder.path().join(format!("{name}_System.ssp"));
        let request = master::Request {
            system: &system,
            scheme: Scheme::GaussSeidel,
            step: Some(step),
            stop: Some(stop),
            design: None,
            settings: &[],
            record_every: None,
            record_interval: None,
            settle: None,
            strict: false,
            retry: 0,
            isolation: None,
        };
        let report = master::simulate(&request, progress).map_err(|e| e.to_string())?;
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

    pub fn design_file(&self, input: &DesignInput) -> DesignFile {
        DesignFile {
            target: DesignTarget::of(&input.robot, &input.urdf_text, input.space),
            parameters: self.parameters.clone(),
            guarantee: None,
        }
    }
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

impl Practical {
    /// The design, its conditions, guarantees and run as JSON.
    pub fn to_json(&self) -> Value {
        let p = self;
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
            "tau_max": p.torque_limits.iter().map(|&t| finite_or_null(t)).collect::<Vec<_>>(),
            "h_max_gauss_seidel": p.step_limits.gauss_seidel,
            "h_max_jacobi": p.step_limits.jacobi,
            "conditions": {
                "kp_min": c.kp_min,
                "kp_max": c.kp_max,
                "ki": c.ki,
                "lambda_min_M": c.mass_min,
            "lambda_max_M": c.mass_max,
            "39": {"lambda1_paper": c.lambda1_paper, "holds": c.lambda1_paper > 0.0},
                "40": {"ki_max": c.ki_max, "holds": c.ki < c.ki_max},
                "46": {"lambda_K": c.task_gain, "required": c.task_gain_min, "holds": c.task_gain > c.task_gain_min},
            },
            "guarantee": guarantee_json(&p.guarantee, c.kp_min),
            "guarantee_lowered_ki": p.guarantee_lowered_ki.as_ref().map(|g| guarantee_json(g, c.kp_min)),
            "certificate": match &p.certificate {
                Ok(certificate) => certificate.to_json(),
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
}
