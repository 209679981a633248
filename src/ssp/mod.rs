//! SSP 1.0 system descriptions: the model of a `SystemStructure.ssd` (components,
//! their connectors, connections with optional linear transformations, parameter
//! bindings, unit definitions, the default experiment), of `.ssv` parameter sets and
//! `.ssm` parameter mappings, with their XML writer and reader. robofmu's own systems
//! add one annotation, [`ClosedLoop`], that names the signals of the control loop and
//! the guarantee it was designed with.

mod parameter_mapping;
mod reader;
mod unit_conversion;
mod writer;

pub use parameter_mapping::{MappedParameter, map_parameters};
pub use reader::{read_parameter_mapping, read_parameter_set, read_system, read_unit_definitions};
pub use unit_conversion::{UnitDefinition, find_unit, unit_conversion};
pub use writer::{write_parameter_set, write_system};

use crate::contract::{DesignTarget, Guarantee, Start};

/// The file every .ssp holds at its root.
pub const SSD_FILE: &str = "SystemStructure.ssd";
/// The annotation type robofmu's closed-loop description is stored under.
pub const CLOSED_LOOP_ANNOTATION: &str = "org.robofmu.closed-loop";
/// The OSP annotation that carries the step size libcosim needs.
pub const OSP_ANNOTATION: &str = "com.opensimulationplatform";

#[derive(Clone, Debug, PartialEq)]
pub struct SystemDescription {
    pub name: String,
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    pub experiment: Experiment,
    pub closed_loop: Option<ClosedLoop>,
    /// The bindings of the system itself: their names are `component.variable`.
    pub parameter_bindings: Vec<ParameterBinding>,
    /// The `<ssd:Units>` definitions read (the writer writes the SI definitions of the
    /// units its connectors use, from [`crate::contract::UNITS`]).
    pub units: Vec<UnitDefinition>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Component {
    pub name: String,
    /// The FMU, relative to the .ssd (`resources/<name>.fmu`).
    pub source: String,
    pub connectors: Vec<Connector>,
    /// Applied in order.
    pub parameter_bindings: Vec<ParameterBinding>,
}

/// `<ssd:ParameterBinding>`: values, the prefix their names get, and a mapping from
/// those names to the component's variables.
#[derive(Clone, Debug, PartialEq)]
pub struct ParameterBinding {
    pub values: ParameterValues,
    /// Prepended to every name of the values before the mapping (SSP's `prefix`).
    pub prefix: String,
    pub mapping: Option<MappingSource>,
}

impl ParameterBinding {
    /// The binding of a parameter file, without prefix or mapping.
    pub fn file(source: impl Into<String>) -> ParameterBinding {
        ParameterBinding {
            values: ParameterValues::File(source.into()),
            prefix: String::new(),
            mapping: None,
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub enum ParameterValues {
    /// An .ssv relative to the .ssd (`source`).
    File(String),
    /// `<ssd:ParameterValues>` holding an `<ssv:ParameterSet>`.
    Inline(ParameterSet),
}

#[derive(Clone, Debug, PartialEq)]
pub enum MappingSource {
    /// An .ssm relative to the .ssd (`source`).
    File(String),
    /// `<ssd:ParameterMapping>` holding an `<ssm:ParameterMapping>`.
    Inline(ParameterMapping),
}

/// A parameter mapping (.ssm): names in the values -> names in the component; a name
/// without an entry is used as it is.
#[derive(Clone, Debug, PartialEq)]
pub struct ParameterMapping {
    pub entries: Vec<MappingEntry>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct MappingEntry {
    pub source: String,
    pub target: String,
    pub transformation: Option<LinearTransformation>,
    pub suppress_unit_conversion: bool,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConnectorKind {
    Input,
    Output,
    Parameter,
}

impl ConnectorKind {
    pub fn name(self) -> &'static str {
        match self {
            ConnectorKind::Input => "input",
            ConnectorKind::Output => "output",
            ConnectorKind::Parameter => "parameter",
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Connector {
    pub name: String,
    pub kind: ConnectorKind,
    /// The unit of a Real connector (None: no unit or not Real).
    pub unit: Option<String>,
}

/// `end = factor * start + offset` (ssc:LinearTransformation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearTransformation {
    pub factor: f64,
    pub offset: f64,
}

impl LinearTransformation {
    pub const IDENTITY: LinearTransformation = LinearTransformation {
        factor: 1.0,
        offset: 0.0,
    };

    pub fn apply(self, x: f64) -> f64 {
        self.factor * x + self.offset
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Connection {
    pub start_element: String,
    pub start_connector: String,
    pub end_element: String,
    pub end_connector: String,
    pub transformation: Option<LinearTransformation>,
    /// No conversion between the ends' units: the transformation alone applies.
    pub suppress_unit_conversion: bool,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Experiment {
    pub start_time: f64,
    pub stop_time: Option<f64>,
    /// The communication step (from the OSP annotation).
    pub step_size: Option<f64>,
}

/// What the signals of a closed loop are, so that a master can report the tracking
/// result without knowing the units' variable names.
#[derive(Clone, Debug, PartialEq)]
pub struct ClosedLoop {
    pub target: DesignTarget,
    pub signals: Vec<Signal>,
    pub guarantee: Option<Guarantee>,
}

/// A role in the loop and the variables of one component that carry it, in order
/// (joint or task coordinate 1, 2, ...).
#[derive(Clone, Debug, PartialEq)]
pub struct Signal {
    pub role: Role,
    pub component: String,
    pub variables: Vec<String>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// x~ = xd - x.
    TaskError,
    /// x.
    TaskPosition,
    /// xd.
    DesiredTaskPosition,
    /// q.
    JointPosition,
    /// The drive's torque.
    JointTorque,
    /// v~ = vd - qd.
    VelocityError,
    /// xi, the integral of v~.
    DriveIntegral,
}

impl Role {
    pub const ALL: [Role; 7] = [
        Role::TaskError,
        Role::TaskPosition,
        Role::DesiredTaskPosition,
        Role::JointPosition,
        Role::JointTorque,
        Role::VelocityError,
        Role::DriveIntegral,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Role::TaskError => "task_error",
            Role::TaskPosition => "task_position",
            Role::DesiredTaskPosition => "desired_task_position",
            Role::JointPosition => "joint_position",
            Role::JointTorque => "joint_torque",
            Role::VelocityError => "velocity_error",
            Role::DriveIntegral => "drive_integral",
        }
    }
}

impl ClosedLoop {
    pub fn signal(&self, role: Role) -> Option<&Signal> {
        self.signals.iter().find(|s| s.role == role)
    }
}

/// A parameter set (.ssv): values by variable name.
#[derive(Clone, Debug, PartialEq)]
pub struct ParameterSet {
    pub name: String,
    pub parameters: Vec<Parameter>,
    /// The `<ssv:Units>` definitions read (the writer writes the SI definitions of the
    /// units its parameters use).
    pub units: Vec<UnitDefinition>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Parameter {
    pub name: String,
    pub value: Start,
    pub unit: Option<String>,
}
