//! A joint's drive train referred to the link side: the motor's rotor seen through
//! the gear (the armature G^2 Jm, Pinocchio's `model.armature`), viscous and Coulomb
//! friction, and the torque limit. The plant becomes
//!   (M(q) + diag(armature)) qdd + C(q, qd) qd + g(q) + tau_f(qd) = tau,
//!   tau_f,i = viscous_i qd_i + coulomb_i tanh(qd_i / coulomb_width_i),
//! where tanh replaces sign(qd) so that the integrators see a smooth right-hand side;
//! below |qd| = coulomb_width the Coulomb force fades out linearly.

use serde::{Deserialize, Serialize};

/// The Coulomb smoothing width when neither the URDF nor a drive file gives one:
/// 0.01 rad/s (m/s), well below any commanded joint speed and wide enough that RK4
/// stays stable at 1 ms on the shipped robots.
pub const DEFAULT_COULOMB_WIDTH: f64 = 0.01;

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DriveTrain {
    /// Motor turns per joint turn (negative when the motor turns the other way);
    /// 1 for a direct drive.
    pub gear_ratio: f64,
    /// Reflected rotor inertia G^2 Jm added to M's diagonal (kg m^2, kg for prismatic).
    pub armature: f64,
    /// Viscous friction at the joint (N m s/rad, N s/m).
    pub viscous: f64,
    /// Coulomb friction at the joint (N m, N).
    pub coulomb: f64,
    /// The joint speed below which Coulomb friction fades out (rad/s, m/s).
    pub coulomb_width: f64,
    /// Peak torque (force) the drive can give; infinite when none is known.
    #[serde(with = "crate::serde_float")]
    pub torque_limit: f64,
}

impl DriveTrain {
    /// No motor: the bare rigid joint of the URDF.
    pub const RIGID: DriveTrain = DriveTrain {
        gear_ratio: 1.0,
        armature: 0.0,
        viscous: 0.0,
        coulomb: 0.0,
        coulomb_width: DEFAULT_COULOMB_WIDTH,
        torque_limit: f64::INFINITY,
    };

    /// The friction torque tau_f(qd) the joint loses at speed `qd`.
    #[inline]
    pub fn friction(&self, qd: f64) -> f64 {
        // Most joints of most robots have no Coulomb friction: no tanh for them (a tenth of
        // a 2-joint arm's step).
        if self.coulomb == 0.0 {
            return self.viscous * qd;
        }
        // libm's tanh, not the host's: the same bits from the Linux, Windows and macOS builds.
        self.viscous * qd + self.coulomb * libm::tanh(qd / self.coulomb_width)
    }

    /// d tau_f / d qd: the friction's damping at speed `qd`.
    #[inline]
    pub fn friction_slope(&self, qd: f64) -> f64 {
        if self.coulomb == 0.0 {
            return self.viscous;
        }
        let t = libm::tanh(qd / self.coulomb_width);
        self.viscous + self.coulomb / self.coulomb_width * (1.0 - t * t)
    }

    /// The largest damping the friction can add, at qd = 0.
    pub fn peak_friction_slope(&self) -> f64 {
        self.viscous + self.coulomb / self.coulomb_width
    }
}

/// What a URDF says about a joint's drive; None where it says nothing.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct UrdfDrive {
    /// `<dynamics damping>`.
    pub damping: Option<f64>,
    /// `<dynamics friction>`.
    pub friction: Option<f64>,
    /// `<transmission>` `mechanicalReduction`.
    pub reduction: Option<f64>,
    /// `<limit effort>` when finite and > 0.
    pub effort: Option<f64>,
}

impl DriveTrain {
    /// The drive train as far as the URDF describes it: no rotor inertia.
    pub fn from_urdf(urdf: &UrdfDrive) -> DriveTrain {
        DriveTrain {
            gear_ratio: urdf.reduction.unwrap_or(1.0),
            viscous: urdf.damping.unwrap_or(0.0),
            coulomb: urdf.friction.unwrap_or(0.0),
            torque_limit: urdf.effort.unwrap_or(f64::INFINITY),
            ..DriveTrain::RIGID
        }
    }
}
