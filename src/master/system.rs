//! Opening a system: an .ssp archive (extracted to a temporary folder), a folder
//! holding SystemStructure.ssd, or the .ssd itself; its components loaded and
//! instantiated, its parameter files read.

use super::component::Component;
use crate::ssp::{Parameter, SSD_FILE, SystemDescription, read_parameter_set, read_system};
use std::path::{Path, PathBuf};

pub struct LoadedSystem {
    pub description: SystemDescription,
    pub components: Vec<Component>,
    /// Per component, the parameters of its .ssv files in binding order.
    pub parameters: Vec<Vec<Parameter>>,
    /// The extracted archive, deleted when the system is dropped (after the components).
    _extracted: Option<tempfile::TempDir>,
}

/// The folder the .ssd's relative paths start from, and the .ssd file.
fn locate(path: &Path) -> Result<(Option<tempfile::TempDir>, PathBuf, PathBuf), String> {
    if path.is_dir() {
        return Ok((None, path.to_owned(), path.join(SSD_FILE)));
    }
    if path.extension().is_some_and(|e| e == "ssd") {
        let base = path.parent().map_or_else(|| PathBuf::from("."), Path::to_owned);
        return Ok((None, base, path.to_owned()));
    }
    let file = std::fs::File::open(path).map_err(|e| format!("{}: cannot open: {e}", path.display()))?;
    let mut archive = zip::ZipArchive::new(file).map_err(|e| {
        format!(
            "{}: not an .ssp (zip) archive, an .ssd or a folder: {e}",
            path.display()
        )
    })?;
    let dir = tempfile::Builder::new()
        .prefix("robofmu-ssp")
        .tempdir()
        .map_err(|e| format!("cannot create a temporary folder: {e}"))?;
    archive
        .extract(dir.path())
        .map_err(|e| format!("{}: cannot extract: {e}", path.display()))?;
    let base = dir.path().to_owned();
    let ssd = base.join(SSD_FILE);
    Ok((Some(dir), base, ssd))
}

pub fn load_system(path: &Path) -> Result<LoadedSystem, String> {
    let (extracted, base, ssd) = locate(path)?;
    let text = std::fs::read_to_string(&ssd)
        .map_err(|e| format!("{}: cannot read {SSD_FILE}: {e}", path.display()))?;
    let description = read_system(&text, &format!("{}: {SSD_FILE}", path.display()))?;
    if description.components.is_empty() {
        return Err(format!("{}: the system has no components", path.display()));
    }
    let mut components = Vec::new();
    let mut parameters = Vec::new();
    for c in &description.components {
        components.push(Component::load(&c.name, &base.join(&c.source))?);
        let mut values = Vec::new();
        for source in &c.parameter_sets {
            let file = base.join(source);
            let text = std::fs::read_to_string(&file).map_err(|e| {
                format!(
                    "component '{}': cannot read its parameter file {source}: {e}",
                    c.name
                )
            })?;
            values.extend(read_parameter_set(&text, source)?.parameters);
        }
        parameters.push(values);
    }
    Ok(LoadedSystem {
        description,
        components,
        parameters,
        _extracted: extracted,
    })
}
