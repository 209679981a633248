//! The FMI 3.0 logMessage callback.

use super::types::{InstanceEnvironment, LogMessageCallback};
use crate::fmi_core::{Importer, State, Status};
use std::ffi::CStr;

pub struct Fmi3Importer {
    pub environment: InstanceEnvironment,
    pub log_message: LogMessageCallback,
}

impl Importer for Fmi3Importer {
    const RESET: &'static str = "fmi3Reset";
    const SET_FMU_STATE: &'static str = "fmi3SetFMUState";

    /// FMI 3.0 Co-Simulation's names (section 4.2.1); without Event Mode, the core's
    /// StepComplete is Step Mode.
    fn state_name(state: State) -> &'static str {
        match state {
            State::Instantiated => "Instantiated",
            State::InitializationMode => "Initialization Mode",
            State::StepComplete => "Step Mode",
            State::Terminated => "Terminated",
            State::Error => "Error",
            State::Fatal => "Fatal",
        }
    }

    fn emit(&self, status: Status, category: &CStr, message: &CStr) {
        let Some(log_message) = self.log_message else {
            return;
        };
        // SAFETY: a callback supplied at instantiation, called with valid C strings.
        unsafe { log_message(self.environment, status, category.as_ptr(), message.as_ptr()) }
    }
}
