//! Which unit an FMU is: the name its files, systems and designs know it by.

use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// Which unit an FMU is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub enum UnitKind {
    Rmrc,
    PiDrive,
    Manipulator,
    DrivenManipulator,
    Trajectory,
}

impl UnitKind {
    pub const ALL: [UnitKind; 5] = [
        UnitKind::Rmrc,
        UnitKind::PiDrive,
        UnitKind::Manipulator,
        UnitKind::DrivenManipulator,
        UnitKind::Trajectory,
    ];

    pub fn description(self) -> &'static str {
        match self {
            UnitKind::Rmrc => {
                "Resolved motion rate controller: vd = J(q)^+ (xd_dot + K (xd - x)) + (I - J^+ J) k0 (q_rest - q)"
            }
            UnitKind::PiDrive => {
                "Joint velocity PI drive: tau = (kp + gamma) v~ + (ki + alpha gamma) xi, alpha = ki/kp"
            }
            UnitKind::Manipulator => {
                "Manipulator with drive trains (M(q) + diag(armature)) qdd + C(q, qd) qd + g(q) + tau_f(qd) = tau"
            }
            UnitKind::DrivenManipulator => {
                "Manipulator with its joint velocity PI drive inside, integrated with the L-stable ROS2 method"
            }
            UnitKind::Trajectory => "Task-space trajectory source (xd, xd_dot, xd_ddot)",
        }
    }
}

impl fmt::Display for UnitKind {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        fmt::Debug::fmt(self, f)
    }
}

impl FromStr for UnitKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        UnitKind::ALL
            .into_iter()
            .find(|k| k.to_string() == s)
            .ok_or_else(|| {
                format!(
                    "unknown unit '{s}'; expected Rmrc, PiDrive, Manipulator, DrivenManipulator or Trajectory"
                )
            })
    }
}
