//! SystemStructure.ssd and .ssv as XML (serde-xml-rs), in the SSP 1.0 schemas'
//! element order, with the `ssd:`/`ssc:`/`ssv:` prefixes libcosim matches literally.

use super::{ClosedLoop, Component, Connection, ParameterSet, ParameterValues, SystemDescription};
use crate::contract::{BaseUnit, Start, base_unit};
use serde::Serialize;
use std::collections::BTreeSet;

const SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
const OSP: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";
const ROBOFMU: &str = "urn:robofmu:closed-loop:1";

/// An xs:double: shortest round-trip digits, INF/-INF for infinities.
pub fn xsd_double(x: f64) -> String {
    if x.is_infinite() {
        if x > 0.0 { "INF".into() } else { "-INF".into() }
    } else {
        format!("{x:?}")
    }
}

#[derive(Serialize)]
#[serde(rename = "ssd:SystemStructureDescription")]
struct Document<'a> {
    #[serde(rename = "@xmlns:ssc")]
    ssc: &'static str,
    #[serde(rename = "@xmlns:ssd")]
    ssd: &'static str,
    #[serde(rename = "@xmlns:osp")]
    osp: &'static str,
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "@generationTool")]
    generation_tool: String,
    #[serde(rename = "ssd:System")]
    system: System<'a>,
    #[serde(rename = "ssd:Units")]
    units: Units,
    #[serde(rename = "ssd:DefaultExperiment")]
    experiment: DefaultExperiment,
    #[serde(rename = "ssd:Annotations", skip_serializing_if = "Option::is_none")]
    annotations: Option<Annotations<ClosedLoopAnnotation>>,
}

#[derive(Serialize)]
struct System<'a> {
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "ssd:Elements")]
    elements: Elements,
    #[serde(rename = "ssd:Connections")]
    connections: Connections,
}

#[derive(Serialize)]
struct Elements {
    #[serde(rename = "ssd:Component")]
    components: Vec<ComponentXml>,
}

#[derive(Serialize)]
struct ComponentXml {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@type")]
    kind: &'static str,
    #[serde(rename = "@source")]
    source: String,
    #[serde(rename = "ssd:Connectors")]
    connectors: Connectors,
    #[serde(rename = "ssd:ParameterBindings", skip_serializing_if = "Option::is_none")]
    bindings: Option<ParameterBindings>,
}

#[derive(Serialize)]
struct Connectors {
    #[serde(rename = "ssd:Connector")]
    connectors: Vec<ConnectorXml>,
}

#[derive(Serialize)]
struct ConnectorXml {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@kind")]
    kind: &'static str,
    #[serde(rename = "ssc:Real")]
    real: RealType,
}

#[derive(Serialize)]
struct RealType {
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    unit: Option<String>,
}

#[derive(Serialize)]
struct ParameterBindings {
    #[serde(rename = "ssd:ParameterBinding")]
    bindings: Vec<ParameterBinding>,
}

#[derive(Serialize)]
struct ParameterBinding {
    #[serde(rename = "@source")]
    source: String,
}

#[derive(Serialize)]
struct Connections {
    #[serde(rename = "ssd:Connection")]
    connections: Vec<ConnectionXml>,
}

#[derive(Serialize)]
struct ConnectionXml {
    #[serde(rename = "@startElement")]
    start_element: String,
    #[serde(rename = "@startConnector")]
    start_connector: String,
    #[serde(rename = "@endElement")]
    end_element: String,
    #[serde(rename = "@endConnector")]
    end_connector: String,
    #[serde(rename = "@suppressUnitConversion", skip_serializing_if = "Option::is_none")]
    suppress_unit_conversion: Option<&'static str>,
    #[serde(rename = "ssc:LinearTransformation", skip_serializing_if = "Option::is_none")]
    transformation: Option<LinearTransformationXml>,
}

#[derive(Serialize)]
struct LinearTransformationXml {
    #[serde(rename = "@factor")]
    factor: String,
    #[serde(rename = "@offset")]
    offset: String,
}

#[derive(Serialize)]
struct Units {
    #[serde(rename = "ssc:Unit")]
    units: Vec<UnitXml>,
}

#[derive(Serialize)]
struct UnitXml {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "ssc:BaseUnit")]
    base: BaseUnit,
}

#[derive(Serialize)]
struct DefaultExperiment {
    #[serde(rename = "@startTime")]
    start_time: String,
    #[serde(rename = "@stopTime", skip_serializing_if = "Option::is_none")]
    stop_time: Option<String>,
    #[serde(rename = "ssd:Annotations", skip_serializing_if = "Option::is_none")]
    annotations: Option<Annotations<OspAnnotation>>,
}

#[derive(Serialize)]
struct Annotations<T> {
    #[serde(rename = "ssc:Annotation")]
    annotation: T,
}

#[derive(Serialize)]
struct OspAnnotation {
    #[serde(rename = "@type")]
    kind: &'static str,
    #[serde(rename = "osp:Algorithm")]
    algorithm: OspAlgorithm,
}

#[derive(Serialize)]
struct ClosedLoopAnnotation {
    #[serde(rename = "@type")]
    kind: &'static str,
    #[serde(rename = "rf:ClosedLoop")]
    closed_loop: ClosedLoopXml,
}

#[derive(Serialize)]
struct OspAlgorithm {
    #[serde(rename = "osp:FixedStepAlgorithm")]
    fixed_step: FixedStep,
}

#[derive(Serialize)]
struct FixedStep {
    #[serde(rename = "@baseStepSize")]
    base_step_size: String,
}

#[derive(Serialize)]
struct ClosedLoopXml {
    #[serde(rename = "@xmlns:rf")]
    namespace: &'static str,
    #[serde(rename = "@robot")]
    robot: String,
    #[serde(rename = "@urdfSha256")]
    urdf_sha256: String,
    #[serde(rename = "@drivesSha256")]
    drives_sha256: String,
    #[serde(rename = "@tip")]
    tip: String,
    #[serde(rename = "@task")]
    task: String,
    #[serde(rename = "rf:Signal")]
    signals: Vec<SignalXml>,
    #[serde(rename = "rf:Guarantee", skip_serializing_if = "Option::is_none")]
    guarantee: Option<GuaranteeXml>,
}

#[derive(Serialize)]
struct SignalXml {
    #[serde(rename = "@role")]
    role: &'static str,
    #[serde(rename = "@component")]
    component: String,
    #[serde(rename = "@variables")]
    variables: String,
}

#[derive(Serialize)]
struct GuaranteeXml {
    #[serde(rename = "@sigma")]
    sigma: String,
    #[serde(rename = "@c")]
    c: String,
    #[serde(rename = "@T")]
    settling_time: String,
    #[serde(rename = "@T_sublevel")]
    settling_time_sublevel: String,
    #[serde(rename = "@z0")]
    z0: String,
}

fn render(document: &impl Serialize) -> String {
    let config = serde_xml_rs::SerdeXml::new().emitter(xml::EmitterConfig::new().perform_indent(true));
    let mut text = config.to_string(document).expect("the document serializes");
    text.push('\n');
    text
}

/// A component's XML; its bindings must be plain parameter files (robofmu writes no
/// inline values, prefixes or mappings).
fn component_xml(c: &Component) -> Result<ComponentXml, String> {
    let sources = c
        .parameter_bindings
        .iter()
        .map(|b| match (&b.values, b.prefix.as_str(), &b.mapping) {
            (ParameterValues::File(source), "", None) => Ok(ParameterBinding {
                source: source.clone(),
            }),
            _ => Err(format!(
                "component '{}': only parameter bindings of an .ssv file without prefix or mapping are written",
                c.name
            )),
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(ComponentXml {
        name: c.name.clone(),
        kind: "application/x-fmu-sharedlibrary",
        source: c.source.clone(),
        connectors: Connectors {
            connectors: c
                .connectors
                .iter()
                .map(|k| ConnectorXml {
                    name: k.name.clone(),
                    kind: k.kind.name(),
                    real: RealType { unit: k.unit.clone() },
                })
                .collect(),
        },
        bindings: (!sources.is_empty()).then_some(ParameterBindings { bindings: sources }),
    })
}

fn connection_xml(c: &Connection) -> ConnectionXml {
    ConnectionXml {
        start_element: c.start_element.clone(),
        start_connector: c.start_connector.clone(),
        end_element: c.end_element.clone(),
        end_connector: c.end_connector.clone(),
        suppress_unit_conversion: c.suppress_unit_conversion.then_some("true"),
        transformation: c.transformation.map(|t| LinearTransformationXml {
            factor: xsd_double(t.factor),
            offset: xsd_double(t.offset),
        }),
    }
}

fn closed_loop_xml(c: &ClosedLoop) -> ClosedLoopXml {
    ClosedLoopXml {
        namespace: ROBOFMU,
        robot: c.target.robot.clone(),
        urdf_sha256: c.target.urdf_sha256.clone(),
        drives_sha256: c.target.drives_sha256.clone(),
        tip: c.target.tip.clone(),
        task: c.target.task.clone(),
        signals: c
            .signals
            .iter()
            .map(|s| SignalXml {
                role: s.role.name(),
                component: s.component.clone(),
                variables: s.variables.join(" "),
            })
            .collect(),
        guarantee: c.guarantee.as_ref().map(|g| GuaranteeXml {
            sigma: xsd_double(g.sigma),
            c: xsd_double(g.c),
            settling_time: xsd_double(g.settling_time),
            settling_time_sublevel: xsd_double(g.settling_time_sublevel),
            z0: xsd_double(g.z0),
        }),
    }
}

/// The definitions of the units `used` by `what` (connector, parameter), each once,
/// in name order; every one must be robofmu's (see [`crate::contract::UNITS`]).
fn units<'a>(used: impl Iterator<Item = &'a str>, what: &str) -> Result<Vec<UnitXml>, String> {
    used.collect::<BTreeSet<&str>>()
        .into_iter()
        .map(|name| {
            Ok(UnitXml {
                name: name.into(),
                base: base_unit(name).ok_or_else(|| format!("{what} unit '{name}' has no SI definition"))?,
            })
        })
        .collect()
}

/// SystemStructure.ssd of a system. Every unit a connector uses must be one of
/// robofmu's.
pub fn write_system(system: &SystemDescription) -> Result<String, String> {
    if !system.parameter_bindings.is_empty() {
        return Err(
            "parameter bindings of the system itself are not written (bind them on its components)".into(),
        );
    }
    let connector_units = system
        .components
        .iter()
        .flat_map(|c| c.connectors.iter().filter_map(|k| k.unit.as_deref()));
    let units = units(connector_units, "connector")?;
    let experiment = &system.experiment;
    let document = Document {
        ssc: SSC,
        ssd: SSD,
        osp: OSP,
        version: "1.0",
        name: &system.name,
        generation_tool: format!("robofmu {}", env!("CARGO_PKG_VERSION")),
        system: System {
            name: &system.name,
            elements: Elements {
                components: system
                    .components
                    .iter()
                    .map(component_xml)
                    .collect::<Result<_, _>>()?,
            },
            connections: Connections {
                connections: system.connections.iter().map(connection_xml).collect(),
            },
        },
        units: Units { units },
        experiment: DefaultExperiment {
            start_time: xsd_double(experiment.start_time),
            stop_time: experiment.stop_time.map(xsd_double),
            annotations: experiment.step_size.map(|step| Annotations {
                annotation: OspAnnotation {
                    kind: super::OSP_ANNOTATION,
                    algorithm: OspAlgorithm {
                        fixed_step: FixedStep {
                            base_step_size: xsd_double(step),
                        },
                    },
                },
            }),
        },
        annotations: system.closed_loop.as_ref().map(|c| Annotations {
            annotation: ClosedLoopAnnotation {
                kind: super::CLOSED_LOOP_ANNOTATION,
                closed_loop: closed_loop_xml(c),
            },
        }),
    };
    Ok(render(&document))
}

#[derive(Serialize)]
#[serde(rename = "ssv:ParameterSet")]
struct ParameterSetXml<'a> {
    #[serde(rename = "@xmlns:ssc")]
    ssc: &'static str,
    #[serde(rename = "@xmlns:ssv")]
    ssv: &'static str,
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "ssv:Parameters")]
    parameters: ParametersXml,
    #[serde(rename = "ssv:Units", skip_serializing_if = "Option::is_none")]
    units: Option<Units>,
}

#[derive(Serialize)]
struct ParametersXml {
    #[serde(rename = "ssv:Parameter")]
    parameters: Vec<ParameterXml>,
}

#[derive(Serialize)]
struct ParameterXml {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "ssv:Real", skip_serializing_if = "Option::is_none")]
    real: Option<ValueXml>,
    #[serde(rename = "ssv:Integer", skip_serializing_if = "Option::is_none")]
    integer: Option<ValueXml>,
    #[serde(rename = "ssv:Boolean", skip_serializing_if = "Option::is_none")]
    boolean: Option<ValueXml>,
}

#[derive(Serialize)]
struct ValueXml {
    #[serde(rename = "@value")]
    value: String,
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    unit: Option<String>,
}

/// An .ssv parameter set; every unit used must be one of robofmu's.
pub fn write_parameter_set(set: &ParameterSet) -> Result<String, String> {
    let units = units(
        set.parameters.iter().filter_map(|p| p.unit.as_deref()),
        "parameter",
    )?;
    let parameters = set
        .parameters
        .iter()
        .map(|p| {
            let value = |text: String, unit: Option<String>| Some(ValueXml { value: text, unit });
            let (real, integer, boolean) = match p.value {
                Start::Real(x) => (value(xsd_double(x), p.unit.clone()), None, None),
                Start::Integer(k) => (None, value(k.to_string(), None), None),
                Start::Boolean(b) => (None, None, value(b.to_string(), None)),
            };
            ParameterXml {
                name: p.name.clone(),
                real,
                integer,
                boolean,
            }
        })
        .collect();
    Ok(render(&ParameterSetXml {
        ssc: SSC,
        ssv: SSV,
        version: "1.0",
        name: &set.name,
        parameters: ParametersXml { parameters },
        units: (!units.is_empty()).then_some(Units { units }),
    }))
}
