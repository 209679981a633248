use super::bounds::RegionBounds;
use crate::decompositions::{NotConverged, symmetric_eigenvalues};
use nalgebra::{Matrix2, Matrix3};

/// The designer's free choices (steps 1, 2, 4 and 7 of the paper's section 4.3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains {
    /// kp > 0.
    pub kp: f64,
    /// ki = fraction * ki_max, in (0, 1) so that the strict (40) holds.
    pub ki_fraction: f64,
    /// lambda{K}: K = task_gain I, above kJ^2 / (4 kp) (the strict (46)).
    pub task_gain: f64,
    /// eps = theta lambda3 / s2, theta in (0, 1) (eq. 57).
    pub theta: f64,
}

/// Every quantity of the tuning procedure, for gains and region bounds.
#[derive(Clone, Debug, PartialEq)]
pub struct Design {
    pub gains: Gains,
    /// |z(t0)|.
    pub z0: f64,
    /// The strict (40): ki < ki_max = 2 kp^2 lambda_min{M} / (lambda_max{M}^2 - lambda_min{M}^2).
    pub ki_max: f64,
    pub ki: f64,
    /// alpha = ki / kp (eq. 27).
    pub alpha: f64,
    /// The strict (46): lambda_min{K} > kJ^2 / (4 kp).
    pub task_gain_min: f64,
    /// How s0, s1, s2 bound the kdJp term.
    pub rate_form: PseudoInverseRateForm,
    /// The |z| bound the joint-speed bound qd_max is taken at (>= sigma).
    pub speed_state_bound: f64,
    /// qd_max = kJp ||xd_dot||_M + (kJp lambda_max{K} + 1) speed_state_bound.
    pub qd_max: f64,
    /// kdJp(qd_max).
    pub kdjp: f64,
    /// Appendix A: ||d(t, z)|| <= s2 |z|^2 + s1 |z| + s0.
    pub s0: f64,
    pub s1: f64,
    pub s2: f64,
    /// lambda_min{P1} of the paper (eq. 38), <= 0 when (39) fails.
    pub lambda1_paper: f64,
    /// The sharper lower bound min(1/2, lambda_min{B}) (README, correction 2); the one used.
    pub lambda1: f64,
    /// lambda_max{P2}.
    pub lambda2: f64,
    /// lambda_min{Q} (eq. 45).
    pub lambda3: f64,
    pub eps: f64,
    /// eq. 59.
    pub eta: f64,
    /// eq. 58: the uniform bound of |z(t)|.
    pub sigma: f64,
    /// eq. 56, with equality.
    pub gamma: f64,
    /// eta' = 1.01 eta.
    pub eta_prime: f64,
    /// Ultimate bound c = sqrt(lambda2 / lambda1) eta'.
    pub c: f64,
    /// Time after which |z| <= c (Appendix B; 0 when |z0| <= eta').
    pub settling_time: f64,
    /// A sharper time after which |z| <= c. While V > lambda2 eta'^2, |z| is at least
    /// sqrt(V / lambda2), above eta, so Vdot <= g(sqrt(V / lambda2)); and {V <= lambda2 eta'^2}
    /// (where |z| <= c) is invariant. So T = int_{eta'}^{|z0|} 2 lambda2 r / -g(r) dr, in
    /// closed form by partial fractions of -g(r) = (lambda3 - eps s2)(r - eta)(r - eta_-),
    /// eta_- <= 0 its other root.
    pub settling_time_sublevel: f64,
    /// Kp = (kp + gamma) I, Ki = (ki + alpha gamma) I (eq. 24, 26).
    pub kp_total: f64,
    pub ki_total: f64,
    /// Largest co-simulation step: h < 2 lambda_min{M} / (kp + gamma) with inputs
    /// exchanged in order (Gauss-Seidel), h < lambda_min{M} / (kp + gamma) with one
    /// step of delay (Jacobi).
    pub step_gauss_seidel: f64,
    pub step_jacobi: f64,
}

/// kdJp is not a constant (README, correction 4): ||d(J^+)/dt|| <= k |qd| with
/// |qd| <= kJp ||xd_dot||_M + (kJp lambda_max{K} + 1) |z|. Two valid ways to carry it
/// into Appendix A's bound; [`design`] keeps the one with the smaller gamma.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PseudoInverseRateForm {
    /// kdJp = kdJp(qd_max(sigma)), a constant on |z| <= sigma: s0, s1 grow with sigma,
    /// and sigma must solve (58) with them (it may have no solution).
    AtSpeedBound,
    /// kdJp = k (c0 + c1 |z|) kept as a function of |z|: valid for every z, adds
    /// kM k c1 lambda_max{K} to s2 and kM k c1 ||xd_dot||_M to s1.
    GrowingWithSpeed,
}

impl PseudoInverseRateForm {
    pub fn name(self) -> &'static str {
        match self {
            PseudoInverseRateForm::AtSpeedBound => "at_speed_bound",
            PseudoInverseRateForm::GrowingWithSpeed => "growing_with_speed",
        }
    }
}

/// eta' / eta: any eta' > eta is valid; a larger one settles sooner to a larger c.
pub const ETA_PRIME_FACTOR: f64 = 1.01;

/// Why the procedure cannot give a design.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum DesignError {
    #[error("{name} = {value} must be > 0")]
    NotPositive { name: &'static str, value: f64 },
    /// (40) strict: 0 < ki < ki_max.
    #[error("(40) ki < ki_max is strict: the ki fraction {fraction} must be in (0, 1)")]
    KiFraction { fraction: f64 },
    /// lambda_max{M} = lambda_min{M}: (40) puts no limit on ki.
    #[error("(40) gives no ki_max: lambda_min{{M}} = lambda_max{{M}} = {mass} over the region")]
    KiMaxUnbounded { mass: f64 },
    /// (46) strict.
    #[error("(46) fails: lambda_min{{K}} = {task_gain} must be > kJ^2 / (4 kp) = {required}")]
    TaskGainTooSmall { task_gain: f64, required: f64 },
    /// (57): 0 < eps < lambda3 / s2, i.e. 0 < theta < 1.
    #[error("(57) needs 0 < eps < lambda3 / s2 (eps s2 < lambda3): theta = {theta} must be in (0, 1)")]
    Theta { theta: f64 },
    /// s2 = 0 (no Coriolis forces): (57) does not fix eps.
    #[error("s2 = 0 (no Coriolis forces in the region): (57) does not bound eps")]
    NoCoriolis,
    /// The search found no gains whose ultimate bound c reaches the target.
    #[error(
        "no gains reach the ultimate bound c <= {target} with sigma inside the tube: the best found has c = {c} (gamma = {gamma}); give a larger --c or --tube, or a smaller --z0"
    )]
    TargetUnreached { target: f64, c: f64, gamma: f64 },
    /// The eigenvalues of one of the procedure's small matrices did not converge.
    #[error("{figure} could not be computed from the region bounds: {error}")]
    NotConverged {
        figure: &'static str,
        error: NotConverged,
    },
}

impl DesignError {
    /// The error of the decomposition that gives `figure`.
    fn not_converged(figure: &'static str) -> impl Fn(NotConverged) -> Self {
        move |error| DesignError::NotConverged { figure, error }
    }
}

/// (40)'s ki_max = 2 kp^2 lambda_min{M} / (lambda_max{M}^2 - lambda_min{M}^2).
pub fn ki_max(kp: f64, lmin: f64, lmax: f64) -> f64 {
    2.0 * kp * kp * lmin / (lmax * lmax - lmin * lmin)
}

/// (46)'s bound on the task gain: lambda_min{K} > kJ^2 / (4 kp).
pub fn task_gain_min(kj: f64, kp: f64) -> f64 {
    kj * kj / (4.0 * kp)
}

/// lambda_min{P1} of (38), the paper's lower bound V >= [|x~|, |xi|, |v~|] P1 [..]^T.
///
/// V = |x~|^2 / 2 + xi' (alpha kp I + alpha^2 M / 2) xi + alpha xi' M v~ + v~' M v~ / 2 (36).
/// Each term is bounded below on its own: xi' M xi >= lmin |xi|^2, v~' M v~ >= lmin |v~|^2,
/// and the cross term, whose sign is free, by |xi' M v~| <= lmax |xi| |v~|. So
///
/// ```text
/// P1 = [ 1/2  0                          0           ]
///      [ 0    alpha kp + alpha^2 lmin/2  -alpha lmax/2 ]
///      [ 0    -alpha lmax/2              lmin/2      ]
/// ```
///
/// with lambda_max{M} off the diagonal, and P1 > 0 iff its determinant
/// alpha kp lmin / 2 - alpha^2 (lmax^2 - lmin^2) / 4 > 0, which is exactly (39). The
/// sharper `lambda1` of NOTES.md writes V = |x~|^2 / 2 + alpha kp |xi|^2 + phi' M phi / 2,
/// phi = alpha xi + v~, and bounds only phi' M phi >= lmin |phi|^2: its block has
/// alpha lmin / 2 off the diagonal and no lmax at all.
pub fn lambda1_paper(alpha: f64, kp: f64, lmin: f64, lmax: f64) -> Result<f64, DesignError> {
    let p1 = Matrix3::new(
        0.5,
        0.0,
        0.0,
        0.0,
        alpha * kp + 0.5 * alpha * alpha * lmin,
        -0.5 * alpha * lmax,
        0.0,
        -0.5 * alpha * lmax,
        0.5 * lmin,
    );
    let eigenvalues =
        symmetric_eigenvalues(&p1).map_err(DesignError::not_converged("lambda_min{P1} of (38)"))?;
    Ok(eigenvalues.min())
}

/// The paper's tuning procedure (section 4.3, steps 1-11) with the corrections of
/// the README: strict (40) and (46), the sharper lambda1, bounds over the region, and
/// kdJp bounded through the joint speed in the better of two valid forms
/// ([`PseudoInverseRateForm`], chosen by [`preference`]).
///
/// In the form at the speed bound, kdJp(qd_max(b)) is affine in the |z| bound b, so
/// s0 and s1 are too, and sigma = delta max(|z0|, eta(b)), delta = sqrt(lambda2 / lambda1),
/// must hold at b = sigma. Either |z0| >= eta(b) at b = delta |z0|, or sigma = delta eta
/// and (59) gives the quadratic
/// (lambda3 - eps s2 - eps s1' delta) eta^2 - eps (s1(0) + s0' delta) eta - eps s0(0) = 0
/// (primes: the slopes in b), whose positive root exists iff its leading coefficient
/// is > 0. The bounds are then evaluated at b slightly above that sigma, so that the
/// reported sigma (from (58)-(59)) is <= b.
pub fn design(bounds: &RegionBounds, z0: f64, gains: &Gains) -> Result<Design, DesignError> {
    design_diagonal(bounds, z0, gains, gains.kp)
}

/// The procedure for diagonal gains with one alpha (README, "Per-joint gains"): Kp =
/// diag(kp_i) + diag(gamma_i), Ki = alpha Kp. Every lower bound of the proof holds with
/// kp = min_i kp_i (`gains.kp`: (40), (46), lambda1, lambda3) and gamma = min_i gamma_i,
/// the upper bound lambda2 with `kp_max` = max_i kp_i.
pub fn design_diagonal(
    bounds: &RegionBounds,
    z0: f64,
    gains: &Gains,
    kp_max: f64,
) -> Result<Design, DesignError> {
    let Gains {
        kp,
        ki_fraction,
        task_gain: lk,
        theta,
    } = *gains;
    for (name, value) in [("kp", kp), ("lambda{K}", lk)] {
        if value.is_nan() || value <= 0.0 {
            return Err(DesignError::NotPositive { name, value });
        }
    }
    if z0.is_nan() || z0 < 0.0 {
        return Err(DesignError::NotPositive {
            name: "|z0|",
            value: z0,
        });
    }
    if !(ki_fraction > 0.0 && ki_fraction < 1.0) {
        return Err(DesignError::KiFraction {
            fraction: ki_fraction,
        });
    }
    if !(theta > 0.0 && theta < 1.0) {
        return Err(DesignError::Theta { theta });
    }
    let (lmin, lmax) = (bounds.mass_min.value, bounds.mass_max.value);
    let (km, kc, kg) = (lmax, bounds.coriolis.value, bounds.gravity.value);
    let (kj, kjp) = (bounds.jacobian.value, bounds.pseudo_inverse.value);
    let (xdv, xda) = (bounds.trajectory.velocity, bounds.trajectory.acceleration);

    // Steps 2-4.
    let spread = lmax * lmax - lmin * lmin;
    if spread.is_nan() || spread <= f64::EPSILON * lmax * lmax {
        return Err(DesignError::KiMaxUnbounded { mass: lmax });
    }
    let ki_max = ki_max(kp, lmin, lmax);
    let ki = ki_fraction * ki_max;
    let alpha = ki / kp;
    let task_gain_min = task_gain_min(kj, kp);
    if task_gain_min.is_nan() || lk <= task_gain_min {
        return Err(DesignError::TaskGainTooSmall {
            task_gain: lk,
            required: task_gain_min,
        });
    }

    // Step 6.
    let lambda1_paper = lambda1_paper(alpha, kp, lmin, lmax)?;
    let lower_block = Matrix2::new(
        alpha * kp + 0.5 * alpha * alpha * lmin,
        0.5 * alpha * lmin,
        0.5 * alpha * lmin,
        0.5 * lmin,
    );
    let lambda1 = symmetric_eigenvalues(&lower_block)
        .map_err(DesignError::not_converged("lambda1"))?
        .min()
        .min(0.5);
    let upper_block = Matrix3::new(
        0.5,
        0.0,
        0.0,
        0.0,
        alpha * kp_max.max(kp) + 0.5 * alpha * alpha * lmax,
        0.5 * alpha * lmax,
        0.0,
        0.5 * alpha * lmax,
        0.5 * lmax,
    );
    let lambda2 = symmetric_eigenvalues(&upper_block)
        .map_err(DesignError::not_converged("lambda2"))?
        .max();
    let decay = Matrix3::new(lk, 0.0, -0.5 * kj, 0.0, alpha * ki, 0.0, -0.5 * kj, 0.0, kp);
    let lambda3 = symmetric_eigenvalues(&decay)
        .map_err(DesignError::not_converged("lambda3"))?
        .min();

    // Step 5. kdJp = kdjp_fixed + kdjp_slope b for |z| <= b.
    let rate_coefficient = bounds.pseudo_inverse_rate_bound(1.0);
    let kdjp_fixed = rate_coefficient * bounds.joint_speed_bound(lk, 0.0);
    let kdjp_slope = rate_coefficient * bounds.joint_speed_bound(lk, 1.0) - kdjp_fixed;
    // Friction is one more disturbance torque: |tau_f| <= f1 |qd| + f0 with
    // |qd| <= kJp ||xd_dot|| + (kJp lK + 1) |z|.
    let (f0, f1) = (bounds.friction.coulomb, bounds.friction.viscous);
    let s0_at =
        |kdjp: f64| km * (kdjp * xdv + kjp * xda) + kc * kjp * kjp * xdv * xdv + kg + f0 + f1 * kjp * xdv;
    let s1_at = |kdjp: f64| {
        km * (lk * (kdjp + kjp * (kj + lk)) + alpha)
            + kc * kjp * (2.0 * kjp * lk + alpha + 1.0) * xdv
            + f1 * (kjp * lk + 1.0)
    };
    let s2_paper = kc * (kjp * lk * (kjp * lk + alpha + 1.0) + alpha);
    if s2_paper.is_nan() || s2_paper <= 0.0 {
        return Err(DesignError::NoCoriolis);
    }
    let delta = (lambda2 / lambda1).sqrt();
    let eta_of = |eps: f64, s: [f64; 3]| {
        let margin = lambda3 - eps * s[2];
        (eps * s[1] + (eps * eps * s[1] * s[1] + 4.0 * eps * s[0] * margin).sqrt()) / (2.0 * margin)
    };

    // Form 1: kdJp at the speed bound of |z| <= b = sigma (the least consistent b).
    let at_speed_bound = {
        let eps = theta * lambda3 / s2_paper;
        let margin = lambda3 - eps * s2_paper;
        let s_at = |b: f64| {
            let kdjp = kdjp_fixed + kdjp_slope * b;
            [s0_at(kdjp), s1_at(kdjp), s2_paper]
        };
        let initial = delta * z0;
        let bound = if eta_of(eps, s_at(initial)) <= z0 {
            Some(initial)
        } else {
            let (s0_slope, s1_slope) = (km * kdjp_slope * xdv, km * lk * kdjp_slope);
            let [s0_fixed, s1_fixed, _] = s_at(0.0);
            let leading = margin - eps * s1_slope * delta;
            (leading > 0.0).then(|| {
                let linear = eps * (s1_fixed + s0_slope * delta);
                let constant = eps * s0_fixed;
                let eta = (linear + (linear * linear + 4.0 * leading * constant).sqrt()) / (2.0 * leading);
                // Just above the fixed point, where (58) gives a sigma below the bound.
                delta * eta * (1.0 + 1e-9)
            })
        };
        bound.map(|b| (PseudoInverseRateForm::AtSpeedBound, s_at(b), b))
    };
    // Form 2: kdJp grows with |z| (valid for every z), which moves its growth into s2.
    let growing = {
        let s0 = s0_at(kdjp_fixed);
        let s1 = s1_at(kdjp_fixed) + km * kdjp_slope * xdv;
        let s2 = s2_paper + km * kdjp_slope * lk;
        (PseudoInverseRateForm::GrowingWithSpeed, [s0, s1, s2], 0.0)
    };

    // Steps 7-10 for each form; the better design (see `preference`) wins.
    let complete = |(form, s, bound): (PseudoInverseRateForm, [f64; 3], f64)| {
        let [s0, s1, s2] = s;
        let eps = theta * lambda3 / s2;
        let eta = eta_of(eps, s);
        let sigma = delta * z0.max(eta);
        let gamma = (sigma * sigma * s2 + sigma * s1 + s0) / eps;
        let speed_state_bound = if form == PseudoInverseRateForm::AtSpeedBound {
            bound
        } else {
            sigma
        };
        let qd_max = bounds.joint_speed_bound(lk, speed_state_bound);
        let eta_prime = ETA_PRIME_FACTOR * eta;
        let margin = lambda3 - eps * s2;
        let decrease = |r: f64| -margin * r * r + eps * s1 * r + eps * s0;
        let settling_time = if z0 <= eta_prime {
            0.0
        } else {
            (lambda1 * eta_prime * eta_prime - lambda2 * z0 * z0) / decrease(eta_prime)
        };
        let other_root = (eps * s1 - (eps * eps * s1 * s1 + 4.0 * eps * s0 * margin).sqrt()) / (2.0 * margin);
        let settling_time_sublevel = if z0 <= eta_prime {
            0.0
        } else {
            let spread = eta - other_root;
            2.0 * lambda2 / margin
                * (eta / spread * ((z0 - eta) / (eta_prime - eta)).ln()
                    - other_root / spread * ((z0 - other_root) / (eta_prime - other_root)).ln())
        };
        // Step 11.
        let kp_total = kp + gamma;
        Design {
            gains: *gains,
            z0,
            ki_max,
            ki,
            alpha,
            task_gain_min,
            rate_form: form,
            speed_state_bound,
            qd_max,
            kdjp: bounds.pseudo_inverse_rate_bound(qd_max),
            s0,
            s1,
            s2,
            lambda1_paper,
            lambda1,
            lambda2,
            lambda3,
            eps,
            eta,
            sigma,
            gamma,
            eta_prime,
            c: delta * eta_prime,
            settling_time,
            settling_time_sublevel,
            kp_total,
            ki_total: ki + alpha * gamma,
            step_gauss_seidel: 2.0 * lmin / kp_total,
            step_jacobi: lmin / kp_total,
        }
    };
    let growing = complete(growing);
    let radius = bounds.tube_radius;
    Ok(match at_speed_bound.map(complete) {
        Some(bounded) if preference(&bounded, radius, None) <= preference(&growing, radius, None) => bounded,
        _ => growing,
    })
}

/// Orders designs, smaller first: those whose sigma stays inside the tube of the
/// region (the bounds hold there) and whose c is at most `c_target` by gamma, then the
/// others by how far they are off: the larger of sigma / rho and c / c_target.
pub fn preference(design: &Design, tube_radius: f64, c_target: Option<f64>) -> (bool, f64) {
    let off_target = c_target.map_or(0.0, |target| design.c / target);
    if design.sigma <= tube_radius && off_target <= 1.0 {
        (false, design.gamma)
    } else {
        (true, (design.sigma / tube_radius).max(off_target))
    }
}
