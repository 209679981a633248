use super::figures::{Bound, CertificateFigureEvaluator, CertificateFigures};
use crate::control::trajectory::Trajectory;
use crate::kinematics::{TaskKinematics, TaskSpace};
use crate::model::{DriveTrain, Robot};
use crate::progress::Progress;
use crate::tuning::region_search::{FigureSource, FreeJoints, RegionFigures, explore};
use crate::tuning::{Extreme, FrictionBounds, Region, RegionError, RegionPoint, SINGULAR_RATIO, Sampling};
use crate::workspace::Workspace;

/// A column of J counts as vanishing below this times ||J||.
pub const VANISHING_COLUMN: f64 = 1e-9;

/// How densely the certificate's bounds explore the region: four times the offsets of
/// the paper's bounds, since P1 has narrow maxima inside the tube.
pub const CERTIFICATE_SAMPLING: Sampling = Sampling {
    times: 128,
    offsets_per_time: 128,
    climb_starts: 3,
    climb_halvings: 7,
};

/// What the certificate's region bounds are computed for.
#[derive(Clone, Debug)]
pub struct CertificateProblem<'a> {
    pub robot: &'a Robot,
    pub space: TaskSpace,
    pub trajectory: &'a Trajectory,
    /// The configuration the inverse kinematics starts from (the branch's start).
    pub q0: Vec<f64>,
    /// rho: the region is |xd(t) - h(q)| <= rho.
    pub tube_radius: f64,
    /// k of the task gain K = k I (GL, kJKJ, kJpK, PL, PQ, P1 and PD depend on it).
    pub task_gain: f64,
    /// r_W: for n > m, the region also holds |q_W - q_W(t0)| <= r_W for the joints W the
    /// task does not move (A3).
    pub free_joint_radius: f64,
    /// The drive gains' pattern P = diag(w_i), one value per joint (scaled to min 1 here),
    /// or empty for equal gains: the bounds marked P hold for gains D >= d_min P (B1P).
    pub drive_pattern: Vec<f64>,
}

/// How the null space of J enters (A3).
#[derive(Clone, Debug, PartialEq)]
pub enum NullSpace {
    /// n = m.
    Square,
    /// n > m and the null space of J is spanned by the joints W (0-based) whose
    /// columns of J vanish on the region: the loop moves them only through v~ (E9),
    /// and the region holds their box.
    FreeJoints(FreeJoints),
    /// n > m otherwise: outside the certificate. `vanishing` are the joints whose
    /// columns vanish at the start, n - m = `needed` would be; `largest_column` is
    /// ||J_W|| where the region search found it largest, when W had the right size but
    /// its columns do not vanish everywhere.
    Unsupported {
        vanishing: Vec<usize>,
        needed: usize,
        largest_column: Option<Extreme>,
    },
}

/// The bounds of docs/certificate.md section 3 over the region of a tube, each with the
/// region point where it was reached.
#[derive(Clone, Debug, PartialEq)]
pub struct CertificateBounds {
    pub space: TaskSpace,
    pub dof: usize,
    pub tube_radius: f64,
    /// k of K = k I the bounds hold for.
    pub task_gain: f64,
    /// Configurations evaluated.
    pub samples: usize,
    pub null_space: NullSpace,
    /// One per [`Bound::ALL`], in that order.
    pub extremes: Vec<Extreme>,
    /// TQ_i = |p_i + g_i|, per joint: the torque the ideal motion asks of it (R9).
    pub joint_torque: Vec<Extreme>,
    /// The joints' names and drive trains (friction, torque limit), in the chain's order.
    pub joints: Vec<JointDrive>,
    /// The drive trains' friction: viscous inside p and (B5), Coulomb through FC (D3).
    pub friction: FrictionBounds,
    /// w_i of the pattern P the bounds marked P are for, min 1 (all 1 without one).
    pub drive_pattern: Vec<f64>,
}

/// A joint's name and its drive train, as the certificate covers it.
#[derive(Clone, Debug, PartialEq)]
pub struct JointDrive {
    pub name: String,
    pub drive: DriveTrain,
}

impl CertificateBounds {
    pub fn extreme(&self, bound: Bound) -> &Extreme {
        &self.extremes[bound.index()]
    }

    pub fn value(&self, bound: Bound) -> f64 {
        self.extreme(bound).value
    }
}

/// The bounds of [`Bound::ALL`], then each joint's torque.
impl RegionFigures for CertificateFigures {
    fn count(&self) -> usize {
        Bound::COUNT + self.joint_torque.len()
    }

    fn score(&self, k: usize) -> f64 {
        match k.checked_sub(Bound::COUNT) {
            Some(joint) => self.joint_torque[joint],
            None => self.bounds[k],
        }
    }
}

#[derive(Clone)]
struct CertificateSource<'a> {
    evaluator: CertificateFigureEvaluator,
    trajectory: &'a Trajectory,
    radius: f64,
}

impl FigureSource for CertificateSource<'_> {
    type Figures = CertificateFigures;
    const NAME: &'static str = "certificate bounds";

    fn evaluate(
        &mut self,
        robot: &Robot,
        ws: &mut Workspace,
        point: &RegionPoint,
    ) -> Result<CertificateFigures, RegionError> {
        self.evaluator
            .evaluate(robot, ws, self.trajectory, point.t, &point.q)
            .map_err(|singular| singular.at(point, self.radius))
    }
}

/// The joints whose columns of J vanish at a region point (relative to ||J||).
fn vanishing_columns(
    robot: &Robot,
    ws: &mut Workspace,
    space: TaskSpace,
    point: &RegionPoint,
    radius: f64,
) -> Result<Vec<usize>, RegionError> {
    let mut task = TaskKinematics::new(space, robot);
    task.compute_at_rest(robot, ws, &point.q)
        .map_err(|rpy| RegionError::RpySingularity {
            t: point.t,
            pitch: rpy.pitch,
            radius,
        })?;
    let norm = task.jacobian.norm();
    Ok((0..robot.dof())
        .filter(|&c| task.jacobian.column(c).norm() <= VANISHING_COLUMN * norm)
        .collect())
}

/// `pattern` scaled to min 1, all ones when empty; Err unless one finite value > 0 per joint.
fn normalized_pattern(pattern: &[f64], n: usize) -> Result<Vec<f64>, RegionError> {
    if pattern.is_empty() {
        return Ok(vec![1.0; n]);
    }
    let least = pattern.iter().copied().fold(f64::INFINITY, f64::min);
    if pattern.len() != n || !pattern.iter().all(|w| w.is_finite()) || least.is_nan() || least <= 0.0 {
        return Err(RegionError::DrivePattern {
            pattern: pattern.to_vec(),
            joints: n,
        });
    }
    Ok(pattern.iter().map(|w| w / least).collect())
}

/// The bounds of docs/certificate.md section 3 over the region R_rho (A3, A6).
///
/// The region is explored as the paper's bounds are ([`crate::tuning::region_bounds`]):
/// dense sampling of (t, offset) and, for n > m with joints W whose columns of J
/// vanish, of their box too, then coordinate ascent of each bound from its best
/// samples. Each value is the largest found (a local maximum, not a proven supremum).
/// For n > m the joints W are those whose columns vanish at the start; the search then
/// also maximises ||J_W|| to check that they vanish on the whole region.
pub fn certificate_bounds(
    problem: &CertificateProblem,
    sampling: &Sampling,
    progress: &mut dyn Progress,
) -> Result<CertificateBounds, RegionError> {
    let CertificateProblem {
        robot,
        space,
        trajectory,
        tube_radius: radius,
        task_gain,
        ..
    } = *problem;
    assert!(task_gain > 0.0, "the task gain is > 0");
    let (n, m) = (robot.dof(), space.dim());
    let drive_pattern = normalized_pattern(&problem.drive_pattern, n)?;
    let mut ws = Workspace::new(robot);
    let region = Region::new(
        robot,
        &mut ws,
        space,
        trajectory,
        radius,
        &problem.q0,
        sampling.times,
    )?;
    let mut null_space = NullSpace::Square;
    let mut free = FreeJoints::NONE;
    if n > m {
        let vanishing = vanishing_columns(robot, &mut ws, space, &region.centre[0], radius)?;
        if vanishing.len() == n - m {
            free = FreeJoints {
                joints: vanishing,
                radius: problem.free_joint_radius,
            };
            null_space = NullSpace::FreeJoints(free.clone());
        } else {
            null_space = NullSpace::Unsupported {
                vanishing,
                needed: n - m,
                largest_column: None,
            };
        }
    }
    let source = CertificateSource {
        evaluator: CertificateFigureEvaluator::new(space, robot, task_gain, &free.joints, &drive_pattern),
        trajectory,
        radius,
    };
    let explored = explore(robot, region, ws, &free, sampling, source, progress)?;
    let mut extremes: Vec<Extreme> = explored
        .best
        .iter()
        .enumerate()
        .map(|(k, sample)| Extreme {
            value: sample.figures.score(k),
            at: sample.point.clone(),
        })
        .collect();
    let joint_torque = extremes.split_off(Bound::COUNT);
    let bounds = CertificateBounds {
        space,
        dof: n,
        tube_radius: radius,
        task_gain,
        samples: explored.evaluated,
        null_space,
        extremes,
        joint_torque,
        joints: robot
            .joints
            .iter()
            .map(|j| JointDrive {
                name: j.name.clone(),
                drive: j.drive,
            })
            .collect(),
        friction: FrictionBounds::of(robot),
        drive_pattern,
    };
    let jacobian = bounds.value(Bound::Jacobian);
    let columns = bounds.extreme(Bound::FreeColumns);
    let bounds = if columns.value > VANISHING_COLUMN * jacobian {
        CertificateBounds {
            null_space: NullSpace::Unsupported {
                vanishing: free.joints,
                needed: n - m,
                largest_column: Some(columns.clone()),
            },
            ..bounds
        }
    } else {
        bounds
    };
    // kJpK = k ||J^+|| = k / sigma_min(J).
    let pseudo_inverse = bounds.extreme(Bound::PseudoInverseGain);
    let sigma_min = task_gain / pseudo_inverse.value;
    if sigma_min.is_nan() || sigma_min < SINGULAR_RATIO * jacobian {
        return Err(RegionError::KinematicSingularity {
            t: pseudo_inverse.at.t,
            q: pseudo_inverse.at.q.clone(),
            sigma_min,
            jacobian,
        });
    }
    Ok(bounds)
}
