//! The replay's data side: the run's columns matched to the joints (by index, by name, as
//! given; refused with the columns there), frames kept at most 60 per second with the
//! first and the last, the tip path as the forward kinematics of q, every visual mesh of
//! example-robot-data's UR5 and Panda found and read with its triangles, meshes over the
//! budget simplified, and the page under 5 MB for a 12 s PUMA 560 run.

mod common;

use common::example_robot_data;
use robofmu::Robot;
use robofmu::kinematics::{TaskSpace, forward_kinematics};
use robofmu::replay::{FRAME_RATE, ReplayRequest, RunTable, replay};
use robofmu::workspace::Workspace;
use serde_json::Value;
use std::f64::consts::PI;

fn puma() -> (Robot, String) {
    let text = std::fs::read_to_string(common::repo_path("robots/puma560.urdf")).unwrap();
    (Robot::from_urdf_str(&text, None).unwrap(), text)
}

/// A run of `seconds` at `step` with the columns `prefix q[i]`, `prefix tau[i]` and the
/// desired pose `Trajectory.xd[j]` (a slow sine on every joint).
fn table(robot: &Robot, seconds: f64, step: f64, prefix: &str) -> RunTable {
    let n = robot.dof();
    let mut columns = vec!["time".to_owned()];
    columns.extend((1..=n).map(|i| format!("{prefix}q[{i}]")));
    columns.extend((1..=n).map(|i| format!("{prefix}tau[{i}]")));
    columns.extend((1..=6).map(|j| format!("Trajectory.xd[{j}]")));
    let mut values = Vec::new();
    let steps = (seconds / step).round() as usize;
    for k in 0..=steps {
        let t = k as f64 * step;
        values.push(t);
        values.extend((0..n).map(|i| 0.3 * (2.0 * PI * t / 4.0 + i as f64).sin()));
        values.extend((0..n).map(|i| 10.0 * i as f64));
        values.extend([0.4, 0.1, 0.5, 0.0, 0.0, 0.0]);
    }
    RunTable { columns, values }
}

fn request<'a>(robot: &'a Robot, urdf: &'a str) -> ReplayRequest<'a> {
    ReplayRequest {
        title: "test".into(),
        robot,
        urdf_text: urdf,
        urdf_folder: None,
        mesh_folders: &[],
        task: Some(TaskSpace::Pose),
        q_columns: None,
    }
}

/// The payload of a page.
fn payload(html: &str) -> Value {
    let start = html
        .find(r#"<script id="robofmu-replay" type="application/json">"#)
        .unwrap();
    let data = &html[start..];
    let data = &data[data.find('>').unwrap() + 1..data.find("</script>").unwrap()];
    serde_json::from_str(data).unwrap()
}

#[test]
fn frames_are_at_most_sixty_per_second_with_the_first_and_the_last() {
    let (robot, urdf) = puma();
    let run = table(&robot, 2.005, 1e-3, "Manipulator.");
    let page = replay(&run, &request(&robot, &urdf)).unwrap();
    let times: Vec<f64> = payload(&page.html)["time"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t.as_f64().unwrap())
        .collect();
    assert_eq!(times.len(), page.frames);
    assert_eq!(times[0], 0.0);
    assert!(
        (times[times.len() - 1] - 2.005).abs() < 1e-12,
        "the last point is kept"
    );
    for pair in times[..times.len() - 1].windows(2) {
        let gap = pair[1] - pair[0];
        let frame = 1.0 / FRAME_RATE;
        assert!(
            (frame - 1e-9..frame + 1e-3 + 1e-9).contains(&gap),
            "a gap of {gap} s"
        );
    }
}

#[test]
fn the_tip_path_is_the_forward_kinematics_of_the_recorded_q() {
    let (robot, urdf) = puma();
    let run = table(&robot, 1.0, 1e-2, "");
    let page = payload(&replay(&run, &request(&robot, &urdf)).unwrap().html);
    let mut ws = Workspace::new(&robot);
    for (k, q) in page["q"].as_array().unwrap().iter().enumerate() {
        let q: Vec<f64> = q
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        forward_kinematics(&robot, &mut ws, &q);
        let tip = &page["tip_actual"][k];
        let desired = &page["tip_desired"][k];
        for axis in 0..3 {
            let x = ws.tip_placement.translation[axis];
            assert!(
                (tip[axis].as_f64().unwrap() - x).abs() < 1e-5,
                "frame {k} axis {axis}"
            );
            let d = [0.4, 0.1, 0.5][axis];
            assert!((desired[axis].as_f64().unwrap() - d).abs() < 1e-6);
        }
    }
    assert_eq!(page["tau"][3][2].as_f64().unwrap(), 20.0, "tau[3] of frame 3");
    assert_eq!(page["base"], "base_link");
    assert_eq!(page["joints"].as_array().unwrap().len(), 6);
}

#[test]
fn joint_columns_are_found_by_name_or_as_given_and_refused_with_the_columns_there() {
    let (robot, urdf) = puma();
    let mut run = table(&robot, 0.1, 1e-2, "Plant.");
    for (k, joint) in robot.joints.iter().enumerate() {
        run.columns[1 + k] = format!("Plant.{}", joint.name);
    }
    assert!(
        replay(&run, &request(&robot, &urdf)).is_ok(),
        "by the joints' names"
    );
    for (k, _) in robot.joints.iter().enumerate() {
        run.columns[1 + k] = format!("theta{}", k + 1);
    }
    let error = replay(&run, &request(&robot, &urdf)).err().unwrap();
    assert!(
        error.contains("no joint position columns")
            && error.contains("--q-columns")
            && error.contains("theta1"),
        "{error}"
    );
    let given: Vec<String> = (1..=6).map(|i| format!("theta{i}")).collect();
    let mut as_given = request(&robot, &urdf);
    as_given.q_columns = Some(&given);
    assert!(replay(&run, &as_given).is_ok(), "as --q-columns gives them");
    let too_few = given[..5].to_vec();
    as_given.q_columns = Some(&too_few);
    let error = replay(&run, &as_given).err().unwrap();
    assert!(
        error.contains("names 5 columns; the chain has 6 joints"),
        "{error}"
    );
    let unknown: Vec<String> = (1..=6).map(|i| format!("phi{i}")).collect();
    as_given.q_columns = Some(&unknown);
    let error = replay(&run, &as_given).err().unwrap();
    assert!(
        error.contains("no column 'phi1'") && error.contains("theta1"),
        "{error}"
    );
}

/// `robot` of example-robot-data with its meshes, as `robofmu animate --robot` reads it.
fn meshes_of(urdf: &str, tip: Option<&str>) -> (usize, Vec<String>) {
    let path = example_robot_data(urdf);
    let text = std::fs::read_to_string(&path).unwrap();
    let robot = Robot::from_urdf_str(&text, tip).unwrap();
    let mut request = request(&robot, &text);
    request.urdf_folder = path.parent();
    let run = table(&robot, 0.1, 1e-2, "");
    let page = replay(&run, &request).unwrap();
    let meshes = payload(&page.html)["meshes"].as_object().unwrap().len();
    (meshes, page.messages)
}

#[test]
fn every_visual_mesh_of_the_ur5_and_the_panda_is_found() {
    let (ur5, messages) = meshes_of("ur_description/urdf/ur5_robot.urdf", Some("tool0"));
    assert!(messages.is_empty(), "{messages:?}");
    assert_eq!(ur5, 7, "the UR5's visual meshes");
    let (panda, messages) = meshes_of("panda_description/urdf/panda.urdf", Some("panda_hand_tcp"));
    assert!(messages.is_empty(), "{messages:?}");
    assert_eq!(panda, 10, "the Panda's visual meshes");
}

#[test]
fn the_page_of_a_twelve_second_run_is_under_five_megabytes() {
    let (robot, urdf) = puma();
    let run = table(&robot, 12.0, 1e-3, "Manipulator.");
    let page = replay(&run, &request(&robot, &urdf)).unwrap();
    assert!(page.html.len() < 5_000_000, "{} bytes", page.html.len());
    // 1 ms points give frames 17 ms apart: 58.8 per second.
    assert!(
        (12 * 58..=12 * 60 + 1).contains(&page.frames),
        "{} frames",
        page.frames
    );
}
