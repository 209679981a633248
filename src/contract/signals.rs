//! Every variable of every unit, declared once, in the order the units declare them.
//! A signal two units exchange (xd, q, vd, tau, ...) is one constant here, declared as
//! its producer has it; the unit that takes it in declares `SIGNAL.input()`. A unit's
//! constructor lists its signals from this table; the modelDescription.xml writer, the
//! SSP wiring and the loop-parameter map read their names and units from the same
//! constants. (Kept one signal a line, out of rustfmt's reach.)

use super::physical_units::Gain::{Integral, Proportional};
use super::physical_units::Quantity::{Effort, Position, Velocity};
use super::signal::Elements::{Components, Joints, Scalar, TaskCoordinates, UnnamedJoints};
use super::signal::Measure::{Joint, JointGain, JointInertia, NoUnit, Si, Task};
use super::signal::{Signal, continuous, fixed, flag, tunable};
use super::variables::Causality::{Input, Local, Output};

const AXES: &[&str] = &["x", "y", "z"];
const INERTIA_ENTRIES: &[&str] = &["ixx", "iyy", "izz", "ixy", "ixz", "iyz"];

// The Trajectory: the desired motion and its parameters.
pub const XD: Signal = continuous("xd", "desired task coordinates", Output, TaskCoordinates, Task(Position));
pub const XD_DOT: Signal = continuous("xd_dot", "desired task velocity", Output, TaskCoordinates, Task(Velocity));
pub const XD_DDOT: Signal = continuous("xd_ddot", "desired task acceleration", Output, TaskCoordinates, Task(Effort));
pub const SHAPE: Signal = fixed("shape", "0 = constant x0, 1 = circle about x0, 2 = quintic move x0 -> x1", Scalar, NoUnit);
/// The values of SHAPE.
pub const CONSTANT: i32 = 0;
pub const CIRCLE: i32 = 1;
pub const QUINTIC: i32 = 2;
pub const X0: Signal = fixed("x0", "constant pose, circle centre, or start of the move", TaskCoordinates, Task(Position));
pub const X1: Signal = fixed("x1", "end of the quintic move", TaskCoordinates, Task(Position));
pub const RADIUS: Signal = fixed("radius", "circle radius", Scalar, Si("m"));
pub const PERIOD: Signal = fixed("period", "circle period (> 0)", Scalar, Si("s"));
pub const RAMP: Signal = fixed("ramp", "time over which the circle's radius grows smoothly from 0 (0 = at once)", Scalar, Si("s"));
pub const CIRCLE_AXIS1: Signal = fixed("circle_axis1", "first task coordinate of the circle plane (1-based)", Scalar, NoUnit);
pub const CIRCLE_AXIS2: Signal = fixed("circle_axis2", "second task coordinate of the circle plane (1-based)", Scalar, NoUnit);
pub const T_START: Signal = fixed("t_start", "time the motion starts", Scalar, Si("s"));
pub const DURATION: Signal = fixed("duration", "duration of the quintic move (> 0)", Scalar, Si("s"));

// The Rmrc: takes Q, XD and XD_DOT in.
pub const VD: Signal = continuous("vd", "desired joint velocity", Output, Joints, Joint(Velocity));
pub const X: Signal = continuous("x", "task coordinates h(q)", Output, TaskCoordinates, Task(Position));
pub const X_ERR: Signal = continuous("x_err", "task error xd - x (angles wrapped to (-pi, pi])", Output, TaskCoordinates, Task(Position));
pub const TASK_GAIN: Signal = tunable("K", "diagonal task gain (> 0)", TaskCoordinates, Si("1/s"));
pub const NULL_SPACE_GAIN: Signal = tunable("k0",
    "null-space gain (>= 0): (I - J^+ J) k0 (q_rest - q) holds a redundant arm near q_rest", Scalar, Si("1/s"));
pub const REST_POSITION: Signal = tunable("q_rest", "joint position the null-space term moves towards", Joints, Joint(Position));
pub const DAMPING: Signal = tunable("damping", "damped least squares factor (0 = exact pseudoinverse)", Scalar, NoUnit);
pub const NEAR_SINGULARITY: Signal = flag("near_singularity", "the last output used a damped inverse", Scalar);

// The joint velocity PI drive, in the PiDrive and inside the DrivenManipulator: takes VD in.
pub const MEASURED_QD: Signal = continuous("qd", "measured joint velocity", Input, Joints, Joint(Velocity));
pub const TAU: Signal = continuous("tau", "joint torque (force)", Output, Joints, Joint(Effort));
pub const DRIVE_TAU: Signal = TAU.described("drive torque (force)");
pub const V_ERR: Signal = continuous("v_err", "velocity error vd - qd", Output, Joints, Joint(Velocity));
pub const XI: Signal = continuous("xi", "integral of the velocity error", Local, Joints, Joint(Position));
pub const KP: Signal = tunable("kp", "proportional velocity gain kp (> 0)", Joints, JointGain(Proportional));
pub const KI: Signal = tunable("ki", "integral velocity gain ki (>= 0); alpha = ki / kp", Joints, JointGain(Integral));
pub const GAMMA: Signal = tunable("gamma", "high-gain part gamma (>= 0), added to kp and alpha kp", Joints, JointGain(Proportional));
pub const XI0: Signal = fixed("xi0", "initial integral state (g(q0) / Ki holds the arm against gravity)", Joints, Joint(Position));

// The drive's torque limit, in every unit that produces or applies a torque.
pub const LIMIT_TORQUE: Signal = tunable("limit_torque", "clip tau to +-tau_max with anti-windup", Scalar, NoUnit);
pub const LIMIT_INPUT_TORQUE: Signal = LIMIT_TORQUE.described("clip the input tau to +-tau_max (the drive's limit)");
pub const LIMIT_DRIVE_TORQUE: Signal = LIMIT_TORQUE.described("clip the drive torque tau to +-tau_max with anti-windup");
pub const TAU_MAX: Signal = tunable("tau_max",
    "drive torque (force) limit, > 0 (from the drive train or the URDF effort; INF: none)", Joints, Joint(Effort));
pub const OVER_TAU_MAX: Signal = flag("over_tau_max", "the joint's torque is beyond tau_max", UnnamedJoints);

// The plants, Manipulator and DrivenManipulator: the Manipulator takes TAU in.
pub const Q: Signal = continuous("q", "joint position", Output, Joints, Joint(Position));
pub const QD: Signal = continuous("qd", "joint velocity", Output, Joints, Joint(Velocity));
pub const Q0: Signal = fixed("q0", "initial joint position", Joints, Joint(Position));
pub const QD0: Signal = fixed("qd0", "initial joint velocity", Joints, Joint(Velocity));
pub const GRAVITY: Signal = fixed("gravity", "gravity acceleration in the base frame", Components(AXES), Si("m/s2"));
pub const ARMATURE: Signal = fixed("armature", "reflected rotor inertia G^2 Jm added to M's diagonal (>= 0)", Joints, JointInertia);
pub const VISCOUS: Signal = fixed("viscous", "viscous friction at the joint (>= 0)", Joints, JointGain(Proportional));
pub const COULOMB: Signal = fixed("coulomb",
    "Coulomb friction at the joint, coulomb tanh(qd / coulomb_width) (>= 0)", Joints, Joint(Effort));
pub const COULOMB_WIDTH: Signal = fixed("coulomb_width",
    "joint speed below which Coulomb friction fades out (> 0)", Joints, Joint(Velocity));
pub const PAYLOAD_MASS: Signal = fixed("payload_mass", "mass of a payload fixed to the tip link (>= 0)", Scalar, Si("kg"));
pub const PAYLOAD_COM: Signal = fixed("payload_com",
    "the payload's centre of mass in the tip link frame", Components(AXES), Si("m"));
pub const PAYLOAD_INERTIA: Signal = fixed("payload_inertia",
    "the payload's inertia about its centre of mass, tip frame axes", Components(INERTIA_ENTRIES), Si("kg.m2"));
pub const MAX_RK4_STEP: Signal = fixed("max_step", "largest internal RK4 step (> 0)", Scalar, Si("s"));
pub const MAX_ROS2_STEP: Signal = MAX_RK4_STEP.described("largest internal ROS2 step (> 0)");
pub const OUTSIDE_LIMITS: Signal = flag("outside_limits", "joint is beyond its URDF position limits", UnnamedJoints);
pub const TOLERANCE: Signal = fixed("tolerance",
    "local error tolerance of an internal ROS2 step, relative to 1 + |y| (0: fixed steps of max_step)", Scalar, NoUnit);
pub const NEXT_SUBSTEP: Signal = continuous("next_substep",
    "the internal step the next communication step starts with", Local, Scalar, Si("s"));
