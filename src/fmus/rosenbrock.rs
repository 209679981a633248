//! The error-controlled, linearly implicit step both plants take where the loop is
//! stiff: the two-stage Rosenbrock-W method ROS2 (Verwer et al. 1999), L-stable and
//! second order for any Jacobian approximation, on y = (q, qd, xi):
//!   (M + diag(armature)) qdd + C qd + g = tau - tau_f(qd),
//! with tau and xi' from the joint forces a unit gives (the PI drive's, or a torque held
//! over the step, which has no xi). Its W uses the Jacobian of the fast part,
//! J = [[0, I, 0], [0, -M^-1 (Kp + D_f), M^-1 Ki], [0, -I, 0]] with the friction's
//! damping D_f = d tau_f / d qd, so that every drive and friction mode is damped
//! correctly however stiff; the slow C and g terms go explicit.
//!
//! The internal steps are error-controlled: y + dt k1 (linearly implicit Euler) is the
//! embedded first-order solution, and the estimate dt/2 (k1 + k2) of the local error is
//! filtered through W^-1 (Shampine), so that the stiff modes, which both methods damp,
//! do not shrink the step. A step with RMS(err_i / (tol (1 + |y_i|))) <= 1 is taken,
//! and the next is dt 0.9 / sqrt(err), within [0.2, 5] dt and max_step; the steps split
//! the rest of the communication step evenly, so that a settled step size keeps one W.
//! Where the loop is stiff at the proposed step, the first step after a communication
//! point is at most FIRST_STEP of it (see there). Being a W-method, ROS2 is second order
//! with a W formed at an earlier state: W (with M and the damping) is formed at the start
//! of every communication step and again only when dt changes or the state has moved so
//! far that M or D_f have changed by more than about 1 % or 10 %. `tolerance` = 0 takes
//! fixed steps of max_step.

use super::plant_state::{MAX_SUBSTEPS, PlantState};
use crate::contract::Values;
use crate::dynamics::{aba, crba};
use crate::model::Robot;
use crate::workspace::Workspace;
use nalgebra::{Cholesky, DMatrix, DVector, Dyn};
use std::ops::Range;

/// gamma of the ROS2 method: 1 + 1/sqrt(2) makes it L-stable.
const ROS2_GAMMA: f64 = 1.0 + std::f64::consts::FRAC_1_SQRT_2;
/// The first internal step after a communication point, at most this fraction of the
/// communication step. The input jumps there, and the stiff response to the jump meets
/// M(q) at the second stage's q, not at W's: an error of order (joint motion in the step)
/// x (jump) that the embedded estimate shares and so does not see. A short first step keeps
/// it at what fixed steps of a tenth of the communication step have.
const FIRST_STEP: f64 = 0.1;
/// W is formed again once a joint has moved this far (rad or m) since it was formed:
/// M(q) then differs by about this fraction, well inside what the W-method tolerates.
const REFACTOR_MOTION: f64 = 1e-2;
/// ... or a joint's damping Kp + D_f has changed by this fraction (friction near qd = 0).
const REFACTOR_DAMPING: f64 = 0.1;

/// What drives the joints over a communication step.
pub trait JointForces {
    /// The drive's damping Kp_i and integral gain Ki_i of joint i (0 for a held torque).
    fn gains(&self, i: usize) -> (f64, f64);

    /// The net torque tau - tau_f(qd) of joint i, whose gains are `gains`, at joint speed
    /// `qd` and integral `xi` (0 without one), and xi'.
    fn torque(&self, robot: &Robot, i: usize, gains: (f64, f64), qd: f64, xi: f64) -> (f64, f64);
}

/// The integrator with its preallocated state and stages, y = (q, qd, xi); xi is empty
/// for a plant without a drive integral.
pub struct Ros2 {
    pub y: [DVector<f64>; 3],
    stage: [DVector<f64>; 3],
    k1: [DVector<f64>; 3],
    k2: [DVector<f64>; 3],
    /// The net torque tau - tau_f(qd) at a stage.
    net: DVector<f64>,
    /// The diagonals of Kp and Ki.
    kp: DVector<f64>,
    ki: DVector<f64>,
    /// The right-hand side, then the solution, of the n x n solve in W.
    rhs: DVector<f64>,
    /// Kp + D_f(qd) of every joint at a stage.
    damping: DVector<f64>,
    w: DriveSystem,
}

/// W's n x n block M + g dt (Kp + D_f) + g^2 dt^2 Ki, factorized, with the state and
/// substep it was formed at.
struct DriveSystem {
    mass: DMatrix<f64>,
    /// Where `mass` was computed; NaN once it is stale.
    mass_at: DVector<f64>,
    factor: Factor,
    /// The substep and the joints' damping Kp + D_f the factor is for (dt NaN: none).
    dt: f64,
    damping: DVector<f64>,
}

/// The Cholesky factor, or its storage while there is none (no allocation either way).
enum Factor {
    Storage(DMatrix<f64>),
    Cholesky(Cholesky<f64, Dyn>),
}

impl DriveSystem {
    /// Forgets M and the factor.
    fn invalidate(&mut self) {
        self.mass_at.fill(f64::NAN);
        self.dt = f64::NAN;
    }

    /// Computes M at `q` unless the M at hand is from a state within REFACTOR_MOTION.
    fn update_mass(&mut self, robot: &Robot, ws: &mut Workspace, q: &DVector<f64>) {
        let close = q
            .iter()
            .zip(&self.mass_at)
            .all(|(a, b)| (a - b).abs() <= REFACTOR_MOTION);
        if !close {
            self.mass.copy_from(crba(robot, ws, q.as_slice()));
            self.mass_at.copy_from(q);
            self.dt = f64::NAN;
        }
    }

    /// Whether the loop is stiff at step `dt`: g dt (Kp + D_f)_i / M_ii > 1 for some
    /// joint, so that the step damps the response instead of following it.
    fn is_stiff(&self, dt: f64, damping: &DVector<f64>) -> bool {
        (0..damping.len()).any(|i| ROS2_GAMMA * dt * damping[i] > self.mass[(i, i)])
    }

    /// Whether the factor serves a step of `dt` with the joints' damping `damping`.
    fn serves(&self, dt: f64, damping: &DVector<f64>) -> bool {
        matches!(self.factor, Factor::Cholesky(_))
            && (dt - self.dt).abs() <= 1e-9 * self.dt
            && damping
                .iter()
                .zip(&self.damping)
                .all(|(a, b)| (a - b).abs() <= REFACTOR_DAMPING * b.abs())
    }

    /// Factorizes W with the M at hand for substep `dt`; None if it is not positive
    /// definite (the state or the input is not finite).
    fn form(&mut self, dt: f64, damping: &DVector<f64>, ki: &DVector<f64>) -> Option<()> {
        let gh = ROS2_GAMMA * dt;
        let mut system = match std::mem::replace(&mut self.factor, Factor::Storage(DMatrix::zeros(0, 0))) {
            Factor::Storage(matrix) => matrix,
            Factor::Cholesky(factor) => factor.unpack_dirty(),
        };
        system.copy_from(&self.mass);
        for i in 0..damping.len() {
            system[(i, i)] += gh * damping[i] + gh * gh * ki[i];
        }
        // Factorized in place; on failure the storage is kept for the next try.
        let n = damping.len();
        match Cholesky::new(system) {
            Some(factor) => {
                self.factor = Factor::Cholesky(factor);
                self.dt = dt;
                self.damping.copy_from(damping);
                Some(())
            }
            None => {
                self.factor = Factor::Storage(DMatrix::zeros(n, n));
                self.invalidate();
                None
            }
        }
    }

    /// Solves W k = r in place (r given in k), W = I - g dt J with the fast-loop
    /// Jacobian at W's state: (M + g dt D + g^2 dt^2 Ki) k_qd = M r_qd + g dt Ki r_xi,
    /// k_xi = r_xi - g dt k_qd, k_q = r_q + g dt k_qd (no xi: k_qd = W^-1 M r_qd).
    fn solve(&self, k: &mut [DVector<f64>; 3], ki: &DVector<f64>, rhs: &mut DVector<f64>) {
        let Factor::Cholesky(factor) = &self.factor else {
            unreachable!("W is formed before it is solved with")
        };
        let gh = ROS2_GAMMA * self.dt;
        rhs.gemv(1.0, &self.mass, &k[1], 0.0);
        let integral = !k[2].is_empty();
        if integral {
            for i in 0..rhs.len() {
                rhs[i] += gh * ki[i] * k[2][i];
            }
        }
        factor.solve_mut(rhs);
        k[1].copy_from(rhs);
        if integral {
            k[2].axpy(-gh, rhs, 1.0);
        }
        k[0].axpy(gh, rhs, 1.0);
    }
}

/// Where a communication step's internal steps start and end, and what bounds them.
pub struct StepControl {
    pub tolerance: f64,
    pub max_step: f64,
    /// The substep of fixed steps (tolerance 0).
    pub fixed_step: f64,
    /// The internal step proposed at the start; on success, the one the next
    /// communication step should start with (unchanged if no step told).
    pub next_substep: f64,
}

impl StepControl {
    /// The control of a communication step `h` of `plant`, from the unit's values of its
    /// `tolerance` and `next_substep`.
    pub fn of(
        plant: &PlantState,
        v: &Values,
        tolerance: usize,
        next_substep: usize,
        h: f64,
    ) -> Result<Self, String> {
        // L-stable: no friction limit on the substep.
        let (_, fixed_step) = plant.substeps(v, h, f64::INFINITY)?;
        Ok(StepControl {
            tolerance: v.reals[tolerance],
            max_step: v.reals[plant.max_step],
            fixed_step,
            next_substep: v.reals[next_substep],
        })
    }
}

impl Ros2 {
    /// Sets `y` to the values at `parts` (q, qd and, with an integral, xi).
    pub fn load(&mut self, v: &Values, parts: &[Range<usize>]) {
        for (y, range) in self.y.iter_mut().zip(parts) {
            y.copy_from_slice(&v.reals[range.clone()]);
        }
    }

    /// Writes `y` back to the values at `parts`.
    pub fn store(&self, v: &mut Values, parts: &[Range<usize>]) {
        for (y, range) in self.y.iter().zip(parts) {
            v.reals[range.clone()].copy_from_slice(y.as_slice());
        }
    }

    /// For `n` joints, with a drive integral xi or without.
    pub fn new(n: usize, integral: bool) -> Self {
        let vector = || DVector::zeros(n);
        let parts = || [vector(), vector(), DVector::zeros(if integral { n } else { 0 })];
        Ros2 {
            y: parts(),
            stage: parts(),
            k1: parts(),
            k2: parts(),
            net: vector(),
            kp: vector(),
            ki: vector(),
            rhs: vector(),
            damping: vector(),
            w: DriveSystem {
                mass: DMatrix::zeros(n, n),
                mass_at: DVector::from_element(n, f64::NAN),
                factor: Factor::Storage(DMatrix::zeros(n, n)),
                dt: f64::NAN,
                damping: vector(),
            },
        }
    }

    /// Advances `y` by the communication step `h` from `time`, with the forces held as
    /// `forces` gives them. On error `y` is left as it was before the failed internal step.
    pub fn step(
        &mut self,
        robot: &Robot,
        ws: &mut Workspace,
        forces: &dyn JointForces,
        control: &mut StepControl,
        time: f64,
        h: f64,
    ) -> Result<(), String> {
        let tolerance = control.tolerance;
        let max_step = control.max_step;
        let mut proposal = if tolerance > 0.0 {
            control.next_substep.min(max_step)
        } else {
            control.fixed_step
        };
        for i in 0..robot.dof() {
            (self.kp[i], self.ki[i]) = forces.gains(i);
        }
        // W is formed afresh every communication step: the step depends on the values only.
        self.w.invalidate();
        let (mut elapsed, mut attempts, mut rejected) = (0.0, 0, false);
        // The input jumps at every communication point: the next one starts with the step
        // that followed the first step taken here.
        let mut next_start = None;
        while elapsed < h {
            attempts += 1;
            if attempts > MAX_SUBSTEPS {
                return Err(format!(
                    "a step of {h} s took more than {MAX_SUBSTEPS} internal steps at t = {}: loosen the tolerance ({tolerance:e}) or shorten the communication step",
                    time + elapsed
                ));
            }
            for (i, joint) in robot.joints.iter().enumerate() {
                self.damping[i] = self.kp[i] + joint.drive.friction_slope(self.y[1][i]);
            }
            self.w.update_mass(robot, ws, &self.y[0]);
            // The rest of the communication step in equal pieces of at most the proposal.
            let rest = h - elapsed;
            let longest = if elapsed == 0.0 && tolerance > 0.0 && self.w.is_stiff(proposal, &self.damping) {
                proposal.min(FIRST_STEP * h)
            } else {
                proposal
            };
            let dt = rest / (rest / longest - 1e-9).ceil().max(1.0);
            if dt.is_nan() || dt <= 1e-12 * h {
                return Err(format!(
                    "the internal step fell to {dt:e} s at t = {} (the state or the input is not finite, or the tolerance {tolerance:e} is too tight)",
                    time + elapsed
                ));
            }
            if !self.w.serves(dt, &self.damping) && self.w.form(dt, &self.damping, &self.ki).is_none() {
                // The values are untouched until the step succeeds.
                return Err(format!(
                    "the system matrix M + g h (Kp + D_f) + g^2 h^2 Ki is not positive definite at t = {} (the state or the input is not finite)",
                    time + elapsed
                ));
            }
            // Stage 1: W k1 = f(y).
            self.slope(robot, ws, forces, false);
            self.w.solve(&mut self.k1, &self.ki, &mut self.rhs);
            // Stage 2: W k2 = f(y + dt k1) - 2 k1.
            for p in 0..3 {
                self.stage[p].copy_from(&self.y[p]);
                self.stage[p].axpy(dt, &self.k1[p], 1.0);
            }
            self.slope(robot, ws, forces, true);
            for p in 0..3 {
                self.k2[p].axpy(-2.0, &self.k1[p], 1.0);
            }
            self.w.solve(&mut self.k2, &self.ki, &mut self.rhs);
            // The candidate y + dt (3/2 k1 + 1/2 k2) in `stage`, the error estimate in k1.
            for p in 0..3 {
                self.stage[p].copy_from(&self.y[p]);
                self.stage[p].axpy(1.5 * dt, &self.k1[p], 1.0);
                self.stage[p].axpy(0.5 * dt, &self.k2[p], 1.0);
            }
            let error = if tolerance > 0.0 {
                for p in 0..3 {
                    self.k1[p].axpy(0.5 * dt, &self.k2[p], 0.5 * dt);
                }
                self.w.solve(&mut self.k1, &self.ki, &mut self.rhs);
                let error = self.scaled_error(tolerance);
                // Right after the input jumped or a rejection, the stiff transient, which
                // the step damps, can still dominate the estimate, and more so the shorter
                // the step: filtered once more (Hairer & Wanner's RADAU5 does the same).
                if error > 1.0 && (elapsed == 0.0 || rejected) {
                    self.w.solve(&mut self.k1, &self.ki, &mut self.rhs);
                    self.scaled_error(tolerance)
                } else {
                    error
                }
            } else {
                0.0
            };
            if error <= 1.0 {
                std::mem::swap(&mut self.y, &mut self.stage);
                elapsed = if dt == rest { h } else { elapsed + dt };
            }
            if tolerance > 0.0 {
                // Not longer after a rejection, as the error may be growing.
                let growth = if error <= 1.0 && !rejected { 5.0 } else { 1.0 };
                let factor = (0.9 / error.sqrt()).clamp(0.2, growth);
                proposal = (dt * factor).min(max_step);
                rejected = error > 1.0;
                if !rejected && next_start.is_none() {
                    next_start = Some(proposal);
                }
            }
        }
        if let Some(proposal) = next_start {
            control.next_substep = proposal;
        }
        Ok(())
    }

    /// f(y) (or f at the stage) = (qd, M^-1 (tau - tau_f(qd) - C qd - g), xi'), into k1 (k2).
    fn slope(&mut self, robot: &Robot, ws: &mut Workspace, forces: &dyn JointForces, at_stage: bool) {
        let y = if at_stage { &self.stage } else { &self.y };
        let k = if at_stage { &mut self.k2 } else { &mut self.k1 };
        let integral = !y[2].is_empty();
        for i in 0..robot.dof() {
            let xi = if integral { y[2][i] } else { 0.0 };
            let (net, xi_rate) = forces.torque(robot, i, (self.kp[i], self.ki[i]), y[1][i], xi);
            self.net[i] = net;
            if integral {
                k[2][i] = xi_rate;
            }
        }
        let qdd = aba(robot, ws, y[0].as_slice(), y[1].as_slice(), self.net.as_slice());
        k[0].copy_from(&y[1]);
        k[1].copy_from(qdd);
    }

    /// RMS over y of the filtered error estimate (in `k1`) against
    /// tolerance (1 + max(|y_i|, |y_new_i|)), y in `y` and the candidate in `stage`.
    fn scaled_error(&self, tolerance: f64) -> f64 {
        let mut sum = 0.0;
        for p in 0..3 {
            for ((e, y), y_new) in self.k1[p].iter().zip(&self.y[p]).zip(&self.stage[p]) {
                let scale = tolerance * (1.0 + y.abs().max(y_new.abs()));
                sum += (e / scale).powi(2);
            }
        }
        let count: usize = self.y.iter().map(|part| part.len()).sum();
        (sum / count as f64).sqrt()
    }
}
