use super::certificate::MotionSingularity;
use crate::decompositions::symmetric_eigenvalues;
use crate::dynamics::{coriolis_matrix, crba, gravity};
use crate::kinematics::{TaskKinematics, TaskSpace};
use crate::model::Robot;
use crate::workspace::Workspace;
use nalgebra::{DMatrix, DVector};

/// What the region bounds are the extremes of, at one configuration q.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConfigurationFigures {
    /// lambda_min{M(q)}.
    pub mass_min: f64,
    /// lambda_max{M(q)} = ||M(q)||.
    pub mass_max: f64,
    /// An upper bound of ||C(q, w) y|| / (||w|| ||y||): see [`FigureEvaluator`].
    pub coriolis: f64,
    /// ||g(q)||.
    pub gravity: f64,
    /// ||J(q)||, the largest singular value of the task Jacobian.
    pub jacobian: f64,
    /// ||J(q)^+|| = 1 / sigma_min(J(q)) (infinite at a singularity).
    pub pseudo_inverse: f64,
    /// An upper bound of ||dJ/dt|| for a unit joint velocity: see [`FigureEvaluator`].
    pub jacobian_rate: f64,
}

impl ConfigurationFigures {
    /// ||J^+||^2 ||dJ/dt|| per unit joint speed: with d(J^+)/dt =
    /// -J^+ Jdot J^+ + (I - J^+ J) Jdot^T (J J^T)^-1 and ||(J J^T)^-1|| = ||J^+||^2 it
    /// bounds ||d(J^+)/dt|| up to a factor 1 (n = m) or sqrt 2 (n > m; the two terms
    /// map into the orthogonal row space and null space of J).
    pub fn pseudo_inverse_rate(&self) -> f64 {
        self.pseudo_inverse.powi(2) * self.jacobian_rate
    }
}

/// Evaluates [`ConfigurationFigures`] with preallocated buffers.
///
/// The two tensor bounds use the same fact: a bilinear map B(w, y) = sum_jk T_ijk w_k y_j
/// is the matrix T_(1) = [T_1 .. T_n] (T_k the slice for w = e_k) applied to w (x) y,
/// and ||w (x) y|| = ||w|| ||y||, so ||B(w, y)|| <= ||T_(1)|| ||w|| ||y|| with
/// ||T_(1)||^2 = lambda_max{sum_k T_k T_k^T} <= sum_k ||T_k||^2 (the Cauchy-Schwarz bound).
/// - Coriolis: T_k = C(q, e_k) (C is linear in qd).
/// - Jacobian rate: dJ/dt = sum_k u_k dJ/dq_k, and column j of dJ/dq_k is the Hessian
///   d^2 x / dq_k dq_j, read from the drift (dJ/dt) qd = sum_kj h_kj qd_k qd_j by
///   polarisation: h_kk = drift(e_k), 2 h_kj = drift(e_k + e_j) - h_kk - h_jj. Exact, no
///   finite differences.
#[derive(Clone)]
pub struct FigureEvaluator {
    task: TaskKinematics,
    direction: Vec<f64>,
    coriolis_gram: DMatrix<f64>,
    hessian_gram: DMatrix<f64>,
    hessian_diagonal: Vec<DVector<f64>>,
    polarised: DVector<f64>,
}

impl FigureEvaluator {
    pub fn new(space: TaskSpace, robot: &Robot) -> Self {
        let (n, m) = (robot.dof(), space.dim());
        FigureEvaluator {
            task: TaskKinematics::new(space, robot),
            direction: vec![0.0; n],
            coriolis_gram: DMatrix::zeros(n, n),
            hessian_gram: DMatrix::zeros(m, m),
            hessian_diagonal: vec![DVector::zeros(m); n],
            polarised: DVector::zeros(m),
        }
    }

    pub fn evaluate(
        &mut self,
        robot: &Robot,
        ws: &mut Workspace,
        q: &[f64],
    ) -> Result<ConfigurationFigures, MotionSingularity> {
        let n = robot.dof();
        let mass = symmetric_eigenvalues(crba(robot, ws, q))
            .map_err(MotionSingularity::not_converged("lambda{M}"))?;
        let gravity_norm = gravity(robot, ws, q).norm();

        self.coriolis_gram.fill(0.0);
        for k in 0..n {
            self.set_direction(&[k]);
            let c = coriolis_matrix(robot, ws, q, &self.direction);
            self.coriolis_gram.gemm(1.0, c, &c.transpose(), 1.0);
        }

        self.direction.fill(0.0);
        self.task
            .compute(robot, ws, q, &self.direction)
            .map_err(MotionSingularity::Rpy)?;
        let jacobian_gram = &self.task.jacobian * self.task.jacobian.transpose();
        let singular_squared =
            symmetric_eigenvalues(&jacobian_gram).map_err(MotionSingularity::not_converged("sigma{J}"))?;

        self.hessian_gram.fill(0.0);
        // Every drift below is at this q, whose kinematics `ws` keeps.
        for k in 0..n {
            self.set_direction(&[k]);
            self.task.compute_drift(ws, &self.direction);
            self.hessian_diagonal[k].copy_from(&self.task.drift);
            let h = &self.hessian_diagonal[k];
            self.hessian_gram.ger(1.0, h, h, 1.0);
        }
        for k in 0..n {
            for j in k + 1..n {
                self.set_direction(&[k, j]);
                self.task.compute_drift(ws, &self.direction);
                self.polarised.copy_from(&self.task.drift);
                self.polarised -= &self.hessian_diagonal[k];
                self.polarised -= &self.hessian_diagonal[j];
                self.polarised *= 0.5;
                // h_kj and h_jk = h_kj both appear in the sum.
                self.hessian_gram.ger(2.0, &self.polarised, &self.polarised, 1.0);
            }
        }

        let sigma_min_squared = singular_squared.min();
        let coriolis =
            symmetric_eigenvalues(&self.coriolis_gram).map_err(MotionSingularity::not_converged("kC"))?;
        let jacobian_rate =
            symmetric_eigenvalues(&self.hessian_gram).map_err(MotionSingularity::not_converged("kdJ"))?;
        Ok(ConfigurationFigures {
            mass_min: mass.min(),
            mass_max: mass.max(),
            coriolis: coriolis.max().max(0.0).sqrt(),
            gravity: gravity_norm,
            jacobian: singular_squared.max().max(0.0).sqrt(),
            pseudo_inverse: if sigma_min_squared > 0.0 {
                1.0 / sigma_min_squared.sqrt()
            } else {
                f64::INFINITY
            },
            jacobian_rate: jacobian_rate.max().max(0.0).sqrt(),
        })
    }

    /// Sets `self.direction` to the sum of the unit vectors e_k, k in `joints`.
    fn set_direction(&mut self, joints: &[usize]) {
        self.direction.fill(0.0);
        for &k in joints {
            self.direction[k] = 1.0;
        }
    }
}
