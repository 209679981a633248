use crate::control::trajectory::{Shape, Trajectory, quintic_blend};

/// The supremum norms ||xd||_M, ||xd_dot||_M, ||xd_ddot||_M over t >= t0 (the paper's
/// eq. 21), in closed form for each shape (a circle's ramp: by a dense search).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrajectoryNorms {
    pub position: f64,
    pub velocity: f64,
    pub acceleration: f64,
}

/// max over u in [0, 1] of s'(u) = 30 u^2 (1 - u)^2 (at u = 1/2).
const QUINTIC_PEAK_RATE: f64 = 30.0 / 16.0;
/// Grid of the search over a circle's ramp, before the golden-section refinement.
const RAMP_GRID: usize = 4000;
/// Grid of the search over one segment of a table's spline.
const SEGMENT_GRID: usize = 64;

impl TrajectoryNorms {
    /// - constant: |x0|, 0, 0;
    /// - circle: |x0 + r (cos phi e_a + sin phi e_b)|^2 = |x0|^2 + r^2 + 2 r (x0_a cos phi +
    ///   x0_b sin phi), largest at r sqrt(x0_a^2 + x0_b^2); speed r w, acceleration r w^2.
    ///   During a ramp the radius is rho = r s(u), u = t / T, and in polar form
    ///   |xd_dot|^2 = rho'^2 + rho^2 w^2, |xd_ddot|^2 = (rho'' - rho w^2)^2 + (2 rho' w)^2;
    ///   the position is largest at full radius (|x0 + rho e| is convex in rho);
    /// - quintic: |x0 + (x1 - x0) s| is convex in s in [0, 1], so largest at an end;
    ///   s' peaks at 15/8 and |s''| = 60 |u (1 - u)(1 - 2u)| at u = (3 -+ sqrt 3)/6,
    ///   where it is 10/sqrt 3 (per duration and duration^2);
    /// - table: xd_ddot is linear on each segment of the spline, so |xd_ddot| is largest
    ///   at a knot; |xd| and |xd_dot| (a cubic and a quadratic per segment) by a search
    ///   over each segment.
    pub fn of(trajectory: &Trajectory) -> Self {
        let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
        let x0 = &trajectory.x0;
        match trajectory.shape {
            Shape::Constant => TrajectoryNorms {
                position: norm(x0),
                velocity: 0.0,
                acceleration: 0.0,
            },
            Shape::Circle {
                radius,
                period,
                axes: [a, b],
                ramp,
            } => {
                let r = radius.abs();
                let omega = std::f64::consts::TAU / period;
                let in_plane = x0[a].hypot(x0[b]);
                let (mut velocity, mut acceleration) = (r * omega, r * omega * omega);
                if ramp > 0.0 {
                    let polar = |u: f64| {
                        let [s, s_u, s_uu] = quintic_blend(u);
                        (r * s, r * s_u / ramp, r * s_uu / (ramp * ramp))
                    };
                    velocity = velocity.max(maximum_on_unit_interval(RAMP_GRID, |u| {
                        let (rho, rho_dot, _) = polar(u);
                        rho_dot.hypot(rho * omega)
                    }));
                    acceleration = acceleration.max(maximum_on_unit_interval(RAMP_GRID, |u| {
                        let (rho, rho_dot, rho_ddot) = polar(u);
                        (rho_ddot - rho * omega * omega).hypot(2.0 * rho_dot * omega)
                    }));
                }
                TrajectoryNorms {
                    position: (norm(x0).powi(2) + r * r + 2.0 * r * in_plane).sqrt(),
                    velocity,
                    acceleration,
                }
            }
            Shape::Quintic { duration } => {
                let delta: Vec<f64> = trajectory.x1.iter().zip(x0).map(|(b, a)| b - a).collect();
                let distance = norm(&delta);
                TrajectoryNorms {
                    position: norm(x0).max(norm(&trajectory.x1)),
                    velocity: distance * QUINTIC_PEAK_RATE / duration,
                    acceleration: distance * 10.0 / 3f64.sqrt() / (duration * duration),
                }
            }
            Shape::Table(ref table) => {
                let spline = table.spline();
                let m = x0.len();
                let at = |t: f64| {
                    let (mut x, mut v, mut a) = (vec![0.0; m], vec![0.0; m], vec![0.0; m]);
                    spline.evaluate(t, &mut x, &mut v, &mut a);
                    [norm(&x), norm(&v), norm(&a)]
                };
                let knots = spline.knots();
                let mut largest = [0.0f64; 3];
                for w in knots.windows(2) {
                    // Inside the segment: the end knots' one-sided values are the same.
                    let inside = |u: f64| w[0] + (w[1] - w[0]) * u.clamp(1e-12, 1.0 - 1e-12);
                    largest[0] = largest[0].max(maximum_on_unit_interval(SEGMENT_GRID, |u| at(inside(u))[0]));
                    largest[1] = largest[1].max(maximum_on_unit_interval(SEGMENT_GRID, |u| at(inside(u))[1]));
                    largest[2] = largest[2].max(at(inside(0.0))[2]).max(at(inside(1.0))[2]);
                }
                TrajectoryNorms {
                    position: largest[0],
                    velocity: largest[1],
                    acceleration: largest[2],
                }
            }
        }
    }
}

/// The maximum of a smooth f on [0, 1]: the best of a grid of `grid` steps, refined by
/// golden sections between its neighbours.
fn maximum_on_unit_interval(grid: usize, f: impl Fn(f64) -> f64) -> f64 {
    let du = 1.0 / grid as f64;
    let (best, mut value) = (0..=grid)
        .map(|k| (k, f(k as f64 * du)))
        .fold((0, f64::NEG_INFINITY), |a, b| if b.1 > a.1 { b } else { a });
    let (mut lo, mut hi) = ((best as f64 - 1.0) * du, (best as f64 + 1.0) * du);
    let ratio = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..60 {
        let (x1, x2) = (hi - ratio * (hi - lo), lo + ratio * (hi - lo));
        let (f1, f2) = (f(x1.clamp(0.0, 1.0)), f(x2.clamp(0.0, 1.0)));
        value = value.max(f1).max(f2);
        if f1 > f2 {
            hi = x2;
        } else {
            lo = x1;
        }
    }
    value
}
