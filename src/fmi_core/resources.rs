//! Loading the unit an FMU is from its `resources/` folder.

use crate::bounded_file::read_text;
use crate::contract::{SETTINGS_FILE, URDF_FILE, UnitKind};
use crate::fmus::{LoadedUnit, Unit, load};
use crate::model::input_limits::{MAX_INPUT_FILE_BYTES, MAX_URDF_BYTES};
use std::path::Path;

/// Reads export.json and robot.urdf of `dir` and builds the unit, checking that they
/// belong to the modelDescription.xml whose GUID (FMI 3.0: instantiation token) the
/// importer passes.
pub fn load_unit(dir: &Path, guid: &str) -> Result<(Box<dyn Unit>, UnitKind), String> {
    // Only regular files of bounded size: an FMU's folder is anyone's to fill.
    let read = |name: &str, limit| read_text(&dir.join(name), limit).map_err(|e| e.to_string());
    let settings = read(SETTINGS_FILE, MAX_INPUT_FILE_BYTES)?;
    let urdf = read(URDF_FILE, MAX_URDF_BYTES)?;
    let LoadedUnit { unit, settings, .. } = load(&settings, &urdf, guid)?;
    Ok((unit, settings.unit))
}
