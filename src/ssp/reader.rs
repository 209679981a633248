//! Reading SystemStructure.ssd and .ssv files, robofmu's or any tool's (element
//! names are matched without their namespace prefixes).

use super::{
    ClosedLoop, Component, Connection, Connector, ConnectorKind, Experiment, LinearTransformation, Parameter,
    ParameterSet, Role, Signal, SystemDescription,
};
use crate::contract::{DesignTarget, Guarantee, Start};
use crate::xml_tree::{Element, parse_xml};

fn required<'a>(element: &'a Element, attribute: &str, at: &str) -> Result<&'a str, String> {
    element
        .attribute(attribute)
        .ok_or_else(|| format!("{at}: <{}> has no {attribute} attribute", element.name))
}

/// The root element of `text`, which must be `<prefix:name>`.
fn root(text: &str, file: &str, prefix: &str, name: &str) -> Result<Element, String> {
    let root = parse_xml(text, file)?;
    if root.name != name {
        return Err(format!(
            "{file}: the root element is <{}>, not <{prefix}:{name}>",
            root.name
        ));
    }
    Ok(root)
}

fn number(text: &str, at: &str) -> Result<f64, String> {
    match text.trim() {
        "INF" => Ok(f64::INFINITY),
        "-INF" => Ok(f64::NEG_INFINITY),
        other => other
            .parse()
            .map_err(|_| format!("{at}: '{text}' is not a number")),
    }
}

/// The system of SystemStructure.ssd text (`file` names it in errors). Only a flat
/// system of FMU components is supported; nested systems are refused.
pub fn read_system(text: &str, file: &str) -> Result<SystemDescription, String> {
    let root = root(text, file, "ssd", "SystemStructureDescription")?;
    let system = root
        .child("System")
        .ok_or_else(|| format!("{file}: there is no <ssd:System>"))?;
    let mut components = Vec::new();
    if let Some(elements) = system.child("Elements") {
        for element in &elements.children {
            if element.name != "Component" {
                return Err(format!(
                    "{file}: <ssd:{}> in the system's elements is not supported (only FMU components, no nested systems)",
                    element.name
                ));
            }
            components.push(component(element, file)?);
        }
    }
    let mut connections = Vec::new();
    for c in system
        .child("Connections")
        .iter()
        .flat_map(|c| c.children_named("Connection"))
    {
        let at = format!("{file}: connection");
        let (Some(start_element), Some(end_element)) =
            (c.attribute("startElement"), c.attribute("endElement"))
        else {
            return Err(format!(
                "{at} {:?} -> {:?}: connections to the system's own connectors are not supported (give startElement and endElement)",
                c.attribute("startConnector"),
                c.attribute("endConnector")
            ));
        };
        let transformation = match c.child("LinearTransformation") {
            Some(t) => Some(LinearTransformation {
                factor: t.attribute("factor").map_or(Ok(1.0), |v| number(v, &at))?,
                offset: t.attribute("offset").map_or(Ok(0.0), |v| number(v, &at))?,
            }),
            None => None,
        };
        connections.push(Connection {
            start_element: start_element.into(),
            start_connector: required(c, "startConnector", &at)?.into(),
            end_element: end_element.into(),
            end_connector: required(c, "endConnector", &at)?.into(),
            transformation,
        });
    }
    let experiment = match root.child("DefaultExperiment") {
        Some(e) => Experiment {
            start_time: e.attribute("startTime").map_or(Ok(0.0), |v| number(v, file))?,
            stop_time: e.attribute("stopTime").map(|v| number(v, file)).transpose()?,
            step_size: annotation(e, super::OSP_ANNOTATION)
                .and_then(|a| a.child("FixedStepAlgorithm"))
                .and_then(|f| f.attribute("baseStepSize"))
                .map(|v| number(v, file))
                .transpose()?,
        },
        None => Experiment {
            start_time: 0.0,
            stop_time: None,
            step_size: None,
        },
    };
    let closed_loop = annotation(&root, super::CLOSED_LOOP_ANNOTATION)
        .map(|a| closed_loop(a, file))
        .transpose()?;
    Ok(SystemDescription {
        name: required(system, "name", file)?.into(),
        components,
        connections,
        experiment,
        closed_loop,
    })
}

/// The content of the annotation of `kind` among `element`'s Annotations.
fn annotation<'a>(element: &'a Element, kind: &str) -> Option<&'a Element> {
    element
        .child("Annotations")?
        .children_named("Annotation")
        .find(|a| a.attribute("type") == Some(kind))?
        .children
        .first()
}

fn component(element: &Element, file: &str) -> Result<Component, String> {
    let name = required(element, "name", file)?;
    let at = format!("{file}: component '{name}'");
    if let Some(kind) = element.attribute("type")
        && kind != "application/x-fmu-sharedlibrary"
    {
        return Err(format!(
            "{at} has type '{kind}'; only FMUs (application/x-fmu-sharedlibrary) are supported"
        ));
    }
    let mut connectors = Vec::new();
    for c in element
        .child("Connectors")
        .iter()
        .flat_map(|c| c.children_named("Connector"))
    {
        let kind = match required(c, "kind", &at)? {
            "input" => ConnectorKind::Input,
            "output" => ConnectorKind::Output,
            "parameter" | "calculatedParameter" => ConnectorKind::Parameter,
            other => {
                return Err(format!(
                    "{at}: connector kind '{other}' is not supported (input, output, parameter)"
                ));
            }
        };
        connectors.push(Connector {
            name: required(c, "name", &at)?.into(),
            kind,
            unit: c
                .child("Real")
                .and_then(|r| r.attribute("unit"))
                .map(str::to_owned),
        });
    }
    let mut parameter_sets = Vec::new();
    for binding in element
        .child("ParameterBindings")
        .iter()
        .flat_map(|b| b.children_named("ParameterBinding"))
    {
        if binding.child("ParameterValues").is_some() || binding.child("ParameterMapping").is_some() {
            return Err(format!(
                "{at}: inline parameter values and parameter mappings are not supported; bind an .ssv file with source"
            ));
        }
        parameter_sets.push(required(binding, "source", &at)?.into());
    }
    Ok(Component {
        name: name.into(),
        source: required(element, "source", &at)?.into(),
        connectors,
        parameter_sets,
    })
}

fn closed_loop(element: &Element, file: &str) -> Result<ClosedLoop, String> {
    let at = format!("{file}: closed-loop annotation");
    let target = DesignTarget {
        robot: required(element, "robot", &at)?.into(),
        urdf_sha256: required(element, "urdfSha256", &at)?.into(),
        drives_sha256: required(element, "drivesSha256", &at)?.into(),
        tip: required(element, "tip", &at)?.into(),
        task: required(element, "task", &at)?.into(),
    };
    let mut signals = Vec::new();
    for s in element.children_named("Signal") {
        let role_name = required(s, "role", &at)?;
        let role = Role::ALL
            .into_iter()
            .find(|r| r.name() == role_name)
            .ok_or_else(|| format!("{at}: unknown signal role '{role_name}'"))?;
        signals.push(Signal {
            role,
            component: required(s, "component", &at)?.into(),
            variables: required(s, "variables", &at)?
                .split_whitespace()
                .map(str::to_owned)
                .collect(),
        });
    }
    let guarantee = element
        .child("Guarantee")
        .map(|g| -> Result<Guarantee, String> {
            let value = |name: &str| number(required(g, name, &at)?, &at);
            Ok(Guarantee {
                sigma: value("sigma")?,
                c: value("c")?,
                settling_time: value("T")?,
                settling_time_sublevel: value("T_sublevel")?,
                z0: value("z0")?,
            })
        })
        .transpose()?;
    Ok(ClosedLoop {
        target,
        signals,
        guarantee,
    })
}

/// The parameters of an .ssv file (`file` names it in errors).
pub fn read_parameter_set(text: &str, file: &str) -> Result<ParameterSet, String> {
    let root = root(text, file, "ssv", "ParameterSet")?;
    let mut parameters = Vec::new();
    for p in root
        .child("Parameters")
        .iter()
        .flat_map(|p| p.children_named("Parameter"))
    {
        let name = required(p, "name", file)?;
        let at = format!("{file}: parameter '{name}'");
        let typed = p.children.first().ok_or_else(|| format!("{at} has no value"))?;
        let text = required(typed, "value", &at)?;
        let value = match typed.name.as_str() {
            "Real" => Start::Real(number(text, &at)?),
            "Integer" => Start::Integer(
                text.trim()
                    .parse()
                    .map_err(|_| format!("{at}: '{text}' is not an integer"))?,
            ),
            "Boolean" => Start::Boolean(match text.trim() {
                "true" | "1" => true,
                "false" | "0" => false,
                _ => return Err(format!("{at}: '{text}' is not a boolean")),
            }),
            other => {
                return Err(format!(
                    "{at}: {other} values are not supported (Real, Integer, Boolean)"
                ));
            }
        };
        parameters.push(Parameter {
            name: name.into(),
            value,
            unit: typed.attribute("unit").map(str::to_owned),
        });
    }
    Ok(ParameterSet {
        name: required(&root, "name", file)?.into(),
        parameters,
    })
}
