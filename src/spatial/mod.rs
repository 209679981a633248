//! Spatial algebra (Featherstone 2008, ch. 2): 6-D motion and force vectors,
//! rigid transforms and rigid-body inertias, all in (linear, angular) order.

mod inertia;
mod transform;
mod turn;
mod vector;

pub use inertia::Inertia;
pub use transform::Transform;
pub use turn::Turn;
pub use vector::{Force, Motion};

use nalgebra::{Matrix3, Vector3};

/// The cross-product matrix: `skew(a) * b == a.cross(&b)`.
#[inline]
pub fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}
