//! The shared libraries an export packages: robofmu's own for Linux, and ones built for
//! another platform (by scripts/build-platforms, or elsewhere), each checked before it goes
//! into an FMU.

use super::archive::PlatformLibrary;
use super::fmi_version::FmiVersion;
use super::platform_binary::{PLATFORMS, Platform, System, read_platform_binary};
use std::path::{Path, PathBuf};

/// The platforms robofmu's library is built for, by their FMI 3.0 names.
const EXPORT_PLATFORMS: [&str; 4] = [
    "x86_64-linux",
    "x86_64-windows",
    "x86_64-darwin",
    "aarch64-darwin",
];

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

fn export_platforms() -> impl Iterator<Item = Platform> {
    PLATFORMS
        .into_iter()
        .filter(|p| EXPORT_PLATFORMS.contains(&p.fmi3))
}

/// robofmu's own library for linux64.
pub fn linux_library(library: Option<&Path>) -> Result<PlatformLibrary, String> {
    Ok(PlatformLibrary::new(Platform::LINUX64, &read_library(library)?))
}

/// The platform export takes under `name`: FMI 2.0's folder name (linux64, win64,
/// darwin64) or FMI 3.0's (x86_64-linux, ..., aarch64-darwin).
pub fn export_platform(name: &str) -> Result<Platform, String> {
    export_platforms()
        .find(|p| p.fmi2 == Some(name) || p.fmi3 == name)
        .ok_or_else(|| {
            let names: Vec<&str> = export_platforms().map(|p| p.name()).collect();
            format!("unknown platform '{name}'; export takes {}", names.join(", "))
        })
}

/// The library `file` for `platform`, to go into FMUs of `versions` (those that have a
/// folder for it); Err unless it is a library of that platform exporting every function
/// of those versions and importing system DLLs only.
pub fn platform_library(
    platform: Platform,
    file: &Path,
    versions: &[FmiVersion],
) -> Result<PlatformLibrary, String> {
    let shown = file.display();
    let bytes = std::fs::read(file).map_err(|e| format!("cannot read {shown}: {e}"))?;
    for &version in versions {
        let Some(folder) = platform.folder(version) else {
            continue;
        };
        let binary = read_platform_binary(version, folder, &bytes).map_err(|e| format!("{shown} is {e}"))?;
        if !binary.missing.is_empty() {
            return Err(format!(
                "{shown} does not export {} (needed for the {version} FMUs; --fmi chooses the versions)",
                binary.missing.join(", ")
            ));
        }
        if !binary.foreign_dlls.is_empty() {
            return Err(format!(
                "{shown} imports {}, which Windows does not have and an FMU carries only one library a platform: link them in statically (MinGW: -static-libgcc, or build with scripts/build-platforms)",
                binary.foreign_dlls.join(", ")
            ));
        }
    }
    Ok(PlatformLibrary::new(platform, &bytes))
}

/// The file name cargo gives robofmu's library built for `platform`.
fn built_file_name(platform: Platform) -> String {
    match platform.system {
        System::Windows => format!("robofmu.{}", platform.extension()),
        System::Linux | System::Darwin => format!("librobofmu.{}", platform.extension()),
    }
}

/// The libraries for the platforms other than Linux in `folder`, laid out as
/// scripts/build-platforms writes them: `<folder>/<FMI 3.0 platform>/<cargo's file name>`
/// (x86_64-windows/robofmu.dll, x86_64-darwin/librobofmu.dylib, ...); those not built are
/// not there. Linux's library is `--library`'s: one built with this program, never stale.
pub fn built_libraries(folder: &Path) -> Vec<(Platform, PathBuf)> {
    export_platforms()
        .filter(|p| p.system != System::Linux)
        .map(|p| (p, folder.join(p.fmi3).join(built_file_name(p))))
        .filter(|(_, file)| file.is_file())
        .collect()
}

/// Where scripts/build-platforms puts the libraries for a program in target/release/:
/// target/platforms, the folder `platforms` beside the program's folder.
pub fn default_platforms_folder() -> Option<PathBuf> {
    let program = std::env::current_exe().ok()?;
    Some(program.parent()?.parent()?.join("platforms"))
}
