//! The co-simulation step limit of the separate PiDrive + Manipulator pair: the PI
//! torque is held over a communication step h (zero-order hold), so the fast velocity
//! mode of the arm is a sampled-data loop. Linearised about a configuration q at rest
//! (C = 0, the integral's slow term left out), with the joints' viscous friction B:
//!   M v' = -B v + tau,  tau_k = -Kp v_k       (Gauss-Seidel: the drive sees v_k)
//!                       tau_k = -Kp v_(k-1)   (Jacobi: one more step of delay).
//! In w = L^T v (M = L L^T) with A = L^-1 B L^-T = U diag(a) U^T and K = L^-1 Kp L^-T,
//! one step is w+ = E w - G K w_(k or k-1) with E = U diag(exp(-h a)) U^T and
//! G = U diag(h phi(h a)) U^T, phi(x) = (1 - exp(-x)) / x. E and G commute, so E - G K
//! is similar to the symmetric E - P, P = G^1/2 K G^1/2, whose eigenvalues are < 1: the
//! Gauss-Seidel loop is stable iff I + E - P is positive definite. The Jacobi loop,
//! det(z^2 I - z E + P) = 0, keeps its roots inside the unit circle while P < I (a root
//! on it would need x* (I - P) x = 0); that is its limit here, exact for one joint and
//! without friction, and below the exact one otherwise. Both tests are Cholesky
//! factorizations, which do not iterate. Without friction the limits are
//! h < 2 / lambda_max(K) (Jacobi: 1 / lambda_max); friction raises them.

use super::dense_budget::spread;
use crate::decompositions::{NotConverged, symmetric_eigen, symmetric_eigenvalues};
use crate::dynamics::crba;
use crate::model::Robot;
use crate::workspace::Workspace;
use nalgebra::{DMatrix, DVector};

/// The largest communication steps of the separate pair, over the configurations;
/// infinite when the friction keeps the loop stable at any step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepLimits {
    pub gauss_seidel: f64,
    pub jacobi: f64,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Master {
    GaussSeidel,
    Jacobi,
}

/// Doublings of the step tried before the loop counts as stable at any step.
const MAX_DOUBLINGS: usize = 40;
/// Bisection steps: the limit to a relative 1e-9, past the digits anyone prints.
const BISECTIONS: usize = 30;

impl StepLimits {
    /// The limits over `configurations`, or over those [`spread`] keeps for a long chain.
    pub fn of(
        robot: &Robot,
        ws: &mut Workspace,
        configurations: &[Vec<f64>],
        kp_total: &[f64],
    ) -> Result<Self, NotConverged> {
        let viscous: Vec<f64> = robot.joints.iter().map(|j| j.drive.viscous).collect();
        let mut limits = StepLimits {
            gauss_seidel: f64::INFINITY,
            jacobi: f64::INFINITY,
        };
        for q in spread(configurations, robot.dof()) {
            let mode = SampledLoop::new(crba(robot, ws, q), &viscous, kp_total)?;
            limits.gauss_seidel = limits.gauss_seidel.min(mode.limit(Master::GaussSeidel));
            limits.jacobi = limits.jacobi.min(mode.limit(Master::Jacobi));
        }
        Ok(limits)
    }
}

/// The linearised loop at one configuration, in the coordinates U^T w.
struct SampledLoop {
    /// Eigenvalues a of A = L^-1 B L^-T; None without friction (A = 0).
    friction_rates: Option<DVector<f64>>,
    /// U^T K U, K = L^-1 Kp L^-T.
    gain: DMatrix<f64>,
    /// 2 / lambda_max(K): the limit without friction (Gauss-Seidel).
    rigid_limit: f64,
}

impl SampledLoop {
    fn new(mass: &DMatrix<f64>, viscous: &[f64], kp: &[f64]) -> Result<Self, NotConverged> {
        let n = kp.len();
        let l = mass.clone().cholesky().expect("M is positive definite").l();
        let l_inverse = l.try_inverse().expect("L is invertible");
        let congruent = |d: &[f64]| {
            let scaled = DMatrix::from_fn(n, n, |r, c| l_inverse[(r, c)] * d[c]);
            let product = &scaled * l_inverse.transpose();
            (&product + product.transpose()) * 0.5
        };
        let gain = congruent(kp);
        let rigid_limit = 2.0 / symmetric_eigenvalues(&gain)?.max();
        if viscous.iter().all(|&b| b == 0.0) {
            return Ok(SampledLoop {
                friction_rates: None,
                gain,
                rigid_limit,
            });
        }
        let friction = symmetric_eigen(congruent(viscous))?;
        let u = &friction.eigenvectors;
        Ok(SampledLoop {
            friction_rates: Some(friction.eigenvalues.map(|a| a.max(0.0))),
            gain: u.transpose() * gain * u,
            rigid_limit,
        })
    }

    /// Whether the loop is stable at step h (see the module's comment).
    fn stable(&self, rates: &DVector<f64>, h: f64, master: Master) -> bool {
        let hold = |x: f64| {
            if x < 1e-8 {
                1.0 - x / 2.0
            } else {
                -(-x).exp_m1() / x
            }
        };
        let root_g = rates.map(|a| (h * hold(h * a)).sqrt());
        let n = rates.len();
        let margin = DMatrix::from_fn(n, n, |r, c| {
            let identity = if r == c { 1.0 } else { 0.0 };
            let decay = if r == c && master == Master::GaussSeidel {
                (-h * rates[r]).exp()
            } else {
                0.0
            };
            identity + decay - root_g[r] * self.gain[(r, c)] * root_g[c]
        });
        margin.cholesky().is_some()
    }

    /// The smallest h at which the loop stops being stable (infinite if none).
    fn limit(&self, master: Master) -> f64 {
        let Some(rates) = &self.friction_rates else {
            return match master {
                Master::GaussSeidel => self.rigid_limit,
                Master::Jacobi => self.rigid_limit / 2.0,
            };
        };
        let mut stable = 0.0;
        let mut unstable = self.rigid_limit;
        let mut doublings = 0;
        while self.stable(rates, unstable, master) {
            stable = unstable;
            unstable *= 2.0;
            doublings += 1;
            if doublings > MAX_DOUBLINGS {
                return f64::INFINITY;
            }
        }
        for _ in 0..BISECTIONS {
            let middle = 0.5 * (stable + unstable);
            if self.stable(rates, middle, master) {
                stable = middle;
            } else {
                unstable = middle;
            }
        }
        stable
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One joint: the closed forms h < (2 or 1) M / Kp without friction, and with
    /// viscous B, from w+ = (e - (Kp/B)(1 - e)) w (Gauss-Seidel, e = exp(-h B / M)):
    /// h < (M/B) ln((Kp + B) / (Kp - B)), stable at any step for Kp <= B.
    #[test]
    fn one_joint_matches_the_closed_forms() {
        let mass = DMatrix::from_element(1, 1, 0.5);
        let rigid = SampledLoop::new(&mass, &[0.0], &[100.0]).unwrap();
        assert!((rigid.limit(Master::GaussSeidel) - 0.01).abs() < 1e-13);
        assert!((rigid.limit(Master::Jacobi) - 0.005).abs() < 1e-13);
        let (m, b, kp) = (0.5, 20.0, 100.0);
        let damped = SampledLoop::new(&mass, &[b], &[kp]).unwrap();
        let expected = m / b * ((kp + b) / (kp - b)).ln();
        assert!((damped.limit(Master::GaussSeidel) / expected - 1.0).abs() < 1e-8);
        // Jacobi: z^2 - e z + c = 0 with c = (Kp/B)(1 - e) loses stability at c = 1.
        let jacobi = -m / b * (1.0 - b / kp).ln();
        assert!((damped.limit(Master::Jacobi) / jacobi - 1.0).abs() < 1e-8);
        let dominated = SampledLoop::new(&mass, &[b], &[0.9 * b]).unwrap();
        assert_eq!(dominated.limit(Master::GaussSeidel), f64::INFINITY);
    }

    /// The spectral radius of one step of h, from the eigenvalues of the step matrix.
    fn radius(mass: &DMatrix<f64>, viscous: &[f64], kp: &[f64], h: f64, master: Master) -> f64 {
        let n = kp.len();
        let l_inverse = mass.clone().cholesky().unwrap().l().try_inverse().unwrap();
        let congruent = |d: &[f64]| {
            &l_inverse * DMatrix::from_diagonal(&DVector::from_column_slice(d)) * l_inverse.transpose()
        };
        let friction = symmetric_eigen(congruent(viscous)).unwrap();
        let u = &friction.eigenvectors;
        let function = |f: &dyn Fn(f64) -> f64| {
            u * DMatrix::from_diagonal(&friction.eigenvalues.map(|a| f(h * a))) * u.transpose()
        };
        let decay = function(&|x| (-x).exp());
        let response = function(&|x| h * -(-x).exp_m1() / x) * congruent(kp);
        let step = match master {
            Master::GaussSeidel => decay - response,
            Master::Jacobi => {
                let mut block = DMatrix::zeros(2 * n, 2 * n);
                block.view_mut((0, 0), (n, n)).copy_from(&decay);
                block.view_mut((0, n), (n, n)).copy_from(&(-response));
                block.view_mut((n, 0), (n, n)).fill_with_identity();
                block
            }
        };
        let eigenvalues = crate::decompositions::complex_eigenvalues(step).unwrap();
        eigenvalues.iter().map(|z| z.norm()).fold(0.0, f64::max)
    }

    /// Three coupled joints with friction: the Gauss-Seidel limit is where the spectral
    /// radius reaches 1; below the Jacobi limit the radius is < 1.
    #[test]
    fn coupled_joints_match_the_spectral_radius() {
        let mass = DMatrix::from_row_slice(3, 3, &[2.0, 0.6, 0.3, 0.6, 1.0, 0.2, 0.3, 0.2, 0.5]);
        let (viscous, kp) = ([5.0, 0.5, 2.0], [300.0, 150.0, 80.0]);
        let mode = SampledLoop::new(&mass, &viscous, &kp).unwrap();
        let gauss_seidel = mode.limit(Master::GaussSeidel);
        assert!(radius(&mass, &viscous, &kp, 0.999 * gauss_seidel, Master::GaussSeidel) < 1.0);
        assert!(radius(&mass, &viscous, &kp, 1.001 * gauss_seidel, Master::GaussSeidel) > 1.0);
        let jacobi = mode.limit(Master::Jacobi);
        for fraction in [0.2, 0.6, 0.999] {
            assert!(radius(&mass, &viscous, &kp, fraction * jacobi, Master::Jacobi) < 1.0);
        }
        assert!(jacobi < gauss_seidel);
    }
}
