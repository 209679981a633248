//! Desired task trajectories with exact first and second derivatives: a constant
//! x0, a circle about x0 in the plane of two task coordinates, a quintic move
//! x0 -> x1 (zero velocity and acceleration at both ends), or a table's spline.
//! Motion starts at t_start.

use super::trajectory_table::TrajectoryTable;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;
use std::sync::Arc;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "shape", rename_all = "lowercase")]
pub enum Shape {
    Constant,
    /// xd = x0 + rho(t) (cos phi e_a + sin phi e_b), phi = 2 pi (t - t_start) / period;
    /// `axes` are 0-based task coordinates. The radius rho grows from 0 to `radius`
    /// over the first `ramp` seconds as the quintic s(u) below (ramp = 0: at once),
    /// so that a circle about the arm's own start point begins without a jump.
    Circle {
        radius: f64,
        period: f64,
        axes: [usize; 2],
        ramp: f64,
    },
    /// xd = x0 + (x1 - x0) s(u), s = 10u^3 - 15u^4 + 6u^5, u = (t - t_start) / duration in [0, 1].
    Quintic {
        duration: f64,
    },
    /// The spline through a table's samples, its first sample at t_start (x0 is the
    /// first sample, x1 the last).
    Table(Arc<TrajectoryTable>),
}

/// The quintic blend s(u) = 10u^3 - 15u^4 + 6u^5 on [0, 1] and its first two
/// derivatives in u: s(0) = 0, s(1) = 1, s' and s'' vanish at both ends.
pub fn quintic_blend(u: f64) -> [f64; 3] {
    let u = u.clamp(0.0, 1.0);
    [
        u * u * u * (10.0 - 15.0 * u + 6.0 * u * u),
        30.0 * u * u * (1.0 - u) * (1.0 - u),
        60.0 * u * (1.0 - u) * (1.0 - 2.0 * u),
    ]
}

/// The blend of a transition of length `duration` at time `elapsed` after its start,
/// with its time derivatives: (s, ds/dt, d2s/dt2); 1, 0, 0 once it is over.
fn blend_in_time(elapsed: f64, duration: f64) -> [f64; 3] {
    if duration <= 0.0 || elapsed >= duration {
        return [1.0, 0.0, 0.0];
    }
    let [s, s_u, s_uu] = quintic_blend(elapsed / duration);
    [s, s_u / duration, s_uu / (duration * duration)]
}

/// Writes xd(t), xd_dot(t), xd_ddot(t) for the shape; `x1` is used by the quintic.
/// Before `t_start` the trajectory rests at its start point. Allocates nothing.
#[allow(clippy::too_many_arguments)]
pub fn evaluate(
    shape: &Shape,
    t_start: f64,
    x0: &[f64],
    x1: &[f64],
    t: f64,
    xd: &mut [f64],
    xd_dot: &mut [f64],
    xd_ddot: &mut [f64],
) {
    let elapsed = (t - t_start).max(0.0);
    if let Shape::Table(table) = shape {
        table.spline().evaluate(elapsed, xd, xd_dot, xd_ddot);
        if t < t_start {
            xd_dot.fill(0.0);
            xd_ddot.fill(0.0);
        }
        return;
    }
    xd.copy_from_slice(x0);
    xd_dot.fill(0.0);
    xd_ddot.fill(0.0);
    if t < t_start {
        if let &Shape::Circle {
            radius, ramp, axes, ..
        } = shape
            && ramp <= 0.0
        {
            xd[axes[0]] += radius;
        }
        return;
    }
    match *shape {
        Shape::Constant | Shape::Table(_) => {}
        Shape::Circle {
            radius,
            period,
            axes: [a, b],
            ramp,
        } => {
            let omega = TAU / period;
            let (s, c) = libm::sincos(omega * elapsed);
            let [rho, rho_dot, rho_ddot] = blend_in_time(elapsed, ramp).map(|x| x * radius);
            xd[a] += rho * c;
            xd[b] += rho * s;
            // d/dt of rho (c, s) = rho_dot (c, s) + rho omega (-s, c), and once more.
            xd_dot[a] = rho_dot * c - rho * omega * s;
            xd_dot[b] = rho_dot * s + rho * omega * c;
            let radial = rho_ddot - rho * omega * omega;
            let tangential = 2.0 * rho_dot * omega;
            xd_ddot[a] = radial * c - tangential * s;
            xd_ddot[b] = radial * s + tangential * c;
        }
        Shape::Quintic { duration } => {
            let [s, s_dot, s_ddot] = blend_in_time(elapsed, duration);
            for j in 0..xd.len() {
                let delta = x1[j] - x0[j];
                xd[j] += delta * s;
                xd_dot[j] = delta * s_dot;
                xd_ddot[j] = delta * s_ddot;
            }
        }
    }
}

/// A trajectory with its own start and end points, e.g. from the command line.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Trajectory {
    #[serde(flatten)]
    pub shape: Shape,
    pub t_start: f64,
    pub x0: Vec<f64>,
    pub x1: Vec<f64>,
}

/// The keys of a trajectory spec, as the Trajectory FMU names its parameters.
const KEYS: [&str; 9] = [
    "shape", "x0", "x1", "radius", "period", "axes", "ramp", "t_start", "duration",
];

impl Trajectory {
    /// (xd, xd_dot, xd_ddot) at time t.
    pub fn at(&self, t: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let m = self.x0.len();
        let (mut xd, mut xd_dot, mut xd_ddot) = (vec![0.0; m], vec![0.0; m], vec![0.0; m]);
        evaluate(
            &self.shape,
            self.t_start,
            &self.x0,
            &self.x1,
            t,
            &mut xd,
            &mut xd_dot,
            &mut xd_ddot,
        );
        (xd, xd_dot, xd_ddot)
    }

    /// How long one pass takes: a circle's ramp and period, a move's duration, a
    /// table's first to last sample (0 for a constant).
    pub fn duration(&self) -> f64 {
        match self.shape {
            Shape::Constant => 0.0,
            Shape::Circle { period, ramp, .. } => ramp + period,
            Shape::Quintic { duration } => duration,
            Shape::Table(ref table) => table.duration(),
        }
    }

    /// The trajectory through `table`'s samples from t_start.
    pub fn table(table: Arc<TrajectoryTable>, t_start: f64) -> Trajectory {
        Trajectory {
            x0: table.first().to_vec(),
            x1: table.last().to_vec(),
            shape: Shape::Table(table),
            t_start,
        }
    }

    /// The instants after t_start where xd''' jumps while xd, xd_dot and xd_ddot stay
    /// continuous: the end of a circle's ramp and of a move. A rate of something built
    /// from xd_ddot has two one-sided values there.
    /// A table's spline has a piecewise constant xd''' that jumps at every knot (listed
    /// over the first pass, the one the tuning looks at), and a held one's xd_ddot steps
    /// to zero at both ends, which are knots too.
    pub fn jerk_jumps(&self) -> Vec<f64> {
        match self.shape {
            Shape::Circle { ramp, .. } if ramp > 0.0 => vec![self.t_start + ramp],
            Shape::Quintic { duration } => vec![self.t_start + duration],
            Shape::Table(ref table) => table.spline().knots().iter().map(|k| self.t_start + k).collect(),
            Shape::Circle { .. } | Shape::Constant => Vec::new(),
        }
    }

    /// The spec [`Trajectory::parse`] reads back, every number with all its digits; a
    /// table's samples are not in it (`shape=table` names the shape only).
    pub fn spec(&self) -> String {
        let list = |v: &[f64]| v.iter().map(|x| format!("{x:?}")).collect::<Vec<_>>().join(",");
        let mut items = vec![format!("x0={}", list(&self.x0))];
        match self.shape {
            Shape::Constant => items.insert(0, "shape=constant".into()),
            Shape::Circle {
                radius,
                period,
                axes: [a, b],
                ramp,
            } => {
                items.insert(0, "shape=circle".into());
                items.push(format!(
                    "radius={radius:?};period={period:?};axes={},{}",
                    a + 1,
                    b + 1
                ));
                items.push(format!("ramp={ramp:?}"));
            }
            Shape::Quintic { duration } => {
                items.insert(0, "shape=quintic".into());
                items.push(format!("x1={};duration={duration:?}", list(&self.x1)));
            }
            Shape::Table(_) => items.insert(0, "shape=table".into()),
        }
        if self.t_start != 0.0 {
            items.push(format!("t_start={:?}", self.t_start));
        }
        items.join(";")
    }

    /// Parses `shape=circle;x0=0.4,0,0.3;radius=0.05;period=4;axes=1,2` (keys as the
    /// Trajectory FMU's parameters: shape constant|circle|quintic, x0, x1, radius,
    /// period, axes (1-based), ramp, t_start, duration) for a task of dimension m.
    pub fn parse(spec: &str, m: usize) -> Result<Trajectory, String> {
        let mut fields = std::collections::HashMap::new();
        for item in spec.split(';').map(str::trim).filter(|s| !s.is_empty()) {
            let (key, value) = item
                .split_once('=')
                .ok_or_else(|| format!("'{item}' is not key=value"))?;
            let key = key.trim();
            if !KEYS.contains(&key) {
                return Err(format!(
                    "unknown trajectory key '{key}'; the keys are {}",
                    KEYS.join(", ")
                ));
            }
            fields.insert(key, value.trim());
        }
        let number = |key: &str, default: f64| -> Result<f64, String> {
            match fields.get(key) {
                None => Ok(default),
                Some(v) => v
                    .parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite())
                    .ok_or_else(|| format!("{key}={v} is not a number")),
            }
        };
        let vector = |key: &str, default: Option<Vec<f64>>| -> Result<Vec<f64>, String> {
            let Some(text) = fields.get(key) else {
                return default
                    .ok_or_else(|| format!("the trajectory needs {key} (m = {m} comma-separated numbers)"));
            };
            let v: Vec<f64> = text
                .split(',')
                .map(|s| s.trim().parse::<f64>().ok().filter(|x| x.is_finite()))
                .collect::<Option<_>>()
                .ok_or_else(|| format!("{key}={text} is not a list of numbers"))?;
            if v.len() != m {
                return Err(format!("{key} has {} entries; the task has m = {m}", v.len()));
            }
            Ok(v)
        };
        let x0 = vector("x0", None)?;
        let shape = match fields.get("shape").copied().unwrap_or("circle") {
            "constant" => Shape::Constant,
            "circle" => {
                let axes = fields.get("axes").copied().unwrap_or("1,2");
                let parsed: Vec<usize> = axes.split(',').filter_map(|a| a.trim().parse().ok()).collect();
                let [a, b] = parsed[..] else {
                    return Err(format!("axes={axes} must be two task coordinates, e.g. 1,2"));
                };
                if a == b || !(1..=m).contains(&a) || !(1..=m).contains(&b) {
                    return Err(format!(
                        "axes={axes} must be two different task coordinates in 1..={m}"
                    ));
                }
                let period = number("period", 4.0)?;
                if period <= 0.0 {
                    return Err(format!("period={period} must be > 0"));
                }
                let ramp = number("ramp", 0.0)?;
                if ramp < 0.0 {
                    return Err(format!("ramp={ramp} must be >= 0"));
                }
                Shape::Circle {
                    radius: number("radius", 0.05)?,
                    period,
                    axes: [a - 1, b - 1],
                    ramp,
                }
            }
            "quintic" => {
                let duration = number("duration", 2.0)?;
                if duration <= 0.0 {
                    return Err(format!("duration={duration} must be > 0"));
                }
                Shape::Quintic { duration }
            }
            "table" => {
                return Err(
                    "a table trajectory is read from its file: table=FILE (see `robofmu export --help`)"
                        .into(),
                );
            }
            other => return Err(format!("shape={other}; expected constant, circle or quintic")),
        };
        let x1 = vector("x1", Some(x0.clone()))?;
        Ok(Trajectory {
            shape,
            t_start: number("t_start", 0.0)?,
            x0,
            x1,
        })
    }
}
