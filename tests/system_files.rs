//! The files a closed loop is described by: SystemStructure.ssd and .ssv (written and
//! read back), the loop parameters as the units' start values, and design.json.

use robofmu::contract::{
    DesignFile, DesignTarget, DriveGains, Guarantee, LOOP_UNITS, LoopParameters, Start, UnitKind,
};
use robofmu::control::trajectory::Trajectory;
use robofmu::ssp::{
    ClosedLoop, Component, Connection, Connector, ConnectorKind, Experiment, LinearTransformation,
    MappingEntry, MappingSource, Parameter, ParameterBinding, ParameterMapping, ParameterSet,
    ParameterValues, Role, Signal, SystemDescription, UnitDefinition, read_parameter_mapping,
    read_parameter_set, read_system, write_parameter_set, write_system,
};
use std::collections::BTreeMap;

fn target() -> DesignTarget {
    DesignTarget {
        robot: "arm".into(),
        urdf_sha256: "ab".repeat(32),
        drives_sha256: "cd".repeat(32),
        tip: "tool0".into(),
        task: "planar-xz".into(),
    }
}

fn parameters() -> LoopParameters {
    LoopParameters {
        q0: vec![0.3, -1.2],
        qd0: vec![0.0, 0.1],
        drive: DriveGains {
            kp: vec![500.0, 20.0],
            ki: vec![1e4, 400.0],
            gamma: vec![0.0, 1e7],
            xi0: vec![1e-3, -2e-4],
        },
        task_gain: vec![20.0, 10.0],
        null_space_gain: 2.5,
        q_rest: vec![0.25, -1.0],
        trajectory: Trajectory::parse("shape=circle;x0=0.3,-0.6;radius=0.05;period=4;axes=1,2;ramp=4", 2)
            .unwrap(),
    }
}

#[test]
fn a_system_description_reads_back_as_written() {
    let system = SystemDescription {
        name: "arm_System".into(),
        components: vec![
            Component {
                name: "Plant".into(),
                source: "resources/plant.fmu".into(),
                connectors: vec![
                    Connector {
                        name: "q[1]".into(),
                        kind: ConnectorKind::Output,
                        unit: Some("rad".into()),
                    },
                    Connector {
                        name: "tau[1]".into(),
                        kind: ConnectorKind::Input,
                        unit: Some("N.m".into()),
                    },
                ],
                parameter_bindings: vec![ParameterBinding::file("resources/Plant.ssv")],
            },
            Component {
                name: "Drive".into(),
                source: "resources/drive.fmu".into(),
                connectors: vec![],
                parameter_bindings: vec![],
            },
        ],
        connections: vec![Connection {
            start_element: "Drive".into(),
            start_connector: "tau[1]".into(),
            end_element: "Plant".into(),
            end_connector: "tau[1]".into(),
            transformation: Some(LinearTransformation {
                factor: 2.5,
                offset: -0.125,
            }),
            suppress_unit_conversion: true,
        }],
        experiment: Experiment {
            start_time: 0.0,
            stop_time: Some(12.0),
            step_size: Some(1e-3),
        },
        closed_loop: Some(ClosedLoop {
            target: target(),
            signals: vec![Signal {
                role: Role::JointPosition,
                component: "Plant".into(),
                variables: vec!["q[1]".into(), "q[2]".into()],
            }],
            guarantee: Some(Guarantee {
                sigma: 0.05,
                c: 1e-3,
                settling_time: 512.0,
                settling_time_sublevel: 17.5,
                z0: 5e-3,
            }),
        }),
        parameter_bindings: Vec::new(),
        units: Vec::new(),
    };
    let text = write_system(&system).unwrap();
    // libcosim matches the prefixes literally and needs the step in the OSP annotation.
    for needle in [
        "<ssd:SystemStructureDescription",
        "version=\"1.0\"",
        "<ssc:Real unit=\"rad\"",
        "<osp:FixedStepAlgorithm baseStepSize=\"0.001\"",
        "<ssc:LinearTransformation factor=\"2.5\" offset=\"-0.125\"",
        "suppressUnitConversion=\"true\"",
    ] {
        assert!(text.contains(needle), "no {needle} in\n{text}");
    }
    // The units used are defined in SI base units.
    let units = vec![
        unit("N.m", [1, 2, -2, 0, 0, 0, 0, 0]),
        unit("rad", [0, 0, 0, 0, 0, 0, 0, 1]),
    ];
    assert_eq!(
        read_system(&text, "test.ssd").unwrap(),
        SystemDescription { units, ..system }
    );
}

/// An SSD as another tool writes it: other namespace prefixes, values inline under a
/// prefix with an inline mapping, a mapping file, a binding of the system, units with a
/// factor and an offset.
const OTHERS_SSD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<SystemStructureDescription xmlns="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:c="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:v="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:m="http://ssp-standard.org/SSP1/SystemStructureParameterMapping" version="1.0" name="others">
  <System name="plant">
    <ParameterBindings>
      <ParameterBinding source="resources/all.ssv" prefix="Oven."/>
    </ParameterBindings>
    <Elements>
      <Component name="Oven" source="resources/oven.fmu">
        <Connectors>
          <Connector name="T" kind="output"><c:Real unit="degC"/></Connector>
        </Connectors>
        <ParameterBindings>
          <ParameterBinding prefix="p.">
            <ParameterValues>
              <v:ParameterSet version="1.0" name="inline">
                <v:Parameters>
                  <v:Parameter name="T0"><v:Real value="20" unit="degC"/></v:Parameter>
                </v:Parameters>
              </v:ParameterSet>
            </ParameterValues>
            <ParameterMapping>
              <m:ParameterMapping version="1.0">
                <m:MappingEntry source="p.T0" target="T_start" suppressUnitConversion="true">
                  <c:LinearTransformation factor="1" offset="273.15"/>
                </m:MappingEntry>
              </m:ParameterMapping>
            </ParameterMapping>
          </ParameterBinding>
          <ParameterBinding source="resources/oven.ssv">
            <ParameterMapping source="resources/oven.ssm"/>
          </ParameterBinding>
        </ParameterBindings>
      </Component>
    </Elements>
  </System>
  <Units>
    <c:Unit name="degC"><c:BaseUnit K="1" offset="273.15"/></c:Unit>
  </Units>
</SystemStructureDescription>
"#;

#[test]
fn an_ssd_as_other_tools_write_it_reads_with_its_bindings_mappings_and_units() {
    let system = read_system(OTHERS_SSD, "others.ssd").unwrap();
    assert_eq!(
        system.parameter_bindings,
        [ParameterBinding {
            prefix: "Oven.".into(),
            ..ParameterBinding::file("resources/all.ssv")
        }]
    );
    let oven = &system.components[0];
    assert_eq!(oven.connectors[0].unit.as_deref(), Some("degC"));
    let [inline, file] = &oven.parameter_bindings[..] else {
        panic!("two bindings: {:?}", oven.parameter_bindings)
    };
    let ParameterValues::Inline(set) = &inline.values else {
        panic!("inline values: {inline:?}")
    };
    assert_eq!(
        (set.parameters[0].value, set.parameters[0].unit.as_deref()),
        (Start::Real(20.0), Some("degC"))
    );
    assert_eq!(inline.prefix, "p.");
    assert_eq!(
        inline.mapping,
        Some(MappingSource::Inline(ParameterMapping {
            entries: vec![MappingEntry {
                source: "p.T0".into(),
                target: "T_start".into(),
                transformation: Some(LinearTransformation {
                    factor: 1.0,
                    offset: 273.15
                }),
                suppress_unit_conversion: true,
            }]
        }))
    );
    assert_eq!(
        file.mapping,
        Some(MappingSource::File("resources/oven.ssm".into()))
    );
    let celsius = UnitDefinition {
        name: "degC".into(),
        exponents: [0, 0, 0, 0, 1, 0, 0, 0],
        factor: 1.0,
        offset: 273.15,
    };
    assert_eq!(system.units, [celsius]);
    let mapping = read_parameter_mapping(
        r#"<ssm:ParameterMapping xmlns:ssm="http://ssp-standard.org/SSP1/SystemStructureParameterMapping" version="1.0">
             <ssm:MappingEntry source="power_kW" target="P"/>
           </ssm:ParameterMapping>"#,
        "oven.ssm",
    )
    .unwrap();
    assert_eq!(
        (
            mapping.entries[0].source.as_str(),
            mapping.entries[0].target.as_str()
        ),
        ("power_kW", "P")
    );
}

#[test]
fn what_the_reader_does_not_support_is_refused_by_name() {
    let refused =
        |from: &str, to: &str| read_system(&OTHERS_SSD.replace(from, to), "others.ssd").unwrap_err();
    assert!(
        refused("<c:LinearTransformation factor=\"1\" offset=\"273.15\"/>", "<c:IntegerMappingTransformation/>")
            .ends_with("mapping entry 'p.T0': ssc:IntegerMappingTransformation is not supported (only ssc:LinearTransformation)")
    );
    assert!(
        refused("<ParameterMapping source=", "<ParameterMapping sourceBase=\"component\" source=")
            .ends_with("<ssd:ParameterMapping> with sourceBase=\"component\" is not supported; give its source relative to the .ssd")
    );
    assert!(
        refused(
            "<ParameterBinding source=\"resources/oven.ssv\">",
            "<ParameterBinding source=\"resources/oven.ssv\"><ParameterValues/>"
        )
        .ends_with("a parameter binding has both a source and <ssd:ParameterValues>; give one")
    );
}

fn unit(name: &str, exponents: [i32; 8]) -> UnitDefinition {
    UnitDefinition {
        name: name.into(),
        exponents,
        factor: 1.0,
        offset: 0.0,
    }
}

#[test]
fn a_parameter_set_reads_back_as_written_infinities_included() {
    let set = ParameterSet {
        name: "PiDrive".into(),
        parameters: vec![
            Parameter {
                name: "kp[1]".into(),
                value: Start::Real(0.1 + 0.2),
                unit: Some("N.m.s/rad".into()),
            },
            Parameter {
                name: "tau_max[1]".into(),
                value: Start::Real(f64::INFINITY),
                unit: Some("N.m".into()),
            },
            Parameter {
                name: "shape".into(),
                value: Start::Integer(2),
                unit: None,
            },
            Parameter {
                name: "limit_torque".into(),
                value: Start::Boolean(true),
                unit: None,
            },
        ],
        units: Vec::new(),
    };
    let text = write_parameter_set(&set).unwrap();
    assert!(
        text.contains("value=\"INF\""),
        "xs:double writes infinity as INF:\n{text}"
    );
    assert!(
        text.contains("<ssc:Unit name=\"N.m.s/rad\">"),
        "units used are defined:\n{text}"
    );
    let units = vec![
        unit("N.m", [1, 2, -2, 0, 0, 0, 0, 0]),
        unit("N.m.s/rad", [1, 2, -1, 0, 0, 0, 0, -1]),
    ];
    assert_eq!(
        read_parameter_set(&text, "test.ssv").unwrap(),
        ParameterSet { units, ..set }
    );
}

#[test]
fn a_unit_without_an_si_definition_is_refused() {
    let set = ParameterSet {
        name: "x".into(),
        parameters: vec![Parameter {
            name: "p".into(),
            value: Start::Real(1.0),
            unit: Some("furlong".into()),
        }],
        units: Vec::new(),
    };
    assert_eq!(
        write_parameter_set(&set).unwrap_err(),
        "parameter unit 'furlong' has no SI definition"
    );
}

fn sections(p: &LoopParameters) -> BTreeMap<UnitKind, BTreeMap<String, Start>> {
    LOOP_UNITS
        .iter()
        .map(|&unit| (unit, p.unit_values(unit).into_iter().collect()))
        .collect()
}

/// Why the unit values of `p` do not read back once `unit`'s `name` is set to `value`.
fn refusal_with(p: &LoopParameters, unit: UnitKind, name: &str, value: Start) -> String {
    let mut values = sections(p);
    values.get_mut(&unit).unwrap().insert(name.into(), value);
    LoopParameters::from_unit_values(&values, 2, 2, None).unwrap_err()
}

#[test]
fn loop_parameters_read_back_from_the_units_start_values() {
    let p = parameters();
    assert_eq!(
        LoopParameters::from_unit_values(&sections(&p), 2, 2, None).unwrap(),
        p
    );
}

#[test]
fn unit_values_that_do_not_fit_are_named() {
    let p = parameters();
    let e = refusal_with(&p, UnitKind::Rmrc, "K[3]", Start::Real(1.0));
    assert!(
        e.starts_with("unknown Rmrc value 'K[3]'; the design's Rmrc values are K[1], K[2]"),
        "{e}"
    );

    let mut missing = sections(&p);
    missing.get_mut(&UnitKind::PiDrive).unwrap().remove("xi0[2]");
    let e = LoopParameters::from_unit_values(&missing, 2, 2, None).unwrap_err();
    assert_eq!(e, "PiDrive has no xi0[2] (xi0 has 2 entries)");

    let e = refusal_with(&p, UnitKind::DrivenManipulator, "kp[1]", Start::Real(1.0));
    assert!(
        e.starts_with("DrivenManipulator.kp[1] = Real(1.0) differs from Real(500.0)"),
        "{e}"
    );

    let e = refusal_with(&p, UnitKind::Trajectory, "shape", Start::Integer(7));
    assert!(
        e.contains("Trajectory.shape = 7 is not 0 (constant), 1 (circle), 2 (quintic) or 3 (table)"),
        "{e}"
    );
}

#[test]
fn a_design_file_reads_back_and_names_what_is_wrong() {
    let design = DesignFile {
        target: target(),
        parameters: parameters(),
        guarantee: Some(Guarantee {
            sigma: 0.05,
            c: 1e-3,
            settling_time: 0.0,
            settling_time_sublevel: 0.0,
            z0: 5e-3,
        }),
    };
    let text = serde_json::to_string_pretty(&design.to_json()).unwrap();
    assert_eq!(DesignFile::from_json(&text, 2, 2).unwrap(), design);

    let mut value = design.to_json();
    value["Nonsense"] = serde_json::json!({});
    let e = DesignFile::from_json(&value.to_string(), 2, 2).unwrap_err();
    assert!(e.starts_with("unknown key \"Nonsense\""), "{e}");
    let mut value = design.to_json();
    value.as_object_mut().unwrap().remove("tip");
    let e = DesignFile::from_json(&value.to_string(), 2, 2).unwrap_err();
    assert!(e.starts_with("the design has no \"tip\""), "{e}");

    let other = DesignTarget {
        tip: "flange".into(),
        ..target()
    };
    assert_eq!(
        design.target.check_matches(&other, "this export").unwrap_err(),
        "the design was made for tip 'tool0', but this export has tip 'flange'"
    );
}
