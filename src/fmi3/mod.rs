//! The FMI 3.0 Co-Simulation C API (fmi3Functions.h) over the instance `fmi_core`
//! shares with FMI 2.0: every function converts its pointers, checks them and
//! delegates; a Rust panic becomes fmi3Fatal with a log line. The FMU has no Event
//! Mode, no intermediate update and no clocks: after fmi3ExitInitializationMode it is
//! in Step Mode (the core's StepComplete). A value reference names a whole array
//! (see [`crate::contract::Group::reference`]); 0 is `time`.

mod logger;
pub mod types;
mod values;

use crate::contract::{Access, ValueType};
use crate::fmi_core::{
    self, Call, Logger, Status, instance_name_error, null_argument, slice, slice_mut, string,
};
use logger::Fmi3Importer;
use std::path::PathBuf;
use types::*;

fmi_core::instance_of!(Fmi3Importer);

#[unsafe(no_mangle)]
pub extern "C" fn fmi3GetVersion() -> FmiString {
    c"3.0".as_ptr()
}

/// Logs why an instantiation is refused and returns no instance.
fn refuse(logger: Logger<Fmi3Importer>, function: &str, message: &str) -> types::Instance {
    Logger {
        logging_on: true,
        ..logger
    }
    .log(Status::Error, 0, format_args!("{function}: {message}"));
    std::ptr::null_mut()
}

/// # Safety
/// FMI 3.0 calling conventions.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instance_name: FmiString,
    instantiation_token: FmiString,
    resource_path: FmiString,
    _visible: bool,
    logging_on: bool,
    event_mode_used: bool,
    _early_return_allowed: bool,
    _required_intermediate_variables: *const ValueReference,
    _n_required_intermediate_variables: usize,
    instance_environment: InstanceEnvironment,
    log_message: LogMessageCallback,
    _intermediate_update: IntermediateUpdateCallback,
) -> types::Instance {
    let result = fmi_core::guarded(|| {
        let logger = |logging_on| {
            Logger::new(
                Fmi3Importer {
                    environment: instance_environment,
                    log_message,
                },
                logging_on,
            )
        };
        let function = "fmi3InstantiateCoSimulation";
        if event_mode_used {
            return refuse(
                logger(true),
                function,
                "eventModeUsed is true, but this FMU has no Event Mode (hasEventMode = false)",
            );
        }
        // SAFETY: C strings from the importer.
        let (name, token, path) = unsafe {
            (
                string(instance_name),
                string(instantiation_token),
                string(resource_path),
            )
        };
        if let Some(message) = instance_name_error(&name.unwrap_or_default()) {
            return refuse(logger(true), function, &message);
        }
        let (Some(token), Some(path)) = (token, path) else {
            return refuse(
                logger(true),
                function,
                "instantiationToken and resourcePath must not be null: the FMU reads its resources",
            );
        };
        // Early returns are never taken (mightReturnEarlyFromDoStep = false), so
        // earlyReturnAllowed changes nothing; no variable is updated intermediately.
        match Instance::instantiate(&token, &PathBuf::from(path), logger(logging_on)) {
            Ok(instance) => Box::into_raw(instance) as types::Instance,
            Err((logger, message)) => refuse(logger, function, &message),
        }
    });
    result.unwrap_or(std::ptr::null_mut())
}

/// Refuses an interface other than Co-Simulation.
fn co_simulation_only(
    environment: InstanceEnvironment,
    log_message: LogMessageCallback,
    function: &str,
) -> types::Instance {
    let importer = Fmi3Importer {
        environment,
        log_message,
    };
    refuse(
        Logger::new(importer, true),
        function,
        "this FMU offers Co-Simulation only",
    )
}

/// # Safety
/// FMI 3.0 calling conventions.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    _instance_name: FmiString,
    _instantiation_token: FmiString,
    _resource_path: FmiString,
    _visible: bool,
    _logging_on: bool,
    instance_environment: InstanceEnvironment,
    log_message: LogMessageCallback,
) -> types::Instance {
    co_simulation_only(instance_environment, log_message, "fmi3InstantiateModelExchange")
}

/// # Safety
/// FMI 3.0 calling conventions.
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _instance_name: FmiString,
    _instantiation_token: FmiString,
    _resource_path: FmiString,
    _visible: bool,
    _logging_on: bool,
    instance_environment: InstanceEnvironment,
    log_message: LogMessageCallback,
    _clock_update: ScheduledExecutionCallback,
    _lock_preemption: ScheduledExecutionCallback,
    _unlock_preemption: ScheduledExecutionCallback,
) -> types::Instance {
    co_simulation_only(
        instance_environment,
        log_message,
        "fmi3InstantiateScheduledExecution",
    )
}

/// # Safety
/// `c` came from fmi3InstantiateCoSimulation and is not used afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeInstance(c: types::Instance) {
    // SAFETY: as the caller promises.
    unsafe { fmi_core::free_instance::<Fmi3Importer>(c) }
}

/// # Safety
/// FMI 3.0 calling conventions.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    c: types::Instance,
    logging_on: bool,
    n: usize,
    categories: *const FmiString,
) -> Status {
    with_instance(c, "fmi3SetDebugLogging", Call::SetDebugLogging, |inst| {
        // SAFETY: n category strings.
        unsafe { fmi_core::set_debug_logging(inst, logging_on, n, categories) }
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi3EnterInitializationMode(
    c: types::Instance,
    _tolerance_defined: bool,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: bool,
    stop_time: f64,
) -> Status {
    with_instance(
        c,
        "fmi3EnterInitializationMode",
        Call::EnterInitializationMode,
        |inst| {
            inst.setup_experiment(start_time, stop_time_defined.then_some(stop_time))?;
            inst.enter_initialization_mode()
        },
    )
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi3ExitInitializationMode(c: types::Instance) -> Status {
    with_instance(
        c,
        "fmi3ExitInitializationMode",
        Call::ExitInitializationMode,
        Instance::exit_initialization_mode,
    )
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi3Terminate(c: types::Instance) -> Status {
    with_instance(c, "fmi3Terminate", Call::Terminate, Instance::terminate)
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi3Reset(c: types::Instance) -> Status {
    with_instance(c, "fmi3Reset", Call::Reset, Instance::reset)
}

macro_rules! getter_setter {
    ($get:ident, $set:ident, $c_type:ty, $value_type:expr, $store:ident, $from_time:expr, $same:expr, $acceptable:expr) => {
        /// # Safety
        /// FMI 3.0 calling conventions: `vr` holds `nvr` references, `value` `n_values` values.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            c: types::Instance,
            vr: *const ValueReference,
            nvr: usize,
            value: *mut $c_type,
            n_values: usize,
        ) -> Status {
            with_instance(c, stringify!($get), Call::Get, |inst| {
                // SAFETY: as the standard requires.
                let (Some(vrs), Some(out)) = (unsafe { slice(vr, nvr) }, unsafe {
                    slice_mut(value, n_values)
                }) else {
                    return null_argument("valueReferences or values");
                };
                values::get(inst, $value_type, vrs, out, |v, k| v.$store[k], $from_time)
            })
        }

        /// # Safety
        /// FMI 3.0 calling conventions: `vr` holds `nvr` references, `value` `n_values` values.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            c: types::Instance,
            vr: *const ValueReference,
            nvr: usize,
            value: *const $c_type,
            n_values: usize,
        ) -> Status {
            with_instance(c, stringify!($set), Call::Set, |inst| {
                // SAFETY: as the standard requires.
                let (Some(vrs), Some(new)) = (unsafe { slice(vr, nvr) }, unsafe { slice(value, n_values) })
                else {
                    return null_argument("valueReferences or values");
                };
                values::set(
                    inst,
                    $value_type,
                    vrs,
                    new,
                    |v, k, x: $c_type| !$same(std::mem::replace(&mut v.$store[k], x), x),
                    $acceptable,
                )
            })
        }
    };
}

getter_setter!(
    fmi3GetFloat64,
    fmi3SetFloat64,
    f64,
    ValueType::Real,
    reals,
    Some(|t: f64| t),
    // Bit for bit: -0 and +0 can lead to different outputs (atan2).
    |a: f64, b: f64| a.to_bits() == b.to_bits(),
    |a: &Access, x: f64| a.accepts(x)
);
getter_setter!(
    fmi3GetInt32,
    fmi3SetInt32,
    i32,
    ValueType::Integer,
    integers,
    None,
    |a: i32, b: i32| a == b,
    |_: &Access, _| true
);
getter_setter!(
    fmi3GetBoolean,
    fmi3SetBoolean,
    bool,
    ValueType::Boolean,
    booleans,
    None,
    |a: bool, b: bool| a == b,
    |_: &Access, _| true
);

/// The getters and setters of the types this FMU has no variable of: any but an
/// empty list of references is an error.
fn none_of_type(c: types::Instance, function: &str, call: Call, nvr: usize, type_name: &str) -> Status {
    with_instance(c, function, call, |inst| {
        if nvr == 0 {
            Ok(Status::Ok)
        } else {
            inst.unsupported(&format!("a {type_name} variable (this FMU has none)"))
        }
    })
}

macro_rules! no_variables {
    ($($function:ident($($arg:ident: $type:ty),*) $call:ident $name:literal;)*) => {$(
        /// # Safety
        /// FMI 3.0 calling conventions.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $function(
            c: types::Instance,
            vr: *const ValueReference,
            nvr: usize,
            $($arg: $type),*
        ) -> Status {
            let _ = vr;
            $(let _ = $arg;)*
            none_of_type(c, stringify!($function), Call::$call, nvr, $name)
        }
    )*};
}

no_variables! {
    fmi3GetFloat32(value: *mut f32, n_values: usize) Get "Float32";
    fmi3SetFloat32(value: *const f32, n_values: usize) Set "Float32";
    fmi3GetInt8(value: *mut i8, n_values: usize) Get "Int8";
    fmi3SetInt8(value: *const i8, n_values: usize) Set "Int8";
    fmi3GetUInt8(value: *mut u8, n_values: usize) Get "UInt8";
    fmi3SetUInt8(value: *const u8, n_values: usize) Set "UInt8";
    fmi3GetInt16(value: *mut i16, n_values: usize) Get "Int16";
    fmi3SetInt16(value: *const i16, n_values: usize) Set "Int16";
    fmi3GetUInt16(value: *mut u16, n_values: usize) Get "UInt16";
    fmi3SetUInt16(value: *const u16, n_values: usize) Set "UInt16";
    fmi3GetUInt32(value: *mut u32, n_values: usize) Get "UInt32";
    fmi3SetUInt32(value: *const u32, n_values: usize) Set "UInt32";
    fmi3GetInt64(value: *mut i64, n_values: usize) Get "Int64";
    fmi3SetInt64(value: *const i64, n_values: usize) Set "Int64";
    fmi3GetUInt64(value: *mut u64, n_values: usize) Get "UInt64";
    fmi3SetUInt64(value: *const u64, n_values: usize) Set "UInt64";
    fmi3GetString(value: *mut FmiString, n_values: usize) Get "String";
    fmi3SetString(value: *const FmiString, n_values: usize) Set "String";
    fmi3GetBinary(sizes: *mut usize, value: *mut *const u8, n_values: usize) Get "Binary";
    fmi3SetBinary(sizes: *const usize, value: *const *const u8, n_values: usize) Set "Binary";
    fmi3GetClock(value: *mut bool) Get "Clock";
    fmi3SetClock(value: *const bool) Set "Clock";
}

fmi_core::fmu_state_functions!(
    Fmi3Importer,
    u8,
    fmi3GetFMUState,
    fmi3SetFMUState,
    fmi3FreeFMUState,
    fmi3SerializedFMUStateSize,
    fmi3SerializeFMUState,
    fmi3DeserializeFMUState
);

/// # Safety
/// FMI 3.0 calling conventions: the four results are writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DoStep(
    c: types::Instance,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior_to_current_point: bool,
    event_handling_needed: *mut bool,
    terminate_simulation: *mut bool,
    early_return: *mut bool,
    last_successful_time: *mut f64,
) -> Status {
    let results = [event_handling_needed, terminate_simulation, early_return];
    let status = with_instance(c, "fmi3DoStep", Call::DoStep, |inst| {
        if results.iter().any(|p| p.is_null()) || last_successful_time.is_null() {
            return null_argument(
                "eventHandlingNeeded, terminateSimulation, earlyReturn or lastSuccessfulTime",
            );
        }
        inst.do_step(current_communication_point, communication_step_size)
    });
    if c.is_null() || results.iter().any(|p| p.is_null()) || last_successful_time.is_null() {
        return status;
    }
    // SAFETY: writable results, and an instance this library made (a step that failed
    // left its time where it was).
    unsafe {
        *event_handling_needed = false;
        *terminate_simulation = status >= Status::Error;
        *early_return = false;
        *last_successful_time = (*(c as *const Instance)).time();
    }
    status
}

/// The functions of what this FMU does not offer (Event Mode, Configuration Mode,
/// clocks, Model Exchange, Scheduled Execution, derivatives): each is an error that
/// says so.
macro_rules! unsupported {
    ($($function:ident($($arg:ident: $type:ty),*) $what:literal;)*) => {$(
        #[unsafe(no_mangle)]
        pub extern "C" fn $function(c: types::Instance, $($arg: $type),*) -> Status {
            $(let _ = $arg;)*
            with_instance(c, stringify!($function), Call::Unsupported, |inst| inst.unsupported($what))
        }
    )*};
}

unsupported! {
    fmi3EnterEventMode() "Event Mode (hasEventMode = false)";
    fmi3EnterStepMode() "fmi3EnterStepMode (without Event Mode the FMU is in Step Mode after initialization)";
    fmi3EnterConfigurationMode() "Configuration Mode (the FMU has no structural parameters)";
    fmi3ExitConfigurationMode() "Configuration Mode (the FMU has no structural parameters)";
    fmi3EvaluateDiscreteStates() "fmi3EvaluateDiscreteStates (Model Exchange)";
    fmi3UpdateDiscreteStates(
        discrete_states_need_update: *mut bool,
        terminate_simulation: *mut bool,
        nominals_changed: *mut bool,
        values_changed: *mut bool,
        next_event_time_defined: *mut bool,
        next_event_time: *mut f64
    ) "Event Mode (hasEventMode = false)";
    fmi3EnterContinuousTimeMode() "Model Exchange";
    fmi3CompletedIntegratorStep(
        no_set_fmu_state_prior: bool,
        enter_event_mode: *mut bool,
        terminate_simulation: *mut bool
    ) "Model Exchange";
    fmi3SetTime(time: f64) "Model Exchange";
    fmi3SetContinuousStates(states: *const f64, n: usize) "Model Exchange";
    fmi3GetContinuousStateDerivatives(derivatives: *mut f64, n: usize) "Model Exchange";
    fmi3GetEventIndicators(indicators: *mut f64, n: usize) "Model Exchange";
    fmi3GetContinuousStates(states: *mut f64, n: usize) "Model Exchange";
    fmi3GetNominalsOfContinuousStates(nominals: *mut f64, n: usize) "Model Exchange";
    fmi3GetNumberOfEventIndicators(n: *mut usize) "Model Exchange";
    fmi3GetNumberOfContinuousStates(n: *mut usize) "Model Exchange";
    fmi3ActivateModelPartition(clock: ValueReference, time: f64) "Scheduled Execution";
    fmi3GetNumberOfVariableDependencies(vr: ValueReference, n: *mut usize)
        "fmi3GetNumberOfVariableDependencies (providesPerElementDependencies = false)";
    fmi3GetVariableDependencies(
        dependent: ValueReference,
        element_indices_of_dependent: *mut usize,
        independents: *mut ValueReference,
        element_indices_of_independents: *mut usize,
        dependency_kinds: *mut i32,
        n: usize
    ) "fmi3GetVariableDependencies (providesPerElementDependencies = false)";
    fmi3GetDirectionalDerivative(
        unknowns: *const ValueReference,
        n_unknowns: usize,
        knowns: *const ValueReference,
        n_knowns: usize,
        seed: *const f64,
        n_seed: usize,
        sensitivity: *mut f64,
        n_sensitivity: usize
    ) "fmi3GetDirectionalDerivative (providesDirectionalDerivatives = false)";
    fmi3GetAdjointDerivative(
        unknowns: *const ValueReference,
        n_unknowns: usize,
        knowns: *const ValueReference,
        n_knowns: usize,
        seed: *const f64,
        n_seed: usize,
        sensitivity: *mut f64,
        n_sensitivity: usize
    ) "fmi3GetAdjointDerivative (providesAdjointDerivatives = false)";
    fmi3GetOutputDerivatives(
        vr: *const ValueReference,
        nvr: usize,
        orders: *const i32,
        values: *mut f64,
        n_values: usize
    ) "fmi3GetOutputDerivatives (maxOutputDerivativeOrder = 0)";
    fmi3GetIntervalDecimal(vr: *const ValueReference, nvr: usize, intervals: *mut f64, qualifiers: *mut i32)
        "clocks (the FMU has none)";
    fmi3GetIntervalFraction(
        vr: *const ValueReference,
        nvr: usize,
        counters: *mut u64,
        resolutions: *mut u64,
        qualifiers: *mut i32
    ) "clocks (the FMU has none)";
    fmi3GetShiftDecimal(vr: *const ValueReference, nvr: usize, shifts: *mut f64) "clocks (the FMU has none)";
    fmi3GetShiftFraction(vr: *const ValueReference, nvr: usize, counters: *mut u64, resolutions: *mut u64)
        "clocks (the FMU has none)";
    fmi3SetIntervalDecimal(vr: *const ValueReference, nvr: usize, intervals: *const f64) "clocks (the FMU has none)";
    fmi3SetIntervalFraction(vr: *const ValueReference, nvr: usize, counters: *const u64, resolutions: *const u64)
        "clocks (the FMU has none)";
    fmi3SetShiftDecimal(vr: *const ValueReference, nvr: usize, shifts: *const f64) "clocks (the FMU has none)";
    fmi3SetShiftFraction(vr: *const ValueReference, nvr: usize, counters: *const u64, resolutions: *const u64)
        "clocks (the FMU has none)";
}
