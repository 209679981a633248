//! robofmu: operational-space control of industrial robots as FMI 2.0
//! Co-Simulation units, built from the robot's URDF.
//!
//! The model ([`Robot`], immutable) and the algorithms' buffers ([`Workspace`],
//! preallocated) are split as in Pinocchio; every algorithm is a free function.

pub mod contract;
pub mod control;
pub mod defaults;
pub mod dynamics;
pub mod fmi2;
pub mod fmus;
pub mod kinematics;
pub mod model;
pub mod package;
mod serde_float;
pub mod spatial;
pub mod ssp;
pub mod tuning;
pub mod workspace;
pub mod xml_tree;

pub use model::Robot;
pub use workspace::Workspace;
