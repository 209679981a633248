//! Writing and reading FMU and SSP archives: the .fmu zip around a unit's
//! modelDescription.xml, the closed-loop .ssp systems, and the validation of an FMU
//! against the FMI 2.0 rules.

mod archive;
mod fmu_reader;
mod platform_binary;
mod system_archive;
mod validation;

pub use archive::{ExportedFmu, PlatformLibrary, export_fmu, write_fmu, write_zip};
pub use fmu_reader::FmuArchive;
pub use platform_binary::{FMI2_CS_FUNCTIONS, PLATFORMS, PlatformBinary, read_platform_binary};
pub use system_archive::{PackagedUnit, Plant, SystemSource, closed_loop_system, export_system};
pub use validation::{Validation, validate};
