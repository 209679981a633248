use super::bounds::CertificateBounds;
use super::figures::Bound;
use crate::decompositions::{NotConverged, complex_eigenvalues};
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};

/// Points t1 of the sharper settling time's search (log-spaced over [1e-4, 40] / mu).
const SETTLING_POINTS: usize = 400;

/// The drive gains as the comparison system sees them: d_i = kp_i + gamma_i, one alpha.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriveSpread {
    /// d_min = min_i d_i.
    pub d_min: f64,
    /// d_max = max_i d_i.
    pub d_max: f64,
    /// alpha = ki_i / kp_i, the same for every joint.
    pub alpha: f64,
    /// D / d_min is the bounds' pattern P (equal gains without one), so JP0, JPL and JPQ
    /// bound J D^-1 p (B1'); otherwise kJ P0P, kJ PLP, kJ PQP do.
    pub follows_pattern: bool,
}

impl DriveSpread {
    /// s_D = sqrt(d_max / d_min) (1 for equal gains).
    pub fn spread(&self) -> f64 {
        (self.d_max / self.d_min).sqrt()
    }
}

/// The comparison system D+y <= A y + b of y = (X, Z, E) = (|x~|, |xit|,
/// |D^(-1/2) e| / sqrt(d_min)) on the box {|x~| <= Xbar, |v~| <= Vbar} (docs/certificate.md,
/// section 6, (C)), with the design start's y(t0) <= y0 (I).
#[derive(Clone, Debug, PartialEq)]
pub struct ComparisonSystem {
    /// Metzler: every off-diagonal entry > 0.
    pub a: Matrix3<f64>,
    pub b: Vector3<f64>,
    pub y0: Vector3<f64>,
    /// (V): |v~| <= v0 + v_row . y with v0 = P0P / d_min, v_row = (vX, alpha, 1).
    pub v0: f64,
    pub v_row: Vector3<f64>,
    /// cE, the coefficient of |v~| in the E row.
    pub rate_coupling: f64,
    /// Xbar and Vbar.
    pub box_x: f64,
    pub box_v: f64,
}

/// A, b and y0 of (C) and (I) for the design start (|x~(t0)| <= x0, v~(t0) = 0,
/// xit(t0) = 0, so phi(t0) = 0 and e(t0) = -p(t0, q0)) and K = k I:
///
/// ```text
/// cE = s_D (DJ0 + kdJp1 k Xbar + kJKJ + alpha + kG/d + 2 GamV0 + 2 kGam kJpK Xbar + kGam Vbar + kMB) + PD/d
///
///      | -k + JPX/d                    alpha kJ              kJ                    |
/// A =  | vX + (GL + kG vX)/(alpha d)   -alpha + kG/d         1 + kG/(alpha d)      |
///      | cE vX + s_D GL/d              cE alpha              -d/lambda_max{M} + cE |
///
/// b  = (JP0/d, v0 + (G0 + kG v0)/(alpha d), cE v0 + (s_D G0 + P1)/d + s_D FC),
/// y0 = (x0, 0, (P0 + PX x0)/d),
/// ```
///
/// d = d_min, PX = PL + PQ Xbar, JPX = JPL + JPQ Xbar, v0 = P0P/d, vX = (PLP + PQP Xbar)/d
/// (B1P); for gains off the bounds' pattern JP0, JPL, JPQ are replaced by kJ P0P, kJ PLP,
/// kJ PQP (B1').
pub fn comparison_system(
    bounds: &CertificateBounds,
    drive: &DriveSpread,
    x0: f64,
    box_x: f64,
    box_v: f64,
) -> ComparisonSystem {
    let v = |bound| bounds.value(bound);
    let (d, alpha, s_d) = (drive.d_min, drive.alpha, drive.spread());
    let k = bounds.task_gain;
    let kj = v(Bound::Jacobian);
    let kg = v(Bound::GravityRate);
    let gl = v(Bound::GravityRateGain);
    let g0 = v(Bound::NominalGravityRate);
    let p0 = v(Bound::NominalTorque);
    let px = v(Bound::TorqueGain) + v(Bound::TorqueQuadratic) * box_x;
    let (p0_pattern, px_pattern) = (
        v(Bound::PatternNominalTorque),
        v(Bound::PatternTorqueGain) + v(Bound::PatternTorqueQuadratic) * box_x,
    );
    let (jp0, jpx) = if drive.follows_pattern {
        (
            v(Bound::NominalTaskTorque),
            v(Bound::TaskTorqueGain) + v(Bound::TaskTorqueQuadratic) * box_x,
        )
    } else {
        (kj * p0_pattern, kj * px_pattern)
    };
    let (v0, vx) = (p0_pattern / d, px_pattern / d);
    let residual_m = v(Bound::NominalPseudoInverseRate)
        + v(Bound::PseudoInverseRate) * k * box_x
        + v(Bound::ProjectedTaskGain)
        + alpha
        + kg / d;
    let residual_c = 2.0 * v(Bound::NominalChristoffel)
        + 2.0 * v(Bound::Christoffel) * v(Bound::PseudoInverseGain) * box_x
        + v(Bound::Christoffel) * box_v
        + v(Bound::ViscousAcceleration);
    let ce = s_d * (residual_m + residual_c) + v(Bound::TorqueSlope) / d;
    #[rustfmt::skip]
    let a = Matrix3::new(
        -k + jpx / d, alpha * kj, kj,
        vx + (gl + kg * vx) / (alpha * d), -alpha + kg / d, 1.0 + kg / (alpha * d),
        ce * vx + s_d * gl / d, ce * alpha, -d / v(Bound::MassMax) + ce,
    );
    let b = Vector3::new(
        jp0 / d,
        v0 + (g0 + kg * v0) / (alpha * d),
        ce * v0 + (s_d * g0 + v(Bound::TorqueRate)) / d + s_d * v(Bound::CoulombAcceleration),
    );
    ComparisonSystem {
        a,
        b,
        y0: Vector3::new(x0, 0.0, (p0 + px * x0) / d),
        v0,
        v_row: Vector3::new(vx, alpha, 1.0),
        rate_coupling: ce,
        box_x,
        box_v,
    }
}

/// The leading principal minors of -A, in order. -A (a Z-matrix for Metzler A) is a
/// nonsingular M-matrix, i.e. A is Hurwitz with (-A)^-1 >= 0, iff all three are > 0 (R1).
pub fn leading_minors(a: &Matrix3<f64>) -> [f64; 3] {
    let minus = -a;
    [
        minus[(0, 0)],
        minus[(0, 0)] * minus[(1, 1)] - minus[(0, 1)] * minus[(1, 0)],
        minus.determinant(),
    ]
}

/// The least B >= y0 with A B + b <= 0 (R2), for Metzler A with -A a nonsingular
/// M-matrix: the box {0 <= Y <= B} is then forward invariant for Y' = A Y + b.
///
/// B is the least fixed point of B_i <- max(y0_i, (b_i + sum_{j != i} A_ij B_j) / -A_ii)
/// (the Gauss-Seidel iteration of the doc increases to it from y0); equivalently the
/// solution of the linear complementarity problem B >= y0, w = -(A B + b) >= 0,
/// (B - y0) . w = 0, which is unique because an M-matrix is a P-matrix. It is found
/// exactly: of the 8 sets F of components above y0 (where (A B + b)_F = 0), the one whose
/// solution is complementary.
pub fn least_invariant_box(a: &Matrix3<f64>, b: &Vector3<f64>, y0: &Vector3<f64>) -> Vector3<f64> {
    let candidate = |free: [bool; 3]| {
        let mut boxed = *y0;
        let rows: Vec<usize> = (0..3).filter(|&i| free[i]).collect();
        if !rows.is_empty() {
            // A_FF B_F = -(b_F + A_{F,not F} y0).
            let size = rows.len();
            let matrix = DMatrix::from_fn(size, size, |r, c| a[(rows[r], rows[c])]);
            let rhs = DVector::from_fn(size, |r, _| {
                let i = rows[r];
                -b[i]
                    - (0..3)
                        .filter(|&j| !free[j])
                        .map(|j| a[(i, j)] * y0[j])
                        .sum::<f64>()
            });
            let solution = matrix.lu().solve(&rhs)?;
            for (r, &i) in rows.iter().enumerate() {
                boxed[i] = solution[r];
            }
        }
        // How far it is from complementary, relative to the sizes involved.
        let residual = a * boxed + b;
        let scale = a.abs() * boxed.abs() + b.abs();
        let violation = (0..3)
            .map(|i| {
                if free[i] {
                    (y0[i] - boxed[i]) / boxed[i].abs().max(y0[i].abs()).max(f64::MIN_POSITIVE)
                } else {
                    residual[i] / scale[i].max(f64::MIN_POSITIVE)
                }
            })
            .fold(f64::NEG_INFINITY, f64::max);
        Some((violation, boxed))
    };
    (0..8)
        .filter_map(|bits: usize| candidate([bits & 1 != 0, bits & 2 != 0, bits & 4 != 0]))
        .min_by(|(u, _), (w, _)| u.total_cmp(w))
        .map(|(_, boxed)| boxed)
        .expect("F = {} always gives a candidate")
}

/// The Perron pair of a Metzler, irreducible A: its rightmost eigenvalue -mu (real)
/// and the eigenvector pi > 0 (max_i pi_i = 1), with A pi = -mu pi.
pub fn perron_pair(a: &Matrix3<f64>) -> Result<(f64, Vector3<f64>), NotConverged> {
    let rightmost = complex_eigenvalues(*a)?
        .iter()
        .map(|l| l.re)
        .fold(f64::NEG_INFINITY, f64::max);
    // The null vector of A - lambda I: the cross product of two of its rows.
    let shifted = a - Matrix3::identity() * rightmost;
    let rows = [
        shifted.row(0).transpose(),
        shifted.row(1).transpose(),
        shifted.row(2).transpose(),
    ];
    let pi = [(0, 1), (0, 2), (1, 2)]
        .iter()
        .map(|&(i, j)| rows[i].cross(&rows[j]))
        .max_by(|u, w| u.norm().total_cmp(&w.norm()))
        .expect("three pairs");
    let pi = pi.map(f64::abs);
    Ok((-rightmost, pi / pi.max()))
}

/// The solution Y(t) = y_inf + e^(A (t - t0)) (y0 - y_inf) of the comparison system at
/// t - t0 = `elapsed`.
pub fn comparison_solution(
    a: &Matrix3<f64>,
    y0: &Vector3<f64>,
    y_inf: &Vector3<f64>,
    elapsed: f64,
) -> Vector3<f64> {
    y_inf + (a * elapsed).exp() * (y0 - y_inf)
}

/// theta = max_i (y_i - y_inf_i)^+ / pi_i: y - y_inf <= theta pi.
pub fn perron_excess(y: &Vector3<f64>, y_inf: &Vector3<f64>, pi: &Vector3<f64>) -> f64 {
    (0..3)
        .map(|i| (y[i] - y_inf[i]).max(0.0) / pi[i])
        .fold(0.0, f64::max)
}

/// (R6): T = (1/mu) ln(theta pi_X / (c - y_inf_X))^+, after which X <= c (c > y_inf_X).
pub fn perron_settling_time(theta: f64, mu: f64, pi: &Vector3<f64>, gap: f64) -> f64 {
    if theta <= 0.0 {
        0.0
    } else {
        ((theta * pi[0] / gap).ln() / mu).max(0.0)
    }
}

/// The sharper T: min over t1 >= 0 of t1 + (1/mu) ln(theta1 pi_X / (c - y_inf_X))^+ with
/// theta1 the excess of Y(t1) (every t1 gives a valid T, since e^(A s) >= 0 for Metzler A).
pub fn settling_time(
    a: &Matrix3<f64>,
    y0: &Vector3<f64>,
    y_inf: &Vector3<f64>,
    (mu, pi): (f64, &Vector3<f64>),
    c: f64,
) -> f64 {
    let gap = c - y_inf[0];
    let at = |t1: f64| {
        let theta = perron_excess(&comparison_solution(a, y0, y_inf, t1), y_inf, pi);
        t1 + perron_settling_time(theta, mu, pi, gap)
    };
    let (first, last) = (1e-4 / mu, 40.0 / mu);
    (0..SETTLING_POINTS)
        .map(|i| first * (last / first).powf(i as f64 / (SETTLING_POINTS - 1) as f64))
        .map(at)
        .fold(at(0.0), f64::min)
}
