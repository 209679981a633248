//! What the FMI 2.0 and 3.0 C APIs share: the instance over a [`crate::fmus::Unit`]
//! with its state machine, checks and FMU states, the logger, and the guard that turns
//! a Rust panic into a fatal status and a log line. `fmi2` and `fmi3` only convert
//! their C arguments and delegate here.

mod fmu_state;
mod instance;
mod logger;
mod resources;
mod snapshot;
mod state_machine;

pub use fmu_state::{
    deserialize_fmu_state, free_fmu_state, get_fmu_state, serialize_fmu_state, serialized_fmu_state_size,
    set_fmu_state,
};
pub use instance::{CallResult, Failure, Instance};
pub use logger::{Importer, Logger};
pub use state_machine::{Call, State};

use std::ffi::{CStr, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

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

thread_local! {
    /// This thread is inside an FMI call, whose panic becomes a fatal status and a log line.
    static IN_CALL: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Runs `f` as the body of an FMI call: a panic inside is caught and logged by the
/// caller, and its message stays off the host's stderr (the default panic output is
/// kept for panics anywhere else in the process).
pub fn guarded<R>(f: impl FnOnce() -> R) -> std::thread::Result<R> {
    static HOOK: std::sync::Once = std::sync::Once::new();
    HOOK.call_once(|| {
        let default = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if !IN_CALL.with(|c| c.get()) {
                default(info);
            }
        }));
    });
    let outer = IN_CALL.with(|c| c.replace(true));
    let result = catch_unwind(AssertUnwindSafe(f));
    IN_CALL.with(|c| c.set(outer));
    result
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

/// A slice from a C array, `None` when the pointer is null but elements are promised.
///
/// # Safety
/// A non-null `ptr` points to `n` elements.
pub unsafe fn slice<'a, T>(ptr: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: the caller promises n elements.
        Some(unsafe { std::slice::from_raw_parts(ptr, n) })
    }
}

/// # Safety
/// A non-null `ptr` points to `n` writable elements.
pub unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: the caller promises n writable elements.
        Some(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
    }
}

pub fn null_argument(what: &str) -> CallResult {
    Err(Failure::error(format!("{what} is a null pointer")))
}

/// # Safety
/// A non-null `s` is a NUL-terminated string.
pub unsafe fn string(s: *const c_char) -> Option<String> {
    // SAFETY: as promised by the caller.
    (!s.is_null()).then(|| unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned())
}

/// The category names of a SetDebugLogging call, to hand to [`Instance::set_debug_logging`].
///
/// # Safety
/// A non-null `categories` holds `n` C strings.
pub unsafe fn set_debug_logging<I: Importer>(
    inst: &mut Instance<I>,
    logging_on: bool,
    n: usize,
    categories: *const *const c_char,
) -> CallResult {
    // SAFETY: n category strings.
    let Some(list) = (unsafe { slice(categories, n) }) else {
        return null_argument("categories");
    };
    // SAFETY: each a C string.
    let names: Option<Vec<String>> = list.iter().map(|&s| unsafe { string(s) }).collect();
    let Some(names) = names else {
        return null_argument("a category name");
    };
    inst.set_debug_logging(logging_on, &names)
}
