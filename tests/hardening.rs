//! Every way an importer, a URDF or a stored state could push an FMU past what its
//! math handles gives a clear fmi2Error (or, where the value is legal, a finite
//! result): never a hang, a Fatal or a NaN under fmi2OK. A failed step leaves the
//! instance recoverable by Reset and by SetFMUstate of a state saved before it.

mod common;

use common::fmu::{Slave, Unpacked, assert_logged, log_of, vrs, with_fmi3};
use common::repo_path;
use robofmu::Robot;
use robofmu::contract::UnitKind;
use robofmu::control::trajectory::Trajectory;
use robofmu::control::trajectory_table::{TableEnd, TrajectoryTable};
use robofmu::fmi2::types::Status;
use robofmu::kinematics::TaskSpace;
use sha2::{Digest, Sha256};

fn ur5(unit: UnitKind, tag: &str) -> Unpacked {
    let path = repo_path("robots/ur5.urdf");
    let text = std::fs::read_to_string(&path).unwrap();
    Unpacked::export(
        &Robot::load(&path, None).unwrap(),
        &text,
        unit,
        TaskSpace::Pose,
        tag,
    )
}

#[test]
fn a_driven_manipulator_recovers_from_a_failed_step() {
    let fmu = Unpacked::export_default_robot(UnitKind::DrivenManipulator, "recover");
    let slave = fmu.instantiate("recover");
    slave.initialize(0.0);
    let before = slave.get_state();
    let vd = vrs(&fmu, "vd", 6);
    let mut huge = vec![0.0; 6];
    huge[5] = 1e308;
    assert_eq!(slave.set(&vd, &huge), Status::Ok);
    assert_eq!(slave.step(0.0, 1e-3), Status::Error);
    // Reset and initialize: it steps again.
    slave.reset_and_initialize();
    assert_eq!(slave.step(0.0, 1e-3), Status::Ok, "{:?}", log_of("recover"));
    // A state saved before the failure: it steps again, as from that state.
    assert_eq!(slave.set(&vd, &huge), Status::Ok);
    assert_eq!(slave.step(1e-3, 1e-3), Status::Error);
    assert_eq!(slave.set_state(before), Status::Ok);
    assert_eq!(slave.step(0.0, 1e-3), Status::Ok, "{:?}", log_of("recover"));
    let q = slave.get_vec(&vrs(&fmu, "q", 6));
    assert!(q.iter().all(|x| x.is_finite()));
    assert!(!log_of("recover").iter().any(|(s, _)| *s == Status::Fatal));
}

#[test]
fn a_step_that_cannot_finish_in_bounded_work_is_refused() {
    for unit in [UnitKind::Manipulator, UnitKind::DrivenManipulator] {
        let name = format!("huge-step-{unit}");
        let fmu = Unpacked::export_default_robot(unit, &name);
        let slave = fmu.instantiate(&name);
        slave.initialize(0.0);
        for h in [1e308, 1e5, 1e3] {
            assert_eq!(slave.step(0.0, h), Status::Error, "{unit} h = {h}");
            assert_logged(&name, "internal steps");
            slave.reset_and_initialize();
        }
        // A tiny internal step makes every step too long as well.
        assert_eq!(fmi_reset(&slave), Status::Ok);
        assert_eq!(slave.set(&[fmu.vr("max_step")], &[1e-300]), Status::Ok);
        slave.initialize(0.0);
        assert_eq!(slave.step(0.0, 1e-3), Status::Error);
    }
}

fn fmi_reset(slave: &Slave) -> Status {
    robofmu::fmi2::fmi2Reset(slave.c)
}

#[test]
fn a_restored_state_brings_its_gravity_and_drive_trains_along() {
    let fmu = Unpacked::export_default_robot(UnitKind::Manipulator, "gravity");
    let (weightless, earth) = (fmu.instantiate("weightless"), fmu.instantiate("earth"));
    let gravity_z = fmu.vr("gravity[3]");
    let armature = fmu.vr("armature[2]");
    assert_eq!(weightless.set(&[gravity_z, armature], &[0.0, 0.5]), Status::Ok);
    weightless.initialize(0.0);
    earth.initialize(0.0);
    let state = weightless.get_state();
    assert_eq!(earth.set_state(state), Status::Ok);
    let q = vrs(&fmu, "q", 6);
    let run = |slave: &Slave| {
        for k in 0..500 {
            assert_eq!(slave.step(k as f64 * 1e-3, 1e-3), Status::Ok);
        }
        slave.get_vec(&q).iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    };
    assert_eq!(run(&earth), run(&weightless));
    assert_eq!(earth.get_vec(&[gravity_z]), vec![0.0]);
}

#[test]
fn outputs_beyond_the_math_are_errors_not_nan() {
    let rmrc = Unpacked::export_default_robot(UnitKind::Rmrc, "huge-gain");
    let slave = rmrc.instantiate("huge-gain");
    slave.initialize(0.0);
    let xd = vrs(&rmrc, "xd", 6);
    assert_eq!(slave.set(&xd[..1], &[1e308]), Status::Ok);
    let mut vd = vec![0.0; 6];
    assert_eq!(slave.get(&vrs(&rmrc, "vd", 6), &mut vd), Status::Error);
    assert_logged("huge-gain", "output 'vd[");
    assert_logged("huge-gain", "the largest is 'xd[1]' = 1e308");

    let drive = Unpacked::export_default_robot(UnitKind::PiDrive, "overflow");
    let slave = drive.instantiate("overflow");
    slave.initialize(0.0);
    let (vd, qd) = (vrs(&drive, "vd", 6), vrs(&drive, "qd", 6));
    assert_eq!(slave.set(&[vd[0], qd[0]], &[1e308, -1e308]), Status::Ok);
    assert_eq!(slave.step(0.0, 1e-3), Status::Error);
    assert_logged("overflow", "output 'tau[1]' = ");

    // A tunable gain that makes alpha = ki / kp overflow.
    let slave = drive.instantiate("tiny-kp");
    slave.initialize(0.0);
    let status = slave.set(&[drive.vr("kp[1]"), drive.vr("gamma[1]")], &[5e-324, 1.0]);
    assert_eq!(status, Status::Error, "{:?}", log_of("tiny-kp"));

    let trajectory = Unpacked::export_default_robot(UnitKind::Trajectory, "tiny-period");
    let slave = trajectory.instantiate("tiny-period");
    assert_eq!(slave.set(&[trajectory.vr("period")], &[5e-324]), Status::Ok);
    robofmu::fmi2::fmi2SetupExperiment(slave.c, 0, 0.0, 0.0, 0, 0.0);
    robofmu::fmi2::fmi2EnterInitializationMode(slave.c);
    robofmu::fmi2::fmi2ExitInitializationMode(slave.c);
    assert_eq!(slave.step(0.0, 1e-3), Status::Error);
    assert_logged("tiny-period", "output 'xd[");
}

#[test]
fn infinite_urdf_limits_are_no_limits_and_give_finite_defaults() {
    let text = std::fs::read_to_string(repo_path("robots/puma560.urdf"))
        .unwrap()
        .replacen(
            r#"lower="-2.792526803190927" upper="2.792526803190927" effort="100""#,
            r#"lower="-inf" upper="Infinity" effort="inf""#,
            1,
        );
    let robot = Robot::from_urdf_str(&text, None).unwrap();
    assert!(!robot.joints[0].limits.has_position_limits());
    assert_eq!(robot.joints[0].drive.torque_limit, f64::INFINITY);
    let defaults = robofmu::defaults::loop_defaults(&robot, TaskSpace::Pose, None, 1e-3).unwrap();
    let d = &defaults.parameters.drive;
    for v in
        d.kp.iter()
            .chain(&d.ki)
            .chain(&d.xi0)
            .chain(&defaults.parameters.q0)
    {
        assert!(v.is_finite(), "{d:?}");
    }
    let fmu = Unpacked::export(&robot, &text, UnitKind::PiDrive, TaskSpace::Pose, "inf-effort");
    let xml = std::fs::read_to_string(fmu.dir.join("modelDescription.xml")).unwrap();
    assert!(xml.contains(r#"start="INF""#) && !xml.contains(r#"start="inf""#));
    let slave = fmu.instantiate("inf-effort");
    slave.initialize(0.0);
    assert_eq!(slave.step(0.0, 1e-3), Status::Ok);
    // tau_max may be set to INF (no limit), nothing else may be infinite.
    assert_eq!(slave.set(&[fmu.vr("tau_max[2]")], &[f64::INFINITY]), Status::Ok);
    assert_eq!(slave.set(&[fmu.vr("kp[2]")], &[f64::INFINITY]), Status::Error);
}

#[test]
fn an_inertia_near_the_largest_double_is_refused() {
    let text = std::fs::read_to_string(repo_path("robots/puma560.urdf")).unwrap();
    let first = text.find(r#"ixz=""#).unwrap();
    let end = first + text[first + 5..].find('"').unwrap() + 6;
    let huge = format!("{}ixz=\"1e308\"{}", &text[..first], &text[end..]);
    let e = Robot::from_urdf_str(&huge, None).unwrap_err().to_string();
    assert_eq!(
        e,
        "link 'link_1' inertial ixz = 1e308 is outside the physical range robofmu accepts, |inertia| <= 1e9 kg m^2"
    );
    // A finite mass whose inertia about the joints would overflow (the last link, off their axes).
    let last = text.rfind(r#"<mass value=""#).unwrap();
    let heavy = format!(
        "{}<mass value=\"1e308\" old={}",
        &text[..last],
        &text[last + 12..]
    );
    let e = Robot::from_urdf_str(&heavy, None).unwrap_err().to_string();
    assert!(
        e.contains("link 'link_6' inertial mass") && e.contains("|mass| <= 1e6 kg"),
        "{e}"
    );
}

/// A serialized state with one integer replaced, its checksum made good again.
fn with_integer(bytes: &[u8], integers_at: usize, k: usize, value: i32) -> Vec<u8> {
    let mut out = bytes.to_vec();
    out[integers_at + 4 * k..integers_at + 4 * k + 4].copy_from_slice(&value.to_le_bytes());
    checksummed(out)
}

/// A serialized state with its time, has-stop-time and stop time replaced, its checksum
/// made good again (the layout of `src/fmi_core/snapshot.rs`).
fn with_times(bytes: &[u8], time: f64, stop: Option<f64>) -> Vec<u8> {
    let at = time_at(bytes);
    let mut out = bytes.to_vec();
    out[at..at + 8].copy_from_slice(&time.to_le_bytes());
    out[at + 8] = stop.is_some() as u8;
    out[at + 9..at + 17].copy_from_slice(&stop.unwrap_or(0.0).to_le_bytes());
    checksummed(out)
}

/// Where the time is: after the magic, version, unit kind, GUID length and bytes, the three
/// counts and the FMI state.
fn time_at(bytes: &[u8]) -> usize {
    let guid_len = u16::from_le_bytes([bytes[11], bytes[12]]) as usize;
    8 + 2 + 1 + 2 + guid_len + 3 * 4 + 1
}

/// A serialized state with Real `k` (in value-reference order) NaN, its checksum made good.
fn with_nan_real(bytes: &[u8], k: usize) -> Vec<u8> {
    // The time, has-stop-time, stop time and outputs-stale come before the Reals.
    let at = time_at(bytes) + 8 + 1 + 8 + 1 + 8 * k;
    let mut out = bytes.to_vec();
    out[at..at + 8].copy_from_slice(&f64::NAN.to_le_bytes());
    checksummed(out)
}

fn checksummed(mut bytes: Vec<u8>) -> Vec<u8> {
    let body = bytes.len() - 8;
    let sum = Sha256::digest(&bytes[..body]);
    bytes[body..].copy_from_slice(&sum[..8]);
    bytes
}

#[test]
fn foreign_truncated_corrupted_and_crafted_states_are_refused() {
    let puma_plant = Unpacked::export_default_robot(UnitKind::Manipulator, "state-puma");
    let ur5_plant = ur5(UnitKind::Manipulator, "state-ur5");
    let (a, b) = (
        puma_plant.instantiate("state-puma"),
        ur5_plant.instantiate("state-ur5"),
    );
    a.initialize(0.0);
    b.initialize(0.0);
    // The PUMA's state has the UR5's shape, but not its GUID.
    let state = a.get_state();
    assert_eq!(b.set_state(state), Status::Error);
    assert_logged("state-ur5", "belongs to another FMU");
    b.reset_and_initialize();
    let bytes = a.serialize(state);
    assert_eq!(b.deserialize(&bytes).unwrap_err(), Status::Error);
    assert_logged("state-ur5", "of the FMU with GUID");
    b.reset_and_initialize();
    // Every single-bit flip of a UR5 state is refused, and so is every truncation.
    let own = b.serialize(b.get_state());
    for bit in 0..own.len() * 8 {
        let mut flipped = own.clone();
        flipped[bit / 8] ^= 1 << (bit % 8);
        assert!(
            b.deserialize(&flipped).is_err(),
            "bit {bit} of {} bytes",
            own.len()
        );
        b.reset_and_initialize();
    }
    for len in [0, 1, 8, 20, own.len() / 2, own.len() - 1] {
        assert!(b.deserialize(&own[..len]).is_err(), "{len} bytes");
        b.reset_and_initialize();
    }
    assert!(b.deserialize(&own).is_ok());
    // A crafted Trajectory state with a circle axis out of range: refused by its contents, not
    // Fatal.
    let trajectory = Unpacked::export_default_robot(UnitKind::Trajectory, "crafted");
    let t = trajectory.instantiate("crafted");
    t.initialize(0.0);
    let bytes = t.serialize(t.get_state());
    let reals = trajectory
        .variables
        .iter()
        .filter(|(n, _)| is_real(&trajectory, n))
        .count();
    let integers_at = bytes.len() - 8 - booleans(&trajectory) - 4 * integers(&trajectory);
    assert!(reals > 0);
    let axis = integer_index(&trajectory, "circle_axis1");
    for value in [0, 7, i32::MIN] {
        let crafted = with_integer(&bytes, integers_at, axis, value);
        assert_eq!(
            t.deserialize(&crafted).err(),
            Some(Status::Error),
            "circle_axis1 = {value}"
        );
        assert_logged("crafted", "circle_axis1");
        t.reset_and_initialize();
    }
    assert!(!log_of("crafted").iter().any(|(s, _)| *s == Status::Fatal));
}

/// (what is wrong, time, stop time, what the log says).
const CRAFTED_TIMES: [(&str, f64, Option<f64>, &str); 4] = [
    ("a NaN time", f64::NAN, None, "time is NaN"),
    ("an infinite time", f64::INFINITY, None, "time is inf"),
    ("a NaN stop time", 0.01, Some(f64::NAN), "stop time is NaN"),
    (
        "a stop time before the time",
        0.01,
        Some(0.005),
        "stop time is 0.005, its time 0.01",
    ),
];

const SOUND_TIMES: (f64, Option<f64>) = (0.01, Some(1.0));

/// The checksum catches corruption, not contents: every unit kind refuses a well-formed state
/// of impossible times or a NaN Real, through fmi2DeSerializeFMUstate (saying which field is
/// wrong) and fmi3DeserializeFMUState, and accepts the same state re-checksummed with sound ones.
#[test]
fn every_unit_refuses_crafted_times_and_nan_reals_in_fmi2_and_fmi3() {
    for kind in UnitKind::ALL {
        let fmu = Unpacked::export_default_robot(kind, "crafted-times");
        let slave = fmu.instantiate(&format!("crafted-times-{kind}"));
        slave.initialize(0.0);
        for k in 0..10 {
            assert!(slave.step(k as f64 * 1e-3, 1e-3) <= Status::Warning, "{kind}");
        }
        let bytes = slave.serialize(slave.get_state());
        let sound = with_times(&bytes, SOUND_TIMES.0, SOUND_TIMES.1);
        assert!(
            slave.deserialize(&sound).is_ok(),
            "{kind}: {:?}",
            log_of(&slave.name)
        );
        let last_line = || {
            log_of(&slave.name)
                .pop()
                .map(|(_, line)| line)
                .unwrap_or_default()
        };
        for (what, time, stop, logged) in CRAFTED_TIMES {
            let refused = slave.deserialize(&with_times(&bytes, time, stop));
            assert_eq!(
                refused.err(),
                Some(Status::Error),
                "{kind}, fmi2: {what} accepted"
            );
            assert!(
                last_line().contains(logged),
                "{kind}, fmi2, {what}: {}",
                last_line()
            );
        }
        let reals_at = time_at(&bytes) - 1 - 3 * 4;
        let reals = u32::from_le_bytes(bytes[reals_at..reals_at + 4].try_into().unwrap()) as usize;
        for k in [0, reals / 2, reals - 1] {
            let refused = slave.deserialize(&with_nan_real(&bytes, k));
            assert_eq!(
                refused.err(),
                Some(Status::Error),
                "{kind}: a NaN Real {k} accepted"
            );
            assert!(last_line().contains("= NaN"), "{kind}: {}", last_line());
        }

        let fmi3 = with_fmi3(fmu).instantiate_in_process();
        let cases = CRAFTED_TIMES
            .iter()
            .map(|&(what, time, stop, _)| (what, time, stop, Status::Error));
        for (what, time, stop, expected) in
            cases.chain([("sound times", SOUND_TIMES.0, SOUND_TIMES.1, Status::Ok)])
        {
            let bytes = with_times(&bytes, time, stop);
            let mut state: *mut std::ffi::c_void = std::ptr::null_mut();
            // SAFETY: the bytes and a fresh slot of the instance's.
            let status = unsafe {
                robofmu::fmi3::fmi3DeserializeFMUState(fmi3.c, bytes.as_ptr(), bytes.len(), &mut state)
            };
            assert_eq!(status, expected, "{kind}, fmi3: {what}");
            // SAFETY: a state of this instance, or null.
            unsafe { robofmu::fmi3::fmi3FreeFMUState(fmi3.c, &mut state) };
        }
    }
}

fn description(fmu: &Unpacked) -> String {
    std::fs::read_to_string(fmu.dir.join("modelDescription.xml")).unwrap()
}

/// The variable's element in modelDescription.xml.
fn element<'a>(xml: &'a str, name: &str) -> &'a str {
    let at = xml
        .find(&format!("name=\"{name}\""))
        .unwrap_or_else(|| panic!("no {name}"));
    let end = at + xml[at..].find("</ScalarVariable>").unwrap();
    &xml[at..end]
}

fn is_real(fmu: &Unpacked, name: &str) -> bool {
    element(&description(fmu), name).contains("<Real")
}

fn integers(fmu: &Unpacked) -> usize {
    description(fmu).matches("<Integer").count()
}

fn booleans(fmu: &Unpacked) -> usize {
    description(fmu).matches("<Boolean").count()
}

/// The value reference of an Integer variable: its index in the integer store.
fn integer_index(fmu: &Unpacked, name: &str) -> usize {
    fmu.vr(name) as usize
}

#[test]
fn errors_stick_until_reset() {
    let drive = Unpacked::export_default_robot(UnitKind::PiDrive, "sticky");
    let slave = drive.instantiate("sticky");
    slave.initialize(0.0);
    assert_eq!(slave.set(&[drive.vr("xi[6]")], &[1.0]), Status::Error);
    assert_eq!(slave.step(0.0, 1e-3), Status::Error);
    slave.reset_and_initialize();
    assert_eq!(slave.step(0.0, 1e-3), Status::Ok);
}

#[test]
fn a_urdf_whose_root_is_not_robot_is_refused() {
    let text = std::fs::read_to_string(repo_path("robots/cicese_2dof.urdf"))
        .unwrap()
        .replace("<robot", "<rabot")
        .replace("</robot>", "</rabot>");
    let e = Robot::from_urdf_str(&text, None).unwrap_err().to_string();
    assert!(e.contains("root element is <rabot>"), "{e}");
}

#[test]
fn the_urdf_regression_corpus_loads_or_is_refused_as_it_should() {
    let dir = repo_path("tests/fuzz/urdf");
    let load = |name: &str| Robot::from_urdf_file(format!("{dir}/{name}"), None);
    let robot = load("infinite_limits.urdf").unwrap();
    assert!(!robot.joints[0].limits.has_position_limits());
    let e = load("overflowing_inertia.urdf").unwrap_err().to_string();
    assert!(e.contains("ixz = 1e308 is outside the physical range"), "{e}");
    let e = load("root_not_robot.urdf").unwrap_err().to_string();
    assert!(e.contains("root element is <rabot>"), "{e}");
}

fn instantiate_fails(fmu: &Unpacked, name: &str) -> bool {
    let callbacks = common::fmu::callbacks();
    let (name_c, guid, uri) = (
        std::ffi::CString::new(name).unwrap(),
        std::ffi::CString::new(fmu.guid.clone()).unwrap(),
        std::ffi::CString::new(fmu.resource_uri()).unwrap(),
    );
    // SAFETY: valid strings and callbacks.
    let c = unsafe {
        robofmu::fmi2::fmi2Instantiate(name_c.as_ptr(), 1, guid.as_ptr(), uri.as_ptr(), &callbacks, 0, 1)
    };
    c.is_null()
}

#[test]
fn resources_of_another_robot_or_unit_are_refused_naming_the_file() {
    let fmu = ur5(UnitKind::Manipulator, "swapped-urdf");
    let puma_urdf = robofmu::model::DEFAULT_ROBOT_URDF;
    std::fs::write(fmu.dir.join("resources/robot.urdf"), puma_urdf).unwrap();
    assert!(instantiate_fails(&fmu, "swapped-urdf"));
    assert_logged("swapped-urdf", "resources/robot.urdf does not belong to this FMU");

    let fmu = ur5(UnitKind::Manipulator, "swapped-unit");
    let settings = fmu.dir.join("resources/export.json");
    let text = std::fs::read_to_string(&settings).unwrap();
    std::fs::write(
        &settings,
        text.replacen(r#""unit": "Manipulator""#, r#""unit": "Rmrc""#, 1),
    )
    .unwrap();
    assert!(instantiate_fails(&fmu, "swapped-unit"));
    assert_logged(
        "swapped-unit",
        "resources/export.json does not belong to this FMU",
    );
}

/// A table trajectory's samples are checked when the FMU loads them from export.json
/// (the GUID check comes after, so the message says what is wrong with them), and
/// shape 3 on an FMU exported without a table is refused at initialization.
#[test]
fn a_bad_table_in_the_resources_and_a_missing_table_are_refused() {
    let path = repo_path("robots/ur5.urdf");
    let text = std::fs::read_to_string(&path).unwrap();
    let robot = Robot::load(&path, None).unwrap();
    let mut parameters = robofmu::defaults::loop_defaults(&robot, TaskSpace::Pose, None, 1e-3)
        .unwrap()
        .parameters;
    let x0 = parameters.trajectory.x0.clone();
    let points: Vec<Vec<f64>> = [0.0, 0.01, 0.02]
        .iter()
        .map(|d| x0.iter().map(|x| x + d).collect())
        .collect();
    let table = TrajectoryTable::new(&[0.0, 1.0, 2.0], &points, &[false; 6], TableEnd::Hold, "t").unwrap();
    parameters.trajectory = Trajectory::table(std::sync::Arc::new(table), 0.0);
    let fmu = Unpacked::export_with(
        &robot,
        &text,
        UnitKind::Trajectory,
        TaskSpace::Pose,
        parameters,
        "bad-table",
    );
    let settings = fmu.dir.join("resources/export.json");
    let mut json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&settings).unwrap()).unwrap();
    json["parameters"]["trajectory"]["time"][2] = serde_json::json!(1.0);
    std::fs::write(&settings, json.to_string()).unwrap();
    assert!(instantiate_fails(&fmu, "bad-table"));
    assert_logged(
        "bad-table",
        "resources/export.json is corrupt: the trajectory table: sample 3 has time 1 s",
    );

    let circle = ur5(UnitKind::Trajectory, "no-table");
    let slave = circle.instantiate("no-table");
    let (shape, table_code) = (circle.vr("shape"), robofmu::contract::signals::TABLE);
    // SAFETY: one value reference and one value.
    unsafe {
        assert_eq!(
            robofmu::fmi2::fmi2SetupExperiment(slave.c, 0, 0.0, 0.0, 0, 0.0),
            Status::Ok
        );
        assert_eq!(robofmu::fmi2::fmi2EnterInitializationMode(slave.c), Status::Ok);
        let status = robofmu::fmi2::fmi2SetInteger(slave.c, &shape, 1, &table_code);
        let exit = robofmu::fmi2::fmi2ExitInitializationMode(slave.c);
        assert!(
            status == Status::Error || exit == Status::Error,
            "{status:?} {exit:?}"
        );
    }
    assert_logged("no-table", "this FMU was exported without a table");
}
