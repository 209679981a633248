//! The FMU contract: what crosses between the units, their files and other tools.
//! Each unit's variables ([`signals`]: declared once, shared by every unit that has
//! them) and the variable table they fill; the units' kinds; the loop parameters every
//! unit of one loop agrees on and how they map onto each unit's start values; what an
//! FMU carries (resources/export.json and robot.urdf, modelDescription.xml) and the
//! checks that it belongs together; the log categories; the physical units; the design
//! file. The units (`fmus`), the FMI C APIs (`fmi_core`, `fmi2`, `fmi3`), the archives
//! (`package`) and the system files (`ssp`) import this module; it imports none of them.

mod design_file;
mod export_settings;
mod log_categories;
mod loop_parameters;
mod model_description;
mod model_description_fmi3;
mod physical_units;
mod resources;
mod signal;
#[rustfmt::skip]
pub mod signals;
mod unit_kind;
mod variables;

pub use design_file::{DesignFile, DesignTarget, Guarantee};
pub use export_settings::{ExportSettings, SETTINGS_FILE, URDF_FILE, drives_sha256, identifier, sha256_hex};
pub use log_categories::LOG_CATEGORIES;
pub use loop_parameters::{DriveGains, LOOP_UNITS, LoopParameters, pi_totals};
pub use model_description::DEFAULT_STEP_SIZE;
pub use model_description_fmi3::TIME_REFERENCE;
pub use physical_units::{BaseUnit, Gain, Quantity, UNITS, base_unit, joint_unit};
pub use resources::{CheckedResources, Description};
pub use signal::{Elements, Measure, Signal, TableBuilder};
pub use unit_kind::UnitKind;
pub use variables::{
    Access, Causality, Group, Settable, Start, ValueType, Values, Variability, Variable, VariableTable,
};
