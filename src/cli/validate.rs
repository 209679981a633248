//! `robofmu validate`: structural checks of an FMI 2.0 or FMI 3.0 FMU.

use robofmu::package::{FmiVersion, Validation, validate};
use std::path::PathBuf;
use std::process::ExitCode;

/// Check an FMI 2.0 or FMI 3.0 FMU (its root's fmiVersion tells which): the archive
/// layout and modelDescription.xml against that version's rules (and, for robofmu FMUs,
/// against its resources), and each platform binary (an ELF, PE or Mach-O of its
/// folder's platform: linux64, win64, darwin64, ... in FMI 2.0, x86_64-linux,
/// x86_64-windows, aarch64-darwin, ... in FMI 3.0): its format, the functions it
/// exports (the 34 fmi2 Co-Simulation ones; all 75 of fmi3Functions.h), for Linux the
/// newest glibc it needs, for Windows that it imports system DLLs only or carries the others
/// beside it. Exit code = number of problems.
#[derive(clap::Args, Debug)]
pub struct ValidateArgs {
    /// The .fmu file.
    fmu: PathBuf,
}

pub fn run(args: &ValidateArgs) -> ExitCode {
    let Validation {
        version,
        problems,
        binaries,
    } = validate(&args.fmu);
    for (library, binary) in &binaries {
        let needs = match &binary.glibc {
            Some(version) => format!(
                ", needs glibc {} or newer ({version})",
                version.trim_start_matches("GLIBC_")
            ),
            None if binary.format.starts_with("ELF") => ", needs no versioned glibc symbol".into(),
            None if binary.format.starts_with("PE") && binary.foreign_dlls.is_empty() => {
                ", imports system DLLs only".into()
            }
            None if binary.format.starts_with("PE") => {
                format!(", imports {} (not Windows' own)", binary.foreign_dlls.join(", "))
            }
            None => String::new(),
        };
        let functions = match version {
            Some(FmiVersion::Fmi3) => "fmi3",
            _ => "fmi2 Co-Simulation",
        };
        let exports = if binary.missing.is_empty() {
            format!("every {functions} function")
        } else {
            format!("not every {functions} function")
        };
        println!(
            "{}: {library}: {}, exports {exports}{needs}",
            args.fmu.display(),
            binary.format
        );
    }
    for problem in &problems {
        println!("{}: {problem}", args.fmu.display());
    }
    if problems.is_empty() {
        println!("{}: no problems found", args.fmu.display());
    }
    ExitCode::from(problems.len().min(255) as u8)
}
