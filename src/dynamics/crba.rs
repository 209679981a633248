use crate::model::{Joint, Robot};
use crate::spatial::{Force, Inertia, Motion, Transform, Turn};
use crate::workspace::Workspace;
use nalgebra::{DMatrix, Vector3};

/// The joint-space mass matrix by the composite-rigid-body algorithm (Featherstone
/// 2008, table 6.2) in local joint frames (Pinocchio's LOCAL convention), full and
/// symmetric, written to `ws.mass_matrix`, plus each joint's armature on the diagonal.
///
/// One backward pass, no world placements: in frame i the composite is
/// I^c_i = I_i + iX*_{i+1} I^c_{i+1} (carried by the joint transform i-1_M_i alone),
/// F_i = I^c_i S_i, and M_ci = S_i . F_c for every c >= i, with the columns F_c
/// carried frame by frame up the chain as forces. For a revolute joint about a
/// coordinate axis e_k S_i is (0, e_k): F_i is column k of the rotational inertia
/// with e_k x h, and S_i . F is entry k of the moment. Joint transforms whose
/// rotations are turns about coordinate axes act on inertias and forces through
/// two coordinates at a time.
pub fn crba<'w>(robot: &Robot, ws: &'w mut Workspace, q: &[f64]) -> &'w DMatrix<f64> {
    assert_eq!(q.len(), robot.dof(), "q has one entry per joint");
    let n = robot.dof();
    let m = ws.mass_matrix.as_mut_slice();
    let forces = &mut ws.composite_forces[..n];
    let mut composite = Inertia::ZERO;
    for i in (0..n).rev() {
        let joint = &robot.joints[i];
        composite += robot.bodies[i];
        forces[i] = subspace_force(joint, &composite);
        // The lower triangle, column i contiguous, mirrored at the end.
        let column = &mut m[i * n..(i + 1) * n];
        for (entry, f) in column[i..].iter_mut().zip(&forces[i..]) {
            *entry = subspace_component(joint, f);
        }
        column[i] += joint.drive.armature;
        if i > 0 {
            let parent = ParentTransform::of(joint, q[i]);
            composite = parent.act_inertia(&composite);
            for f in &mut forces[i..] {
                *f = parent.act_force(f);
            }
        }
    }
    for j in 0..n {
        for i in j + 1..n {
            m[i * n + j] = m[j * n + i];
        }
    }
    &ws.mass_matrix
}

/// The joint's motion subspace in its own frame.
fn local_subspace(joint: &Joint) -> Motion {
    if joint.kind.is_prismatic() {
        Motion::new(joint.axis, Vector3::zeros())
    } else {
        Motion::new(Vector3::zeros(), joint.axis)
    }
}

/// `y S` for the joint's local S.
#[inline]
fn subspace_force(joint: &Joint, y: &Inertia) -> Force {
    match joint.axis_column().filter(|_| !joint.kind.is_prismatic()) {
        Some(0) => turning_force::<1, 2, 0>(y),
        Some(1) => turning_force::<2, 0, 1>(y),
        Some(_) => turning_force::<0, 1, 2>(y),
        _ => y.mul_motion(&local_subspace(joint)),
    }
}

/// `y S` for S = (0, e_k), (I, J, k) cyclic: (e_k x h, column k of the rotational inertia).
#[inline(always)]
fn turning_force<const I: usize, const J: usize, const K: usize>(y: &Inertia) -> Force {
    let h = &y.first_moment;
    let mut lin = Vector3::zeros();
    lin[I] = -h[J];
    lin[J] = h[I];
    Force {
        lin,
        ang: y.rotational.column(K).into_owned(),
    }
}

/// `S . f` for the joint's local S.
#[inline]
fn subspace_component(joint: &Joint, f: &Force) -> f64 {
    match joint.axis_column() {
        Some(k) if joint.kind.is_prismatic() => f.lin[k],
        Some(k) => f.ang[k],
        None => local_subspace(joint).dot(f),
    }
}

/// i-1_M_i, the joint transform, as it acts on inertias and forces.
enum ParentTransform {
    /// The turn by q, then the placement's turn (if any), then its translation.
    Turns {
        motion: Turn,
        placement: Option<Turn>,
        translation: Vector3<f64>,
    },
    General(Transform),
}

impl ParentTransform {
    #[inline]
    fn of(joint: &Joint, q: f64) -> Self {
        match joint.turns(q) {
            Some((motion, placement)) => ParentTransform::Turns {
                motion,
                placement,
                translation: joint.placement.translation,
            },
            None => ParentTransform::General(joint.transform(q)),
        }
    }

    #[inline]
    fn act_inertia(&self, y: &Inertia) -> Inertia {
        match self {
            ParentTransform::Turns {
                motion,
                placement,
                translation,
            } => {
                let y = motion.rotate_inertia(y);
                let y = placement.map_or(y, |p| p.rotate_inertia(&y));
                y.translated(translation)
            }
            ParentTransform::General(x) => y.transformed(x),
        }
    }

    #[inline]
    fn act_force(&self, f: &Force) -> Force {
        match self {
            ParentTransform::Turns {
                motion,
                placement,
                translation,
            } => {
                let f = motion.rotate_force(f);
                let f = placement.map_or(f, |p| p.rotate_force(&f));
                Force {
                    lin: f.lin,
                    ang: f.ang + translation.cross(&f.lin),
                }
            }
            ParentTransform::General(x) => x.act_force(f),
        }
    }
}
