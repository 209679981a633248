use super::world_bodies;
use crate::model::{Joint, Robot};
use crate::spatial::{Force, Inertia, Motion, Transform, Turn};
use crate::workspace::Workspace;
use nalgebra::{DMatrix, Vector3};

/// The joint-space mass matrix by the composite-rigid-body algorithm (Featherstone
/// 2008, table 6.2) in local joint frames (Pinocchio's LOCAL convention), full and
/// symmetric, written to `ws.mass_matrix`, plus each joint's armature on the diagonal.
///
/// One backward pass, no world placements: in frame i the composite is
/// I^c_i = I_i + i_M_{i+1} . I^c_{i+1}, carried by joint i+1's transform alone,
/// F_i = I^c_i S_i, and M_ci = S_i . F_c for every c >= i, with the columns F_c
/// carried frame by frame up the chain as forces (i_M_{i+1} . F_c). For a revolute joint about a
/// coordinate axis e_k S_i is (0, e_k): F_i is column k of the rotational inertia
/// with e_k x h, and S_i . F is entry k of the moment. Joint transforms whose
/// rotations are turns about coordinate axes act on inertias and forces through
/// two coordinates at a time.
///
/// Chains of more than 8 joints (`LOCAL_MAX_JOINTS`) take the world-frame pass instead
/// (Pinocchio's WORLD), whose O(n^2) part is one product per entry.
pub fn crba<'w>(robot: &Robot, ws: &'w mut Workspace, q: &[f64]) -> &'w DMatrix<f64> {
    assert_eq!(q.len(), robot.dof(), "q has one entry per joint");
    let n = robot.dof();
    if n > LOCAL_MAX_JOINTS {
        return world_crba(robot, ws, q);
    }
    let m = ws.mass_matrix.as_mut_slice();
    let forces = &mut ws.composite_forces[..n];
    if n == 0 {
        return &ws.mass_matrix;
    }
    let mut composite = Inertia::ZERO;
    // After the loop, joint 1's transform 0_M_1.
    let mut parent = ParentTransform::Turns {
        motion: Turn::IDENTITY,
        placement: None,
        translation: Vector3::zeros(),
    };
    for i in (1..n).rev() {
        let joint = &robot.joints[i];
        composite += robot.bodies[i];
        forces[i] = subspace_force(joint, &composite);
        // Column i below the diagonal and row i right of it.
        for (c, f) in forces.iter().enumerate().skip(i) {
            let entry = subspace_component(joint, f);
            m[i * n + c] = entry;
            m[c * n + i] = entry;
        }
        m[i * n + i] += joint.drive.armature;
        parent = ParentTransform::of(joint, q[i]);
        if i > 1 {
            composite = parent.act_inertia(&composite);
            parent.act_forces(&mut forces[i..]);
        }
    }
    // The root joint: rather than carry the composite and the columns into frame 0
    // for one entry each, S_0 goes into frame 1 once and pairs with them there.
    let root = &robot.joints[0];
    let body = &robot.bodies[0];
    let own = subspace_component(root, &subspace_force(root, body)) + root.drive.armature;
    if n == 1 {
        m[0] = own;
    } else {
        let s = parent.inverse_act_motion(&local_subspace(root));
        m[0] = own + s.dot(&composite.mul_motion(&s));
        for (c, f) in forces.iter().enumerate().skip(1) {
            let entry = s.dot(f);
            m[c] = entry;
            m[c * n] = entry;
        }
    }
    &ws.mass_matrix
}

/// The longest chain [`crba`] computes in the joint frames. The local pass carries each
/// column F_c through every joint frame up the chain, O(n^2) transforms, against the world
/// pass's O(n) forward kinematics and world inertias: on chains about random axes (BENCHMARKS.md,
/// "Cost against chain size") the two take the same time at 6 joints and the world pass 0.8
/// of the local one at 12; on the UR5 and the Panda (coordinate axes) the local pass 0.7 of
/// the world one.
const LOCAL_MAX_JOINTS: usize = 8;

/// CRBA in the world frame (Pinocchio's WORLD): M_ij = S_i . F_j for i <= j, with
/// F_j = I^c_j S_j and I^c_j = sum_{k>=j} I_k the world inertia of everything joint j
/// moves. The forward kinematics costs O(n), but each entry is one product of a motion
/// and a force, where the local pass carries each column through every joint frame up
/// the chain: the cheaper O(n^2) part for long chains.
fn world_crba<'w>(robot: &Robot, ws: &'w mut Workspace, q: &[f64]) -> &'w DMatrix<f64> {
    let n = robot.dof();
    world_bodies(robot, ws, q);
    let m = ws.mass_matrix.as_mut_slice();
    let mut composite = Inertia::ZERO;
    for j in (0..n).rev() {
        composite += ws.inertias[j];
        let f = composite.mul_motion(&ws.axes[j]);
        for (i, s) in ws.axes[..j].iter().enumerate() {
            let entry = s.dot(&f);
            m[j * n + i] = entry;
            m[i * n + j] = entry;
        }
        m[j * n + j] = ws.axes[j].dot(&f) + robot.joints[j].drive.armature;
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

    /// A motion in frame i-1 expressed in frame i.
    #[inline]
    fn inverse_act_motion(&self, v: &Motion) -> Motion {
        match self {
            ParentTransform::Turns {
                motion,
                placement,
                translation,
            } => {
                let lin = v.lin - translation.cross(&v.ang);
                let (lin, ang) = match placement {
                    Some(p) => (p.inverse().rotate(&lin), p.inverse().rotate(&v.ang)),
                    None => (lin, v.ang),
                };
                let back = motion.inverse();
                Motion::new(back.rotate(&lin), back.rotate(&ang))
            }
            ParentTransform::General(x) => x.inverse().act_motion(v),
        }
    }

    /// Carries every force of `forces`, the dispatch on the transform's kind hoisted
    /// out of the loop.
    #[inline]
    fn act_forces(&self, forces: &mut [Force]) {
        let shift = |t: &Vector3<f64>, f: Force| Force {
            lin: f.lin,
            ang: f.ang + t.cross(&f.lin),
        };
        match self {
            ParentTransform::Turns {
                motion,
                placement: None,
                translation,
            } => {
                for f in forces {
                    *f = shift(translation, motion.rotate_force(f));
                }
            }
            ParentTransform::Turns {
                motion,
                placement: Some(p),
                translation,
            } => {
                for f in forces {
                    *f = shift(translation, p.rotate_force(&motion.rotate_force(f)));
                }
            }
            ParentTransform::General(x) => {
                for f in forces {
                    *f = x.act_force(f);
                }
            }
        }
    }
}
