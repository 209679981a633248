//! Reading SystemStructure.ssd and .ssv files, robofmu's or any tool's (element
//! names are matched without their namespace prefixes).

use super::{
    ClosedLoop, Component, Connection, Connector, ConnectorKind, Experiment, LinearTransformation,
    MappingEntry, MappingSource, Parameter, ParameterBinding, ParameterMapping, ParameterSet,
    ParameterValues, Role, Signal, SystemDescription, UnitDefinition,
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
        let at = format!(
            "{at} {start_element}.{} -> {end_element}.{}",
            c.attribute("startConnector").unwrap_or_default(),
            c.attribute("endConnector").unwrap_or_default()
        );
        connections.push(Connection {
            start_element: start_element.into(),
            start_connector: required(c, "startConnector", &at)?.into(),
            end_element: end_element.into(),
            end_connector: required(c, "endConnector", &at)?.into(),
            transformation: transformation(c, &at)?,
            suppress_unit_conversion: flag(c, "suppressUnitConversion", &at)?,
        });
    }
    let parameter_bindings = system
        .child("ParameterBindings")
        .iter()
        .flat_map(|b| b.children_named("ParameterBinding"))
        .map(|b| parameter_binding(b, &format!("{file}: the system")))
        .collect::<Result<_, _>>()?;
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
        parameter_bindings,
        units: read_unit_definitions(&root, file)?,
    })
}

/// The `<Units>` (SSP) or `<UnitDefinitions>` (FMI) definitions under `parent`.
pub fn read_unit_definitions(parent: &Element, file: &str) -> Result<Vec<UnitDefinition>, String> {
    parent
        .children
        .iter()
        .filter(|c| c.name == "Units" || c.name == "UnitDefinitions")
        .flat_map(|u| u.children_named("Unit"))
        .map(|u| UnitDefinition::read(u, file))
        .collect()
}

/// An xs:boolean attribute (absent: false).
fn flag(element: &Element, attribute: &str, at: &str) -> Result<bool, String> {
    match element.attribute(attribute).map(str::trim) {
        None | Some("false" | "0") => Ok(false),
        Some("true" | "1") => Ok(true),
        Some(other) => Err(format!("{at}: {attribute}=\"{other}\" is not true or false")),
    }
}

/// The element's ssc:LinearTransformation; the other transformations are refused.
fn transformation(element: &Element, at: &str) -> Result<Option<LinearTransformation>, String> {
    for other in [
        "BooleanMappingTransformation",
        "IntegerMappingTransformation",
        "EnumerationMappingTransformation",
    ] {
        if element.child(other).is_some() {
            return Err(format!(
                "{at}: ssc:{other} is not supported (only ssc:LinearTransformation)"
            ));
        }
    }
    element
        .child("LinearTransformation")
        .map(|t| {
            Ok(LinearTransformation {
                factor: t.attribute("factor").map_or(Ok(1.0), |v| number(v, at))?,
                offset: t.attribute("offset").map_or(Ok(0.0), |v| number(v, at))?,
            })
        })
        .transpose()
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
    let parameter_bindings = element
        .child("ParameterBindings")
        .iter()
        .flat_map(|b| b.children_named("ParameterBinding"))
        .map(|b| parameter_binding(b, &at))
        .collect::<Result<_, _>>()?;
    Ok(Component {
        name: name.into(),
        source: required(element, "source", &at)?.into(),
        connectors,
        parameter_bindings,
    })
}

/// Err unless `element`'s MIME type (attribute `type`) is absent or `expected`, and its
/// `source` is resolved against the SSD.
fn check_source_kind(element: &Element, expected: &str, at: &str) -> Result<(), String> {
    if let Some(kind) = element.attribute("type")
        && kind != expected
    {
        return Err(format!(
            "{at}: <ssd:{}> of type '{kind}' is not supported (only {expected})",
            element.name
        ));
    }
    match element.attribute("sourceBase") {
        None | Some("SSD") => Ok(()),
        Some(other) => Err(format!(
            "{at}: <ssd:{}> with sourceBase=\"{other}\" is not supported; give its source relative to the .ssd",
            element.name
        )),
    }
}

fn parameter_binding(binding: &Element, at: &str) -> Result<ParameterBinding, String> {
    check_source_kind(binding, "application/x-ssp-parameter-set", at)?;
    let values = match (binding.attribute("source"), binding.child("ParameterValues")) {
        (Some(_), Some(_)) => {
            return Err(format!(
                "{at}: a parameter binding has both a source and <ssd:ParameterValues>; give one"
            ));
        }
        (Some(source), None) => ParameterValues::File(source.into()),
        (None, Some(inline)) => {
            let set = inline
                .child("ParameterSet")
                .ok_or_else(|| format!("{at}: <ssd:ParameterValues> holds no <ssv:ParameterSet>"))?;
            ParameterValues::Inline(parameter_set(set, &format!("{at}: inline parameter values"))?)
        }
        (None, None) => {
            return Err(format!(
                "{at}: a parameter binding gives no values (a source .ssv or <ssd:ParameterValues>)"
            ));
        }
    };
    let mapping = match binding.child("ParameterMapping") {
        None => None,
        Some(m) => {
            check_source_kind(m, "application/x-ssp-parameter-mapping", at)?;
            Some(match (m.attribute("source"), m.child("ParameterMapping")) {
                (Some(source), _) => MappingSource::File(source.into()),
                (None, Some(inline)) => MappingSource::Inline(parameter_mapping(
                    inline,
                    &format!("{at}: inline parameter mapping"),
                )?),
                (None, None) => MappingSource::Inline(ParameterMapping { entries: Vec::new() }),
            })
        }
    };
    Ok(ParameterBinding {
        values,
        prefix: binding.attribute("prefix").unwrap_or_default().into(),
        mapping,
    })
}

fn parameter_mapping(root: &Element, file: &str) -> Result<ParameterMapping, String> {
    let entries = root
        .children_named("MappingEntry")
        .map(|e| {
            let source = required(e, "source", file)?;
            let at = format!("{file}: mapping entry '{source}'");
            Ok(MappingEntry {
                source: source.into(),
                target: required(e, "target", &at)?.into(),
                transformation: transformation(e, &at)?,
                suppress_unit_conversion: flag(e, "suppressUnitConversion", &at)?,
            })
        })
        .collect::<Result<_, String>>()?;
    Ok(ParameterMapping { entries })
}

/// The entries of an .ssm file (`file` names it in errors).
pub fn read_parameter_mapping(text: &str, file: &str) -> Result<ParameterMapping, String> {
    parameter_mapping(&root(text, file, "ssm", "ParameterMapping")?, file)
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
    parameter_set(&root(text, file, "ssv", "ParameterSet")?, file)
}

/// The parameters of an `<ssv:ParameterSet>`, in a file or inline.
fn parameter_set(root: &Element, file: &str) -> Result<ParameterSet, String> {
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
        name: required(root, "name", file)?.into(),
        parameters,
        units: read_unit_definitions(root, file)?,
    })
}
