//! The settings an exported FMU carries in `resources/export.json`: which unit the
//! shared library is, for which robot chain, drive trains and task, and the loop
//! parameters its start values come from. Together with the URDF they determine the
//! whole modelDescription.xml, and the GUID is a hash of all three.

use super::loop_parameters::LoopParameters;
use super::unit_kind::UnitKind;
use crate::kinematics::TaskSpace;
use crate::model::{DriveTrain, Robot};
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

pub const SETTINGS_FILE: &str = "export.json";
pub const URDF_FILE: &str = "robot.urdf";

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ExportSettings {
    pub unit: UnitKind,
    /// The export's name: the FMUs are `<name>_<Unit>`.
    pub name: String,
    pub robot: String,
    pub tip: String,
    /// Task space name, as `robofmu inspect --task` takes it.
    pub task: String,
    /// SHA-256 of `robot.urdf`, hex.
    pub urdf_sha256: String,
    /// Every chain joint's drive train (the URDF's, completed by a drive file).
    pub drives: Vec<DriveTrain>,
    pub parameters: LoopParameters,
    /// The GUID of the modelDescription.xml this resource set belongs to.
    pub guid: String,
    pub robofmu_version: String,
}

impl ExportSettings {
    /// The settings of `unit` of an export named `name` (the GUID is filled in when
    /// the FMU is written).
    pub fn new(
        unit: UnitKind,
        name: &str,
        robot: &Robot,
        urdf_text: &str,
        task: TaskSpace,
        parameters: LoopParameters,
    ) -> Self {
        ExportSettings {
            unit,
            name: name.to_owned(),
            robot: robot.name.clone(),
            tip: robot.tip_link.clone(),
            task: task.to_string(),
            urdf_sha256: sha256_hex(urdf_text.as_bytes()),
            drives: robot.drives(),
            parameters,
            guid: String::new(),
            robofmu_version: env!("CARGO_PKG_VERSION").into(),
        }
    }

    /// `<name>_<Unit>`: the FMU's modelIdentifier and file name.
    pub fn model_identifier(&self) -> String {
        format!("{}_{}", self.name, self.unit)
    }
}

/// The SHA-256 of drive trains, through their JSON form.
pub fn drives_sha256(drives: &[DriveTrain]) -> String {
    sha256_hex(&serde_json::to_vec(drives).expect("drive trains serialize"))
}

/// Lowercase hex SHA-256.
pub fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes).iter().map(|b| format!("{b:02x}")).collect()
}

/// A name made into a C identifier: characters other than ASCII letters, digits and
/// '_' become '_', and a leading digit gets a '_' in front.
pub fn identifier(name: &str) -> String {
    let mut id: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if id.is_empty() || id.starts_with(|c: char| c.is_ascii_digit()) {
        id.insert(0, '_');
    }
    id
}
