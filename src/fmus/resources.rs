//! The unit an FMU's resources describe: built for the exporter, which writes its
//! description, and for the FMU, which checks that its resources belong to it.

use super::{Unit, build};
use crate::contract::{CheckedResources, Description, ExportSettings, SETTINGS_FILE};
use crate::kinematics::TaskSpace;
use crate::model::Robot;

/// The description of the unit `settings` describe, for `robot` with the settings'
/// drive trains (see [`Description::of`]).
pub fn describe(settings: &ExportSettings, robot: &Robot, urdf_text: &str) -> Result<Description, String> {
    built(settings, robot, urdf_text).map(|(_, description)| description)
}

/// The unit `settings` describe, built for `robot` with the settings' drive trains,
/// and its description.
fn built(
    settings: &ExportSettings,
    robot: &Robot,
    urdf_text: &str,
) -> Result<(Box<dyn Unit>, Description), String> {
    let task: TaskSpace = settings.task.parse()?;
    let mut robot = robot.clone();
    robot
        .set_drives(&settings.drives)
        .map_err(|e| format!("resources/{SETTINGS_FILE}: {e}"))?;
    let unit = build(settings.unit, robot.clone(), task, &settings.parameters);
    let description = Description::of(settings, &robot, task, urdf_text, unit.table().clone())?;
    Ok((unit, description))
}

/// The unit of an FMU's resources, with their settings and the description they
/// regenerate.
pub struct LoadedUnit {
    pub unit: Box<dyn Unit>,
    pub settings: ExportSettings,
    pub description: Description,
}

/// Builds the unit of export.json and robot.urdf, checking that they belong to the
/// modelDescription.xml with GUID `guid`: robot.urdf must have the hash export.json
/// records, and both together must regenerate the description with that GUID.
pub fn load(settings_text: &str, urdf_text: &str, guid: &str) -> Result<LoadedUnit, String> {
    let resources = CheckedResources::read(settings_text, urdf_text)?;
    let (unit, description) = built(&resources.settings, &resources.robot, urdf_text)?;
    resources.check_guid(&description, guid)?;
    Ok(LoadedUnit {
        unit,
        settings: resources.settings,
        description,
    })
}
