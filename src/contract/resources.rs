//! What an FMU's resources/ folder (export.json and robot.urdf) gives: the unit's
//! description and GUID together with its variable table, and the checks that the
//! resources belong to the FMU the importer loads.

use super::export_settings::{ExportSettings, SETTINGS_FILE, URDF_FILE, sha256_hex};
use super::model_description::model_description;
use super::model_description_fmi3::model_description_fmi3;
use super::variables::{Start, VariableTable};
use crate::kinematics::TaskSpace;
use crate::model::Robot;

/// A unit's modelDescription.xml, its GUID and the variable table it comes from.
#[derive(Clone)]
pub struct Description {
    pub xml: String,
    pub guid: String,
    pub table: VariableTable,
    /// The FMI 3.0 description of the same unit, whose instantiation token is `guid`.
    pub xml_fmi3: String,
}

impl Description {
    /// The description of the unit `settings` describe, with variable table `table`,
    /// for `robot` with the settings' drive trains and `task`. The GUID is a hash of
    /// the description, the URDF bytes and the settings, so that it changes with every
    /// resource the FMU reads; `settings.guid` is not used.
    pub fn of(
        settings: &ExportSettings,
        robot: &Robot,
        task: TaskSpace,
        urdf_text: &str,
        table: VariableTable,
    ) -> Result<Description, String> {
        for v in &table.variables {
            if let Start::Real(x) = v.start
                && v.has_start()
                && !v.accepts(x)
            {
                return Err(format!(
                    "the {} would start '{}' at {x}, which is not a value it accepts (a finite number{}): the loop parameters or the robot's drive trains are not usable",
                    settings.unit,
                    v.name,
                    if v.infinity_allowed { " or INF" } else { "" }
                ));
            }
        }
        let mut unhashed = settings.clone();
        unhashed.guid = String::new();
        let mut resources = urdf_text.as_bytes().to_vec();
        resources.push(0);
        resources.extend(serde_json::to_vec(&unhashed).expect("settings serialize"));
        let description = format!(
            "{} for robot '{}' ({} DoF, chain {} -> {}, task {task})",
            settings.unit.description(),
            robot.name,
            robot.dof(),
            robot.root_link,
            robot.tip_link
        );
        let model_identifier = settings.model_identifier();
        let (xml, guid) = model_description(&model_identifier, &description, &table, &resources);
        let xml_fmi3 = model_description_fmi3(&model_identifier, &description, &table, &guid);
        Ok(Description {
            xml,
            guid,
            table,
            xml_fmi3,
        })
    }
}

/// The settings and robot of an FMU's resources: robot.urdf has the hash export.json
/// records, and the robot carries the settings' drive trains.
pub struct CheckedResources {
    pub settings: ExportSettings,
    pub robot: Robot,
}

impl CheckedResources {
    pub fn read(settings_text: &str, urdf_text: &str) -> Result<CheckedResources, String> {
        let settings: ExportSettings = serde_json::from_str(settings_text)
            .map_err(|e| format!("resources/{SETTINGS_FILE} is corrupt: {e}"))?;
        let urdf_hash = sha256_hex(urdf_text.as_bytes());
        if urdf_hash != settings.urdf_sha256 {
            return Err(format!(
                "resources/{URDF_FILE} does not belong to this FMU: its SHA-256 is {urdf_hash}, the FMU was exported with {}",
                settings.urdf_sha256
            ));
        }
        let mut robot = Robot::from_urdf_str(urdf_text, Some(&settings.tip))
            .map_err(|e| format!("resources/{URDF_FILE}: {e}"))?;
        robot
            .set_drives(&settings.drives)
            .map_err(|e| format!("resources/{SETTINGS_FILE}: {e}"))?;
        Ok(CheckedResources { settings, robot })
    }

    /// Ok if the resources, which regenerate `description`, belong to the FMU with
    /// GUID `guid`.
    pub fn check_guid(&self, description: &Description, guid: &str) -> Result<(), String> {
        if description.guid != guid || self.settings.guid != guid {
            return Err(format!(
                "resources/{SETTINGS_FILE} does not belong to this FMU: with it the resources give GUID {}, the FMU's GUID is {guid}",
                description.guid
            ));
        }
        Ok(())
    }
}
