use super::pi_gains::PiGains;
use super::plant_state::{MAX_SUBSTEPS, PlantState};
use super::torque_limit::TorqueLimit;
use super::{Log, Unit};
use crate::contract::signals::{
    DRIVE_TAU, LIMIT_DRIVE_TORQUE, MAX_ROS2_STEP, NEXT_SUBSTEP, TOLERANCE, V_ERR, VD, XI,
};
use crate::contract::{LoopParameters, TableBuilder, Values, VariableTable};
use crate::dynamics::{aba, crba};
use crate::model::Robot;
use crate::workspace::Workspace;
use nalgebra::{Cholesky, DMatrix, DVector, Dyn};
use std::ops::Range;

/// gamma of the ROS2 method: 1 + 1/sqrt(2) makes it L-stable.
const ROS2_GAMMA: f64 = 1.0 + std::f64::consts::FRAC_1_SQRT_2;
/// The default local error tolerance of an internal step.
const DEFAULT_TOLERANCE: f64 = 1e-4;
/// The default longest internal step: the shipped systems' communication step.
const DEFAULT_MAX_STEP: f64 = 1e-3;
/// The first internal step after a communication point, at most this fraction of the
/// communication step. vd jumps there, and the drive's stiff response to the jump meets
/// M(q) at the second stage's q, not at W's: an error of order (joint motion in the step)
/// x (jump) that the embedded estimate shares and so does not see. A short first step keeps
/// it at what fixed steps of a tenth of the communication step have.
const FIRST_STEP: f64 = 0.1;
/// W is formed again once a joint has moved this far (rad or m) since it was formed:
/// M(q) then differs by about this fraction, well inside what the W-method tolerates.
const REFACTOR_MOTION: f64 = 1e-2;
/// ... or a joint's damping Kp + D_f has changed by this fraction (friction near qd = 0).
const REFACTOR_DAMPING: f64 = 0.1;

/// The manipulator with its joint velocity PI drive inside, so that drive gains far
/// past the co-simulation step limit can run: input vd, state (q, qd, xi),
///   (M + diag(armature)) qdd + C qd + g + tau_f(qd) = tau,
///   tau = Kp (vd - qd) + Ki xi, xi' = vd - qd,
/// Kp, Ki diagonal (per joint). With `limit_torque`, tau is clipped to +-tau_max and
/// xi stops integrating in the direction that deepens the saturation, as in PiDrive.
/// The drive makes the system stiff (eigenvalues ~ -lambda(M^-1 Kp)), so it is
/// integrated with the two-stage Rosenbrock-W method ROS2 (Verwer et al. 1999):
/// L-stable, second order for any Jacobian approximation. Its W uses the Jacobian of
/// the fast loop, J = [[0, I, 0], [0, -M^-1 (Kp + D_f), M^-1 Ki], [0, -I, 0]] with the
/// friction's damping D_f = d tau_f / d qd, so every drive mode is damped correctly
/// whatever gamma; the slow C and g terms go explicit. vd is held over the
/// communication step.
///
/// The internal steps are error-controlled: y + dt k1 (linearly implicit Euler) is the
/// embedded first-order solution, and the estimate dt/2 (k1 + k2) of the local error is
/// filtered through W^-1 (Shampine), so that the drive's stiff modes, which both methods
/// damp, do not shrink the step. A step with RMS(err_i / (tol (1 + |y_i|))) <= 1 is
/// taken, and the next is dt 0.9 / sqrt(err), within [0.2, 5] dt and max_step; the steps
/// split the rest of the communication step evenly, so that a settled step size keeps
/// one W. Where the drive is stiff at the proposed step, the first step after a
/// communication point is at most FIRST_STEP of it (see there). Being a W-method, ROS2 is
/// second order with a W formed at an earlier state: W (with M and the friction's damping)
/// is formed at the start of every communication step and again only when dt changes or
/// the state has moved so far that M or D_f have changed by more than about 1 % or 10 %.
/// `tolerance` = 0 takes fixed steps of max_step.
pub struct DrivenManipulator {
    table: VariableTable,
    robot: Robot,
    ws: Workspace,
    vd: Range<usize>,
    tau: Range<usize>,
    v_err: Range<usize>,
    xi: Range<usize>,
    gains: PiGains,
    plant: PlantState,
    tolerance: usize,
    /// The internal step size the next communication step starts with.
    next_substep: usize,
    scratch: Scratch,
}

/// Preallocated state and stage vectors, y = (q, qd, xi).
struct Scratch {
    y: [DVector<f64>; 3],
    stage: [DVector<f64>; 3],
    k1: [DVector<f64>; 3],
    k2: [DVector<f64>; 3],
    vd: DVector<f64>,
    /// The net torque tau - tau_f(qd) at a stage.
    tau: DVector<f64>,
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

    /// Whether the drive is stiff at step `dt`: g dt (Kp + D_f)_i / M_ii > 1 for some
    /// joint, so that the step damps the drive's response instead of following it.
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
    /// definite (the state or vd is not finite).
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
    /// k_xi = r_xi - g dt k_qd, k_q = r_q + g dt k_qd.
    fn solve(&self, k: &mut [DVector<f64>; 3], ki: &DVector<f64>, rhs: &mut DVector<f64>) {
        let Factor::Cholesky(factor) = &self.factor else {
            unreachable!("W is formed before it is solved with")
        };
        let gh = ROS2_GAMMA * self.dt;
        rhs.gemv(1.0, &self.mass, &k[1], 0.0);
        for i in 0..rhs.len() {
            rhs[i] += gh * ki[i] * k[2][i];
        }
        factor.solve_mut(rhs);
        k[1].copy_from(rhs);
        k[2].axpy(-gh, rhs, 1.0);
        k[0].axpy(gh, rhs, 1.0);
    }
}

impl DrivenManipulator {
    pub fn new(robot: Robot, defaults: &LoopParameters) -> Self {
        let n = robot.dof();
        let mut t = TableBuilder::new(Some(&robot), None);
        let vd = t.zeros(&VD.input());
        let plant = PlantState::declare(
            &mut t,
            defaults,
            &LIMIT_DRIVE_TORQUE,
            &MAX_ROS2_STEP,
            DEFAULT_MAX_STEP,
        );
        let tau = t.zeros(&DRIVE_TAU);
        let v_err = t.zeros(&V_ERR);
        let xi = t.zeros(&XI);
        let gains = PiGains::declare(&mut t, &defaults.drive);
        let tolerance = t.real(&TOLERANCE, DEFAULT_TOLERANCE);
        let next_substep = t.real(&NEXT_SUBSTEP, DEFAULT_MAX_STEP);
        t.depends(&tau, &[&vd]);
        t.depends(&v_err, &[&vd]);
        let table = t.finish();
        let vector = || DVector::zeros(n);
        let triple = || [vector(), vector(), vector()];
        let scratch = Scratch {
            y: triple(),
            stage: triple(),
            k1: triple(),
            k2: triple(),
            vd: vector(),
            tau: vector(),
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
        };
        let ws = Workspace::new(&robot);
        DrivenManipulator {
            table,
            robot,
            ws,
            vd,
            tau,
            v_err,
            xi,
            gains,
            plant,
            tolerance,
            next_substep,
            scratch,
        }
    }
}

/// f(y) = (qd, M^-1 (tau - tau_f(qd) - C qd - g), xi') with tau the limited PI torque
/// Kp (vd - qd) + Ki xi and xi' = vd - qd unless that winds the integral up.
fn slope(
    robot: &Robot,
    ws: &mut Workspace,
    s: &mut Scratch,
    limit: (&TorqueLimit, &Values),
    at_stage: bool,
    out: Out,
) {
    let y = if at_stage { &s.stage } else { &s.y };
    let (limit, v) = limit;
    let k = if out == Out::K1 { &mut s.k1 } else { &mut s.k2 };
    for (i, joint) in robot.joints.iter().enumerate() {
        let v_err = s.vd[i] - y[1][i];
        let raw = s.kp[i] * v_err + s.ki[i] * y[2][i];
        s.tau[i] = limit.apply(v, i, raw) - joint.drive.friction(y[1][i]);
        k[2][i] = if limit.winds_up(v, i, raw, v_err) {
            0.0
        } else {
            v_err
        };
    }
    let qdd = aba(robot, ws, y[0].as_slice(), y[1].as_slice(), s.tau.as_slice());
    k[0].copy_from(&y[1]);
    k[1].copy_from(qdd);
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Out {
    K1,
    K2,
}

impl DrivenManipulator {
    /// The PI torque demand of joint i at the current state, before the limit.
    fn demand(&self, v: &Values, i: usize) -> f64 {
        let (kp, ki) = self.gains.gains(v, i);
        let error = v.reals[self.vd.start + i] - v.reals[self.plant.qd.start + i];
        kp * error + ki * v.reals[self.xi.start + i]
    }
}

impl Unit for DrivenManipulator {
    fn table(&self) -> &VariableTable {
        &self.table
    }

    fn check_parameters(&self, v: &Values) -> Result<(), String> {
        let tolerance = v.reals[self.tolerance];
        if !(tolerance.is_finite() && tolerance >= 0.0) {
            return Err(format!(
                "tolerance = {tolerance} must be finite and >= 0 (0: fixed steps of max_step)"
            ));
        }
        self.gains.check(v)?;
        self.plant.check(v)
    }

    fn apply_parameters(&mut self, v: &Values) {
        self.plant.apply(&mut self.robot, v);
    }

    fn initialize(&mut self, v: &mut Values, time: f64, log: &mut dyn Log) {
        self.plant.initialize(&mut self.robot, v, time, log);
        self.gains.start_integral(v, &self.xi);
        self.update_outputs(v, time, log);
    }

    fn update_outputs(&mut self, v: &mut Values, _time: f64, _log: &mut dyn Log) {
        for i in 0..self.robot.dof() {
            let error = v.reals[self.vd.start + i] - v.reals[self.plant.qd.start + i];
            v.reals[self.v_err.start + i] = error;
            v.reals[self.tau.start + i] = self.plant.limit.apply(v, i, self.demand(v, i));
        }
    }

    fn do_step(&mut self, v: &mut Values, time: f64, h: f64, log: &mut dyn Log) -> Result<(), String> {
        let n = self.robot.dof();
        self.plant.limit.watch(v, |v, i| self.demand(v, i), time, log);
        let tolerance = v.reals[self.tolerance];
        // ROS2 with the friction in W is L-stable: no friction limit on the substep.
        let (_, fixed_dt) = self.plant.substeps(v, h, f64::INFINITY)?;
        let max_step = v.reals[self.plant.max_step];
        let mut proposal = if tolerance > 0.0 {
            v.reals[self.next_substep].min(max_step)
        } else {
            fixed_dt
        };
        let s = &mut self.scratch;
        for i in 0..n {
            (s.kp[i], s.ki[i]) = self.gains.gains(v, i);
        }
        s.vd.copy_from_slice(&v.reals[self.vd.clone()]);
        for (part, range) in [self.plant.q.clone(), self.plant.qd.clone(), self.xi.clone()]
            .into_iter()
            .enumerate()
        {
            s.y[part].copy_from_slice(&v.reals[range]);
        }
        // W is formed afresh every communication step: the step depends on the values only.
        s.w.invalidate();
        let (mut elapsed, mut attempts, mut rejected) = (0.0, 0, false);
        // vd jumps at every communication point: the next one starts with the step that
        // followed the first step taken here.
        let mut next_start = None;
        while elapsed < h {
            attempts += 1;
            if attempts > MAX_SUBSTEPS {
                return Err(format!(
                    "a step of {h} s took more than {MAX_SUBSTEPS} internal steps at t = {}: loosen the tolerance ({tolerance:e}) or shorten the communication step",
                    time + elapsed
                ));
            }
            for (i, joint) in self.robot.joints.iter().enumerate() {
                s.damping[i] = s.kp[i] + joint.drive.friction_slope(s.y[1][i]);
            }
            s.w.update_mass(&self.robot, &mut self.ws, &s.y[0]);
            // The rest of the communication step in equal pieces of at most the proposal.
            let rest = h - elapsed;
            let longest = if elapsed == 0.0 && tolerance > 0.0 && s.w.is_stiff(proposal, &s.damping) {
                proposal.min(FIRST_STEP * h)
            } else {
                proposal
            };
            let dt = rest / (rest / longest - 1e-9).ceil().max(1.0);
            if dt.is_nan() || dt <= 1e-12 * h {
                return Err(format!(
                    "the internal step fell to {dt:e} s at t = {} (the state or vd is not finite, or the tolerance {tolerance:e} is too tight)",
                    time + elapsed
                ));
            }
            if !s.w.serves(dt, &s.damping) && s.w.form(dt, &s.damping, &s.ki).is_none() {
                // The values are untouched until the step succeeds.
                return Err(format!(
                    "the drive system matrix M + g h (Kp + D_f) + g^2 h^2 Ki is not positive definite at t = {} (the state or vd is not finite)",
                    time + elapsed
                ));
            }
            // Stage 1: W k1 = f(y).
            slope(
                &self.robot,
                &mut self.ws,
                s,
                (&self.plant.limit, v),
                false,
                Out::K1,
            );
            s.w.solve(&mut s.k1, &s.ki, &mut s.rhs);
            // Stage 2: W k2 = f(y + dt k1) - 2 k1.
            for p in 0..3 {
                s.stage[p].copy_from(&s.y[p]);
                s.stage[p].axpy(dt, &s.k1[p], 1.0);
            }
            slope(
                &self.robot,
                &mut self.ws,
                s,
                (&self.plant.limit, v),
                true,
                Out::K2,
            );
            for p in 0..3 {
                s.k2[p].axpy(-2.0, &s.k1[p], 1.0);
            }
            s.w.solve(&mut s.k2, &s.ki, &mut s.rhs);
            // The candidate y + dt (3/2 k1 + 1/2 k2) in `stage`, the error estimate in k1.
            for p in 0..3 {
                s.stage[p].copy_from(&s.y[p]);
                s.stage[p].axpy(1.5 * dt, &s.k1[p], 1.0);
                s.stage[p].axpy(0.5 * dt, &s.k2[p], 1.0);
            }
            let error = if tolerance > 0.0 {
                for p in 0..3 {
                    s.k1[p].axpy(0.5 * dt, &s.k2[p], 0.5 * dt);
                }
                s.w.solve(&mut s.k1, &s.ki, &mut s.rhs);
                let error = scaled_error(s, tolerance);
                // Right after vd jumped or a rejection, the drive's stiff transient, which
                // the step damps, can still dominate the estimate, and more so the shorter
                // the step: filtered once more (Hairer & Wanner's RADAU5 does the same).
                if error > 1.0 && (elapsed == 0.0 || rejected) {
                    s.w.solve(&mut s.k1, &s.ki, &mut s.rhs);
                    scaled_error(s, tolerance)
                } else {
                    error
                }
            } else {
                0.0
            };
            if error <= 1.0 {
                std::mem::swap(&mut s.y, &mut s.stage);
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
            v.reals[self.next_substep] = proposal;
        }
        for (part, range) in [self.plant.q.clone(), self.plant.qd.clone(), self.xi.clone()]
            .into_iter()
            .enumerate()
        {
            v.reals[range].copy_from_slice(s.y[part].as_slice());
        }
        self.plant.finish_step(&self.robot, v, time, h, log)?;
        self.update_outputs(v, time + h, log);
        Ok(())
    }
}

/// RMS over (q, qd, xi) of the filtered error estimate (in `k1`) against
/// tolerance (1 + max(|y_i|, |y_new_i|)), y in `y` and the candidate in `stage`.
fn scaled_error(s: &Scratch, tolerance: f64) -> f64 {
    let mut sum = 0.0;
    for p in 0..3 {
        for ((e, y), y_new) in s.k1[p].iter().zip(&s.y[p]).zip(&s.stage[p]) {
            let scale = tolerance * (1.0 + y.abs().max(y_new.abs()));
            sum += (e / scale).powi(2);
        }
    }
    (sum / (3 * s.y[0].len()) as f64).sqrt()
}
