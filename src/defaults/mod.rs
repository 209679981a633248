//! Defaults that make an exported closed loop run as it comes, in any tool: a start
//! configuration inside the joint limits and away from singularities, a small
//! circle about the tip's start pose as the desired motion, and drive and task
//! gains inside the co-simulation step limit of the separate PiDrive + Manipulator
//! pair (the DrivenManipulator gets the same, so both systems run the same loop).

mod dense_budget;
mod drive_bandwidth;
mod follow_path;
mod ready_pose;
mod start_circle;
mod start_table;
mod step_limit;

pub use drive_bandwidth::{DriveDefaults, IntegralRule, STEP_MARGIN, drive_defaults, velocity_modes};
pub use ready_pose::{Conditioning, chain_length, joint_range, ready_pose_candidates};
pub use start_circle::{PERIOD, RADII, circle, start_circle};
use start_table::start_table;
pub use step_limit::StepLimits;

use crate::contract::LoopParameters;
use crate::control::trajectory::{Shape, Trajectory};
use crate::control::trajectory_table::TrajectoryTable;
use crate::decompositions::NotConverged;
use crate::kinematics::TaskSpace;
use crate::model::Robot;
use crate::workspace::Workspace;
use std::sync::Arc;

/// Ready-pose candidates tried, best conditioned first, until one has a circle.
const CANDIDATES_TRIED: usize = 48;

/// The defaults and what they were derived from.
pub struct LoopDefaults {
    pub parameters: LoopParameters,
    pub drive: DriveDefaults,
    /// q0 was chosen by the tool (not given).
    pub chosen: bool,
    /// sigma_min / sigma_max of the scaled task Jacobian at q0 (see [`Conditioning`]).
    pub conditioning: f64,
    pub radius: f64,
}

#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum DefaultsError {
    /// The task has more coordinates than the chain has joints.
    #[error(
        "the {task} task has {} coordinates but the chain has only {n} joints; use a task with at most {n} coordinates (position: 3, planar-xy/xz/yz: 2)",
        task.dim()
    )]
    TaskTooLarge { task: TaskSpace, n: usize },
    #[error("q0[{index}] = {value} is outside the limits [{lower}, {upper}] of joint '{joint}'")]
    OutsideLimits {
        joint: String,
        index: usize,
        value: f64,
        lower: f64,
        upper: f64,
    },
    /// The given q0 is singular for the task.
    #[error(
        "q0 = {q0:?} is at a kinematic or roll-pitch-yaw singularity of the task (or pitch is beyond +-60 degrees); give another --q0"
    )]
    Singular { q0: Vec<f64> },
    /// The given q0 has no circle about x(q0).
    #[error("no default motion from q0 = {q0:?}: {reason}; give another --q0")]
    NoCircle { q0: Vec<f64>, reason: String },
    /// No candidate configuration had a circle.
    #[error(
        "no start configuration found that follows a small circle within the joint limits (the best tried: {reason}); give one with --q0"
    )]
    NoReadyPose { reason: String },
    /// No seed reached a start from which the arm follows the table.
    #[error(
        "no start configuration found from which the arm follows the table within its joint limits (from the best seed tried: {reason}); give a seed near the table's start with --q0"
    )]
    NoTableStart { reason: String },
    #[error("the defaults could not be computed: {0}")]
    NotConverged(#[from] NotConverged),
}

/// The defaults for `robot` and `task` at communication step `step`, from q0 if
/// given (else the best conditioned ready pose with a circle).
pub fn loop_defaults(
    robot: &Robot,
    task: TaskSpace,
    q0: Option<&[f64]>,
    step: f64,
) -> Result<LoopDefaults, DefaultsError> {
    loop_defaults_for(robot, task, q0, step, None)
}

/// [`loop_defaults`] for the desired motion `table` (from t = 0) instead of the start
/// circle: q0 (given, else each ready pose) is the seed of the inverse
/// kinematics onto the table's first sample, and the drive gains are chosen over the
/// configurations along the table.
pub fn loop_defaults_for(
    robot: &Robot,
    task: TaskSpace,
    q0: Option<&[f64]>,
    step: f64,
    table: Option<&Arc<TrajectoryTable>>,
) -> Result<LoopDefaults, DefaultsError> {
    let n = robot.dof();
    if task.dim() > n {
        return Err(DefaultsError::TaskTooLarge { task, n });
    }
    let mut ws = Workspace::new(robot);
    let mut conditioning = Conditioning::new(robot, task);
    let chosen = q0.is_none();
    let on_table = table.map(|table| Trajectory::table(table.clone(), 0.0));
    let motion = |ws: &mut Workspace, q: &[f64]| match (&on_table, table) {
        (Some(trajectory), Some(table)) => {
            let mut conditioning = Conditioning::new(robot, task);
            start_table(
                robot,
                ws,
                trajectory,
                table.spline().knots(),
                q,
                &mut conditioning,
            )
            .map(|path| (trajectory.clone(), path))
        }
        _ => start_circle(robot, task, ws, q),
    };
    let (q0, (trajectory, samples)) = match q0 {
        Some(q0) => {
            for (i, joint) in robot.joints.iter().enumerate() {
                let (lower, upper) = (joint.limits.lower, joint.limits.upper);
                if joint.limits.has_position_limits() && !(q0[i] >= lower && q0[i] <= upper) {
                    return Err(DefaultsError::OutsideLimits {
                        joint: joint.name.clone(),
                        index: i + 1,
                        value: q0[i],
                        lower,
                        upper,
                    });
                }
            }
            if conditioning.at(robot, &mut ws, q0).is_none_or(|c| c < 1e-6) {
                return Err(DefaultsError::Singular { q0: q0.to_vec() });
            }
            let (trajectory, samples) = motion(&mut ws, q0).map_err(|reason| DefaultsError::NoCircle {
                q0: q0.to_vec(),
                reason,
            })?;
            // On a table the start is the seed's solution on its first sample.
            (samples[0].clone(), (trajectory, samples))
        }
        None => {
            let mut last = format!(
                "every configuration tried is singular for the {task} task: the chain cannot move its coordinates independently anywhere; is it the task of this arm?"
            );
            let mut found = None;
            for (_, q) in ready_pose_candidates(robot, task, &mut ws)?
                .into_iter()
                .take(CANDIDATES_TRIED)
            {
                match motion(&mut ws, &q) {
                    Ok((trajectory, samples)) => {
                        found = Some((samples[0].clone(), (trajectory, samples)));
                        break;
                    }
                    Err(reason) => last = format!("q0 = {q:.4?}: {reason}"),
                }
            }
            found.ok_or(match table {
                None => DefaultsError::NoReadyPose { reason: last },
                Some(_) => DefaultsError::NoTableStart { reason: last },
            })?
        }
    };
    let score = conditioning.at(robot, &mut ws, &q0).unwrap_or(0.0);
    let drive = drive_defaults(
        robot,
        &mut ws,
        &samples,
        step,
        f64::INFINITY,
        IntegralRule::PerJoint,
    )?;
    let radius = match trajectory.shape {
        Shape::Circle { radius, .. } => radius,
        _ => 0.0,
    };
    Ok(LoopDefaults {
        parameters: LoopParameters {
            qd0: vec![0.0; n],
            drive: drive.gains.clone(),
            task_gain: vec![drive.task_gain; task.dim()],
            // A redundant arm is held near its start in the null space, as fast as the
            // task converges; without redundancy the term is zero anyway.
            null_space_gain: if n > task.dim() { drive.task_gain } else { 0.0 },
            q_rest: q0.clone(),
            trajectory,
            q0,
        },
        drive,
        chosen,
        conditioning: score,
        radius,
    })
}
