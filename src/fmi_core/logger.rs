//! Messages to the importer's logger: only when logging is on, only in declared
//! categories. How a message reaches the importer is the FMI version's [`Importer`].

use super::state_machine::State;
use super::status::Status;
use crate::contract::LOG_CATEGORIES;
use std::ffi::{CStr, CString};
use std::fmt;

/// The importer's side of one FMI version: its logger callback and the names of the
/// functions a message points the importer to.
pub trait Importer {
    /// The function that leaves the Error state by starting over.
    const RESET: &'static str;
    /// The function that leaves the Error state by restoring a saved state.
    const SET_FMU_STATE: &'static str;

    /// The name the version's standard gives `state`.
    fn state_name(state: State) -> &'static str;

    /// Hands one message to the importer's logger, if it gave one.
    fn emit(&self, status: Status, category: &CStr, message: &CStr);
}

pub struct Logger<I> {
    pub importer: I,
    pub logging_on: bool,
    pub enabled: [bool; LOG_CATEGORIES.len()],
}

impl<I: Importer> Logger<I> {
    pub fn new(importer: I, logging_on: bool) -> Self {
        Logger {
            importer,
            logging_on,
            enabled: [true; LOG_CATEGORIES.len()],
        }
    }

    pub fn log(&self, status: Status, category: usize, message: fmt::Arguments) {
        if !self.logging_on || !(self.enabled[category] || self.enabled[3]) {
            return;
        }
        let text = CString::new(message.to_string().replace('\0', " ")).expect("NULs replaced");
        let category = CString::new(LOG_CATEGORIES[category].0).expect("no NUL");
        self.importer.emit(status, &category, &text);
    }
}
