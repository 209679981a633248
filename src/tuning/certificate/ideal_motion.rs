use crate::control::trajectory::Trajectory;
use crate::decompositions::{NotConverged, singular_values};
use crate::dynamics::{gravity, rnea};
use crate::kinematics::{RpySingularity, TaskKinematics, TaskSpace, jacobian_derivatives, task_error};
use crate::model::Robot;
use crate::tuning::{RegionError, RegionPoint};
use crate::workspace::Workspace;
use nalgebra::{DMatrix, DVector};

/// Why the ideal motion, or a figure of it, is undefined at a configuration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MotionSingularity {
    /// The pose task at pitch = +-pi/2.
    Rpy(RpySingularity),
    /// J J^T is not positive definite: J (of norm `jacobian`) has lost row rank.
    Rank { jacobian: f64 },
    /// The decomposition that gives `figure` (e.g. "kJ", "lambda_min{M}") did not converge.
    NotConverged {
        figure: &'static str,
        error: NotConverged,
    },
}

impl MotionSingularity {
    /// The error of a decomposition for `figure`.
    pub fn not_converged(figure: &'static str) -> impl Fn(NotConverged) -> Self {
        move |error| MotionSingularity::NotConverged { figure, error }
    }

    /// The region's error for this at `point` of the tube of `radius`.
    pub fn at(self, point: &RegionPoint, radius: f64) -> RegionError {
        match self {
            MotionSingularity::Rpy(rpy) => RegionError::RpySingularity {
                t: point.t,
                pitch: rpy.pitch,
                radius,
            },
            MotionSingularity::Rank { jacobian } => RegionError::KinematicSingularity {
                t: point.t,
                q: point.q.clone(),
                sigma_min: 0.0,
                jacobian,
            },
            MotionSingularity::NotConverged { figure, error } => RegionError::NotConverged {
                t: point.t,
                q: point.q.clone(),
                figure,
                error: Box::new(error),
            },
        }
    }
}

/// The ideal RMRC motion through a region point (t, q) for the task gain K = k I
/// (docs/certificate.md, section 1): with a task error x (an independent variable; the
/// loop's is x~ = xd(t) - h(q)) and y = xd' + K x,
///
/// ```text
/// vd = J^+ y,   a0 = dJ^+[vd] y + J^+ (xd'' - K^2 x),   dJ^+[u] = sum_k u_k d(J^+)/dq_k,
/// p(t, q, x) = M(q) a0 + c_q(vd) + B vd = rnea(q, vd, a0) - g(q) + B vd,
/// ```
///
/// the joint velocity and acceleration along which x~' = -K x~ exactly, and the torque
/// it takes, gravity excluded, the drive trains' viscous friction B = diag(viscous)
/// included (their Coulomb friction is a bounded disturbance, (D3)). p is exactly
/// quadratic in x. J^+ = J^T (J J^T)^-1 and
///
/// ```text
/// d(J^+)/dq_k = -J^+ (dJ/dq_k) J^+ + (I - J^+ J) (dJ/dq_k)^T (J J^T)^-1.
/// ```
#[derive(Clone)]
pub struct IdealMotion {
    task: TaskKinematics,
    /// k of K = k I.
    pub task_gain: f64,
    pub t: f64,
    pub q: Vec<f64>,
    /// x~ = xd(t) - h(q), angles wrapped.
    pub task_error: DVector<f64>,
    pub xd_dot: DVector<f64>,
    pub xd_ddot: DVector<f64>,
    pub jacobian: DMatrix<f64>,
    pub pseudo_inverse: DMatrix<f64>,
    /// dJ/dq_k, one per joint.
    pub jacobian_derivatives: Vec<DMatrix<f64>>,
    /// d(J^+)/dq_k, one per joint.
    pub pseudo_inverse_derivatives: Vec<DMatrix<f64>>,
    /// g(q).
    pub gravity: DVector<f64>,
    /// The diagonal of B, the drive trains' viscous friction.
    viscous: DVector<f64>,
    /// Products of d(J^+)/dq_k's formula, kept between calls.
    scratch: [DMatrix<f64>; 4],
}

impl IdealMotion {
    pub fn new(space: TaskSpace, robot: &Robot, task_gain: f64) -> Self {
        let (n, m) = (robot.dof(), space.dim());
        IdealMotion {
            task: TaskKinematics::new(space, robot),
            task_gain,
            t: 0.0,
            q: vec![0.0; n],
            task_error: DVector::zeros(m),
            xd_dot: DVector::zeros(m),
            xd_ddot: DVector::zeros(m),
            jacobian: DMatrix::zeros(m, n),
            pseudo_inverse: DMatrix::zeros(n, m),
            jacobian_derivatives: vec![DMatrix::zeros(m, n); n],
            pseudo_inverse_derivatives: vec![DMatrix::zeros(n, m); n],
            gravity: DVector::zeros(n),
            viscous: DVector::from_iterator(n, robot.joints.iter().map(|j| j.drive.viscous)),
            scratch: [
                DMatrix::zeros(n, n),
                DMatrix::zeros(n, m),
                DMatrix::zeros(n, m),
                DMatrix::zeros(n, m),
            ],
        }
    }

    /// Evaluates everything that depends on (t, q) alone.
    pub fn at(
        &mut self,
        robot: &Robot,
        ws: &mut Workspace,
        trajectory: &Trajectory,
        t: f64,
        q: &[f64],
    ) -> Result<(), MotionSingularity> {
        let n = robot.dof();
        self.t = t;
        self.q.copy_from_slice(q);
        let (xd, xd_dot, xd_ddot) = trajectory.at(t);
        self.xd_dot.copy_from_slice(&xd_dot);
        self.xd_ddot.copy_from_slice(&xd_ddot);
        // It leaves x(q) and J(q) in `self.task`.
        jacobian_derivatives(&mut self.task, robot, ws, q, &mut self.jacobian_derivatives)
            .map_err(MotionSingularity::Rpy)?;
        task_error(self.task.space, &xd, &self.task.x, &mut self.task_error);
        self.jacobian.copy_from(&self.task.jacobian);
        let j = &self.jacobian;
        let Some(gram) = (j * j.transpose()).cholesky() else {
            let norm = singular_values(j).map_err(MotionSingularity::not_converged("||J||"))?;
            return Err(MotionSingularity::Rank { jacobian: norm.max() });
        };
        let gram_inverse = gram.inverse();
        self.pseudo_inverse = j.transpose() * &gram_inverse;
        let null_projector = DMatrix::identity(n, n) - &self.pseudo_inverse * j;
        let [product, transposed, projected, rate] = &mut self.scratch;
        for (dj, djp) in self
            .jacobian_derivatives
            .iter()
            .zip(self.pseudo_inverse_derivatives.iter_mut())
        {
            // djp = -(J^+ dJ J^+) + (I - J^+ J) dJ^T (J J^T)^-1, the same products as
            // written so, into buffers.
            self.pseudo_inverse.mul_to(dj, product);
            product.mul_to(&self.pseudo_inverse, djp);
            dj.transpose_to(transposed);
            null_projector.mul_to(transposed, projected);
            projected.mul_to(&gram_inverse, rate);
            djp.zip_apply(rate, |d, r| *d = -*d + r);
        }
        self.gravity.copy_from(gravity(robot, ws, q));
        Ok(())
    }

    /// dJ^+\[u\] = sum_k u_k d(J^+)/dq_k (n x m).
    pub fn pseudo_inverse_rate(&self, u: &DVector<f64>) -> DMatrix<f64> {
        let (n, m) = self.pseudo_inverse.shape();
        let mut sum = DMatrix::zeros(n, m);
        for (djp, &uk) in self.pseudo_inverse_derivatives.iter().zip(u.iter()) {
            sum.zip_apply(djp, |s, d| *s += d * uk);
        }
        sum
    }

    /// (vd, a0) for the task error x.
    pub fn velocity_and_acceleration(&self, x: &DVector<f64>) -> (DVector<f64>, DVector<f64>) {
        let k = self.task_gain;
        let y = &self.xd_dot + x * k;
        let vd = &self.pseudo_inverse * &y;
        let a0 = self.pseudo_inverse_rate(&vd) * &y + &self.pseudo_inverse * (&self.xd_ddot - x * (k * k));
        (vd, a0)
    }

    /// p(t, q, x) = rnea(q, vd, a0) - g(q) + B vd.
    pub fn torque(&self, robot: &Robot, ws: &mut Workspace, x: &DVector<f64>) -> DVector<f64> {
        let (vd, a0) = self.velocity_and_acceleration(x);
        rnea(robot, ws, &self.q, vd.as_slice(), a0.as_slice()) - &self.gravity
            + self.viscous.component_mul(&vd)
    }

    /// p at the loop's own task error, p(t, q, x~(t, q)).
    pub fn torque_at_task_error(&self, robot: &Robot, ws: &mut Workspace) -> DVector<f64> {
        self.torque(robot, ws, &self.task_error)
    }
}
