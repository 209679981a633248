//! Physical consistency of a URDF `<inertial>`: finite numbers, non-negative mass,
//! and a rotational inertia whose principal moments are physical (see
//! [`physical_tensor`]).

use super::input_limits::{ANGLE, INERTIA, LENGTH, MASS, check_range};
use super::principal_moments::physical_tensor;
use super::{ModelError, ModelWarning};
use nalgebra::Matrix3;

/// The rotational inertia (in the inertial frame) the dynamics uses for `link`, with the
/// warning that says how it was mended when it was.
pub(super) fn check_inertial(
    link: &str,
    inertial: &urdf_rs::Inertial,
) -> Result<(Matrix3<f64>, Option<ModelWarning>), ModelError> {
    let i = &inertial.inertia;
    let numbers = [
        ("mass", inertial.mass.value, MASS),
        ("ixx", i.ixx, INERTIA),
        ("ixy", i.ixy, INERTIA),
        ("ixz", i.ixz, INERTIA),
        ("iyy", i.iyy, INERTIA),
        ("iyz", i.iyz, INERTIA),
        ("izz", i.izz, INERTIA),
    ];
    for (what, value, range) in numbers {
        check_range(|| format!("link '{link}' inertial {what}"), value, range, false)?;
    }
    check_origin(|| format!("link '{link}' inertial origin"), &inertial.origin)?;
    if inertial.mass.value < 0.0 {
        return Err(ModelError::NegativeMass {
            link: link.into(),
            mass: inertial.mass.value,
        });
    }
    let tensor = Matrix3::new(i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz);
    physical_tensor(link, &tensor)
}

/// An `<origin>` within the ranges of a length and an angle; `element` names it.
pub(super) fn check_origin(element: impl Fn() -> String, origin: &urdf_rs::Pose) -> Result<(), ModelError> {
    let coordinates = origin.xyz.0.iter().map(|v| (*v, LENGTH));
    let angles = origin.rpy.0.iter().map(|v| (*v, ANGLE));
    for (k, (value, range)) in coordinates.chain(angles).enumerate() {
        let what = ["x", "y", "z", "roll", "pitch", "yaw"][k];
        check_range(|| format!("{} {what}", element()), value, range, false)?;
    }
    Ok(())
}
