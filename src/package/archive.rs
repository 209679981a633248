//! The .fmu archive: modelDescription.xml, the shared library of each platform under
//! binaries/<platform>/<modelIdentifier>.<so|dll|dylib> (FMI 2.0's `linux64`, FMI 3.0's
//! `x86_64-linux`), and resources/ (the URDF as given, and the export settings).

use super::fmi_version::FmiVersion;
use super::platform_binary::Platform;
use crate::contract::{Description, ExportSettings, SETTINGS_FILE, URDF_FILE, VariableTable};
use crate::fmus::describe;
use crate::model::Robot;
use std::io::Write;
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;

pub struct ExportedFmu {
    pub path: PathBuf,
    pub guid: String,
    pub table: VariableTable,
}

/// Writes `<out_dir>/<modelIdentifier>.fmu` (FMI 2.0) and returns its path and GUID.
pub fn export_fmu(
    settings: ExportSettings,
    robot: &Robot,
    urdf_text: &str,
    libraries: &[PlatformLibrary],
    out_dir: &Path,
) -> Result<ExportedFmu, String> {
    let description = describe(&settings, robot, urdf_text)?;
    write_fmu(
        settings,
        description,
        FmiVersion::Fmi2,
        urdf_text,
        libraries,
        out_dir,
    )
}

/// The file name of a unit's FMU of `version`: `<modelIdentifier>.fmu`, `<modelIdentifier>_fmi3.fmu`.
pub fn fmu_file_name(settings: &ExportSettings, version: FmiVersion) -> String {
    format!("{}{}.fmu", settings.model_identifier(), version.file_suffix())
}

/// Writes the FMU of `settings` as `version` with its `description` (from [`describe`]).
pub fn write_fmu(
    mut settings: ExportSettings,
    description: Description,
    version: FmiVersion,
    urdf_text: &str,
    libraries: &[PlatformLibrary],
    out_dir: &Path,
) -> Result<ExportedFmu, String> {
    let id = settings.model_identifier();
    let Description {
        xml,
        guid,
        table,
        xml_fmi3,
    } = description;
    settings.guid = guid.clone();
    std::fs::create_dir_all(out_dir).map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
    let path = out_dir.join(fmu_file_name(&settings, version));
    let settings_json = serde_json::to_string_pretty(&settings).expect("settings serialize");
    let xml = match version {
        FmiVersion::Fmi2 => xml,
        FmiVersion::Fmi3 => xml_fmi3,
    };
    let mut entries: Vec<(String, &[u8])> = vec![("modelDescription.xml".into(), xml.as_bytes())];
    // FMI 2.0 names no folder for some platforms (aarch64-darwin): its FMUs go without.
    for library in libraries {
        if let Some(folder) = library.platform.folder(version) {
            entries.push((
                format!("binaries/{folder}/{id}.{}", library.platform.extension()),
                &library.bytes,
            ));
        }
    }
    entries.push((format!("resources/{URDF_FILE}"), urdf_text.as_bytes()));
    entries.push((format!("resources/{SETTINGS_FILE}"), settings_json.as_bytes()));
    write_zip(&path, &entries)?;
    Ok(ExportedFmu { path, guid, table })
}

/// A library for one platform of the FMU (binaries/<platform>/<id>.<extension>).
pub struct PlatformLibrary {
    pub platform: Platform,
    pub bytes: Vec<u8>,
}

/// Writes a deflated zip archive of `entries` (name, bytes) to `path`.
pub fn write_zip(path: &Path, entries: &[(String, &[u8])]) -> Result<(), String> {
    let file = std::fs::File::create(path).map_err(|e| format!("cannot create {}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let written: Result<(), zip::result::ZipError> = (|| {
        for (name, bytes) in entries {
            zip.start_file(name, options)?;
            zip.write_all(bytes)?;
        }
        zip.finish()?;
        Ok(())
    })();
    written.map_err(|e| format!("cannot write {}: {e}", path.display()))
}
