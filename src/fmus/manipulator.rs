use super::plant_state::PlantState;
use super::rosenbrock::{JointForces, Ros2, StepControl};
use super::{Log, Unit};
use crate::contract::signals::{
    FRICTION_SUBSTEP, LIMIT_INPUT_TORQUE, MAX_RK4_STEP, NEXT_SUBSTEP, TAU, TOLERANCE,
};
use crate::contract::{LoopParameters, Signal, TableBuilder, Values, VariableTable};
use crate::decompositions::{NotConverged, symmetric_eigenvalues};
use crate::dynamics::{aba, crba};
use crate::model::Robot;
use crate::workspace::Workspace;
use nalgebra::{DMatrix, DVector};
use std::ops::Range;

/// The manipulator plant (M(q) + diag(armature)) qdd + C(q, qd) qd + g(q) + tau_f(qd) = tau,
/// with qdd from ABA, the friction tau_f of the drive trains, and the torque held over
/// each communication step (zero-order hold; clipped to +-tau_max with
/// `limit_torque`). Friction is a damper of up to D_f = viscous + coulomb / coulomb_width
/// per joint (at rest). Where RK4 damps it at `max_step` (default 1 ms), the plant
/// integrates with the classical 4th-order Runge-Kutta method on substeps of at most
/// `max_step`: local error O(dt^5), global O(dt^4). RK4 is stable for dt lambda < 2.78
/// on the real axis, so that takes max_step < 1.39 / lambda_max(M(q)^-1 D_f) (half the
/// limit: M varies along the motion), with q at the last parameter change. Where the
/// friction is stiffer (light joints with URDF damping), RK4 would need hundreds of
/// substeps per millisecond; there the plant takes the error-controlled, L-stable ROS2
/// steps of [`super::rosenbrock`] (`tolerance`, default 2e-6), with the friction's
/// damping in W, as the DrivenManipulator does with its drive.
pub struct Manipulator {
    table: VariableTable,
    robot: Robot,
    ws: Workspace,
    tau: Range<usize>,
    plant: PlantState,
    stages: RungeKutta,
    /// The largest RK4 substep the friction allows (s); infinite without friction. A value
    /// of the FMU's state, so that a restored state steps as the run it was saved from.
    friction_substep: usize,
    tolerance: usize,
    next_substep: usize,
    stiff: Ros2,
}

/// Preallocated Runge-Kutta stages: slopes of q (= qd) and of qd (= qdd).
struct RungeKutta {
    q: DVector<f64>,
    qd: DVector<f64>,
    /// The torque applied over the step.
    tau: DVector<f64>,
    /// tau - tau_f(qd) at a stage.
    net: DVector<f64>,
    dq: [DVector<f64>; 4],
    dqd: [DVector<f64>; 4],
}

impl Manipulator {
    pub fn new(robot: Robot, defaults: &LoopParameters) -> Self {
        let n = robot.dof();
        let mut t = TableBuilder::new(Some(&robot), None);
        let tau = t.zeros(&TAU.input());
        let plant = PlantState::declare(&mut t, defaults, &LIMIT_INPUT_TORQUE, &MAX_RK4_STEP, 1e-3);
        let tolerance = t.real(&STIFF_TOLERANCE, DEFAULT_TOLERANCE);
        let next_substep = t.real(&NEXT_SUBSTEP, 1e-3);
        let friction_substep = t.reals(&FRICTION_SUBSTEP, |_| f64::INFINITY);
        t.allow_infinity(&friction_substep);
        let friction_substep = friction_substep.start;
        let table = t.finish();
        let zeros = || DVector::zeros(n);
        let stages = RungeKutta {
            q: zeros(),
            qd: zeros(),
            tau: zeros(),
            net: zeros(),
            dq: std::array::from_fn(|_| zeros()),
            dqd: std::array::from_fn(|_| zeros()),
        };
        let ws = Workspace::new(&robot);
        Manipulator {
            table,
            robot,
            ws,
            tau,
            plant,
            stages,
            friction_substep,
            tolerance,
            next_substep,
            stiff: Ros2::new(n, false),
        }
    }
}

/// The local error tolerance of a ROS2 step where the friction is stiff: the loops of the
/// friction-stiff arms of BENCHMARKS.md keep q within 1e-6 rad of a Radau plant's at it.
const DEFAULT_TOLERANCE: f64 = 2e-6;
const STIFF_TOLERANCE: Signal = TOLERANCE.described(
    "local error tolerance of an internal ROS2 step, taken where the friction is too stiff for RK4 at max_step, relative to 1 + |y| (0: fixed steps of max_step)",
);

/// The torque held over the step, against the friction: no drive, no integral.
struct HeldTorque<'a>(&'a DVector<f64>);

impl JointForces for HeldTorque<'_> {
    fn gains(&self, _i: usize) -> (f64, f64) {
        (0.0, 0.0)
    }

    fn torque(&self, robot: &Robot, i: usize, _gains: (f64, f64), qd: f64, _xi: f64) -> (f64, f64) {
        (self.0[i] - robot.joints[i].drive.friction(qd), 0.0)
    }
}

/// Half of RK4's real-axis stability limit dt lambda < 2.785.
pub const RK4_FRICTION_MARGIN: f64 = 1.39;

/// The substep below which RK4 damps the friction modes at q: 1.39 / lambda_max(M^-1 D_f).
pub fn friction_substep(robot: &Robot, ws: &mut Workspace, q: &[f64]) -> Result<f64, NotConverged> {
    let n = robot.dof();
    let Some(factor) = crba(robot, ws, q).clone().cholesky() else {
        return Ok(f64::INFINITY);
    };
    // lambda(M^-1 D) = lambda(L^-1 D L^-T) with M = L L^T.
    let damping = DMatrix::from_diagonal(&DVector::from_iterator(
        n,
        robot.joints.iter().map(|j| j.drive.peak_friction_slope()),
    ));
    let l = factor.l();
    let Some(l_inverse) = l.try_inverse() else {
        return Ok(f64::INFINITY);
    };
    let fastest = symmetric_eigenvalues(&(&l_inverse * damping * l_inverse.transpose()))?.max();
    Ok(if fastest > 0.0 {
        RK4_FRICTION_MARGIN / fastest
    } else {
        f64::INFINITY
    })
}

impl Unit for Manipulator {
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
        // Only a crafted FMU state can hold another value.
        let substep = v.reals[self.friction_substep];
        if substep.is_nan() || substep <= 0.0 {
            return Err(format!(
                "friction_substep = {substep} must be > 0 (inf: no friction)"
            ));
        }
        self.plant.check(v)
    }

    /// The substep at the start q (an eigendecomposition, once).
    fn initialize(&mut self, v: &mut Values, time: f64, log: &mut dyn Log) -> Result<(), String> {
        self.plant.initialize(&mut self.robot, v, time, log);
        self.apply_parameters(v)?;
        let q = v.reals[self.plant.q.clone()].to_vec();
        v.reals[self.friction_substep] = friction_substep(&self.robot, &mut self.ws, &q)
            .map_err(|error| format!("the RK4 substep that damps the friction at q = {q:?}: {error}"))?;
        Ok(())
    }

    /// At initialization and restore: the robot follows the parameters (a restored state
    /// keeps its own friction substep).
    fn apply_parameters(&mut self, v: &Values) -> Result<(), String> {
        self.plant.apply(&mut self.robot, v);
        Ok(())
    }

    fn update_outputs(&mut self, _values: &mut Values, _time: f64, _log: &mut dyn Log) {}

    fn do_step(&mut self, v: &mut Values, time: f64, h: f64, log: &mut dyn Log) -> Result<(), String> {
        let tau = self.tau.start;
        self.plant.limit.watch(v, |v, i| v.reals[tau + i], time, log);
        for i in 0..self.stages.tau.len() {
            self.stages.tau[i] = self.plant.limit.apply(v, i, v.reals[tau + i]);
        }
        if v.reals[self.friction_substep] >= v.reals[self.plant.max_step] {
            self.runge_kutta(v, h)?;
        } else {
            self.rosenbrock(v, time, h)?;
        }
        self.plant.finish_step(&self.robot, v, time, h, log)
    }
}

impl Manipulator {
    /// RK4 substeps of at most max_step, with the torque in `stages.tau`.
    fn runge_kutta(&mut self, v: &mut Values, h: f64) -> Result<(), String> {
        let (substeps, dt) = self.plant.substeps(v, h, v.reals[self.friction_substep])?;
        let (robot, ws, plant) = (&self.robot, &mut self.ws, &self.plant);
        let s = &mut self.stages;
        for _ in 0..substeps {
            let q = &v.reals[plant.q.clone()];
            let qd = &v.reals[plant.qd.clone()];
            for k in 0..4 {
                // Stage k evaluates at y + c_k dt * slope_{k-1}, c = (0, 1/2, 1/2, 1).
                let c = [0.0, 0.5, 0.5, 1.0][k] * dt;
                for i in 0..q.len() {
                    let (dq, dqd) = if k == 0 {
                        (0.0, 0.0)
                    } else {
                        (s.dq[k - 1][i], s.dqd[k - 1][i])
                    };
                    s.q[i] = q[i] + c * dq;
                    s.qd[i] = qd[i] + c * dqd;
                }
                s.dq[k].copy_from(&s.qd);
                for (i, joint) in robot.joints.iter().enumerate() {
                    s.net[i] = s.tau[i] - joint.drive.friction(s.qd[i]);
                }
                let qdd = aba(robot, ws, s.q.as_slice(), s.qd.as_slice(), s.net.as_slice());
                s.dqd[k].copy_from(qdd);
            }
            let weight = dt / 6.0;
            for i in 0..s.q.len() {
                let dq = s.dq[0][i] + 2.0 * (s.dq[1][i] + s.dq[2][i]) + s.dq[3][i];
                let dqd = s.dqd[0][i] + 2.0 * (s.dqd[1][i] + s.dqd[2][i]) + s.dqd[3][i];
                v.reals[plant.q.start + i] += weight * dq;
                v.reals[plant.qd.start + i] += weight * dqd;
            }
        }
        Ok(())
    }

    /// ROS2 steps with the friction's damping in W, with the torque in `stages.tau`.
    fn rosenbrock(&mut self, v: &mut Values, time: f64, h: f64) -> Result<(), String> {
        let mut control = StepControl::of(&self.plant, v, self.tolerance, self.next_substep, h)?;
        let state = [self.plant.q.clone(), self.plant.qd.clone()];
        self.stiff.load(v, &state);
        let forces = HeldTorque(&self.stages.tau);
        self.stiff
            .step(&self.robot, &mut self.ws, &forces, &mut control, time, h)?;
        v.reals[self.next_substep] = control.next_substep;
        self.stiff.store(v, &state);
        Ok(())
    }
}
