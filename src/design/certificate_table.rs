//! The sharper certificate as tables: the bounds with where they were found, the
//! comparison system, the guarantee, and a short summary beside another design.

use super::certificate::RegionCertificate;
use super::table::{row, significant};
use crate::tuning::certificate::{Bound, Certificate, CertificateError, NullSpace, TORQUE_MARGIN};
use nalgebra::Vector3;
use std::fmt::Write;

fn list(v: &[f64]) -> String {
    let items: Vec<String> = v.iter().map(|x| significant(*x)).collect();
    if items.iter().all(|x| *x == items[0]) {
        items[0].clone()
    } else {
        format!("[{}]", items.join(", "))
    }
}

fn vector3(v: &Vector3<f64>) -> String {
    format!(
        "({}, {}, {})",
        significant(v[0]),
        significant(v[1]),
        significant(v[2])
    )
}

fn certificate_rows(out: &mut String, c: &Certificate) {
    let s = &c.system;
    let _ = writeln!(
        out,
        "comparison system D+y <= A y + b, y = (|x~|, |xit|, E), on |x~| <= {}, |v~| <= {} (section 6)",
        significant(s.box_x),
        significant(s.box_v)
    );
    for i in 0..3 {
        let _ = writeln!(
            out,
            "  {:<22} {:>14} {:>14} {:>14}   b = {:>12}   y0 = {:>12}",
            if i == 0 { "A" } else { "" },
            significant(s.a[(i, 0)]),
            significant(s.a[(i, 1)]),
            significant(s.a[(i, 2)]),
            significant(s.b[i]),
            significant(s.y0[i]),
        );
    }
    row(out, "cE", s.rate_coupling, "coefficient of |v~| in the E row");
    row(out, "mu", c.mu, "1/s: A pi = -mu pi, the slowest rate");
    let _ = writeln!(out, "  {:<22} {:>14}  Perron vector", "pi", vector3(&c.pi));
    let _ = writeln!(out, "  {:<22} {:>14}  -A^-1 b", "y_inf", vector3(&c.y_inf));
    out.push_str("guarantee (section 7)\n");
    row(out, "sigma_x", c.sigma_x, "|x~(t)| <= sigma_x for all t (B_X)");
    row(out, "sigma_xit", c.sigma_xit, "|xit(t)| <= B_Z");
    row(
        out,
        "sigma_v",
        c.sigma_v,
        "|v~(t)| <= v0 + vX B_X + alpha B_Z + B_E",
    );
    row(out, "sigma_zt", c.sigma_zt, "|(x~, xit, v~)(t)|");
    row(
        out,
        "c_x",
        c.c_x,
        &format!("(1 + {}) y_inf_X: |x~(t)| <= c_x for t >= t0 + T (R5)", c.eta),
    );
    row(out, "T", c.settling_time, "s (the sharper T of R6)");
    row(
        out,
        "T (Perron)",
        c.settling_time_perron,
        "s: (1/mu) ln(theta pi_X / (eta y_inf_X)) (R6)",
    );
    row(out, "c_zt", c.c_zt, "ultimate |(x~, xit, v~)|");
    row(out, "c_z", c.c_z, "ultimate |(x~, xi, v~)|, the paper's z");
    if let Some(drift) = c.free_joint_drift {
        row(
            out,
            "free joint drift",
            drift,
            "rad: |q_W(t) - q_W(t0)| <= B_Z + 2 kgW / (alpha d_min) (R4)",
        );
    }
    for t in &c.joint_torque {
        let limit = if t.limit.is_finite() {
            format!("below its limit {} (R9)", significant(t.limit))
        } else {
            "no limit known (R9)".to_owned()
        };
        row(
            out,
            &format!("|tau| {}", t.joint),
            t.bound,
            &format!("(1 + {TORQUE_MARGIN}) TQ + sqrt(d_i d_min) B_E, {limit}"),
        );
    }
}

impl RegionCertificate {
    /// The bounds with where they were found, the comparison system and the certificate.
    pub fn table(&self) -> String {
        let (bounds, run) = (&self.bounds, &self.run);
        let mut out = String::new();
        let n = bounds.dof;
        let _ = writeln!(
            out,
            "certificate (docs/certificate.md): n = {n}, task {} (m = {}), tube of radius {}, K = {} I",
            bounds.space,
            bounds.space.dim(),
            significant(bounds.tube_radius),
            significant(bounds.task_gain)
        );
        let _ = writeln!(
            out,
            "  {} configurations sampled (dense, then local maximisation of each bound)",
            bounds.samples
        );
        match &bounds.null_space {
            NullSpace::Square => {}
            NullSpace::FreeJoints(free) => {
                let joints: Vec<usize> = free.joints.iter().map(|j| j + 1).collect();
                let _ = writeln!(
                    out,
                    "  n > m: the null space of J is the joints {joints:?} (their columns of J vanish); the region holds |q_W - q_W(t0)| <= {} rad",
                    significant(free.radius)
                );
            }
            NullSpace::Unsupported { .. } => {
                out.push_str("  n > m: the null space of J is not spanned by joints with vanishing columns (unsupported)\n");
            }
        }
        if bounds.friction.is_zero() {
            out.push_str("  friction: none (armature is part of M)\n");
        } else {
            let _ = writeln!(
                out,
                "  friction: viscous up to {} N m s/rad (inside p, and kMB in (B5)), |coulomb| = {} N m (a bounded disturbance, FC in (D3))",
                significant(bounds.friction.viscous),
                significant(bounds.friction.coulomb)
            );
        }
        out.push_str("bounds (section 3), each the largest found over the region\n");
        for (joint, torque) in bounds.joints.iter().zip(&bounds.joint_torque) {
            row(
                &mut out,
                &format!("TQ {}", joint.name),
                torque.value,
                "|p_i + g_i|: the ideal motion's torque at the joint (R9)",
            );
        }
        let square = bounds.null_space == NullSpace::Square;
        for &b in &Bound::ALL {
            if square && b.of_free_joints() {
                continue;
            }
            let e = bounds.extreme(b);
            row(&mut out, b.symbol(), e.value, b.meaning());
            let _ = writeln!(
                out,
                "  {:<22} {:>14}  at t = {:.4}, q = {:.4?}",
                "", "", e.at.t, e.at.q
            );
        }
        let _ = writeln!(
            out,
            "gains: kp = {}, alpha = {}, K = {} I, z0 = {} (v~(t0) = 0, xi(t0) = Ki^-1 g(q0))",
            list(&run.pattern.kp),
            significant(run.pattern.alpha),
            significant(run.pattern.task_gain),
            significant(run.z0)
        );
        match &run.threshold {
            Ok(found) => row(
                &mut out,
                "threshold gamma",
                found.gamma,
                "least common gamma with (R1) and (R3): certified from here up (R7)",
            ),
            Err(e) => {
                let _ = writeln!(out, "  no threshold gamma: {e}");
            }
        }
        let shown: Vec<(Vec<f64>, Result<Certificate, CertificateError>)> = match &run.threshold {
            _ if !run.at_gains.is_empty() => run
                .at_gains
                .iter()
                .map(|(gains, result)| (gains.gamma.clone(), result.clone()))
                .collect(),
            Ok(found) => vec![(
                run.pattern.with_gamma(found.gamma).gamma,
                Ok(found.certificate.clone()),
            )],
            Err(_) => Vec::new(),
        };
        for (gamma, result) in shown {
            let _ = writeln!(out, "certificate at gamma = {}", list(&gamma));
            match result {
                Ok(c) => {
                    let _ = writeln!(
                        out,
                        "  d_min = {}, d_max = {}, s_D = {}",
                        significant(c.drive.d_min),
                        significant(c.drive.d_max),
                        significant(c.drive.spread())
                    );
                    certificate_rows(&mut out, &c);
                }
                Err(e) => {
                    let _ = writeln!(out, "  no certificate: {e}");
                }
            }
        }
        if let Some((c, result)) = &run.target {
            match result {
                Ok(found) => {
                    row(
                        &mut out,
                        "certified gamma",
                        found.gamma,
                        &format!("least common gamma with c_x <= {}", significant(*c)),
                    );
                    let certificate = &found.certificate;
                    row(&mut out, "  c_x", certificate.c_x, "there");
                    row(&mut out, "  sigma_x", certificate.sigma_x, "there");
                    row(&mut out, "  T", certificate.settling_time, "s, there");
                }
                Err(e) => {
                    let _ = writeln!(out, "  no gamma certifies c = {}: {e}", significant(*c));
                }
            }
        }
        out
    }

    /// A few lines: the threshold, the certificate at the gains, the gamma for c.
    pub fn summary(&self, what: &str) -> String {
        let mut out = format!("the sharper certificate (docs/certificate.md) for {what}\n");
        match &self.run.threshold {
            Ok(t) => row(
                &mut out,
                "threshold gamma",
                t.gamma,
                "it holds from this common gamma on",
            ),
            Err(e) => {
                let _ = writeln!(out, "  no certificate at any gamma: {e}");
            }
        }
        for (gains, result) in &self.run.at_gains {
            let gamma = gains.gamma.iter().copied().fold(f64::INFINITY, f64::min);
            match result {
                Ok(c) => {
                    row(
                        &mut out,
                        "sigma_x",
                        c.sigma_x,
                        &format!("|x~(t)| <= sigma_x, at gamma = {}", significant(gamma)),
                    );
                    row(
                        &mut out,
                        "c_x",
                        c.c_x,
                        &format!("|x~(t)| <= c_x after T = {} s", significant(c.settling_time)),
                    );
                    row(&mut out, "c_z", c.c_z, "ultimate |(x~, xi, v~)|, the paper's z");
                }
                Err(e) => {
                    let _ = writeln!(out, "  not certified at gamma = {}: {e}", significant(gamma));
                }
            }
        }
        if let Some((c, result)) = &self.run.target {
            match result {
                Ok(found) => row(
                    &mut out,
                    "gamma for c_x <= c",
                    found.gamma,
                    &format!("c = {}", significant(*c)),
                ),
                Err(e) => {
                    let _ = writeln!(out, "  no gamma certifies c_x <= {}: {e}", significant(*c));
                }
            }
        }
        out
    }
}
