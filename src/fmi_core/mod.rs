//! What the FMI 2.0 and 3.0 C APIs share: the instance over a [`crate::fmus::Unit`]
//! with its state machine, checks and FMU states, the logger, and the guard that turns
//! a Rust panic into a fatal status and a log line. `fmi2` and `fmi3` only convert
//! their C arguments and delegate here.

mod c_args;
mod fmu_state;
mod guard;
mod instance;
mod logger;
mod resources;
mod snapshot;
mod state_machine;
mod status;

pub use c_args::{
    instance_name_error, null_argument, set_debug_logging, shortened, slice, slice_mut, string,
};
pub(crate) use fmu_state::fmu_state_functions;
pub use fmu_state::{
    deserialize_fmu_state, free_fmu_state, get_fmu_state, serialize_fmu_state, serialized_fmu_state_size,
    set_fmu_state,
};
pub(crate) use guard::instance_of;
pub use guard::{free_instance, guarded, with_instance};
pub use instance::{CallResult, Failure, Instance};
pub use logger::{Importer, Logger};
pub use state_machine::{Call, State};
pub use status::Status;
