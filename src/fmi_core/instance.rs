//! One FMU instance: the unit, its values, the state machine and every FMI call as
//! a safe method, the same for FMI 2.0 and 3.0. The C functions of `fmi2` and `fmi3`
//! only convert pointers and delegate.

use super::logger::{Importer, Logger};
use super::resources::load_unit;
use super::snapshot::{Owner, Snapshot};
use super::state_machine::{Call, State};
use super::status::Status;
use crate::contract::{
    Access, Causality, LOG_CATEGORIES, Settable, ValueType, Values, Variable, VariableTable,
};
use crate::fmus::Unit;
use std::fmt;
use std::ops::Range;
use std::path::Path;
use std::rc::Rc;

/// How close to `t` a time is the same communication point: 1e-9 relative to max(1, |t|),
/// for masters accumulate steps such as 0.009999999999999998.
fn time_tolerance(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

pub struct Instance<I> {
    pub logger: Logger<I>,
    pub state: State,
    unit: Box<dyn Unit>,
    values: Values,
    start_values: Values,
    time: f64,
    stop_time: Option<f64>,
    /// Inputs or parameters changed since the outputs were last computed.
    outputs_stale: bool,
    /// A warning was logged during the current call.
    warned: bool,
    /// The value references of the Real outputs, checked finite after every change.
    outputs: Vec<usize>,
    /// Per value type, what set and get check of each value reference.
    accesses: [Vec<Access>; 3],
    /// What FMU states must belong to.
    owner: Owner,
    /// Per declared signal (FMI 3.0 variable), its value type and store indices.
    arrays: Rc<[(ValueType, Range<usize>)]>,
}

/// The outcome of a call that failed: its status and what to tell the importer.
pub struct Failure {
    status: Status,
    message: String,
}

fn error(message: impl Into<String>) -> Failure {
    Failure {
        status: Status::Error,
        message: message.into(),
    }
}

impl Failure {
    /// A failure with status Error.
    pub fn error(message: impl Into<String>) -> Failure {
        error(message)
    }
}

pub type CallResult = Result<Status, Failure>;

/// Warnings logged by the unit make the call return a warning.
struct CallLog<'a, I> {
    logger: &'a Logger<I>,
    warned: &'a mut bool,
}

impl<I: Importer> crate::fmus::Log for CallLog<'_, I> {
    fn warning(&mut self, message: fmt::Arguments) {
        *self.warned = true;
        self.logger.log(Status::Warning, 1, message);
    }
}

impl<I: Importer> Instance<I> {
    /// The unit of the resources in `resource_dir`, which must belong to the FMU with
    /// GUID (instantiation token) `guid`.
    pub fn instantiate(
        guid: &str,
        resource_dir: &Path,
        logger: Logger<I>,
    ) -> Result<Box<Self>, (Logger<I>, String)> {
        let (unit, kind) = match load_unit(resource_dir, guid) {
            Ok(loaded) => loaded,
            Err(message) => return Err((logger, message)),
        };
        let start_values = unit.table().start_values();
        let outputs = unit
            .table()
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Output && v.value_type() == ValueType::Real)
            .map(|v| v.vr as usize)
            .collect();
        let accesses =
            [ValueType::Real, ValueType::Integer, ValueType::Boolean].map(|t| unit.table().accesses(t));
        let table = unit.table();
        let arrays = table.groups.iter().map(|g| table.group_values(g)).collect();
        Ok(Box::new(Instance {
            arrays,
            accesses,
            owner: Owner {
                kind,
                guid: guid.to_owned(),
            },
            outputs,
            logger,
            state: State::Instantiated,
            values: start_values.clone(),
            start_values,
            unit,
            time: 0.0,
            stop_time: None,
            outputs_stale: true,
            warned: false,
        }))
    }

    /// Runs one FMI call: checks the state, logs a failure through the logger. Errors
    /// are sticky (FMI 2.0.4, section 2.1.3; FMI 3.0, section 3.2.1): after an error the instance is in the
    /// Error state, where only the get functions, the FMU-state functions, Reset,
    /// SetDebugLogging and FreeInstance are allowed; SetFMUstate of a state saved
    /// before, or Reset, lets it go on. A refused call changes no value.
    pub fn call(&mut self, function: &str, call: Call, body: impl FnOnce(&mut Self) -> CallResult) -> Status {
        if !self.state.allows(call) {
            self.logger.log(
                Status::Error,
                0,
                format_args!(
                    "{function}: illegal call sequence: not allowed in state {}{}",
                    I::state_name(self.state),
                    if self.state == State::Error {
                        format!(
                            " (after an error: {}, or {} of a state saved before it)",
                            I::RESET,
                            I::SET_FMU_STATE
                        )
                    } else {
                        String::new()
                    }
                ),
            );
            self.state = self.state.max_severity(State::Error);
            return Status::Error;
        }
        self.warned = false;
        match body(self) {
            Ok(status) if self.warned => status.max(Status::Warning),
            Ok(status) => status,
            Err(failure) => {
                self.logger
                    .log(failure.status, 0, format_args!("{function}: {}", failure.message));
                let reached = if failure.status == Status::Fatal {
                    State::Fatal
                } else {
                    State::Error
                };
                self.state = self.state.max_severity(reached);
                failure.status
            }
        }
    }

    /// An unknown category is a warning, not an error: a typo in an optional call should
    /// not end the simulation (errors stick until Reset).
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> CallResult {
        let names: Vec<&str> = LOG_CATEGORIES.iter().map(|c| c.0).collect();
        let mut enabled = [categories.is_empty(); 4];
        let mut unknown = Vec::new();
        for category in categories {
            match names.iter().position(|n| n == category) {
                Some(k) => enabled[k] = true,
                None => unknown.push(category.as_str()),
            }
        }
        self.logger.logging_on = on;
        self.logger.enabled = enabled;
        if unknown.is_empty() {
            return Ok(Status::Ok);
        }
        // Said whether or not logging is on: the importer asked for these categories.
        let on = std::mem::replace(&mut self.logger.logging_on, true);
        let all = std::mem::replace(&mut self.logger.enabled[3], true);
        self.logger.log(
            Status::Warning,
            0,
            format_args!(
                "SetDebugLogging: unknown log categories {}; declared: {}; the others are set",
                unknown.join(", "),
                names.join(", ")
            ),
        );
        (self.logger.logging_on, self.logger.enabled[3]) = (on, all);
        Ok(Status::Warning)
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> CallResult {
        if !start.is_finite() {
            return Err(error(format!("startTime {start} is not finite")));
        }
        if let Some(stop) = stop
            && (stop.is_nan() || stop < start)
        {
            return Err(error(format!("stopTime {stop} is before startTime {start}")));
        }
        self.time = start;
        self.stop_time = stop;
        Ok(Status::Ok)
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.state = State::InitializationMode;
        self.outputs_stale = true;
        Ok(Status::Ok)
    }

    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.refresh_outputs()?;
        self.state = State::StepComplete;
        self.logger
            .log(Status::Ok, 2, format_args!("initialized at t = {}", self.time));
        Ok(Status::Ok)
    }

    pub fn terminate(&mut self) -> CallResult {
        self.state = State::Terminated;
        Ok(Status::Ok)
    }

    pub fn reset(&mut self) -> CallResult {
        self.values.clone_from(&self.start_values);
        self.time = 0.0;
        self.stop_time = None;
        self.outputs_stale = true;
        self.state = State::Instantiated;
        Ok(Status::Ok)
    }

    /// Makes the outputs consistent with inputs and parameters: at initialization the
    /// state is (re)built from the parameters, afterwards only the feedthrough is.
    fn refresh_outputs(&mut self) -> Result<(), Failure> {
        if !self.outputs_stale {
            return Ok(());
        }
        let mut log = CallLog {
            logger: &self.logger,
            warned: &mut self.warned,
        };
        match self.state {
            State::InitializationMode | State::Instantiated => {
                check_values(self.unit.as_ref(), &self.values)?;
                self.unit
                    .initialize(&mut self.values, self.time, &mut log)
                    .map_err(error)?;
            }
            _ => self.unit.update_outputs(&mut self.values, self.time, &mut log),
        }
        self.check_outputs()?;
        self.outputs_stale = false;
        Ok(())
    }

    /// Every output must be a number the importer can use: a NaN or infinity means the
    /// inputs or parameters are beyond what the math handles.
    fn check_outputs(&self) -> Result<(), Failure> {
        let bad = self
            .outputs
            .iter()
            .find(|&&vr| !self.values.reals[vr].is_finite());
        let Some(&vr) = bad else {
            return Ok(());
        };
        let table = self.unit.table();
        let output = table
            .find(ValueType::Real, vr as u32)
            .expect("outputs are variables");
        // The input or parameter of the largest magnitude is the likeliest culprit.
        let largest = table
            .variables
            .iter()
            .filter(|v| {
                v.value_type() == ValueType::Real
                    && matches!(v.causality, Causality::Input | Causality::Parameter)
            })
            .map(|v| (v, self.values.reals[v.vr as usize]))
            .filter(|(v, x)| x.is_finite() || !v.infinity_allowed)
            .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()));
        Err(error(format!(
            "output '{}' = {} at t = {}: the inputs and parameters are beyond what the model can compute{}",
            output.name,
            self.values.reals[vr],
            self.time,
            largest
                .map(|(v, x)| format!(" (the largest is '{}' = {x:e})", v.name))
                .unwrap_or_default()
        )))
    }

    /// The access of `vr`; the failure names the valid ones.
    fn access(&self, value_type: ValueType, vr: u32) -> Result<Access, Failure> {
        let Some(&access) = self.accesses[value_type as usize].get(vr as usize) else {
            let count = self.unit.table().count(value_type);
            return Err(error(match count {
                0 => format!(
                    "unknown {value_type:?} value reference {vr}: this FMU has no {value_type:?} variables"
                ),
                _ => format!(
                    "unknown {value_type:?} value reference {vr}: the valid ones are 0 to {}",
                    count - 1
                ),
            }));
        };
        Ok(access)
    }

    /// The variable behind a value reference whose access was found.
    fn variable(&self, value_type: ValueType, vr: u32) -> &Variable {
        self.unit
            .table()
            .find(value_type, vr)
            .expect("every access is a variable's")
    }

    /// Reads the values `vrs` (FMI 2.0 value references: store indices) into `out`.
    pub fn get<T>(
        &mut self,
        value_type: ValueType,
        vrs: impl Iterator<Item = u32> + Clone,
        out: &mut [T],
        read: fn(&Values, usize) -> T,
    ) -> CallResult {
        if self.state != State::Error {
            self.refresh_outputs()?;
        }
        for vr in vrs.clone() {
            let access = self.access(value_type, vr)?;
            // After an error the values may be what the failed computation left.
            if value_type == ValueType::Real && !access.accepts(self.values.reals[vr as usize]) {
                return Err(error(format!(
                    "'{}' = {} is not a number this FMU can report (it holds what a failed call left; {} or {})",
                    self.variable(value_type, vr).name,
                    self.values.reals[vr as usize],
                    I::RESET,
                    I::SET_FMU_STATE
                )));
            }
        }
        for (o, vr) in out.iter_mut().zip(vrs) {
            *o = read(&self.values, vr as usize);
        }
        Ok(Status::Ok)
    }

    /// Checks that every variable may be set now and every value is acceptable, then
    /// sets them all (or none). The outputs go stale only if a value changed.
    pub fn set<T: Copy + fmt::Debug>(
        &mut self,
        value_type: ValueType,
        vrs: impl Iterator<Item = u32> + Clone,
        new: &[T],
        write: fn(&mut Values, usize, T) -> bool,
        acceptable: fn(&Access, T) -> bool,
    ) -> CallResult {
        let stepping = self.state == State::StepComplete;
        let mut parameter_set = false;
        for (vr, &value) in vrs.clone().zip(new) {
            let access = self.access(value_type, vr)?;
            let settable = match access.settable {
                Settable::Always => true,
                Settable::BeforeStepping => !stepping,
                Settable::Never => false,
            };
            if !settable {
                let v = self.variable(value_type, vr);
                let why = if access.parameter {
                    "a fixed parameter cannot change after initialization"
                } else {
                    "only inputs and parameters can be set"
                };
                return Err(error(format!(
                    "cannot set '{}' (value reference {vr}): {why}",
                    v.name
                )));
            }
            if !acceptable(&access, value) {
                let v = self.variable(value_type, vr);
                return Err(error(format!(
                    "'{}' cannot be set to {value:?}: it must be a finite number{}",
                    v.name,
                    if v.infinity_allowed { " or INF" } else { "" }
                )));
            }
            parameter_set |= access.parameter;
        }
        // A tunable parameter changed during the simulation must leave the unit valid.
        let saved = (parameter_set && stepping).then(|| self.values.clone());
        let mut changed = false;
        for (vr, &value) in vrs.zip(new) {
            changed |= write(&mut self.values, vr as usize, value);
        }
        if let Some(saved) = saved
            && let Err(failure) = check_values(self.unit.as_ref(), &self.values)
        {
            self.values = saved;
            return Err(error(format!("parameter change refused: {}", failure.message)));
        }
        self.outputs_stale |= changed;
        Ok(Status::Ok)
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        if !(h > 0.0 && h.is_finite()) {
            return Err(error(format!(
                "communicationStepSize {h} must be a finite number > 0"
            )));
        }
        let tolerance = time_tolerance(t);
        // A NaN anywhere fails these comparisons, and so the check.
        let at_the_fmu_time = t.is_finite() && (t - self.time).abs() <= tolerance;
        if !at_the_fmu_time {
            return Err(error(format!(
                "currentCommunicationPoint {t} does not match the FMU's time {}",
                self.time
            )));
        }
        let before_stop = |stop: f64| t + h <= stop + tolerance;
        if let Some(stop) = self.stop_time
            && !before_stop(stop)
        {
            return Err(error(format!("the step to {} goes past stopTime {stop}", t + h)));
        }
        self.refresh_outputs()?;
        let mut log = CallLog {
            logger: &self.logger,
            warned: &mut self.warned,
        };
        self.unit
            .do_step(&mut self.values, self.time, h, &mut log)
            .map_err(error)?;
        self.check_outputs()?;
        self.time = t + h;
        Ok(Status::Ok)
    }

    /// The value type and store indices of every FMI 3.0 variable but `time`, by
    /// value reference - 1 (see [`crate::contract::Group::reference`]).
    pub fn arrays(&self) -> Rc<[(ValueType, Range<usize>)]> {
        Rc::clone(&self.arrays)
    }

    pub fn table(&self) -> &VariableTable {
        self.unit.table()
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            owner: self.owner.clone(),
            state: self.state,
            time: self.time,
            stop_time: self.stop_time,
            outputs_stale: self.outputs_stale,
            values: self.values.clone(),
        }
    }

    /// Overwrites `into` with the current state, reusing its storage.
    pub fn snapshot_into(&self, into: &mut Snapshot) {
        into.owner.clone_from(&self.owner);
        into.state = self.state;
        into.time = self.time;
        into.stop_time = self.stop_time;
        into.outputs_stale = self.outputs_stale;
        into.values.clone_from(&self.values);
    }

    /// Whether `snapshot` is a state this FMU could have reached: its own (the same unit,
    /// GUID and value stores), not taken after a fatal error, at a finite time with a stop
    /// time (where set) finite and not before it, every parameter and input one it accepts
    /// and every other Real finite (but in a state saved after an error). The checksum of a
    /// serialized state catches corruption, not crafted contents.
    pub fn check_snapshot(&self, snapshot: &Snapshot) -> Result<(), Failure> {
        if snapshot.owner != self.owner {
            return Err(error(format!(
                "the FMU state belongs to another FMU: a {} with GUID {}; this FMU is a {} with GUID {}",
                snapshot.owner.kind, snapshot.owner.guid, self.owner.kind, self.owner.guid
            )));
        }
        let table = self.unit.table();
        let fits = [ValueType::Real, ValueType::Integer, ValueType::Boolean]
            .iter()
            .zip([
                snapshot.values.reals.len(),
                snapshot.values.integers.len(),
                snapshot.values.booleans.len(),
            ]);
        for (&value_type, len) in fits {
            if table.count(value_type) != len {
                return Err(error("the FMU state belongs to a different FMU"));
            }
        }
        if snapshot.state == State::Fatal {
            return Err(error("the FMU state was taken after a fatal error"));
        }
        let time = snapshot.time;
        if !time.is_finite() {
            return Err(error(format!("the FMU state's time is {time}; a time is finite")));
        }
        let sound_stop = |stop: f64| stop.is_finite() && stop >= time - time_tolerance(time);
        if let Some(stop) = snapshot.stop_time
            && !sound_stop(stop)
        {
            return Err(error(format!(
                "the FMU state's stop time is {stop}, its time {time}: a stop time is finite and not before the time"
            )));
        }
        check_values(self.unit.as_ref(), &snapshot.values).map_err(|f| {
            error(format!(
                "the FMU state holds values this FMU refuses: {}",
                f.message
            ))
        })?;
        // After an error the values may hold the NaN that caused it.
        if snapshot.state != State::Error
            && let Some(v) = table.variables.iter().find(|v| {
                v.value_type() == ValueType::Real && !v.accepts(snapshot.values.reals[v.vr as usize])
            })
        {
            return Err(error(format!(
                "the FMU state holds '{}' = {}, which this FMU never reaches: it must be a finite number",
                v.name, snapshot.values.reals[v.vr as usize]
            )));
        }
        Ok(())
    }

    /// Sets the state to `snapshot` (checked by [`Instance::check_snapshot`]); the model
    /// follows its fixed parameters.
    pub fn restore(&mut self, snapshot: &Snapshot) -> CallResult {
        self.check_snapshot(snapshot)?;
        self.state = snapshot.state;
        self.time = snapshot.time;
        self.stop_time = snapshot.stop_time;
        self.outputs_stale = snapshot.outputs_stale;
        self.values.clone_from(&snapshot.values);
        self.unit.apply_parameters(&self.values).map_err(error)?;
        Ok(Status::Ok)
    }

    /// An empty snapshot shaped like this FMU's, to deserialize into.
    pub fn blank_snapshot(&self) -> Snapshot {
        Snapshot {
            values: self.start_values.clone(),
            ..self.snapshot()
        }
    }

    pub fn unsupported(&mut self, what: &str) -> CallResult {
        Err(error(format!(
            "{what} is not supported by this FMU (see its capability flags)"
        )))
    }
}

/// Every Real parameter within its domain (finite, or +infinity where allowed), then
/// the unit's own rules.
fn check_values(unit: &dyn Unit, values: &Values) -> Result<(), Failure> {
    for v in &unit.table().variables {
        if v.value_type() == ValueType::Real
            && matches!(v.causality, Causality::Parameter | Causality::Input)
            && !v.accepts(values.reals[v.vr as usize])
        {
            return Err(error(format!(
                "'{}' = {} must be a finite number{}",
                v.name,
                values.reals[v.vr as usize],
                if v.infinity_allowed { " or INF" } else { "" }
            )));
        }
    }
    unit.check_parameters(values).map_err(error)
}
