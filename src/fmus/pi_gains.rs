//! The drive's gain parameters kp, ki, gamma per joint (the paper's eq. 24-26 with
//! diagonal gains), shared by the PiDrive and DrivenManipulator units:
//! Kp_i = kp_i + gamma_i, Ki_i = ki_i + alpha_i gamma_i with alpha_i = ki_i / kp_i.
//! Equal entries are the paper's scalar case.

use crate::contract::signals::{GAMMA, KI, KP, XI0};
use crate::contract::{DriveGains, TableBuilder, Values, pi_totals};
use std::ops::Range;

pub struct PiGains {
    kp: Range<usize>,
    ki: Range<usize>,
    gamma: Range<usize>,
    xi0: Range<usize>,
    joints: Vec<String>,
}

impl PiGains {
    pub fn declare(t: &mut TableBuilder, defaults: &DriveGains) -> Self {
        PiGains {
            kp: t.reals(&KP, |i| defaults.kp[i]),
            ki: t.reals(&KI, |i| defaults.ki[i]),
            gamma: t.reals(&GAMMA, |i| defaults.gamma[i]),
            xi0: t.reals(&XI0, |i| defaults.xi0[i]),
            joints: t.robot().joints.iter().map(|j| j.name.clone()).collect(),
        }
    }

    /// (Kp_i, Ki_i) of joint i, the diagonal entries of the gain matrices.
    #[inline]
    pub fn gains(&self, v: &Values, i: usize) -> (f64, f64) {
        pi_totals(
            v.reals[self.kp.start + i],
            v.reals[self.ki.start + i],
            v.reals[self.gamma.start + i],
        )
    }

    /// Sets the integral state `xi` to its initial value xi0.
    pub fn start_integral(&self, v: &mut Values, xi: &Range<usize>) {
        v.reals.copy_within(self.xi0.clone(), xi.start);
    }

    pub fn check(&self, v: &Values) -> Result<(), String> {
        for (i, joint) in self.joints.iter().enumerate() {
            let (kp, ki, gamma) = (
                v.reals[self.kp.start + i],
                v.reals[self.ki.start + i],
                v.reals[self.gamma.start + i],
            );
            let k = i + 1;
            if kp.is_nan() || kp <= 0.0 {
                return Err(format!(
                    "kp[{k}] = {kp} (joint '{joint}') must be > 0 (alpha = ki/kp)"
                ));
            }
            if ki.is_nan() || gamma.is_nan() || ki < 0.0 || gamma < 0.0 {
                return Err(format!(
                    "ki[{k}] = {ki} and gamma[{k}] = {gamma} (joint '{joint}') must be >= 0"
                ));
            }
            let (kp_total, ki_total) = self.gains(v, i);
            if !(kp_total.is_finite() && ki_total.is_finite()) {
                return Err(format!(
                    "joint '{joint}': Kp = kp + gamma = {kp_total} and Ki = ki + (ki/kp) gamma = {ki_total} must be finite (kp[{k}] = {kp}, ki[{k}] = {ki}, gamma[{k}] = {gamma})"
                ));
            }
        }
        Ok(())
    }
}
