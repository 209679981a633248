//! The region bounds as a table, each with where it was found.

use super::table::{row, significant, vector};
use crate::Robot;
use crate::tuning::RegionBounds;
use std::fmt::Write;

/// The bounds as a human table, each with where it was found.
pub fn bounds_table(robot: &Robot, trajectory: &str, b: &RegionBounds) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "region of {} (n = {}), task {} (m = {}): tube of radius {} about {trajectory}",
        robot.name,
        b.dof,
        b.space,
        b.space.dim(),
        significant(b.tube_radius)
    );
    let _ = writeln!(
        out,
        "  {} configurations sampled (dense, then local maximisation of each bound)",
        b.samples
    );
    let extremes = [
        ("lambda_min{M}", &b.mass_min, "smallest eigenvalue of M"),
        ("lambda_max{M} = kM", &b.mass_max, "||M|| <= kM"),
        ("kC", &b.coriolis, "||C(q,w) y|| <= kC ||w|| ||y||"),
        ("kg", &b.gravity, "||g|| <= kg"),
        ("kJ", &b.jacobian, "||J|| <= kJ"),
        ("kJp", &b.pseudo_inverse, "||J^+|| = 1/sigma_min(J) <= kJp"),
        ("kdJ", &b.jacobian_rate, "||dJ/dt|| <= kdJ ||qd||"),
        ("max kJp(q)^2 kdJ(q)", &b.pseudo_inverse_rate, "<= kJp^2 kdJ"),
    ];
    for (name, e, note) in extremes {
        row(&mut out, name, e.value, note);
        let _ = writeln!(
            out,
            "  {:<22} {:>14}  at t = {:.4}, q = {}",
            "",
            "",
            e.at.t,
            vector(&e.at.q)
        );
    }
    row(&mut out, "||xd||_M", b.trajectory.position, "sup |xd(t)|");
    row(&mut out, "||xd_dot||_M", b.trajectory.velocity, "sup |xd_dot(t)|");
    row(
        &mut out,
        "||xd_ddot||_M",
        b.trajectory.acceleration,
        "sup |xd_ddot(t)|",
    );
    row(
        &mut out,
        "friction f1",
        b.friction.viscous,
        "max viscous_i: |tau_f| <= f1 |qd| + f0 (a disturbance in d)",
    );
    row(&mut out, "friction f0", b.friction.coulomb, "|coulomb|");
    let factor = b.pseudo_inverse_rate_factor();
    let _ = writeln!(
        out,
        "  kdJp is not a constant: kdJp(qd_max) = {} max(kJp(q)^2 kdJ(q)) qd_max = {} qd_max, {}",
        if b.redundant() { "sqrt 2" } else { "1" },
        significant(b.pseudo_inverse_rate_bound(1.0)),
        if factor > 1.0 {
            "(n > m: J^+ Jdot J^+ and (I - J^+ J) Jdot^T (J J^T)^-1 are orthogonal)"
        } else {
            "(n = m: d(J^+)/dt = -J^+ Jdot J^+)"
        }
    );
    let kjp = b.pseudo_inverse.value;
    let _ = writeln!(
        out,
        "  qd_max = kJp ||xd_dot||_M + (kJp lambda_max{{K}} + 1) sigma = {} + ({} lambda_max{{K}} + 1) sigma",
        significant(kjp * b.trajectory.velocity),
        significant(kjp)
    );
    out
}
