//! The FMI 3.0 C types (fmi3PlatformTypes.h, fmi3FunctionTypes.h).

use std::ffi::{c_char, c_void};

pub use crate::fmi_core::Status;

pub type Instance = *mut c_void;
pub type InstanceEnvironment = *mut c_void;
pub type FmuState = *mut c_void;
pub type ValueReference = u32;
pub type FmiString = *const c_char;

/// fmi3LogMessageCallback
pub type LogMessageCallback = Option<unsafe extern "C" fn(InstanceEnvironment, Status, FmiString, FmiString)>;

/// fmi3IntermediateUpdateCallback (never called: providesIntermediateUpdate = false)
pub type IntermediateUpdateCallback =
    Option<unsafe extern "C" fn(InstanceEnvironment, f64, bool, bool, bool, bool, *mut bool, *mut f64)>;

/// fmi3ClockUpdateCallback, fmi3LockPreemptionCallback, fmi3UnlockPreemptionCallback
/// (Scheduled Execution, which this FMU does not offer).
pub type ScheduledExecutionCallback = Option<unsafe extern "C" fn()>;
