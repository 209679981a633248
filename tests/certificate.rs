//! The certificate's pieces (docs/certificate.md) against closed forms, identities and
//! finite differences: the least invariant box and the Perron pair of Metzler matrices,
//! the M-matrix test against the eigenvalues, the settling time against the comparison
//! solution, the derivatives of J and J^+, the ideal motion's acceleration (E4) and
//! torque split, monotonicity in gamma (R7) and the leading order at large gamma (R8).

mod tuning_cases;

use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use robofmu::Workspace;
use robofmu::control::trajectory::Trajectory;
use robofmu::dynamics::coriolis_matrix;
use robofmu::kinematics::{TaskKinematics, jacobian_derivatives};
use robofmu::progress::Silent;
use robofmu::tuning::certificate::comparison::{
    comparison_solution, leading_minors, least_invariant_box, perron_pair, perron_settling_time,
    settling_time,
};
use robofmu::tuning::certificate::{
    Bound, CertificateBounds, CertificateError, CertificateFigureEvaluator, CertificateGains,
    CertificateProblem, ETA, GainPattern, IdealMotion, NullSpace, TORQUE_MARGIN, certificate_bounds, certify,
    gamma_for_target, threshold_gamma,
};
use robofmu::tuning::{RegionError, Sampling};
use tuning_cases::{Case, case};

/// The tube of every case here.
const TUBE: f64 = 0.02;

/// Enough for the identities tested here (the values themselves are not).
const LIGHT: Sampling = Sampling {
    times: 32,
    offsets_per_time: 8,
    climb_starts: 1,
    climb_halvings: 3,
};

/// The cases of docs/certificate.md section 9 (rigid joints).
fn cicese() -> Case {
    case(
        "cicese",
        "robots/cicese_2dof.urdf",
        "planar-xz",
        "shape=circle;x0=-0.56,-0.28;radius=0.05;period=4;axes=1,2",
        &[0.3, 1.6],
        TUBE,
    )
}

fn puma() -> Case {
    case(
        "puma560",
        "robots/puma560.urdf",
        "position",
        "shape=circle;x0=0.635,-0.15,0.112;radius=0.05;period=4;axes=1,3",
        &[0.0, 0.8, -2.8, 0.2, -0.7, 0.3],
        TUBE,
    )
}

fn ur5() -> Case {
    case(
        "ur5",
        "robots/ur5.urdf",
        "pose",
        "shape=circle;x0=0.5446,0.1092,0.2353,2.9783,-0.0502,-1.8667;radius=0.05;period=4;axes=1,2",
        &[0.0, -1.2, 1.6, -1.8, -std::f64::consts::FRAC_PI_2, 0.3],
        TUBE,
    )
}

impl Case {
    fn certificate_bounds(&self, task_gain: f64) -> CertificateBounds {
        self.pattern_bounds(task_gain, &[]).unwrap()
    }

    /// The bounds for drive gains in `pattern` (empty: equal gains).
    fn pattern_bounds(&self, task_gain: f64, pattern: &[f64]) -> Result<CertificateBounds, RegionError> {
        let problem = CertificateProblem {
            robot: &self.robot,
            space: self.space,
            trajectory: &self.trajectory,
            q0: self.q0.clone(),
            tube_radius: self.tube,
            task_gain,
            free_joint_radius: 0.02,
            drive_pattern: pattern.to_vec(),
        };
        certificate_bounds(&problem, &LIGHT, &mut Silent)
    }

    /// Region points (t, q) at random instants and tube offsets.
    fn region_points(&self, count: usize, seed: u64) -> Vec<(f64, Vec<f64>)> {
        let mut rng = StdRng::seed_from_u64(seed);
        let mut ws = Workspace::new(&self.robot);
        let mut region = self.region(&mut ws, 32);
        let centres = region.centre.clone();
        let m = self.space.dim();
        (0..count)
            .map(|i| {
                // Away from t0, where the trajectory starts moving.
                let centre = &centres[1 + i * 7 % (centres.len() - 1)];
                let offset: Vec<f64> = (0..m).map(|_| rng.random_range(-0.011..0.011)).collect();
                let point = region
                    .point(&self.robot, &mut ws, centre.t, &offset, centre)
                    .unwrap();
                (point.t, point.q)
            })
            .collect()
    }
}

fn random_vector(rng: &mut StdRng, n: usize, size: f64) -> DVector<f64> {
    DVector::from_fn(n, |_, _| rng.random_range(-size..size))
}

/// A random irreducible Metzler matrix: positive off-diagonal entries.
fn random_metzler(rng: &mut StdRng, diagonal: f64) -> Matrix3<f64> {
    Matrix3::from_fn(|i, j| {
        if i == j {
            -rng.random_range(0.0..diagonal)
        } else {
            rng.random_range(0.01..2.0)
        }
    })
}

fn hand_made_system() -> (Matrix3<f64>, Vector3<f64>) {
    #[rustfmt::skip]
    let a = Matrix3::new(
        -3.0, 1.0, 0.5,
        0.4, -2.0, 0.3,
        1.0, 2.0, -6.0,
    );
    (a, Vector3::new(0.1, 0.2, 0.3))
}

#[test]
fn least_invariant_box_is_the_least_feasible_point() {
    let (a, b) = hand_made_system();
    assert!(leading_minors(&a).iter().all(|&m| m > 0.0));
    let y_inf = -a.try_inverse().unwrap() * b;
    // From y0 = 0 the least box is the equilibrium; from a feasible y0 it is y0 itself.
    assert!((least_invariant_box(&a, &b, &Vector3::zeros()) - y_inf).norm() <= 1e-14 * y_inf.norm());
    let feasible = y_inf * 3.0;
    assert!((a * feasible + b).iter().all(|&r| r <= 0.0));
    assert_eq!(least_invariant_box(&a, &b, &feasible), feasible);

    let mut rng = StdRng::seed_from_u64(3);
    for _ in 0..200 {
        let y0 = Vector3::from_fn(|i, _| rng.random_range(0.0..3.0) * y_inf[i]);
        let boxed = least_invariant_box(&a, &b, &y0);
        // Feasible and complementary: B >= y0, A B + b <= 0, and where B_i > y0_i, (A B + b)_i = 0.
        let residual = a * boxed + b;
        for i in 0..3 {
            assert!(boxed[i] >= y0[i] - 1e-15, "{boxed} < {y0}");
            assert!(residual[i] <= 1e-14, "A B + b = {residual}");
            assert!(boxed[i] <= y0[i] * (1.0 + 1e-12) || residual[i].abs() <= 1e-14);
        }
        // The Gauss-Seidel iteration of (R2) from y0 increases to the same box.
        let mut iterate = y0;
        for _ in 0..2000 {
            for i in 0..3 {
                let rest: f64 = b[i]
                    + (0..3)
                        .filter(|&j| j != i)
                        .map(|j| a[(i, j)] * iterate[j])
                        .sum::<f64>();
                iterate[i] = y0[i].max(rest / -a[(i, i)]);
            }
        }
        assert!((iterate - boxed).norm() <= 1e-12 * boxed.norm());
        // Least: no feasible point above y0 is below it anywhere.
        for _ in 0..20 {
            let z = Vector3::from_fn(|i, _| y0[i] + rng.random_range(0.0..2.0) * boxed[i]);
            if (a * z + b).iter().all(|&r| r <= 0.0) {
                assert!(
                    (0..3).all(|i| z[i] >= boxed[i] - 1e-14),
                    "{z} is feasible below {boxed}"
                );
            }
        }
        // Invariant: the comparison solution from y0 stays in the box.
        for step in 0..=100 {
            let y = comparison_solution(&a, &y0, &y_inf, 0.05 * step as f64);
            assert!(
                (0..3).all(|i| y[i] <= boxed[i] * (1.0 + 1e-12)),
                "Y = {y} leaves {boxed}"
            );
        }
    }
}

#[test]
fn leading_minors_are_positive_exactly_when_a_metzler_matrix_is_hurwitz() {
    let mut rng = StdRng::seed_from_u64(5);
    let (mut hurwitz, mut other) = (0, 0);
    for _ in 0..2000 {
        let a = random_metzler(&mut rng, 4.0);
        let stable = a.complex_eigenvalues().iter().all(|l| l.re < 0.0);
        let minors = leading_minors(&a).iter().all(|&m| m > 0.0);
        assert_eq!(stable, minors, "A = {a}");
        if stable {
            hurwitz += 1;
        } else {
            other += 1;
        }
    }
    assert!(hurwitz > 100 && other > 100, "{hurwitz} Hurwitz, {other} not");
}

#[test]
fn perron_pair_is_the_rightmost_eigenpair_with_a_positive_vector() {
    let mut rng = StdRng::seed_from_u64(11);
    for _ in 0..500 {
        let a = random_metzler(&mut rng, 1e3);
        let (mu, pi) = perron_pair(&a).unwrap();
        let rightmost = a
            .complex_eigenvalues()
            .iter()
            .map(|l| l.re)
            .fold(f64::NEG_INFINITY, f64::max);
        assert!((-mu - rightmost).abs() <= 1e-9 * a.norm());
        assert!(
            pi.iter().all(|&p| p > 0.0) && (pi.max() - 1.0).abs() < 1e-15,
            "pi = {pi}"
        );
        assert!(
            (a * pi + pi * mu).norm() <= 1e-9 * a.norm(),
            "A pi + mu pi = {}",
            a * pi + pi * mu
        );
    }
}

#[test]
fn settling_time_bounds_the_comparison_solution_and_improves_on_perron() {
    let (a, b) = hand_made_system();
    let y_inf = -a.try_inverse().unwrap() * b;
    let (mu, pi) = perron_pair(&a).unwrap();
    for scale in [2.0, 10.0, 100.0] {
        let y0 = y_inf * scale + Vector3::new(0.0, 0.0, scale * 0.01);
        let c = (1.0 + ETA) * y_inf[0];
        let t = settling_time(&a, &y0, &y_inf, (mu, &pi), c);
        let theta = (0..3)
            .map(|i| (y0[i] - y_inf[i]).max(0.0) / pi[i])
            .fold(0.0, f64::max);
        let perron = perron_settling_time(theta, mu, &pi, c - y_inf[0]);
        assert!(t > 0.0 && t <= perron, "T = {t}, Perron's {perron}");
        for step in 0..=2000 {
            let y = comparison_solution(&a, &y0, &y_inf, t + step as f64 * 0.01 / mu);
            assert!(y[0] <= c * (1.0 + 1e-12), "X = {} > c = {c} at T + {step}", y[0]);
        }
    }
}

#[test]
fn jacobian_derivatives_match_central_differences_of_the_jacobian() {
    for case in [cicese(), puma(), ur5()] {
        let (robot, n) = (&case.robot, case.robot.dof());
        let mut ws = Workspace::new(robot);
        let mut task = TaskKinematics::new(case.space, robot);
        let mut jacobian = |q: &[f64], ws: &mut Workspace| {
            task.compute(robot, ws, q, &vec![0.0; n]).unwrap();
            task.jacobian.clone()
        };
        let mut hessian_task = TaskKinematics::new(case.space, robot);
        for (_, q) in case.region_points(5, 1) {
            let mut derivatives = vec![DMatrix::zeros(case.space.dim(), n); n];
            jacobian_derivatives(&mut hessian_task, robot, &mut ws, &q, &mut derivatives).unwrap();
            for k in 0..n {
                let h = 1e-6;
                let (mut ahead, mut behind) = (q.clone(), q.clone());
                ahead[k] += h;
                behind[k] -= h;
                let difference = (jacobian(&ahead, &mut ws) - jacobian(&behind, &mut ws)) / (2.0 * h);
                let error = (&derivatives[k] - &difference).norm();
                assert!(error <= 1e-7 * (1.0 + difference.norm()), "dJ/dq_{k}: {error:e}");
            }
        }
    }
}

#[test]
fn pseudo_inverse_derivatives_match_central_differences_of_the_pseudo_inverse() {
    for case in [cicese(), puma(), ur5()] {
        let robot = &case.robot;
        let mut ws = Workspace::new(robot);
        let (mut motion, mut shifted) = (
            IdealMotion::new(case.space, robot, 5.0),
            IdealMotion::new(case.space, robot, 5.0),
        );
        for (t, q) in case.region_points(5, 2) {
            motion.at(robot, &mut ws, &case.trajectory, t, &q).unwrap();
            for k in 0..robot.dof() {
                let h = 1e-6;
                let mut shifted_q = q.clone();
                shifted_q[k] += h;
                shifted
                    .at(robot, &mut ws, &case.trajectory, t, &shifted_q)
                    .unwrap();
                let ahead = shifted.pseudo_inverse.clone();
                shifted_q[k] -= 2.0 * h;
                shifted
                    .at(robot, &mut ws, &case.trajectory, t, &shifted_q)
                    .unwrap();
                let difference = (ahead - &shifted.pseudo_inverse) / (2.0 * h);
                let error = (&motion.pseudo_inverse_derivatives[k] - &difference).norm();
                assert!(
                    error <= 1e-6 * (1.0 + difference.norm()),
                    "dJ^+/dq_{k}: {error:e}"
                );
            }
        }
    }
}

/// vd(t, q) = J^+(q) (xd'(t) + K x~(t, q)).
fn desired_velocity(
    motion: &mut IdealMotion,
    case: &Case,
    ws: &mut Workspace,
    t: f64,
    q: &[f64],
) -> DVector<f64> {
    motion.at(&case.robot, ws, &case.trajectory, t, q).unwrap();
    let x = motion.task_error.clone();
    motion.velocity_and_acceleration(&x).0
}

#[test]
fn ideal_motion_acceleration_is_the_rate_of_the_desired_velocity() {
    let mut rng = StdRng::seed_from_u64(4);
    for case in [cicese(), puma(), ur5()] {
        let (robot, n) = (&case.robot, case.robot.dof());
        let k = 5.0;
        let mut ws = Workspace::new(robot);
        let (mut motion, mut shifted) = (
            IdealMotion::new(case.space, robot, k),
            IdealMotion::new(case.space, robot, k),
        );
        for (t, q) in case.region_points(5, 3) {
            let vd = desired_velocity(&mut motion, &case, &mut ws, t, &q);
            let x = motion.task_error.clone();
            let (_, a0) = motion.velocity_and_acceleration(&x);
            let y = &motion.xd_dot + &x * k;
            // (E4): along qd = vd - v~, vd' = a0 - dJ^+[v~] y + J^+ K J v~.
            let v_error = random_vector(&mut rng, n, 0.05);
            let qd = &vd - &v_error;
            let s = 1e-5;
            let along = |sign: f64, shifted: &mut IdealMotion, ws: &mut Workspace| {
                let point: Vec<f64> = q.iter().zip(qd.iter()).map(|(q, v)| q + sign * s * v).collect();
                desired_velocity(shifted, &case, ws, t + sign * s, &point)
            };
            let rate = (along(1.0, &mut shifted, &mut ws) - along(-1.0, &mut shifted, &mut ws)) / (2.0 * s);
            let formula = &a0 - motion.pseudo_inverse_rate(&v_error) * &y
                + &motion.pseudo_inverse * (&motion.jacobian * &v_error) * k;
            assert!(
                (&rate - &formula).norm() <= 1e-6 * (1.0 + rate.norm()),
                "E4: {rate} vs {formula}"
            );
            if n == case.space.dim() {
                // n = m: a0 = J^+ (xd'' - K^2 x~ - Jdot vd), the ideal motion's joint acceleration.
                let mut task = TaskKinematics::new(case.space, robot);
                task.compute(robot, &mut ws, &q, vd.as_slice()).unwrap();
                let acceleration = &motion.pseudo_inverse * (&motion.xd_ddot - &x * (k * k) - &task.drift);
                assert!((&a0 - &acceleration).norm() <= 1e-9 * (1.0 + a0.norm()));
            }
        }
    }
}

#[test]
fn torque_is_quadratic_in_the_task_error_and_its_figures_bound_it() {
    let mut rng = StdRng::seed_from_u64(6);
    for case in [cicese(), puma(), ur5()] {
        let (robot, n, m) = (&case.robot, case.robot.dof(), case.space.dim());
        let mut ws = Workspace::new(robot);
        let mut motion = IdealMotion::new(case.space, robot, 5.0);
        let mut evaluator = CertificateFigureEvaluator::new(case.space, robot, 5.0, &[], &[]);
        for (t, q) in case.region_points(4, 4) {
            let figures = evaluator
                .evaluate(robot, &mut ws, &case.trajectory, t, &q)
                .unwrap();
            motion.at(robot, &mut ws, &case.trajectory, t, &q).unwrap();
            let p0 = motion.torque(robot, &mut ws, &DVector::zeros(m));
            for _ in 0..20 {
                let x = random_vector(&mut rng, m, 0.02);
                let p = |x: &DVector<f64>, ws: &mut Workspace| motion.torque(robot, ws, x);
                // A quadratic's third difference vanishes: p(2x) - 3 p(x) + 3 p0 - p(-x) = 0.
                let third = p(&(&x * 2.0), &mut ws) - p(&x, &mut ws) * 3.0 + &p0 * 3.0 - p(&(-&x), &mut ws);
                assert!(third.norm() <= 1e-10 * (1.0 + p0.norm()), "{third}");
                // (B1), (B1') at the configuration's own figures (exact, up to rounding).
                let (size, px) = (x.norm(), p(&x, &mut ws));
                let bound = figures[Bound::NominalTorque]
                    + figures[Bound::TorqueGain] * size
                    + figures[Bound::TorqueQuadratic] * size * size;
                assert!(px.norm() <= bound * (1.0 + 1e-9));
                let task_bound = figures[Bound::NominalTaskTorque]
                    + figures[Bound::TaskTorqueGain] * size
                    + figures[Bound::TaskTorqueQuadratic] * size * size;
                assert!((&motion.jacobian * &px).norm() <= task_bound * (1.0 + 1e-9));
            }
            // c_q(u, w) = C(q, u) w is symmetric, as Gamma's unfolding norm assumes.
            let (u, w) = (random_vector(&mut rng, n, 1.0), random_vector(&mut rng, n, 1.0));
            let cuw = coriolis_matrix(robot, &mut ws, &q, u.as_slice()) * &w;
            let cwu = coriolis_matrix(robot, &mut ws, &q, w.as_slice()) * &u;
            assert!((&cuw - &cwu).norm() <= 1e-12 * (1.0 + cuw.norm()));
        }
    }
}

fn pattern(kp: f64, n: usize) -> GainPattern {
    GainPattern {
        kp: vec![kp; n],
        alpha: 2.0,
        task_gain: 5.0,
        proportional: false,
    }
}

#[test]
fn a_drive_pattern_of_ones_changes_no_bound_and_a_bad_one_is_refused() {
    let case = cicese();
    let plain = case.certificate_bounds(5.0);
    let ones = case.pattern_bounds(5.0, &[3.0, 3.0]).unwrap();
    assert_eq!(ones.drive_pattern, vec![1.0, 1.0]);
    for bound in Bound::ALL {
        assert_eq!(plain.value(bound), ones.value(bound), "{}", bound.symbol());
    }
    let pairs = [
        (Bound::PatternNominalTorque, Bound::NominalTorque),
        (Bound::PatternTorqueGain, Bound::TorqueGain),
        (Bound::PatternTorqueQuadratic, Bound::TorqueQuadratic),
    ];
    for (weighted, plain_bound) in pairs {
        assert_eq!(plain.value(weighted), plain.value(plain_bound));
    }
    for bad in [vec![1.0], vec![1.0, 0.0], vec![1.0, f64::NAN]] {
        let error = case.pattern_bounds(5.0, &bad).unwrap_err();
        assert!(matches!(error, RegionError::DrivePattern { .. }), "{error}");
    }
}

#[test]
fn pattern_bounds_are_the_weighted_torques_and_gravity_rates() {
    let case = cicese();
    let pattern = [4.0, 1.0];
    let mut plain = CertificateFigureEvaluator::new(case.space, &case.robot, 5.0, &[], &[]);
    let mut weighted = CertificateFigureEvaluator::new(case.space, &case.robot, 5.0, &[], &pattern);
    let mut ws = Workspace::new(&case.robot);
    for (t, q) in case.region_points(5, 11) {
        let a = plain
            .evaluate(&case.robot, &mut ws, &case.trajectory, t, &q)
            .unwrap();
        let b = weighted
            .evaluate(&case.robot, &mut ws, &case.trajectory, t, &q)
            .unwrap();
        let mut motion = IdealMotion::new(case.space, &case.robot, 5.0);
        motion.at(&case.robot, &mut ws, &case.trajectory, t, &q).unwrap();
        let p0 = motion.torque(&case.robot, &mut ws, &DVector::zeros(2));
        let scaled = DVector::from_fn(2, |i, _| p0[i] / pattern[i]);
        let close = |x: f64, y: f64| (x - y).abs() <= 1e-12 * y.abs().max(1e-300);
        assert!(close(b[Bound::PatternNominalTorque], scaled.norm()));
        assert!(close(
            b[Bound::NominalTaskTorque],
            (&motion.jacobian * &scaled).norm()
        ));
        // The unweighted figures stay; the weighted ones are at most the plain ones (w_i >= 1).
        for bound in [
            Bound::NominalTorque,
            Bound::TorqueGain,
            Bound::TorqueQuadratic,
            Bound::MassMax,
        ] {
            assert_eq!(a[bound], b[bound], "{}", bound.symbol());
        }
        for bound in [
            Bound::GravityRate,
            Bound::NominalGravityRate,
            Bound::GravityRateGain,
            Bound::PatternTorqueGain,
        ] {
            assert!(b[bound] <= a[bound] * (1.0 + 1e-12), "{}", bound.symbol());
        }
    }
}

#[test]
fn gains_in_the_pattern_or_above_it_are_certified_and_gains_below_it_refused() {
    let case = cicese();
    let bounds = case.pattern_bounds(5.0, &[35.2, 8.8]).unwrap();
    assert_eq!(bounds.drive_pattern, vec![4.0, 1.0]);
    let gains = |d: [f64; 2]| CertificateGains {
        kp: vec![0.0, 0.0],
        gamma: d.to_vec(),
        alpha: 2.0,
        task_gain: 5.0,
    };
    let following = certify(&bounds, &gains([40000.0, 10000.0]), 0.01).unwrap();
    assert!(following.drive.follows_pattern);
    let above = certify(&bounds, &gains([80000.0, 10000.0]), 0.01).unwrap();
    assert!(!above.drive.follows_pattern);
    let error = certify(&bounds, &gains([20000.0, 10000.0]), 0.01).unwrap_err();
    assert!(
        matches!(error, CertificateError::BelowPattern { joint: 0, .. }),
        "{error}"
    );
    assert!(error.to_string().contains("at joint 1"), "{error}");
    // Equal gains' bounds certify the same gains less sharply: the weighted ones see
    // that the stiffer shoulder carries most of the torque.
    let equal = certify(&case.certificate_bounds(5.0), &gains([40000.0, 10000.0]), 0.01).unwrap();
    assert!(
        following.c_x < equal.c_x / 2.0,
        "{} vs {}",
        following.c_x,
        equal.c_x
    );
    // The proportional search keeps the pattern: gamma raises both gains 4:1.
    let proportional = GainPattern {
        kp: vec![35.2, 8.8],
        proportional: true,
        ..pattern(8.8, 2)
    };
    let found = gamma_for_target(&bounds, &proportional, 0.01, 1e-4).unwrap();
    assert!(found.certificate.drive.follows_pattern && found.certificate.c_x <= 1e-4);
    let lower = certify(&bounds, &proportional.with_gamma(found.gamma * 0.99), 0.01).unwrap();
    assert!(lower.c_x > 1e-4, "the target's gamma is the least");
}

#[test]
fn certificate_holds_from_the_threshold_up_and_its_bounds_fall_with_gamma() {
    let case = cicese();
    let bounds = case.certificate_bounds(5.0);
    let pattern = pattern(8.8, 2);
    let z0 = 0.01;
    let threshold = threshold_gamma(&bounds, &pattern, z0).unwrap();
    let below = certify(&bounds, &pattern.with_gamma(threshold.gamma * 0.999), z0).unwrap_err();
    assert!(below.raising_gamma_may_help(), "{below}");
    let mut previous = threshold.certificate;
    for factor in [1.5, 3.0, 10.0, 100.0, 1e4] {
        let c = certify(&bounds, &pattern.with_gamma(threshold.gamma * factor), z0).unwrap();
        assert!(c.c_x < previous.c_x && c.sigma_x <= previous.sigma_x);
        assert!(c.sigma_v < previous.sigma_v && c.sigma_xit < previous.sigma_xit && c.c_zt < previous.c_zt);
        assert!(c.sigma_x >= z0 && c.sigma_x < c.system.box_x && c.sigma_v < c.system.box_v);
        previous = c;
    }
    for target in [1e-3, 1e-4] {
        let found = gamma_for_target(&bounds, &pattern, z0, target).unwrap();
        assert!(found.certificate.c_x <= target);
        let just_below = certify(&bounds, &pattern.with_gamma(found.gamma * (1.0 - 1e-5)), z0).unwrap();
        assert!(just_below.c_x > target);
    }
}

#[test]
fn ultimate_bound_tends_to_the_leading_order_of_r8() {
    for case in [cicese(), ur5()] {
        let bounds = case.certificate_bounds(5.0);
        let n = case.robot.dof();
        let v = |b| bounds.value(b);
        let kp = 10.0;
        let lead = |gamma: f64| {
            (1.0 + ETA)
                * (v(Bound::NominalTaskTorque)
                    + v(Bound::Jacobian) * (v(Bound::NominalTorque) + v(Bound::NominalGravityRate) / 2.0))
                / (5.0 * (kp + gamma))
        };
        let error = |gamma: f64| {
            let c = certify(&bounds, &pattern(kp, n).with_gamma(gamma), 0.01).unwrap();
            (c.c_x / lead(gamma) - 1.0).abs()
        };
        let (at_1e5, at_1e7) = (error(1e5), error(1e7));
        // The rest is O(1/d): a hundred times smaller at a hundred times the gain.
        assert!(
            at_1e7 < 1e-4 && at_1e7 < 0.02 * at_1e5,
            "{at_1e5:e} -> {at_1e7:e}"
        );
    }
}

#[test]
fn puma_position_task_is_certified_with_its_wrist_boxed_and_other_redundant_tasks_are_refused() {
    let case = puma();
    let bounds = case.certificate_bounds(5.0);
    let NullSpace::FreeJoints(free) = &bounds.null_space else {
        panic!("{:?}", bounds.null_space);
    };
    assert_eq!(free.joints, vec![3, 4, 5]);
    assert!(bounds.value(Bound::FreeColumns) <= 1e-9 * bounds.value(Bound::Jacobian));
    assert!(bounds.value(Bound::FreeGravity) > 0.0);
    let c = certify(&bounds, &pattern(10.0, 6).with_gamma(1000.0), 0.01).unwrap();
    let drift = c.free_joint_drift.unwrap();
    assert!(drift > c.sigma_xit && drift < 0.02);

    // The x-z position alone: n - m = 4, but only the wrist's three columns vanish.
    let spec = "shape=circle;x0=0.635,0.112;radius=0.05;period=4;axes=1,2";
    let planar = Case {
        space: "planar-xz".parse().unwrap(),
        trajectory: Trajectory::parse(spec, 2).unwrap(),
        spec,
        ..puma()
    };
    let bounds = planar.certificate_bounds(5.0);
    assert!(matches!(
        bounds.null_space,
        NullSpace::Unsupported { needed: 4, .. }
    ));
    let error = certify(&bounds, &pattern(10.0, 6).with_gamma(1000.0), 0.01).unwrap_err();
    assert!(matches!(error, CertificateError::Redundancy { .. }));
    assert!(error.to_string().contains("[4, 5, 6]"), "{error}");
}

/// The PUMA 560 with its drive file: armature, viscous and Coulomb friction, and the URDF's
/// torque limits.
fn puma_with_drives() -> Case {
    let mut case = puma();
    let drives = std::fs::read_to_string(format!(
        "{}/robots/puma560.drives.toml",
        env!("CARGO_MANIFEST_DIR")
    ));
    case.robot.apply_drive_file(&drives.unwrap()).unwrap();
    case
}

#[test]
fn friction_bounds_are_the_exact_extremes_at_each_configuration() {
    let case = puma_with_drives();
    let n = case.robot.dof();
    let drives: Vec<_> = case.robot.joints.iter().map(|j| j.drive).collect();
    assert!(drives.iter().all(|d| d.viscous > 0.0 && d.coulomb > 0.0));
    let mut evaluator = CertificateFigureEvaluator::new(case.space, &case.robot, 5.0, &[3, 4, 5], &[]);
    let mut ws = Workspace::new(&case.robot);
    for (t, q) in case.region_points(5, 3) {
        let figures = evaluator
            .evaluate(&case.robot, &mut ws, &case.trajectory, t, &q)
            .unwrap();
        let mass =
            DMatrix::from_row_slice(n, n, robofmu::dynamics::crba(&case.robot, &mut ws, &q).as_slice());
        let inverse = mass.try_inverse().unwrap();
        let viscous = &inverse * DMatrix::from_diagonal(&DVector::from_fn(n, |i, _| drives[i].viscous));
        let largest = viscous.singular_values().max();
        let k_mb = figures[Bound::ViscousAcceleration];
        assert!(
            (k_mb - largest).abs() <= 1e-12 * largest,
            "kMB {k_mb} vs {largest}"
        );
        // Every vertex of the cube |s_i| <= 1, where the convex |M^-1 diag(coulomb) s| peaks.
        let coulomb = &inverse * DMatrix::from_diagonal(&DVector::from_fn(n, |i, _| drives[i].coulomb));
        let vertices = (0..1u32 << n).map(|signs| {
            let s = DVector::from_fn(n, |i, _| if signs >> i & 1 == 1 { -1.0 } else { 1.0 });
            (&coulomb * s).norm()
        });
        let largest = vertices.fold(0.0, f64::max);
        let fc = figures[Bound::CoulombAcceleration];
        assert!((fc - largest).abs() <= 1e-12 * largest, "FC {fc} vs {largest}");
        // TQ_i: the ideal motion's torque with gravity at the point's own task error.
        let mut motion = IdealMotion::new(case.space, &case.robot, 5.0);
        motion.at(&case.robot, &mut ws, &case.trajectory, t, &q).unwrap();
        let torque = motion.torque_at_task_error(&case.robot, &mut ws) + &motion.gravity;
        for (i, tau) in torque.iter().enumerate() {
            assert_eq!(figures.joint_torque[i], tau.abs());
        }
    }
}

#[test]
fn frictionless_joints_leave_the_friction_bounds_zero() {
    let bounds = cicese().certificate_bounds(5.0);
    assert_eq!(bounds.value(Bound::ViscousAcceleration), 0.0);
    assert_eq!(bounds.value(Bound::CoulombAcceleration), 0.0);
    assert!(bounds.friction.is_zero());
}

#[test]
fn torque_limits_are_checked_against_the_certified_torques() {
    let case = puma_with_drives();
    let bounds = case.certificate_bounds(5.0);
    assert!(bounds.value(Bound::CoulombAcceleration) > 0.0 && bounds.value(Bound::ViscousAcceleration) > 0.0);
    // The URDF's placeholder limits (25 N m at the wrist) are below what the drive's torque
    // error may reach with the Coulomb friction as a disturbance.
    let gains = pattern(10.0, 6).with_gamma(3000.0);
    let Err(CertificateError::TorqueLimit(torque)) = certify(&bounds, &gains, 0.01) else {
        panic!("the PUMA 560's wrist limit is within the certified torque");
    };
    assert!(
        torque.bound >= torque.limit && torque.ideal < torque.limit,
        "{torque:?}"
    );
    let message = CertificateError::TorqueLimit(torque.clone()).to_string();
    assert!(
        message.contains(&torque.joint) && message.contains("(R9)"),
        "{message}"
    );
    // Without limits the same gains are certified, and the bounds are (R9)'s.
    let mut unlimited = bounds.clone();
    unlimited
        .joints
        .iter_mut()
        .for_each(|j| j.drive.torque_limit = f64::INFINITY);
    let certificate = certify(&unlimited, &gains, 0.01).unwrap();
    let d_min = certificate.drive.d_min;
    for (torque, ideal) in certificate.joint_torque.iter().zip(&bounds.joint_torque) {
        let expected = (1.0 + TORQUE_MARGIN) * ideal.value
            + (gains.kp[0] + gains.gamma[0]).sqrt() * d_min.sqrt() * certificate.invariant_box[2];
        assert!((torque.bound - expected).abs() <= 1e-12 * expected);
    }
    let limited = certificate
        .joint_torque
        .iter()
        .find(|t| t.joint == torque.joint)
        .unwrap();
    assert_eq!(limited.bound, torque.bound);
}

#[test]
fn gains_that_do_not_fit_the_bounds_are_refused_with_what_is_wrong() {
    let bounds = cicese().certificate_bounds(5.0);
    let gains = pattern(8.8, 2).with_gamma(500.0);
    let short = CertificateGains {
        kp: vec![8.8],
        ..gains.clone()
    };
    assert!(matches!(
        certify(&bounds, &short, 0.01),
        Err(CertificateError::GainLength {
            what: "kp",
            len: 1,
            required: 2
        })
    ));
    // A task gain other than the bounds' K, and a negative kp_i + gamma_i.
    let other_k = CertificateGains {
        task_gain: 2.0,
        ..gains.clone()
    };
    let negative = CertificateGains {
        gamma: vec![500.0, -9.0],
        ..gains.clone()
    };
    for (wrong, named) in [(other_k, "K = 5"), (negative, "kp_2 + gamma_2")] {
        let error = certify(&bounds, &wrong, 0.01).unwrap_err().to_string();
        assert!(error.contains(named), "{error}");
    }
    assert!(matches!(
        certify(&bounds, &gains, 0.02),
        Err(CertificateError::StartOutsideTube { .. })
    ));
}
