use super::{RpySingularity, TaskKinematics, TaskSpace};
use crate::model::Robot;
use crate::workspace::Workspace;
use nalgebra::{DMatrix, DVector};
use std::f64::consts::{PI, TAU};
use std::fmt;

/// Converged when the task error is below this (m or rad).
pub const IK_TOLERANCE: f64 = 1e-10;
const MAX_ITERATIONS: usize = 100;
/// Initial Levenberg-Marquardt damping, relative to the mean of diag(J J^T).
const INITIAL_DAMPING: f64 = 1e-6;
/// Damping is multiplied or divided by this after a rejected or accepted step.
const DAMPING_FACTOR: f64 = 10.0;
/// Above this damping the step is negligible: the solver is stuck.
const MAX_DAMPING: f64 = 1e12;
/// Most waypoints [`InverseKinematics::follow`] solves: 200 m at the 0.02 its callers
/// step by, farther than any arm reaches; a farther target is refused, not followed.
pub const MAX_CONTINUATION_STEPS: usize = 10_000;

#[derive(Clone, Debug, PartialEq)]
pub enum IkError {
    /// The task error did not go below [`IK_TOLERANCE`].
    NoConvergence {
        residual: f64,
    },
    /// The error stopped falling with a joint held at a position limit: the target
    /// needs that joint beyond it.
    AtJointLimit {
        joint: String,
        q: f64,
        lower: f64,
        upper: f64,
        residual: f64,
    },
    Rpy(RpySingularity),
    /// The target is more than [`MAX_CONTINUATION_STEPS`] steps of `max_step` away.
    TooFar {
        distance: f64,
        max_step: f64,
    },
}

impl fmt::Display for IkError {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        match self {
            IkError::NoConvergence { residual } => write!(
                f,
                "inverse kinematics did not converge (task error {residual:.3e}, tolerance {IK_TOLERANCE:e})"
            ),
            IkError::AtJointLimit {
                joint,
                q,
                lower,
                upper,
                residual,
            } => write!(
                f,
                "inverse kinematics needs joint '{joint}' beyond its limits [{lower}, {upper}] (it stopped at {q}, task error {residual:.3e})"
            ),
            IkError::Rpy(singular) => singular.fmt(f),
            IkError::TooFar { distance, max_step } => write!(
                f,
                "the inverse kinematics target is {distance:.4e} (task units) from the tip, more than {MAX_CONTINUATION_STEPS} continuation steps of {max_step}: a target must lie within the arm's reach"
            ),
        }
    }
}

impl std::error::Error for IkError {}

/// An angle folded into (-pi, pi].
pub fn wrap_angle(angle: f64) -> f64 {
    // Most angles are in range already: exact, and no call to fmod.
    if -PI < angle && angle <= PI {
        return angle;
    }
    let folded = (angle + PI).rem_euclid(TAU) - PI;
    if folded == -PI { PI } else { folded }
}

/// `target - x` with the roll-pitch-yaw rows of the pose task folded into (-pi, pi],
/// so that an error across the +-pi cut is small.
pub fn task_error(space: TaskSpace, target: &[f64], x: &DVector<f64>, error: &mut DVector<f64>) {
    for j in 0..x.len() {
        let e = target[j] - x[j];
        error[j] = if space.is_angle(j) { wrap_angle(e) } else { e };
    }
}

/// Inverse kinematics of a task: the joint positions q with h(q) = target, found by
/// damped Newton (Levenberg-Marquardt) steps dq = J^T (J J^T + mu I)^-1 (target - h(q))
/// from a seed. For n > m each step is the minimum-norm one, so q stays near the seed.
/// Joint position limits are kept by projection: every trial is clipped into the
/// limits, and a joint at a limit that the error pulls further out is held (its column
/// of J left out of the step), so the other joints make up for it (an active set).
/// [`InverseKinematics::follow`] moves the target in short straight steps from h(seed),
/// so that the solution is the one connected to the seed (continuation), not a
/// different branch (elbow up/down) Newton's method may jump to.
#[derive(Clone)]
pub struct InverseKinematics {
    pub task: TaskKinematics,
    error: DVector<f64>,
    trial_error: DVector<f64>,
    normal: DMatrix<f64>,
    trial: Vec<f64>,
    waypoint: Vec<f64>,
    /// J with the columns of held joints zeroed.
    free_jacobian: DMatrix<f64>,
    held: Vec<bool>,
}

impl InverseKinematics {
    pub fn new(space: TaskSpace, robot: &Robot) -> Self {
        let (n, m) = (robot.dof(), space.dim());
        InverseKinematics {
            task: TaskKinematics::new(space, robot),
            error: DVector::zeros(m),
            trial_error: DVector::zeros(m),
            normal: DMatrix::zeros(m, m),
            trial: vec![0.0; n],
            waypoint: vec![0.0; m],
            free_jacobian: DMatrix::zeros(m, n),
            held: vec![false; n],
        }
    }

    /// Evaluates x(q) and J(q) into `self.task`.
    pub fn evaluate(&mut self, robot: &Robot, ws: &mut Workspace, q: &[f64]) -> Result<(), RpySingularity> {
        self.task.compute_at_rest(robot, ws, q)
    }

    /// Solves h(q) = target by damped Newton from `q` (updated in place); returns the
    /// final task error norm.
    pub fn solve(
        &mut self,
        robot: &Robot,
        ws: &mut Workspace,
        target: &[f64],
        q: &mut [f64],
    ) -> Result<f64, IkError> {
        let space = self.task.space;
        self.evaluate(robot, ws, q).map_err(IkError::Rpy)?;
        task_error(space, target, &self.task.x, &mut self.error);
        let mut residual = self.error.norm();
        let mut damping = INITIAL_DAMPING;
        for _ in 0..MAX_ITERATIONS {
            if residual < IK_TOLERANCE {
                return Ok(residual);
            }
            self.hold_joints_at_limits(robot, q);
            let j = &self.free_jacobian;
            j.mul_to(&j.transpose(), &mut self.normal);
            let scale = self.normal.trace() / self.normal.nrows() as f64;
            // Retry with more damping until the step lowers the error.
            loop {
                if damping > MAX_DAMPING {
                    return Err(self.failure(robot, q, residual));
                }
                let mut damped = self.normal.clone();
                for r in 0..damped.nrows() {
                    damped[(r, r)] += damping * scale.max(f64::MIN_POSITIVE);
                }
                let Some(cholesky) = damped.cholesky() else {
                    damping *= DAMPING_FACTOR;
                    continue;
                };
                let step = self.free_jacobian.transpose() * cholesky.solve(&self.error);
                for (i, joint) in robot.joints.iter().enumerate() {
                    let l = &joint.limits;
                    let t = q[i] + step[i];
                    self.trial[i] = if l.has_position_limits() {
                        t.clamp(l.lower, l.upper)
                    } else {
                        t
                    };
                }
                let trial_residual = match self.task.compute_at_rest(robot, ws, &self.trial) {
                    Ok(()) => {
                        task_error(space, target, &self.task.x, &mut self.trial_error);
                        self.trial_error.norm()
                    }
                    Err(_) => f64::INFINITY,
                };
                // The last evaluation is the accepted point's, so `self.task` holds its Jacobian.
                if trial_residual < residual {
                    q.copy_from_slice(&self.trial);
                    std::mem::swap(&mut self.error, &mut self.trial_error);
                    residual = trial_residual;
                    damping = (damping / DAMPING_FACTOR).max(f64::EPSILON);
                    break;
                }
                damping *= DAMPING_FACTOR;
            }
        }
        if residual < IK_TOLERANCE {
            Ok(residual)
        } else {
            Err(self.failure(robot, q, residual))
        }
    }

    /// Holds the joints that sit at a limit while the error pulls them out (the
    /// steepest-descent direction J^T e points past the limit), and fills
    /// `free_jacobian` with the others' columns.
    fn hold_joints_at_limits(&mut self, robot: &Robot, q: &[f64]) {
        let j = &self.task.jacobian;
        self.free_jacobian.copy_from(j);
        for (i, joint) in robot.joints.iter().enumerate() {
            let l = &joint.limits;
            let pull = j.column(i).dot(&self.error);
            self.held[i] = l.has_position_limits()
                && ((q[i] <= l.lower && pull < 0.0) || (q[i] >= l.upper && pull > 0.0));
            if self.held[i] {
                self.free_jacobian.column_mut(i).fill(0.0);
            }
        }
    }

    /// Why the error did not fall below the tolerance: a joint held at its limit, or
    /// no convergence.
    fn failure(&self, robot: &Robot, q: &[f64], residual: f64) -> IkError {
        match self.held.iter().position(|&held| held) {
            Some(i) => {
                let joint = &robot.joints[i];
                IkError::AtJointLimit {
                    joint: joint.name.clone(),
                    q: q[i],
                    lower: joint.limits.lower,
                    upper: joint.limits.upper,
                    residual,
                }
            }
            None => IkError::NoConvergence { residual },
        }
    }

    /// Continuation from `q` to h(q) = target: the target moves from h(q) on a straight
    /// line in steps no longer than `max_step`, each solved from the previous solution.
    pub fn follow(
        &mut self,
        robot: &Robot,
        ws: &mut Workspace,
        target: &[f64],
        q: &mut [f64],
        max_step: f64,
    ) -> Result<f64, IkError> {
        let space = self.task.space;
        self.evaluate(robot, ws, q).map_err(IkError::Rpy)?;
        let start = self.task.x.clone();
        task_error(space, target, &start, &mut self.error);
        let distance = self.error.norm();
        let steps = (distance / max_step).ceil().max(1.0);
        if steps > MAX_CONTINUATION_STEPS as f64 {
            return Err(IkError::TooFar { distance, max_step });
        }
        let steps = steps as usize;
        let delta = self.error.clone();
        let mut residual = 0.0;
        for k in 1..=steps {
            let s = k as f64 / steps as f64;
            for (w, (x, d)) in self.waypoint.iter_mut().zip(start.iter().zip(delta.iter())) {
                *w = x + s * d;
            }
            let waypoint = std::mem::take(&mut self.waypoint);
            let solved = self.solve(robot, ws, &waypoint, q);
            self.waypoint = waypoint;
            residual = solved?;
        }
        Ok(residual)
    }
}
