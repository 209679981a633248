//! A C2 cubic spline through timed samples of several coordinates, with its exact
//! first and second derivatives (de Boor, A Practical Guide to Splines, ch. IV).
//!
//! On [t_i, t_i+1], h = t_i+1 - t_i, A = (t_i+1 - t) / h, B = 1 - A, with M_i the
//! second derivatives at the knots:
//!   y   = A y_i + B y_i+1 + ((A^3 - A) M_i + (B^3 - B) M_i+1) h^2 / 6,
//!   y'  = (y_i+1 - y_i) / h - (3A^2 - 1) h M_i / 6 + (3B^2 - 1) h M_i+1 / 6,
//!   y'' = A M_i + B M_i+1,
//! and the M_i make y' continuous at the inner knots (a tridiagonal system). The ends
//! are either clamped (y' = 0 at both, so that resting before the first and after the
//! last sample is C1; y'' jumps there) or periodic (y, y', y'' match across the wrap).

/// The two end conditions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SplineEnds {
    /// Zero velocity at the first and the last knot.
    Clamped,
    /// The last sample equals the first and the spline repeats with period t_N - t_0.
    Periodic,
}

/// The spline of `m` coordinates through knots `time` (strictly increasing).
#[derive(Clone, Debug, PartialEq)]
pub struct CubicSpline {
    time: Vec<f64>,
    /// Row k: the m coordinates at time[k].
    values: Vec<f64>,
    /// Row k: the m second derivatives at time[k].
    second: Vec<f64>,
    m: usize,
    ends: SplineEnds,
}

impl CubicSpline {
    /// The spline through rows `values` (time.len() rows of m), for checked samples:
    /// at least 2 strictly increasing knots, at least 4 for a periodic spline, whose
    /// last row then equals its first.
    pub fn new(time: Vec<f64>, values: Vec<f64>, m: usize, ends: SplineEnds) -> Self {
        let rows = time.len();
        assert!(
            rows >= 2 && values.len() == rows * m,
            "a spline needs >= 2 rows of m values"
        );
        assert!(
            ends == SplineEnds::Clamped || rows >= 4,
            "a periodic spline needs >= 4 rows"
        );
        let h: Vec<f64> = time.windows(2).map(|w| w[1] - w[0]).collect();
        let slope = |k: usize, j: usize| (values[(k + 1) * m + j] - values[k * m + j]) / h[k];
        let mut second = vec![0.0; rows * m];
        let mut rhs = vec![0.0; rows];
        let n = h.len();
        match ends {
            SplineEnds::Clamped => {
                // Rows 0 and n: y'(t_0) = 0 and y'(t_n) = 0; rows 1..n: y' continuous.
                let mut sub = vec![0.0; rows];
                let mut diag = vec![0.0; rows];
                let mut sup = vec![0.0; rows];
                diag[0] = h[0] / 3.0;
                sup[0] = h[0] / 6.0;
                for i in 1..n {
                    sub[i] = h[i - 1] / 6.0;
                    diag[i] = (h[i - 1] + h[i]) / 3.0;
                    sup[i] = h[i] / 6.0;
                }
                sub[n] = h[n - 1] / 6.0;
                diag[n] = h[n - 1] / 3.0;
                for j in 0..m {
                    rhs[0] = slope(0, j);
                    for i in 1..n {
                        rhs[i] = slope(i, j) - slope(i - 1, j);
                    }
                    rhs[n] = -slope(n - 1, j);
                    let x = solve_tridiagonal(&sub, &diag, &sup, &rhs);
                    for k in 0..rows {
                        second[k * m + j] = x[k];
                    }
                }
            }
            SplineEnds::Periodic => {
                // Unknowns M_0..M_n-1 (M_n = M_0); row i couples M_i-1, M_i, M_i+1 cyclically.
                let before = |i: usize| if i == 0 { n - 1 } else { i - 1 };
                let sub: Vec<f64> = (0..n).map(|i| h[before(i)] / 6.0).collect();
                let diag: Vec<f64> = (0..n).map(|i| (h[before(i)] + h[i]) / 3.0).collect();
                let sup: Vec<f64> = (0..n).map(|i| h[i] / 6.0).collect();
                for j in 0..m {
                    let rhs: Vec<f64> = (0..n).map(|i| slope(i, j) - slope(before(i), j)).collect();
                    let x = solve_cyclic(&sub, &diag, &sup, &rhs);
                    for k in 0..rows {
                        second[k * m + j] = x[k % n];
                    }
                }
            }
        }
        CubicSpline {
            time,
            values,
            second,
            m,
            ends,
        }
    }

    pub fn knots(&self) -> &[f64] {
        &self.time
    }

    /// The coordinates at knot k.
    pub fn row(&self, k: usize) -> &[f64] {
        &self.values[k * self.m..][..self.m]
    }

    pub fn ends(&self) -> SplineEnds {
        self.ends
    }

    /// t_N - t_0.
    pub fn duration(&self) -> f64 {
        self.time[self.time.len() - 1] - self.time[0]
    }

    /// Writes y(t), y'(t), y''(t); allocates nothing. Clamped: before t_0 and after t_N
    /// the spline rests at its first or last row. Periodic: t is taken modulo the period.
    pub fn evaluate(&self, t: f64, y: &mut [f64], y_dot: &mut [f64], y_ddot: &mut [f64]) {
        let (t0, last) = (self.time[0], self.time.len() - 1);
        let t = match self.ends {
            SplineEnds::Periodic => t0 + (t - t0).rem_euclid(self.duration()),
            SplineEnds::Clamped if t <= t0 || t >= self.time[last] => {
                y.copy_from_slice(self.row(if t <= t0 { 0 } else { last }));
                y_dot.fill(0.0);
                y_ddot.fill(0.0);
                return;
            }
            SplineEnds::Clamped => t,
        };
        // The segment [t_i, t_i+1] holding t: the last knot <= t.
        let i = (self.time.partition_point(|&k| k <= t).max(1) - 1).min(last - 1);
        let h = self.time[i + 1] - self.time[i];
        let a = (self.time[i + 1] - t) / h;
        let b = 1.0 - a;
        let m = self.m;
        for j in 0..m {
            let (y0, y1) = (self.values[i * m + j], self.values[(i + 1) * m + j]);
            let (m0, m1) = (self.second[i * m + j], self.second[(i + 1) * m + j]);
            y[j] = a * y0 + b * y1 + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6.0;
            y_dot[j] =
                (y1 - y0) / h - (3.0 * a * a - 1.0) * h * m0 / 6.0 + (3.0 * b * b - 1.0) * h * m1 / 6.0;
            y_ddot[j] = a * m0 + b * m1;
        }
    }
}

/// The Thomas algorithm for a diagonally dominant tridiagonal system (sub[0] and
/// sup[last] unused).
fn solve_tridiagonal(sub: &[f64], diag: &[f64], sup: &[f64], rhs: &[f64]) -> Vec<f64> {
    let n = diag.len();
    let mut c = vec![0.0; n];
    let mut x = vec![0.0; n];
    c[0] = sup[0] / diag[0];
    x[0] = rhs[0] / diag[0];
    for i in 1..n {
        let pivot = diag[i] - sub[i] * c[i - 1];
        c[i] = sup[i] / pivot;
        x[i] = (rhs[i] - sub[i] * x[i - 1]) / pivot;
    }
    for i in (0..n - 1).rev() {
        x[i] -= c[i] * x[i + 1];
    }
    x
}

/// A cyclic tridiagonal system (sub[0] couples row 0 to the last unknown, sup[last]
/// the last row to the first), n >= 3, by Sherman-Morrison on the Thomas algorithm
/// (Press et al., Numerical Recipes, 2.7).
fn solve_cyclic(sub: &[f64], diag: &[f64], sup: &[f64], rhs: &[f64]) -> Vec<f64> {
    let n = diag.len();
    let (corner_low, corner_high) = (sup[n - 1], sub[0]);
    let gamma = -diag[0];
    let mut b = diag.to_vec();
    b[0] -= gamma;
    b[n - 1] -= corner_low * corner_high / gamma;
    let x = solve_tridiagonal(sub, &b, sup, rhs);
    let mut u = vec![0.0; n];
    u[0] = gamma;
    u[n - 1] = corner_low;
    let z = solve_tridiagonal(sub, &b, sup, &u);
    let factor = (x[0] + corner_high * x[n - 1] / gamma) / (1.0 + z[0] + corner_high * z[n - 1] / gamma);
    x.iter().zip(&z).map(|(x, z)| x - factor * z).collect()
}
