//! `robofmu inspect` as scripts use it: JSON keys and shapes, summaries, exit codes.

mod common;

use common::cli::{assert_contains_all, robofmu, robofmu_line, stderr_of_exit};
use common::repo_path;
use serde_json::Value;
use std::process::Output;

fn inspect(args: &[&str]) -> Output {
    robofmu(&[&["inspect"], args].concat())
}

fn shape(v: &Value) -> (usize, usize) {
    let rows = v.as_array().unwrap();
    (rows.len(), rows[0].as_array().unwrap().len())
}

#[test]
fn json_has_every_quantity_with_its_shape() {
    let ur5 = repo_path("robots/ur5.urdf");
    let out = inspect(&[
        "--robot",
        &ur5,
        "--q=0.1,-0.2,0.3,0.4,0.5,0.6",
        "--qd",
        "1,1,1,1,1,1",
        "--task",
        "position",
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let json: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(json["dof"], 6);
    assert_eq!(json["joints"][0], "shoulder_pan_joint");
    assert_eq!(json["locked_joints"].as_array().unwrap().len(), 0);
    for (key, expected) in [
        ("M", (6, 6)),
        ("C", (6, 6)),
        ("J", (6, 6)),
        ("tip_pose", (4, 4)),
        ("J_task", (3, 6)),
    ] {
        assert_eq!(shape(&json[key]), expected, "{key}");
    }
    for (key, len) in [("g", 6), ("rnea", 6), ("aba", 6), ("x", 3), ("Jdot_qd", 3)] {
        assert_eq!(json[key].as_array().unwrap().len(), len, "{key}");
    }
}

#[test]
fn default_robot_is_the_puma_560() {
    let out = inspect(&[]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert_contains_all(&text, &["puma560", "6 DoF"]);
    for k in 1..=6 {
        assert!(text.contains(&format!("joint_{k}")), "{text}");
    }
}

#[test]
fn summary_reports_locked_joints() {
    let tree = repo_path("tests/data/tree_arm.urdf");
    let out = inspect(&["--robot", &tree, "--tip", "tool"]);
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("locked joints (held at 0, carried as rigid payload): side"),
        "{text}"
    );
}

#[test]
fn bad_vectors_exit_with_code_2_naming_the_option() {
    let ur5 = repo_path("robots/ur5.urdf");
    for args in [
        vec!["--robot", &ur5, "--q", "0,0,0"],
        vec!["--robot", &ur5, "--q", "0,0,0,0,0,0", "--qd", "1,2"],
        vec!["--robot", &ur5, "--q", "0,0,zero,0,0,0"],
        vec!["--robot", &ur5, "--q", "0,0,nan,0,0,0"],
        vec!["--robot", &ur5, "--q", "0,0,0,0,0,0", "--gravity", "0,-9.81"],
        vec!["--robot", &ur5, "--qd", "0,0,0,0,0,0"],
    ] {
        let out = inspect(&args);
        let stderr = String::from_utf8(out.stderr).unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        // The notes on the chain come first, then the error.
        let mut lines = stderr.lines().skip_while(|l| l.starts_with("robofmu: note: "));
        let error = lines.next().unwrap_or_default();
        let option = args[args.len() - 2];
        assert!(
            error.starts_with("robofmu: error: ") && error.contains(option),
            "{args:?}: {stderr}"
        );
        assert!(out.stdout.is_empty());
    }
}

#[test]
fn model_errors_name_the_file_and_exit_1() {
    let stderr = stderr_of_exit(inspect(&["--robot", "does/not/exist.urdf"]), 1);
    assert!(stderr.contains("does/not/exist.urdf"), "{stderr}");
    let tree = repo_path("tests/data/tree_arm.urdf");
    let stderr = stderr_of_exit(inspect(&["--robot", &tree]), 1);
    assert_contains_all(&stderr, &["--tip", "tool", "camera"]);
}

#[test]
fn clap_errors_keep_the_missing_arguments_the_usage_and_a_hint_for_negative_numbers() {
    let stderr = stderr_of_exit(robofmu_line("tune --task pose --tube 0.05"), 2);
    assert_contains_all(
        &stderr,
        &[
            "required arguments were not provided",
            "--trajectory <SPEC>",
            "Usage: robofmu tune",
        ],
    );
    let out = robofmu_line("tune --task pose --tube 0.05 --trajectory default --kp -1");
    let stderr = stderr_of_exit(out, 2);
    assert_contains_all(&stderr, &["unexpected argument '-1'", "--kp=-1"]);
}

#[test]
fn a_misspelt_tip_gets_the_closest_link_of_the_tree() {
    let ur5 = repo_path("robots/ur5.urdf");
    let stderr = stderr_of_exit(inspect(&["--robot", &ur5, "--tip", "Wrist_3_Link"]), 1);
    assert_contains_all(
        &stderr,
        &["did you mean 'wrist_3_link'?", "leaf links are: tool0"],
    );
}

#[test]
fn a_misspelt_trajectory_key_is_named_with_the_valid_ones() {
    let out = robofmu_line(
        "tune --task position --tube 0.05 --z0 0.001 \
         --trajectory shape=circle;xo=0.4,0.1,0.3;radius=0.05;period=4;axes=1,2",
    );
    let stderr = stderr_of_exit(out, 2);
    assert_contains_all(&stderr, &["unknown trajectory key 'xo'", "shape, x0, x1, radius"]);
}
