//! The FMI 2.0 C API driven in-process: numbers, call sequences, bad input, states.

mod common;

use common::fmu::{Unpacked, assert_logged, log_of, set_scalar_gains, vrs};
use common::repo_path;
use nalgebra::{DMatrix, DVector};
use robofmu::Robot;
use robofmu::Workspace;
use robofmu::contract::UnitKind;
use robofmu::dynamics::gravity;
use robofmu::fmi2::types::{FmuState, Status};
use robofmu::fmi2::*;
use robofmu::kinematics::{TaskKinematics, TaskSpace};
use std::ffi::CString;

fn cicese(unit: UnitKind, tag: &str) -> (Robot, Unpacked) {
    let text = std::fs::read_to_string(repo_path("robots/cicese_2dof.urdf")).unwrap();
    let robot = Robot::from_urdf_str(&text, None).unwrap();
    let fmu = Unpacked::export(&robot, &text, unit, TaskSpace::Planar([0, 2]), tag);
    (robot, fmu)
}

#[test]
fn manipulator_held_by_gravity_torque_stays_at_rest() {
    let (robot, fmu) = cicese(UnitKind::Manipulator, "rest");
    let slave = fmu.instantiate("rest");
    let q0 = [0.7, -0.4];
    assert_eq!(slave.set(&vrs(&fmu, "q0", 2), &q0), Status::Ok);
    slave.initialize(0.0);
    let hold = gravity(&robot, &mut Workspace::new(&robot), &q0).clone();
    assert_eq!(slave.set(&vrs(&fmu, "tau", 2), hold.as_slice()), Status::Ok);
    for k in 0..500 {
        assert_eq!(slave.step(k as f64 * 1e-3, 1e-3), Status::Ok);
    }
    let q = slave.get_vec(&vrs(&fmu, "q", 2));
    let qd = slave.get_vec(&vrs(&fmu, "qd", 2));
    assert!(
        (q[0] - q0[0]).abs() < 1e-12 && (q[1] - q0[1]).abs() < 1e-12,
        "{q:?}"
    );
    assert!(qd.iter().all(|v| v.abs() < 1e-11), "{qd:?}");
}

#[test]
fn pi_drive_follows_the_pi_law() {
    let (_, fmu) = cicese(UnitKind::PiDrive, "pi");
    let slave = fmu.instantiate("pi");
    assert_eq!(set_scalar_gains(&slave, &fmu, 2, [4.0, 2.0, 6.0]), Status::Ok);
    assert_eq!(slave.set(&vrs(&fmu, "xi0", 2), &[0.0, 0.0]), Status::Ok);
    slave.initialize(0.0);
    let (vd, qd, tau) = (vrs(&fmu, "vd", 2), vrs(&fmu, "qd", 2), vrs(&fmu, "tau", 2));
    assert_eq!(slave.set(&vd, &[1.0, -0.5]), Status::Ok);
    assert_eq!(slave.set(&qd, &[0.25, 0.5]), Status::Ok);
    // Direct feedthrough: tau is current before any step. Kp = 10, Ki = 2 + 0.5 * 6 = 5.
    assert_eq!(slave.get_vec(&tau), vec![7.5, -10.0]);
    for k in 0..10 {
        assert_eq!(slave.step(k as f64 * 0.1, 0.1), Status::Ok);
    }
    // xi = 1 s * (0.75, -1): tau = 10 v~ + 5 xi.
    let expected = [7.5 + 5.0 * 0.75, -10.0 - 5.0];
    let got = slave.get_vec(&tau);
    assert!(
        (got[0] - expected[0]).abs() < 1e-12 && (got[1] - expected[1]).abs() < 1e-12,
        "{got:?}"
    );
}

#[test]
fn bad_calls_return_errors_say_why_and_are_sticky_until_reset() {
    let (_, fmu) = cicese(UnitKind::Manipulator, "bad");
    let slave = fmu.instantiate("bad");
    // Stepping before initialization is an illegal call sequence.
    assert_eq!(slave.step(0.0, 1e-3), Status::Error);
    assert_logged("bad", "fmi2DoStep: illegal call sequence");
    let tau = vrs(&fmu, "tau", 2);
    let q0 = vrs(&fmu, "q0", 1);
    let q = vrs(&fmu, "q", 1);
    let bad: [(&str, &dyn Fn() -> Status); 8] = [
        ("'tau[1]' cannot be set to NaN", &|| {
            slave.set(&tau, &[f64::NAN, 0.0])
        }),
        ("unknown Real value reference 999", &|| slave.set(&[999], &[0.0])),
        ("a fixed parameter cannot change after initialization", &|| {
            slave.set(&q0, &[0.1])
        }),
        ("only inputs and parameters can be set", &|| slave.set(&q, &[0.1])),
        ("communicationStepSize 0 must be", &|| slave.step(0.0, 0.0)),
        ("communicationStepSize -0.001 must be", &|| slave.step(0.0, -1e-3)),
        ("currentCommunicationPoint 0.5 does not match", &|| {
            slave.step(0.5, 1e-3)
        }),
        // SAFETY: deliberately null arrays with a non-zero count.
        ("vr or value", &|| unsafe {
            fmi2GetReal(slave.c, std::ptr::null(), 2, std::ptr::null_mut())
        }),
    ];
    for (message, call) in bad {
        slave.reset_and_initialize();
        assert_eq!(call(), Status::Error, "{message}");
        assert_logged("bad", message);
        // The error sticks: the instance steps no further until it is reset.
        assert_eq!(slave.step(0.0, 1e-3), Status::Error, "{message}");
        assert_logged("bad", "not allowed in state Error (after an error: fmi2Reset");
    }
    slave.reset_and_initialize();
    assert_eq!(slave.step(0.0, 1e-3), Status::Ok);
    assert_eq!(fmi2SetupExperiment(slave.c, 0, 0.0, 0.0, 0, 0.0), Status::Error);
    assert_eq!(fmi2DoStep(std::ptr::null_mut(), 0.0, 1e-3, 0), Status::Error);
}

#[test]
fn step_sizes_that_drift_are_accepted() {
    let (_, fmu) = cicese(UnitKind::Trajectory, "drift");
    let slave = fmu.instantiate("drift");
    slave.initialize(0.0);
    let mut t = 0.0;
    for _ in 0..1000 {
        assert_eq!(slave.step(t, 0.01), Status::Ok, "{:?}", log_of("drift"));
        t += 0.01;
    }
    assert!((t - 10.0).abs() > 0.0, "the sum drifts from 10 ({t})");
}

#[test]
fn wrong_guid_and_broken_resources_refuse_instantiation() {
    let (_, fmu) = cicese(UnitKind::Rmrc, "guid");
    let callbacks = common::fmu::callbacks();
    let name = CString::new("wrong-guid").unwrap();
    let guid = CString::new("{not-the-guid}").unwrap();
    let uri = CString::new(fmu.resource_uri()).unwrap();
    // SAFETY: valid strings and callbacks.
    let c = unsafe { fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), uri.as_ptr(), &callbacks, 0, 1) };
    assert!(c.is_null());
    assert_logged("wrong-guid", "does not belong to this FMU");

    std::fs::write(fmu.dir.join("resources/robot.urdf"), "<robot name='x'><link").unwrap();
    let name = CString::new("broken-urdf").unwrap();
    let guid = CString::new(fmu.guid.clone()).unwrap();
    // SAFETY: valid strings and callbacks.
    let c = unsafe { fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), uri.as_ptr(), &callbacks, 0, 1) };
    assert!(c.is_null());
    assert_logged("broken-urdf", "robot.urdf");
}

#[test]
fn fmu_state_round_trips_are_bit_exact() {
    // The Manipulator's torque input, and the DrivenManipulator's velocity input under a
    // stiff drive (its error-controlled step size is part of the state).
    for (unit, input, gamma) in [
        (UnitKind::Manipulator, "tau", None),
        (UnitKind::DrivenManipulator, "vd", Some(1e6)),
    ] {
        state_round_trip(unit, input, gamma);
    }
}

fn state_round_trip(unit: UnitKind, input: &str, gamma: Option<f64>) {
    let (robot, fmu) = cicese(unit, &format!("state-{unit}"));
    let slave = fmu.instantiate("state");
    assert_eq!(slave.set(&vrs(&fmu, "q0", 2), &[0.3, 0.2]), Status::Ok);
    if let Some(gamma) = gamma {
        assert_eq!(slave.set(&vrs(&fmu, "gamma", 2), &[gamma; 2]), Status::Ok);
    }
    slave.initialize(0.0);
    let (input, q) = (vrs(&fmu, input, 2), vrs(&fmu, "q", 2));
    assert_eq!(slave.set(&input, &[1.0, -0.5]), Status::Ok);
    for k in 0..50 {
        slave.step(k as f64 * 1e-3, 1e-3);
    }
    let mut state: FmuState = std::ptr::null_mut();
    // SAFETY: a valid state slot.
    assert_eq!(unsafe { fmi2GetFMUstate(slave.c, &mut state) }, Status::Ok);
    let mut size = 0;
    // SAFETY: a state made above.
    assert_eq!(
        unsafe { fmi2SerializedFMUstateSize(slave.c, state, &mut size) },
        Status::Ok
    );
    let mut bytes = vec![0 as std::ffi::c_char; size];
    // SAFETY: a buffer of the reported size.
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(slave.c, state, bytes.as_mut_ptr(), size) },
        Status::Ok
    );
    let run = || {
        for k in 50..150 {
            // An input that changes, as in a closed loop.
            let value = (k as f64 * 0.1).sin();
            assert_eq!(slave.set(&input, &[value, -value]), Status::Ok);
            // A warning (e.g. a torque demand beyond tau_max, once) is fine here.
            assert!(slave.step(k as f64 * 1e-3, 1e-3) <= Status::Warning);
        }
        slave.get_vec(&q)
    };
    let first = run();
    // SAFETY: the state made above.
    assert_eq!(unsafe { fmi2SetFMUstate(slave.c, state) }, Status::Ok);
    let second = run();
    let mut restored: FmuState = std::ptr::null_mut();
    // SAFETY: the serialized bytes and a fresh slot.
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(slave.c, bytes.as_ptr(), size, &mut restored) },
        Status::Ok
    );
    // SAFETY: the deserialized state.
    assert_eq!(unsafe { fmi2SetFMUstate(slave.c, restored) }, Status::Ok);
    let third = run();
    assert_eq!(
        first.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
        second.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
    );
    assert_eq!(
        first.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
        third.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
    );
    // Corrupt bytes are refused.
    bytes[3] ^= 1;
    let mut broken: FmuState = std::ptr::null_mut();
    // SAFETY: a buffer of the right size.
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(slave.c, bytes.as_ptr(), size, &mut broken) },
        Status::Error
    );
    // SAFETY: states made above.
    unsafe {
        fmi2FreeFMUstate(slave.c, &mut state);
        fmi2FreeFMUstate(slave.c, &mut restored);
    }
    assert!(state.is_null());
    let _ = robot;
}

/// The PUMA 560 with its drive trains' friction, whose RK4 substep depends on M(q).
fn puma_with_friction(unit: UnitKind, tag: &str) -> (Robot, Unpacked) {
    let text = std::fs::read_to_string(repo_path("robots/puma560.urdf")).unwrap();
    let mut robot = Robot::from_urdf_str(&text, None).unwrap();
    let drives = std::fs::read_to_string(repo_path("robots/puma560.drives.toml")).unwrap();
    robot.apply_drive_file(&drives).unwrap();
    let fmu = Unpacked::export(&robot, &text, unit, TaskSpace::Position, tag);
    (robot, fmu)
}

#[test]
fn a_restored_state_keeps_the_friction_substep_of_the_run_it_was_saved_from() {
    let (robot, fmu) = puma_with_friction(UnitKind::Manipulator, "friction-substep");
    let substep = [fmu.vr("friction_substep")];
    let started_at = |q0: [f64; 6]| {
        let slave = fmu.instantiate("substep");
        assert_eq!(slave.set(&vrs(&fmu, "q0", 6), &q0), Status::Ok);
        slave.initialize(0.0);
        slave
    };
    let saved = started_at([0.0, 0.8, -2.8, 0.2, -0.7, 0.3]);
    let other = started_at([0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let (from_saved, from_other) = (saved.get_vec(&substep)[0], other.get_vec(&substep)[0]);
    assert!(
        from_saved.is_finite() && from_saved != from_other,
        "{from_saved} vs {from_other}"
    );
    // Falling without torque, away from q0: M(q) and its substep change, the run's does not.
    for k in 0..300 {
        assert!(saved.step(k as f64 * 1e-3, 1e-3) <= Status::Warning);
    }
    let q = saved.get_vec(&vrs(&fmu, "q", 6));
    let mut ws = Workspace::new(&robot);
    let at_q = robofmu::fmus::friction_substep(&robot, &mut ws, &q).unwrap();
    assert!(at_q != from_saved, "the fall did not change the substep: {at_q}");
    assert_eq!(saved.get_vec(&substep)[0].to_bits(), from_saved.to_bits());
    let mut state: FmuState = std::ptr::null_mut();
    // SAFETY: a valid state slot; the state goes to another instance of the same FMU.
    unsafe {
        assert_eq!(fmi2GetFMUstate(saved.c, &mut state), Status::Ok);
        assert_eq!(fmi2SetFMUstate(other.c, state), Status::Ok);
        fmi2FreeFMUstate(saved.c, &mut state);
    }
    assert_eq!(other.get_vec(&substep)[0].to_bits(), from_saved.to_bits());
}

#[test]
fn two_instances_are_independent() {
    let (_, fmu) = cicese(UnitKind::Manipulator, "two");
    let (a, b) = (fmu.instantiate("two-a"), fmu.instantiate("two-b"));
    assert_eq!(a.set(&vrs(&fmu, "q0", 2), &[0.5, 0.0]), Status::Ok);
    assert_eq!(b.set(&vrs(&fmu, "q0", 2), &[0.0, 0.0]), Status::Ok);
    a.initialize(0.0);
    b.initialize(0.0);
    for k in 0..100 {
        a.step(k as f64 * 1e-3, 1e-3);
        b.step(k as f64 * 1e-3, 1e-3);
    }
    let (qa, qb) = (a.get_vec(&vrs(&fmu, "q", 2)), b.get_vec(&vrs(&fmu, "q", 2)));
    assert!(qa[0] < 0.5 && qa[0] > 0.0, "a swings down from 0.5: {qa:?}");
    assert_eq!(qb, vec![0.0, 0.0], "b hangs at rest");
}

#[test]
fn divergence_is_reported_not_hidden() {
    // A torque this large overflows the state within a few steps.
    let (_, fmu) = cicese(UnitKind::Manipulator, "diverge");
    let slave = fmu.instantiate("diverge");
    slave.initialize(0.0);
    assert_eq!(slave.set(&vrs(&fmu, "tau", 2), &[1e300, -1e300]), Status::Ok);
    let mut status = Status::Ok;
    for k in 0..10 {
        status = slave.step(k as f64 * 1e-3, 1e-3);
        if status != Status::Ok {
            break;
        }
    }
    assert_eq!(status, Status::Error);
    assert_logged("diverge", "the motion diverged");
    // In the error state, stepping is an illegal call, freeing is fine.
    assert_eq!(slave.step(1.0, 1e-3), Status::Error);
}

/// On a square arm (UR5, pose task) vd solves J vd = xd_dot + K (xd - x) exactly away from
/// singularities; at a wrist singularity it is the damped least-squares solution, with
/// damping 1e-4 mean(diag(J J^T)) and the null-space term, and the unit says so.
#[test]
fn rmrc_inverts_a_square_jacobian_and_damps_it_at_a_wrist_singularity() {
    let text = std::fs::read_to_string(repo_path("robots/ur5.urdf")).unwrap();
    let robot = Robot::from_urdf_str(&text, None).unwrap();
    let fmu = Unpacked::export(&robot, &text, UnitKind::Rmrc, TaskSpace::Pose, "square");
    let slave = fmu.instantiate("square");
    slave.initialize(0.0);
    let gains = slave.get_vec(&vrs(&fmu, "K", 6));
    let k0 = slave.get_vec(&[fmu.vr("k0")])[0];
    let q_rest = slave.get_vec(&vrs(&fmu, "q_rest", 6));
    let mut task = TaskKinematics::new(TaskSpace::Pose, &robot);
    let mut ws = Workspace::new(&robot);
    let xd_dot = [0.05, -0.02, 0.03, 0.1, -0.1, 0.05];
    // q5 = 0 lines up the axes of joints 4 and 6.
    for (q, singular) in [
        ([0.1, -1.0, 1.2, -0.4, 1.1, 0.3], false),
        ([0.0, 0.8, -2.8, 0.2, 0.0, 0.3], true),
    ] {
        task.compute_at_rest(&robot, &mut ws, &q).unwrap();
        let xd: Vec<f64> = task.x.iter().map(|x| x + 0.01).collect();
        assert_eq!(slave.set(&vrs(&fmu, "q", 6), &q), Status::Ok);
        assert_eq!(slave.set(&vrs(&fmu, "xd", 6), &xd), Status::Ok);
        assert_eq!(slave.set(&vrs(&fmu, "xd_dot", 6), &xd_dot), Status::Ok);
        let mut vd = [0.0; 6];
        let status = slave.get(&vrs(&fmu, "vd", 6), &mut vd);
        let vd = DVector::from_column_slice(&vd);
        let command = DVector::from_fn(6, |j, _| xd_dot[j] + gains[j] * (xd[j] - task.x[j]));
        let j = &task.jacobian;
        if !singular {
            assert_eq!(status, Status::Ok);
            let residual = (j * &vd - &command).amax();
            assert!(residual < 1e-13 * command.amax(), "J vd - command = {residual:e}");
            continue;
        }
        assert_eq!(status, Status::Warning);
        assert_logged("square", "near a kinematic singularity");
        let normal = j * j.transpose();
        let damping = 1e-4 * normal.trace() / 6.0;
        let rest = DVector::from_fn(6, |i, _| k0 * (q_rest[i] - q[i]));
        let damped = normal + DMatrix::identity(6, 6) * damping;
        let expected = &rest + j.transpose() * damped.cholesky().unwrap().solve(&(&command - j * &rest));
        let error = (&vd - &expected).amax() / expected.amax();
        assert!(error < 1e-9, "vd = {vd:?}, damped least squares {expected:?}");
    }
}
