//! One FMU of a system: imported and instantiated with the `fmi` crate, its
//! variables read from its own modelDescription.xml (with the ModelStructure's
//! dependencies, which the `fmi` crate's schema does not keep).

use crate::contract::{ExportSettings, SETTINGS_FILE};
use crate::ssp::{UnitDefinition, read_unit_definitions};
use crate::xml_tree::{Element, parse_xml};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::{Fmi2Error, Fmi2Res};
use std::collections::HashMap;
use std::path::Path;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ValueType {
    Real,
    Integer,
    Boolean,
    String,
}

#[derive(Clone, Debug)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    pub value_type: ValueType,
    pub causality: String,
    /// The Real's unit, as declared.
    pub unit: Option<String>,
    /// For outputs: the variables (indices into the model's list) it depends on
    /// directly; None when the description does not say, which FMI reads as all inputs.
    pub dependencies: Option<Vec<usize>>,
}

/// What the model description tells a master.
pub struct Model {
    pub variables: Vec<Variable>,
    by_name: HashMap<String, usize>,
    /// The UnitDefinitions of the model description.
    pub units: Vec<UnitDefinition>,
    /// A robofmu FMU's export settings (what it is, for which robot).
    pub settings: Option<ExportSettings>,
}

impl Model {
    pub fn index(&self, name: &str) -> Option<usize> {
        self.by_name.get(name).copied()
    }

    /// Whether output `k` depends directly on any of `inputs` (indices of variables).
    pub fn depends_on_any(&self, k: usize, inputs: &[usize]) -> bool {
        match &self.variables[k].dependencies {
            None => !inputs.is_empty(),
            Some(deps) => deps.iter().any(|d| inputs.contains(d)),
        }
    }
}

fn parse_model(xml: &str, at: &str) -> Result<Model, String> {
    let root = parse_xml(xml, &format!("{at}: modelDescription.xml"))?;
    if root.child("CoSimulation").is_none() {
        return Err(format!("{at}: the FMU has no CoSimulation interface"));
    }
    let mut variables = Vec::new();
    for v in root
        .child("ModelVariables")
        .iter()
        .flat_map(|m| m.children_named("ScalarVariable"))
    {
        let name = v.attribute("name").unwrap_or_default().to_owned();
        let value_type = match v.children.first().map(|t| t.name.as_str()) {
            Some("Real") => ValueType::Real,
            Some("Integer" | "Enumeration") => ValueType::Integer,
            Some("Boolean") => ValueType::Boolean,
            _ => ValueType::String,
        };
        let vr = v
            .attribute("valueReference")
            .and_then(|r| r.parse().ok())
            .ok_or_else(|| format!("{at}: variable '{name}' has no valid valueReference"))?;
        variables.push(Variable {
            name,
            vr,
            value_type,
            causality: v.attribute("causality").unwrap_or("local").to_owned(),
            unit: v
                .child("Real")
                .and_then(|r| r.attribute("unit"))
                .map(str::to_owned),
            dependencies: None,
        });
    }
    let outputs = root
        .child("ModelStructure")
        .and_then(|s| s.child("Outputs"))
        .map(|o| o.children_named("Unknown").collect::<Vec<&Element>>())
        .unwrap_or_default();
    for unknown in outputs {
        let index: usize = unknown
            .attribute("index")
            .and_then(|i| i.parse().ok())
            .filter(|&i: &usize| (1..=variables.len()).contains(&i))
            .ok_or_else(|| format!("{at}: ModelStructure/Outputs has an Unknown without a valid index"))?;
        variables[index - 1].dependencies = unknown.attribute("dependencies").map(|d| {
            d.split_whitespace()
                .filter_map(|i| i.parse::<usize>().ok())
                .map(|i| i - 1)
                .collect()
        });
    }
    let by_name = variables
        .iter()
        .enumerate()
        .map(|(k, v)| (v.name.clone(), k))
        .collect();
    Ok(Model {
        variables,
        by_name,
        units: read_unit_definitions(&root, &format!("{at}: modelDescription.xml"))?,
        settings: None,
    })
}

/// A failed FMI call: the status and the call.
pub struct CallError {
    pub call: &'static str,
    pub status: Fmi2Error,
}

pub type CallResult = Result<Fmi2Res, CallError>;

pub struct Component {
    pub name: String,
    pub model: Model,
    /// Where the FMU is extracted.
    pub directory: std::path::PathBuf,
    // Declared before the import so that the instance is freed before the
    // extracted FMU is deleted.
    instance: InstanceCS,
    _import: Fmi2Import,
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

impl Component {
    /// Loads `fmu` as component `name` and instantiates it (logging on); `shown` names
    /// the FMU in messages.
    pub fn load(name: &str, fmu: &Path, shown: &str) -> Result<Component, String> {
        let at = format!("component '{name}' ({shown})");
        let import: Fmi2Import = fmi::import::from_path(fmu).map_err(|e| load_error(&at, e))?;
        let directory = fmi::traits::FmiImport::archive_path(&import).to_owned();
        let xml = std::fs::read_to_string(directory.join("modelDescription.xml"))
            .map_err(|e| format!("{at}: cannot read modelDescription.xml: {e}"))?;
        let mut model = parse_model(&xml, &at)?;
        model.settings = std::fs::read_to_string(directory.join("resources").join(SETTINGS_FILE))
            .ok()
            .and_then(|text| serde_json::from_str(&text).ok());
        let instance = import.instantiate_cs(name, false, true).map_err(|e| match e {
            fmi::Error::Instantiation => {
                let lines = super::log_capture::last_lines(name);
                format!(
                    "{at}: fmi2Instantiate failed{}",
                    if lines.is_empty() {
                        " (the FMU logged nothing)".to_owned()
                    } else {
                        format!(":\n    {}", lines.join("\n    "))
                    }
                )
            }
            other => load_error(&at, other),
        })?;
        Ok(Component {
            name: name.to_owned(),
            model,
            directory,
            instance,
            _import: import,
        })
    }

    pub fn setup(&mut self, start: f64, stop: Option<f64>) -> CallResult {
        self.instance
            .setup_experiment(None, start, stop)
            .map_err(|status| CallError {
                call: "fmi2SetupExperiment",
                status,
            })?;
        self.instance
            .enter_initialization_mode()
            .map_err(|status| CallError {
                call: "fmi2EnterInitializationMode",
                status,
            })
    }

    pub fn exit_initialization(&mut self) -> CallResult {
        self.instance
            .exit_initialization_mode()
            .map_err(|status| CallError {
                call: "fmi2ExitInitializationMode",
                status,
            })
    }

    #[inline]
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> CallResult {
        if vrs.is_empty() {
            return Ok(Fmi2Res::OK);
        }
        self.instance.get_real(vrs, values).map_err(|status| CallError {
            call: "fmi2GetReal",
            status,
        })
    }

    #[inline]
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> CallResult {
        if vrs.is_empty() {
            return Ok(Fmi2Res::OK);
        }
        self.instance.set_real(vrs, values).map_err(|status| CallError {
            call: "fmi2SetReal",
            status,
        })
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        self.instance
            .set_integer(vrs, values)
            .map_err(|status| CallError {
                call: "fmi2SetInteger",
                status,
            })
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        self.instance
            .set_boolean(vrs, values)
            .map_err(|status| CallError {
                call: "fmi2SetBoolean",
                status,
            })
    }

    #[inline]
    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        self.instance.do_step(t, h, true).map_err(|status| CallError {
            call: "fmi2DoStep",
            status,
        })
    }

    pub fn terminate(&mut self) {
        let _ = self.instance.terminate();
    }
}
