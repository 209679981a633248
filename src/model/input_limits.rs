//! The largest inputs robofmu accepts, in one table: physical magnitudes past any real
//! robot (beyond them the decompositions of the design lose every digit, or overflow),
//! and sizes of names and files (beyond them the memory a read takes is the input's to
//! choose). README's "Input limits" lists the same table.

use super::ModelError;
use std::fmt;

/// The largest magnitude a URDF number of one kind may have.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhysicalRange {
    pub quantity: &'static str,
    pub largest: f64,
    pub unit: &'static str,
}

impl PhysicalRange {
    const fn new(quantity: &'static str, largest: f64, unit: &'static str) -> Self {
        PhysicalRange {
            quantity,
            largest,
            unit,
        }
    }
}

impl fmt::Display for PhysicalRange {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(f, "|{}| <= {:e} {}", self.quantity, self.largest, self.unit)
    }
}

/// Joint and inertial origins, centres of mass (m).
pub const LENGTH: PhysicalRange = PhysicalRange::new("length", 1e3, "m");
/// Roll, pitch and yaw of an origin (rad).
pub const ANGLE: PhysicalRange = PhysicalRange::new("angle", 1e4, "rad");
/// A component of a joint's `<axis xyz>`, which is normalized.
pub const AXIS: PhysicalRange = PhysicalRange::new("axis component", 1e3, "(a direction)");
/// Joint position limits; an infinite one is no limit (rad or m).
pub const JOINT_POSITION: PhysicalRange = PhysicalRange::new("joint position limit", 1e4, "rad or m");
/// Joint velocity limits; infinite is no limit (rad/s or m/s).
pub const JOINT_VELOCITY: PhysicalRange = PhysicalRange::new("joint velocity limit", 1e6, "rad/s or m/s");
/// Joint effort limits; infinite is no limit (N m or N).
pub const EFFORT: PhysicalRange = PhysicalRange::new("effort", 1e9, "N m or N");
/// `<dynamics damping>` (N m s/rad or N s/m).
pub const DAMPING: PhysicalRange = PhysicalRange::new("damping", 1e9, "N m s/rad or N s/m");
/// `<dynamics friction>` (N m or N).
pub const FRICTION: PhysicalRange = PhysicalRange::new("friction", 1e9, "N m or N");
/// A link's mass (kg).
pub const MASS: PhysicalRange = PhysicalRange::new("mass", 1e6, "kg");
/// A link's moments and products of inertia (kg m^2).
pub const INERTIA: PhysicalRange = PhysicalRange::new("inertia", 1e9, "kg m^2");

/// Every range, for the documentation.
pub const PHYSICAL_RANGES: [PhysicalRange; 10] = [
    LENGTH,
    ANGLE,
    AXIS,
    JOINT_POSITION,
    JOINT_VELOCITY,
    EFFORT,
    DAMPING,
    FRICTION,
    MASS,
    INERTIA,
];

/// The longest robot, link, joint or instance name (bytes).
pub const MAX_NAME_BYTES: usize = 256;
/// The largest URDF file (bytes): a 1000-link chain takes under 1 MB.
pub const MAX_URDF_BYTES: u64 = 32 << 20;
/// The largest other input file: export.json, a drive file, a trajectory table, a runs
/// file, a system's .ssd, .ssv and .ssm, an FMU's modelDescription.xml (bytes).
pub const MAX_INPUT_FILE_BYTES: u64 = 64 << 20;

/// `value` (named by `element`) is finite and within `range`; `infinite_is_none` lets
/// +-infinity through, as an absent limit.
pub(super) fn check_range(
    element: impl FnOnce() -> String,
    value: f64,
    range: PhysicalRange,
    infinite_is_none: bool,
) -> Result<(), ModelError> {
    if value.is_nan() || (value.is_infinite() && !infinite_is_none) {
        return Err(ModelError::NotFinite {
            element: element(),
            value,
        });
    }
    if value.is_finite() && value.abs() > range.largest {
        return Err(ModelError::OutOfRange {
            element: element(),
            value,
            range,
        });
    }
    Ok(())
}

/// A name no longer than [`MAX_NAME_BYTES`].
pub fn check_name(what: &str, name: &str) -> Result<(), ModelError> {
    if name.len() > MAX_NAME_BYTES {
        return Err(ModelError::NameTooLong {
            what: what.into(),
            start: name.chars().take(32).collect(),
            bytes: name.len(),
        });
    }
    Ok(())
}
