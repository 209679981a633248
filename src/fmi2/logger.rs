//! The FMI 2.0 logger callback, always called through a "%s" format so that a
//! message is never a format string.

use super::types::CallbackFunctions;
use crate::fmi_core::{Importer, State, Status};
use std::ffi::{CStr, CString};

pub struct Fmi2Importer {
    pub instance_name: CString,
    pub callbacks: CallbackFunctions,
}

impl Importer for Fmi2Importer {
    const RESET: &'static str = "fmi2Reset";
    const SET_FMU_STATE: &'static str = "fmi2SetFMUstate";

    fn state_name(state: State) -> &'static str {
        match state {
            State::Instantiated => "Instantiated",
            State::InitializationMode => "InitializationMode",
            State::StepComplete => "StepComplete",
            State::Terminated => "Terminated",
            State::Error => "Error",
            State::Fatal => "Fatal",
        }
    }

    fn emit(&self, status: Status, category: &CStr, message: &CStr) {
        let Some(logger) = self.callbacks.logger else {
            return;
        };
        // SAFETY: a logger supplied at instantiation, called with valid C strings.
        unsafe {
            logger(
                self.callbacks.component_environment,
                self.instance_name.as_ptr(),
                status as i32,
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            )
        }
    }
}
