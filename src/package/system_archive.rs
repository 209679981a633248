//! robofmu's closed loops as SSP 1.0 systems: `<name>_System.ssp` (Trajectory, Rmrc,
//! PiDrive, Manipulator) and `<name>_DrivenSystem.ssp` (Trajectory, Rmrc,
//! DrivenManipulator), and `<name>_System_fmi3.ssp`, `<name>_DrivenSystem_fmi3.ssp` of
//! the FMI 3.0 units. Each archive holds SystemStructure.ssd, its FMUs under
//! resources/ and one .ssv parameter file per component.
//!
//! SSP 1.0 connects scalars, so a vector is connected element by element in either
//! version, its connectors and parameters named `q[1]`, `q[2]`, ...: FMI 2.0's variable
//! names, and for an FMI 3.0 array `q` its elements from 1 (as FMI 3.0 writes them).

use super::archive::write_zip;
use super::fmi_version::FmiVersion;
use crate::contract::signals::{MEASURED_QD, Q, QD, TAU, V_ERR, VD, X, X_ERR, XD, XD_DOT, XI};
use crate::contract::{Causality, DesignTarget, Guarantee, UnitKind, VariableTable};
use crate::ssp::{
    ClosedLoop, Component, Connection, Connector, ConnectorKind, Experiment, Parameter, ParameterBinding,
    ParameterSet, Role, SSD_FILE, Signal, SystemDescription, write_parameter_set, write_system,
};
use std::path::{Path, PathBuf};

/// Which plant a system closes the loop with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Plant {
    /// PiDrive + Manipulator, exchanging the torque every step.
    Separate,
    /// The DrivenManipulator, the drive integrated inside the plant.
    Driven,
}

impl Plant {
    pub const ALL: [Plant; 2] = [Plant::Separate, Plant::Driven];

    /// The system's name suffix: `<name>_System`, `<name>_DrivenSystem`.
    pub fn system_suffix(self) -> &'static str {
        match self {
            Plant::Separate => "System",
            Plant::Driven => "DrivenSystem",
        }
    }

    /// The units of the system, in the order a Gauss-Seidel sweep visits them.
    pub fn units(self) -> &'static [UnitKind] {
        match self {
            Plant::Separate => &[
                UnitKind::Trajectory,
                UnitKind::Rmrc,
                UnitKind::PiDrive,
                UnitKind::Manipulator,
            ],
            Plant::Driven => &[UnitKind::Trajectory, UnitKind::Rmrc, UnitKind::DrivenManipulator],
        }
    }
}

/// One FMU of the export, to be copied into the systems that use it.
pub struct PackagedUnit {
    pub unit: UnitKind,
    pub path: PathBuf,
    pub table: VariableTable,
}

/// What the systems are made of: the export's FMUs and what they are for.
pub struct SystemSource<'a> {
    /// The export's name (the systems are `<name>_System.ssp`, ...).
    pub name: &'a str,
    /// The FMI version of the units (FMI 3.0's systems are `<name>_System_fmi3.ssp`, ...).
    pub version: FmiVersion,
    pub target: DesignTarget,
    pub guarantee: Option<Guarantee>,
    pub units: &'a [PackagedUnit],
    pub step_size: f64,
    pub stop_time: f64,
}

/// (output unit, output, input unit, input): the loop's signal flow.
fn wiring(plant: Plant) -> Vec<(UnitKind, &'static str, UnitKind, &'static str)> {
    use UnitKind::*;
    let mut wires = vec![
        (Trajectory, XD.name, Rmrc, XD.name),
        (Trajectory, XD_DOT.name, Rmrc, XD_DOT.name),
    ];
    match plant {
        Plant::Separate => wires.extend([
            (Manipulator, Q.name, Rmrc, Q.name),
            (Rmrc, VD.name, PiDrive, VD.name),
            (Manipulator, QD.name, PiDrive, MEASURED_QD.name),
            (PiDrive, TAU.name, Manipulator, TAU.name),
        ]),
        Plant::Driven => wires.extend([
            (DrivenManipulator, Q.name, Rmrc, Q.name),
            (Rmrc, VD.name, DrivenManipulator, VD.name),
        ]),
    }
    wires
}

/// The elements `base[1], base[2], ...` of an array variable of a table.
fn elements(table: &VariableTable, base: &str) -> Vec<String> {
    let prefix = format!("{base}[");
    table
        .variables
        .iter()
        .filter(|v| v.name.starts_with(&prefix))
        .map(|v| v.name.clone())
        .collect()
}

/// The system description of one plant variant.
pub fn closed_loop_system(source: &SystemSource, plant: Plant) -> SystemDescription {
    let unit_of = |kind: UnitKind| {
        source
            .units
            .iter()
            .find(|u| u.unit == kind)
            .expect("the export packages every unit")
    };
    let wires = wiring(plant);
    let (drive, plant_unit) = match plant {
        Plant::Separate => (UnitKind::PiDrive, UnitKind::Manipulator),
        Plant::Driven => (UnitKind::DrivenManipulator, UnitKind::DrivenManipulator),
    };
    // Connected variables, and the task outputs a master records.
    let mut exposed: Vec<(UnitKind, &str)> = Vec::new();
    for &(from, output, to, input) in &wires {
        exposed.push((from, output));
        exposed.push((to, input));
    }
    exposed.extend([(UnitKind::Rmrc, X.name), (UnitKind::Rmrc, X_ERR.name)]);
    let components = plant
        .units()
        .iter()
        .map(|&kind| {
            let packaged = unit_of(kind);
            let connectors = packaged
                .table
                .variables
                .iter()
                .filter(|v| {
                    let base = v.name.split('[').next().unwrap_or_default();
                    exposed.contains(&(kind, base))
                })
                .map(|v| Connector {
                    name: v.name.clone(),
                    kind: match v.causality {
                        Causality::Input => ConnectorKind::Input,
                        _ => ConnectorKind::Output,
                    },
                    unit: v.unit.map(str::to_owned),
                })
                .collect();
            Component {
                name: kind.to_string(),
                source: format!("resources/{}", file_name(&packaged.path)),
                connectors,
                parameter_bindings: vec![ParameterBinding::file(format!("resources/{kind}.ssv"))],
            }
        })
        .collect();
    let mut connections = Vec::new();
    for (from, output, to, input) in wires {
        let outputs = elements(&unit_of(from).table, output);
        let inputs = elements(&unit_of(to).table, input);
        debug_assert_eq!(outputs.len(), inputs.len());
        for (start, end) in outputs.into_iter().zip(inputs) {
            connections.push(Connection {
                start_element: from.to_string(),
                start_connector: start,
                end_element: to.to_string(),
                end_connector: end,
                transformation: None,
                suppress_unit_conversion: false,
            });
        }
    }
    let signal = |role, kind: UnitKind, base: &str| Signal {
        role,
        component: kind.to_string(),
        variables: elements(&unit_of(kind).table, base),
    };
    let signals = vec![
        signal(Role::TaskError, UnitKind::Rmrc, X_ERR.name),
        signal(Role::TaskPosition, UnitKind::Rmrc, X.name),
        signal(Role::DesiredTaskPosition, UnitKind::Trajectory, XD.name),
        signal(Role::JointPosition, plant_unit, Q.name),
        signal(Role::JointTorque, drive, TAU.name),
        signal(Role::VelocityError, drive, V_ERR.name),
        signal(Role::DriveIntegral, drive, XI.name),
    ];
    SystemDescription {
        name: format!(
            "{}_{}{}",
            source.name,
            plant.system_suffix(),
            source.version.file_suffix()
        ),
        components,
        connections,
        experiment: Experiment {
            start_time: 0.0,
            stop_time: Some(source.stop_time),
            step_size: Some(source.step_size),
        },
        closed_loop: Some(ClosedLoop {
            target: source.target.clone(),
            signals,
            guarantee: source.guarantee.clone(),
        }),
        parameter_bindings: Vec::new(),
        units: Vec::new(),
    }
}

fn file_name(path: &Path) -> String {
    path.file_name()
        .expect("an FMU file")
        .to_string_lossy()
        .into_owned()
}

/// Every parameter of a unit with its start value: the component's .ssv.
fn parameter_set(kind: UnitKind, table: &VariableTable) -> ParameterSet {
    ParameterSet {
        name: kind.to_string(),
        parameters: table
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Parameter)
            .map(|v| Parameter {
                name: v.name.clone(),
                value: v.start,
                unit: v.unit.map(str::to_owned),
            })
            .collect(),
        units: Vec::new(),
    }
}

/// Writes `<out_dir>/<name>_<System|DrivenSystem>[_fmi3].ssp` and returns its path.
pub fn export_system(source: &SystemSource, plant: Plant, out_dir: &Path) -> Result<PathBuf, String> {
    let system = closed_loop_system(source, plant);
    let ssd = write_system(&system)?;
    let mut files: Vec<(String, Vec<u8>)> = vec![(SSD_FILE.to_owned(), ssd.into_bytes())];
    for &kind in plant.units() {
        let packaged = source
            .units
            .iter()
            .find(|u| u.unit == kind)
            .expect("the export packages every unit");
        let fmu = std::fs::read(&packaged.path)
            .map_err(|e| format!("cannot read {}: {e}", packaged.path.display()))?;
        files.push((format!("resources/{}", file_name(&packaged.path)), fmu));
        let ssv = write_parameter_set(&parameter_set(kind, &packaged.table))?;
        files.push((format!("resources/{kind}.ssv"), ssv.into_bytes()));
    }
    let path = out_dir.join(format!("{}.ssp", system.name));
    let entries: Vec<(String, &[u8])> = files
        .iter()
        .map(|(name, bytes)| (name.clone(), bytes.as_slice()))
        .collect();
    write_zip(&path, &entries)?;
    Ok(path)
}
