//! A run's summary as JSON (what `robofmu simulate --json` prints and scripts read), and
//! the rates it is judged by.

use super::Report;
use super::run::Scheme;
use super::tracking::{Extremes, Tracking};
use serde_json::{Value, json};

impl Scheme {
    pub fn name(self) -> &'static str {
        match self {
            Scheme::GaussSeidel => "Gauss-Seidel",
            Scheme::Jacobi => "Jacobi",
        }
    }
}

/// How fast the loop ran.
pub struct Rates {
    pub wall_seconds: f64,
    pub steps_per_second: f64,
    /// The share of the loop's time spent inside the FMUs.
    pub inside_fmus: f64,
}

impl Report {
    pub fn rates(&self) -> Rates {
        let s = &self.statistics;
        let wall = s.loop_time.as_secs_f64();
        let steps = s.points.saturating_sub(1) as f64;
        let per_wall = |x: f64| if wall > 0.0 { x / wall } else { 0.0 };
        Rates {
            wall_seconds: wall,
            steps_per_second: per_wall(steps),
            inside_fmus: per_wall(s.inside_fmus.as_secs_f64()),
        }
    }

    pub fn to_json(&self) -> Value {
        let rates = self.rates();
        let s = &self.statistics;
        json!({
            "system": self.system,
            "components": self.components,
            "master": self.scheme.name(),
            "order": self.order,
            "algebraic_loops": self.broken_loops,
            "step": self.step,
            "steps": self.steps,
            "points": s.points,
            "wall_seconds": rates.wall_seconds,
            "steps_per_second": rates.steps_per_second,
            "inside_fmus_share": rates.inside_fmus,
            "allocations_in_loop": s.allocations,
            "retried_steps": {
                "count": self.retried.count,
                "first": self.retried.first.iter().map(|r| json!({"time": r.time, "halvings": r.halvings})).collect::<Vec<_>>(),
            },
            "warnings": s.warnings.iter().map(|w| json!({
                "component": w.component, "call": w.call, "time": w.time, "count": w.count, "log": w.log,
            })).collect::<Vec<_>>(),
            "tracking": self.tracking.as_ref().map(tracking_json),
            "guarantee_set_aside": self.guarantee_set_aside,
            "start_warnings": self.warnings,
            "failure": self.failure.as_ref().map(|f| json!({
                "component": f.component, "call": f.call, "time": f.time, "what": f.what, "log": f.log,
            })),
        })
    }
}

fn extremes_json(e: &Extremes) -> Value {
    json!({"final": e.last, "max": e.max, "max_settled": e.max_settled})
}

fn tracking_json(t: &Tracking) -> Value {
    json!({
        "settled_from": t.settled_after,
        "position_error": extremes_json(&t.position),
        "orientation_error": t.orientation.as_ref().map(extremes_json),
        "z": t.z.as_ref().map(extremes_json),
        "torque_peak": t.torque_peak,
        "guarantee": t.guarantee.as_ref().map(|g| json!({
            "sigma": g.sigma, "c": g.c, "T_sublevel": g.settling_time_sublevel, "z0": g.z0,
            "sigma_holds": t.z.as_ref().map(|z| z.max <= g.sigma),
            "max_z_after_T": t.z_after_settling,
            "c_holds": t.z_after_settling.map(|z| z <= g.c),
        })),
    })
}
