//! The paper's tuning procedure for a design input (corrected as NOTES.md lists, inside
//! the self-consistency loop), the design file of its gains and how those gains compare
//! with a real drive.

use super::certificate::{CertificateRequest, FREE_JOINT_BOX, RegionCertificate};
use super::input::DesignInput;
use super::json::{bounds_json, merge};
use super::start::start_on_trajectory;
use crate::contract::{DesignFile, DesignTarget, Guarantee};
use crate::contract::{DriveGains, LoopParameters};
use crate::dynamics::gravity;
use crate::progress::Progress;
use crate::tuning::certificate::GainPattern;
use crate::tuning::{GainChoice, Sampling, TuneError, TuneProblem, Tuned, tune};
use crate::{Robot, Workspace};
use serde_json::{Value, json};

/// NOTES.md, correction 6, said whenever n > m.
pub const REDUNDANT_CAVEAT: &str = "caveat (n > m, redundant): z = (x~, xi, v~) does not determine q, so the closed loop (31) is not closed in z and the guarantee does not close: motion in the null space of J is not bounded by sigma, and the bounds hold only on the sampled IK branch (minimum-norm continuation from q0).";

/// The paper's procedure from |z(t0)| = `z0` with the gains chosen by `gains`.
pub fn tune_paper(
    input: &DesignInput,
    z0: f64,
    gains: GainChoice,
    progress: &mut dyn Progress,
) -> Result<Tuned, TuneError> {
    let problem = TuneProblem {
        robot: &input.robot,
        space: input.space,
        trajectory: &input.trajectory,
        q0: input.q0.clone(),
        z0,
        tube_radius: input.tube,
        sampling: Sampling::default(),
        gains,
        first_bounds: None,
    };
    tune(&problem, progress)
}

/// The sharper certificate for the tuned kp, alpha and K, from the same |z0| (as
/// |x~(t0)|), at the tuned gamma and with the tuned c as the target for c_x.
pub fn paper_certificate(
    input: &DesignInput,
    tuned: &Tuned,
    z0: f64,
    progress: &mut dyn Progress,
) -> Result<RegionCertificate, String> {
    let d = &tuned.design;
    let n = input.robot.dof();
    let request = CertificateRequest {
        tube: tuned.bounds.tube_radius,
        free_joint_radius: FREE_JOINT_BOX,
        pattern: GainPattern {
            kp: vec![d.gains.kp; n],
            alpha: d.alpha,
            task_gain: d.gains.task_gain,
            proportional: false,
        },
        gammas: vec![vec![d.gamma; n]],
        z0,
        target: Some(d.c),
    };
    RegionCertificate::compute(input, &request, progress)
}

/// The complete design: what it is for, the loop's start state on the trajectory's
/// start (q0 by inverse kinematics from the input's q0, qd0 = J^+ xd_dot(t0), the arm held
/// against gravity), the scalar gains of the guarantee and the guarantee itself.
pub fn paper_design_file(input: &DesignInput, tuned: &Tuned) -> Result<DesignFile, String> {
    let robot = &input.robot;
    let (n, m) = (robot.dof(), input.space.dim());
    let mut ws = Workspace::new(robot);
    let (q0, qd0) = start_on_trajectory(input)?;
    let d = &tuned.design;
    let g = gravity(robot, &mut ws, &q0);
    let xi0 = g.iter().map(|gi| gi / d.ki_total).collect();
    Ok(DesignFile {
        target: DesignTarget::of(robot, &input.urdf_text, input.space),
        parameters: LoopParameters {
            q_rest: q0.clone(),
            q0,
            qd0,
            drive: DriveGains {
                kp: vec![d.gains.kp; n],
                ki: vec![d.ki; n],
                gamma: vec![d.gamma; n],
                xi0,
            },
            task_gain: vec![d.gains.task_gain; m],
            // The guarantee is for the paper's law: no null-space term.
            null_space_gain: 0.0,
            trajectory: input.trajectory.clone(),
        },
        guarantee: Some(Guarantee {
            sigma: d.sigma,
            c: d.c,
            settling_time: d.settling_time,
            settling_time_sublevel: d.settling_time_sublevel,
            z0: d.z0,
        }),
    })
}

/// The region bounds, every figure of the procedure and its self-consistency rounds.
pub fn tuned_json(tuned: &Tuned) -> Value {
    let d = &tuned.design;
    let mut out = bounds_json(&tuned.bounds);
    merge(
        &mut out,
        json!({
            "z0": d.z0,
            "kp": d.gains.kp,
            "ki_fraction": d.gains.ki_fraction,
            "ki_max": d.ki_max,
            "ki": d.ki,
            "alpha": d.alpha,
            "lambda_K": d.gains.task_gain,
            "lambda_K_min": d.task_gain_min,
            "theta": d.gains.theta,
            "kdJp_form": d.rate_form.name(),
            "qd_max": d.qd_max,
            "qd_max_state_bound": d.speed_state_bound,
            "kdJp": d.kdjp,
            "s0": d.s0,
            "s1": d.s1,
            "s2": d.s2,
            "lambda1_paper": d.lambda1_paper,
            "lambda1": d.lambda1,
            "lambda2": d.lambda2,
            "lambda3": d.lambda3,
            "eps": d.eps,
            "eta": d.eta,
            "sigma": d.sigma,
            "gamma": d.gamma,
            "eta_prime": d.eta_prime,
            "c": d.c,
            "T": d.settling_time,
            "T_sublevel": d.settling_time_sublevel,
            "Kp": d.kp_total,
            "Ki": d.ki_total,
            "h_max_gauss_seidel": d.step_gauss_seidel,
            "h_max_jacobi": d.step_jacobi,
            "rounds": tuned.rounds.iter().map(|r| json!({
                "rho": r.tube_radius, "sigma": r.sigma, "gamma": r.gamma,
            })).collect::<Vec<_>>(),
            "caveat": if tuned.bounds.redundant() { Value::from(REDUNDANT_CAVEAT) } else { Value::Null },
        }),
    );
    out
}

/// How the guaranteed gains compare with what a drive can do: the fastest velocity
/// mode (Kp / lambda_min{M}) against the bandwidth, and the drive torque the bound
/// allows, |Kp v~ + Ki xi| <= sqrt(Kp^2 + Ki^2) sigma, against the torque limits.
pub struct DriveLimits {
    pub fastest_mode_hz: f64,
    pub bandwidth_hz: f64,
    pub torque_bound: f64,
    /// The smallest torque limit and its joint.
    pub torque_limit: f64,
    pub joint: String,
}

impl DriveLimits {
    pub fn of(robot: &Robot, tuned: &Tuned, bandwidth_hz: f64) -> Self {
        let d = &tuned.design;
        let (joint, torque_limit) = robot
            .joints
            .iter()
            .map(|j| (j.name.clone(), j.drive.torque_limit))
            .fold(
                (String::new(), f64::INFINITY),
                |a, b| if b.1 < a.1 { b } else { a },
            );
        DriveLimits {
            fastest_mode_hz: d.kp_total / tuned.bounds.mass_min.value / std::f64::consts::TAU,
            bandwidth_hz,
            torque_bound: d.kp_total.hypot(d.ki_total) * d.sigma,
            torque_limit,
            joint,
        }
    }

    pub fn to_json(&self) -> Value {
        json!({
            "fastest_mode_hz": self.fastest_mode_hz,
            "bandwidth_hz": self.bandwidth_hz,
            "bandwidth_exceeded_by": self.fastest_mode_hz / self.bandwidth_hz,
            "torque_bound": self.torque_bound,
            "smallest_torque_limit": self.torque_limit,
            "torque_limit_joint": self.joint,
            "torque_limit_exceeded_by": self.torque_bound / self.torque_limit,
        })
    }
}
