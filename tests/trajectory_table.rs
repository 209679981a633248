//! Table trajectories: the cubic spline interpolates its samples, its derivatives are
//! those of its values (central differences), it is C2 at the knots and across a
//! repeat's wrap, a held table rests at its ends, angles are unwrapped, a joint table
//! becomes the forward kinematics of its rows, and a bad file is refused with the
//! line and column at fault. (scipy's CubicSpline is the oracle in
//! tests/test_trajectory_table.py.)

use robofmu::Robot;
use robofmu::Workspace;
use robofmu::contract::{DesignFile, DesignTarget, LoopParameters};
use robofmu::control::spline::{CubicSpline, SplineEnds};
use robofmu::control::trajectory::{Shape, Trajectory};
use robofmu::control::trajectory_table::{TableEnd, TrajectoryTable, read_table};
use robofmu::defaults::loop_defaults;
use robofmu::kinematics::{TaskKinematics, TaskSpace};
use std::sync::Arc;

/// Seven unevenly timed samples of two coordinates, the last equal to the first.
fn samples() -> (Vec<f64>, Vec<f64>) {
    let time = vec![0.0, 0.4, 1.0, 1.3, 2.1, 2.5, 3.2];
    let values = vec![
        0.0, 1.0, 0.3, 0.8, 0.1, 0.2, -0.2, 0.5, 0.4, 0.9, 0.2, 1.4, 0.0, 1.0,
    ];
    (time, values)
}

fn at(spline: &CubicSpline, t: f64) -> [[f64; 2]; 3] {
    let (mut y, mut v, mut a) = ([0.0; 2], [0.0; 2], [0.0; 2]);
    spline.evaluate(t, &mut y, &mut v, &mut a);
    [y, v, a]
}

#[test]
fn the_spline_interpolates_and_its_derivatives_are_exact() {
    let (time, values) = samples();
    for ends in [SplineEnds::Clamped, SplineEnds::Periodic] {
        let spline = CubicSpline::new(time.clone(), values.clone(), 2, ends);
        for (k, &t) in time.iter().enumerate() {
            let [y, _, _] = at(&spline, t);
            for j in 0..2 {
                assert!(
                    (y[j] - values[2 * k + j]).abs() < 1e-14,
                    "{ends:?}: knot {k}: {y:?}"
                );
            }
        }
        // The segments are cubics: central differences of step 1e-4 are exact to ~1e-7.
        let h = 1e-4;
        for k in 0..60 {
            let t = 0.013 + 3.17 * k as f64 / 60.0;
            if time.iter().any(|knot| (knot - t).abs() < 2.0 * h) {
                continue;
            }
            let (before, here, after) = (at(&spline, t - h), at(&spline, t), at(&spline, t + h));
            for (d, j) in [(0, 0), (0, 1), (1, 0), (1, 1)] {
                let difference = (after[d][j] - before[d][j]) / (2.0 * h);
                let exact = here[d + 1][j];
                assert!(
                    (difference - exact).abs() < 1e-6,
                    "{ends:?} t = {t}: derivative {} of coordinate {j}: {exact} vs {difference}",
                    d + 1
                );
            }
        }
        // C2: the one-sided values at every inner knot agree.
        let e = 1e-9;
        for &knot in &time[1..time.len() - 1] {
            let (left, right) = (at(&spline, knot - e), at(&spline, knot + e));
            for d in 0..3 {
                for j in 0..2 {
                    assert!(
                        (left[d][j] - right[d][j]).abs() < 1e-6,
                        "{ends:?}: derivative {d} jumps at knot {knot}: {} vs {}",
                        left[d][j],
                        right[d][j]
                    );
                }
            }
        }
    }
}

#[test]
fn a_held_spline_rests_at_its_ends_and_a_periodic_one_repeats_c2() {
    let (time, values) = samples();
    let held = CubicSpline::new(time.clone(), values.clone(), 2, SplineEnds::Clamped);
    let [_, v_start, _] = at(&held, 0.0 + 1e-12);
    let [_, v_end, _] = at(&held, 3.2 - 1e-12);
    assert!(
        v_start.iter().chain(&v_end).all(|v| v.abs() < 1e-9),
        "end velocities {v_start:?} {v_end:?}"
    );
    for t in [-1.0, 3.2, 3.5, 10.0] {
        let [y, v, a] = at(&held, t);
        let row = if t < 0.0 { 0 } else { 6 };
        assert_eq!(y, [values[2 * row], values[2 * row + 1]], "t = {t}");
        assert_eq!((v, a), ([0.0; 2], [0.0; 2]), "t = {t}");
    }
    let periodic = CubicSpline::new(time, values, 2, SplineEnds::Periodic);
    let period = 3.2;
    for t in [0.2, 1.1, 2.9] {
        let (here, later) = (at(&periodic, t), at(&periodic, t + 2.0 * period));
        for d in 0..3 {
            for j in 0..2 {
                assert!(
                    (here[d][j] - later[d][j]).abs() < 1e-12,
                    "t = {t}: derivative {d}"
                );
            }
        }
    }
    let (before, after) = (at(&periodic, period - 1e-9), at(&periodic, period + 1e-9));
    for d in 0..3 {
        for j in 0..2 {
            assert!(
                (before[d][j] - after[d][j]).abs() < 1e-6,
                "derivative {d} jumps across the wrap"
            );
        }
    }
}

/// A yaw column crossing +-pi becomes continuous; the other angles keep their values.
#[test]
fn angles_are_unwrapped_before_fitting() {
    let time = [0.0, 1.0, 2.0, 3.0];
    let rows: Vec<Vec<f64>> = [3.0, -3.0, -2.9, 3.1]
        .iter()
        .map(|&yaw| vec![0.1, 0.2, 0.3, 0.0, 0.5, yaw])
        .collect();
    let angles = [false, false, false, true, true, true];
    let table = TrajectoryTable::new(&time, &rows, &angles, TableEnd::Hold, "yaw").unwrap();
    let yaw: Vec<f64> = (0..4).map(|k| table.spline().row(k)[5]).collect();
    let tau = std::f64::consts::TAU;
    let expected = [3.0, tau - 3.0, tau - 2.9, 3.1];
    for (got, want) in yaw.iter().zip(expected) {
        assert!(
            (got - want).abs() < 1e-12,
            "unwrapped yaw {yaw:?}, expected {expected:?}"
        );
    }
    // A repeated table must close after unwrapping: a full turn of yaw does not.
    let turn: Vec<Vec<f64>> = [0.0, 2.0, 4.0, 6.2]
        .iter()
        .map(|&yaw| vec![0.1, 0.2, 0.3, 0.0, 0.5, yaw])
        .collect();
    let e = TrajectoryTable::new(&time, &turn, &angles, TableEnd::Repeat, "turn.csv").unwrap_err();
    assert!(
        e.contains("turn.csv") && e.contains("coordinate 6") && e.contains("after unwrapping"),
        "{e}"
    );
}

fn ur5() -> Robot {
    Robot::load(concat!(env!("CARGO_MANIFEST_DIR"), "/robots/ur5.urdf"), None).unwrap()
}

/// The example joint table of a UR5 as its task coordinates: each knot is the forward
/// kinematics of its row.
#[test]
fn a_joint_table_is_the_forward_kinematics_of_its_rows() {
    let robot = ur5();
    let text = "time,q1,q2,q3,q4,q5,q6\n0,-0.68,-1.6,-1.85,-0.47,1.16,0.78\n0.5,-0.6,-1.5,-1.8,-0.5,1.2,0.8\n1.5,-0.5,-1.4,-1.9,-0.4,1.1,0.9\n";
    let file = read_table(text, "joints.csv", &robot, TaskSpace::Pose, TableEnd::Hold).unwrap();
    assert_eq!(
        file.first_joints.as_deref(),
        Some(&[-0.68, -1.6, -1.85, -0.47, 1.16, 0.78][..])
    );
    let mut ws = Workspace::new(&robot);
    let mut kinematics = TaskKinematics::new(TaskSpace::Pose, &robot);
    for (k, line) in text.lines().skip(1).enumerate() {
        let row: Vec<f64> = line.split(',').skip(1).map(|c| c.parse().unwrap()).collect();
        kinematics.compute_at_rest(&robot, &mut ws, &row).unwrap();
        let knot = file.table.spline().row(k);
        for j in 0..6 {
            let d = (knot[j] - kinematics.x[j]).rem_euclid(std::f64::consts::TAU);
            assert!(d.min(std::f64::consts::TAU - d) < 1e-12, "row {k} coordinate {j}");
        }
    }
    // The joints may be named as the URDF names them.
    let named = text.replacen(
        "q1,q2,q3,q4,q5,q6",
        "shoulder_pan_joint,shoulder_lift_joint,elbow_joint,wrist_1_joint,wrist_2_joint,wrist_3_joint",
        1,
    );
    let by_name = read_table(&named, "named.csv", &robot, TaskSpace::Pose, TableEnd::Hold).unwrap();
    assert_eq!(by_name.table, file.table);
}

#[test]
fn bad_tables_are_refused_naming_the_line_and_column() {
    let robot = ur5();
    let good = "time,x,y,z\n0,0.1,0.2,0.3\n1,0.2,0.2,0.3\n";
    assert!(read_table(good, "ok.csv", &robot, TaskSpace::Position, TableEnd::Hold).is_ok());
    let cases = [
        (
            "time,x,y\n0,1,2\n1,1,2\n",
            ["bad.csv line 1", "expected time,x,y,z"],
        ),
        (
            "t,x,y,z\n0,1,2,3\n1,1,2,3\n",
            ["bad.csv line 1, column 1", "'time'"],
        ),
        (
            "time,x,y,z\n0,1,2,3\n1,1,2\n",
            ["bad.csv line 3", "3 columns; the header has 4"],
        ),
        (
            "time,x,y,z\n0,1,2,3\n1,1,NaN,3\n",
            ["bad.csv line 3, column 3 (y)", "'NaN' is not a finite number"],
        ),
        (
            "time,x,y,z\n0,1,2,3\n1,1,x,3\n",
            ["bad.csv line 3, column 3 (y)", "'x'"],
        ),
        (
            "time,x,y,z\n0,1,2,3\n# a comment\n0,1,2,3\n",
            ["bad.csv line 4, column 1 (time)", "increase strictly"],
        ),
        ("time,x,y,z\n0,1,2,3\n", ["bad.csv: 1 samples", "at least 2"]),
        ("", ["bad.csv: empty", "header"]),
    ];
    for (text, needles) in cases {
        let e = read_table(text, "bad.csv", &robot, TaskSpace::Position, TableEnd::Hold).unwrap_err();
        for needle in needles {
            assert!(e.contains(needle), "{text:?}: '{e}' does not say '{needle}'");
        }
    }
    let e = read_table(good, "open.csv", &robot, TaskSpace::Position, TableEnd::Repeat).unwrap_err();
    assert!(
        e.contains("open.csv: 2 samples") && e.contains("at least 4"),
        "{e}"
    );
}

/// The table travels in export.json and in a design file and comes back the same.
#[test]
fn a_table_trajectory_survives_its_files() {
    let robot = ur5();
    let mut parameters = loop_defaults(&robot, TaskSpace::Position, None, 1e-3)
        .unwrap()
        .parameters;
    let (time, values) = samples();
    let points: Vec<Vec<f64>> = values.chunks(2).map(|p| vec![p[0], p[1], 0.3]).collect();
    let table = TrajectoryTable::new(&time, &points, &[false; 3], TableEnd::Repeat, "t").unwrap();
    parameters.trajectory = Trajectory::table(Arc::new(table), 0.5);
    assert!(matches!(parameters.trajectory.shape, Shape::Table(_)));
    let json = serde_json::to_string(&parameters).unwrap();
    assert_eq!(serde_json::from_str::<LoopParameters>(&json).unwrap(), parameters);
    let design = DesignFile {
        target: DesignTarget::of(&robot, "urdf", TaskSpace::Position),
        parameters: parameters.clone(),
        guarantee: None,
    };
    let text = design.to_json().to_string();
    let read = DesignFile::from_json(&text, robot.dof(), 3).unwrap();
    assert_eq!(read.parameters, parameters);
    let without = text.replace("\"table\":", "\"tables\":");
    let e = DesignFile::from_json(&without, robot.dof(), 3).unwrap_err();
    assert!(e.contains("tables"), "{e}");
}
