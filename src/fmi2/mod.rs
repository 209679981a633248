//! The FMI 2.0 Co-Simulation C API. Every function converts its pointers, checks
//! them, and delegates to a safe method of the instance `fmi_core` shares with FMI
//! 3.0; a Rust panic is caught there and becomes fmi2Fatal with a log line, never an
//! unwind into the importer.

mod logger;
mod resources;
pub mod types;

use crate::contract::{Access, ValueType};
use crate::fmi_core::{
    self, Call, Logger, instance_name_error, null_argument, shortened, slice, slice_mut, string,
};
use logger::Fmi2Importer;
use resources::resource_dir;
use std::ffi::{c_char, c_int};
use types::*;

fmi_core::instance_of!(Fmi2Importer);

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
    let result = fmi_core::guarded(|| {
        // SAFETY: C strings from the importer.
        let (name, guid, location) =
            unsafe { (string(instance_name), string(guid), string(resource_location)) };
        let name = name.unwrap_or_default();
        let logger = |logging_on| {
            let importer = Fmi2Importer {
                instance_name: std::ffi::CString::new(shortened(&name).replace('\0', " "))
                    .expect("NULs replaced"),
                callbacks,
            };
            Logger::new(importer, logging_on)
        };
        let refuse = |logger: Logger<Fmi2Importer>, message: String| {
            Logger {
                logging_on: true,
                ..logger
            }
            .log(Status::Error, 0, format_args!("fmi2Instantiate: {message}"));
            std::ptr::null_mut()
        };
        if fmu_type != CO_SIMULATION {
            return refuse(
                logger(true),
                format!("fmuType {fmu_type} is not fmi2CoSimulation (1): this is a Co-Simulation FMU"),
            );
        }
        if let Some(message) = instance_name_error(&name) {
            return refuse(logger(true), message);
        }
        let (Some(guid), Some(location)) = (guid, location) else {
            return refuse(
                logger(true),
                "fmuGUID and fmuResourceLocation must not be null".into(),
            );
        };
        let dir = match resource_dir(&location) {
            Ok(dir) => dir,
            Err(message) => return refuse(logger(true), message),
        };
        match Instance::instantiate(&guid, &dir, logger(logging_on != FALSE)) {
            Ok(instance) => Box::into_raw(instance) as Component,
            Err((logger, message)) => refuse(logger, message),
        }
    });
    result.unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `c` came from fmi2Instantiate and is not used afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: Component) {
    // SAFETY: as the caller promises.
    unsafe { fmi_core::free_instance::<Fmi2Importer>(c) }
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
        unsafe { fmi_core::set_debug_logging(inst, logging_on != FALSE, n, categories) }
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
                inst.get($value_type, vrs.iter().copied(), out, |v, k| {
                    $to_c(v.$store[k])
                })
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
                    vrs.iter().copied(),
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

fmi_core::fmu_state_functions!(
    Fmi2Importer,
    c_char,
    fmi2GetFMUstate,
    fmi2SetFMUstate,
    fmi2FreeFMUstate,
    fmi2SerializedFMUstateSize,
    fmi2SerializeFMUstate,
    fmi2DeSerializeFMUstate
);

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
