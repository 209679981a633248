use super::ideal_motion::{IdealMotion, MotionSingularity};
use crate::control::trajectory::Trajectory;
use crate::decompositions::{singular_values, symmetric_eigenvalues};
use crate::dynamics::{coriolis_matrix, crba, gravity};
use crate::kinematics::TaskSpace;
use crate::model::Robot;
use crate::workspace::Workspace;
use nalgebra::{Cholesky, DMatrix, DVector, Dyn};

/// Step of the central differences of g(q) for G = dg/dq (rad, m).
const GRAVITY_STEP: f64 = 1e-6;
/// Step of the central differences of p(t, q) for P1 and PD (s, rad, m).
const TORQUE_STEP: f64 = 1e-4;
/// Size of the task errors p(t, q, x) is read at for its split p0 + L x + Q[x] (exact
/// for any size: p is quadratic in x).
const SPLIT_STEP: f64 = 0.1;
/// Up to this many joints with Coulomb friction, FC is the exact maximum over the
/// 2^(n-1) sign patterns; above, sqrt(n) ||M^-1 diag(coulomb)|| bounds it.
const EXACT_COULOMB_JOINTS: usize = 10;

/// The region bounds of the certificate (docs/certificate.md, section 3), each the
/// maximum over the region of a per-configuration quantity at (t, q). Symbols as the
/// doc's; K = k I, u0 = J^+ xd'(t), p = p0 + L x~ + Q[x~] the ideal motion's torque
/// ([`super::IdealMotion`]), P = diag(w_i) the drive gains' pattern (D = d_min P; the
/// identity without one), W the joints the task does not move (n > m).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Bound {
    /// lambda_max{M}.
    MassMax,
    /// kJ = ||J||.
    Jacobian,
    /// kg = |g| (only the paper's unshifted |z| needs it).
    Gravity,
    /// kG = ||P^-1 G||, G = dg/dq.
    GravityRate,
    /// G0 = |P^-1 G u0|: the gravity torque's rate along the ideal motion, x~ = 0 part.
    NominalGravityRate,
    /// GL = ||P^-1 G J^+ K||.
    GravityRateGain,
    /// kdJp1 = ||[dJ^+/dq_1 .. dJ^+/dq_n]|| (unfolding norm).
    PseudoInverseRate,
    /// DJ0 = ||[dJ^+/dq_1 xd' .. dJ^+/dq_n xd']||.
    NominalPseudoInverseRate,
    /// kJKJ = ||J^+ K J|| (= k for K = k I).
    ProjectedTaskGain,
    /// kJpK = ||J^+ K||.
    PseudoInverseGain,
    /// kGam = ||[Gamma_1 .. Gamma_n]||, Gamma_k = M^-1 C(q, e_k) (unfolding norm).
    Christoffel,
    /// GamV0 = ||M^-1 C(q, u0)||.
    NominalChristoffel,
    /// P0 = |p0|.
    NominalTorque,
    /// JP0 = |J P^-1 p0|.
    NominalTaskTorque,
    /// PL = ||L||.
    TorqueGain,
    /// JPL = ||J P^-1 L||.
    TaskTorqueGain,
    /// PQ: unfolding norm of Q.
    TorqueQuadratic,
    /// JPQ: unfolding norm of J P^-1 Q.
    TaskTorqueQuadratic,
    /// P0P = |P^-1 p0|.
    PatternNominalTorque,
    /// PLP = ||P^-1 L||.
    PatternTorqueGain,
    /// PQP: unfolding norm of P^-1 Q.
    PatternTorqueQuadratic,
    /// P1 = |p'_nom|, p'_nom = d/ds p(t + s, q + s vd) at s = 0 (the only place xd''' enters).
    TorqueRate,
    /// PD = ||dp/dq|| (x~ = xd(t) - h(q) differentiated too).
    TorqueSlope,
    /// kMB = ||M^-1 B||, B = diag(viscous): the viscous friction's share of r_C (B5).
    ViscousAcceleration,
    /// FC = max |M^-1 diag(coulomb) s| over |s_i| <= 1: the Coulomb friction, a bounded
    /// disturbance of the drive's torque error (D3).
    CoulombAcceleration,
    /// kgW = |g_W| (n > m).
    FreeGravity,
    /// ||J_W||, the columns of J of the joints W: must vanish (n > m).
    FreeColumns,
}

impl Bound {
    pub const ALL: [Bound; 27] = [
        Bound::MassMax,
        Bound::Jacobian,
        Bound::Gravity,
        Bound::GravityRate,
        Bound::NominalGravityRate,
        Bound::GravityRateGain,
        Bound::PseudoInverseRate,
        Bound::NominalPseudoInverseRate,
        Bound::ProjectedTaskGain,
        Bound::PseudoInverseGain,
        Bound::Christoffel,
        Bound::NominalChristoffel,
        Bound::NominalTorque,
        Bound::NominalTaskTorque,
        Bound::TorqueGain,
        Bound::TaskTorqueGain,
        Bound::TorqueQuadratic,
        Bound::TaskTorqueQuadratic,
        Bound::PatternNominalTorque,
        Bound::PatternTorqueGain,
        Bound::PatternTorqueQuadratic,
        Bound::TorqueRate,
        Bound::TorqueSlope,
        Bound::ViscousAcceleration,
        Bound::CoulombAcceleration,
        Bound::FreeGravity,
        Bound::FreeColumns,
    ];
    pub const COUNT: usize = Bound::ALL.len();

    /// A bound of the joints a redundant task does not move (n > m only).
    pub fn of_free_joints(self) -> bool {
        matches!(self, Bound::FreeGravity | Bound::FreeColumns)
    }

    /// The doc's symbol, as a JSON key.
    pub fn symbol(self) -> &'static str {
        match self {
            Bound::MassMax => "lambda_max_M",
            Bound::Jacobian => "kJ",
            Bound::Gravity => "kg",
            Bound::GravityRate => "kG",
            Bound::NominalGravityRate => "G0",
            Bound::GravityRateGain => "GL",
            Bound::PseudoInverseRate => "kdJp1",
            Bound::NominalPseudoInverseRate => "DJ0",
            Bound::ProjectedTaskGain => "kJKJ",
            Bound::PseudoInverseGain => "kJpK",
            Bound::Christoffel => "kGam",
            Bound::NominalChristoffel => "GamV0",
            Bound::NominalTorque => "P0",
            Bound::NominalTaskTorque => "JP0",
            Bound::TorqueGain => "PL",
            Bound::TaskTorqueGain => "JPL",
            Bound::TorqueQuadratic => "PQ",
            Bound::TaskTorqueQuadratic => "JPQ",
            Bound::PatternNominalTorque => "P0P",
            Bound::PatternTorqueGain => "PLP",
            Bound::PatternTorqueQuadratic => "PQP",
            Bound::TorqueRate => "P1",
            Bound::TorqueSlope => "PD",
            Bound::ViscousAcceleration => "kMB",
            Bound::CoulombAcceleration => "FC",
            Bound::FreeGravity => "kgW",
            Bound::FreeColumns => "kJW",
        }
    }

    /// What it bounds, for a table.
    pub fn meaning(self) -> &'static str {
        match self {
            Bound::MassMax => "largest eigenvalue of M (B7)",
            Bound::Jacobian => "||J|| (B8), (JV)",
            Bound::Gravity => "|g| (only c_z, the unshifted integral)",
            Bound::GravityRate => "||P^-1 dg/dq|| (B2)",
            Bound::NominalGravityRate => "|P^-1 G J^+ xd'| (B2)",
            Bound::GravityRateGain => "||P^-1 G J^+ K|| (B2)",
            Bound::PseudoInverseRate => "||[dJ^+/dq_k]_k|| unfolding (B3)",
            Bound::NominalPseudoInverseRate => "||[dJ^+/dq_k xd']_k|| (B3)",
            Bound::ProjectedTaskGain => "||J^+ K J|| (B4)",
            Bound::PseudoInverseGain => "||J^+ K|| (B5)",
            Bound::Christoffel => "||[M^-1 C(q, e_k)]_k|| unfolding (B5)",
            Bound::NominalChristoffel => "||M^-1 C(q, J^+ xd')|| (B5)",
            Bound::NominalTorque => "|p0|, ideal torque at x~ = 0 (B1)",
            Bound::NominalTaskTorque => "|J P^-1 p0| (B1')",
            Bound::TorqueGain => "||L||, p's part linear in x~ (B1)",
            Bound::TaskTorqueGain => "||J P^-1 L|| (B1')",
            Bound::TorqueQuadratic => "Q unfolding, p's quadratic part (B1)",
            Bound::TaskTorqueQuadratic => "J P^-1 Q unfolding (B1')",
            Bound::PatternNominalTorque => "|P^-1 p0| (B1P)",
            Bound::PatternTorqueGain => "||P^-1 L|| (B1P)",
            Bound::PatternTorqueQuadratic => "P^-1 Q unfolding (B1P)",
            Bound::TorqueRate => "|dp/ds along (1, vd)| (B6)",
            Bound::TorqueSlope => "||dp/dq|| (B6)",
            Bound::ViscousAcceleration => "||M^-1 diag(viscous)|| (B5)",
            Bound::CoulombAcceleration => "max |M^-1 diag(coulomb) s|, |s_i| <= 1 (D3)",
            Bound::FreeGravity => "|g_W| of the free joints W (R4)",
            Bound::FreeColumns => "||J_W||: vanishes for a supported n > m",
        }
    }

    /// Its position in [`Bound::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }
}

/// Every [`Bound`]'s quantity at one region point, and the torque each joint gives there.
#[derive(Clone, Debug, PartialEq)]
pub struct CertificateFigures {
    pub bounds: [f64; Bound::COUNT],
    /// |p_i + g_i| at the point's own task error x~ = xd(t) - h(q): the torque the ideal
    /// motion asks of joint i (its drive gives tau = p + e + g, section 7, (R9)).
    pub joint_torque: Vec<f64>,
}

impl std::ops::Index<Bound> for CertificateFigures {
    type Output = f64;
    fn index(&self, bound: Bound) -> &f64 {
        &self.bounds[bound.index()]
    }
}

impl std::ops::IndexMut<Bound> for CertificateFigures {
    fn index_mut(&mut self, bound: Bound) -> &mut f64 {
        &mut self.bounds[bound.index()]
    }
}

/// The largest singular value, `bound`'s figure.
fn spectral_norm(bound: Bound, a: &DMatrix<f64>) -> Result<f64, MotionSingularity> {
    if a.is_empty() {
        return Ok(0.0);
    }
    let singular = singular_values(a).map_err(MotionSingularity::not_converged(bound.symbol()))?;
    Ok(singular.max())
}

/// ||[B_1 .. B_r]|| = sqrt(lambda_max{sum_k B_k B_k^T}), `bound`'s figure: bounds
/// |sum_k u_k B_k w| / (|u| |w|) (Cauchy-Schwarz on u (x) w).
fn unfolding_norm<'a>(
    bound: Bound,
    slices: impl Iterator<Item = &'a DMatrix<f64>>,
) -> Result<f64, MotionSingularity> {
    let mut gram: Option<DMatrix<f64>> = None;
    for b in slices {
        let term = b * b.transpose();
        gram = Some(match gram {
            Some(g) => g + term,
            None => term,
        });
    }
    let Some(gram) = gram else {
        return Ok(0.0);
    };
    let eigenvalues =
        symmetric_eigenvalues(&gram).map_err(MotionSingularity::not_converged(bound.symbol()))?;
    Ok(eigenvalues.max().max(0.0).sqrt())
}

/// G = dg/dq by central differences of g.
fn gravity_rate(robot: &Robot, ws: &mut Workspace, q: &[f64]) -> DMatrix<f64> {
    let n = robot.dof();
    let mut rate = DMatrix::zeros(n, n);
    let mut shifted_q = q.to_vec();
    for c in 0..n {
        shifted_q[c] = q[c] + GRAVITY_STEP;
        let ahead = gravity(robot, ws, &shifted_q).clone();
        shifted_q[c] = q[c] - GRAVITY_STEP;
        let behind = gravity(robot, ws, &shifted_q);
        rate.set_column(c, &((ahead - behind) / (2.0 * GRAVITY_STEP)));
        shifted_q[c] = q[c];
    }
    rate
}

/// (kGam, GamV0) from the Christoffel symbols of the second kind, Gamma(u, w) =
/// M^-1 C(q, u) w.
fn christoffel_bounds(
    robot: &Robot,
    ws: &mut Workspace,
    q: &[f64],
    mass_factor: &Cholesky<f64, Dyn>,
    u0: &DVector<f64>,
) -> Result<(f64, f64), MotionSingularity> {
    let n = robot.dof();
    let mut unit = vec![0.0; n];
    let christoffel: Vec<DMatrix<f64>> = (0..n)
        .map(|c| {
            unit.fill(0.0);
            unit[c] = 1.0;
            mass_factor.solve(coriolis_matrix(robot, ws, q, &unit))
        })
        .collect();
    let nominal = christoffel
        .iter()
        .zip(u0.iter())
        .fold(DMatrix::zeros(n, n), |sum, (g, &u)| sum + g * u);
    Ok((
        unfolding_norm(Bound::Christoffel, christoffel.iter())?,
        spectral_norm(Bound::NominalChristoffel, &nominal)?,
    ))
}

/// (kMB, FC): ||M^-1 diag(viscous)||, and the largest |M^-1 diag(coulomb) s| over the
/// cube |s_i| <= 1 (a convex function's maximum is at a vertex; s and -s give the same,
/// so 2^(c-1) vertices for the c joints with Coulomb friction, visited in Gray-code order,
/// one column added per vertex).
fn friction_bounds(robot: &Robot, mass_factor: &Cholesky<f64, Dyn>) -> Result<(f64, f64), MotionSingularity> {
    let n = robot.dof();
    let drives: Vec<_> = robot.joints.iter().map(|j| j.drive).collect();
    let viscous = mass_factor.solve(&DMatrix::from_diagonal(&DVector::from_fn(n, |i, _| {
        drives[i].viscous
    })));
    let viscous_norm = spectral_norm(Bound::ViscousAcceleration, &viscous)?;
    let rubbing: Vec<usize> = (0..n).filter(|&i| drives[i].coulomb > 0.0).collect();
    if rubbing.is_empty() {
        return Ok((viscous_norm, 0.0));
    }
    let columns = DMatrix::from_fn(n, rubbing.len(), |r, c| {
        if r == rubbing[c] { drives[r].coulomb } else { 0.0 }
    });
    let coulomb = mass_factor.solve(&columns);
    if rubbing.len() > EXACT_COULOMB_JOINTS {
        let norm = spectral_norm(Bound::CoulombAcceleration, &coulomb)?;
        return Ok((viscous_norm, norm * (rubbing.len() as f64).sqrt()));
    }
    let mut vertex: DVector<f64> = coulomb.column_sum();
    let mut signs = vec![1.0; rubbing.len()];
    let mut largest = vertex.norm();
    for step in 1..1usize << (rubbing.len() - 1) {
        let flip = step.trailing_zeros() as usize;
        vertex.axpy(-2.0 * signs[flip], &coulomb.column(flip), 1.0);
        signs[flip] = -signs[flip];
        largest = largest.max(vertex.norm());
    }
    Ok((viscous_norm, largest))
}

/// p0, L and the slices Q(e_i, .) of p = p0 + L x + Q[x], read exactly from p at x = 0,
/// +-s e_i and s (e_i + e_l).
fn torque_split(
    motion: &IdealMotion,
    robot: &Robot,
    ws: &mut Workspace,
) -> (DVector<f64>, DMatrix<f64>, Vec<DMatrix<f64>>) {
    let (n, m) = (robot.dof(), motion.task_error.len());
    let s = SPLIT_STEP;
    let p0 = motion.torque(robot, ws, &DVector::zeros(m));
    let mut linear = DMatrix::zeros(n, m);
    let mut quadratic = vec![DMatrix::zeros(n, m); m];
    for i in 0..m {
        let x = DVector::from_fn(m, |r, _| if r == i { s } else { 0.0 });
        let ahead = motion.torque(robot, ws, &x);
        let behind = motion.torque(robot, ws, &(-&x));
        linear.set_column(i, &((&ahead - &behind) / (2.0 * s)));
        quadratic[i].set_column(i, &(((ahead + behind) * 0.5 - &p0) / (s * s)));
    }
    for i in 0..m {
        for l in i + 1..m {
            let x = DVector::from_fn(m, |r, _| if r == i || r == l { s } else { 0.0 });
            let whole = (motion.torque(robot, ws, &x) - &p0 - &linear * &x) / (s * s);
            let cross = (whole - quadratic[i].column(i) - quadratic[l].column(l)) * 0.5;
            quadratic[i].set_column(l, &cross);
            quadratic[l].set_column(i, &cross);
        }
    }
    (p0, linear, quadratic)
}

/// Evaluates [`CertificateFigures`] at region points.
#[derive(Clone)]
pub struct CertificateFigureEvaluator {
    motion: IdealMotion,
    /// For p(t, q) at the points the central differences need.
    shifted: IdealMotion,
    /// The joints W the task does not move.
    free_joints: Vec<usize>,
    /// 1 / w_i of the drive gains' pattern P (ones without one).
    inverse_pattern: DVector<f64>,
}

impl CertificateFigureEvaluator {
    /// `pattern`: the drive gains' w_i (min 1), or empty for equal gains.
    pub fn new(
        space: TaskSpace,
        robot: &Robot,
        task_gain: f64,
        free_joints: &[usize],
        pattern: &[f64],
    ) -> Self {
        let n = robot.dof();
        CertificateFigureEvaluator {
            motion: IdealMotion::new(space, robot, task_gain),
            shifted: IdealMotion::new(space, robot, task_gain),
            free_joints: free_joints.to_vec(),
            inverse_pattern: DVector::from_fn(n, |i, _| pattern.get(i).map_or(1.0, |w| 1.0 / w)),
        }
    }

    pub fn evaluate(
        &mut self,
        robot: &Robot,
        ws: &mut Workspace,
        trajectory: &Trajectory,
        t: f64,
        q: &[f64],
    ) -> Result<CertificateFigures, MotionSingularity> {
        let mut f = CertificateFigures {
            bounds: [0.0; Bound::COUNT],
            joint_torque: Vec::new(),
        };
        let motion = &mut self.motion;
        motion.at(robot, ws, trajectory, t, q)?;
        let k = motion.task_gain;
        let (j, jp) = (&motion.jacobian, &motion.pseudo_inverse);
        let u0 = jp * &motion.xd_dot;

        let mass = crba(robot, ws, q).clone();
        f[Bound::MassMax] = symmetric_eigenvalues(&mass)
            .map_err(MotionSingularity::not_converged(Bound::MassMax.symbol()))?
            .max();
        f[Bound::Jacobian] = spectral_norm(Bound::Jacobian, j)?;
        f[Bound::Gravity] = motion.gravity.norm();

        // P^-1 a: each row of a divided by its joint's w_i.
        let inverse_pattern = &self.inverse_pattern;
        let scaled =
            |a: &DMatrix<f64>| DMatrix::from_fn(a.nrows(), a.ncols(), |r, c| a[(r, c)] * inverse_pattern[r]);
        let gravity_rate = scaled(&gravity_rate(robot, ws, q));
        f[Bound::GravityRate] = spectral_norm(Bound::GravityRate, &gravity_rate)?;
        f[Bound::NominalGravityRate] = (&gravity_rate * &u0).norm();
        f[Bound::GravityRateGain] = k * spectral_norm(Bound::GravityRateGain, &(&gravity_rate * jp))?;

        let djp = &motion.pseudo_inverse_derivatives;
        f[Bound::PseudoInverseRate] = unfolding_norm(Bound::PseudoInverseRate, djp.iter())?;
        let nominal_rate = DMatrix::from_columns(&djp.iter().map(|d| d * &motion.xd_dot).collect::<Vec<_>>());
        f[Bound::NominalPseudoInverseRate] = spectral_norm(Bound::NominalPseudoInverseRate, &nominal_rate)?;
        f[Bound::ProjectedTaskGain] = k * spectral_norm(Bound::ProjectedTaskGain, &(jp * j))?;
        f[Bound::PseudoInverseGain] = k * spectral_norm(Bound::PseudoInverseGain, jp)?;

        // A singular M (massless links) leaves the bounds through M^-1 infinite.
        match mass.cholesky() {
            Some(mass_factor) => {
                (f[Bound::Christoffel], f[Bound::NominalChristoffel]) =
                    christoffel_bounds(robot, ws, q, &mass_factor, &u0)?;
                (f[Bound::ViscousAcceleration], f[Bound::CoulombAcceleration]) =
                    friction_bounds(robot, &mass_factor)?;
            }
            None => {
                for bound in [
                    Bound::Christoffel,
                    Bound::NominalChristoffel,
                    Bound::ViscousAcceleration,
                    Bound::CoulombAcceleration,
                ] {
                    f[bound] = f64::INFINITY;
                }
            }
        }

        let (p0, linear, quadratic) = torque_split(motion, robot, ws);
        f[Bound::NominalTorque] = p0.norm();
        f[Bound::TorqueGain] = spectral_norm(Bound::TorqueGain, &linear)?;
        f[Bound::TorqueQuadratic] = unfolding_norm(Bound::TorqueQuadratic, quadratic.iter())?;
        let p0 = p0.component_mul(inverse_pattern);
        let (linear, quadratic): (DMatrix<f64>, Vec<DMatrix<f64>>) =
            (scaled(&linear), quadratic.iter().map(scaled).collect());
        f[Bound::PatternNominalTorque] = p0.norm();
        f[Bound::PatternTorqueGain] = spectral_norm(Bound::PatternTorqueGain, &linear)?;
        f[Bound::PatternTorqueQuadratic] = unfolding_norm(Bound::PatternTorqueQuadratic, quadratic.iter())?;
        f[Bound::NominalTaskTorque] = (j * &p0).norm();
        f[Bound::TaskTorqueGain] = spectral_norm(Bound::TaskTorqueGain, &(j * &linear))?;
        let task_quadratic: Vec<DMatrix<f64>> = quadratic.iter().map(|b| j * b).collect();
        f[Bound::TaskTorqueQuadratic] = unfolding_norm(Bound::TaskTorqueQuadratic, task_quadratic.iter())?;

        let free = &self.free_joints;
        f[Bound::FreeGravity] = free
            .iter()
            .fold(0.0, |sum, &c| sum + motion.gravity[c].powi(2))
            .sqrt();
        f[Bound::FreeColumns] = spectral_norm(
            Bound::FreeColumns,
            &DMatrix::from_fn(j.nrows(), free.len(), |r, c| j[(r, free[c])]),
        )?;

        let own_torque = motion.torque_at_task_error(robot, ws) + &motion.gravity;
        f.joint_torque = own_torque.iter().map(|tau| tau.abs()).collect();

        let vd = motion.velocity_and_acceleration(&motion.task_error).0;
        f[Bound::TorqueRate] = self.nominal_torque_rate(robot, ws, trajectory, t, q, &vd)?;
        f[Bound::TorqueSlope] = spectral_norm(
            Bound::TorqueSlope,
            &self.torque_slope(robot, ws, trajectory, t, q)?,
        )?;
        Ok(f)
    }

    /// dp/dq at (t, q), x~ = xd(t) - h(q) differentiated too, by central differences.
    fn torque_slope(
        &mut self,
        robot: &Robot,
        ws: &mut Workspace,
        trajectory: &Trajectory,
        t: f64,
        q: &[f64],
    ) -> Result<DMatrix<f64>, MotionSingularity> {
        let n = robot.dof();
        let mut slope = DMatrix::zeros(n, n);
        let mut shifted_q = q.to_vec();
        for c in 0..n {
            shifted_q[c] = q[c] + TORQUE_STEP;
            let ahead = self.torque_at(robot, ws, trajectory, t, &shifted_q)?;
            shifted_q[c] = q[c] - TORQUE_STEP;
            let behind = self.torque_at(robot, ws, trajectory, t, &shifted_q)?;
            slope.set_column(c, &((ahead - behind) / (2.0 * TORQUE_STEP)));
            shifted_q[c] = q[c];
        }
        Ok(slope)
    }

    /// p(t, q) = p(t, q, xd(t) - h(q)).
    fn torque_at(
        &mut self,
        robot: &Robot,
        ws: &mut Workspace,
        trajectory: &Trajectory,
        t: f64,
        q: &[f64],
    ) -> Result<DVector<f64>, MotionSingularity> {
        self.shifted.at(robot, ws, trajectory, t, q)?;
        Ok(self.shifted.torque_at_task_error(robot, ws))
    }

    /// |d/ds p(t + s, q + s vd)| at s = 0 by central differences; at the start of the
    /// trajectory or where xd''' jumps (A4), the larger of the two one-sided values
    /// (second-order one-sided differences), since the loop sees both.
    fn nominal_torque_rate(
        &mut self,
        robot: &Robot,
        ws: &mut Workspace,
        trajectory: &Trajectory,
        t: f64,
        q: &[f64],
        vd: &DVector<f64>,
    ) -> Result<f64, MotionSingularity> {
        let h = TORQUE_STEP;
        let jumps = trajectory.jerk_jumps();
        let smooth =
            |from: f64, to: f64| from >= trajectory.t_start && !jumps.iter().any(|&b| from < b && b < to);
        let mut along = |s: f64| {
            let point: Vec<f64> = q.iter().zip(vd.iter()).map(|(q, v)| q + s * v).collect();
            self.torque_at(robot, ws, trajectory, t + s, &point)
        };
        if smooth(t - h, t + h) {
            return Ok(((along(h)? - along(-h)?) / (2.0 * h)).norm());
        }
        let (ahead, behind) = (smooth(t, t + 2.0 * h), smooth(t - 2.0 * h, t));
        if !(ahead || behind) {
            // Jumps closer than 2h: the central value is the best there is.
            return Ok(((along(h)? - along(-h)?) / (2.0 * h)).norm());
        }
        let here = along(0.0)?;
        let mut rate: f64 = 0.0;
        if ahead {
            rate = rate.max(((&here * -3.0 + along(h)? * 4.0 - along(2.0 * h)?) / (2.0 * h)).norm());
        }
        if behind {
            rate = rate.max(((&here * 3.0 - along(-h)? * 4.0 + along(-2.0 * h)?) / (2.0 * h)).norm());
        }
        Ok(rate)
    }
}
