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
    let entries = [
        ("modelDescription.xml".to_owned(), xml.as_bytes()),
        (format!("resources/{URDF_FILE}"), urdf_text.as_bytes()),
        (format!("resources/{SETTINGS_FILE}"), settings_json.as_bytes()),
    ];
    // FMI 2.0 names no folder for some platforms (aarch64-darwin): its FMUs go without.
    let binaries: Vec<(String, &PlatformLibrary)> = libraries
        .iter()
        .filter_map(|library| {
            let folder = library.platform.folder(version)?;
            Some((
                format!("binaries/{folder}/{id}.{}", library.platform.extension()),
                library,
            ))
        })
        .collect();
    write_archive(&path, &entries, &binaries)?;
    Ok(ExportedFmu { path, guid, table })
}

/// A library for one platform of the FMU (binaries/<platform>/<id>.<extension>), deflated
/// once for every FMU of an export: each copies the compressed entry as it is.
pub struct PlatformLibrary {
    pub platform: Platform,
    /// A zip archive of the library alone.
    deflated: Vec<u8>,
}

impl PlatformLibrary {
    pub fn new(platform: Platform, bytes: &[u8]) -> PlatformLibrary {
        let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
        let written = zip
            .start_file("library", deflated())
            .and_then(|()| Ok(zip.write_all(bytes)?))
            .and_then(|()| zip.finish());
        let deflated = written.expect("a zip in memory is written").into_inner();
        PlatformLibrary { platform, deflated }
    }
}

fn deflated() -> SimpleFileOptions {
    SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated)
}

/// Writes a zip archive of `entries` (name, bytes) to `path`: deflated, but for FMUs (an SSP's
/// members), which are compressed already and so stored.
pub fn write_zip(path: &Path, entries: &[(String, &[u8])]) -> Result<(), String> {
    write_archive(path, entries, &[])
}

/// [`write_zip`], then `libraries` under their names.
fn write_archive(
    path: &Path,
    entries: &[(String, &[u8])],
    libraries: &[(String, &PlatformLibrary)],
) -> Result<(), String> {
    let file = std::fs::File::create(path).map_err(|e| format!("cannot create {}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let stored = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
    let written: Result<(), zip::result::ZipError> = (|| {
        for (name, bytes) in entries {
            zip.start_file(
                name,
                if name.ends_with(".fmu") {
                    stored
                } else {
                    deflated()
                },
            )?;
            zip.write_all(bytes)?;
        }
        for (name, library) in libraries {
            let mut archive = zip::ZipArchive::new(std::io::Cursor::new(library.deflated.as_slice()))?;
            zip.raw_copy_file_rename(archive.by_index_raw(0)?, name)?;
        }
        zip.finish()?;
        Ok(())
    })();
    written.map_err(|e| format!("cannot write {}: {e}", path.display()))
}
