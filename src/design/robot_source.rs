//! Which robot a design is for: a URDF (or the embedded PUMA 560), a tip link, and the
//! drive trains from a drive file (given, beside the URDF, or the shipped one that fits),
//! the URDF's own `<dynamics>`, or none.

use crate::Robot;
use crate::bounded_file::read_text;
use crate::model::input_limits::{MAX_INPUT_FILE_BYTES, MAX_URDF_BYTES};
use crate::model::{DEFAULT_ROBOT_DRIVES, DEFAULT_ROBOT_URDF, drive_file_beside};
use std::path::{Path, PathBuf};

/// `--drives none`: rigid joints without motor or friction.
const RIGID_DRIVES: &str = "none";
/// `--drives auto`: the shipped drive file for the URDF's robot name and chain joints.
pub const AUTO_DRIVES: &str = "auto";

/// Where the robot comes from.
#[derive(Clone, Debug, Default)]
pub struct RobotSource {
    /// The URDF file [None: the embedded PUMA 560].
    pub urdf: Option<PathBuf>,
    /// The chain's tip link [None: the only leaf link].
    pub tip: Option<String>,
    /// A drive file, `none` for rigid joints, or `auto` for the shipped drive file that
    /// fits [None: `<urdf stem>.drives.toml` beside the URDF if there is one, else the
    /// URDF's `<dynamics>`; the embedded robot's own].
    pub drives: Option<PathBuf>,
}

/// A loaded robot, the URDF text it came from and where its drive trains came from.
pub struct LoadedRobot {
    pub robot: Robot,
    pub urdf_text: String,
    /// The drive file read, for the user ("none: the URDF's joints" when none).
    pub drives: String,
    /// What the user should know about the chain: a default tip past the gripper.
    pub notes: Vec<String>,
    /// What the user should know about the default drive gains: joints without motor
    /// inertia. Only for commands that compute gains.
    pub gain_notes: Vec<String>,
}

/// Where the drive trains came from, for the note on joints without motor inertia.
enum DriveOrigin {
    /// `--drives none`: rigid by choice.
    Rigid,
    /// The URDF alone; `auto_tried` when `--drives auto` found no shipped file.
    Urdf { auto_tried: bool },
    /// A drive file, given or found.
    File,
}

/// Names of gripper and finger joints and links.
const END_EFFECTOR_WORDS: [&str; 4] = ["gripper", "finger", "jaw", "hand"];

/// When the default tip (the only leaf) puts a gripper or finger joint on the chain:
/// says so, gives the chain and names the link before it, the flange.
fn end_effector_note(robot: &Robot) -> Option<String> {
    let links_of = |k: usize| {
        robot
            .links
            .iter()
            .filter(move |l| l.joint == Some(k))
            .map(|l| l.name.as_str())
    };
    let is_end_effector = |name: &str| {
        let name = name.to_lowercase();
        END_EFFECTOR_WORDS.iter().any(|w| name.contains(w))
    };
    let first = robot
        .joints
        .iter()
        .enumerate()
        .position(|(k, j)| is_end_effector(&j.name) || links_of(k).next().is_some_and(is_end_effector))?;
    let chain: Vec<String> = robot
        .joints
        .iter()
        .enumerate()
        .map(|(k, j)| format!("{} ({})", j.name, links_of(k).next().unwrap_or("?")))
        .collect();
    let flange = match first {
        0 => robot.root_link.as_str(),
        k => links_of(k - 1).next().unwrap_or(robot.root_link.as_str()),
    };
    Some(format!(
        "the default tip '{}' (the only leaf link) puts joint '{}', a gripper or finger joint by its name, on the {}-joint chain {} -> {}; for the arm alone give --tip {flange}",
        robot.tip_link,
        robot.joints[first].name,
        robot.dof(),
        robot.root_link,
        chain.join(" -> "),
    ))
}

/// When joints have no motor inertia (armature 0) and the drive trains are not rigid by
/// choice: names them, says why that matters for the default gains, and what adds it.
fn motor_inertia_note(robot: &Robot, origin: &DriveOrigin) -> Option<String> {
    let bare: Vec<_> = robot.joints.iter().filter(|j| j.drive.armature == 0.0).collect();
    let advice = match origin {
        DriveOrigin::Rigid => return None,
        _ if bare.is_empty() => return None,
        DriveOrigin::Urdf { auto_tried: false } => {
            "--drives auto finds a shipped drive file by robot name and chain joints, or give one with --drives FILE"
        }
        DriveOrigin::Urdf { auto_tried: true } => "give a drive file with --drives FILE",
        DriveOrigin::File => "a drive file with their rotor_inertia or armature adds it",
    };
    let joints = if bare.len() == robot.dof() {
        "every joint".to_owned()
    } else {
        bare.iter()
            .map(|j| j.name.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    };
    let friction = if bare
        .iter()
        .any(|j| j.drive.viscous > 0.0 || j.drive.coulomb > 0.0)
    {
        " and the joints' friction dominates them"
    } else {
        ""
    };
    Some(format!(
        "no motor inertia (armature 0) at {joints}: the inertia there is only the links' (tiny at the wrist), so the default drive gains are small{friction}; {advice}"
    ))
}

impl RobotSource {
    pub fn load(&self) -> Result<LoadedRobot, String> {
        let tip = self.tip.as_deref();
        let (mut robot, urdf_text, beside) = match &self.urdf {
            Some(path) => {
                let text = read_text(path, MAX_URDF_BYTES).map_err(|e| e.to_string())?;
                let robot =
                    Robot::from_urdf_str(&text, tip).map_err(|e| format!("{}: {e}", path.display()))?;
                (robot, text, Some(drive_file_beside(path)))
            }
            None => {
                let robot = Robot::from_urdf_str(DEFAULT_ROBOT_URDF, tip)
                    .map_err(|e| format!("embedded PUMA 560: {e}"))?;
                (robot, DEFAULT_ROBOT_URDF.to_owned(), None)
            }
        };
        let mut notes = Vec::new();
        if tip.is_none() {
            notes.extend(end_effector_note(&robot));
        }
        let (drives, origin) = match (&self.drives, beside) {
            (Some(file), _) if file == Path::new(RIGID_DRIVES) => {
                robot.make_rigid();
                (
                    "none (--drives none): rigid joints, no motor inertia or friction".to_owned(),
                    DriveOrigin::Rigid,
                )
            }
            (Some(file), _) if file == Path::new(AUTO_DRIVES) => apply_shipped_drive_file(&mut robot)?,
            (Some(file), _) => (apply_drive_file(&mut robot, file)?, DriveOrigin::File),
            (None, Some(file)) if file.exists() => (apply_drive_file(&mut robot, &file)?, DriveOrigin::File),
            (None, Some(file)) => (
                format!(
                    "the URDF alone (no {} beside it): its <dynamics> friction, no motor inertia",
                    file.file_name().unwrap_or_default().to_string_lossy()
                ),
                DriveOrigin::Urdf { auto_tried: false },
            ),
            (None, None) => {
                robot
                    .apply_drive_file(DEFAULT_ROBOT_DRIVES)
                    .map_err(|e| format!("embedded PUMA 560 drive file: {e}"))?;
                (
                    "embedded (robots/puma560.drives.toml)".to_owned(),
                    DriveOrigin::File,
                )
            }
        };
        Ok(LoadedRobot {
            gain_notes: motor_inertia_note(&robot, &origin).into_iter().collect(),
            robot,
            urdf_text,
            drives,
            notes,
        })
    }
}

fn apply_drive_file(robot: &mut Robot, file: &Path) -> Result<String, String> {
    let text = read_text(file, MAX_INPUT_FILE_BYTES).map_err(|e| format!("drive file {e}"))?;
    robot
        .apply_drive_file(&text)
        .map_err(|e| format!("drive file {}: {e}", file.display()))?;
    Ok(file.display().to_string())
}

/// `--drives auto`: the shipped drive file that fits, or the URDF alone, saying which and why.
fn apply_shipped_drive_file(robot: &mut Robot) -> Result<(String, DriveOrigin), String> {
    let choice = robot.shipped_drive_file();
    match choice.file {
        Some(file) => {
            robot
                .apply_drive_file(file.text)
                .map_err(|e| format!("shipped drive file {}: {e}", file.path))?;
            Ok((
                format!("auto: {} ({})", file.path, choice.reason),
                DriveOrigin::File,
            ))
        }
        None => Ok((
            format!(
                "auto: {}; the URDF alone: its <dynamics> friction, no motor inertia",
                choice.reason
            ),
            DriveOrigin::Urdf { auto_tried: true },
        )),
    }
}
