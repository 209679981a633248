//! The import of an FMI 3.0 FMU. The `fmi` crate's schema (fmi-schema 0.8) refuses valid
//! FMI 3.0 descriptions, such as a Float64 with a `unit`, and the crate reads only the
//! instantiation token and the Co-Simulation model identifier from it; so the FMU is
//! extracted here, its description read by the master (`model_fmi3`), and the crate
//! given a description with those two alone.

use crate::xml_tree::{Element, parse_xml};
use fmi::fmi3::import::Fmi3Import;
use fmi::traits::FmiImport;
use std::path::Path;
use xml::escape::escape_str_attribute;

/// The import of `fmu` and its description (`at` names it in messages).
pub fn import_fmi3(fmu: &Path, at: &str) -> Result<(Fmi3Import, Element), String> {
    let dir = tempfile::Builder::new()
        .prefix("robofmu-fmu")
        .tempdir()
        .map_err(|e| format!("cannot create a temporary folder: {e}"))?;
    let file = std::fs::File::open(fmu).map_err(|e| format!("{at}: cannot open: {e}"))?;
    zip::ZipArchive::new(file)
        .and_then(|mut archive| archive.extract(dir.path()))
        .map_err(|e| format!("{at}: cannot extract the FMU: {e}"))?;
    let xml = std::fs::read_to_string(dir.path().join("modelDescription.xml"))
        .map_err(|e| format!("{at}: cannot read modelDescription.xml: {e}"))?;
    let root = parse_xml(&xml, &format!("{at}: modelDescription.xml"))?;
    let attribute = |element: Option<&Element>, name: &str| {
        escape_str_attribute(element.and_then(|e| e.attribute(name)).unwrap_or_default()).into_owned()
    };
    let read_by_the_crate = format!(
        r#"<fmiModelDescription fmiVersion="{}" modelName="{}" instantiationToken="{}"><CoSimulation modelIdentifier="{}"/></fmiModelDescription>"#,
        attribute(Some(&root), "fmiVersion"),
        attribute(Some(&root), "modelName"),
        attribute(Some(&root), "instantiationToken"),
        attribute(root.child("CoSimulation"), "modelIdentifier"),
    );
    let import =
        Fmi3Import::new(dir, &read_by_the_crate).map_err(|e| format!("{at}: cannot load the FMU: {e}"))?;
    Ok((import, root))
}
