//! A batch of runs of one system (`robofmu simulate SYSTEM --batch RUNS.jsonl`): one JSON
//! object per line says what a run changes, e.g.
//! `{"key": 17, "set": {"PiDrive.gamma[1]": 40, "PiDrive.limit_torque": true}, "stop": 2}`;
//! each run's summary is one JSON line, in order, with the run's key. The system is read
//! and its FMUs imported once. A run that ended well leaves its instances for the next,
//! which resets them (fmi2Reset / fmi3Reset: the state after instantiation, far cheaper
//! than instantiating, which reads and checks the resources); a run that failed frees
//! its instances, and the next instantiates afresh.

use super::component::Component;
use super::drive_check::StepLimitMemo;
use super::run::Scheme;
use super::system::{LoadedSystem, load_system};
use super::{Report, Request, SimulateError, log_capture, run_instances};
use crate::progress::Progress;
use serde_json::{Map, Value, json};
use std::path::Path;
use std::path::PathBuf;

/// A system loaded once for many runs, and the instances the last run left.
pub struct Batch {
    system: LoadedSystem,
    idle: Option<Vec<Component>>,
    memo: StepLimitMemo,
}

impl Batch {
    pub fn load(path: &Path) -> Result<Batch, SimulateError> {
        Ok(Batch {
            system: load_system(path)?,
            idle: None,
            memo: StepLimitMemo::default(),
        })
    }

    /// One run (`request.system` names the system in messages).
    pub fn run(&mut self, request: &Request, progress: &mut dyn Progress) -> Result<Report, SimulateError> {
        log_capture::install();
        let reset = self.idle.take().and_then(|mut components| {
            components
                .iter_mut()
                .all(|c| c.reset().is_ok())
                .then_some(components)
        });
        let mut components = match reset {
            Some(components) => components,
            None => self.system.instantiate(request.isolation.as_ref())?,
        };
        let report = run_instances(&self.system, &mut components, request, &mut self.memo, progress);
        if matches!(&report, Ok(report) if report.failure.is_none()) {
            self.idle = Some(components);
        }
        report
    }
}

/// What one line of a batch asks for.
#[derive(Debug, Default, PartialEq)]
pub struct BatchRun {
    /// Given back with the run's summary, as it was given.
    pub key: Option<Value>,
    /// `COMPONENT.VARIABLE=VALUE`, as `--set` takes them.
    pub settings: Vec<String>,
    pub stop: Option<f64>,
    pub step: Option<f64>,
    pub settle: Option<f64>,
    pub scheme: Option<Scheme>,
    /// A design file, as `--params` takes it.
    pub params: Option<PathBuf>,
}

/// The fields a line may hold.
const FIELDS: [&str; 7] = ["key", "set", "stop", "step", "settle", "master", "params"];

impl BatchRun {
    /// The run of one line (`line` is its number, for messages).
    pub fn parse(text: &str, line: usize) -> Result<BatchRun, String> {
        let at = format!("line {line}");
        let object: Map<String, Value> = match serde_json::from_str(text) {
            Ok(Value::Object(object)) => object,
            Ok(_) => return Err(format!("{at}: not a JSON object")),
            Err(e) => return Err(format!("{at}: not JSON: {e}")),
        };
        if let Some(unknown) = object.keys().find(|k| !FIELDS.contains(&k.as_str())) {
            return Err(format!(
                "{at}: unknown field '{unknown}'; a line may hold {}",
                FIELDS.join(", ")
            ));
        }
        let number = |name: &str| -> Result<Option<f64>, String> {
            match object.get(name) {
                None | Some(Value::Null) => Ok(None),
                Some(Value::Number(n)) => Ok(n.as_f64()),
                Some(other) => Err(format!("{at}: '{name}' is {other}, not a number")),
            }
        };
        let settings = match object.get("set") {
            None | Some(Value::Null) => Vec::new(),
            Some(Value::Object(values)) => values
                .iter()
                .map(|(name, value)| match value {
                    Value::Number(n) => Ok(format!("{name}={n}")),
                    Value::Bool(b) => Ok(format!("{name}={b}")),
                    other => Err(format!(
                        "{at}: set '{name}' is {other}, not a number or a Boolean"
                    )),
                })
                .collect::<Result<_, _>>()?,
            Some(Value::Array(items)) => items
                .iter()
                .map(|item| {
                    item.as_str().map(str::to_owned).ok_or_else(|| {
                        format!("{at}: set holds {item}, not a \"COMPONENT.VARIABLE=VALUE\" string")
                    })
                })
                .collect::<Result<_, _>>()?,
            Some(other) => {
                return Err(format!(
                    "{at}: 'set' is {other}: give an object of values or a list of settings"
                ));
            }
        };
        let scheme = match object.get("master").and_then(Value::as_str) {
            None => None,
            Some(name) => Some(name.parse::<Scheme>().map_err(|e| format!("{at}: {e}"))?),
        };
        let params = match object.get("params") {
            None | Some(Value::Null) => None,
            Some(Value::String(path)) => Some(PathBuf::from(path)),
            Some(other) => return Err(format!("{at}: 'params' is {other}, not a file name")),
        };
        Ok(BatchRun {
            key: object.get("key").cloned(),
            settings,
            stop: number("stop")?,
            step: number("step")?,
            settle: number("settle")?,
            scheme,
            params,
        })
    }
}

/// The line of a run: its summary (`robofmu simulate --json`'s object), or why it did
/// not run, with its key first.
pub fn result_line(key: Option<&Value>, result: Result<Value, String>) -> Value {
    let mut line = Map::new();
    if let Some(key) = key {
        line.insert("key".into(), key.clone());
    }
    match result {
        Ok(Value::Object(summary)) => line.extend(summary),
        Ok(other) => {
            line.insert("summary".into(), other);
        }
        Err(message) => {
            line.insert("error".into(), json!(message));
        }
    }
    Value::Object(line)
}
