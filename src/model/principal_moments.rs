//! The rotational inertia a link's dynamics may use: principal moments >= 0 that satisfy
//! the triangle inequality (each <= the sum of the other two). A tensor that breaks them
//! only by the rounding of the numbers printed in the file is mended: the moment is set to
//! its bound and the tensor rebuilt from its principal axes. A larger break is refused.

use super::{ModelError, ModelWarning};
use crate::decompositions::symmetric_eigen;
use nalgebra::{Matrix3, Vector3};

/// A break this small, relative to the largest moment, is the eigen-solver's own rounding:
/// the tensor is used as written, to the bit.
const SOLVER_ROUNDING: f64 = 1e-12;
/// A break up to this (kg m^2) is the rounding of the printed numbers of a small link...
pub(super) const PRINTED_ROUNDING: f64 = 1e-9;
/// ...or, of a large one, up to this fraction of its largest moment.
pub(super) const PRINTED_RELATIVE_ROUNDING: f64 = 1e-6;

/// The tensor the dynamics uses for `link`'s finite rotational inertia `tensor`, with the
/// warning that says how it was mended when it was.
pub(super) fn physical_tensor(
    link: &str,
    tensor: &Matrix3<f64>,
) -> Result<(Matrix3<f64>, Option<ModelWarning>), ModelError> {
    let scale = tensor.amax();
    if scale == 0.0 {
        return Ok((*tensor, None));
    }
    // Decomposed scaled to entries of at most 1, so that tiny links do not underflow.
    let eigen = symmetric_eigen(tensor / scale).map_err(|error| ModelError::InertiaNotConverged {
        link: link.into(),
        error,
    })?;
    let written = eigen.eigenvalues * scale;
    let solver = SOLVER_ROUNDING * written.amax();
    let printed = PRINTED_ROUNDING.max(PRINTED_RELATIVE_ROUNDING * written.max());

    let mut used = written;
    if written.min() < -solver {
        if written.min() < -printed {
            return Err(ModelError::InertiaNotPositive {
                link: link.into(),
                moments: sorted(&written),
            });
        }
        used = used.map(|m| m.max(0.0));
    }
    let largest = used.imax();
    let others = used[(largest + 1) % 3] + used[(largest + 2) % 3];
    if used[largest] - others > solver {
        if used[largest] - others > printed {
            return Err(ModelError::InertiaTriangle {
                link: link.into(),
                moments: sorted(&written),
            });
        }
        used[largest] = others;
    }
    if used == written {
        return Ok((*tensor, None));
    }
    let axes = &eigen.eigenvectors;
    let rebuilt = axes * Matrix3::from_diagonal(&used) * axes.transpose();
    let warning = ModelWarning::InertiaRounded {
        link: link.into(),
        written: sorted(&written),
        used: sorted(&used),
    };
    Ok(((rebuilt + rebuilt.transpose()) / 2.0, Some(warning)))
}

fn sorted(moments: &Vector3<f64>) -> [f64; 3] {
    let mut sorted: [f64; 3] = (*moments).into();
    sorted.sort_by(f64::total_cmp);
    sorted
}
