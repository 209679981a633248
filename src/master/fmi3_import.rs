//! The import of an FMI 3.0 FMU. The `fmi` crate's schema (fmi-schema 0.8) refuses valid
//! FMI 3.0 descriptions, such as a Float64 with a `unit`, and the crate reads only the
//! instantiation token and the Co-Simulation model identifier from it; so the master reads
//! the description (`model_fmi3`), and the crate is given a description with those two alone.

use crate::xml_tree::Element;
use fmi::fmi3::import::Fmi3Import;
use fmi::traits::FmiImport;
use tempfile::TempDir;
use xml::escape::escape_str_attribute;

/// The import of the FMU unpacked in `folder`, whose description is `root` (`at` names it in
/// messages).
pub fn import_fmi3(folder: TempDir, root: &Element, at: &str) -> Result<Fmi3Import, String> {
    let attribute = |element: Option<&Element>, name: &str| {
        escape_str_attribute(element.and_then(|e| e.attribute(name)).unwrap_or_default()).into_owned()
    };
    let read_by_the_crate = format!(
        r#"<fmiModelDescription fmiVersion="{}" modelName="{}" instantiationToken="{}"><CoSimulation modelIdentifier="{}"/></fmiModelDescription>"#,
        attribute(Some(root), "fmiVersion"),
        attribute(Some(root), "modelName"),
        attribute(Some(root), "instantiationToken"),
        attribute(root.child("CoSimulation"), "modelIdentifier"),
    );
    Fmi3Import::new(folder, &read_by_the_crate).map_err(|e| format!("{at}: cannot load the FMU: {e}"))
}
