//! The drive files shipped in the binary: each parses and applies to the URDF it is for,
//! `--drives auto` picks it for that URDF's robot name and chain (and the file's values
//! reach the joints), and picks none when the name or the joints differ, saying why.

mod common;

use common::{example_robot_data, repo_path};
use robofmu::Robot;
use robofmu::design::{AUTO_DRIVES, LoadedRobot, RobotSource};
use robofmu::model::SHIPPED_DRIVE_FILES;
use std::path::PathBuf;

/// Each shipped file's URDF and the arm's tip: (file, URDF, tip).
fn shipped_with_their_urdfs() -> Vec<(&'static str, PathBuf, Option<&'static str>)> {
    vec![
        (
            "robots/puma560.drives.toml",
            repo_path("robots/puma560.urdf").into(),
            None,
        ),
        (
            "robots/drives/ur5_robot.drives.toml",
            example_robot_data("ur_description/urdf/ur5_robot.urdf"),
            Some("tool0"),
        ),
        (
            "robots/drives/ur10_robot.drives.toml",
            example_robot_data("ur_description/urdf/ur10_robot.urdf"),
            Some("tool0"),
        ),
        (
            "robots/drives/panda.drives.toml",
            example_robot_data("panda_description/urdf/panda.urdf"),
            Some("panda_link8"),
        ),
        (
            "robots/drives/kinova.drives.toml",
            example_robot_data("kinova_description/robots/kinova.urdf"),
            Some("j2s6s200_end_effector"),
        ),
        (
            "robots/drives/xarm7.drives.toml",
            example_robot_data("xarm_description/urdf/xarm7.urdf"),
            Some("link_eef"),
        ),
    ]
}

fn load(urdf: PathBuf, tip: Option<&str>, drives: Option<&str>) -> LoadedRobot {
    RobotSource {
        urdf: Some(urdf),
        tip: tip.map(str::to_owned),
        drives: drives.map(PathBuf::from),
    }
    .load()
    .unwrap()
}

/// A joint table's value, as the file on disk gives it.
fn value(file: &toml::Table, joint: &str, field: &str) -> f64 {
    file[joint][field]
        .as_float()
        .unwrap_or_else(|| panic!("[{joint}] {field} is not a float"))
}

#[test]
fn every_shipped_drive_file_is_embedded_and_applies_to_its_urdf() {
    let shipped = shipped_with_their_urdfs();
    assert_eq!(shipped.len(), SHIPPED_DRIVE_FILES.len());
    for file in &SHIPPED_DRIVE_FILES {
        assert_eq!(
            file.text,
            std::fs::read_to_string(repo_path(file.path)).unwrap(),
            "{}",
            file.path
        );
        let (_, urdf, tip) = shipped
            .iter()
            .find(|(path, ..)| *path == file.path)
            .unwrap_or_else(|| panic!("{} has no URDF in this test", file.path));
        let mut robot = Robot::load(urdf, *tip).unwrap();
        assert_eq!(robot.name, file.robot, "{}", file.path);
        robot
            .apply_drive_file(file.text)
            .unwrap_or_else(|e| panic!("{}: {e}", file.path));
    }
}

#[test]
fn auto_picks_the_shipped_file_for_each_arm_and_applies_its_values() {
    let mut arms = shipped_with_their_urdfs();
    // The shipped UR5 shares example-robot-data's robot name and joint names.
    arms.push((
        "robots/drives/ur5_robot.drives.toml",
        repo_path("robots/ur5.urdf").into(),
        None,
    ));
    for (path, urdf, tip) in arms {
        let loaded = load(urdf, tip, Some(AUTO_DRIVES));
        let robot = &loaded.robot;
        assert_eq!(
            loaded.drives,
            format!(
                "auto: {path} (matched robot name '{}' and its {} joints)",
                robot.name,
                robot.dof()
            )
        );
        let file: toml::Table = std::fs::read_to_string(repo_path(path)).unwrap().parse().unwrap();
        for joint in &robot.joints {
            let field = |name| value(&file, &joint.name, name);
            if file[&joint.name].get("armature").is_some() {
                assert_eq!(joint.drive.armature, field("armature"), "{path} {}", joint.name);
            }
            if file[&joint.name].get("torque_limit").is_some() {
                assert_eq!(
                    joint.drive.torque_limit,
                    field("torque_limit"),
                    "{path} {}",
                    joint.name
                );
            }
        }
    }
}

#[test]
fn auto_values_reach_the_joints_of_the_arms_from_menagerie_and_the_manufacturers() {
    let ur10 = load(
        example_robot_data("ur_description/urdf/ur10_robot.urdf"),
        Some("tool0"),
        Some(AUTO_DRIVES),
    );
    let armature: Vec<f64> = ur10.robot.joints.iter().map(|j| j.drive.armature).collect();
    let limits: Vec<f64> = ur10.robot.joints.iter().map(|j| j.drive.torque_limit).collect();
    assert_eq!(armature, [0.1; 6]);
    // UR's published 56 N m wrists replace the URDF's 54.
    assert_eq!(limits, [330.0, 330.0, 150.0, 56.0, 56.0, 56.0]);
}

#[test]
fn auto_finds_nothing_for_a_robot_no_shipped_file_is_for_and_says_so() {
    let loaded = load(
        repo_path("robots/cicese_2dof.urdf").into(),
        None,
        Some(AUTO_DRIVES),
    );
    assert!(
        loaded.drives.starts_with(
            "auto: no shipped drive file fits: none is for robot 'cicese_2dof' (the shipped files are for 'puma560', 'ur5'"
        ),
        "{}",
        loaded.drives
    );
    assert!(
        loaded
            .drives
            .ends_with("; the URDF alone: its <dynamics> friction, no motor inertia")
    );
    assert!(loaded.robot.joints.iter().all(|j| j.drive.armature == 0.0));
    assert_eq!(
        loaded.gain_notes,
        [
            "no motor inertia (armature 0) at every joint: the inertia there is only the links' (tiny at the wrist), so the default drive gains are small; give a drive file with --drives FILE"
        ]
    );
}

#[test]
fn the_file_for_the_robot_is_not_picked_when_its_joints_are_not_the_chains() {
    // The default-like tip past the gripper puts a finger joint on the chain.
    let fingers = load(
        example_robot_data("panda_description/urdf/panda.urdf"),
        Some("panda_leftfinger"),
        Some(AUTO_DRIVES),
    );
    assert!(
        fingers.drives.contains(
            "robots/drives/panda.drives.toml is for robot 'panda', but it has no table for panda_finger_joint1 (is --tip the arm's flange?)"
        ),
        "{}",
        fingers.drives
    );
    assert!(fingers.robot.joints.iter().all(|j| j.drive.armature == 0.0));
    // A chain short of the wrist: the file's last table names a joint off the chain.
    let short = load(
        repo_path("robots/ur5.urdf").into(),
        Some("wrist_2_link"),
        Some(AUTO_DRIVES),
    );
    assert!(
        short
            .drives
            .contains("but its wrist_3_joint are not on the chain"),
        "{}",
        short.drives
    );
}

#[test]
fn the_joints_alone_do_not_pick_a_file_for_another_robot_name() {
    let text = std::fs::read_to_string(repo_path("robots/ur5.urdf"))
        .unwrap()
        .replace("<robot name=\"ur5\">", "<robot name=\"ur5e\">");
    let dir = std::env::temp_dir().join(format!("robofmu_shipped_drives_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let urdf = dir.join("ur5e.urdf");
    std::fs::write(&urdf, text).unwrap();
    let loaded = load(urdf, None, Some(AUTO_DRIVES));
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(
        loaded.drives.contains(
            "none is for robot 'ur5e'; the chain's joints are those of robots/drives/ur5_robot.drives.toml (robot 'ur5') and robots/drives/ur10_robot.drives.toml (robot 'ur10'), shipped for another robot name"
        ),
        "{}",
        loaded.drives
    );
}

#[test]
fn the_urdf_alone_names_the_joints_without_motor_inertia_and_suggests_auto() {
    let loaded = load(repo_path("robots/cicese_2dof.urdf").into(), None, None);
    assert_eq!(loaded.gain_notes.len(), 1);
    assert!(
        loaded.gain_notes[0].contains("--drives auto"),
        "{}",
        loaded.gain_notes[0]
    );
    // A drive file that gives armature for some joints: the note names only the others.
    let mut text = std::fs::read_to_string(repo_path("robots/ur5.drives.toml")).unwrap();
    text = text.replacen("armature = 0.0      # not published", "armature = 0.5", 1);
    let dir = std::env::temp_dir().join(format!("robofmu_bare_joints_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let drives = dir.join("ur5.drives.toml");
    std::fs::write(&drives, text).unwrap();
    let loaded = load(
        repo_path("robots/ur5.urdf").into(),
        None,
        Some(drives.to_str().unwrap()),
    );
    std::fs::remove_dir_all(&dir).unwrap();
    assert_eq!(loaded.gain_notes.len(), 1);
    assert!(
        loaded.gain_notes[0].starts_with(
            "no motor inertia (armature 0) at shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint:"
        ),
        "{}",
        loaded.gain_notes[0]
    );
    // Rigid by choice: no note.
    let rigid = load(repo_path("robots/ur5.urdf").into(), None, Some("none"));
    assert!(rigid.gain_notes.is_empty());
}
