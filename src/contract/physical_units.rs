//! The SI units the variables use, with their base-unit exponents for
//! `<UnitDefinitions>` in modelDescription.xml and `<ssd:Units>` in SSP files
//! (kg, m, s, rad), and the unit of each joint's and task coordinate's quantities.

use crate::kinematics::TaskSpace;
use crate::model::Robot;
use serde::Serialize;

/// (name, [kg, m, s, rad])
pub const UNITS: [(&str, [i32; 4]); 16] = [
    ("rad", [0, 0, 0, 1]),
    ("m", [0, 1, 0, 0]),
    ("s", [0, 0, 1, 0]),
    ("rad/s", [0, 0, -1, 1]),
    ("m/s", [0, 1, -1, 0]),
    ("rad/s2", [0, 0, -2, 1]),
    ("m/s2", [0, 1, -2, 0]),
    ("N.m", [1, 2, -2, 0]),
    ("N", [1, 1, -2, 0]),
    ("1/s", [0, 0, -1, 0]),
    ("N.m.s/rad", [1, 2, -1, -1]),
    ("N.s/m", [1, 0, -1, 0]),
    ("N.m/rad", [1, 2, -2, -1]),
    ("N/m", [1, 0, -2, 0]),
    ("kg.m2", [1, 2, 0, 0]),
    ("kg", [1, 0, 0, 0]),
];

/// A unit's exponents as the `BaseUnit` element of FMI and SSP: zero exponents are left out.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct BaseUnit {
    #[serde(rename = "@kg", skip_serializing_if = "is_zero")]
    kg: i32,
    #[serde(rename = "@m", skip_serializing_if = "is_zero")]
    m: i32,
    #[serde(rename = "@s", skip_serializing_if = "is_zero")]
    s: i32,
    #[serde(rename = "@rad", skip_serializing_if = "is_zero")]
    rad: i32,
}

fn is_zero(v: &i32) -> bool {
    *v == 0
}

/// The base units of `unit`, if it is one of [`UNITS`].
pub fn base_unit(unit: &str) -> Option<BaseUnit> {
    let [kg, m, s, rad] = UNITS.iter().find(|(name, _)| *name == unit)?.1;
    Some(BaseUnit { kg, m, s, rad })
}

/// What a per-joint or per-task-coordinate vector measures; its unit follows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    Position,
    Velocity,
    /// Torque or force for joints, acceleration for task coordinates.
    Effort,
}

/// What a per-joint drive gain relates.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Gain {
    /// Effort per velocity (kp, gamma).
    Proportional,
    /// Effort per position (ki).
    Integral,
}

/// The unit of a drive gain of joint i.
pub fn joint_gain_unit(robot: &Robot, i: usize, gain: Gain) -> &'static str {
    match (gain, robot.joints[i].kind.is_prismatic()) {
        (Gain::Proportional, false) => "N.m.s/rad",
        (Gain::Proportional, true) => "N.s/m",
        (Gain::Integral, false) => "N.m/rad",
        (Gain::Integral, true) => "N/m",
    }
}

/// The unit of a joint's inertia (the armature): kg m^2, kg for prismatic joints.
pub fn joint_inertia_unit(robot: &Robot, i: usize) -> &'static str {
    if robot.joints[i].kind.is_prismatic() {
        "kg"
    } else {
        "kg.m2"
    }
}

/// The unit of `quantity` for joint i (rad-based for revolute, m-based for prismatic).
pub fn joint_unit(robot: &Robot, i: usize, quantity: Quantity) -> &'static str {
    let angle = !robot.joints[i].kind.is_prismatic();
    match quantity {
        Quantity::Effort if angle => "N.m",
        Quantity::Effort => "N",
        motion => motion_unit(motion, angle),
    }
}

/// The unit of `quantity` for task coordinate j (orientation angles of the pose task in rad).
pub fn task_unit(task: TaskSpace, j: usize, quantity: Quantity) -> &'static str {
    motion_unit(quantity, task.is_angle(j))
}

/// The unit of a position, velocity or acceleration (Effort) of an angle or a length.
fn motion_unit(quantity: Quantity, angle: bool) -> &'static str {
    match (quantity, angle) {
        (Quantity::Position, false) => "m",
        (Quantity::Position, true) => "rad",
        (Quantity::Velocity, false) => "m/s",
        (Quantity::Velocity, true) => "rad/s",
        (Quantity::Effort, false) => "m/s2",
        (Quantity::Effort, true) => "rad/s2",
    }
}
