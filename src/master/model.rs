//! What a master knows of an FMU from its modelDescription.xml: its variables (an FMI 3.0
//! array as one variable per element, `q[1]`, `q[2]`, ..., as FMI 2.0 names them), their
//! units and the ModelStructure's dependencies, which the `fmi` crate's schema does not
//! keep; and the reading of an FMI 2.0 description.

use crate::contract::ExportSettings;
use crate::ssp::{UnitDefinition, read_unit_definitions};
use crate::xml_tree::Element;
use std::collections::HashMap;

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
    /// The value reference (FMI 3.0: the element's place among the FMU's values of its
    /// type, see `model_fmi3`).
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
    /// Whether its Co-Simulation interface declares that its state can be saved and
    /// restored (FMI 2.0's canGetAndSetFMUstate, FMI 3.0's canGetAndSetFMUState).
    pub can_get_and_set_state: bool,
}

impl Model {
    /// The model of `variables`, with the UnitDefinitions of the description `root`.
    pub fn new(variables: Vec<Variable>, root: &Element, at: &str) -> Result<Model, String> {
        let by_name = variables
            .iter()
            .enumerate()
            .map(|(k, v)| (v.name.clone(), k))
            .collect();
        let co_simulation = root.child("CoSimulation");
        let declares = |flag: &str| co_simulation.and_then(|c| c.attribute(flag)) == Some("true");
        Ok(Model {
            variables,
            by_name,
            units: read_unit_definitions(root, &format!("{at}: modelDescription.xml"))?,
            settings: None,
            can_get_and_set_state: declares("canGetAndSetFMUstate") || declares("canGetAndSetFMUState"),
        })
    }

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

/// The model of an FMI 2.0 description (`at` names the component in messages).
pub fn parse_fmi2(root: &Element, at: &str) -> Result<Model, String> {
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
    Model::new(variables, root, at)
}
