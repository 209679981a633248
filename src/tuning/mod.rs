//! Gains with a guarantee: the paper's tuning procedure (section 4.3 and Appendix A,
//! corrected as the README's "Corrections to the paper" lists) over the region of joint configurations a
//! task visits, with the loop that keeps the guaranteed bound inside that region.

mod bounds;
pub mod certificate;
mod configuration_figures;
mod consistency;
mod halton;
mod nominal_torque;
mod parallel_map;
mod procedure;
mod region;
mod region_search;
mod search;
mod trajectory_norms;

pub use bounds::{Extreme, FrictionBounds, RegionBounds, region_bounds};
pub use configuration_figures::{ConfigurationFigures, FigureEvaluator};
pub use consistency::{
    GainChoice, GainRequest, MAX_ROUNDS, Round, TuneError, TuneProblem, Tuned, balanced_kp, ki_max, tune,
};
pub use halton::halton_point;
pub use nominal_torque::nominal_peak_torque;
pub use procedure::{
    Design, DesignError, ETA_PRIME_FACTOR, Gains, PseudoInverseRateForm, design, design_diagonal,
    lambda1_paper, preference, task_gain_min,
};
pub use region::{Region, RegionError, RegionPoint};
pub use region_search::{FreeJoints, Sampling};
pub use search::search_gains;
pub use trajectory_norms::TrajectoryNorms;

/// A region whose sigma_min(J) falls below this times kJ reaches a kinematic
/// singularity: the bounds (and gamma) there are meaningless.
pub const SINGULAR_RATIO: f64 = 1e-3;
