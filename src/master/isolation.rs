//! Which FMUs `simulate --isolate` runs in processes of their own, and how they are
//! limited: what the master's options say, on every platform (`isolated` is the instance
//! itself, Unix's; elsewhere `isolated_unsupported` refuses).

use std::path::PathBuf;
use std::time::Duration;

/// The hidden subcommand of `robofmu` that serves one isolated FMU.
pub const HOST_COMMAND: &str = "fmu-host";

/// Which FMUs run in processes of their own, and how they are limited.
#[derive(Clone, Debug)]
pub struct Isolation {
    /// The `robofmu` program, run as `robofmu fmu-host`.
    pub host: PathBuf,
    /// Every FMU, robofmu's too (else only those another tool generated).
    pub all: bool,
    /// The longest an FMU call may take before its process is killed.
    pub call_timeout: Duration,
    /// The address space of each FMU's process (RLIMIT_AS), in MB.
    pub memory_limit_mb: u64,
}

impl Isolation {
    /// Whether an FMU runs isolated: robofmu's own (`robofmus`) only with `all`.
    pub fn isolates(&self, robofmus: bool) -> bool {
        self.all || !robofmus
    }
}

/// Why an isolated instance was not made.
pub enum NotStarted {
    /// The host could not be run.
    NoHost(String),
    /// The host said why the FMU was not loaded or instantiated: the whole message, with
    /// the component and the FMU's last log lines.
    Refused(String),
    /// Its process ended (`how`) during `call`.
    Ended { call: &'static str, how: String },
}
