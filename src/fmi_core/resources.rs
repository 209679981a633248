//! Loading the unit an FMU is from its `resources/` folder.

use crate::contract::{SETTINGS_FILE, URDF_FILE, UnitKind};
use crate::fmus::{LoadedUnit, Unit, load};
use std::path::Path;

/// Reads export.json and robot.urdf of `dir` and builds the unit, checking that they
/// belong to the modelDescription.xml whose GUID (FMI 3.0: instantiation token) the
/// importer passes.
pub fn load_unit(dir: &Path, guid: &str) -> Result<(Box<dyn Unit>, UnitKind), String> {
    let read = |name: &str| {
        let path = dir.join(name);
        std::fs::read_to_string(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))
    };
    let LoadedUnit { unit, settings, .. } = load(&read(SETTINGS_FILE)?, &read(URDF_FILE)?, guid)?;
    Ok((unit, settings.unit))
}
