use super::pi_gains::PiGains;
use super::torque_limit::TorqueLimit;
use super::{Log, Unit};
use crate::contract::signals::{LIMIT_TORQUE, MEASURED_QD, TAU, V_ERR, VD, XI};
use crate::contract::{DriveGains, TableBuilder, Values, VariableTable};
use crate::model::Robot;
use std::ops::Range;

/// The robot's joint velocity PI drive (the paper's eq. 22-26, per joint):
/// tau = Kp v~ + Ki xi, xi' = v~, v~ = vd - qd, Kp = diag(kp + gamma),
/// Ki = diag(ki + alpha gamma), alpha = ki / kp. Over a step the inputs are held, so
/// xi advances exactly by h v~. With `limit_torque`, tau is clipped to +-tau_max and
/// xi stops integrating in the direction that deepens the saturation (anti-windup).
pub struct PiDrive {
    table: VariableTable,
    n: usize,
    vd: Range<usize>,
    qd: Range<usize>,
    tau: Range<usize>,
    v_err: Range<usize>,
    xi: Range<usize>,
    gains: PiGains,
    limit: TorqueLimit,
}

impl PiDrive {
    pub fn new(robot: &Robot, defaults: &DriveGains) -> Self {
        let mut t = TableBuilder::new(Some(robot), None);
        let vd = t.zeros(&VD.input());
        let qd = t.zeros(&MEASURED_QD);
        let tau = t.zeros(&TAU);
        let v_err = t.zeros(&V_ERR);
        let xi = t.zeros(&XI);
        let gains = PiGains::declare(&mut t, defaults);
        let limit = TorqueLimit::declare(&mut t, &LIMIT_TORQUE);
        t.depends(&tau, &[&vd, &qd]);
        t.depends(&v_err, &[&vd, &qd]);
        PiDrive {
            table: t.finish(),
            n: robot.dof(),
            vd,
            qd,
            tau,
            v_err,
            xi,
            gains,
            limit,
        }
    }

    /// The unclipped PI torque of joint i.
    fn raw_torque(&self, v: &Values, i: usize) -> f64 {
        let (kp, ki) = self.gains.gains(v, i);
        kp * (v.reals[self.vd.start + i] - v.reals[self.qd.start + i]) + ki * v.reals[self.xi.start + i]
    }
}

impl Unit for PiDrive {
    fn table(&self) -> &VariableTable {
        &self.table
    }

    fn check_parameters(&self, v: &Values) -> Result<(), String> {
        self.gains.check(v)?;
        self.limit.check(v)
    }

    fn initialize(&mut self, values: &mut Values, time: f64, log: &mut dyn Log) -> Result<(), String> {
        self.gains.start_integral(values, &self.xi);
        self.update_outputs(values, time, log);
        Ok(())
    }

    fn update_outputs(&mut self, v: &mut Values, _time: f64, _log: &mut dyn Log) {
        for i in 0..self.n {
            let v_err = v.reals[self.vd.start + i] - v.reals[self.qd.start + i];
            let tau = self.limit.apply(v, i, self.raw_torque(v, i));
            v.reals[self.v_err.start + i] = v_err;
            v.reals[self.tau.start + i] = tau;
        }
    }

    fn do_step(&mut self, v: &mut Values, time: f64, h: f64, log: &mut dyn Log) -> Result<(), String> {
        // The torque held over this step, against its limit.
        self.limit.watch(v, |v, i| self.raw_torque(v, i), time, log);
        for i in 0..self.n {
            let v_err = v.reals[self.vd.start + i] - v.reals[self.qd.start + i];
            let raw = self.raw_torque(v, i);
            if !self.limit.winds_up(v, i, raw, v_err) {
                v.reals[self.xi.start + i] += h * v_err;
            }
        }
        self.update_outputs(v, time + h, log);
        Ok(())
    }
}
