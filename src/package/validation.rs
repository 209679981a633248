//! Structural checks of an FMI 2.0 or 3.0 Co-Simulation FMU (`robofmu validate`): the
//! archive's platform folders and libraries, modelDescription.xml against the rules of
//! the version its root names, and, for FMUs robofmu exported, that the description is
//! what the resources regenerate.

use super::fmi_version::FmiVersion;
use super::fmu_reader::FmuArchive;
use super::platform_binary::{Arch, PLATFORMS, Platform, PlatformBinary, read_platform_binary};
use super::validation_fmi2::check_description_fmi2;
use super::validation_fmi3::check_description_fmi3;
use crate::contract::{ExportSettings, SETTINGS_FILE, URDF_FILE};
use crate::fmus::load;
use crate::xml_tree::Element;
use std::collections::BTreeSet;
use std::path::Path;

/// What `validate` found: the FMI version the description names, every problem, each
/// naming the element at fault (none when the FMU is sound), and what each platform
/// binary is.
#[derive(Debug, Default)]
pub struct Validation {
    /// None when the archive or its root element tells no FMI version robofmu checks.
    pub version: Option<FmiVersion>,
    pub problems: Vec<String>,
    /// (archive path, what it is) of every binaries/<platform>/<modelIdentifier> library.
    pub binaries: Vec<(String, PlatformBinary)>,
}

pub fn validate(path: &Path) -> Validation {
    let failed = |e| Validation {
        problems: vec![e],
        ..Validation::default()
    };
    let archive = match FmuArchive::open(path) {
        Ok(archive) => archive,
        Err(e) => return failed(e),
    };
    let root = match archive.model_description() {
        Ok(root) => root,
        Err(e) => return failed(e),
    };
    if root.name != "fmiModelDescription" {
        return failed(format!(
            "the root element is <{}>, not <fmiModelDescription>",
            root.name
        ));
    }
    let version = match root.attribute("fmiVersion") {
        Some("2.0") => FmiVersion::Fmi2,
        Some("3.0") => FmiVersion::Fmi3,
        other => {
            let given = other.map_or("<fmiModelDescription> has no fmiVersion".into(), |v| {
                format!("<fmiModelDescription fmiVersion=\"{v}\">")
            });
            return failed(format!(
                "{given}: robofmu validate checks FMI 2.0 (fmiVersion=\"2.0\") and FMI 3.0 (fmiVersion=\"3.0\")"
            ));
        }
    };
    let mut validation = Validation {
        version: Some(version),
        ..Validation::default()
    };
    match version {
        FmiVersion::Fmi2 => check_description_fmi2(&root, &mut validation.problems),
        FmiVersion::Fmi3 => check_description_fmi3(&root, &mut validation.problems),
    }
    if let Some(id) = model_identifier(&root, &mut validation.problems) {
        check_binaries(&archive, version, id, &mut validation);
        check_resources(&archive, &root, version, &mut validation.problems);
    }
    validation
}

/// The CoSimulation element's modelIdentifier, which names the libraries. Both versions
/// ask for a C identifier: a source FMU's functions are named after it.
fn model_identifier<'a>(root: &'a Element, problems: &mut Vec<String>) -> Option<&'a str> {
    let id = root
        .child("CoSimulation")
        .and_then(|cs| cs.attribute("modelIdentifier"))
        .filter(|id| !id.is_empty());
    let Some(id) = id else {
        problems.push("there is no <CoSimulation modelIdentifier=...>".into());
        return None;
    };
    let mut chars = id.chars();
    let c_identifier = chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !c_identifier {
        problems.push(format!(
            "<CoSimulation modelIdentifier=\"{id}\">: not a C identifier (ASCII letters, digits and _, not starting with a digit)"
        ));
    }
    Some(id)
}

/// Each platform folder of `version` holds `<id>.<extension>`, a library of its platform
/// exporting the version's functions; a folder named as the other version names it is a
/// problem; any other folder is a vendor's own (FMI allows them) and not read.
fn check_binaries(archive: &FmuArchive, version: FmiVersion, id: &str, validation: &mut Validation) {
    let problems = &mut validation.problems;
    let folders: BTreeSet<&str> = archive
        .files
        .keys()
        .filter_map(|name| Some(name.strip_prefix("binaries/")?.split_once('/')?.0))
        .collect();
    let mut platform_folders = 0;
    for folder in folders {
        let Some(platform) = Platform::of_folder(version, folder) else {
            let other = FmiVersion::ALL
                .into_iter()
                .find(|v| *v != version)
                .expect("two versions");
            if let Some(platform) = Platform::of_folder(other, folder) {
                let right = match platform.folder(version) {
                    Some(right) => format!("keeps that platform's library in binaries/{right}/"),
                    None => format!("has no folder for {} {}", platform.arch, platform.system),
                };
                problems.push(format!(
                    "binaries/{folder}/ is an {other} platform folder; an {version} FMU {right}"
                ));
            }
            continue;
        };
        platform_folders += 1;
        let library = format!("binaries/{folder}/{id}.{}", platform.extension());
        let Some(bytes) = archive.files.get(&library) else {
            problems.push(format!(
                "binaries/{folder}/ has no {id}.{}: a platform folder's library is named after the modelIdentifier",
                platform.extension()
            ));
            continue;
        };
        match read_platform_binary(version, folder, bytes) {
            Ok(binary) => {
                if !binary.missing.is_empty() {
                    problems.push(format!("{library} does not export {}", binary.missing.join(", ")));
                }
                let absent: Vec<&str> = binary
                    .foreign_dlls
                    .iter()
                    .filter(|dll| !in_folder(archive, folder, dll))
                    .map(String::as_str)
                    .collect();
                if !absent.is_empty() {
                    problems.push(format!(
                        "{library} imports {}, which Windows does not have: binaries/{folder}/ must carry it beside the library (or link it in statically)",
                        absent.join(", ")
                    ));
                }
                validation.binaries.push((library, binary));
            }
            Err(e) => problems.push(format!("{library}: {e}")),
        }
    }
    if platform_folders == 0 {
        let examples: Vec<String> = PLATFORMS
            .iter()
            .filter(|p| p.arch == Arch::X86_64)
            .filter_map(|p| Some(format!("binaries/{}/{id}.{}", p.folder(version)?, p.extension())))
            .collect();
        problems.push(format!(
            "the archive has no library for modelIdentifier {id} in any {version} platform folder (such as {})",
            examples.join(", ")
        ));
    }
}

/// Whether binaries/`folder`/ holds the file `name` (Windows names match in any case).
fn in_folder(archive: &FmuArchive, folder: &str, name: &str) -> bool {
    let prefix = format!("binaries/{folder}/");
    archive.files.keys().any(|file| {
        file.strip_prefix(&prefix)
            .is_some_and(|file| file.eq_ignore_ascii_case(name))
    })
}

/// For FMUs robofmu exported (those with resources/export.json): the description's
/// identity (FMI 2.0's guid, FMI 3.0's instantiationToken) is the GUID export.json
/// records, and the resources regenerate this very description.
fn check_resources(archive: &FmuArchive, root: &Element, version: FmiVersion, problems: &mut Vec<String>) {
    // FMUs from other tools carry no robofmu settings: nothing more to compare.
    let settings_name = format!("resources/{SETTINGS_FILE}");
    if !archive.files.contains_key(&settings_name) {
        return;
    }
    let identity = match version {
        FmiVersion::Fmi2 => "guid",
        FmiVersion::Fmi3 => "instantiationToken",
    };
    let token = root.attribute(identity).unwrap_or_default();
    let checked = archive.text(&settings_name).and_then(|settings| {
        // A corrupt export.json is `load`'s to report.
        if let Ok(recorded) = serde_json::from_str::<ExportSettings>(settings)
            && recorded.guid != token
        {
            return Err(format!(
                "<fmiModelDescription {identity}=\"{token}\">: the {identity} of a robofmu FMU is the GUID resources/{SETTINGS_FILE} records, {}",
                recorded.guid
            ));
        }
        let urdf = archive.text(&format!("resources/{URDF_FILE}"))?;
        load(settings, urdf, token)
    });
    match checked {
        Ok(loaded) => {
            let regenerated = match version {
                FmiVersion::Fmi2 => loaded.description.xml,
                FmiVersion::Fmi3 => loaded.description.xml_fmi3,
            };
            if archive.text("modelDescription.xml").ok() != Some(regenerated.as_str()) {
                problems.push(format!(
                    "modelDescription.xml differs from the one robofmu {} generates from the resources",
                    env!("CARGO_PKG_VERSION")
                ));
            }
        }
        Err(e) => problems.push(e),
    }
}
