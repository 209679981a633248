//! Messages to the importer's logger: only when logging is on, only in declared
//! categories, always through a "%s" format so a message is never a format string.

use super::types::{CallbackFunctions, Status};
use crate::contract::LOG_CATEGORIES;
use std::ffi::CString;
use std::fmt;

pub struct Logger {
    pub instance_name: CString,
    pub callbacks: CallbackFunctions,
    pub logging_on: bool,
    pub enabled: [bool; LOG_CATEGORIES.len()],
}

impl Logger {
    pub fn log(&self, status: Status, category: usize, message: fmt::Arguments) {
        if !self.logging_on || !(self.enabled[category] || self.enabled[3]) {
            return;
        }
        let Some(logger) = self.callbacks.logger else {
            return;
        };
        let text = CString::new(message.to_string().replace('\0', " ")).expect("NULs replaced");
        let category = CString::new(LOG_CATEGORIES[category].0).expect("no NUL");
        // SAFETY: a logger supplied at instantiation, called with valid C strings.
        unsafe {
            logger(
                self.callbacks.component_environment,
                self.instance_name.as_ptr(),
                status as i32,
                category.as_ptr(),
                c"%s".as_ptr(),
                text.as_ptr(),
            )
        }
    }
}
