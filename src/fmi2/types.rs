//! The FMI 2.0 C types (fmi2TypesPlatform.h, fmi2FunctionTypes.h).

use std::ffi::{c_char, c_int, c_void};

pub type Component = *mut c_void;
pub type ComponentEnvironment = *mut c_void;
pub type FmuState = *mut c_void;
pub type ValueReference = u32;
pub type Boolean = c_int;
pub type FmiString = *const c_char;

pub const TRUE: Boolean = 1;
pub const FALSE: Boolean = 0;

/// fmi2Status: FMI 2.0's fmi2Pending is never returned (steps are synchronous).
pub use crate::fmi_core::Status;

pub type Logger =
    Option<unsafe extern "C" fn(ComponentEnvironment, FmiString, c_int, FmiString, FmiString, ...)>;

#[repr(C)]
#[derive(Clone, Copy)]
pub struct CallbackFunctions {
    pub logger: Logger,
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(ComponentEnvironment, c_int)>,
    pub component_environment: ComponentEnvironment,
}

/// fmi2StatusKind
pub const DO_STEP_STATUS: c_int = 0;
pub const PENDING_STATUS: c_int = 1;
pub const LAST_SUCCESSFUL_TIME: c_int = 2;
pub const TERMINATED: c_int = 3;

/// fmi2Type
pub const CO_SIMULATION: c_int = 1;
