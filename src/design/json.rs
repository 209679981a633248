//! The JSON the design results are given in (what `--json` prints and scripts read): the
//! region bounds under the paper's symbols, and the helpers every result's JSON shares.

use crate::tuning::{Extreme, RegionBounds};
use serde_json::{Value, json};

/// Adds the keys of `extra` (an object) to `out` (an object).
pub fn merge(out: &mut Value, extra: Value) {
    if let (Value::Object(out), Value::Object(extra)) = (out, extra) {
        out.extend(extra);
    }
}

/// A number for JSON, which has no infinity: null stands for "none" (e.g. no torque limit).
pub fn finite_or_null(x: f64) -> Value {
    if x.is_finite() { x.into() } else { Value::Null }
}

/// A bound with the region point it was found at.
pub fn extreme_json(e: &Extreme) -> Value {
    json!({"value": e.value, "t": e.at.t, "q": e.at.q, "offset": e.at.offset})
}

/// The bounds as JSON keys named after the paper's symbols.
pub fn bounds_json(b: &RegionBounds) -> Value {
    let kjp = b.pseudo_inverse.value;
    json!({
        "dof": b.dof,
        "m": b.space.dim(),
        "rho": b.tube_radius,
        "samples": b.samples,
        "lambda_min_M": b.mass_min.value,
        "lambda_max_M": b.mass_max.value,
        "kM": b.mass_max.value,
        "kC": b.coriolis.value,
        "kg": b.gravity.value,
        "kJ": b.jacobian.value,
        "kJp": kjp,
        "kdJ": b.jacobian_rate.value,
        "kJp2_kdJ": b.pseudo_inverse_rate.value,
        "kdJp_factor": b.pseudo_inverse_rate_factor(),
        "kdJp_per_joint_speed": b.pseudo_inverse_rate_bound(1.0),
        // qd_max = qd_max_constant + (kJp lambda_max{K} + 1) sigma.
        "qd_max_constant": kjp * b.trajectory.velocity,
        "xd_norm": b.trajectory.position,
        "xd_dot_norm": b.trajectory.velocity,
        "xd_ddot_norm": b.trajectory.acceleration,
        "friction_viscous": b.friction.viscous,
        "friction_coulomb": b.friction.coulomb,
        "redundant": b.redundant(),
        "extremes": {
            "lambda_min_M": extreme_json(&b.mass_min),
            "lambda_max_M": extreme_json(&b.mass_max),
            "kC": extreme_json(&b.coriolis),
            "kg": extreme_json(&b.gravity),
            "kJ": extreme_json(&b.jacobian),
            "kJp": extreme_json(&b.pseudo_inverse),
            "kdJ": extreme_json(&b.jacobian_rate),
            "kJp2_kdJ": extreme_json(&b.pseudo_inverse_rate),
        },
    })
}
