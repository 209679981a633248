//! Physical consistency of a URDF `<inertial>`: finite numbers, non-negative mass,
//! and a rotational inertia whose principal moments are physical (see
//! [`physical_tensor`]).

use super::principal_moments::physical_tensor;
use super::{ModelError, ModelWarning};
use nalgebra::Matrix3;

/// Masses and moments beyond this overflow the products of the dynamics.
const LARGEST_INERTIAL: f64 = 1e100;

/// The rotational inertia (in the inertial frame) the dynamics uses for `link`, with the
/// warning that says how it was mended when it was.
pub(super) fn check_inertial(
    link: &str,
    inertial: &urdf_rs::Inertial,
) -> Result<(Matrix3<f64>, Option<ModelWarning>), ModelError> {
    let i = &inertial.inertia;
    let numbers = [
        ("mass", inertial.mass.value),
        ("ixx", i.ixx),
        ("ixy", i.ixy),
        ("ixz", i.ixz),
        ("iyy", i.iyy),
        ("iyz", i.iyz),
        ("izz", i.izz),
    ];
    for (what, value) in numbers {
        check_finite(|| format!("link '{link}' inertial {what}"), value)?;
        if value.abs() > LARGEST_INERTIAL {
            return Err(ModelError::TooLarge {
                element: format!("link '{link}' inertial {what}"),
                value,
                largest: LARGEST_INERTIAL,
            });
        }
    }
    for (k, value) in inertial
        .origin
        .xyz
        .0
        .iter()
        .chain(&inertial.origin.rpy.0)
        .enumerate()
    {
        let what = ["x", "y", "z", "roll", "pitch", "yaw"][k];
        check_finite(|| format!("link '{link}' inertial origin {what}"), *value)?;
    }
    if inertial.mass.value < 0.0 {
        return Err(ModelError::NegativeMass {
            link: link.into(),
            mass: inertial.mass.value,
        });
    }
    let tensor = Matrix3::new(i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz);
    physical_tensor(link, &tensor)
}

pub(super) fn check_finite(element: impl FnOnce() -> String, value: f64) -> Result<(), ModelError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(ModelError::NotFinite {
            element: element(),
            value,
        })
    }
}
