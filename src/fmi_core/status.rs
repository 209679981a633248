//! The status every FMI call returns.

/// fmi2Status and fmi3Status (the same codes), ordered by severity so that statuses
/// merge with `max`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
}
