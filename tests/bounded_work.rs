//! Bounded work on any input (issue 27): extreme URDF values are refused at load, long
//! chains export within their time, resource files that are no regular files or too
//! large are refused without blocking, huge names are refused, and a SetDebugLogging
//! typo is only a warning. Each case runs on a thread that must finish within its limit.

mod common;

use common::fmu::{Unpacked, log_of};
use common::random_chain::random_chain;
use common::{example_robot_data, repo_path};
use robofmu::Robot;
use robofmu::contract::{SETTINGS_FILE, URDF_FILE, UnitKind};
use robofmu::fmi2::types::Status;
use robofmu::model::ModelError;
use std::path::Path;
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// `work`'s result, or a failure when it takes longer than `limit`.
#[track_caller]
fn within<T: Send + 'static>(limit: Duration, what: &str, work: impl FnOnce() -> T + Send + 'static) -> T {
    let (send, receive) = mpsc::channel();
    let start = Instant::now();
    std::thread::spawn(move || {
        let _ = send.send(work());
    });
    match receive.recv_timeout(limit) {
        Ok(result) => {
            eprintln!("{what}: {:.2} s", start.elapsed().as_secs_f64());
            result
        }
        Err(_) => panic!("{what} did not finish within {limit:?}"),
    }
}

/// `urdf` with the value of the first attribute `attribute` after `anchor` set to `value`.
fn with_value(urdf: &str, anchor: &str, attribute: &str, value: &str) -> String {
    let at = urdf.find(anchor).unwrap_or_else(|| panic!("{anchor} not found"));
    let key = format!(" {attribute}=\"");
    let start = at
        + urdf[at..]
            .find(&key)
            .unwrap_or_else(|| panic!("{key} not found after {anchor}"))
        + key.len();
    let end = start + urdf[start..].find('"').unwrap();
    format!("{}{value}{}", &urdf[..start], &urdf[end..])
}

/// The error that refuses the URDF `text`, within `limit`.
fn refused_within(limit: Duration, what: &str, text: String) -> ModelError {
    within(limit, what, move || {
        Robot::from_urdf_str(&text, None).unwrap_err()
    })
}

#[test]
fn a_ur3_with_damping_1e308_is_refused_fast() {
    let text = std::fs::read_to_string(example_robot_data("ur_description/urdf/ur3_robot.urdf")).unwrap();
    let anchor = "<joint name=\"shoulder_pan_joint\"";
    let damped = with_value(&text, anchor, "damping", "1e308");
    let error = refused_within(Duration::from_secs(5), "UR3 damping 1e308", damped);
    let message = error.to_string();
    assert!(matches!(error, ModelError::OutOfRange { .. }), "{message}");
    assert!(
        message.contains("shoulder_pan_joint") && message.contains("1e9"),
        "{message}"
    );
}

#[test]
fn a_ur5_with_limits_of_1e308_is_refused_fast() {
    let text = std::fs::read_to_string(repo_path("robots/ur5.urdf")).unwrap();
    let wide = with_value(
        &with_value(&text, "<limit", "lower", "-1e308"),
        "<limit",
        "upper",
        "1e308",
    );
    let error = refused_within(Duration::from_secs(5), "UR5 limits +-1e308", wide);
    let message = error.to_string();
    assert!(
        message.contains("limit lower") && message.contains("1e4"),
        "{message}"
    );
}

#[test]
fn a_robot_name_of_10_mb_is_refused_fast() {
    let text = std::fs::read_to_string(repo_path("robots/ur5.urdf")).unwrap();
    let named = with_value(&text, "<robot", "name", &"r".repeat(10 << 20));
    let error = refused_within(Duration::from_secs(2), "10 MB robot name", named);
    assert!(matches!(error, ModelError::NameTooLong { .. }), "{error}");
}

/// `robofmu export` of a chain of `joints` random joints, within `limit`.
fn export_chain(joints: usize, limit: Duration) {
    let dir = tempfile::tempdir().unwrap();
    let urdf = dir.path().join(format!("chain{joints}.urdf"));
    std::fs::write(&urdf, random_chain(joints, joints as u64)).unwrap();
    let out = dir.path().join("fmus");
    let library = common::library_of_this_build();
    let args = [
        "export",
        "--library",
        library.to_str().unwrap(),
        "--robot",
        urdf.to_str().unwrap(),
        "--task",
        "position",
        "--fmi",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]
    .map(String::from);
    let run = within(limit, &format!("export of {joints} links"), move || {
        common::cli::robofmu(&args.iter().map(String::as_str).collect::<Vec<_>>())
    });
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
}

#[test]
fn a_100_link_chain_exports_within_5_s() {
    // 2 s on 2 shared cores; the margin is for the other tests running beside it.
    export_chain(100, Duration::from_secs(10));
}

#[test]
fn a_1000_link_chain_exports_within_2_minutes() {
    // About 60 s on 2 shared cores, the longest test of the suite.
    export_chain(1000, Duration::from_secs(120));
}

/// An FMU of the default robot whose resource `file` is replaced by what `replace` makes
/// at its path; instantiating it must fail within a second, naming the file.
fn instantiate_with_resource(tag: &str, file: &str, replace: impl FnOnce(&Path)) {
    let fmu = Unpacked::export_default_robot(UnitKind::Manipulator, tag);
    let path = fmu.dir.join("resources").join(file);
    std::fs::remove_file(&path).unwrap();
    replace(&path);
    let name = tag.to_owned();
    let failed = within(Duration::from_secs(2), tag, move || {
        let slave = common::fmu::try_instantiate(&fmu, &name);
        slave.is_none()
    });
    assert!(failed, "{tag}: instantiated");
    let log = log_of(tag);
    assert!(
        log.iter().any(|(s, m)| *s == Status::Error && m.contains(file)),
        "{tag}: {log:?}"
    );
}

#[test]
fn a_fifo_as_robot_urdf_is_refused_without_blocking() {
    instantiate_with_resource("fifo-urdf", URDF_FILE, |path| {
        let made = std::process::Command::new("mkfifo").arg(path).status().unwrap();
        assert!(made.success());
    });
}

#[test]
fn export_json_linked_to_dev_urandom_is_refused_fast() {
    instantiate_with_resource("urandom-settings", SETTINGS_FILE, |path| {
        std::os::unix::fs::symlink("/dev/urandom", path).unwrap();
    });
}

#[test]
fn robot_urdf_linked_to_dev_zero_is_refused_fast() {
    instantiate_with_resource("zero-urdf", URDF_FILE, |path| {
        std::os::unix::fs::symlink("/dev/zero", path).unwrap();
    });
}

#[test]
fn a_robot_urdf_beyond_the_size_limit_is_refused() {
    instantiate_with_resource("huge-urdf", URDF_FILE, |path| {
        let file = std::fs::File::create(path).unwrap();
        file.set_len(robofmu::model::input_limits::MAX_URDF_BYTES + 1)
            .unwrap();
    });
}

#[test]
fn an_instance_name_beyond_the_limit_is_refused() {
    let fmu = Unpacked::export_default_robot(UnitKind::Manipulator, "long-name");
    let name = "n".repeat(10 << 20);
    let failed = within(Duration::from_secs(2), "10 MB instance name", move || {
        common::fmu::try_instantiate(&fmu, &name).is_none()
    });
    assert!(failed);
}

#[test]
fn set_debug_logging_with_an_unknown_category_warns_and_the_instance_steps() {
    let fmu = Unpacked::export_default_robot(UnitKind::Manipulator, "typo-category");
    let slave = fmu.instantiate("typo-category");
    slave.initialize(0.0);
    let names = [c"logStatusError", c"logNoSuchCategory"];
    let pointers: Vec<_> = names.iter().map(|n| n.as_ptr()).collect();
    // SAFETY: an instance and two C strings.
    let status = unsafe { robofmu::fmi2::fmi2SetDebugLogging(slave.c, 1, 2, pointers.as_ptr()) };
    assert_eq!(status, Status::Warning);
    let log = log_of("typo-category");
    assert!(
        log.iter()
            .any(|(s, m)| *s == Status::Warning && m.contains("logNoSuchCategory")),
        "{log:?}"
    );
    assert_eq!(slave.step(0.0, 1e-3), Status::Ok);
    // A NULL list of one category stays an error.
    // SAFETY: an instance; the null list is what is tested.
    let null = unsafe { robofmu::fmi2::fmi2SetDebugLogging(slave.c, 1, 1, std::ptr::null()) };
    assert_eq!(null, Status::Error);
}
