//! The drive-and-plant unit: stable at a 1 ms step for any gamma, second order in
//! its internal step.

mod common;

use common::fmu::{Unpacked, log_of, set_scalar_gains, vrs};
use common::repo_path;
use robofmu::Robot;
use robofmu::contract::UnitKind;
use robofmu::fmi2::types::Status;
use robofmu::kinematics::TaskSpace;

fn export(path: &str, task: TaskSpace, tag: &str) -> (Robot, Unpacked) {
    let text = std::fs::read_to_string(repo_path(path)).unwrap();
    let robot = Robot::from_urdf_str(&text, None).unwrap();
    let fmu = Unpacked::export(&robot, &text, UnitKind::DrivenManipulator, task, tag);
    (robot, fmu)
}

/// q after `duration` s of constant vd, at communication step h, with internal steps of
/// at most `max_step` (`fixed`: all of it, no error control).
#[allow(clippy::too_many_arguments)]
fn run(
    fmu: &Unpacked,
    name: &str,
    n: usize,
    gains: [f64; 3],
    (max_step, fixed): (f64, bool),
    q0: &[f64],
    vd: &[f64],
    h: f64,
    duration: f64,
) -> Vec<f64> {
    let slave = fmu.instantiate(name);
    assert_eq!(set_scalar_gains(&slave, fmu, n, gains), Status::Ok);
    assert_eq!(slave.set(&[fmu.vr("max_step")], &[max_step]), Status::Ok);
    if fixed {
        assert_eq!(slave.set(&[fmu.vr("tolerance")], &[0.0]), Status::Ok);
    }
    assert_eq!(slave.set(&vrs(fmu, "xi0", n), &vec![0.0; n]), Status::Ok);
    assert_eq!(slave.set(&vrs(fmu, "q0", n), q0), Status::Ok);
    slave.initialize(0.0);
    assert_eq!(slave.set(&vrs(fmu, "vd", n), vd), Status::Ok);
    let steps = (duration / h).round() as usize;
    for k in 0..steps {
        let status = slave.step(k as f64 * h, h);
        assert!(status <= Status::Warning, "{name} step {k}: {:?}", log_of(name));
    }
    [
        slave.get_vec(&vrs(fmu, "q", n)),
        slave.get_vec(&vrs(fmu, "qd", n)),
        slave.get_vec(&vrs(fmu, "tau", n)),
    ]
    .concat()
}

#[test]
fn huge_drive_gains_run_stably_at_one_millisecond() {
    let (robot, fmu) = export("robots/puma560.urdf", TaskSpace::Pose, "stiff");
    let n = robot.dof();
    let q0 = [0.1, 0.6, -2.0, 0.3, 0.5, -0.2];
    let vd = [0.2, -0.1, 0.15, 0.3, -0.2, 0.25];
    // (kp + gamma) / lambda_min(M) ~ 1e7 / 4e-5: eleven orders beyond the explicit limit at 1 ms.
    let out = run(
        &fmu,
        "stiff",
        n,
        [1.0, 1.0, 1e7],
        (1e-3, false),
        &q0,
        &vd,
        1e-3,
        0.5,
    );
    let (q, qd, tau) = (&out[..n], &out[n..2 * n], &out[2 * n..]);
    for i in 0..n {
        // The drive holds qd on vd, so q moves by vd t.
        assert!(
            (qd[i] - vd[i]).abs() < 1e-5,
            "joint {i}: qd {} vs vd {}",
            qd[i],
            vd[i]
        );
        assert!(
            (q[i] - (q0[i] + 0.5 * vd[i])).abs() < 1e-3,
            "joint {i}: q {}",
            q[i]
        );
        assert!(
            tau[i].is_finite() && tau[i].abs() < 1e3,
            "joint {i}: tau {}",
            tau[i]
        );
    }
}

#[test]
fn internal_integration_is_second_order() {
    let (robot, fmu) = export("robots/cicese_2dof.urdf", TaskSpace::Planar([0, 2]), "order");
    let n = robot.dof();
    let (q0, vd) = ([0.4, -0.3], [0.5, -0.4]);
    let gains = [30.0, 60.0, 20.0];
    let reference = run(&fmu, "order-ref", n, gains, (2e-6, true), &q0, &vd, 1e-3, 0.3);
    let error = |max_step: f64, name: &str| {
        let out = run(&fmu, name, n, gains, (max_step, true), &q0, &vd, 1e-3, 0.3);
        out[..2 * n]
            .iter()
            .zip(&reference)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
    };
    // Steps well inside the drive's time constant (kp + gamma) / lambda(M) ~ 1/500 s.
    let (coarse, fine) = (error(2e-4, "order-coarse"), error(1e-4, "order-fine"));
    let ratio = coarse / fine;
    assert!(
        (3.0..5.5).contains(&ratio),
        "halving the step divides the error by {ratio} ({coarse:e} -> {fine:e})"
    );
}

#[test]
fn xi0_starts_the_arm_held_against_gravity() {
    let (robot, fmu) = export("robots/cicese_2dof.urdf", TaskSpace::Planar([0, 2]), "held");
    let n = robot.dof();
    let q0 = [0.7, -0.4];
    let g = robofmu::dynamics::gravity(&robot, &mut robofmu::Workspace::new(&robot), &q0).clone();
    let (kp, ki, gamma) = (30.0, 60.0, 20.0);
    let integral_gain = ki + ki / kp * gamma;
    let slave = fmu.instantiate("held");
    assert_eq!(set_scalar_gains(&slave, &fmu, n, [kp, ki, gamma]), Status::Ok);
    assert_eq!(slave.set(&vrs(&fmu, "q0", n), &q0), Status::Ok);
    let xi0: Vec<f64> = g.iter().map(|gi| gi / integral_gain).collect();
    assert_eq!(slave.set(&vrs(&fmu, "xi0", n), &xi0), Status::Ok);
    slave.initialize(0.0);
    for k in 0..500 {
        assert_eq!(slave.step(k as f64 * 1e-3, 1e-3), Status::Ok);
    }
    let q = slave.get_vec(&vrs(&fmu, "q", n));
    assert!(
        q.iter().zip(&q0).all(|(a, b)| (a - b).abs() < 1e-12),
        "the arm sagged: {q:?}"
    );
}
