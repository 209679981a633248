//! The FMI 2.0 Co-Simulation C API. Every function converts its pointers, checks
//! them, and delegates to a safe [`Instance`] method; a Rust panic is caught here
//! and becomes fmi2Fatal with a log line, never an unwind into the importer.

mod instance;
mod logger;
mod resources;
mod snapshot;
mod state_machine;
pub mod types;

use instance::{CallResult, Instance};
use logger::Logger;
use snapshot::Snapshot;
use state_machine::{Call, State};
use std::ffi::{CStr, c_char, c_int};
use std::panic::{AssertUnwindSafe, catch_unwind};
use types::*;

use crate::contract::{Access, ValueType};

thread_local! {
    /// This thread is inside an FMI call, whose panic becomes fmi2Fatal and a log line.
    static IN_CALL: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Runs `f` as the body of an FMI call: a panic inside is caught and logged by the
/// caller, and its message stays off the host's stderr (the default panic output is
/// kept for panics anywhere else in the process).
fn guarded<R>(f: impl FnOnce() -> R) -> std::thread::Result<R> {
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

/// Runs `body` on the instance behind `c`, catching panics.
fn with_instance(
    c: Component,
    function: &str,
    call: Call,
    body: impl FnOnce(&mut Instance) -> CallResult,
) -> Status {
    if c.is_null() {
        return Status::Error;
    }
    // SAFETY: a non-null component is a pointer this library returned from fmi2Instantiate.
    let instance = unsafe { &mut *(c as *mut Instance) };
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

/// A slice from a C array, `None` when the pointer is null but elements are promised.
///
/// # Safety
/// A non-null `ptr` points to `n` elements.
unsafe fn slice<'a, T>(ptr: *const T, n: usize) -> Option<&'a [T]> {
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
unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: the caller promises n writable elements.
        Some(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
    }
}

fn null_argument(what: &str) -> CallResult {
    Err(Instance::fail(format!("{what} is a null pointer")))
}

/// # Safety
/// A non-null `s` is a NUL-terminated string.
unsafe fn string(s: FmiString) -> Option<String> {
    // SAFETY: as promised by the caller.
    (!s.is_null()).then(|| unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned())
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> FmiString {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> FmiString {
    c"2.0".as_ptr()
}

/// # Safety
/// FMI 2.0 calling conventions.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: FmiString,
    fmu_type: c_int,
    guid: FmiString,
    resource_location: FmiString,
    functions: *const CallbackFunctions,
    _visible: Boolean,
    logging_on: Boolean,
) -> Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: a non-null callback struct, copied as the importer may free it.
    let callbacks = unsafe { *functions };
    let result = guarded(|| {
        // SAFETY: C strings from the importer.
        let (name, guid, location) =
            unsafe { (string(instance_name), string(guid), string(resource_location)) };
        let name = name.unwrap_or_default();
        let refuse = |message: String| {
            let logger = Logger {
                instance_name: std::ffi::CString::new(name.replace('\0', " ")).expect("NULs replaced"),
                callbacks,
                logging_on: true,
                enabled: [true; 4],
            };
            logger.log(Status::Error, 0, format_args!("fmi2Instantiate: {message}"));
            std::ptr::null_mut()
        };
        if fmu_type != CO_SIMULATION {
            return refuse(format!(
                "fmuType {fmu_type} is not fmi2CoSimulation (1): this is a Co-Simulation FMU"
            ));
        }
        let (Some(guid), Some(location)) = (guid, location) else {
            return refuse("fmuGUID and fmuResourceLocation must not be null".into());
        };
        match Instance::instantiate(&name, &guid, &location, callbacks, logging_on != FALSE) {
            Ok(instance) => Box::into_raw(instance) as Component,
            Err((_, message)) => refuse(message),
        }
    });
    result.unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `c` came from fmi2Instantiate and is not used afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: Component) {
    if !c.is_null() {
        // SAFETY: the box this library leaked in fmi2Instantiate.
        let instance = unsafe { Box::from_raw(c as *mut Instance) };
        let _ = guarded(move || drop(instance));
    }
}

/// # Safety
/// FMI 2.0 calling conventions.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Component,
    logging_on: Boolean,
    n: usize,
    categories: *const FmiString,
) -> Status {
    with_instance(c, "fmi2SetDebugLogging", Call::SetDebugLogging, |inst| {
        // SAFETY: n category strings.
        let Some(list) = (unsafe { slice(categories, n) }) else {
            return null_argument("categories");
        };
        // SAFETY: each a C string.
        let names: Option<Vec<String>> = list.iter().map(|&s| unsafe { string(s) }).collect();
        let Some(names) = names else {
            return null_argument("a category name");
        };
        inst.set_debug_logging(logging_on != FALSE, &names)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2SetupExperiment(
    c: Component,
    _tolerance_defined: Boolean,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: Boolean,
    stop_time: f64,
) -> Status {
    with_instance(c, "fmi2SetupExperiment", Call::SetupExperiment, |inst| {
        inst.setup_experiment(start_time, (stop_time_defined != FALSE).then_some(stop_time))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2EnterInitializationMode(c: Component) -> Status {
    with_instance(
        c,
        "fmi2EnterInitializationMode",
        Call::EnterInitializationMode,
        Instance::enter_initialization_mode,
    )
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2ExitInitializationMode(c: Component) -> Status {
    with_instance(
        c,
        "fmi2ExitInitializationMode",
        Call::ExitInitializationMode,
        Instance::exit_initialization_mode,
    )
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2Terminate(c: Component) -> Status {
    with_instance(c, "fmi2Terminate", Call::Terminate, Instance::terminate)
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2Reset(c: Component) -> Status {
    with_instance(c, "fmi2Reset", Call::Reset, Instance::reset)
}

macro_rules! getter_setter {
    ($get:ident, $set:ident, $c_type:ty, $value_type:expr, $store:ident, $to_c:expr, $from_c:expr, $same:expr, $acceptable:expr) => {
        /// # Safety
        /// FMI 2.0 calling conventions: `vr` and `value` hold `nvr` elements.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            c: Component,
            vr: *const ValueReference,
            nvr: usize,
            value: *mut $c_type,
        ) -> Status {
            with_instance(c, stringify!($get), Call::Get, |inst| {
                // SAFETY: nvr elements each, as the standard requires.
                let (Some(vrs), Some(out)) = (unsafe { slice(vr, nvr) }, unsafe { slice_mut(value, nvr) })
                else {
                    return null_argument("vr or value");
                };
                inst.get($value_type, vrs, out, |v, k| $to_c(v.$store[k]))
            })
        }

        /// # Safety
        /// FMI 2.0 calling conventions: `vr` and `value` hold `nvr` elements.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            c: Component,
            vr: *const ValueReference,
            nvr: usize,
            value: *const $c_type,
        ) -> Status {
            with_instance(c, stringify!($set), Call::Set, |inst| {
                // SAFETY: nvr elements each, as the standard requires.
                let (Some(vrs), Some(new)) = (unsafe { slice(vr, nvr) }, unsafe { slice(value, nvr) }) else {
                    return null_argument("vr or value");
                };
                inst.set(
                    $value_type,
                    vrs,
                    new,
                    |v, k, x: $c_type| {
                        let x = $from_c(x);
                        !$same(std::mem::replace(&mut v.$store[k], x), x)
                    },
                    $acceptable,
                )
            })
        }
    };
}

getter_setter!(
    fmi2GetReal,
    fmi2SetReal,
    f64,
    ValueType::Real,
    reals,
    |x: f64| x,
    |x: f64| x,
    // Bit for bit: -0 and +0 can lead to different outputs (atan2).
    |a: f64, b: f64| a.to_bits() == b.to_bits(),
    |a: &Access, x: f64| a.accepts(x)
);
getter_setter!(
    fmi2GetInteger,
    fmi2SetInteger,
    c_int,
    ValueType::Integer,
    integers,
    |x: i32| x,
    |x: c_int| x,
    |a: i32, b: i32| a == b,
    |_: &Access, _| true
);
getter_setter!(
    fmi2GetBoolean,
    fmi2SetBoolean,
    Boolean,
    ValueType::Boolean,
    booleans,
    |x: bool| x as Boolean,
    |x: Boolean| x != FALSE,
    |a: bool, b: bool| a == b,
    |_: &Access, _| true
);

/// The String getters and setters: this FMU has no String variable, so any but an
/// empty list of them is an error.
fn no_strings(c: Component, function: &str, call: Call, nvr: usize) -> Status {
    with_instance(c, function, call, |inst| {
        if nvr == 0 {
            Ok(Status::Ok)
        } else {
            inst.unsupported("a String variable (this FMU has none)")
        }
    })
}

/// # Safety
/// FMI 2.0 calling conventions.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: Component,
    _vr: *const ValueReference,
    nvr: usize,
    _value: *mut FmiString,
) -> Status {
    no_strings(c, "fmi2GetString", Call::Get, nvr)
}

/// # Safety
/// FMI 2.0 calling conventions.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: Component,
    _vr: *const ValueReference,
    nvr: usize,
    _value: *const FmiString,
) -> Status {
    no_strings(c, "fmi2SetString", Call::Set, nvr)
}

/// # Safety
/// FMI 2.0 calling conventions.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Component, state: *mut FmuState) -> Status {
    with_instance(c, "fmi2GetFMUstate", Call::FmuState, |inst| {
        if state.is_null() {
            return null_argument("FMUstate");
        }
        // SAFETY: a writable FMUstate slot; non-null contents are a snapshot we made.
        unsafe {
            if (*state).is_null() {
                *state = Box::into_raw(Box::new(inst.snapshot())) as FmuState;
            } else {
                inst.snapshot_into(&mut *(*state as *mut Snapshot));
            }
        }
        Ok(Status::Ok)
    })
}

/// # Safety
/// FMI 2.0 calling conventions.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Component, state: FmuState) -> Status {
    with_instance(c, "fmi2SetFMUstate", Call::FmuState, |inst| {
        if state.is_null() {
            return null_argument("FMUstate");
        }
        // SAFETY: an FMUstate made by fmi2GetFMUstate or fmi2DeSerializeFMUstate.
        inst.restore(unsafe { &*(state as *const Snapshot) })
    })
}

/// # Safety
/// FMI 2.0 calling conventions.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: Component, state: *mut FmuState) -> Status {
    with_instance(c, "fmi2FreeFMUstate", Call::FmuState, |_| {
        // SAFETY: a slot holding null or a snapshot this library allocated.
        unsafe {
            if !state.is_null() && !(*state).is_null() {
                drop(Box::from_raw(*state as *mut Snapshot));
                *state = std::ptr::null_mut();
            }
        }
        Ok(Status::Ok)
    })
}

/// # Safety
/// FMI 2.0 calling conventions.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Component,
    state: FmuState,
    size: *mut usize,
) -> Status {
    with_instance(c, "fmi2SerializedFMUstateSize", Call::FmuState, |_| {
        if state.is_null() || size.is_null() {
            return null_argument("FMUstate or size");
        }
        // SAFETY: a snapshot this library made, and a writable size.
        unsafe { *size = (*(state as *const Snapshot)).serialized_size() };
        Ok(Status::Ok)
    })
}

/// # Safety
/// FMI 2.0 calling conventions.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Component,
    state: FmuState,
    bytes: *mut c_char,
    size: usize,
) -> Status {
    with_instance(c, "fmi2SerializeFMUstate", Call::FmuState, |_| {
        if state.is_null() {
            return null_argument("FMUstate");
        }
        // SAFETY: size writable bytes, and a snapshot this library made.
        let Some(out) = (unsafe { slice_mut(bytes as *mut u8, size) }) else {
            return null_argument("serializedState");
        };
        unsafe { &*(state as *const Snapshot) }
            .serialize(out)
            .map(|()| Status::Ok)
            .map_err(Instance::fail)
    })
}

/// # Safety
/// FMI 2.0 calling conventions.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Component,
    bytes: *const c_char,
    size: usize,
    state: *mut FmuState,
) -> Status {
    with_instance(c, "fmi2DeSerializeFMUstate", Call::FmuState, |inst| {
        // SAFETY: size readable bytes.
        let Some(input) = (unsafe { slice(bytes as *const u8, size) }) else {
            return null_argument("serializedState");
        };
        if state.is_null() {
            return null_argument("FMUstate");
        }
        let mut snapshot = inst.blank_snapshot();
        snapshot.deserialize(input).map_err(Instance::fail)?;
        // SAFETY: a writable FMUstate slot; a non-null one holds a snapshot we made.
        unsafe {
            if (*state).is_null() {
                *state = Box::into_raw(Box::new(snapshot)) as FmuState;
            } else {
                *(*state as *mut Snapshot) = snapshot;
            }
        }
        Ok(Status::Ok)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetDirectionalDerivative(
    c: Component,
    _unknowns: *const ValueReference,
    _n_unknowns: usize,
    _knowns: *const ValueReference,
    _n_knowns: usize,
    _dv_known: *const f64,
    _dv_unknown: *mut f64,
) -> Status {
    with_instance(
        c,
        "fmi2GetDirectionalDerivative",
        Call::DirectionalDerivative,
        |inst| inst.unsupported("fmi2GetDirectionalDerivative"),
    )
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2SetRealInputDerivatives(
    c: Component,
    _vr: *const ValueReference,
    _nvr: usize,
    _order: *const c_int,
    _value: *const f64,
) -> Status {
    with_instance(c, "fmi2SetRealInputDerivatives", Call::InputDerivatives, |inst| {
        inst.unsupported("fmi2SetRealInputDerivatives (inputs are held constant over a step)")
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetRealOutputDerivatives(
    c: Component,
    _vr: *const ValueReference,
    _nvr: usize,
    _order: *const c_int,
    _value: *mut f64,
) -> Status {
    with_instance(
        c,
        "fmi2GetRealOutputDerivatives",
        Call::OutputDerivatives,
        |inst| inst.unsupported("fmi2GetRealOutputDerivatives"),
    )
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2DoStep(
    c: Component,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior: Boolean,
) -> Status {
    with_instance(c, "fmi2DoStep", Call::DoStep, |inst| {
        inst.do_step(current_communication_point, communication_step_size)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2CancelStep(c: Component) -> Status {
    with_instance(c, "fmi2CancelStep", Call::Status, |inst| {
        inst.unsupported("fmi2CancelStep (steps are synchronous)")
    })
}

/// The status getters: the status of kind `wanted` is written to `value`, any other
/// kind is fmi2Discard.
///
/// # Safety
/// A non-null `value` is writable.
unsafe fn write_status<T>(
    c: Component,
    function: &str,
    kind: c_int,
    wanted: c_int,
    value: *mut T,
    status: impl FnOnce(&Instance) -> T,
) -> Status {
    with_instance(c, function, Call::Status, |inst| {
        if kind != wanted {
            return Ok(Status::Discard);
        }
        if value.is_null() {
            return null_argument("value");
        }
        // SAFETY: as promised by the caller.
        unsafe { *value = status(inst) };
        Ok(Status::Ok)
    })
}

/// # Safety
/// FMI 2.0 calling conventions.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(c: Component, kind: c_int, value: *mut Status) -> Status {
    // SAFETY: the importer passes a writable status. Steps are synchronous, so the
    // last one has completed.
    unsafe { write_status(c, "fmi2GetStatus", kind, DO_STEP_STATUS, value, |_| Status::Ok) }
}

/// # Safety
/// FMI 2.0 calling conventions.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(c: Component, kind: c_int, value: *mut f64) -> Status {
    // SAFETY: the importer passes a writable double.
    unsafe {
        write_status(
            c,
            "fmi2GetRealStatus",
            kind,
            LAST_SUCCESSFUL_TIME,
            value,
            Instance::time,
        )
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetIntegerStatus(c: Component, _kind: c_int, _value: *mut c_int) -> Status {
    with_instance(c, "fmi2GetIntegerStatus", Call::Status, |_| Ok(Status::Discard))
}

/// # Safety
/// FMI 2.0 calling conventions.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(c: Component, kind: c_int, value: *mut Boolean) -> Status {
    with_instance(c, "fmi2GetBooleanStatus", Call::Status, |_| {
        if kind != TERMINATED {
            return Ok(Status::Discard);
        }
        if value.is_null() {
            return null_argument("value");
        }
        // SAFETY: a writable boolean; the FMU never asks to end the simulation.
        unsafe { *value = FALSE };
        Ok(Status::Ok)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetStringStatus(c: Component, _kind: c_int, _value: *mut FmiString) -> Status {
    with_instance(c, "fmi2GetStringStatus", Call::Status, |_| Ok(Status::Discard))
}
