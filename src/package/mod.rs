//! Writing FMUs: modelDescription.xml from a unit's variable table, and the .fmu
//! archive around it.

mod archive;
mod closed_loop;
mod library_file;
mod model_description;
mod physical_units;
mod system_archive;

pub use archive::{
    CheckedResources, Description, ExportedFmu, PlatformLibrary, check_resources, describe, export_fmu,
    write_fmu, write_zip,
};
pub use closed_loop::ClosedLoopExport;
pub use library_file::{LibraryError, linux_library, platform_library, read_library};
pub use system_archive::{PackagedUnit, Plant, SystemSource, closed_loop_system, export_system};
mod fmu_reader;
mod platform_binary;
mod validation;

pub use fmu_reader::{Element, FmuArchive, parse_xml};
pub use physical_units::exponents as unit_exponents;
pub use platform_binary::{FMI2_CS_FUNCTIONS, PLATFORMS, PlatformBinary, read_platform_binary};
pub use validation::{Validation, validate};
