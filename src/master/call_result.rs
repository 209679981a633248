//! What an FMI call the master makes gives back, in-process or from an isolated FMU's
//! process alike: its own file, so that the component and the isolated instance beneath
//! it share the types without importing each other.

use serde::{Deserialize, Serialize};

/// What a call that did not fail returned.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Returned {
    Ok,
    Warning,
    /// FMI 2.0's fmi2Pending (an asynchronous step), which this master does not wait for.
    Pending,
}

/// A failed FMI call: the call and what it returned (e.g. `fmi2Error`).
pub struct CallError {
    pub call: &'static str,
    pub status: &'static str,
    /// Discard or Error: the instance may still be set to a state saved before the call
    /// (after Fatal, or a platform mismatch, nothing may be called but free).
    pub recoverable: bool,
}

pub type CallResult = Result<Returned, CallError>;
