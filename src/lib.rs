//! robofmu: operational-space control of industrial robots as FMI 2.0
//! Co-Simulation units, built from the robot's URDF.
//!
//! The model ([`Robot`], immutable) and the algorithms' buffers ([`Workspace`],
//! preallocated) are split as in Pinocchio; every algorithm is a free function.

pub mod control;
pub mod defaults;
pub mod design;
pub mod design_file;
pub mod dynamics;
pub mod export_settings;
pub mod fmi2;
pub mod fmus;
pub mod kinematics;
pub mod loop_parameters;
pub mod master;
pub mod model;
pub mod package;
pub mod progress;
mod serde_float;
pub mod spatial;
pub mod ssp;
pub mod tuning;
pub mod workspace;

pub use model::Robot;
pub use workspace::Workspace;
