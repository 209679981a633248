use crate::control::trajectory::Trajectory;
use crate::decompositions::NotConverged;
use crate::kinematics::{IkError, InverseKinematics, Reach, TaskSpace};
use crate::model::Robot;
use crate::workspace::Workspace;
use std::f64::consts::FRAC_PI_2;
use std::fmt;

/// Longest straight move of the IK target between two solves (m or rad): short
/// enough that Newton's method stays on the branch it starts from.
const CONTINUATION_STEP: f64 = 0.02;

/// A configuration of the region, found by IK: h(q) = xd(t) + offset, |offset| <= radius.
#[derive(Clone, Debug, PartialEq)]
pub struct RegionPoint {
    pub t: f64,
    pub offset: Vec<f64>,
    pub q: Vec<f64>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum RegionError {
    /// The trajectory's start xd(t0) is not reached from q0.
    StartUnreachable { q0: Vec<f64>, error: Box<IkError> },
    /// A point of the tube lies beyond the sum of the link lengths from the first joint.
    OutOfReach {
        t: f64,
        offset: Vec<f64>,
        joint: String,
        distance: f64,
        reach: f64,
    },
    /// IK failed for a task point of the tube (outside the workspace or at a
    /// singularity).
    InverseKinematics { t: f64, offset: Vec<f64>, residual: f64 },
    /// The tube point needs a joint beyond its position limits.
    JointLimit {
        t: f64,
        offset: Vec<f64>,
        error: Box<IkError>,
    },
    /// The tube reaches pitch = +-pi/2, where roll-pitch-yaw rates are undefined.
    RpySingularity { t: f64, pitch: f64, radius: f64 },
    /// sigma_min(J) / kJ fell below [`super::SINGULAR_RATIO`].
    KinematicSingularity {
        t: f64,
        q: Vec<f64>,
        sigma_min: f64,
        jacobian: f64,
    },
    /// The decomposition that gives `figure` did not converge at a region point.
    NotConverged {
        t: f64,
        q: Vec<f64>,
        figure: &'static str,
        error: Box<NotConverged>,
    },
    /// A drive gains' pattern without one finite value > 0 per joint.
    DrivePattern { pattern: Vec<f64>, joints: usize },
}

impl fmt::Display for RegionError {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        match self {
            RegionError::DrivePattern { pattern, joints } => write!(
                f,
                "the drive pattern {pattern:?} must have one finite value > 0 per joint ({joints})"
            ),
            RegionError::StartUnreachable { q0, error } => write!(
                f,
                "the trajectory's start is not reached from q0 = {q0:?}: {error}; give a --q0 nearer to it"
            ),
            RegionError::OutOfReach {
                t,
                offset,
                joint,
                distance,
                reach,
            } => write!(
                f,
                "the point xd({t:.6} s) + {offset:?} is out of reach: it is {distance:.4} m from the origin of joint '{joint}', and no configuration puts the tip farther than {reach:.4} m from there (the sum of the link lengths); it is at least {:.4} m beyond the workspace: move the trajectory (or shrink --tube) by that much",
                distance - reach
            ),
            RegionError::InverseKinematics { t, offset, residual } => write!(
                f,
                "inverse kinematics failed at t = {t:.6} s for the tube point xd(t) + {offset:?} (task error {residual:.3e}): the tube leaves the workspace or reaches a singularity; use a smaller --tube or move the trajectory"
            ),
            RegionError::JointLimit { t, offset, error } => write!(
                f,
                "the tube point xd({t:.6} s) + {offset:?} is out of reach within the joint limits: {error}; use a smaller --tube, another --q0 or move the trajectory"
            ),
            RegionError::RpySingularity { t, pitch, radius } => write!(
                f,
                "the tube reaches the roll-pitch-yaw singularity: at t = {t:.6} s the desired pitch {pitch} rad is within the tube radius {radius} of +-pi/2; use the position task or a smaller tube"
            ),
            RegionError::KinematicSingularity {
                t,
                q,
                sigma_min,
                jacobian,
            } => write!(
                f,
                "the tube reaches a kinematic singularity: at t = {t:.6} s, q = {q:.6?}, sigma_min(J) = {sigma_min:.3e} is below {} kJ = {:.3e}; use a smaller --tube or move the trajectory away from it",
                super::SINGULAR_RATIO,
                super::SINGULAR_RATIO * jacobian
            ),
            RegionError::NotConverged { t, q, figure, error } => write!(
                f,
                "the figure {figure} of the region point t = {t:.6} s, q = {q:.6?} could not be computed: {error}; the robot's masses, lengths or limits give the dynamics there non-finite or extreme values"
            ),
        }
    }
}

impl std::error::Error for RegionError {}

/// The region of a task: the joint configurations whose task point lies within
/// `radius` (Euclidean, in task coordinates) of xd(t) for some t in one pass of the
/// trajectory, on the IK branch connected to q0. It is explored through its
/// parametrisation (t, offset) -> q: IK of xd(t) + offset by continuation from a
/// nearby configuration, so that every point it gives satisfies the region constraint.
#[derive(Clone)]
pub struct Region<'a> {
    pub space: TaskSpace,
    pub trajectory: &'a Trajectory,
    pub radius: f64,
    /// The trajectory's own configurations (offset 0) at evenly spaced times of the
    /// pass, followed from q0.
    pub centre: Vec<RegionPoint>,
    ik: InverseKinematics,
    target: Vec<f64>,
}

impl<'a> Region<'a> {
    /// Follows the trajectory from q0 at `times` evenly spaced instants (one for a
    /// constant trajectory).
    pub fn new(
        robot: &Robot,
        ws: &mut Workspace,
        space: TaskSpace,
        trajectory: &'a Trajectory,
        radius: f64,
        q0: &[f64],
        times: usize,
    ) -> Result<Self, RegionError> {
        assert!(radius > 0.0, "the tube radius is > 0");
        let m = space.dim();
        let mut region = Region {
            space,
            trajectory,
            radius,
            centre: Vec::new(),
            ik: InverseKinematics::new(space, robot),
            target: vec![0.0; m],
        };
        let (t0, t1) = region.pass();
        let count = if t1 > t0 { times.max(2) } else { 1 };
        let time = |i: usize| {
            if count == 1 {
                t0
            } else {
                t0 + (t1 - t0) * i as f64 / (count - 1) as f64
            }
        };
        for i in 0..count {
            region.check_pitch(time(i), &trajectory.at(time(i)).0)?;
        }
        let mut q = q0.to_vec();
        let (start, _, _) = trajectory.at(t0);
        let no_offset = vec![0.0; m];
        if let Err(error) = region.ik.follow(robot, ws, &start, &mut q, CONTINUATION_STEP) {
            out_of_reach(robot, space, &start, t0, &no_offset)?;
            return Err(RegionError::StartUnreachable {
                q0: q0.to_vec(),
                error: Box::new(error),
            });
        }
        for i in 0..count {
            let t = time(i);
            let (xd, _, _) = trajectory.at(t);
            if let Err(error) = region.ik.follow(robot, ws, &xd, &mut q, CONTINUATION_STEP) {
                out_of_reach(robot, space, &xd, t, &no_offset)?;
                return Err(ik_failure(t, no_offset, radius, error));
            }
            region.centre.push(RegionPoint {
                t,
                offset: vec![0.0; m],
                q: q.clone(),
            });
        }
        Ok(region)
    }

    /// [t0, t1] of one pass of the trajectory.
    pub fn pass(&self) -> (f64, f64) {
        let t0 = self.trajectory.t_start;
        (t0, t0 + self.trajectory.duration())
    }

    /// The configuration with h(q) = xd(t) + offset, followed from a nearby `seed`.
    pub fn point(
        &mut self,
        robot: &Robot,
        ws: &mut Workspace,
        t: f64,
        offset: &[f64],
        seed: &RegionPoint,
    ) -> Result<RegionPoint, RegionError> {
        debug_assert!(offset.iter().map(|u| u * u).sum::<f64>().sqrt() <= self.radius * (1.0 + 1e-12));
        let (xd, _, _) = self.trajectory.at(t);
        for (target, (x, u)) in self.target.iter_mut().zip(xd.iter().zip(offset)) {
            *target = x + u;
        }
        let mut q = seed.q.clone();
        let target = std::mem::take(&mut self.target);
        let solved = self.ik.follow(robot, ws, &target, &mut q, CONTINUATION_STEP);
        let reach = match solved {
            Ok(_) => Ok(()),
            Err(_) => out_of_reach(robot, self.space, &target, t, offset),
        };
        // Given back before any return, so that the region serves the next point.
        self.target = target;
        reach?;
        solved.map_err(|e| ik_failure(t, offset.to_vec(), self.radius, e))?;
        Ok(RegionPoint {
            t,
            offset: offset.to_vec(),
            q,
        })
    }

    /// Refuses a tube that reaches pitch = +-pi/2 (mod pi) around xd(t).
    fn check_pitch(&self, t: f64, xd: &[f64]) -> Result<(), RegionError> {
        if self.space != TaskSpace::Pose {
            return Ok(());
        }
        let pitch = xd[4];
        let to_singularity = ((pitch - FRAC_PI_2).rem_euclid(std::f64::consts::PI))
            .min(std::f64::consts::PI - (pitch - FRAC_PI_2).rem_euclid(std::f64::consts::PI));
        if to_singularity <= self.radius {
            return Err(RegionError::RpySingularity {
                t,
                pitch,
                radius: self.radius,
            });
        }
        Ok(())
    }
}

/// Err(OutOfReach) when `target`, the point xd(t) + offset the inverse kinematics missed,
/// lies beyond the arm's reach.
fn out_of_reach(
    robot: &Robot,
    space: TaskSpace,
    target: &[f64],
    t: f64,
    offset: &[f64],
) -> Result<(), RegionError> {
    let reach = Reach::of(robot);
    match reach.beyond(space, target) {
        Some((distance, _)) => Err(RegionError::OutOfReach {
            t,
            offset: offset.to_vec(),
            joint: robot.joints[0].name.clone(),
            distance,
            reach: reach.radius,
        }),
        None => Ok(()),
    }
}

fn ik_failure(t: f64, offset: Vec<f64>, radius: f64, error: IkError) -> RegionError {
    match error {
        IkError::NoConvergence { residual } => RegionError::InverseKinematics { t, offset, residual },
        IkError::TooFar { distance, .. } => RegionError::InverseKinematics {
            t,
            offset,
            residual: distance,
        },
        IkError::AtJointLimit { .. } => RegionError::JointLimit {
            t,
            offset,
            error: Box::new(error),
        },
        IkError::Rpy(singular) => RegionError::RpySingularity {
            t,
            pitch: singular.pitch,
            radius,
        },
    }
}
