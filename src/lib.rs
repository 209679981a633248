//! robofmu: operational-space control of industrial robots as FMI 2.0 and 3.0
//! Co-Simulation units, built from the robot's URDF.
//!
//! The model ([`Robot`], immutable) and the algorithms' buffers ([`Workspace`],
//! preallocated) are split as in Pinocchio; every algorithm is a free function. The
//! floors of the modules and what each may import are in ARCHITECTURE.md.

pub mod bounded_file;
pub mod contract;
pub mod control;
pub mod decompositions;
pub mod defaults;
pub mod design;
pub mod dynamics;
pub mod fmi2;
pub mod fmi3;
pub mod fmi_core;
pub mod fmus;
pub mod kinematics;
pub mod master;
pub mod model;
pub mod package;
pub mod progress;
pub mod replay;
mod serde_float;
pub mod spatial;
pub mod ssp;
pub mod tuning;
pub mod workspace;
pub mod xml_tree;

pub use model::Robot;
pub use workspace::Workspace;
