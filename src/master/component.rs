//! One FMU of a system, FMI 2.0 or 3.0: imported and instantiated with the `fmi` crate,
//! its variables read from its own modelDescription.xml. The master calls every
//! component alike, element by element; an FMI 3.0 one moves whole arrays underneath,
//! and an isolated one (`simulate --isolate`) is called in a process of its own.

pub use super::call_result::{CallError, CallResult, Returned};
use super::fmi3_import::import_fmi3;
use super::fmi3_instance::{Fmi3Failure, Fmi3Instance};
use super::isolated::Isolated;
use super::isolation::{Isolation, NotStarted};
use super::log_capture;
use super::model::parse_fmi2;
pub use super::model::{Model, ValueType};
use super::model_fmi3::{Layout, parse_fmi3};
use super::unpacked::unpack;
use crate::bounded_file::read_text;
use crate::contract::SETTINGS_FILE;
use crate::model::input_limits::MAX_INPUT_FILE_BYTES;
use crate::xml_tree::parse_xml;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, FmuState, InstanceCS};
use fmi::fmi2::{Fmi2Error, Fmi2Res};
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{Fmi3Error, Fmi3Model, Fmi3Res};
use fmi::traits::FmiStatus;
use std::path::Path;
use std::sync::Arc;

/// The names of the calls the master makes every step, in the component's FMI version.
pub struct CallNames {
    pub set_real: &'static str,
    pub get_real: &'static str,
    pub do_step: &'static str,
}

const FMI2_CALLS: CallNames = CallNames {
    set_real: "fmi2SetReal",
    get_real: "fmi2GetReal",
    do_step: "fmi2DoStep",
};

const FMI3_CALLS: CallNames = CallNames {
    set_real: "fmi3SetFloat64",
    get_real: "fmi3GetFloat64",
    do_step: "fmi3DoStep",
};

enum Instance {
    Fmi2(Box<InstanceCS>),
    Fmi3(Box<Fmi3Instance>),
    /// In a process of its own, which keeps its FMU state too.
    Isolated(Box<Isolated>),
}

enum Import {
    Fmi2(Box<Fmi2Import>),
    Fmi3 {
        import: Box<Fmi3Import>,
        layout: Box<Layout>,
    },
}

/// An FMU imported once (extracted, its library loaded, its description read), from
/// which every run of a batch instantiates its component afresh.
pub struct Fmu {
    import: Import,
    model: Arc<Model>,
    /// Where the FMU is extracted.
    directory: std::path::PathBuf,
    /// The FMU in messages.
    at: String,
    /// The archive, and its name in messages, for an isolated process to load it from.
    source: std::path::PathBuf,
    shown: String,
    /// Whether robofmu generated it (its modelDescription's generationTool).
    robofmus: bool,
}

pub struct Component {
    pub name: String,
    pub model: Arc<Model>,
    /// Where the FMU is extracted.
    pub directory: std::path::PathBuf,
    pub calls: &'static CallNames,
    // Declared before the import, so that the instance is freed before the extracted
    // FMU is deleted.
    instance: Instance,
    /// The one FMU state this component keeps (`save_state`), made at the first save and
    /// overwritten by the next: the `fmi` crate frees a state only with its instance.
    saved_state: Option<FmuState>,
    fmu: Arc<Fmu>,
    /// The component's slot in the log capture (FMI 3.0's callback does not name it).
    log_slot: usize,
}

/// Why an FMU could not be loaded, with the fix for FMUs that need a Python runtime.
fn load_error(at: &str, error: fmi::Error) -> String {
    let text = error.to_string();
    if text.contains("undefined symbol: _Py") || text.contains("undefined symbol: Py") {
        format!(
            "{at}: the FMU's library needs a Python runtime ({text}): it is a PythonFMU. Run robofmu with the Python it was built for: LD_PRELOAD=<its libpython3.x.so> PYTHONEXECUTABLE=<its python> robofmu simulate ... (see the README)"
        )
    } else {
        format!("{at}: cannot load the FMU: {text}")
    }
}

/// Why instantiation failed (`how`, if more is known than that it did), with what the FMU logged.
fn failed_with_log(at: &str, name: &str, call: &str, how: Option<&str>) -> String {
    let lines = log_capture::last_lines(name);
    format!(
        "{at}: {call} failed{}{}",
        how.map(|how| format!(": {how}")).unwrap_or_default(),
        if lines.is_empty() {
            " (the FMU logged nothing)".to_owned()
        } else {
            format!("; its last log lines:\n    {}", lines.join("\n    "))
        }
    )
}

fn instantiate_error(at: &str, name: &str, call: &str, error: fmi::Error) -> String {
    match error {
        fmi::Error::Instantiation => failed_with_log(at, name, call, None),
        other => load_error(at, other),
    }
}

fn read_description(directory: &Path, at: &str) -> Result<String, String> {
    read_text(&directory.join("modelDescription.xml"), MAX_INPUT_FILE_BYTES)
        .map_err(|e| format!("{at}: cannot read modelDescription.xml: {e}"))
}

fn fmi2_status(call: &'static str, status: Fmi2Error) -> CallError {
    let recoverable = matches!(status, Fmi2Error::Discard | Fmi2Error::Error);
    let status = match status {
        Fmi2Error::Discard => "fmi2Discard",
        Fmi2Error::Error => "fmi2Error",
        Fmi2Error::Fatal => "fmi2Fatal",
        Fmi2Error::TypesPlatformMismatch(_) => "a types-platform mismatch",
    };
    CallError {
        call,
        status,
        recoverable,
    }
}

fn fmi3_status(call: &'static str, status: Fmi3Error) -> CallError {
    let recoverable = matches!(status, Fmi3Error::Discard | Fmi3Error::Error);
    let status = match status {
        Fmi3Error::Discard => "fmi3Discard",
        Fmi3Error::Error => "fmi3Error",
        Fmi3Error::Fatal => "fmi3Fatal",
    };
    CallError {
        call,
        status,
        recoverable,
    }
}

fn fmi2_returned(result: Result<Fmi2Res, Fmi2Error>, call: &'static str) -> CallResult {
    match result {
        Ok(Fmi2Res::OK) => Ok(Returned::Ok),
        Ok(Fmi2Res::Warning) => Ok(Returned::Warning),
        Ok(Fmi2Res::Pending) => Ok(Returned::Pending),
        Err(status) => Err(fmi2_status(call, status)),
    }
}

fn fmi3_returned(result: Result<Fmi3Res, Fmi3Error>, call: &'static str) -> CallResult {
    match result {
        Ok(Fmi3Res::OK) => Ok(Returned::Ok),
        Ok(Fmi3Res::Warning) => Ok(Returned::Warning),
        Err(status) => Err(fmi3_status(call, status)),
    }
}

impl Fmu {
    /// Imports `fmu` (FMI 2.0 or 3.0, as its description says) for component `name`;
    /// `shown` names the FMU in messages.
    pub fn load(name: &str, fmu: &Path, shown: &str) -> Result<Fmu, String> {
        let at = format!("component '{name}' ({shown})");
        let unpacked = unpack(fmu, &at)?;
        let xml = read_description(unpacked.path(), &at)?;
        let root = parse_xml(&xml, &format!("{at}: modelDescription.xml"))?;
        let version = root.attribute("fmiVersion").unwrap_or_default();
        let robofmus = root
            .attribute("generationTool")
            .is_some_and(|tool| tool.starts_with("robofmu "));
        // Components of one FMU share its library, unless the FMU says they cannot.
        let once_per_process = root
            .child("CoSimulation")
            .and_then(|c| c.attribute("canBeInstantiatedOnlyOncePerProcess"))
            == Some("true");
        let folder = unpacked.into_import_folder(once_per_process, &at)?;
        let (mut model, directory, import) = if version.starts_with("3.") {
            let import = import_fmi3(folder, &root, &at)?;
            let directory = fmi::traits::FmiImport::archive_path(&import).to_owned();
            let (model, layout) = parse_fmi3(&root, &at)?;
            let (import, layout) = (Box::new(import), Box::new(layout));
            (model, directory, Import::Fmi3 { import, layout })
        } else if version.starts_with("2.") {
            let import =
                <Fmi2Import as fmi::traits::FmiImport>::new(folder, &xml).map_err(|e| load_error(&at, e))?;
            let directory = fmi::traits::FmiImport::archive_path(&import).to_owned();
            let model = parse_fmi2(&root, &at)?;
            (model, directory, Import::Fmi2(Box::new(import)))
        } else {
            return Err(format!(
                "{at}: the FMU is FMI {version}; this master runs FMI 2.0 and 3.0 Co-Simulation FMUs"
            ));
        };
        model.settings = read_text(
            &directory.join("resources").join(SETTINGS_FILE),
            MAX_INPUT_FILE_BYTES,
        )
        .ok()
        .and_then(|text| serde_json::from_str(&text).ok());
        Ok(Fmu {
            import,
            model: Arc::new(model),
            directory,
            at,
            source: fmu.to_owned(),
            shown: shown.to_owned(),
            robofmus,
        })
    }
}

impl Component {
    /// A new instance of `fmu` named `name` (logging on), in a process of its own if
    /// `isolation` isolates it.
    pub fn instantiate(
        fmu: &Arc<Fmu>,
        name: &str,
        isolation: Option<&Isolation>,
    ) -> Result<Component, String> {
        let log_slot = log_capture::slot(name);
        let at = &fmu.at;
        let isolation = isolation.filter(|i| i.isolates(fmu.robofmus));
        let (calls, instance) = match (&fmu.import, isolation) {
            (import, Some(isolation)) => {
                let fmi3 = matches!(import, Import::Fmi3 { .. });
                let isolated = Isolated::start(isolation, &fmu.source, &fmu.shown, name, fmi3, log_slot)
                    .map_err(|not_started| match not_started {
                        NotStarted::NoHost(message) => format!("{at}: {message}"),
                        NotStarted::Refused(message) => message,
                        NotStarted::Ended { call, how } => failed_with_log(at, name, call, Some(&how)),
                    })?;
                let calls = if fmi3 { &FMI3_CALLS } else { &FMI2_CALLS };
                (calls, Instance::Isolated(Box::new(isolated)))
            }
            (Import::Fmi3 { import, layout }, None) => {
                log_capture::calling(log_slot);
                let instance = import
                    .instantiate_cs(name, false, true, false, false, &[])
                    .map_err(|e| instantiate_error(at, name, "fmi3InstantiateCoSimulation", e))?;
                let instance = Instance::Fmi3(Box::new(Fmi3Instance::new(instance, Layout::clone(layout))));
                (&FMI3_CALLS, instance)
            }
            (Import::Fmi2(import), None) => {
                let instance = import
                    .instantiate_cs(name, false, true)
                    .map_err(|e| instantiate_error(at, name, "fmi2Instantiate", e))?;
                (&FMI2_CALLS, Instance::Fmi2(Box::new(instance)))
            }
        };
        Ok(Component {
            name: name.to_owned(),
            model: Arc::clone(&fmu.model),
            directory: fmu.directory.clone(),
            calls,
            instance,
            saved_state: None,
            fmu: Arc::clone(fmu),
            log_slot,
        })
    }

    /// Enters Initialization Mode (FMI 2.0: after fmi2SetupExperiment) for `start` to `stop`.
    pub fn setup(&mut self, start: f64, stop: Option<f64>) -> CallResult {
        match &mut self.instance {
            Instance::Fmi2(instance) => {
                let call = "fmi2SetupExperiment";
                fmi2_returned(instance.setup_experiment(None, start, stop), call)?;
                let call = "fmi2EnterInitializationMode";
                fmi2_returned(instance.enter_initialization_mode(), call)
            }
            Instance::Fmi3(instance) => {
                log_capture::calling(self.log_slot);
                let call = "fmi3EnterInitializationMode";
                fmi3_returned(instance.enter_initialization_mode(start, stop), call)
            }
            Instance::Isolated(instance) => instance.setup(start, stop),
        }
    }

    pub fn exit_initialization(&mut self) -> CallResult {
        match &mut self.instance {
            Instance::Fmi2(instance) => {
                fmi2_returned(instance.exit_initialization_mode(), "fmi2ExitInitializationMode")
            }
            Instance::Fmi3(instance) => {
                log_capture::calling(self.log_slot);
                fmi3_returned(instance.exit_initialization_mode(), "fmi3ExitInitializationMode")
            }
            Instance::Isolated(instance) => instance.exit_initialization(),
        }
    }

    #[inline]
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> CallResult {
        if vrs.is_empty() {
            return Ok(Returned::Ok);
        }
        match &mut self.instance {
            Instance::Fmi2(instance) => fmi2_returned(instance.get_real(vrs, values), "fmi2GetReal"),
            Instance::Fmi3(instance) => {
                log_capture::calling(self.log_slot);
                fmi3_returned(instance.get_float64(vrs, values), "fmi3GetFloat64")
            }
            Instance::Isolated(instance) => instance.get_real(vrs, values),
        }
    }

    #[inline]
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> CallResult {
        if vrs.is_empty() {
            return Ok(Returned::Ok);
        }
        match &mut self.instance {
            Instance::Fmi2(instance) => fmi2_returned(instance.set_real(vrs, values), "fmi2SetReal"),
            Instance::Fmi3(instance) => {
                log_capture::calling(self.log_slot);
                fmi3_returned(instance.set_float64(vrs, values), "fmi3SetFloat64")
            }
            Instance::Isolated(instance) => instance.set_real(vrs, values),
        }
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        match &mut self.instance {
            Instance::Fmi2(instance) => fmi2_returned(instance.set_integer(vrs, values), "fmi2SetInteger"),
            Instance::Fmi3(instance) => {
                log_capture::calling(self.log_slot);
                fmi3_returned(instance.set_int32(vrs, values), "fmi3SetInt32")
            }
            Instance::Isolated(instance) => instance.set_integer(vrs, values),
        }
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        match &mut self.instance {
            Instance::Fmi2(instance) => fmi2_returned(instance.set_boolean(vrs, values), "fmi2SetBoolean"),
            Instance::Fmi3(instance) => {
                log_capture::calling(self.log_slot);
                fmi3_returned(instance.set_boolean(vrs, values), "fmi3SetBoolean")
            }
            Instance::Isolated(instance) => instance.set_boolean(vrs, values),
        }
    }

    /// One step from `t` by `h`; an isolated component's is only started (`finish_step`).
    #[inline]
    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        match &mut self.instance {
            Instance::Fmi2(instance) => fmi2_returned(instance.do_step(t, h, true), "fmi2DoStep"),
            Instance::Fmi3(instance) => {
                log_capture::calling(self.log_slot);
                match instance.do_step(t, h) {
                    Ok(returned) => fmi3_returned(Ok(returned), "fmi3DoStep"),
                    Err(Fmi3Failure::Status(status)) => Err(fmi3_status("fmi3DoStep", status)),
                    Err(Fmi3Failure::Terminate) => Err(CallError {
                        call: "fmi3DoStep",
                        status: "terminateSimulation = true",
                        recoverable: false,
                    }),
                }
            }
            Instance::Isolated(instance) => instance.start_step(t, h),
        }
    }

    /// Why this component's state cannot be saved and restored, if it cannot.
    pub fn why_no_saved_state(&self) -> Option<String> {
        let name = &self.name;
        if matches!(self.fmu.import, Import::Fmi3 { .. }) {
            Some(format!(
                "component '{name}' is an FMI 3.0 FMU, and the fmi crate (0.8) this master imports FMUs with has no fmi3GetFMUState and fmi3SetFMUState: use its FMI 2.0 version"
            ))
        } else if !self.model.can_get_and_set_state {
            Some(format!(
                "component '{name}' does not declare canGetAndSetFMUstate=\"true\" in its modelDescription.xml, so its state cannot be saved and restored"
            ))
        } else {
            None
        }
    }

    /// Saves the instance's state (fmi2GetFMUstate), over the one saved before.
    pub fn save_state(&mut self) -> CallResult {
        let call = "fmi2GetFMUstate";
        let instance = match &mut self.instance {
            Instance::Fmi2(instance) => instance,
            Instance::Isolated(instance) => return instance.save_state(),
            Instance::Fmi3(_) => unreachable!("`why_no_saved_state` refuses FMI 3.0 components"),
        };
        match &self.saved_state {
            Some(state) => fmi2_returned(instance.update_fmu_state(state).ok(), call),
            None => {
                self.saved_state = Some(instance.get_fmu_state().map_err(|e| fmi2_status(call, e))?);
                Ok(Returned::Ok)
            }
        }
    }

    /// Sets the instance to the state `save_state` saved last (fmi2SetFMUstate).
    pub fn restore_state(&mut self) -> CallResult {
        let (instance, state) = match (&mut self.instance, &self.saved_state) {
            (Instance::Isolated(instance), _) => return instance.restore_state(),
            (Instance::Fmi2(instance), Some(state)) => (instance, state),
            _ => unreachable!("a state is restored only after it was saved"),
        };
        fmi2_returned(instance.set_fmu_state(state).ok(), "fmi2SetFMUstate")
    }

    /// Back to the state after instantiation, for another run.
    pub fn reset(&mut self) -> CallResult {
        match &mut self.instance {
            Instance::Fmi2(instance) => fmi2_returned(instance.reset(), "fmi2Reset"),
            Instance::Fmi3(instance) => {
                log_capture::calling(self.log_slot);
                fmi3_returned(instance.reset(), "fmi3Reset")
            }
            Instance::Isolated(instance) => instance.reset(),
        }
    }

    pub fn terminate(&mut self) {
        match &mut self.instance {
            Instance::Fmi2(instance) => {
                let _ = instance.terminate();
            }
            Instance::Fmi3(instance) => {
                log_capture::calling(self.log_slot);
                instance.terminate();
            }
            Instance::Isolated(instance) => instance.terminate(),
        }
    }

    /// The status of an isolated component's step, which `do_step` only started (the
    /// others' steps are done when `do_step` returns).
    pub fn finish_step(&mut self) -> CallResult {
        match &mut self.instance {
            Instance::Isolated(instance) => instance.finish_step(),
            _ => Ok(Returned::Ok),
        }
    }

    pub fn is_isolated(&self) -> bool {
        matches!(self.instance, Instance::Isolated(_))
    }

    /// How an isolated component's process ended, once it has.
    pub fn ended(&self) -> Option<&str> {
        match &self.instance {
            Instance::Isolated(instance) => instance.ended(),
            _ => None,
        }
    }

    /// What a failed call did: returned a status, or (isolated) ended its process, and how.
    pub fn what_failed(&self, error: &CallError) -> String {
        match self.ended() {
            Some(how) => how.to_owned(),
            None => format!("returned {}", error.status),
        }
    }
}
