use super::bounds::{RegionBounds, region_bounds};
use super::procedure::{self, Design, DesignError, Gains, design, design_diagonal};
use super::region::RegionError;
use super::region_search::Sampling;
use super::search::search_gains;
use crate::control::trajectory::Trajectory;
use crate::kinematics::TaskSpace;
use crate::model::Robot;
use crate::progress::Progress;
use std::fmt;

/// Rounds of the self-consistency loop before it gives up.
pub const MAX_ROUNDS: usize = 6;
/// A new tube is this much wider than the sigma it must contain.
const TUBE_MARGIN: f64 = 1.25;
/// A tube more than this many times wider than sigma is shrunk (tighter bounds).
const SHRINK_ABOVE: f64 = 2.0;

/// Gains as given, with region-dependent defaults.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GainRequest {
    /// [default: [`balanced_kp`]].
    pub kp: Option<f64>,
    pub ki_fraction: f64,
    /// [default: twice the bound (46), kJ^2 / (2 kp)].
    pub task_gain: Option<f64>,
    pub theta: f64,
}

/// The kp at which ki = alpha kp is sqrt(lambda_min{M} lambda_max{M}) / 2, the middle
/// (geometrically) of the range lambda_min{M}/2 << ki << lambda_max{M}/2 where
/// lambda1 ~ lambda_min{M}/2 and lambda2 ~ lambda_max{M}/2, so that sqrt(lambda2/lambda1),
/// the floor sigma / |z0| of the uniform bound, is near its least value
/// sqrt(lambda_max{M} / lambda_min{M}). With ki = F ki_max(kp):
/// kp = sqrt(sqrt(lmin lmax) (lmax^2 - lmin^2) / (4 F lmin)).
pub fn balanced_kp(bounds: &RegionBounds, ki_fraction: f64) -> f64 {
    let (lmin, lmax) = (bounds.mass_min.value, bounds.mass_max.value);
    ((lmin * lmax).sqrt() * (lmax * lmax - lmin * lmin) / (4.0 * ki_fraction * lmin)).sqrt()
}

impl GainRequest {
    pub fn resolve(&self, bounds: &RegionBounds) -> Gains {
        let kp = self.kp.unwrap_or_else(|| balanced_kp(bounds, self.ki_fraction));
        let kj = bounds.jacobian.value;
        Gains {
            kp,
            ki_fraction: self.ki_fraction,
            task_gain: self.task_gain.unwrap_or(kj * kj / (2.0 * kp)),
            theta: self.theta,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum GainChoice {
    Request(GainRequest),
    /// The gains with the smallest gamma ([`search_gains`]) whose ultimate bound c is at
    /// most the target, if one is given.
    Search {
        c_target: Option<f64>,
    },
    /// Given diagonal gains with one alpha ([`design_diagonal`]): kp = min_i kp_i,
    /// kp_max = max_i kp_i, ki = alpha kp (None: half of (40)'s ki_max), K, theta.
    Diagonal {
        kp: f64,
        kp_max: f64,
        ki: Option<f64>,
        task_gain: f64,
        theta: f64,
    },
}

impl GainChoice {
    fn design(&self, bounds: &RegionBounds, z0: f64) -> Result<Design, DesignError> {
        match *self {
            GainChoice::Request(request) => design(bounds, z0, &request.resolve(bounds)),
            GainChoice::Search { c_target } => search_gains(bounds, z0, c_target),
            GainChoice::Diagonal {
                kp,
                kp_max,
                ki,
                task_gain,
                theta,
            } => {
                let ki_fraction = match ki {
                    Some(ki) => ki / ki_max(bounds, kp),
                    None => 0.5,
                };
                let gains = Gains {
                    kp,
                    ki_fraction,
                    task_gain,
                    theta,
                };
                design_diagonal(bounds, z0, &gains, kp_max)
            }
        }
    }
}

/// (40)'s ki_max = 2 kp^2 lambda_min{M} / (lambda_max{M}^2 - lambda_min{M}^2).
pub fn ki_max(bounds: &RegionBounds, kp: f64) -> f64 {
    procedure::ki_max(kp, bounds.mass_min.value, bounds.mass_max.value)
}

/// What the tuning is for.
#[derive(Clone, Debug)]
pub struct TuneProblem<'a> {
    pub robot: &'a Robot,
    pub space: TaskSpace,
    pub trajectory: &'a Trajectory,
    pub q0: Vec<f64>,
    /// |z(t0)|.
    pub z0: f64,
    /// The first tube radius tried.
    pub tube_radius: f64,
    pub sampling: Sampling,
    pub gains: GainChoice,
    /// The bounds of the first tube, when the caller has them already (computed for this
    /// robot, task, trajectory, q0 and sampling): its round does not compute them again.
    pub first_bounds: Option<&'a RegionBounds>,
}

/// One pass of the loop: the tube tried and the sigma it gave (None: it failed).
#[derive(Clone, Debug, PartialEq)]
pub struct Round {
    pub tube_radius: f64,
    pub sigma: Option<f64>,
    pub gamma: Option<f64>,
}

/// A design whose uniform bound keeps the state in the region it was computed on.
#[derive(Clone, Debug)]
pub struct Tuned {
    pub bounds: RegionBounds,
    pub design: Design,
    pub rounds: Vec<Round>,
}

#[derive(Clone, Debug)]
pub enum TuneError {
    /// The region of a tube the loop needed could not be bounded.
    Region {
        tube_radius: f64,
        /// The sigma that asked for this tube (None: the first tube).
        needed_for: Option<f64>,
        error: RegionError,
        rounds: Vec<Round>,
    },
    Design {
        tube_radius: f64,
        error: DesignError,
        rounds: Vec<Round>,
    },
    /// sigma <= rho never held.
    Inconsistent {
        sigma: f64,
        tube_radius: f64,
        rounds: Vec<Round>,
    },
}

impl TuneError {
    pub fn rounds(&self) -> &[Round] {
        match self {
            TuneError::Region { rounds, .. }
            | TuneError::Design { rounds, .. }
            | TuneError::Inconsistent { rounds, .. } => rounds,
        }
    }
}

impl fmt::Display for TuneError {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        match self {
            TuneError::Region {
                tube_radius,
                needed_for: Some(sigma),
                error,
                ..
            } => write!(
                f,
                "no consistent design: sigma = {sigma:.6} needs a tube of radius {tube_radius:.6}, and {error}. sigma >= sqrt(lambda2/lambda1) |z0| and grows with theta: lower --z0 or --theta, or try --search"
            ),
            TuneError::Region { error, .. } => error.fmt(f),
            TuneError::Design {
                tube_radius, error, ..
            } => write!(f, "{error} (tube radius {tube_radius})"),
            TuneError::Inconsistent {
                sigma,
                tube_radius,
                rounds,
            } => write!(
                f,
                "no consistent design after {} rounds: the state must stay in the region (sigma <= rho), but sigma = {sigma:.6} > rho = {tube_radius:.6} and every wider tube raises the bounds and sigma again; lower --z0 or --theta, try --search, or slow the trajectory",
                rounds.len()
            ),
        }
    }
}

impl std::error::Error for TuneError {}

/// A round that failed ends the loop: the last consistent design stands, if any.
fn give_up(
    mut rounds: Vec<Round>,
    tube_radius: f64,
    consistent: Option<Tuned>,
    failure: impl FnOnce(Vec<Round>) -> TuneError,
) -> Result<Tuned, TuneError> {
    rounds.push(Round {
        tube_radius,
        sigma: None,
        gamma: None,
    });
    match consistent {
        Some(found) => Ok(Tuned { rounds, ..found }),
        None => Err(failure(rounds)),
    }
}

/// The tuning procedure inside a self-consistency loop (README, correction 3): the bounds
/// hold only in the region of a tube of radius rho, and the state stays there only
/// if |x~| <= |z| <= sigma <= rho. A tube narrower than sigma is widened to
/// 1.25 sigma and the bounds recomputed; one much wider is narrowed likewise (tighter
/// bounds, smaller gamma) while the design stays consistent.
pub fn tune(problem: &TuneProblem, progress: &mut dyn Progress) -> Result<Tuned, TuneError> {
    let mut rounds = Vec::new();
    let mut consistent: Option<Tuned> = None;
    let mut radius = problem.tube_radius;
    let mut needed_for = None;
    for _ in 0..MAX_ROUNDS {
        let known = problem.first_bounds.filter(|known| known.tube_radius == radius);
        let computed = match known {
            Some(known) => Ok(known.clone()),
            None => region_bounds(
                problem.robot,
                problem.space,
                problem.trajectory,
                radius,
                &problem.q0,
                &problem.sampling,
                progress,
            ),
        };
        let bounds = match computed {
            Ok(bounds) => bounds,
            Err(error) => {
                return give_up(rounds, radius, consistent, |rounds| TuneError::Region {
                    tube_radius: radius,
                    needed_for,
                    error,
                    rounds,
                });
            }
        };
        let designed = problem.gains.design(&bounds, problem.z0);
        let design = match designed {
            Ok(design) => design,
            Err(error) => {
                return give_up(rounds, radius, consistent, |rounds| TuneError::Design {
                    tube_radius: radius,
                    error,
                    rounds,
                });
            }
        };
        let sigma = design.sigma;
        rounds.push(Round {
            tube_radius: radius,
            sigma: Some(sigma),
            gamma: Some(design.gamma),
        });
        if sigma <= radius {
            let improves = consistent
                .as_ref()
                .is_none_or(|found| design.gamma < found.design.gamma);
            if improves {
                consistent = Some(Tuned {
                    bounds,
                    design,
                    rounds: Vec::new(),
                });
            }
            // Narrow the tube only while that pays off.
            let much_wider = sigma * SHRINK_ABOVE < radius;
            if !(improves && much_wider) {
                break;
            }
        } else if consistent.is_some() {
            // Narrowed too far: the last consistent design stands.
            break;
        }
        needed_for = Some(sigma);
        radius = TUBE_MARGIN * sigma;
    }
    match consistent {
        Some(found) => Ok(Tuned { rounds, ..found }),
        None => {
            let last = rounds.last().expect("at least one round");
            Err(TuneError::Inconsistent {
                sigma: last.sigma.expect("failed rounds return early"),
                tube_radius: last.tube_radius,
                rounds,
            })
        }
    }
}
