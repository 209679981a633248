//! `robofmu bounds` and `robofmu tune` as scripts use them: JSON keys, the
//! parameter file for the FMUs, the redundant-arm caveat, and failures with the
//! condition that failed.

mod common;
mod tuning_cases;

use common::cli::{assert_contains_all, robofmu};
use robofmu::contract::{DesignFile, sha256_hex};
use robofmu::dynamics::gravity;
use robofmu::kinematics::{TaskKinematics, TaskSpace};
use robofmu::{Robot, Workspace};
use serde_json::Value;
use std::process::Output;
use tuning_cases::{CICESE_CIRCLE, PUMA_CIRCLE};

fn robot(name: &str) -> String {
    format!("{}/robots/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn cicese_args<'a>(command: &'a str, urdf: &'a str) -> Vec<&'a str> {
    vec![
        command,
        "--robot",
        urdf,
        "--task",
        "planar-xz",
        "--trajectory",
        CICESE_CIRCLE,
        "--tube",
        "0.05",
        "--q0=-0.3,-1.2",
    ]
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// The JSON a successful run printed.
#[track_caller]
fn json_of(out: &Output) -> Value {
    assert!(out.status.success(), "{}", stderr(out));
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn bounds_json_names_every_bound_and_where_it_was_found() {
    let urdf = robot("cicese_2dof.urdf");
    let mut args = cicese_args("bounds", &urdf);
    args.push("--json");
    let out = robofmu(&args);
    let json = json_of(&out);
    for key in [
        "lambda_min_M",
        "lambda_max_M",
        "kM",
        "kC",
        "kg",
        "kJ",
        "kJp",
        "kdJ",
        "kJp2_kdJ",
        "kdJp_per_joint_speed",
        "qd_max_constant",
        "xd_norm",
        "xd_dot_norm",
        "xd_ddot_norm",
    ] {
        assert!(
            json[key].as_f64().is_some_and(|v| v >= 0.0),
            "{key}: {}",
            json[key]
        );
    }
    let kjp = &json["extremes"]["kJp"];
    assert_eq!(kjp["value"], json["kJp"]);
    assert_eq!(kjp["q"].as_array().unwrap().len(), 2);
    assert!(kjp["t"].as_f64().unwrap() >= 0.0);
    assert_eq!(json["redundant"], false);

    let table = robofmu(&cicese_args("bounds", &urdf));
    let text = String::from_utf8(table.stdout).unwrap();
    assert_contains_all(&text, &["kdJp is not a constant", "at t = "]);
}

#[test]
fn tune_writes_every_quantity_and_the_fmu_parameters() {
    let urdf = robot("cicese_2dof.urdf");
    let params = std::env::temp_dir().join(format!("robofmu_tune_{}.json", std::process::id()));
    let params_arg = params.to_str().unwrap();
    let mut args = cicese_args("tune", &urdf);
    args.extend(["--z0", "0.001", "--search", "--json", "--params-out", params_arg]);
    let json = json_of(&robofmu(&args));
    for key in [
        "kM",
        "kC",
        "kg",
        "lambda_min_M",
        "lambda_max_M",
        "kJ",
        "kJp",
        "kdJ",
        "kdJp",
        "qd_max",
        "xd_norm",
        "xd_dot_norm",
        "xd_ddot_norm",
        "alpha",
        "ki_max",
        "s0",
        "s1",
        "s2",
        "lambda1_paper",
        "lambda1",
        "lambda2",
        "lambda3",
        "eps",
        "eta",
        "sigma",
        "gamma",
        "eta_prime",
        "c",
        "T",
        "Kp",
        "Ki",
        "h_max_gauss_seidel",
        "h_max_jacobi",
        "rho",
        "kp",
        "ki",
        "lambda_K",
        "theta",
        "z0",
    ] {
        assert!(json[key].is_number(), "{key} missing: {}", json[key]);
    }
    assert!(json["sigma"].as_f64() <= json["rho"].as_f64());
    assert!(json["caveat"].is_null());

    let text = std::fs::read_to_string(&params).unwrap();
    std::fs::remove_file(&params).unwrap();
    let written: Value = serde_json::from_str(&text).unwrap();
    // What the design is for.
    let urdf_text = std::fs::read_to_string(&urdf).unwrap();
    assert_eq!(written["robot"], "cicese_2dof");
    assert_eq!(written["urdf_sha256"], sha256_hex(urdf_text.as_bytes()));
    assert_eq!(written["tip"], "tip");
    assert_eq!(written["task"], "planar-xz");
    // The scalar gains of the guarantee on every joint.
    assert_eq!(written["Rmrc"]["K[1]"], json["lambda_K"]);
    assert_eq!(written["Rmrc"]["K[2]"], json["lambda_K"]);
    for unit in ["PiDrive", "DrivenManipulator"] {
        for i in 1..=2 {
            assert_eq!(written[unit][format!("kp[{i}]")], json["kp"]);
            assert_eq!(written[unit][format!("ki[{i}]")], json["ki"]);
            assert_eq!(written[unit][format!("gamma[{i}]")], json["gamma"]);
        }
    }
    let trajectory = &written["Trajectory"];
    assert_eq!(trajectory["shape"], 1);
    assert_eq!(trajectory["x0[1]"], 0.3);
    assert_eq!(trajectory["x0[2]"], -0.6);
    assert_eq!(trajectory["radius"], 0.05);
    assert_eq!(trajectory["period"], 4.0);
    assert_eq!(trajectory["circle_axis1"], 1);
    assert_eq!(trajectory["circle_axis2"], 2);
    assert_eq!(trajectory["t_start"], 0.0);
    for key in ["sigma", "c", "T", "z0"] {
        assert_eq!(written["guarantee"][key], json[key], "{key}");
    }
    // It reads back, and starts on the trajectory: x(q0) = xd(0), held against gravity.
    let design = DesignFile::from_json(&text, 2, 2).unwrap();
    let robot = Robot::from_urdf_str(&urdf_text, None).unwrap();
    let space: TaskSpace = "planar-xz".parse().unwrap();
    let mut ws = Workspace::new(&robot);
    let mut task = TaskKinematics::new(space, &robot);
    task.compute(&robot, &mut ws, &design.parameters.q0, &[0.0; 2])
        .unwrap();
    let (xd, _, _) = design.parameters.trajectory.at(0.0);
    for j in 0..2 {
        assert!(
            (task.x[j] - xd[j]).abs() < 1e-9,
            "x(q0) = {} vs xd(0) = {xd:?}",
            task.x
        );
    }
    let g = gravity(&robot, &mut ws, &design.parameters.q0).clone();
    for i in 0..2 {
        let (_, ki_total) = design.parameters.drive.totals(i);
        let held = ki_total * design.parameters.drive.xi0[i];
        assert!(
            (held - g[i]).abs() <= 1e-9 * g[i].abs().max(1.0),
            "joint {i}: Ki xi0 = {held} vs g = {}",
            g[i]
        );
    }
}

#[test]
fn tuning_a_redundant_arm_prints_the_caveat() {
    let urdf = robot("puma560.urdf");
    let out = robofmu(&[
        "tune",
        "--robot",
        &urdf,
        "--task",
        "position",
        "--trajectory",
        PUMA_CIRCLE,
        "--tube",
        "0.05",
        "--q0=0,0.3,-0.5,0,0.5,0",
        "--z0",
        "1e-4",
        "--search",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = String::from_utf8(out.stdout).unwrap();
    assert_contains_all(
        &text,
        &[
            "caveat (n > m",
            "lambda1 (paper)",
            "h (Gauss-Seidel)",
            "sigma",
            "gamma",
        ],
    );
}

/// The stage lines of a run's stderr (`robofmu: <command>: <stage> ... done in 1.2 s`),
/// checked to be all there is besides the notes and, after a failure, the error.
#[track_caller]
fn stage_lines(out: &Output, command: &str) -> Vec<String> {
    let text = stderr(out);
    let stage = format!("robofmu: {command}: ");
    let mut stages = Vec::new();
    for line in text.lines() {
        if let Some(rest) = line.strip_prefix(&stage) {
            let (_, verdict) = rest.rsplit_once(" ... ").unwrap_or_else(|| panic!("{line}"));
            let seconds = verdict
                .strip_prefix("done in ")
                .or_else(|| verdict.strip_prefix("failed after "))
                .and_then(|s| s.strip_suffix(" s"))
                .unwrap_or_else(|| panic!("{line}"));
            assert!(seconds.parse::<f64>().is_ok_and(|s| s >= 0.0), "{line}");
            stages.push(rest.to_owned());
        } else {
            assert!(
                line.starts_with("robofmu: note: ")
                    || line.starts_with("robofmu: error: ")
                    || !out.status.success(),
                "{text}"
            );
        }
    }
    stages
}

#[test]
fn long_commands_log_one_line_per_stage_when_stderr_is_not_a_terminal() {
    let urdf = robot("cicese_2dof.urdf");
    let mut bounds = cicese_args("bounds", &urdf);
    bounds.push("--json");
    let out = robofmu(&bounds);
    // stdout is the JSON alone.
    json_of(&out);
    let stages = stage_lines(&out, "bounds");
    assert_eq!(stages.len(), 2, "{stages:?}");
    assert!(
        stages[0].starts_with("bounds: sampling 4224 points, tube 0.05"),
        "{stages:?}"
    );
    assert!(
        stages[1].starts_with("bounds: local maxima from 24 starts"),
        "{stages:?}"
    );
    assert!(stages.iter().all(|s| s.contains(" ... done in ")), "{stages:?}");

    let mut tune = cicese_args("tune", &urdf);
    tune.extend(["--z0", "0.001", "--search", "--json"]);
    let out = robofmu(&tune);
    json_of(&out);
    let stages = stage_lines(&out, "tune");
    assert!(
        stages.iter().any(|s| s.starts_with("bounds: sampling")),
        "{stages:?}"
    );
    assert!(
        stages
            .iter()
            .any(|s| s.starts_with("certificate bounds: sampling")),
        "{stages:?}"
    );

    // A failure ends its stage's line before the error.
    let mut tune = cicese_args("tune", &urdf);
    tune.extend(["--z0", "0.01"]);
    let out = robofmu(&tune);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    let stages = stage_lines(&out, "tune");
    assert!(
        stages.last().is_some_and(|s| s.contains(" ... failed after ")),
        "{stages:?}"
    );
    assert!(out.stdout.is_empty());
}

#[test]
fn failures_name_the_condition() {
    let urdf = robot("cicese_2dof.urdf");
    for (extra, code, condition) in [
        (vec!["--z0", "0.001", "--kp", "1", "--K", "0.001"], 1, "(46)"),
        (vec!["--z0", "0.001", "--theta", "1.5"], 2, "(57)"),
        (vec!["--z0", "0.001", "--ki-fraction", "1"], 2, "(40)"),
        (vec!["--z0", "0.01"], 1, "no consistent design"),
        (vec!["--z0", "0.001", "--search", "--kp", "3"], 2, "--kp"),
    ] {
        let mut args = cicese_args("tune", &urdf);
        args.extend(extra.iter().copied());
        let out = robofmu(&args);
        assert_eq!(out.status.code(), Some(code), "{extra:?}: {}", stderr(&out));
        assert!(stderr(&out).contains(condition), "{extra:?}: {}", stderr(&out));
    }
}
