//! The drive files shipped in the binary (`robots/drives/`, and the PUMA 560's), and the
//! choice of the one that fits a robot: the file for the URDF's `<robot name>` whose
//! joint tables name exactly the chain's moving joints, no more and no fewer. Arms of
//! one family share joint names (the UR5's and the UR10's are the same), so the joints
//! alone cannot tell which file is meant, and a name alone does not say the chain is
//! the arm the file describes (a default tip past the gripper adds a finger joint).

use super::drive_file::drive_file_joints;
use super::{DEFAULT_ROBOT_DRIVES, Robot};

/// A drive file shipped in the binary and the robot it is for.
#[derive(Debug)]
pub struct ShippedDriveFile {
    /// Where it lives in the repository, for the user.
    pub path: &'static str,
    /// The URDF `<robot name>` it is for.
    pub robot: &'static str,
    pub text: &'static str,
}

/// The drive file `robots/drives/<stem>.drives.toml`, for the URDF robot name `robot`.
macro_rules! in_robots_drives {
    ($stem:literal, $robot:literal) => {
        ShippedDriveFile {
            path: concat!("robots/drives/", $stem, ".drives.toml"),
            robot: $robot,
            text: include_str!(concat!("../../robots/drives/", $stem, ".drives.toml")),
        }
    };
}

/// Every shipped drive file; robots/README.md gives the source of every number.
pub const SHIPPED_DRIVE_FILES: [ShippedDriveFile; 6] = [
    ShippedDriveFile {
        path: "robots/puma560.drives.toml",
        robot: "puma560",
        text: DEFAULT_ROBOT_DRIVES,
    },
    in_robots_drives!("ur5_robot", "ur5"),
    in_robots_drives!("ur10_robot", "ur10"),
    in_robots_drives!("panda", "panda"),
    in_robots_drives!("kinova", "kinova"),
    in_robots_drives!("xarm7", "UF_ROBOT"),
];

/// The shipped drive file chosen for a robot, or none, and why.
#[derive(Debug)]
pub struct DriveFileChoice {
    pub file: Option<&'static ShippedDriveFile>,
    /// For the user: what matched, or what every file lacked.
    pub reason: String,
}

/// How one shipped file's joint tables differ from the chain's moving joints.
struct JointDifference {
    /// Chain joints the file has no table for.
    missing: Vec<String>,
    /// Tables for joints that are not on the chain.
    extra: Vec<String>,
}

impl JointDifference {
    fn of(file: &ShippedDriveFile, chain: &[&str]) -> JointDifference {
        let tables = drive_file_joints(file.text)
            .unwrap_or_else(|e| panic!("{}, shipped in the binary, does not parse: {e}", file.path));
        JointDifference {
            missing: chain
                .iter()
                .filter(|joint| !tables.iter().any(|t| t == *joint))
                .map(|joint| joint.to_string())
                .collect(),
            extra: tables
                .into_iter()
                .filter(|t| !chain.contains(&t.as_str()))
                .collect(),
        }
    }

    fn is_none(&self) -> bool {
        self.missing.is_empty() && self.extra.is_empty()
    }

    fn describe(&self) -> String {
        let mut parts = Vec::new();
        if !self.missing.is_empty() {
            parts.push(format!("it has no table for {}", self.missing.join(", ")));
        }
        if !self.extra.is_empty() {
            parts.push(format!("its {} are not on the chain", self.extra.join(", ")));
        }
        parts.join(" and ")
    }
}

impl Robot {
    /// The shipped drive file for this robot's name and chain, if one fits.
    pub fn shipped_drive_file(&self) -> DriveFileChoice {
        let chain: Vec<&str> = self.joints.iter().map(|j| j.name.as_str()).collect();
        let named: Vec<&'static ShippedDriveFile> = SHIPPED_DRIVE_FILES
            .iter()
            .filter(|file| file.robot == self.name)
            .collect();
        for file in &named {
            if JointDifference::of(file, &chain).is_none() {
                return DriveFileChoice {
                    file: Some(file),
                    reason: format!(
                        "matched robot name '{}' and its {} joints",
                        self.name,
                        chain.len()
                    ),
                };
            }
        }
        let why = match named.first() {
            Some(file) => format!(
                "{} is for robot '{}', but {} (is --tip the arm's flange?)",
                file.path,
                self.name,
                JointDifference::of(file, &chain).describe()
            ),
            None => {
                let same_joints: Vec<String> = SHIPPED_DRIVE_FILES
                    .iter()
                    .filter(|file| JointDifference::of(file, &chain).is_none())
                    .map(|file| format!("{} (robot '{}')", file.path, file.robot))
                    .collect();
                let tried: Vec<String> = SHIPPED_DRIVE_FILES
                    .iter()
                    .map(|file| format!("'{}'", file.robot))
                    .collect();
                if same_joints.is_empty() {
                    format!(
                        "none is for robot '{}' (the shipped files are for {})",
                        self.name,
                        tried.join(", ")
                    )
                } else {
                    format!(
                        "none is for robot '{}'; the chain's joints are those of {}, shipped for another robot name",
                        self.name,
                        same_joints.join(" and ")
                    )
                }
            }
        };
        DriveFileChoice {
            file: None,
            reason: format!("no shipped drive file fits: {why}"),
        }
    }
}
