//! Every variable of every unit, declared once, in the order the units declare them.
//! A signal two units exchange (xd, q, vd, tau, ...) is one constant here, declared as
//! its producer has it; the unit that takes it in declares `SIGNAL.input()`. A unit's
//! constructor lists its signals from this table; the modelDescription.xml writer, the
//! SSP wiring and the loop-parameter map read their names and units from the same
//! constants. (A table kept out of rustfmt's reach: a signal a line, its description on
//! the next where the line would be long.)

use super::physical_units::Gain::{Integral, Proportional};
use super::physical_units::Quantity::{Effort, Position, Velocity};
use super::signal::Elements::{Components, Joints, Scalar, TaskCoordinates, UnnamedJoints};
use super::signal::Measure::{Joint, JointGain, JointInertia, NoUnit, Si, Task};
use super::signal::{Signal, signal};
use super::variables::Causality::{Input, Local, Output, Parameter};
use super::variables::Variability::{Continuous, Discrete, Fixed, Tunable};

const AXES: &[&str] = &["x", "y", "z"];
const INERTIA: &[&str] = &["ixx", "iyy", "izz", "ixy", "ixz", "iyz"];

// The Trajectory: the desired motion and its parameters.
pub const XD: Signal = signal("xd", Output, Continuous, TaskCoordinates, Task(Position), "desired task coordinates");
pub const XD_DOT: Signal = signal("xd_dot", Output, Continuous, TaskCoordinates, Task(Velocity), "desired task velocity");
pub const XD_DDOT: Signal = signal("xd_ddot", Output, Continuous, TaskCoordinates, Task(Effort), "desired task acceleration");
pub const SHAPE: Signal = signal("shape", Parameter, Fixed, Scalar, NoUnit,
    "0 = constant x0, 1 = circle about x0, 2 = quintic move x0 -> x1, 3 = the table exported with the FMU");
/// SHAPE: x0, held.
pub const CONSTANT: i32 = 0;
/// SHAPE: a circle about x0.
pub const CIRCLE: i32 = 1;
/// SHAPE: a quintic move from x0 to x1.
pub const QUINTIC: i32 = 2;
/// SHAPE: the spline through the table in the FMU's resources/export.json.
pub const TABLE: i32 = 3;
pub const X0: Signal = signal("x0", Parameter, Fixed, TaskCoordinates, Task(Position),
    "constant pose, circle centre, or start of the move");
pub const X1: Signal = signal("x1", Parameter, Fixed, TaskCoordinates, Task(Position), "end of the quintic move");
pub const RADIUS: Signal = signal("radius", Parameter, Fixed, Scalar, Si("m"), "circle radius");
pub const PERIOD: Signal = signal("period", Parameter, Fixed, Scalar, Si("s"), "circle period (> 0)");
pub const RAMP: Signal = signal("ramp", Parameter, Fixed, Scalar, Si("s"),
    "time over which the circle's radius grows smoothly from 0 (0 = at once)");
pub const CIRCLE_AXIS1: Signal = signal("circle_axis1", Parameter, Fixed, Scalar, NoUnit,
    "first task coordinate of the circle plane (1-based)");
pub const CIRCLE_AXIS2: Signal = signal("circle_axis2", Parameter, Fixed, Scalar, NoUnit,
    "second task coordinate of the circle plane (1-based)");
pub const T_START: Signal = signal("t_start", Parameter, Fixed, Scalar, Si("s"), "time the motion starts");
pub const DURATION: Signal = signal("duration", Parameter, Fixed, Scalar, Si("s"), "duration of the quintic move (> 0)");

// The Rmrc: takes Q, XD and XD_DOT in.
pub const VD: Signal = signal("vd", Output, Continuous, Joints, Joint(Velocity), "desired joint velocity");
pub const X: Signal = signal("x", Output, Continuous, TaskCoordinates, Task(Position), "task coordinates h(q)");
pub const X_ERR: Signal = signal("x_err", Output, Continuous, TaskCoordinates, Task(Position),
    "task error xd - x (angles wrapped to (-pi, pi])");
pub const TASK_GAIN: Signal = signal("K", Parameter, Tunable, TaskCoordinates, Si("1/s"), "diagonal task gain (> 0)");
pub const NULL_SPACE_GAIN: Signal = signal("k0", Parameter, Tunable, Scalar, Si("1/s"),
    "null-space gain (>= 0): (I - J^+ J) k0 (q_rest - q) holds a redundant arm near q_rest");
pub const REST_POSITION: Signal = signal("q_rest", Parameter, Tunable, Joints, Joint(Position),
    "joint position the null-space term moves towards");
pub const DAMPING: Signal = signal("damping", Parameter, Tunable, Scalar, NoUnit, "damped least squares factor (0 = exact pseudoinverse)");
pub const NEAR_SINGULARITY: Signal = signal("near_singularity", Local, Discrete, Scalar, NoUnit, "the last output used a damped inverse");

// The joint velocity PI drive, in the PiDrive and inside the DrivenManipulator: takes VD in.
pub const MEASURED_QD: Signal = signal("qd", Input, Continuous, Joints, Joint(Velocity), "measured joint velocity");
pub const TAU: Signal = signal("tau", Output, Continuous, Joints, Joint(Effort), "joint torque (force)");
pub const DRIVE_TAU: Signal = TAU.described("drive torque (force)");
pub const V_ERR: Signal = signal("v_err", Output, Continuous, Joints, Joint(Velocity), "velocity error vd - qd");
pub const XI: Signal = signal("xi", Local, Continuous, Joints, Joint(Position), "integral of the velocity error");
pub const KP: Signal = signal("kp", Parameter, Tunable, Joints, JointGain(Proportional), "proportional velocity gain kp (> 0)");
pub const KI: Signal = signal("ki", Parameter, Tunable, Joints, JointGain(Integral), "integral velocity gain ki (>= 0); alpha = ki / kp");
pub const GAMMA: Signal = signal("gamma", Parameter, Tunable, Joints, JointGain(Proportional),
    "high-gain part gamma (>= 0), added to kp and alpha kp");
pub const XI0: Signal = signal("xi0", Parameter, Fixed, Joints, Joint(Position),
    "initial integral state (g(q0) / Ki holds the arm against gravity)");

// The drive's torque limit, in every unit that produces or applies a torque.
pub const LIMIT_TORQUE: Signal = signal("limit_torque", Parameter, Tunable, Scalar, NoUnit, "clip tau to +-tau_max with anti-windup");
pub const LIMIT_INPUT_TORQUE: Signal = LIMIT_TORQUE.described("clip the input tau to +-tau_max (the drive's limit)");
pub const LIMIT_DRIVE_TORQUE: Signal = LIMIT_TORQUE.described("clip the drive torque tau to +-tau_max with anti-windup");
pub const TAU_MAX: Signal = signal("tau_max", Parameter, Tunable, Joints, Joint(Effort),
    "drive torque (force) limit, > 0 (from the drive train or the URDF effort; INF: none)");
pub const OVER_TAU_MAX: Signal = signal("over_tau_max", Local, Discrete, UnnamedJoints, NoUnit, "the joint's torque is beyond tau_max");

// The plants, Manipulator and DrivenManipulator: the Manipulator takes TAU in.
pub const Q: Signal = signal("q", Output, Continuous, Joints, Joint(Position), "joint position");
pub const QD: Signal = signal("qd", Output, Continuous, Joints, Joint(Velocity), "joint velocity");
pub const Q0: Signal = signal("q0", Parameter, Fixed, Joints, Joint(Position), "initial joint position");
pub const QD0: Signal = signal("qd0", Parameter, Fixed, Joints, Joint(Velocity), "initial joint velocity");
pub const GRAVITY: Signal = signal("gravity", Parameter, Fixed, Components(AXES), Si("m/s2"), "gravity acceleration in the base frame");
pub const ARMATURE: Signal = signal("armature", Parameter, Fixed, Joints, JointInertia,
    "reflected rotor inertia G^2 Jm added to M's diagonal (>= 0)");
pub const VISCOUS: Signal = signal("viscous", Parameter, Fixed, Joints, JointGain(Proportional), "viscous friction at the joint (>= 0)");
pub const COULOMB: Signal = signal("coulomb", Parameter, Fixed, Joints, Joint(Effort),
    "Coulomb friction at the joint, coulomb tanh(qd / coulomb_width) (>= 0)");
pub const COULOMB_WIDTH: Signal = signal("coulomb_width", Parameter, Fixed, Joints, Joint(Velocity),
    "joint speed below which Coulomb friction fades out (> 0)");
pub const PAYLOAD_MASS: Signal = signal("payload_mass", Parameter, Fixed, Scalar, Si("kg"),
    "mass of a payload fixed to the tip link (>= 0)");
pub const PAYLOAD_COM: Signal = signal("payload_com", Parameter, Fixed, Components(AXES), Si("m"),
    "the payload's centre of mass in the tip link frame");
pub const PAYLOAD_INERTIA: Signal = signal("payload_inertia", Parameter, Fixed, Components(INERTIA), Si("kg.m2"),
    "the payload's inertia about its centre of mass, tip frame axes");
pub const MAX_RK4_STEP: Signal = signal("max_step", Parameter, Fixed, Scalar, Si("s"), "largest internal RK4 step (> 0)");
pub const MAX_ROS2_STEP: Signal = MAX_RK4_STEP.described("largest internal ROS2 step (> 0)");
pub const OUTSIDE_LIMITS: Signal = signal("outside_limits", Local, Discrete, UnnamedJoints, NoUnit,
    "joint is beyond its URDF position limits");
pub const TOLERANCE: Signal = signal("tolerance", Parameter, Fixed, Scalar, NoUnit,
    "local error tolerance of an internal ROS2 step, relative to 1 + |y| (0: fixed steps of max_step)");
pub const NEXT_SUBSTEP: Signal = signal("next_substep", Local, Continuous, Scalar, Si("s"),
    "the internal step the next communication step starts with");
pub const FRICTION_SUBSTEP: Signal = signal("friction_substep", Local, Discrete, Scalar, Si("s"),
    "the largest RK4 step that damps the friction, from M(q) at initialization (inf: no friction)");
