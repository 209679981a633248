//! The tuning procedure: its Lyapunov bounds, conditions and equations checked
//! independently, the Appendix-A disturbance bound along the real RMRC law, failing
//! designs, and consistent designs for the CICESE arm and the PUMA 560.

mod tuning_cases;

use nalgebra::{DMatrix, DVector, Matrix2, Matrix3};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use robofmu::dynamics::{coriolis_matrix, crba, gravity};
use robofmu::kinematics::TaskKinematics;
use robofmu::progress::Silent;
use robofmu::tuning::{
    Design, DesignError, GainChoice, GainRequest, Gains, PseudoInverseRateForm, RegionBounds, Sampling,
    TuneError, TuneProblem, Tuned, design, lambda1_paper, search_gains, tune,
};
use robofmu::{Robot, Workspace};
use tuning_cases::{Case, cicese, in_ball, puma, random_region_points, unit};

/// The search for the least gamma, without a target for c.
const FREE_SEARCH: GainChoice = GainChoice::Search { c_target: None };

fn problem(case: &Case, z0: f64, gains: GainChoice) -> TuneProblem<'_> {
    TuneProblem {
        robot: &case.robot,
        space: case.space,
        trajectory: &case.trajectory,
        q0: case.q0.clone(),
        z0,
        tube_radius: case.tube,
        sampling: Sampling::default(),
        gains,
        first_bounds: None,
    }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * a.abs().max(b.abs())
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// Gains that give a consistent design on the CICESE circle with |z0| = 0.001.
fn cicese_gains(b: &RegionBounds) -> Gains {
    let kp = 4.0;
    Gains {
        kp,
        ki_fraction: 0.5,
        task_gain: b.jacobian.value.powi(2) / (2.0 * kp),
        theta: 1e-5,
    }
}

#[test]
fn lambda1_and_lambda2_bound_the_lyapunov_function_in_the_region() {
    let case = cicese();
    let b = case.bounds();
    let mut rng = StdRng::seed_from_u64(1);
    let mut ws = Workspace::new(&case.robot);
    let n = case.robot.dof();
    for gains in [
        cicese_gains(&b),
        Gains {
            kp: 0.3,
            ki_fraction: 0.9,
            task_gain: 2.0,
            theta: 0.5,
        },
        Gains {
            kp: 40.0,
            ki_fraction: 0.1,
            task_gain: 0.1,
            theta: 0.5,
        },
    ] {
        let d = design(&b, 0.001, &gains).unwrap();
        assert!(d.lambda1 >= d.lambda1_paper, "the sharper bound is not smaller");
        assert!(d.lambda1 > 0.0 && d.lambda1_paper > 0.0);
        let (alpha, kp) = (d.alpha, gains.kp);
        for point in random_region_points(&case, case.tube, 30, 2) {
            let m = crba(&case.robot, &mut ws, &point.q).clone();
            for _ in 0..30 {
                // Components of very different sizes probe every direction of P1, P2.
                let scale = |rng: &mut StdRng| 10f64.powf(rng.random_range(-3.0..1.0));
                let x = DVector::from_vec(unit(&mut rng, 2)) * scale(&mut rng);
                let xi = DVector::from_vec(unit(&mut rng, n)) * scale(&mut rng);
                let v = DVector::from_vec(unit(&mut rng, n)) * scale(&mut rng);
                let phi = &xi * alpha + &v;
                let lyapunov =
                    0.5 * x.norm_squared() + alpha * kp * xi.norm_squared() + 0.5 * phi.dot(&(&m * &phi));
                // The paper's (36), term by term.
                let paper = 0.5 * x.norm_squared()
                    + alpha * xi.dot(&(&xi * kp + &m * &xi * (0.5 * alpha)))
                    + alpha * xi.dot(&(&m * &v))
                    + 0.5 * v.dot(&(&m * &v));
                assert!((lyapunov - paper).abs() <= 1e-12 * paper.abs().max(1e-300));
                let z2 = x.norm_squared() + xi.norm_squared() + v.norm_squared();
                assert!(lyapunov >= d.lambda1 * z2 * (1.0 - 1e-12), "V < lambda1 |z|^2");
                assert!(lyapunov <= d.lambda2 * z2 * (1.0 + 1e-12), "V > lambda2 |z|^2");
            }
        }
    }
}

/// lambda_min{P1} of (38) in closed form: 1/2 and the eigenvalues of the lower 2x2 block
/// [[alpha kp + alpha^2 lmin / 2, -alpha lmax / 2], [-alpha lmax / 2, lmin / 2]].
/// Returns it with the size of P1's largest entry, which bounds the eigenvalues' rounding.
fn lambda1_paper_closed_form(alpha: f64, kp: f64, lmin: f64, lmax: f64) -> (f64, f64) {
    let (a, b, c) = (
        alpha * kp + 0.5 * alpha * alpha * lmin,
        -0.5 * alpha * lmax,
        0.5 * lmin,
    );
    // The smaller eigenvalue as det / the larger one, which does not cancel.
    let upper = 0.5 * (a + c) + (0.25 * (a - c) * (a - c) + b * b).sqrt();
    let lower = (a * c - b * b) / upper;
    (lower.min(0.5), a.max(c).max(b.abs()).max(0.5))
}

#[test]
fn lambda1_paper_is_p1s_least_eigenvalue_and_positive_exactly_when_39_holds() {
    for (kp, lmin, lmax) in [
        (5.0, 0.09, 2.3),
        (0.3, 1.0, 1.5),
        (80.0, 0.02, 40.0),
        (1.0, 3.0, 3.3),
    ] {
        // (39): alpha < 2 kp lmin / (lmax^2 - lmin^2), the condition for P1 > 0.
        let alpha_39 = 2.0 * kp * lmin / (lmax * lmax - lmin * lmin);
        for factor in [0.01, 0.5, 0.99, 1.01, 2.0, 100.0] {
            let alpha = factor * alpha_39;
            let lambda1 = lambda1_paper(alpha, kp, lmin, lmax).unwrap();
            let (expected, scale) = lambda1_paper_closed_form(alpha, kp, lmin, lmax);
            assert!(
                (lambda1 - expected).abs() <= 1e-13 * scale,
                "kp {kp}, lmin {lmin}, lmax {lmax}, alpha {alpha}: {lambda1}, closed form {expected}"
            );
            assert_eq!(
                lambda1 > 0.0,
                factor < 1.0,
                "(39) at alpha = {factor} times its bound"
            );
        }
    }
}

#[test]
fn q_is_positive_definite_exactly_when_46_holds() {
    let mut rng = StdRng::seed_from_u64(4);
    for _ in 0..2000 {
        let kp = 10f64.powf(rng.random_range(-2.0..3.0));
        let kj = 10f64.powf(rng.random_range(-1.0..1.0));
        let alpha_ki = 10f64.powf(rng.random_range(-4.0..2.0));
        let threshold = kj * kj / (4.0 * kp);
        let lk = threshold * [0.5, 1.0 - 1e-6, 1.0 + 1e-6, 3.0][rng.random_range(0..4)];
        let q = Matrix3::new(lk, 0.0, -0.5 * kj, 0.0, alpha_ki, 0.0, -0.5 * kj, 0.0, kp);
        let positive = q.symmetric_eigenvalues().min() > 0.0;
        assert_eq!(positive, lk * kp > kj * kj / 4.0, "kp {kp} kJ {kj} lK {lk}");
    }
    // And the procedure refuses (46) with its name.
    let b = cicese().bounds();
    let kp = 2.0;
    let required = b.jacobian.value.powi(2) / (4.0 * kp);
    for (lk, fails) in [(0.9 * required, true), (required, true), (1.01 * required, false)] {
        let gains = Gains {
            kp,
            ki_fraction: 0.5,
            task_gain: lk,
            theta: 0.5,
        };
        match design(&b, 0.001, &gains) {
            Err(e @ DesignError::TaskGainTooSmall { .. }) => {
                assert!(fails);
                assert!(e.to_string().contains("(46)"), "{e}");
            }
            Ok(d) => {
                assert!(!fails);
                assert!(d.lambda3 > 0.0);
            }
            Err(e) => panic!("{e}"),
        }
    }
}

/// Every output of the procedure from the bounds and gains alone.
fn check_equations(b: &RegionBounds, d: &Design) {
    let g = &d.gains;
    let (lmin, lmax) = (b.mass_min.value, b.mass_max.value);
    let (km, kc, kg, kj, kjp) = (
        lmax,
        b.coriolis.value,
        b.gravity.value,
        b.jacobian.value,
        b.pseudo_inverse.value,
    );
    let (xdv, xda) = (b.trajectory.velocity, b.trajectory.acceleration);
    let ki_max = 2.0 * g.kp * g.kp * lmin / (lmax * lmax - lmin * lmin);
    assert!(close(d.ki_max, ki_max) && close(d.ki, g.ki_fraction * ki_max) && d.ki < ki_max);
    let alpha = d.ki / g.kp;
    assert!(close(d.alpha, alpha));
    assert!(close(d.task_gain_min, kj * kj / (4.0 * g.kp)) && g.task_gain > d.task_gain_min);
    let lk = g.task_gain;
    // z' P1 z <= V <= z' P2 z (38): the two differ in the eigenvalue of M on the diagonal
    // and in the coupling off it.
    let p = |l: f64, coupling: f64| {
        Matrix3::new(
            0.5,
            0.0,
            0.0,
            0.0,
            alpha * g.kp + alpha * alpha * l / 2.0,
            coupling,
            0.0,
            coupling,
            l / 2.0,
        )
    };
    let p1 = p(lmin, -alpha * lmax / 2.0);
    let block = Matrix2::new(
        alpha * g.kp + alpha * alpha * lmin / 2.0,
        alpha * lmin / 2.0,
        alpha * lmin / 2.0,
        lmin / 2.0,
    );
    let p2 = p(lmax, alpha * lmax / 2.0);
    let q = Matrix3::new(lk, 0.0, -kj / 2.0, 0.0, alpha * d.ki, 0.0, -kj / 2.0, 0.0, g.kp);
    assert!(close(d.lambda1_paper, p1.symmetric_eigenvalues().min()) || d.lambda1_paper.abs() < 1e-12);
    assert!(close(d.lambda1, block.symmetric_eigenvalues().min().min(0.5)));
    assert!(close(d.lambda2, p2.symmetric_eigenvalues().max()));
    assert!(close(d.lambda3, q.symmetric_eigenvalues().min()));

    // Appendix A with kdJp(qd_max), plus the growth terms in the other form.
    let qd_max = kjp * xdv + (kjp * lk + 1.0) * d.speed_state_bound;
    assert!(close(d.qd_max, qd_max));
    let per_speed = b.pseudo_inverse_rate_factor() * b.pseudo_inverse_rate.value;
    assert!(close(d.kdjp, per_speed * qd_max));
    let kdjp = match d.rate_form {
        PseudoInverseRateForm::AtSpeedBound => d.kdjp,
        PseudoInverseRateForm::GrowingWithSpeed => per_speed * kjp * xdv,
    };
    let growth = per_speed * (kjp * lk + 1.0);
    let (extra1, extra2) = match d.rate_form {
        PseudoInverseRateForm::AtSpeedBound => (0.0, 0.0),
        PseudoInverseRateForm::GrowingWithSpeed => (km * growth * xdv, km * growth * lk),
    };
    let s0 = km * (kdjp * xdv + kjp * xda) + kc * kjp * kjp * xdv * xdv + kg;
    let s1 = km * (lk * (kdjp + kjp * (kj + lk)) + alpha)
        + kc * kjp * (2.0 * kjp * lk + alpha + 1.0) * xdv
        + extra1;
    let s2 = kc * (kjp * lk * (kjp * lk + alpha + 1.0) + alpha) + extra2;
    assert!(
        close(d.s0, s0) && close(d.s1, s1) && close(d.s2, s2),
        "s0, s1, s2"
    );

    // (57)-(59), (56), the guarantee and the gains.
    assert!(close(d.eps, g.theta * d.lambda3 / s2) && d.eps > 0.0 && d.eps * s2 < d.lambda3);
    let margin = d.lambda3 - d.eps * s2;
    let eta = (d.eps * s1 + (d.eps * d.eps * s1 * s1 + 4.0 * d.eps * s0 * margin).sqrt()) / (2.0 * margin);
    assert!(close(d.eta, eta), "(59)");
    let delta = (d.lambda2 / d.lambda1).sqrt();
    assert!(close(d.sigma, delta * d.z0.max(eta)), "(58)");
    assert!(
        d.sigma <= d.speed_state_bound * (1.0 + 1e-12),
        "the bounds hold up to |z| = sigma"
    );
    assert!(
        close(d.gamma, (d.sigma * d.sigma * s2 + d.sigma * s1 + s0) / d.eps),
        "(56)"
    );
    assert!(close(d.eta_prime, 1.01 * eta) && close(d.c, delta * d.eta_prime));
    let decrease = -margin * d.eta_prime.powi(2) + d.eps * s1 * d.eta_prime + d.eps * s0;
    assert!(decrease < 0.0, "Vdot < 0 at eta'");
    if d.z0 <= d.eta_prime {
        assert_eq!(d.settling_time, 0.0);
        assert_eq!(d.settling_time_sublevel, 0.0);
    } else {
        let v_at_settling = d.lambda2 * d.z0 * d.z0 + decrease * d.settling_time;
        assert!(d.settling_time > 0.0 && close(v_at_settling, d.lambda1 * d.eta_prime.powi(2)));
        // int 2 lambda2 r / -g(r) dr over [eta', z0], by Simpson in s = ln(r - eta).
        let g = |r: f64| -margin * r * r + d.eps * s1 * r + d.eps * s0;
        let (a, b) = ((d.eta_prime - eta).ln(), (d.z0 - eta).ln());
        let steps = 4000;
        let width = (b - a) / steps as f64;
        let integrand = |s: f64| {
            let r = eta + s.exp();
            2.0 * d.lambda2 * r / -g(r) * s.exp()
        };
        let simpson: f64 = (0..=steps)
            .map(|k| {
                let weight = if k == 0 || k == steps {
                    1.0
                } else if k % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                weight * integrand(a + k as f64 * width)
            })
            .sum::<f64>()
            * width
            / 3.0;
        assert!(
            (d.settling_time_sublevel - simpson).abs() <= 1e-8 * simpson,
            "{} vs {simpson}",
            d.settling_time_sublevel
        );
        assert!(d.settling_time_sublevel <= d.settling_time);
    }
    assert!(close(d.kp_total, g.kp + d.gamma) && close(d.ki_total, d.ki + alpha * d.gamma));
    assert!(close(d.step_gauss_seidel, 2.0 * lmin / d.kp_total) && close(d.step_jacobi, lmin / d.kp_total));
}

#[test]
fn the_outputs_satisfy_56_to_59_exactly() {
    let case = cicese();
    let b = case.bounds();
    let mut forms = Vec::new();
    let mut settles = false;
    for (z0, gains) in [
        (0.001, cicese_gains(&b)),
        (0.04, cicese_gains(&b)),
        (
            0.001,
            Gains {
                kp: 20.0,
                ki_fraction: 0.7,
                task_gain: 0.05,
                theta: 0.5,
            },
        ),
        (
            0.001,
            Gains {
                kp: 2.0,
                ki_fraction: 0.3,
                task_gain: 0.2,
                theta: 1e-3,
            },
        ),
    ] {
        let d = design(&b, z0, &gains).unwrap();
        check_equations(&b, &d);
        forms.push(d.rate_form);
        settles |= d.settling_time > 0.0;
    }
    assert!(settles, "no case with |z0| > eta'");
    let b = puma().bounds();
    let kp = 40.0;
    let gains = Gains {
        kp,
        ki_fraction: 0.5,
        task_gain: b.jacobian.value.powi(2) / (2.0 * kp),
        theta: 1e-9,
    };
    let d = design(&b, 1e-4, &gains).unwrap();
    check_equations(&b, &d);
    forms.push(d.rate_form);
    let d = search_gains(&b, 1e-4, None).unwrap();
    check_equations(&b, &d);
    forms.push(d.rate_form);
    for form in [
        PseudoInverseRateForm::AtSpeedBound,
        PseudoInverseRateForm::GrowingWithSpeed,
    ] {
        assert!(forms.contains(&form), "{form:?} not exercised");
    }
}

#[test]
fn a_target_for_c_gives_the_least_gamma_that_reaches_it() {
    let b = cicese().bounds();
    let z0 = 0.001;
    let free = search_gains(&b, z0, None).unwrap();
    for factor in [0.5, 0.1] {
        let target = factor * free.c;
        let d = search_gains(&b, z0, Some(target)).unwrap();
        check_equations(&b, &d);
        assert!(d.c <= target, "c = {} above the target {target}", d.c);
        assert!(d.sigma <= b.tube_radius, "sigma = {} leaves the tube", d.sigma);
        assert!(
            d.gamma >= free.gamma,
            "a tighter c with a smaller gamma than the free search's"
        );
    }
    match search_gains(&b, z0, Some(1e-30)) {
        Err(DesignError::TargetUnreached { target, c, .. }) => assert!(target == 1e-30 && c > target),
        other => panic!("an unreachable target gave {other:?}"),
    }
}

/// vd = J(q)^+ (xd_dot(t) + K (xd(t) - h(q))).
fn desired_velocity(
    case: &Case,
    ws: &mut Workspace,
    task: &mut TaskKinematics,
    lk: f64,
    t: f64,
    q: &[f64],
) -> DVector<f64> {
    task.compute(&case.robot, ws, q, &vec![0.0; q.len()]).unwrap();
    let (xd, xd_dot, _) = case.trajectory.at(t);
    let command: DVector<f64> = DVector::from_iterator(
        xd.len(),
        (0..xd.len()).map(|j| xd_dot[j] + lk * (xd[j] - task.x[j])),
    );
    let j = &task.jacobian;
    j.transpose() * (j * j.transpose()).try_inverse().unwrap() * command
}

fn disturbance_bound_holds(case: &Case, tuned: &Tuned, samples: usize) -> f64 {
    let d = &tuned.design;
    let robot: &Robot = &case.robot;
    let n = robot.dof();
    let mut rng = StdRng::seed_from_u64(9);
    let mut ws = Workspace::new(robot);
    let mut task = TaskKinematics::new(case.space, robot);
    // The region the bounds were computed on.
    let region_case = Case {
        tube: tuned.bounds.tube_radius,
        ..case.clone()
    };
    let mut tightest = 0.0f64;
    for point in random_region_points(&region_case, d.sigma, samples, 13) {
        let (t, q) = (point.t, &point.q);
        // |z|^2 = |x~|^2 + |xi|^2 + |v~|^2 <= sigma^2, with x~ = -offset.
        let x_err = norm(&point.offset);
        let rest = (d.sigma * d.sigma - x_err * x_err).max(0.0).sqrt() * rng.random_range(0.0..1.0);
        let split = rng.random_range(0.0..std::f64::consts::FRAC_PI_2);
        let xi = DVector::from_vec(in_ball(&mut rng, n, 1.0)).normalize() * (rest * split.cos());
        let v_err = DVector::from_vec(in_ball(&mut rng, n, 1.0)).normalize() * (rest * split.sin());
        let z = (x_err * x_err + xi.norm_squared() + v_err.norm_squared()).sqrt();
        assert!(z <= d.sigma * (1.0 + 1e-9));

        let lk = d.gains.task_gain;
        let vd = desired_velocity(case, &mut ws, &mut task, lk, t, q);
        let qd = &vd - &v_err;
        let h = 1e-6;
        let ahead: Vec<f64> = q.iter().zip(qd.iter()).map(|(q, v)| q + h * v).collect();
        let behind: Vec<f64> = q.iter().zip(qd.iter()).map(|(q, v)| q - h * v).collect();
        let vd_dot = (desired_velocity(case, &mut ws, &mut task, lk, t + h, &ahead)
            - desired_velocity(case, &mut ws, &mut task, lk, t - h, &behind))
            / (2.0 * h);
        let mass: DMatrix<f64> = crba(robot, &mut ws, q).clone();
        let coriolis: DMatrix<f64> = coriolis_matrix(robot, &mut ws, q, qd.as_slice()).clone();
        let g = gravity(robot, &mut ws, q).clone();
        let disturbance = mass * (vd_dot + &v_err * d.alpha) + coriolis * (&vd + &xi * d.alpha) + g;
        let bound = d.s2 * z * z + d.s1 * z + d.s0;
        assert!(
            disturbance.norm() <= bound,
            "{}: |d| = {} > {bound} at t = {t}, q = {q:?}, |z| = {z}",
            case.name,
            disturbance.norm()
        );
        tightest = tightest.max(disturbance.norm() / bound);
    }
    tightest
}

#[test]
fn the_appendix_a_disturbance_bound_holds_along_the_rmrc_law() {
    let case = cicese();
    let tuned = tune(&problem(&case, 0.001, FREE_SEARCH), &mut Silent).unwrap();
    let cicese_ratio = disturbance_bound_holds(&case, &tuned, 300);
    let case = puma();
    let tuned = tune(&problem(&case, 1e-4, FREE_SEARCH), &mut Silent).unwrap();
    let puma_ratio = disturbance_bound_holds(&case, &tuned, 200);
    println!("largest |d| / (s2 |z|^2 + s1 |z| + s0): CICESE {cicese_ratio:.4}, PUMA {puma_ratio:.4}");
}

#[test]
fn failing_designs_name_their_condition() {
    let case = cicese();
    let b = case.bounds();
    let good = cicese_gains(&b);
    for (gains, condition) in [
        (
            Gains {
                ki_fraction: 1.0,
                ..good
            },
            "(40)",
        ),
        (Gains { theta: 1.0, ..good }, "(57)"),
        (
            Gains {
                task_gain: 0.5 * b.jacobian.value.powi(2) / (4.0 * good.kp),
                ..good
            },
            "(46)",
        ),
    ] {
        let message = design(&b, 0.001, &gains).unwrap_err().to_string();
        assert!(message.contains(condition), "{message}");
    }

    // theta = 0.5 puts sigma far outside any tube the arm can reach.
    let request = GainChoice::Request(GainRequest {
        kp: None,
        ki_fraction: 0.5,
        task_gain: None,
        theta: 0.5,
    });
    let error = tune(&problem(&case, 0.01, request), &mut Silent).unwrap_err();
    let TuneError::Region {
        needed_for: Some(sigma),
        tube_radius,
        ..
    } = &error
    else {
        panic!("expected a tube the arm cannot fill, got {error}");
    };
    assert!(sigma > &case.tube && *tube_radius > *sigma);
    assert!(error.to_string().contains("no consistent design"), "{error}");

    // (46) with a given K, reported by the loop.
    let request = GainChoice::Request(GainRequest {
        kp: Some(1.0),
        ki_fraction: 0.5,
        task_gain: Some(1e-3),
        theta: 0.5,
    });
    let error = tune(&problem(&case, 0.001, request), &mut Silent).unwrap_err();
    assert!(
        matches!(error, TuneError::Design { .. }) && error.to_string().contains("(46)"),
        "{error}"
    );
}

#[test]
fn the_cicese_arm_gets_consistent_designs() {
    let case = cicese();
    // Searched gains, first tube wide enough.
    let tuned = tune(&problem(&case, 0.001, FREE_SEARCH), &mut Silent).unwrap();
    let d = &tuned.design;
    assert!(d.sigma <= tuned.bounds.tube_radius && !tuned.bounds.redundant());
    check_equations(&tuned.bounds, d);
    print_design("CICESE search, |z0| = 0.001", &tuned);

    // |z0| = 0.01 needs sigma >= sqrt(lmax/lmin) |z0| > 0.05: the tube is widened.
    let tuned = tune(&problem(&case, 0.01, FREE_SEARCH), &mut Silent).unwrap();
    assert!(tuned.rounds.len() >= 2 && tuned.bounds.tube_radius > case.tube);
    assert!(tuned.design.sigma <= tuned.bounds.tube_radius);
    assert!(tuned.design.settling_time == 0.0 || tuned.design.z0 > tuned.design.eta_prime);

    // Given gains with sigma well inside the tube: the tube is narrowed, gamma falls.
    let b = case.bounds();
    let request = GainChoice::Request(GainRequest {
        kp: Some(4.0),
        ki_fraction: 0.5,
        task_gain: None,
        theta: 1e-5,
    });
    let tuned = tune(&problem(&case, 0.001, request), &mut Silent).unwrap();
    assert!(tuned.bounds.tube_radius < case.tube && tuned.design.sigma <= tuned.bounds.tube_radius);
    assert!(tuned.design.gamma < design(&b, 0.001, &request_gains(&b)).unwrap().gamma);
}

fn request_gains(b: &RegionBounds) -> Gains {
    GainRequest {
        kp: Some(4.0),
        ki_fraction: 0.5,
        task_gain: None,
        theta: 1e-5,
    }
    .resolve(b)
}

#[test]
fn the_puma_560_gets_a_consistent_design() {
    let case = puma();
    let tuned = tune(&problem(&case, 1e-4, FREE_SEARCH), &mut Silent).unwrap();
    let d = &tuned.design;
    assert!(tuned.bounds.redundant());
    assert!(d.sigma <= tuned.bounds.tube_radius);
    check_equations(&tuned.bounds, d);
    print_design("PUMA 560 search, |z0| = 1e-4", &tuned);
}

/// The design's figures, for the test log.
fn print_design(label: &str, tuned: &Tuned) {
    let d = &tuned.design;
    println!(
        "{label}: kp {:.6e} ki {:.6e} K {:.6e} theta {:.3e} gamma {:.6e} sigma {:.6e} c {:.6e} T {:.6e} h_GS {:.6e} h_J {:.6e} rho {:.6e} rounds {}",
        d.gains.kp,
        d.ki,
        d.gains.task_gain,
        d.gains.theta,
        d.gamma,
        d.sigma,
        d.c,
        d.settling_time,
        d.step_gauss_seidel,
        d.step_jacobi,
        tuned.bounds.tube_radius,
        tuned.rounds.len()
    );
}
