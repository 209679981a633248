//! Writing and reading FMU and SSP archives: the .fmu zip around a unit's
//! modelDescription.xml, the closed-loop .ssp systems of one export, the platform
//! libraries they carry, and the validation of an FMU against the FMI 2.0 or 3.0 rules.

mod archive;
mod closed_loop;
mod fmi_version;
mod fmu_reader;
mod library_file;
mod platform_binary;
mod system_archive;
mod validation;
mod validation_fmi2;
mod validation_fmi3;
mod windows_imports;
mod xsd;

pub use archive::{ExportedFmu, PlatformLibrary, export_fmu, fmu_file_name, write_fmu, write_zip};
pub use closed_loop::{ClosedLoopExport, Written};
pub use fmi_version::FmiVersion;
pub use fmu_reader::FmuArchive;
pub use library_file::{
    built_libraries, default_platforms_folder, export_platform, linux_library, platform_library,
};
pub use platform_binary::{
    FMI2_CS_FUNCTIONS, FMI3_CS_FUNCTIONS, PLATFORMS, Platform, PlatformBinary, read_platform_binary,
};
pub use system_archive::{PackagedUnit, Plant, SystemSource, closed_loop_system, export_system};
pub use validation::{Validation, validate};
