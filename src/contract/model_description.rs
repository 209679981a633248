//! modelDescription.xml (FMI 2.0 Co-Simulation), written with serde-xml-rs from the
//! unit's variable table, in the XSD's element order.

use super::log_categories::LOG_CATEGORIES;
use super::physical_units::{BaseUnit, base_unit};
use super::variables::{Causality, Start, Variability, Variable, VariableTable};
use serde::Serialize;
use sha2::{Digest, Sha256};
use std::collections::BTreeSet;

/// The communication step the FMUs suggest (DefaultExperiment stepSize).
pub const DEFAULT_STEP_SIZE: f64 = 1e-3;

/// The root element of either FMI version: 2.0 names the FMU by `guid` and counts its
/// event indicators, 3.0 names it by `instantiationToken`; the sections between
/// CoSimulation and ModelStructure are the same.
#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
pub(super) struct Document<C, V, S> {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'static str,
    #[serde(rename = "@modelName")]
    model_name: String,
    #[serde(rename = "@guid", skip_serializing_if = "Option::is_none")]
    pub guid: Option<String>,
    #[serde(rename = "@instantiationToken", skip_serializing_if = "Option::is_none")]
    pub instantiation_token: Option<String>,
    #[serde(rename = "@description")]
    description: String,
    #[serde(rename = "@generationTool")]
    generation_tool: String,
    #[serde(rename = "@variableNamingConvention")]
    variable_naming_convention: &'static str,
    #[serde(rename = "@numberOfEventIndicators", skip_serializing_if = "Option::is_none")]
    pub number_of_event_indicators: Option<u32>,
    #[serde(rename = "CoSimulation")]
    co_simulation: C,
    #[serde(rename = "UnitDefinitions")]
    unit_definitions: UnitDefinitions,
    #[serde(rename = "LogCategories")]
    log_categories: LogCategories,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: DefaultExperiment,
    #[serde(rename = "ModelVariables")]
    model_variables: V,
    #[serde(rename = "ModelStructure")]
    model_structure: S,
}

impl<C, V, S> Document<C, V, S> {
    /// The description of FMI version `fmi_version` of the unit with `table`, its
    /// name and identifiers to be set.
    pub(super) fn new(
        fmi_version: &'static str,
        model_identifier: &str,
        description: &str,
        table: &VariableTable,
        co_simulation: C,
        model_variables: V,
        model_structure: S,
    ) -> Self {
        Document {
            fmi_version,
            model_name: model_identifier.into(),
            guid: None,
            instantiation_token: None,
            description: description.into(),
            generation_tool: format!("robofmu {}", env!("CARGO_PKG_VERSION")),
            variable_naming_convention: "structured",
            number_of_event_indicators: None,
            co_simulation,
            unit_definitions: UnitDefinitions::of(table),
            log_categories: LogCategories::declared(),
            default_experiment: DefaultExperiment::suggested(),
            model_variables,
            model_structure,
        }
    }
}

#[derive(Serialize)]
struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: String,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@canInterpolateInputs")]
    can_interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@canRunAsynchronuously")]
    can_run_asynchronuously: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    can_not_use_memory_management_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    provides_directional_derivative: bool,
}

#[derive(Serialize)]
struct UnitDefinitions {
    #[serde(rename = "Unit")]
    units: Vec<Unit>,
}

#[derive(Serialize)]
struct Unit {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "BaseUnit")]
    base_unit: BaseUnit,
}

#[derive(Serialize)]
struct LogCategories {
    #[serde(rename = "Category")]
    categories: Vec<Category>,
}

#[derive(Serialize)]
struct Category {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
struct DefaultExperiment {
    #[serde(rename = "@startTime")]
    start_time: f64,
    #[serde(rename = "@stepSize")]
    step_size: f64,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "ScalarVariable")]
    variables: Vec<ScalarVariable>,
}

#[derive(Serialize)]
struct ScalarVariable {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@description")]
    description: String,
    #[serde(rename = "@causality")]
    causality: &'static str,
    #[serde(rename = "@variability")]
    variability: &'static str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<&'static str>,
    #[serde(rename = "Real", skip_serializing_if = "Option::is_none")]
    real: Option<RealType>,
    #[serde(rename = "Integer", skip_serializing_if = "Option::is_none")]
    integer: Option<ValueStart<i32>>,
    #[serde(rename = "Boolean", skip_serializing_if = "Option::is_none")]
    boolean: Option<ValueStart<bool>>,
}

#[derive(Serialize)]
struct RealType {
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    unit: Option<&'static str>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<XsDouble>,
}

/// An xs:double attribute: infinities are "INF" and "-INF" (Rust writes "inf").
struct XsDouble(f64);

impl Serialize for XsDouble {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self.0 {
            f64::INFINITY => s.serialize_str("INF"),
            f64::NEG_INFINITY => s.serialize_str("-INF"),
            x => s.serialize_f64(x),
        }
    }
}

#[derive(Serialize)]
struct ValueStart<T> {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<T>,
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Outputs")]
    outputs: Unknowns,
    #[serde(rename = "InitialUnknowns")]
    initial_unknowns: Unknowns,
}

#[derive(Serialize)]
struct Unknowns {
    #[serde(rename = "Unknown")]
    unknowns: Vec<Unknown>,
}

#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@index")]
    index: usize,
    /// Absent: depends on every known; empty: on none.
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
}

impl UnitDefinitions {
    /// The units `table`'s variables use, by name.
    fn of(table: &VariableTable) -> UnitDefinitions {
        let used_units: BTreeSet<&str> = table.variables.iter().filter_map(|v| v.unit).collect();
        let units = used_units
            .into_iter()
            .map(|name| Unit {
                name: name.into(),
                base_unit: base_unit(name).expect("every unit a variable uses is declared"),
            })
            .collect();
        UnitDefinitions { units }
    }
}

impl LogCategories {
    fn declared() -> LogCategories {
        LogCategories {
            categories: LOG_CATEGORIES
                .iter()
                .map(|&(name, description)| Category { name, description })
                .collect(),
        }
    }
}

impl DefaultExperiment {
    fn suggested() -> DefaultExperiment {
        DefaultExperiment {
            start_time: 0.0,
            step_size: DEFAULT_STEP_SIZE,
        }
    }
}

/// The causality, variability and initial attributes of `v`, the same in FMI 2.0 and 3.0.
pub(super) fn attributes(v: &Variable) -> (&'static str, &'static str, Option<&'static str>) {
    let causality = match v.causality {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    };
    let variability = match v.variability {
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    };
    let initial = match v.causality {
        Causality::Parameter => Some("exact"),
        Causality::Output | Causality::Local => Some("calculated"),
        Causality::Input => None,
    };
    (causality, variability, initial)
}

/// The modelDescription.xml text and its GUID, a hash of the description itself and
/// of `resources` (the bytes of what the FMU reads besides its settings).
pub(super) fn model_description(
    model_identifier: &str,
    description: &str,
    table: &VariableTable,
    resources: &[u8],
) -> (String, String) {
    let variables = table.variables.iter().map(|v| {
        let has_start = v.has_start();
        let (causality, variability, initial) = attributes(v);
        ScalarVariable {
            name: v.name.clone(),
            value_reference: v.vr,
            description: v.description.clone(),
            causality,
            variability,
            initial,
            real: match v.start {
                Start::Real(x) => Some(RealType {
                    unit: v.unit,
                    start: has_start.then_some(XsDouble(x)),
                }),
                _ => None,
            },
            integer: match v.start {
                Start::Integer(x) => Some(ValueStart {
                    start: has_start.then_some(x),
                }),
                _ => None,
            },
            boolean: match v.start {
                Start::Boolean(x) => Some(ValueStart {
                    start: has_start.then_some(x),
                }),
                _ => None,
            },
        }
    });
    let outputs: Vec<Unknown> = table
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(k, v)| Unknown {
            index: k + 1,
            dependencies: Some(
                v.dependencies
                    .iter()
                    .map(|d| (d + 1).to_string())
                    .collect::<Vec<_>>()
                    .join(" "),
            ),
        })
        .collect();
    // Initial outputs may depend on parameters as well as inputs: leave them open.
    let initial_unknowns = outputs
        .iter()
        .map(|o| Unknown {
            index: o.index,
            dependencies: None,
        })
        .collect::<Vec<_>>();
    let co_simulation = CoSimulation {
        model_identifier: model_identifier.into(),
        needs_execution_tool: false,
        can_handle_variable_communication_step_size: true,
        can_interpolate_inputs: false,
        max_output_derivative_order: 0,
        can_run_asynchronuously: false,
        can_be_instantiated_only_once_per_process: false,
        can_not_use_memory_management_functions: true,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivative: false,
    };
    let model_structure = ModelStructure {
        outputs: Unknowns { unknowns: outputs },
        initial_unknowns: Unknowns {
            unknowns: initial_unknowns,
        },
    };
    let variables = ModelVariables {
        variables: variables.collect(),
    };
    let mut document = Document::new(
        "2.0",
        model_identifier,
        description,
        table,
        co_simulation,
        variables,
        model_structure,
    );
    document.guid = Some(String::new());
    document.number_of_event_indicators = Some(0);
    let unhashed = render(&document);
    let mut hasher = Sha256::new();
    hasher.update(unhashed.as_bytes());
    hasher.update([0]);
    hasher.update(resources);
    let digest = hasher.finalize();
    let hex: String = digest.iter().take(16).map(|b| format!("{b:02x}")).collect();
    let guid = format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    );
    document.guid = Some(guid.clone());
    (render(&document), guid)
}

/// The indented XML text of `document`, ending in a newline.
pub(super) fn render(document: &impl Serialize) -> String {
    let config = serde_xml_rs::SerdeXml::new().emitter(xml::EmitterConfig::new().perform_indent(true));
    let mut text = config.to_string(document).expect("the description serializes");
    text.push('\n');
    text
}
