use super::SINGULAR_RATIO;
use super::configuration_figures::{ConfigurationFigures, FigureEvaluator};
use super::region::{Region, RegionError, RegionPoint};
use super::region_search::{FigureSource, FreeJoints, RegionFigures, Sampling, explore};
use super::trajectory_norms::TrajectoryNorms;
use crate::control::trajectory::Trajectory;
use crate::kinematics::TaskSpace;
use crate::model::Robot;
use crate::progress::Progress;
use crate::workspace::Workspace;

/// A bound and the region point where it was reached.
#[derive(Clone, Debug, PartialEq)]
pub struct Extreme {
    pub value: f64,
    pub at: RegionPoint,
}

/// The paper's model and kinematic bounds (eq. 6-8, 11, 13, 14, 21), over the
/// region of a task instead of all of R^n (README, correction 3).
#[derive(Clone, Debug, PartialEq)]
pub struct RegionBounds {
    pub space: TaskSpace,
    pub dof: usize,
    pub tube_radius: f64,
    /// Configurations evaluated.
    pub samples: usize,
    /// lambda_min{M}.
    pub mass_min: Extreme,
    /// lambda_max{M} = kM.
    pub mass_max: Extreme,
    /// kC: ||C(q, w) y|| <= kC ||w|| ||y||.
    pub coriolis: Extreme,
    /// kg = max ||g||.
    pub gravity: Extreme,
    /// kJ = max ||J||.
    pub jacobian: Extreme,
    /// kJp = max ||J^+||.
    pub pseudo_inverse: Extreme,
    /// kdJ: ||dJ/dt|| <= kdJ ||qd||.
    pub jacobian_rate: Extreme,
    /// max ||J^+||^2 kdJ(q), pointwise (at most kJp^2 kdJ).
    pub pseudo_inverse_rate: Extreme,
    pub trajectory: TrajectoryNorms,
    pub friction: FrictionBounds,
}

/// The drive trains' friction as a disturbance torque: |tau_f(qd)| <= viscous |qd| + coulomb
/// (|tanh| <= 1), the same everywhere.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrictionBounds {
    /// max_i viscous_i = ||diag(viscous)||.
    pub viscous: f64,
    /// |(coulomb_1, .., coulomb_n)|.
    pub coulomb: f64,
}

impl FrictionBounds {
    pub fn of(robot: &Robot) -> Self {
        let drives = robot.joints.iter().map(|j| j.drive);
        FrictionBounds {
            viscous: drives.clone().map(|d| d.viscous).fold(0.0, f64::max),
            coulomb: drives.map(|d| d.coulomb * d.coulomb).sum::<f64>().sqrt(),
        }
    }

    pub fn is_zero(&self) -> bool {
        self.viscous == 0.0 && self.coulomb == 0.0
    }
}

impl RegionBounds {
    /// The task is redundant (n > m).
    pub fn redundant(&self) -> bool {
        self.dof > self.space.dim()
    }

    /// ||d(J^+)/dt|| <= factor ||J^+||^2 ||dJ/dt||: 1 for n = m (I - J^+ J = 0),
    /// sqrt 2 for n > m (see [`ConfigurationFigures::pseudo_inverse_rate`]).
    pub fn pseudo_inverse_rate_factor(&self) -> f64 {
        if self.redundant() { 2f64.sqrt() } else { 1.0 }
    }

    /// qd_max = kJp ||xd_dot||_M + (kJp lambda_max{K} + 1) |z|max: |qd| <= |vd| + |v~| with
    /// |vd| <= kJp (||xd_dot||_M + lambda_max{K} |x~|) and |x~|, |v~| <= |z| (README, correction 4).
    pub fn joint_speed_bound(&self, task_gain_max: f64, state_bound: f64) -> f64 {
        let kjp = self.pseudo_inverse.value;
        kjp * self.trajectory.velocity + (kjp * task_gain_max + 1.0) * state_bound
    }

    /// kdJp(qd_max): ||d(J^+)/dt|| <= factor max_q(||J^+||^2 kdJ(q)) qd_max in the region.
    pub fn pseudo_inverse_rate_bound(&self, joint_speed: f64) -> f64 {
        self.pseudo_inverse_rate_factor() * self.pseudo_inverse_rate.value * joint_speed
    }
}

/// The figures a bound is the extreme of, each as a score to maximise.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Figure {
    MassMin,
    MassMax,
    Coriolis,
    Gravity,
    Jacobian,
    PseudoInverse,
    JacobianRate,
    PseudoInverseRate,
}

const FIGURES: [Figure; 8] = [
    Figure::MassMin,
    Figure::MassMax,
    Figure::Coriolis,
    Figure::Gravity,
    Figure::Jacobian,
    Figure::PseudoInverse,
    Figure::JacobianRate,
    Figure::PseudoInverseRate,
];

impl Figure {
    fn score(self, f: &ConfigurationFigures) -> f64 {
        match self {
            Figure::MassMin => -f.mass_min,
            Figure::MassMax => f.mass_max,
            Figure::Coriolis => f.coriolis,
            Figure::Gravity => f.gravity,
            Figure::Jacobian => f.jacobian,
            Figure::PseudoInverse => f.pseudo_inverse,
            Figure::JacobianRate => f.jacobian_rate,
            Figure::PseudoInverseRate => f.pseudo_inverse_rate(),
        }
    }
}

impl RegionFigures for ConfigurationFigures {
    fn count(&self) -> usize {
        FIGURES.len()
    }

    fn score(&self, k: usize) -> f64 {
        FIGURES[k].score(self)
    }
}

/// The paper's figures of a region point.
#[derive(Clone)]
struct PaperFigures {
    evaluator: FigureEvaluator,
    radius: f64,
}

impl FigureSource for PaperFigures {
    type Figures = ConfigurationFigures;
    const NAME: &'static str = "bounds";

    fn evaluate(
        &mut self,
        robot: &Robot,
        ws: &mut Workspace,
        point: &RegionPoint,
    ) -> Result<ConfigurationFigures, RegionError> {
        self.evaluator
            .evaluate(robot, ws, &point.q)
            .map_err(|singular| singular.at(point, self.radius))
    }
}

/// The bounds over the region of a tube of `radius` about `trajectory`.
///
/// Sampling is dense (the trajectory's instants, Halton offsets in the tube), then
/// each bound is maximised locally: coordinate ascent in the (t, offset)
/// parametrisation from its best samples at different instants, so that every point
/// tried is in the region. Each reported value is a figure of a configuration in the
/// region: the largest found, a local maximum, not a guaranteed supremum.
pub fn region_bounds(
    robot: &Robot,
    space: TaskSpace,
    trajectory: &Trajectory,
    radius: f64,
    q0: &[f64],
    sampling: &Sampling,
    progress: &mut dyn Progress,
) -> Result<RegionBounds, RegionError> {
    let mut ws = Workspace::new(robot);
    let region = Region::new(robot, &mut ws, space, trajectory, radius, q0, sampling.times)?;
    let source = PaperFigures {
        evaluator: FigureEvaluator::new(space, robot),
        radius,
    };
    let explored = explore(robot, region, ws, &FreeJoints::NONE, sampling, source, progress)?;
    let extreme = |figure: Figure, value: fn(&ConfigurationFigures) -> f64| {
        let sample = &explored.best[FIGURES.iter().position(|&f| f == figure).expect("listed")];
        Extreme {
            value: value(&sample.figures),
            at: sample.point.clone(),
        }
    };
    let bounds = RegionBounds {
        space,
        dof: robot.dof(),
        tube_radius: radius,
        samples: explored.evaluated,
        mass_min: extreme(Figure::MassMin, |f| f.mass_min),
        mass_max: extreme(Figure::MassMax, |f| f.mass_max),
        coriolis: extreme(Figure::Coriolis, |f| f.coriolis),
        gravity: extreme(Figure::Gravity, |f| f.gravity),
        jacobian: extreme(Figure::Jacobian, |f| f.jacobian),
        pseudo_inverse: extreme(Figure::PseudoInverse, |f| f.pseudo_inverse),
        jacobian_rate: extreme(Figure::JacobianRate, |f| f.jacobian_rate),
        pseudo_inverse_rate: extreme(Figure::PseudoInverseRate, |f| f.pseudo_inverse_rate()),
        trajectory: TrajectoryNorms::of(trajectory),
        friction: FrictionBounds::of(robot),
    };
    let sigma_min = 1.0 / bounds.pseudo_inverse.value;
    if sigma_min.is_nan() || sigma_min < SINGULAR_RATIO * bounds.jacobian.value {
        return Err(RegionError::KinematicSingularity {
            t: bounds.pseudo_inverse.at.t,
            q: bounds.pseudo_inverse.at.q.clone(),
            sigma_min,
            jacobian: bounds.jacobian.value,
        });
    }
    Ok(bounds)
}
