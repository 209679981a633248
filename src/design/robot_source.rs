//! Which robot a design is for: a URDF (or the embedded PUMA 560), a tip link, and the
//! drive trains from a drive file, the URDF's own `<dynamics>`, or none.

use crate::Robot;
use crate::model::{DEFAULT_ROBOT_DRIVES, DEFAULT_ROBOT_URDF, drive_file_beside};
use std::path::{Path, PathBuf};

/// Where the robot comes from.
#[derive(Clone, Debug, Default)]
pub struct RobotSource {
    /// The URDF file [None: the embedded PUMA 560].
    pub urdf: Option<PathBuf>,
    /// The chain's tip link [None: the only leaf link].
    pub tip: Option<String>,
    /// A drive file, or `none` for rigid joints [None: `<urdf stem>.drives.toml` beside the
    /// URDF if there is one, else the URDF's `<dynamics>`; the embedded robot's own].
    pub drives: Option<PathBuf>,
}

/// A loaded robot, the URDF text it came from and where its drive trains came from.
pub struct LoadedRobot {
    pub robot: Robot,
    pub urdf_text: String,
    /// The drive file read, for the user ("none: the URDF's joints" when none).
    pub drives: String,
    /// Said when the default tip puts a gripper or finger joint on the chain.
    pub note: Option<String>,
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

impl RobotSource {
    pub fn load(&self) -> Result<LoadedRobot, String> {
        let tip = self.tip.as_deref();
        let (mut robot, urdf_text, beside) = match &self.urdf {
            Some(path) => {
                let text = std::fs::read_to_string(path)
                    .map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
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
        let note = if tip.is_none() {
            end_effector_note(&robot)
        } else {
            None
        };
        let drives = match (&self.drives, beside) {
            (Some(file), _) if file == Path::new("none") => {
                robot.make_rigid();
                "none (--drives none): rigid joints, no motor inertia or friction".to_owned()
            }
            (Some(file), _) => apply_drive_file(&mut robot, file)?,
            (None, Some(file)) if file.exists() => apply_drive_file(&mut robot, &file)?,
            (None, Some(file)) => format!(
                "the URDF alone (no {} beside it): its <dynamics> friction, no motor inertia",
                file.file_name().unwrap_or_default().to_string_lossy()
            ),
            (None, None) => {
                robot
                    .apply_drive_file(DEFAULT_ROBOT_DRIVES)
                    .map_err(|e| format!("embedded PUMA 560 drive file: {e}"))?;
                "embedded (robots/puma560.drives.toml)".to_owned()
            }
        };
        Ok(LoadedRobot {
            robot,
            urdf_text,
            drives,
            note,
        })
    }
}

fn apply_drive_file(robot: &mut Robot, file: &Path) -> Result<String, String> {
    let text = std::fs::read_to_string(file)
        .map_err(|e| format!("drive file {}: cannot read: {e}", file.display()))?;
    robot
        .apply_drive_file(&text)
        .map_err(|e| format!("drive file {}: {e}", file.display()))?;
    Ok(file.display().to_string())
}
