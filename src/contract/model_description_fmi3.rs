//! modelDescription.xml for FMI 3.0 Co-Simulation, from the same variable table as the
//! 2.0 one: every declared signal is one variable, a vector one `Float64`, `Int32` or
//! `Boolean` array with a `Dimension`, whose value reference is [`Group::reference`];
//! value reference 0 is the independent variable `time`.
//! The instantiation token is the GUID of the unit's 2.0 description, which hashes
//! the table and every resource, so one `export.json` serves both versions.

use super::model_description::{Document, attributes, render};
use super::variables::{Causality, Group, Start, Variable, VariableTable};
use serde::Serialize;
use std::collections::BTreeSet;

/// The value reference of the independent variable `time`.
pub const TIME_REFERENCE: u32 = 0;

#[derive(Serialize)]
struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: String,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canGetAndSetFMUState")]
    can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUState")]
    can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivatives")]
    provides_directional_derivatives: bool,
    #[serde(rename = "@providesAdjointDerivatives")]
    provides_adjoint_derivatives: bool,
    #[serde(rename = "@providesPerElementDependencies")]
    provides_per_element_dependencies: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@providesIntermediateUpdate")]
    provides_intermediate_update: bool,
    #[serde(rename = "@mightReturnEarlyFromDoStep")]
    might_return_early_from_do_step: bool,
    #[serde(rename = "@canReturnEarlyAfterIntermediateUpdate")]
    can_return_early_after_intermediate_update: bool,
    #[serde(rename = "@hasEventMode")]
    has_event_mode: bool,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "#content")]
    variables: Vec<ModelVariable>,
}

/// A variable, named after its type as FMI 3.0's elements are.
#[derive(Serialize)]
enum ModelVariable {
    Float64(TypedVariable),
    Int32(TypedVariable),
    Boolean(TypedVariable),
}

#[derive(Serialize)]
struct TypedVariable {
    #[serde(rename = "@name")]
    name: &'static str,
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
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    unit: Option<&'static str>,
    /// The elements' start values, space-separated.
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
    #[serde(rename = "Dimension", skip_serializing_if = "Vec::is_empty")]
    dimensions: Vec<Dimension>,
}

#[derive(Serialize)]
struct Dimension {
    #[serde(rename = "@start")]
    start: usize,
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "#content")]
    unknowns: Vec<ModelUnknown>,
}

#[derive(Serialize)]
enum ModelUnknown {
    Output(Unknown),
    InitialUnknown(Unknown),
}

#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    /// Absent: depends on every known; empty: on none.
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
}

/// One element's start value as FMI writes it (xs:double infinities are "INF", "-INF").
fn start_text(start: Start) -> String {
    match start {
        Start::Real(f64::INFINITY) => "INF".into(),
        Start::Real(f64::NEG_INFINITY) => "-INF".into(),
        Start::Real(x) => x.to_string(),
        Start::Integer(x) => x.to_string(),
        Start::Boolean(x) => x.to_string(),
    }
}

/// The variable of `group` (its elements `elements`) with value reference `vr`.
fn variable(group: &Group, elements: &[Variable], vr: u32) -> ModelVariable {
    let first = &elements[0];
    let (causality, variability, initial) = attributes(first);
    let units: BTreeSet<Option<&'static str>> = elements.iter().map(|v| v.unit).collect();
    let unit = match units.len() {
        1 => first.unit,
        _ => None,
    };
    let mut description = group.description.to_owned();
    if group.array {
        let prefix = format!("{}, ", group.description);
        let names: Vec<&str> = elements
            .iter()
            .filter_map(|v| v.description.strip_prefix(&prefix))
            .collect();
        if names.len() == elements.len() {
            description = format!("{description} ({})", names.join(", "));
        }
        if units.len() > 1 {
            let each: Vec<&str> = elements.iter().map(|v| v.unit.unwrap_or("1")).collect();
            description = format!("{description}; units {}", each.join(", "));
        }
    }
    let typed = TypedVariable {
        name: group.name,
        value_reference: vr,
        description,
        causality,
        variability,
        initial,
        unit,
        start: first.has_start().then(|| {
            elements
                .iter()
                .map(|v| start_text(v.start))
                .collect::<Vec<_>>()
                .join(" ")
        }),
        dimensions: if group.array {
            vec![Dimension {
                start: elements.len(),
            }]
        } else {
            Vec::new()
        },
    };
    match first.start {
        Start::Real(_) => ModelVariable::Float64(typed),
        Start::Integer(_) => ModelVariable::Int32(typed),
        Start::Boolean(_) => ModelVariable::Boolean(typed),
    }
}

/// The FMI 3.0 modelDescription.xml of the unit whose FMI 2.0 description has GUID
/// `guid`, with the same model identifier, description and table.
pub(super) fn model_description_fmi3(
    model_identifier: &str,
    description: &str,
    table: &VariableTable,
    guid: &str,
) -> String {
    // The group of each table index, to map element dependencies onto arrays.
    let mut group_of = vec![0; table.variables.len()];
    for (k, group) in table.groups.iter().enumerate() {
        group_of[group.variables.clone()].fill(k);
    }
    let mut outputs = Vec::new();
    let mut initial_unknowns = Vec::new();
    let mut variables = vec![ModelVariable::Float64(TypedVariable {
        name: "time",
        value_reference: TIME_REFERENCE,
        description: "simulation time".into(),
        causality: "independent",
        variability: "continuous",
        initial: None,
        unit: None,
        start: None,
        dimensions: Vec::new(),
    })];
    for (k, group) in table.groups.iter().enumerate() {
        let vr = Group::reference(k);
        let elements = &table.variables[group.variables.clone()];
        variables.push(variable(group, elements, vr));
        if elements[0].causality != Causality::Output {
            continue;
        }
        let inputs: BTreeSet<usize> = elements
            .iter()
            .flat_map(|v| v.dependencies.iter().map(|&d| group_of[d]))
            .collect();
        outputs.push(ModelUnknown::Output(Unknown {
            value_reference: vr,
            dependencies: Some(
                inputs
                    .iter()
                    .map(|&g| Group::reference(g).to_string())
                    .collect::<Vec<_>>()
                    .join(" "),
            ),
        }));
        // Initial outputs may depend on parameters as well as inputs: leave them open.
        initial_unknowns.push(ModelUnknown::InitialUnknown(Unknown {
            value_reference: vr,
            dependencies: None,
        }));
    }
    outputs.append(&mut initial_unknowns);
    let co_simulation = CoSimulation {
        model_identifier: model_identifier.into(),
        needs_execution_tool: false,
        can_be_instantiated_only_once_per_process: false,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivatives: false,
        provides_adjoint_derivatives: false,
        provides_per_element_dependencies: false,
        can_handle_variable_communication_step_size: true,
        max_output_derivative_order: 0,
        provides_intermediate_update: false,
        might_return_early_from_do_step: false,
        can_return_early_after_intermediate_update: false,
        has_event_mode: false,
    };
    let mut document = Document::new(
        "3.0",
        model_identifier,
        description,
        table,
        co_simulation,
        ModelVariables { variables },
        ModelStructure { unknowns: outputs },
    );
    document.instantiation_token = Some(guid.into());
    render(&document)
}
