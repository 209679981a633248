//! The FMI 2.0 rules for modelDescription.xml (FMI 2.0.4, chapter 2.2, and
//! fmi2ModelDescription.xsd): root attributes, element order, variables with their
//! causality/variability/initial combinations, start values, units and ModelStructure.

use super::xsd::{ValueType, check_order, value_problem};
use crate::xml_tree::Element;
use std::collections::HashSet;

/// Child elements of fmiModelDescription in the order the XSD requires.
const ELEMENT_ORDER: [&str; 9] = [
    "ModelExchange",
    "CoSimulation",
    "UnitDefinitions",
    "TypeDefinitions",
    "LogCategories",
    "DefaultExperiment",
    "VendorAnnotations",
    "ModelVariables",
    "ModelStructure",
];

/// Reports what in the FMI 2.0 description `root` breaks the standard's rules.
pub fn check_description_fmi2(root: &Element, problems: &mut Vec<String>) {
    check_order(root, &ELEMENT_ORDER, false, problems);
    let mut report = |p: String| problems.push(p);
    for attribute in ["modelName", "guid"] {
        if root.attribute(attribute).is_none_or(str::is_empty) {
            report(format!("fmiModelDescription has no {attribute}"));
        }
    }

    let declared_units: HashSet<&str> = root
        .child("UnitDefinitions")
        .map(|u| {
            u.children_named("Unit")
                .filter_map(|u| u.attribute("name"))
                .collect()
        })
        .unwrap_or_default();
    let Some(variables) = root.child("ModelVariables") else {
        report("there is no <ModelVariables>".into());
        return;
    };
    let variables: Vec<&Element> = variables.children_named("ScalarVariable").collect();
    let mut names = HashSet::new();
    let mut references = HashSet::new();
    let mut outputs = Vec::new();
    for (k, v) in variables.iter().enumerate() {
        let name = v.attribute("name").unwrap_or("");
        let at = format!("variable {} '{name}'", k + 1);
        if !names.insert(name) {
            report(format!("{at}: the name is used twice"));
        }
        let Some(value) = v.children.first() else {
            report(format!(
                "{at}: has no type element (Real, Integer, Boolean, String)"
            ));
            continue;
        };
        if !references.insert((value.name.clone(), v.attribute("valueReference"))) {
            report(format!(
                "{at}: {} value reference {:?} is used twice",
                value.name,
                v.attribute("valueReference")
            ));
        }
        let causality = v.attribute("causality").unwrap_or("local");
        let variability = v.attribute("variability").unwrap_or("continuous");
        let initial = v.attribute("initial");
        let has_start = value.attribute("start").is_some();
        match causality {
            "input" if !has_start => report(format!("{at}: an input needs a start value")),
            "input" if initial.is_some() => report(format!("{at}: an input has no initial attribute")),
            "parameter" if !matches!(variability, "fixed" | "tunable") => report(format!(
                "{at}: a parameter is fixed or tunable, not {variability}"
            )),
            "parameter" if !has_start || initial.is_some_and(|i| i != "exact") => report(format!(
                "{at}: a parameter needs initial=\"exact\" and a start value"
            )),
            "output" | "local" if initial == Some("calculated") && has_start => report(format!(
                "{at}: a calculated {causality} must not have a start value"
            )),
            "output" => outputs.push(k + 1),
            _ => {}
        }
        if let Some(start) = value.attribute("start")
            && let Some(value_type) = value_type(&value.name)
            && let Some(problem) = value_problem(value_type, start)
        {
            report(format!("{at}: start=\"{start}\" {problem}"));
        }
        if variability == "continuous" && value.name != "Real" {
            report(format!("{at}: only Real variables can be continuous"));
        }
        if let Some(unit) = value.attribute("unit")
            && !declared_units.contains(unit)
        {
            report(format!(
                "{at}: unit '{unit}' is not declared in <UnitDefinitions>"
            ));
        }
    }

    let Some(structure) = root.child("ModelStructure") else {
        report("there is no <ModelStructure>".into());
        return;
    };
    let listed = |list: &str| -> Vec<&Element> {
        structure
            .child(list)
            .map(|l| l.children_named("Unknown").collect())
            .unwrap_or_default()
    };
    let indices = |list: &str| -> Vec<usize> {
        listed(list)
            .iter()
            .filter_map(|u| u.attribute("index")?.parse().ok())
            .collect()
    };
    for list in ["Outputs", "InitialUnknowns"] {
        if structure.child(list).is_some_and(|l| l.children.is_empty()) {
            report(format!("<{list}> is empty; an empty list must be left out"));
        }
    }
    let output_indices = indices("Outputs");
    if output_indices != outputs {
        report(format!(
            "ModelStructure/Outputs lists {output_indices:?}; the outputs are {outputs:?}"
        ));
    }
    for unknown in listed("Outputs") {
        for d in unknown.attribute("dependencies").unwrap_or("").split_whitespace() {
            let input = d
                .parse::<usize>()
                .ok()
                .and_then(|i| variables.get(i.wrapping_sub(1)));
            if input.is_none_or(|v| v.attribute("causality") != Some("input")) {
                report(format!(
                    "output {:?} depends on {d}, which is not an input",
                    unknown.attribute("index")
                ));
            }
        }
    }
    let calculated: Vec<usize> = outputs
        .iter()
        .copied()
        .filter(|&k| {
            matches!(
                variables[k - 1].attribute("initial"),
                None | Some("calculated" | "approx")
            )
        })
        .collect();
    let initial = indices("InitialUnknowns");
    if initial != calculated {
        report(format!(
            "ModelStructure/InitialUnknowns lists {initial:?}; the calculated and approximate outputs are {calculated:?}"
        ));
    }
}

/// The XSD type of the start values of a type element (None: any text, String's).
fn value_type(type_name: &str) -> Option<ValueType> {
    match type_name {
        "Real" => Some(ValueType::Double),
        "Integer" | "Enumeration" => Some(ValueType::integer(i32::MIN.into(), i32::MAX.into())),
        "Boolean" => Some(ValueType::Boolean),
        _ => None,
    }
}
