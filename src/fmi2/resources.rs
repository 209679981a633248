//! Loading the unit an FMU is from its `resources/` folder.

use crate::contract::{SETTINGS_FILE, URDF_FILE, UnitKind};
use crate::fmus::{LoadedUnit, Unit, load};
use std::path::PathBuf;

/// The folder named by `fmuResourceLocation`, a percent-encoded `file:` URI
/// (`file:///a%20b/resources`, `file:/a/resources`, with or without a trailing slash).
pub fn resource_dir(uri: &str) -> Result<PathBuf, String> {
    let url = url::Url::parse(uri).map_err(|e| format!("fmuResourceLocation '{uri}' is not a URI: {e}"))?;
    if url.scheme() != "file" {
        return Err(format!("fmuResourceLocation '{uri}' is not a file: URI"));
    }
    url.to_file_path()
        .map_err(|()| format!("fmuResourceLocation '{uri}' does not name a local folder"))
}

/// Reads export.json and robot.urdf and builds the unit, checking that they belong
/// to the modelDescription.xml whose GUID the importer passes.
pub fn load_unit(uri: &str, guid: &str) -> Result<(Box<dyn Unit>, UnitKind), String> {
    let dir = resource_dir(uri)?;
    let read = |name: &str| {
        let path = dir.join(name);
        std::fs::read_to_string(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))
    };
    let LoadedUnit { unit, settings, .. } = load(&read(SETTINGS_FILE)?, &read(URDF_FILE)?, guid)?;
    Ok((unit, settings.unit))
}
