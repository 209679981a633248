//! The drive's torque limit, shared by the units that produce or apply a joint
//! torque: `tau_max[i]` (from the drive train, else the URDF effort), the switch
//! `limit_torque`, and a once-per-excursion warning when a torque goes past its
//! limit, whether or not the limit is applied.

use super::Log;
use crate::contract::signals::{OVER_TAU_MAX, TAU_MAX};
use crate::contract::{Quantity, Signal, TableBuilder, Values, joint_unit};
use std::ops::Range;

pub struct TorqueLimit {
    tau_max: Range<usize>,
    limit_torque: usize,
    /// Per joint: its torque is past tau_max (reported once until it comes back).
    over_limit: Range<usize>,
    /// Joint names and torque units, for the warnings.
    joints: Vec<(String, &'static str)>,
}

impl TorqueLimit {
    /// `switch` is the unit's `limit_torque`, described with what it does there.
    pub fn declare(t: &mut TableBuilder, switch: &Signal) -> Self {
        let robot = t.robot();
        let limit_torque = t.boolean(switch, false);
        let tau_max = t.reals(&TAU_MAX, |i| robot.joints[i].drive.torque_limit);
        t.allow_infinity(&tau_max);
        TorqueLimit {
            tau_max,
            limit_torque,
            over_limit: t.booleans(&OVER_TAU_MAX, false),
            joints: (0..robot.dof())
                .map(|i| {
                    (
                        robot.joints[i].name.clone(),
                        joint_unit(robot, i, Quantity::Effort),
                    )
                })
                .collect(),
        }
    }

    pub fn check(&self, v: &Values) -> Result<(), String> {
        for (i, vr) in self.tau_max.clone().enumerate() {
            let max = v.reals[vr];
            if max.is_nan() || max <= 0.0 {
                return Err(format!(
                    "tau_max[{}] = {max} must be > 0 (INF for no limit)",
                    i + 1
                ));
            }
        }
        Ok(())
    }

    #[inline]
    pub fn is_on(&self, v: &Values) -> bool {
        v.booleans[self.limit_torque]
    }

    #[inline]
    pub fn max(&self, v: &Values, i: usize) -> f64 {
        v.reals[self.tau_max.start + i]
    }

    /// The torque of joint i the drive gives for the demand `raw`.
    #[inline]
    pub fn apply(&self, v: &Values, i: usize, raw: f64) -> f64 {
        if self.is_on(v) {
            let max = self.max(v, i);
            raw.clamp(-max, max)
        } else {
            raw
        }
    }

    /// Whether integrating the velocity error `v_err` would deepen a saturation of
    /// the PI demand `raw` (anti-windup by conditional integration).
    #[inline]
    pub fn winds_up(&self, v: &Values, i: usize, raw: f64, v_err: f64) -> bool {
        self.is_on(v) && raw.abs() > self.max(v, i) && raw * v_err > 0.0
    }

    /// Warns once per excursion when the demand `raw(i)` of a joint is past tau_max.
    pub fn watch(&self, v: &mut Values, raw: impl Fn(&Values, usize) -> f64, time: f64, log: &mut dyn Log) {
        let on = self.is_on(v);
        for (i, (joint, unit)) in self.joints.iter().enumerate() {
            let (tau, max) = (raw(v, i), self.max(v, i));
            let over = tau.abs() > max;
            let flag = &mut v.booleans[self.over_limit.start + i];
            if over && !*flag {
                let action = if on {
                    "clipped to tau_max"
                } else {
                    "applied in full: limit_torque is off"
                };
                log.warning(format_args!(
                    "joint '{joint}': torque demand tau[{}] = {tau:.6} {unit} exceeds tau_max = {max} {unit} at t = {time} ({action})",
                    i + 1
                ));
            }
            *flag = over;
        }
    }
}
