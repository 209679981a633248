//! The practical design as a table: the gains, the torques the trajectory needs, the step
//! limits, the paper's conditions and guarantee, the sharper certificate and the closed
//! loop's run.

use super::practical::{LOWERED_KI_FRACTION, Practical};
use super::table::{row, significant};
use crate::Robot;
use crate::tuning::Tuned;
use std::f64::consts::TAU;
use std::fmt::Write;

impl Practical {
    /// The design for `robot` at `step` with the velocity loops at most `bandwidth_hz`, its
    /// conditions, guarantees and run as a table.
    pub fn table(&self, robot: &Robot, bandwidth_hz: f64, step: f64) -> String {
        let p = self;
        let d = &p.drive;
        let gains = &p.parameters.drive;
        let mut out = String::new();
        let _ = writeln!(
            out,
            "practical gains for {} ({} DoF), h = {step} s, velocity loops at most {bandwidth_hz} Hz",
            robot.name,
            robot.dof()
        );
        let _ = writeln!(
            out,
            "  bandwidth b = {} rad/s ({:.1} Hz): the smaller of {bandwidth_hz} Hz and the step limit's 0.4 / (h lambda_max(M^-1 D)) (inertia coupling {:.3})",
            significant(d.bandwidth),
            d.bandwidth / TAU,
            d.coupling
        );
        let _ = writeln!(
            out,
            "  Kp_i = b max M_ii + viscous_i / 2, Ki_i = alpha Kp_i, alpha = {} 1/s, K = {} 1/s (a quarter of the slowest velocity mode {} rad/s), gamma = 0",
            significant(gains.ki[0] / gains.kp[0]),
            significant(d.task_gain),
            significant(d.slowest_mode)
        );
        let _ = writeln!(
            out,
            "  {:<3} {:<24} {:>12} {:>12} {:>12} {:>14} {:>10}",
            "#", "joint", "Kp", "Ki", "max M_ii", "peak torque", "tau_max"
        );
        for (i, joint) in robot.joints.iter().enumerate() {
            let _ = writeln!(
                out,
                "  {:<3} {:<24} {:>12} {:>12} {:>12} {:>14} {:>10}",
                i + 1,
                joint.name,
                significant(gains.kp[i]),
                significant(gains.ki[i]),
                significant(d.inertia[i]),
                significant(p.nominal_torque[i]),
                joint.drive.torque_limit
            );
        }
        let _ = writeln!(
            out,
            "  (peak torque: what following the trajectory exactly takes, M qdd + C qd + g + friction, over the pass)"
        );
        let _ = writeln!(
            out,
            "step limits of the separate PiDrive + Manipulator pair: h < {} s (Gauss-Seidel), h < {} s (Jacobi): {}",
            significant(p.step_limits.gauss_seidel),
            significant(p.step_limits.jacobi),
            if step < p.step_limits.jacobi {
                "h is inside both"
            } else {
                "h is NOT inside the Jacobi limit"
            }
        );
        let c = &p.conditions;
        let holds = |ok: bool| if ok { "holds" } else { "FAILS" };
        let _ = writeln!(
            out,
            "the paper's conditions for these gains (diagonal, one alpha: kp = min Kp_i = {}, ki = alpha kp = {}):",
            significant(c.kp_min),
            significant(c.ki)
        );
        let _ = writeln!(
            out,
            "  (39) lambda_min{{P1}} = {} > 0: {}",
            significant(c.lambda1_paper),
            holds(c.lambda1_paper > 0.0)
        );
        let _ = writeln!(
            out,
            "  (40) ki = {} < ki_max = {}: {}",
            significant(c.ki),
            significant(c.ki_max),
            holds(c.ki < c.ki_max)
        );
        let _ = writeln!(
            out,
            "  (46) lambda_min{{K}} = {} > kJ^2 / (4 kp) = {}: {}",
            significant(c.task_gain),
            significant(c.task_gain_min),
            holds(c.task_gain > c.task_gain_min)
        );
        let guarantee_lines = |out: &mut String, tuned: &Tuned, what: &str| {
            let g = &tuned.design;
            let _ = writeln!(
                out,
                "the paper's guarantee for {what} needs gamma = {} on every joint: Kp = kp + gamma is {} times the chosen min Kp_i",
                significant(g.gamma),
                significant((c.kp_min + g.gamma) / c.kp_min)
            );
            row(out, "sigma", g.sigma, "|z(t)| <= sigma, with that gamma");
            row(out, "c", g.c, "|z(t)| <= c after T, with that gamma");
            row(out, "T", g.settling_time_sublevel, "s");
            row(
                out,
                "rho",
                tuned.bounds.tube_radius,
                "the tube its bounds hold in (sigma <= rho)",
            );
        };
        match &p.guarantee {
            Ok(g) => guarantee_lines(&mut out, g, "these kp, alpha and K"),
            Err(e) => {
                let _ = writeln!(
                    out,
                    "the paper's procedure gives no guarantee for these gains: {e}"
                );
            }
        }
        match &p.guarantee_lowered_ki {
            Some(Ok(g)) => guarantee_lines(
                &mut out,
                g,
                &format!(
                    "these kp and K with ki lowered to {LOWERED_KI_FRACTION} ki_max = {}",
                    significant(g.design.ki)
                ),
            ),
            Some(Err(e)) => {
                let _ = writeln!(out, "  nor with ki = {LOWERED_KI_FRACTION} ki_max: {e}");
            }
            None => {}
        }
        match &p.certificate {
            Ok(certificate) => out += &certificate.summary("these gains (gamma = 0)"),
            Err(e) => {
                let _ = writeln!(out, "the sharper certificate: {e}");
            }
        }
        if let Some(run) = &p.run {
            let t = &run.tracking;
            let _ = writeln!(
                out,
                "the closed loop (the exported System, Gauss-Seidel, h = {} s, {} s):{}",
                run.step,
                run.stop,
                run.failure
                    .as_ref()
                    .map(|f| format!(" STOPPED: {f}"))
                    .unwrap_or_default()
            );
            row(&mut out, "max |x~| (position)", t.position.max, "m");
            row(
                &mut out,
                "ultimate |x~|",
                t.position.max_settled,
                "m, max over the last quarter",
            );
            if let Some(o) = &t.orientation {
                row(&mut out, "max |x~| (orientation)", o.max, "rad");
            }
            if let Some(z) = &t.z {
                let beside = match &p.guarantee {
                    Ok(g) => format!(
                        " (the guarantee at its gamma: sigma = {})",
                        significant(g.design.sigma)
                    ),
                    Err(_) => String::new(),
                };
                row(&mut out, "max |z|", z.max, &format!("|(x~, xi, v~)|{beside}"));
                let beside = match &p.guarantee {
                    Ok(g) => format!(" (the guarantee at its gamma: c = {})", significant(g.design.c)),
                    Err(_) => String::new(),
                };
                row(
                    &mut out,
                    "ultimate |z|",
                    z.max_settled,
                    &format!("max over the last quarter{beside}"),
                );
            }
            if let Some(peak) = &t.torque_peak {
                for (i, joint) in robot.joints.iter().enumerate() {
                    let limit = joint.drive.torque_limit;
                    row(
                        &mut out,
                        &format!("peak |tau[{}]|", i + 1),
                        peak[i],
                        &format!(
                            "tau_max = {limit}: {}",
                            if peak[i] <= limit { "within" } else { "EXCEEDS" }
                        ),
                    );
                }
            }
        }
        out
    }
}
