//! The shared libraries an export packages: robofmu's own, and ones built elsewhere for
//! another platform folder, each checked before it goes into an FMU.

use super::archive::PlatformLibrary;
use super::fmi_version::FmiVersion;
use super::platform_binary::{Arch, PLATFORMS, Platform, read_platform_binary};
use std::path::Path;

/// The bytes of the robofmu shared library every FMU carries: `library`, or
/// librobofmu.so next to this program.
fn read_library(library: Option<&Path>) -> Result<Vec<u8>, String> {
    let path = match library {
        Some(path) => path.to_owned(),
        None => std::env::current_exe()
            .map_err(|e| format!("cannot locate this program to find librobofmu.so: {e}"))?
            .with_file_name("librobofmu.so"),
    };
    std::fs::read(&path).map_err(|e| {
        format!(
            "cannot read the FMU library {}: {e}; build it with `cargo build --release` or pass --library",
            path.display()
        )
    })
}

/// robofmu's own library for linux64.
pub fn linux_library(library: Option<&Path>) -> Result<PlatformLibrary, String> {
    Ok(PlatformLibrary {
        platform: "linux64",
        extension: "so",
        bytes: read_library(library)?,
    })
}

/// Why a library for another platform is refused.
#[derive(Clone, Debug, PartialEq)]
pub enum LibraryError {
    /// The platform is not one export takes.
    UnknownPlatform(String),
    /// The file cannot be read, or is not an x86-64 library of that platform exporting
    /// every function of each FMI version it is packaged for.
    Unusable(String),
}

/// The library `file` for the FMI 2.0 platform folder `platform` (linux64, win64,
/// darwin64: the 64-bit x86 platforms robofmu is built for), to go into FMUs of
/// `versions`.
pub fn platform_library(
    platform: &str,
    file: &Path,
    versions: &[FmiVersion],
) -> Result<PlatformLibrary, LibraryError> {
    let taken: Vec<(&'static str, &'static str)> = PLATFORMS
        .iter()
        .filter(|p| p.arch == Arch::X86_64)
        .filter_map(|p| Some((p.fmi2?, p.extension())))
        .collect();
    let &(platform, extension) = taken.iter().find(|(p, _)| *p == platform).ok_or_else(|| {
        let names: Vec<&str> = taken.iter().map(|(p, _)| *p).collect();
        LibraryError::UnknownPlatform(format!(
            "unknown platform '{platform}'; export takes {}",
            names.join(", ")
        ))
    })?;
    let shown = file.display();
    let bytes =
        std::fs::read(file).map_err(|e| LibraryError::Unusable(format!("cannot read {shown}: {e}")))?;
    let folders = Platform::of_folder(FmiVersion::Fmi2, platform).expect("a platform export takes");
    for &version in versions {
        let folder = folders
            .folder(version)
            .expect("an x86-64 platform of both versions");
        let binary = read_platform_binary(version, folder, &bytes)
            .map_err(|e| LibraryError::Unusable(format!("{shown} is {e}")))?;
        if !binary.missing.is_empty() {
            return Err(LibraryError::Unusable(format!(
                "{shown} does not export {} (needed for the {version} FMUs; --fmi chooses the versions)",
                binary.missing.join(", ")
            )));
        }
    }
    Ok(PlatformLibrary {
        platform,
        extension,
        bytes,
    })
}
