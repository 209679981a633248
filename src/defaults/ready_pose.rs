//! A start configuration chosen by the tool: inside every joint's limits and well
//! conditioned for the task.

use super::dense_budget::dense_count;
use crate::decompositions::{NotConverged, singular_values, symmetric_eigenvalues};
use crate::dynamics::crba;
use crate::kinematics::{TaskKinematics, TaskSpace};
use crate::model::Robot;
use crate::tuning::halton_point;
use crate::workspace::Workspace;
use nalgebra::DMatrix;
use std::f64::consts::PI;

/// Candidates come from the middle of each joint's range, this fraction of it wide.
const CENTRAL_FRACTION: f64 = 0.6;
/// Halton candidates tried besides the centre of the ranges.
const CANDIDATES: u64 = 512;
/// The fewest candidates whose inertia coupling is computed, however long the chain.
const LEAST_COUPLED: usize = 16;
/// Below |cos pitch| = 1/2 (pitch beyond +-60 degrees) a pose is too near the
/// roll-pitch-yaw singularity to start from.
pub const MIN_COS_PITCH: f64 = 0.5;

/// The range a joint's start position is chosen in: its limits, or one turn for a
/// joint without limits (0.2 m for a prismatic one).
pub fn joint_range(robot: &Robot, i: usize) -> (f64, f64) {
    let joint = &robot.joints[i];
    if joint.limits.has_position_limits() && joint.limits.upper.is_finite() && joint.limits.lower.is_finite()
    {
        (joint.limits.lower, joint.limits.upper)
    } else if joint.kind.is_prismatic() {
        (-0.1, 0.1)
    } else {
        (-PI, PI)
    }
}

/// How well the task Jacobian is conditioned at q: sigma_min / sigma_max of W J, W
/// dividing position rows by `length` so that metres and radians weigh alike. None
/// at the roll-pitch-yaw singularity or with pitch beyond [`MIN_COS_PITCH`], and where the
/// singular values do not converge (a Jacobian past the ranges the loader accepts).
pub struct Conditioning {
    task: TaskKinematics,
    scaled: DMatrix<f64>,
    length: f64,
}

impl Conditioning {
    pub fn new(robot: &Robot, task: TaskSpace) -> Self {
        let m = task.dim();
        Conditioning {
            task: TaskKinematics::new(task, robot),
            scaled: DMatrix::zeros(m, robot.dof()),
            length: chain_length(robot).max(1e-3),
        }
    }

    pub fn at(&mut self, robot: &Robot, ws: &mut Workspace, q: &[f64]) -> Option<f64> {
        self.task.compute_at_rest(robot, ws, q).ok()?;
        let space = self.task.space;
        if space == TaskSpace::Pose && self.task.x[4].cos().abs() < MIN_COS_PITCH {
            return None;
        }
        self.scaled.copy_from(&self.task.jacobian);
        for j in 0..space.dim() {
            if !space.is_angle(j) {
                self.scaled.row_mut(j).scale_mut(1.0 / self.length);
            }
        }
        // A finite Jacobian converges; one that does not is unusable here, like a singularity.
        let singular = singular_values(&self.scaled).ok()?;
        Some(singular.min() / singular.max())
    }

    /// x(q) of the last [`Conditioning::at`].
    pub fn x(&self) -> &[f64] {
        self.task.x.as_slice()
    }

    pub fn space(&self) -> TaskSpace {
        self.task.space
    }
}

/// The length of the chain: the distances between consecutive joint origins and from
/// the last one to the tip, an upper bound of the reach about the first joint.
pub fn chain_length(robot: &Robot) -> f64 {
    let links: f64 = robot.joints[1..]
        .iter()
        .map(|j| j.placement.translation.norm())
        .sum();
    links + robot.tip_placement.translation.norm()
}

/// A ready pose's score beyond its conditioning: poses near the middle of the joint
/// ranges, and (for 3-D tasks, gravity along -z) with the tip above the first joint,
/// look like what an operator would call ready. `offset` is the RMS distance from the
/// middle in half ranges.
fn posture(offset: f64, tip_above_first_joint: Option<bool>) -> f64 {
    let height = match tip_above_first_joint {
        Some(false) => 0.6,
        _ => 1.0,
    };
    (1.0 - 0.5 * offset) * height
}

/// How evenly the joints' inertia is coupled at q: lambda_min / lambda_max of
/// D^-1/2 M D^-1/2, D = diag(M). It bounds the ratio of the slowest to the fastest
/// velocity mode of drives tuned to one bandwidth, and so how fast the loop can be
/// inside the co-simulation step limit.
fn inertia_coupling(robot: &Robot, ws: &mut Workspace, q: &[f64]) -> Result<f64, NotConverged> {
    let m = crba(robot, ws, q);
    let n = robot.dof();
    let normalized = DMatrix::from_fn(n, n, |r, c| m[(r, c)] / (m[(r, r)] * m[(c, c)]).sqrt());
    let eigenvalues = symmetric_eigenvalues(&normalized)?;
    Ok(eigenvalues.min() / eigenvalues.max())
}

/// Start configurations in the middle of the joint ranges, best first: the geometric
/// mean of the task Jacobian's conditioning (see [`Conditioning`]) and of the
/// [`inertia_coupling`], times [`posture`]; those at or near a singularity are left out.
/// The coupling (at most 1) takes an n x n eigendecomposition: a long chain gets it only
/// for the candidates whose score could be the highest ([`dense_count`]), the rest are
/// left out.
pub fn ready_pose_candidates(
    robot: &Robot,
    task: TaskSpace,
    ws: &mut Workspace,
) -> Result<Vec<(f64, Vec<f64>)>, NotConverged> {
    let n = robot.dof();
    let ranges: Vec<(f64, f64)> = (0..n).map(|i| joint_range(robot, i)).collect();
    let mut conditioning = Conditioning::new(robot, task);
    let mut unit = vec![0.5; n];
    // (the score's bound sqrt(conditioning) * posture, conditioning, posture, q)
    let mut bounded = Vec::new();
    for index in 0..=CANDIDATES {
        if index > 0 {
            halton_point(index, &mut unit);
        }
        let q: Vec<f64> = unit
            .iter()
            .zip(&ranges)
            .map(|(u, (lo, hi))| {
                let centre = 0.5 * (lo + hi);
                centre + (u - 0.5) * CENTRAL_FRACTION * (hi - lo)
            })
            .collect();
        let Some(score) = conditioning.at(robot, ws, &q).filter(|&c| c > 0.0) else {
            continue;
        };
        let offset = (unit.iter().map(|u| (2.0 * u - 1.0).powi(2)).sum::<f64>() / n as f64).sqrt();
        let above = matches!(task, TaskSpace::Pose | TaskSpace::Position)
            .then(|| ws.tip_placement.translation.z > ws.placements[0].translation.z);
        let posture = posture(offset, above);
        bounded.push((score.sqrt() * posture, score, posture, q));
    }
    bounded.sort_by(|a, b| b.0.total_cmp(&a.0));
    bounded.truncate(dense_count(n, bounded.len(), LEAST_COUPLED));
    let mut candidates = Vec::with_capacity(bounded.len());
    for (_, score, posture, q) in bounded {
        let coupling = inertia_coupling(robot, ws, &q)?;
        candidates.push(((score * coupling).sqrt() * posture, q));
    }
    candidates.sort_by(|a, b| b.0.total_cmp(&a.0));
    Ok(candidates)
}
