//! Default drive and task gains: every joint's velocity loop gets the same bandwidth,
//! as industrial drives are tuned, as high as the co-simulation step allows:
//! Kp_i = b D_i + B_i / 2 with D_i the joint's largest inertia (armature included)
//! and B_i its viscous friction. A joint whose friction outweighs b D_i is friction
//! dominated, and a P loop leaves B / (Kp + B) of the commanded speed undone; B / 2
//! more gain halves that and keeps the separate pair stable wherever the frictionless
//! gain b D_i is: the sampled loop of one joint, M v' = -B v + tau held over h, is
//! stable for Kp < B coth(h B / 2M) (Gauss-Seidel) and Kp < B / (1 - exp(-h B / M))
//! (Jacobi), and both exceed 0.4 M / h + B / 2, the most this rule gives (b h <= 0.4);
//! [`super::StepLimits`] computes the coupled limit.
//!
//! The integral is what beats the disturbances a velocity loop meets: gravity and the
//! inertial torques change along the path, and Coulomb friction flips by 2 coulomb_i at
//! every reversal of a joint, which leaves the joint 2 coulomb_i / Ki_i behind until the
//! integral has absorbed it. So each joint's integral is as fast as its own loop allows:
//! Ki_i = alpha_i (Kp_i + B_i), with alpha_i its velocity bandwidth w_i = (Kp_i + B_i) / D_i
//! (the loop D s^2 + (Kp + B) s + Ki then has damping ratio 1/2), and alpha_i h <= 0.4
//! where friction makes w_i faster than the step: such a joint's speed settles within a
//! step, and its integral is a sampled integrator, stable for alpha h < 1 (0.618 with two
//! steps of delay).
use super::StepLimits;
use super::dense_budget::spread;
use crate::contract::DriveGains;
use crate::decompositions::{NotConverged, symmetric_eigenvalues};
use crate::dynamics::{crba, gravity};
use crate::model::Robot;
use crate::workspace::Workspace;
use nalgebra::{DMatrix, DVector};

/// h b lambda_max(M^-1 D) stays at this fraction of the Jacobi limit 1: the fast mode
/// v(k+1) = v(k) - h M^-1 Kp v(k-d) is stable for a < 1 with one step of delay
/// (d = 1) and for a < 0.618 with two (libcosim's parallel stepping of Rmrc and PiDrive).
pub const STEP_MARGIN: f64 = 0.4;
/// The paper's scalar case: the PI zero alpha = ki / kp and the task gain K sit at this
/// fraction of the slowest velocity mode: the task loop is then well inside the velocity
/// loop, and every mode s^2 + w s + alpha w (w >= slowest) is critically damped or better.
const SLOWEST_MODE_FRACTION: f64 = 0.25;
/// With per-joint integrals, whose modes are damped by their own joint's loop, the task
/// gain can sit at half the slowest velocity mode.
const PER_JOINT_TASK_FRACTION: f64 = 0.5;

/// How the integral gains are chosen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IntegralRule {
    /// One alpha = Ki_i / Kp_i for every joint, as the paper's tuning takes it.
    Uniform,
    /// Each joint's integral as fast as its own loop allows (see the module's comment).
    PerJoint,
}
/// The task gain is no larger than this (1/s).
const MAX_TASK_GAIN: f64 = 20.0;

pub struct DriveDefaults {
    pub gains: DriveGains,
    /// K (1/s), the same for every task coordinate.
    pub task_gain: f64,
    /// The velocity-loop bandwidth b (rad/s): Kp_i = b D_i.
    pub bandwidth: f64,
    /// D_i = max over the configurations of M_ii (kg m^2 or kg).
    pub inertia: Vec<f64>,
    /// max over the configurations of lambda_max(M^-1 D) (>= 1; 1 for a decoupled arm).
    pub coupling: f64,
    /// The slowest velocity mode min lambda(M^-1 Kp) over the configurations (rad/s).
    pub slowest_mode: f64,
    pub step_limits: StepLimits,
}

/// (min, max) over the configurations (those [`spread`] keeps for a long chain) of the
/// eigenvalues of M^-1 diag(kp): the slowest and the fastest velocity mode.
pub fn velocity_modes(
    robot: &Robot,
    ws: &mut Workspace,
    configurations: &[Vec<f64>],
    kp: &[f64],
) -> Result<(f64, f64), NotConverged> {
    let root = DVector::from_iterator(kp.len(), kp.iter().map(|k| k.sqrt()));
    let (mut slow, mut fast) = (f64::INFINITY, 0.0f64);
    for q in spread(configurations, robot.dof()) {
        // lambda(M^-1 K) = 1 / lambda(K^-1/2 M K^-1/2).
        let m = crba(robot, ws, q);
        let scaled = DMatrix::from_fn(kp.len(), kp.len(), |r, c| m[(r, c)] / (root[r] * root[c]));
        let eigenvalues = symmetric_eigenvalues(&scaled)?;
        slow = slow.min(1.0 / eigenvalues.max());
        fast = fast.max(1.0 / eigenvalues.min());
    }
    Ok((slow, fast))
}

/// Gains for a loop that visits `configurations` (q0 first) at communication step h,
/// with the velocity-loop bandwidth at most `max_bandwidth` (rad/s).
pub fn drive_defaults(
    robot: &Robot,
    ws: &mut Workspace,
    configurations: &[Vec<f64>],
    step: f64,
    max_bandwidth: f64,
    integral: IntegralRule,
) -> Result<DriveDefaults, NotConverged> {
    let n = robot.dof();
    let mut inertia = vec![0.0f64; n];
    for q in configurations {
        let m = crba(robot, ws, q);
        for i in 0..n {
            inertia[i] = inertia[i].max(m[(i, i)]);
        }
    }
    let (slow, coupling) = velocity_modes(robot, ws, configurations, &inertia)?;
    let bandwidth = round_down((STEP_MARGIN / (step * coupling)).min(max_bandwidth));
    let slowest_mode = bandwidth * slow;
    let kp: Vec<f64> = inertia
        .iter()
        .zip(&robot.joints)
        .map(|(d, joint)| bandwidth * d + joint.drive.viscous / 2.0)
        .collect();
    let (ki, task_fraction): (Vec<f64>, f64) = match integral {
        IntegralRule::Uniform => {
            let alpha = SLOWEST_MODE_FRACTION * slowest_mode;
            (kp.iter().map(|k| alpha * k).collect(), SLOWEST_MODE_FRACTION)
        }
        IntegralRule::PerJoint => {
            let ki = (0..n)
                .map(|i| {
                    let damping = kp[i] + robot.joints[i].drive.viscous;
                    let alpha = (damping / inertia[i]).min(STEP_MARGIN / step);
                    alpha * damping
                })
                .collect();
            (ki, PER_JOINT_TASK_FRACTION)
        }
    };
    let g = gravity(robot, ws, &configurations[0]);
    let xi0 = (0..n).map(|i| g[i] / ki[i]).collect();
    let step_limits = StepLimits::of(robot, ws, configurations, &kp)?;
    Ok(DriveDefaults {
        gains: DriveGains {
            gamma: vec![0.0; n],
            kp,
            ki,
            xi0,
        },
        task_gain: round_down((task_fraction * slowest_mode).min(MAX_TASK_GAIN)),
        bandwidth,
        inertia,
        coupling,
        slowest_mode,
        step_limits,
    })
}

/// x rounded down to two significant digits, so that defaults read well.
fn round_down(x: f64) -> f64 {
    let exponent = x.log10().floor() as i32 - 1;
    let digits = (x / 10f64.powi(exponent)).floor();
    // Through the decimal text, so that the result is the double nearest to it.
    format!("{digits}e{exponent}").parse().expect("a decimal number")
}
