//! What the loader mended or set aside in a robot description, for the user to hear.

use super::ModelError;
use super::principal_moments::{PRINTED_RELATIVE_ROUNDING, PRINTED_ROUNDING};
use thiserror::Error;

#[derive(Clone, Debug, Error, PartialEq)]
pub enum ModelWarning {
    #[error(
        "link '{link}' has principal moments {written:?} kg m^2, which break positivity or the triangle inequality only at rounding level (by at most {printed:e} kg m^2 or {relative:e} of the largest); the dynamics uses {used:?}",
        printed = PRINTED_ROUNDING,
        relative = PRINTED_RELATIVE_ROUNDING
    )]
    InertiaRounded {
        link: String,
        written: [f64; 3],
        used: [f64; 3],
    },
    #[error(
        "{reason}; not refused: link '{link}' stays with the base (no moving joint of the chain carries it), so its inertial enters no dynamics"
    )]
    InertialIgnored { link: String, reason: ModelError },
}
