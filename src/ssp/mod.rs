//! SSP 1.0 system descriptions: the model of a `SystemStructure.ssd` (components,
//! their connectors, connections with optional linear transformations, parameter
//! files, the default experiment) and of `.ssv` parameter sets, with their XML writer
//! and reader. robofmu's own systems add one annotation, [`ClosedLoop`], that names
//! the signals of the control loop and the guarantee it was designed with.

mod reader;
mod writer;

pub use reader::{read_parameter_set, read_system};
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
}

#[derive(Clone, Debug, PartialEq)]
pub struct Component {
    pub name: String,
    /// The FMU, relative to the .ssd (`resources/<name>.fmu`).
    pub source: String,
    pub connectors: Vec<Connector>,
    /// Parameter files (.ssv) relative to the .ssd, applied in order.
    pub parameter_sets: Vec<String>,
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

#[derive(Clone, Debug, PartialEq)]
pub struct Connection {
    pub start_element: String,
    pub start_connector: String,
    pub end_element: String,
    pub end_connector: String,
    pub transformation: Option<LinearTransformation>,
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
}

#[derive(Clone, Debug, PartialEq)]
pub struct Parameter {
    pub name: String,
    pub value: Start,
    pub unit: Option<String>,
}
