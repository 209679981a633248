use super::pi_gains::PiGains;
use super::plant_state::PlantState;
use super::rosenbrock::{JointForces, Ros2, StepControl};
use super::torque_limit::TorqueLimit;
use super::{Log, Unit};
use crate::contract::signals::{
    DRIVE_TAU, LIMIT_DRIVE_TORQUE, MAX_ROS2_STEP, NEXT_SUBSTEP, TOLERANCE, V_ERR, VD, XI,
};
use crate::contract::{LoopParameters, TableBuilder, Values, VariableTable};
use crate::model::Robot;
use crate::workspace::Workspace;
use std::ops::Range;

/// The default local error tolerance of an internal step.
const DEFAULT_TOLERANCE: f64 = 1e-4;
/// The default longest internal step: the shipped systems' communication step.
const DEFAULT_MAX_STEP: f64 = 1e-3;

/// The manipulator with its joint velocity PI drive inside, so that drive gains far
/// past the co-simulation step limit can run: input vd, state (q, qd, xi),
///   (M + diag(armature)) qdd + C qd + g + tau_f(qd) = tau,
///   tau = Kp (vd - qd) + Ki xi, xi' = vd - qd,
/// Kp, Ki diagonal (per joint). With `limit_torque`, tau is clipped to +-tau_max and
/// xi stops integrating in the direction that deepens the saturation, as in PiDrive.
/// The drive makes the system stiff (eigenvalues ~ -lambda(M^-1 Kp)), so it is
/// integrated with the error-controlled ROS2 steps of [`super::rosenbrock`], whose W holds
/// the drive's Kp and Ki and the friction's damping, so that every drive mode is damped
/// correctly whatever gamma. vd is held over the communication step.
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
    integrator: Ros2,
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
            integrator: Ros2::new(n, true),
        }
    }
}

/// The PI drive's torque on each joint: Kp (vd - qd) + Ki xi, limited, with xi' = vd - qd
/// unless that winds the integral up.
struct PiTorque<'a> {
    vd: &'a [f64],
    gains: &'a PiGains,
    limit: &'a TorqueLimit,
    values: &'a Values,
}

impl JointForces for PiTorque<'_> {
    fn gains(&self, i: usize) -> (f64, f64) {
        self.gains.gains(self.values, i)
    }

    fn torque(&self, robot: &Robot, i: usize, (kp, ki): (f64, f64), qd: f64, xi: f64) -> (f64, f64) {
        let v_err = self.vd[i] - qd;
        let raw = kp * v_err + ki * xi;
        let net = self.limit.apply(self.values, i, raw) - robot.joints[i].drive.friction(qd);
        let xi_rate = if self.limit.winds_up(self.values, i, raw, v_err) {
            0.0
        } else {
            v_err
        };
        (net, xi_rate)
    }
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

    fn apply_parameters(&mut self, v: &Values) -> Result<(), String> {
        self.plant.apply(&mut self.robot, v);
        Ok(())
    }

    fn initialize(&mut self, v: &mut Values, time: f64, log: &mut dyn Log) -> Result<(), String> {
        self.plant.initialize(&mut self.robot, v, time, log);
        self.gains.start_integral(v, &self.xi);
        self.update_outputs(v, time, log);
        Ok(())
    }

    fn update_outputs(&mut self, v: &mut Values, _time: f64, _log: &mut dyn Log) {
        for i in 0..self.robot.dof() {
            let error = v.reals[self.vd.start + i] - v.reals[self.plant.qd.start + i];
            v.reals[self.v_err.start + i] = error;
            v.reals[self.tau.start + i] = self.plant.limit.apply(v, i, self.demand(v, i));
        }
    }

    fn do_step(&mut self, v: &mut Values, time: f64, h: f64, log: &mut dyn Log) -> Result<(), String> {
        self.plant.limit.watch(v, |v, i| self.demand(v, i), time, log);
        let mut control = StepControl::of(&self.plant, v, self.tolerance, self.next_substep, h)?;
        let state = [self.plant.q.clone(), self.plant.qd.clone(), self.xi.clone()];
        self.integrator.load(v, &state);
        let forces = PiTorque {
            vd: &v.reals[self.vd.clone()],
            gains: &self.gains,
            limit: &self.plant.limit,
            values: v,
        };
        self.integrator
            .step(&self.robot, &mut self.ws, &forces, &mut control, time, h)?;
        v.reals[self.next_substep] = control.next_substep;
        self.integrator.store(v, &state);
        self.plant.finish_step(&self.robot, v, time, h, log)?;
        self.update_outputs(v, time + h, log);
        Ok(())
    }
}
