use super::bounds::RegionBounds;
use super::procedure::{Design, DesignError, Gains, design, preference};

/// The search's coordinates, all unbounded: kp = kM 10^log_kp,
/// ki_fraction = logistic(ki_logit), lambda{K} = kJ^2 / (4 kp) (1 + 10^log_gain_excess),
/// theta = logistic(theta_logit).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Coordinates([f64; 4]);

const GRID_LOG_KP: [f64; 13] = [
    -2.0, -1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0,
];
/// ki fractions 0.1, 0.3, 0.5, 0.7, 0.9, 0.99, 0.999.
const GRID_KI_LOGIT: [f64; 7] = [-2.2, -0.85, 0.0, 0.85, 2.2, 4.6, 6.9];
const GRID_LOG_GAIN_EXCESS: [f64; 5] = [-1.0, -0.5, 0.0, 0.5, 1.0];
/// theta from about 1e-13 to 0.98: eta^2 ~ theta s0 / s2 when gravity dominates s0,
/// so a tube much narrower than sqrt(s0 / s2) needs a very small theta.
const GRID_THETA_LOGIT: [f64; 13] = [
    -30.0, -27.0, -24.0, -21.0, -18.0, -15.0, -12.0, -9.0, -6.0, -3.0, 0.0, 2.0, 4.0,
];
/// First refinement steps in each coordinate, halved until below 1/2^REFINE_HALVINGS.
const REFINE_STEPS: [f64; 4] = [0.25, 0.5, 0.25, 1.5];
const REFINE_HALVINGS: usize = 12;
/// Moves at one step size before it is halved anyway (gamma may fall without end
/// along a direction that leaves the useful range).
const MOVES_PER_STEP: usize = 40;

/// Bisection steps on theta's logit for a target c.
const THETA_BISECTIONS: usize = 80;
/// theta's logit where the bisection starts: theta from about 1e-26 to 0.999.
const THETA_LOGIT_RANGE: (f64, f64) = (-60.0, 6.9);

/// The design at the gains of `c` with theta the largest whose c is at most `target`: c grows
/// and gamma falls with theta, so this is the least gamma these kp, ki and K reach it with.
fn design_reaching(
    bounds: &RegionBounds,
    z0: f64,
    c: Coordinates,
    target: f64,
) -> Result<Design, DesignError> {
    let at = |theta_logit: f64| {
        let mut c = c;
        c.0[3] = theta_logit;
        design(bounds, z0, &c.gains(bounds))
    };
    let reaches = |theta_logit: f64| at(theta_logit).is_ok_and(|d| d.c <= target);
    let (mut lo, mut hi) = THETA_LOGIT_RANGE;
    if reaches(hi) {
        return at(hi);
    }
    let least = at(lo)?;
    if least.c > target {
        return Err(DesignError::TargetUnreached {
            target,
            c: least.c,
            gamma: least.gamma,
        });
    }
    for _ in 0..THETA_BISECTIONS {
        let mid = 0.5 * (lo + hi);
        if reaches(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    at(lo)
}

fn logistic(x: f64) -> f64 {
    1.0 / (1.0 + (-x).exp())
}

impl Coordinates {
    fn gains(&self, bounds: &RegionBounds) -> Gains {
        let [log_kp, ki_logit, log_gain_excess, theta_logit] = self.0;
        // Beyond these logistic() rounds to 0 or 1, where (40) or (57) fail.
        let (ki_logit, theta_logit) = (ki_logit.clamp(-30.0, 30.0), theta_logit.clamp(-60.0, 30.0));
        let kp = bounds.mass_max.value * 10f64.powf(log_kp);
        let kj = bounds.jacobian.value;
        Gains {
            kp,
            ki_fraction: logistic(ki_logit),
            task_gain: kj * kj / (4.0 * kp) * (1.0 + 10f64.powf(log_gain_excess)),
            theta: logistic(theta_logit),
        }
    }
}

/// The gains (kp, ki as a fraction of ki_max, lambda{K}, theta) with the smallest
/// gamma whose sigma stays inside the region's tube (and whose ultimate bound c is at
/// most `c_target`, if given): a coarse grid, then pattern search (coordinate steps,
/// halved when none helps) from the best grid point.
pub fn search_gains(bounds: &RegionBounds, z0: f64, c_target: Option<f64>) -> Result<Design, DesignError> {
    let radius = bounds.tube_radius;
    let mut best: Option<(Coordinates, Design, (bool, f64))> = None;
    let mut first_error = None;
    // With a target, theta is no coordinate: it is the largest that reaches it.
    let evaluate = |c: Coordinates| match c_target {
        None => design(bounds, z0, &c.gains(bounds)),
        Some(target) => design_reaching(bounds, z0, c, target),
    };
    let mut consider = |c: Coordinates, best: &mut Option<(Coordinates, Design, (bool, f64))>| -> bool {
        match evaluate(c) {
            Ok(d) => {
                let score = preference(&d, radius, c_target);
                if best.as_ref().is_none_or(|(_, _, s)| score < *s) {
                    *best = Some((c, d, score));
                    return true;
                }
                false
            }
            Err(e) => {
                first_error.get_or_insert(e);
                false
            }
        }
    };
    for &log_kp in &GRID_LOG_KP {
        for &ki_logit in &GRID_KI_LOGIT {
            for &excess in &GRID_LOG_GAIN_EXCESS {
                let thetas = if c_target.is_some() {
                    &[0.0][..]
                } else {
                    &GRID_THETA_LOGIT[..]
                };
                for &theta_logit in thetas {
                    let c = Coordinates([log_kp, ki_logit, excess, theta_logit]);
                    consider(c, &mut best);
                }
            }
        }
    }
    let Some((mut centre, _, _)) = best.clone() else {
        return Err(first_error.expect("the grid is not empty"));
    };
    let mut steps = REFINE_STEPS;
    for _ in 0..REFINE_HALVINGS {
        for _ in 0..MOVES_PER_STEP {
            let mut moved = false;
            for k in 0..if c_target.is_some() { 3 } else { 4 } {
                for sign in [1.0, -1.0] {
                    let mut c = centre;
                    c.0[k] += sign * steps[k];
                    if consider(c, &mut best) {
                        centre = c;
                        moved = true;
                    }
                }
            }
            if !moved {
                break;
            }
        }
        for s in &mut steps {
            *s /= 2.0;
        }
    }
    Ok(best.expect("found on the grid").1)
}
