//! The paper's design as tables: the self-consistency rounds, every figure of the
//! procedure, and its gains against a real drive.

use super::bounds_table::bounds_table;
use super::paper::{DriveLimits, REDUNDANT_CAVEAT};
use super::table::{row, significant};
use crate::Robot;
use crate::tuning::{ETA_PRIME_FACTOR, PseudoInverseRateForm, Round, Tuned};

impl DriveLimits {
    /// How the guaranteed gains compare with what a drive can do.
    pub fn table(&self) -> String {
        let mut out = String::from("against a real drive\n");
        let bandwidth = self.fastest_mode_hz / self.bandwidth_hz;
        row(
            &mut out,
            "fastest velocity mode",
            self.fastest_mode_hz,
            &if bandwidth > 1.0 {
                format!(
                    "Hz, Kp / lambda_min{{M}}: {} times the --bandwidth {} Hz",
                    significant(bandwidth),
                    self.bandwidth_hz
                )
            } else {
                format!("Hz: within the --bandwidth {} Hz", self.bandwidth_hz)
            },
        );
        let torque = self.torque_bound / self.torque_limit;
        row(
            &mut out,
            "drive torque bound",
            self.torque_bound,
            &if torque > 1.0 {
                format!(
                    "sqrt(Kp^2 + Ki^2) sigma: {} times the smallest torque limit, {} of joint '{}'",
                    significant(torque),
                    self.torque_limit,
                    self.joint
                )
            } else {
                format!(
                    "sqrt(Kp^2 + Ki^2) sigma: within every torque limit (the smallest {})",
                    self.torque_limit
                )
            },
        );
        out
    }
}

/// The self-consistency rounds of the paper's procedure.
pub fn rounds_table(rounds: &[Round]) -> String {
    let mut out = String::from("self-consistency rounds (sigma <= rho keeps the state in the region):\n");
    for (k, r) in rounds.iter().enumerate() {
        let outcome = match (r.sigma, r.gamma) {
            (Some(sigma), Some(gamma)) => format!(
                "sigma = {} ({}), gamma = {}",
                significant(sigma),
                if sigma <= r.tube_radius {
                    "consistent"
                } else {
                    "leaves the tube"
                },
                significant(gamma)
            ),
            _ => "failed".to_owned(),
        };
        out += &format!(
            "  round {}: rho = {} -> {outcome}\n",
            k + 1,
            significant(r.tube_radius)
        );
    }
    out
}

/// The procedure's rounds, the region bounds about `trajectory` and every figure.
pub fn tuned_table(robot: &Robot, trajectory: &str, tuned: &Tuned) -> String {
    let d = &tuned.design;
    let mut out = rounds_table(&tuned.rounds);
    out += &bounds_table(robot, trajectory, &tuned.bounds);
    out += "gains (steps 1-4)\n";
    row(&mut out, "kp", d.gains.kp, "step 1");
    row(
        &mut out,
        "ki_max",
        d.ki_max,
        "(40): 2 kp^2 lmin / (lmax^2 - lmin^2), strict",
    );
    row(
        &mut out,
        "ki",
        d.ki,
        &format!("{} ki_max", significant(d.gains.ki_fraction)),
    );
    row(&mut out, "alpha", d.alpha, "ki / kp (27)");
    row(&mut out, "lambda{K}", d.gains.task_gain, "K = lambda{K} I");
    row(
        &mut out,
        "kJ^2 / (4 kp)",
        d.task_gain_min,
        "(46): lambda_min{K} must be above, strict",
    );
    out += "disturbance bound |d| <= s2 |z|^2 + s1 |z| + s0 (step 5, Appendix A)\n";
    row(
        &mut out,
        "qd_max",
        d.qd_max,
        &format!("at |z| <= {}", significant(d.speed_state_bound)),
    );
    row(
        &mut out,
        "kdJp(qd_max)",
        d.kdjp,
        match d.rate_form {
            PseudoInverseRateForm::AtSpeedBound => "a constant on |z| <= sigma (smaller gamma here)",
            PseudoInverseRateForm::GrowingWithSpeed => {
                "kept growing with |z|: adds kM k (kJp lK + 1) lK to s2 (smaller gamma here)"
            }
        },
    );
    row(&mut out, "s0", d.s0, "");
    row(&mut out, "s1", d.s1, "");
    row(&mut out, "s2", d.s2, "");
    out += "Lyapunov bounds lambda1 |z|^2 <= V <= lambda2 |z|^2, Vdot <= -lambda3 |z|^2 (step 6)\n";
    row(&mut out, "lambda1 (paper)", d.lambda1_paper, "lambda_min{P1}");
    row(
        &mut out,
        "lambda1",
        d.lambda1,
        "min(1/2, lambda_min of the sharper block), used",
    );
    row(&mut out, "lambda2", d.lambda2, "lambda_max{P2}");
    row(&mut out, "lambda3", d.lambda3, "lambda_min{Q}");
    out += "guarantee (steps 7-10)\n";
    row(
        &mut out,
        "eps",
        d.eps,
        &format!("theta lambda3 / s2 (57), theta = {}", significant(d.gains.theta)),
    );
    row(&mut out, "eta", d.eta, "(59)");
    row(&mut out, "sigma", d.sigma, "(58): |z(t)| <= sigma for all t");
    row(&mut out, "gamma", d.gamma, "(56)");
    row(&mut out, "eta'", d.eta_prime, &format!("{ETA_PRIME_FACTOR} eta"));
    row(
        &mut out,
        "c",
        d.c,
        "sqrt(lambda2/lambda1) eta': |z(t)| <= c for t >= t0 + T",
    );
    row(&mut out, "T", d.settling_time, "s (Appendix B)");
    row(
        &mut out,
        "T (sublevel sets)",
        d.settling_time_sublevel,
        "s: int 2 lambda2 r / -g(r) dr from eta' to |z0|, also valid",
    );
    if d.c >= d.sigma {
        out +=
            "  (c >= sigma: |z0| <= eta, so the uniform bound sigma is already the tighter ultimate bound)\n";
    }
    row(
        &mut out,
        "rho",
        tuned.bounds.tube_radius,
        "tube the bounds hold in; sigma <= rho",
    );
    out += "drive (step 11)\n";
    row(&mut out, "Kp", d.kp_total, "(kp + gamma) I");
    row(&mut out, "Ki", d.ki_total, "(ki + alpha gamma) I");
    out += "co-simulation step with the PI torque held over h\n";
    row(
        &mut out,
        "h (Gauss-Seidel)",
        d.step_gauss_seidel,
        "s: h < 2 lambda_min{M} / (kp + gamma)",
    );
    row(
        &mut out,
        "h (Jacobi)",
        d.step_jacobi,
        "s: h < lambda_min{M} / (kp + gamma)",
    );
    if tuned.bounds.redundant() {
        out += REDUNDANT_CAVEAT;
        out += "\n";
    }
    out
}
