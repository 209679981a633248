//! The immutable robot model: a serial chain of 1-DoF joints from the URDF root
//! link to a tip link, each carrying the rigid body (links merged) that moves with it.

mod close_names;
mod drive_file;
mod drive_train;
mod error;
mod inertial_check;
pub mod input_limits;
mod principal_moments;
mod shipped_drives;
mod transmissions;
mod urdf;
mod urdf_elements;
mod warning;

pub use close_names::{close_names, did_you_mean};
pub use drive_file::{DriveFileError, drive_file_beside};
pub use drive_train::{DEFAULT_COULOMB_WIDTH, DriveTrain, UrdfDrive};
pub use error::{LoadError, ModelError};
pub use shipped_drives::{DriveFileChoice, SHIPPED_DRIVE_FILES, ShippedDriveFile};
pub use warning::ModelWarning;

use crate::spatial::{Inertia, Motion, Transform, Turn, skew};
use nalgebra::{Matrix3, Vector3};

/// Standard gravity, pointing down the root link's z axis.
pub const DEFAULT_GRAVITY: Vector3<f64> = Vector3::new(0.0, 0.0, -9.81);

/// The robot embedded in the binary: the PUMA 560.
pub const DEFAULT_ROBOT_URDF: &str = include_str!("../../robots/puma560.urdf");

/// The embedded robot's drive file (motors, gears, friction, torque limits).
pub const DEFAULT_ROBOT_DRIVES: &str = include_str!("../../robots/puma560.drives.toml");

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    Revolute,
    /// A revolute joint without position limits.
    Continuous,
    Prismatic,
}

impl JointKind {
    pub fn is_prismatic(self) -> bool {
        self == JointKind::Prismatic
    }

    pub fn name(self) -> &'static str {
        match self {
            JointKind::Revolute => "revolute",
            JointKind::Continuous => "continuous",
            JointKind::Prismatic => "prismatic",
        }
    }
}

/// URDF `<limit>` values. urdf-rs cannot tell an absent limit from a zero one;
/// `has_position_limits` is false when lower == upper, or a limit is infinite.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLimits {
    pub lower: f64,
    pub upper: f64,
    pub effort: f64,
    pub velocity: f64,
}

impl JointLimits {
    pub fn has_position_limits(&self) -> bool {
        self.lower.is_finite() && self.upper.is_finite() && self.lower < self.upper
    }
}

#[derive(Clone, Debug)]
pub struct Joint {
    pub name: String,
    pub kind: JointKind,
    /// Unit axis in the joint frame.
    pub axis: Vector3<f64>,
    /// The joint frame at q = 0 in the previous joint's frame (the root link's for joint 0).
    pub placement: Transform,
    pub limits: JointLimits,
    /// The motor, gear and friction behind the joint, referred to the joint.
    pub drive: DriveTrain,
    /// What the URDF said about the drive, which a drive file completes.
    pub urdf_drive: UrdfDrive,
    // placement.rotation times [a] and [a]^2, so that the joint transform is
    // R(q) = R0 + sin q R0[a] + (1 - cos q) R0[a]^2 (Rodrigues) without a matrix product.
    rotation_sin: Matrix3<f64>,
    rotation_versine: Matrix3<f64>,
    /// Some(k) when the axis is the unit vector e_k of the joint frame (UR5's and the
    /// Panda's all are): a rotation about it then turns two columns of the rotation
    /// before it, and the world axis is column k of the joint's world rotation.
    axis_column: Option<usize>,
    /// The placement has no rotation (URDF rpy = 0 0 0), so it adds only its offset.
    placement_is_translation: bool,
    /// The placement rotation when it is a turn about a coordinate axis (and not 1).
    placement_turn: Option<Turn>,
}

impl Joint {
    pub fn new(
        name: String,
        kind: JointKind,
        axis: Vector3<f64>,
        placement: Transform,
        limits: JointLimits,
        urdf_drive: UrdfDrive,
    ) -> Self {
        let a = skew(&axis);
        Joint {
            name,
            kind,
            axis,
            placement,
            limits,
            drive: DriveTrain::from_urdf(&urdf_drive),
            urdf_drive,
            rotation_sin: placement.rotation * a,
            rotation_versine: placement.rotation * a * a,
            axis_column: (0..3).find(|&k| axis == Vector3::ith(k, 1.0)),
            placement_is_translation: placement.rotation == Matrix3::identity(),
            placement_turn: Turn::from_rotation(&placement.rotation)
                .filter(|_| placement.rotation != Matrix3::identity()),
        }
    }

    /// The joint frame in the world at joint position `q`, `parent * self.transform(q)`
    /// with `parent` the previous joint frame in the world, without the products by
    /// the zeros of a coordinate axis or of an unrotated placement.
    #[inline]
    pub fn place(&self, parent: &Transform, q: f64) -> Transform {
        let axis_column = match (self.kind, self.axis_column) {
            (JointKind::Prismatic, _) => None,
            (_, Some(k)) => Some(k),
            (_, None) => return *parent * self.transform(q),
        };
        let fixed = if self.placement_is_translation {
            parent.rotation
        } else {
            parent.rotation * self.placement.rotation
        };
        let origin = parent.rotation * self.placement.translation + parent.translation;
        let Some(k) = axis_column else {
            return Transform::new(fixed, origin + self.world_axis(&fixed) * q);
        };
        // libm's sincos (musl's, in Rust) inlines: a third cheaper than a call into the
        // host's libm, and the same bits on every host.
        let (s, c) = libm::sincos(q);
        let rotation = match k {
            0 => turn_columns::<1, 2>(&fixed, s, c),
            1 => turn_columns::<2, 0>(&fixed, s, c),
            _ => turn_columns::<0, 1>(&fixed, s, c),
        };
        Transform::new(rotation, origin)
    }

    /// The joint's motion subspace S in the world, given its world placement `m`: a unit
    /// twist about the axis through m's origin, or along the axis.
    #[inline]
    pub fn world_motion_subspace(&self, m: &Transform) -> Motion {
        let axis = self.world_axis(&m.rotation);
        if self.kind.is_prismatic() {
            Motion::new(axis, Vector3::zeros())
        } else {
            Motion::new(m.translation.cross(&axis), axis)
        }
    }

    /// The joint axis in the world, given the world rotation of the joint frame (or,
    /// the same for this axis, of the frame before the joint's motion).
    #[inline]
    pub fn world_axis(&self, rotation: &Matrix3<f64>) -> Vector3<f64> {
        match self.axis_column {
            Some(k) => rotation.column(k).into_owned(),
            None => rotation * self.axis,
        }
    }

    /// For a revolute joint about a coordinate axis whose placement rotation is 1 or a
    /// coordinate turn: `transform(q)` as the turn by q, then the placement turn (None
    /// for 1), then the placement translation.
    #[inline]
    pub(crate) fn turns(&self, q: f64) -> Option<(Turn, Option<Turn>)> {
        let axis = self.axis_column.filter(|_| !self.kind.is_prismatic())?;
        if !self.placement_is_translation && self.placement_turn.is_none() {
            return None;
        }
        let (sin, cos) = libm::sincos(q);
        Some((Turn { axis, sin, cos }, self.placement_turn))
    }

    /// Some(k) when the axis is the joint frame's e_k.
    #[inline]
    pub(crate) fn axis_column(&self) -> Option<usize> {
        self.axis_column
    }

    /// The joint frame in the previous joint's frame at joint position `q`.
    #[inline]
    pub fn transform(&self, q: f64) -> Transform {
        match self.kind {
            JointKind::Prismatic => Transform::new(
                self.placement.rotation,
                self.placement.translation + self.placement.rotation * self.axis * q,
            ),
            JointKind::Revolute | JointKind::Continuous => {
                let (s, c) = libm::sincos(q);
                Transform::new(
                    self.placement.rotation + self.rotation_sin * s + self.rotation_versine * (1.0 - c),
                    self.placement.translation,
                )
            }
        }
    }
}

/// `rotation * R_k(q)` for the rotation R_k about e_k, (I, J, k) cyclic, given sin q
/// and cos q: R_k sends e_I to c e_I + s e_J and e_J to c e_J - s e_I.
#[inline]
fn turn_columns<const I: usize, const J: usize>(rotation: &Matrix3<f64>, s: f64, c: f64) -> Matrix3<f64> {
    let (column_i, column_j) = (rotation.column(I), rotation.column(J));
    let mut turned = *rotation;
    turned.set_column(I, &(column_i * c + column_j * s));
    turned.set_column(J, &(column_j * c - column_i * s));
    turned
}

/// Where a URDF link sits: rigidly attached to the body of `joint` (None: the fixed base).
#[derive(Clone, Debug)]
pub struct LinkFrame {
    pub name: String,
    pub joint: Option<usize>,
    /// The link frame in that joint's frame (in the root link frame for the base).
    pub placement: Transform,
}

#[derive(Clone, Debug)]
pub struct Robot {
    pub name: String,
    pub root_link: String,
    pub tip_link: String,
    /// The chain's moving joints, base to tip.
    pub joints: Vec<Joint>,
    /// The spatial inertia moving with each joint, in its joint frame: the link it
    /// drives, links fixed to it, and subtrees hanging off on locked joints.
    pub bodies: Vec<Inertia>,
    /// The tip link frame in the last joint's frame.
    pub tip_placement: Transform,
    /// Every link of the URDF and the body it moves with.
    pub links: Vec<LinkFrame>,
    /// Movable joints off the chain, locked at 0; their links are rigid payload of the
    /// chain joint above them (none for those that stay with the base).
    pub locked_joints: Vec<String>,
    /// Gravity acceleration in the root link frame.
    pub gravity: Vector3<f64>,
    /// What the loader mended or ignored in the URDF; whoever loads the robot for a user
    /// says them once (an FMU ignores them: its export said them).
    pub warnings: Vec<ModelWarning>,
}

impl Robot {
    /// The number of degrees of freedom.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    pub fn total_mass(&self) -> f64 {
        self.bodies.iter().map(|b| b.mass).sum()
    }

    /// Checks that a joint-space vector has one entry per joint.
    pub fn check_len(&self, what: &'static str, v: &[f64]) -> Result<(), ModelError> {
        if v.len() == self.dof() {
            Ok(())
        } else {
            Err(ModelError::SizeMismatch {
                input: what,
                len: v.len(),
                required: self.dof(),
            })
        }
    }

    /// The embedded default robot with its drive trains.
    pub fn default_robot() -> Robot {
        let mut robot = Robot::from_urdf_str(DEFAULT_ROBOT_URDF, None).expect("the embedded robot is valid");
        robot
            .apply_drive_file(DEFAULT_ROBOT_DRIVES)
            .expect("the embedded drive file is valid");
        robot
    }

    /// Every joint's drive train, base to tip.
    pub fn drives(&self) -> Vec<DriveTrain> {
        self.joints.iter().map(|j| j.drive).collect()
    }

    /// Drops what the URDF says about friction: rigid joints with the URDF's torque
    /// limits, the paper's plant M qdd + C qd + g = tau.
    pub fn make_rigid(&mut self) {
        for joint in &mut self.joints {
            joint.drive = DriveTrain {
                gear_ratio: joint.drive.gear_ratio,
                torque_limit: joint.drive.torque_limit,
                ..DriveTrain::RIGID
            };
        }
    }

    /// Replaces every joint's drive train (e.g. with those an export recorded).
    pub fn set_drives(&mut self, drives: &[DriveTrain]) -> Result<(), ModelError> {
        if drives.len() != self.dof() {
            return Err(ModelError::SizeMismatch {
                input: "drive trains",
                len: drives.len(),
                required: self.dof(),
            });
        }
        for (joint, drive) in self.joints.iter_mut().zip(drives) {
            joint.drive = *drive;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn place_is_the_product_with_the_joint_transform() {
        let parent = Transform::from_xyz_rpy([0.3, -0.2, 0.5], [0.4, -1.1, 2.0]);
        let axes = [
            Vector3::x(),
            Vector3::y(),
            Vector3::z(),
            Vector3::new(0.6, 0.0, -0.8),
        ];
        let limits = JointLimits {
            lower: -1.0,
            upper: 1.0,
            effort: 1.0,
            velocity: 1.0,
        };
        for kind in [JointKind::Revolute, JointKind::Prismatic] {
            for axis in axes {
                for rpy in [[0.0; 3], [std::f64::consts::FRAC_PI_2, 0.0, -0.3]] {
                    let placement = Transform::from_xyz_rpy([0.1, 0.0, 0.2], rpy);
                    let joint = Joint::new("j".into(), kind, axis, placement, limits, UrdfDrive::default());
                    for q in [-2.5, 0.0, 0.7] {
                        let expected = parent * joint.transform(q);
                        let placed = joint.place(&parent, q);
                        assert!((placed.rotation - expected.rotation).amax() < 1e-15);
                        assert!((placed.translation - expected.translation).amax() < 1e-15);
                        let axis_in_world = expected.rotation * axis;
                        assert!((joint.world_axis(&placed.rotation) - axis_in_world).amax() < 1e-15);
                    }
                }
            }
        }
    }
}
