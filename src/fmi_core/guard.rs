//! The guard around every FMI call: a Rust panic inside becomes a fatal status and a
//! log line, never an unwind into the importer.

use super::instance::{CallResult, Instance};
use super::logger::Importer;
use super::state_machine::{Call, State};
use super::status::Status;
use std::ffi::c_void;
use std::panic::{AssertUnwindSafe, catch_unwind};

thread_local! {
    /// This thread is inside an FMI call, whose panic becomes a fatal status and a log line.
    static IN_CALL: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Runs `f` as the body of an FMI call: a panic inside is caught and logged by the
/// caller, and its message stays off the host's stderr (the default panic output is
/// kept for panics anywhere else in the process).
pub fn guarded<R>(f: impl FnOnce() -> R) -> std::thread::Result<R> {
    PREVIOUS_HOOK.get_or_init(|| {
        let previous = std::panic::take_hook();
        // A function item boxes without allocating, and the hook it replaces (std's
        // default, also a function item, in this library's own copy of std) is kept in a
        // static: loading and unloading the library leaks nothing.
        std::panic::set_hook(Box::new(silence_in_calls));
        previous
    });
    let outer = IN_CALL.with(|c| c.replace(true));
    let result = catch_unwind(AssertUnwindSafe(f));
    IN_CALL.with(|c| c.set(outer));
    result
}

type Hook = Box<dyn Fn(&std::panic::PanicHookInfo) + Sync + Send>;

/// The panic hook in place before the first FMI call, which panics outside calls reach.
static PREVIOUS_HOOK: std::sync::OnceLock<Hook> = std::sync::OnceLock::new();

fn silence_in_calls(info: &std::panic::PanicHookInfo) {
    if !IN_CALL.with(|c| c.get())
        && let Some(previous) = PREVIOUS_HOOK.get()
    {
        previous(info);
    }
}

/// Runs `body` on the instance behind `c` (named `function` in the log), catching panics.
pub fn with_instance<I: Importer>(
    c: *mut c_void,
    function: &str,
    call: Call,
    body: impl FnOnce(&mut Instance<I>) -> CallResult,
) -> Status {
    if c.is_null() {
        return Status::Error;
    }
    // SAFETY: a non-null instance is a pointer this library returned at instantiation.
    let instance = unsafe { &mut *(c as *mut Instance<I>) };
    match guarded(|| instance.call(function, call, body)) {
        Ok(status) => status,
        Err(payload) => {
            let reason = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            instance.state = State::Fatal;
            instance.logger.log(
                Status::Fatal,
                0,
                format_args!("{function}: internal error: {reason}"),
            );
            Status::Fatal
        }
    }
}

/// Declares `Instance`, one FMI version's instance over its importer type, and
/// `with_instance` ([`with_instance`] for that type), for the version's C functions.
macro_rules! instance_of {
    ($importer:ty) => {
        type Instance = $crate::fmi_core::Instance<$importer>;

        /// Runs `body` on the instance behind `c`, catching panics.
        fn with_instance(
            c: *mut std::ffi::c_void,
            function: &str,
            call: $crate::fmi_core::Call,
            body: impl FnOnce(&mut Instance) -> $crate::fmi_core::CallResult,
        ) -> $crate::fmi_core::Status {
            $crate::fmi_core::with_instance(c, function, call, body)
        }
    };
}

pub(crate) use instance_of;

/// Frees an instance this library returned at instantiation.
///
/// # Safety
/// `c` is null or such an instance, not used afterwards.
pub unsafe fn free_instance<I: Importer>(c: *mut c_void) {
    if !c.is_null() {
        // SAFETY: the box this library leaked at instantiation.
        let instance = unsafe { Box::from_raw(c as *mut Instance<I>) };
        let _ = guarded(move || drop(instance));
    }
}
