//! Drive files: the drive train of every chain joint, in TOML, one table per joint
//! name. A URDF has no rotor inertia, so a drive file gives what it lacks:
//!
//! ```toml
//! [joint1]
//! gear_ratio = -62.6111       # motor turns per joint turn (or the URDF <transmission>)
//! rotor_inertia = 200e-6      # kg m^2 at the motor; or armature = G^2 Jm at the joint
//! motor_viscous = 1.48e-3     # N m s/rad at the motor; or viscous at the joint
//! motor_coulomb = 0.415       # N m at the motor; or coulomb at the joint
//! coulomb_width = 0.01        # rad/s, optional
//! torque_limit = 100          # N m at the joint (or the URDF <limit effort>); inf: none
//! ```
//!
//! Motor-side values are referred to the joint through the gear: armature = G^2 Jm,
//! viscous = G^2 B, coulomb = |G| Tc. Values the entry leaves out come from the URDF
//! (`<dynamics damping friction>`, `<limit effort>`, `<transmission>`); a value given
//! by neither is an error that names the joint and the field.

use super::close_names::{close_names, did_you_mean};
use super::{DriveTrain, Joint, Robot};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use thiserror::Error;

/// Where a URDF's drive file is looked for: `<stem>.drives.toml` beside it.
pub fn drive_file_beside(urdf: &Path) -> PathBuf {
    let stem = urdf.file_stem().unwrap_or_default().to_string_lossy();
    urdf.with_file_name(format!("{stem}.drives.toml"))
}

/// What is wrong with a drive file, naming the joint and field at fault.
#[derive(Debug, Error, PartialEq)]
pub enum DriveFileError {
    #[error("{0}")]
    Malformed(String),
    #[error("it names joint '{joint}', which is not a moving joint of the chain{}; the chain's joints are: {}", did_you_mean(.close), .chain.join(", "))]
    UnknownJoint {
        joint: String,
        /// Joints of the tree whose names are close to `joint`.
        close: Vec<String>,
        chain: Vec<String>,
    },
    #[error(
        "it has no entry for joint '{joint}'; give a [{joint}] table (every joint of the chain needs one)"
    )]
    MissingJoint { joint: String },
    #[error("joint '{joint}' has no {what}; give {choices}")]
    MissingField {
        joint: String,
        what: &'static str,
        choices: &'static str,
    },
    #[error("joint '{joint}' gives both {motor} (motor side) and {link} (joint side); give one")]
    BothSides {
        joint: String,
        motor: &'static str,
        link: &'static str,
    },
    #[error(
        "joint '{joint}' gives {field} at the motor but no gear ratio to refer it to the joint; give gear_ratio (or a URDF <transmission> with mechanicalReduction)"
    )]
    NoGearRatio { joint: String, field: &'static str },
    #[error("joint '{joint}': {field} = {value}; {rule}")]
    BadValue {
        joint: String,
        field: &'static str,
        value: f64,
        rule: &'static str,
    },
}

/// One joint's table; every field optional so that errors can name what is missing.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Entry {
    gear_ratio: Option<f64>,
    rotor_inertia: Option<f64>,
    armature: Option<f64>,
    motor_viscous: Option<f64>,
    viscous: Option<f64>,
    motor_coulomb: Option<f64>,
    coulomb: Option<f64>,
    coulomb_width: Option<f64>,
    torque_limit: Option<f64>,
}

/// The joint names a drive file has tables for.
pub fn drive_file_joints(text: &str) -> Result<Vec<String>, DriveFileError> {
    Ok(entries(text)?.into_keys().collect())
}

fn entries(text: &str) -> Result<BTreeMap<String, Entry>, DriveFileError> {
    toml::from_str(text).map_err(|e| DriveFileError::Malformed(e.to_string()))
}

impl Robot {
    /// Sets every chain joint's drive train from the drive file `text`. Joints the
    /// chain locks (off-chain, carried as payload) may have entries; they are ignored.
    pub fn apply_drive_file(&mut self, text: &str) -> Result<(), DriveFileError> {
        let entries = entries(text)?;
        let chain: Vec<String> = self.joints.iter().map(|j| j.name.clone()).collect();
        if let Some(joint) = entries
            .keys()
            .find(|name| !chain.contains(name) && !self.locked_joints.contains(name))
        {
            let tree = chain.iter().chain(&self.locked_joints).map(String::as_str);
            return Err(DriveFileError::UnknownJoint {
                joint: joint.clone(),
                close: close_names(joint, tree),
                chain,
            });
        }
        let drives = self
            .joints
            .iter()
            .map(|joint| match entries.get(&joint.name) {
                Some(entry) => drive_train(joint, entry),
                None => Err(DriveFileError::MissingJoint {
                    joint: joint.name.clone(),
                }),
            })
            .collect::<Result<Vec<_>, _>>()?;
        for (joint, drive) in self.joints.iter_mut().zip(drives) {
            joint.drive = drive;
        }
        Ok(())
    }
}

fn drive_train(joint: &Joint, entry: &Entry) -> Result<DriveTrain, DriveFileError> {
    let name = &joint.name;
    let urdf = &joint.urdf_drive;
    let bad = |field, value, rule| DriveFileError::BadValue {
        joint: name.clone(),
        field,
        value,
        rule,
    };
    let gear_ratio = entry.gear_ratio.or(urdf.reduction);
    if let Some(g) = entry.gear_ratio
        && !(g.is_finite() && g != 0.0)
    {
        return Err(bad("gear_ratio", g, "a gear ratio must be finite and non-zero"));
    }
    // One of a motor-side and a joint-side field, referred through the gear by `scale`.
    let side = |motor: (&'static str, Option<f64>),
                link: (&'static str, Option<f64>),
                scale: fn(f64) -> f64|
     -> Result<Option<f64>, DriveFileError> {
        let value = match (motor.1, link.1) {
            (Some(_), Some(_)) => {
                return Err(DriveFileError::BothSides {
                    joint: name.clone(),
                    motor: motor.0,
                    link: link.0,
                });
            }
            (Some(m), None) => {
                let g = gear_ratio.ok_or_else(|| DriveFileError::NoGearRatio {
                    joint: name.clone(),
                    field: motor.0,
                })?;
                check_non_negative(name, motor.0, m)?;
                Some(m * scale(g))
            }
            (None, Some(l)) => {
                check_non_negative(name, link.0, l)?;
                Some(l)
            }
            (None, None) => None,
        };
        Ok(value)
    };
    let squared: fn(f64) -> f64 = |g| g * g;
    let magnitude: fn(f64) -> f64 = f64::abs;
    let missing = |what, choices| DriveFileError::MissingField {
        joint: name.clone(),
        what,
        choices,
    };
    let armature = side(
        ("rotor_inertia", entry.rotor_inertia),
        ("armature", entry.armature),
        squared,
    )?
    .ok_or_else(|| {
        missing(
            "rotor inertia",
            "rotor_inertia (at the motor, with gear_ratio) or armature (G^2 Jm at the joint)",
        )
    })?;
    let viscous = side(
        ("motor_viscous", entry.motor_viscous),
        ("viscous", entry.viscous),
        squared,
    )?
    .or(urdf.damping)
    .ok_or_else(|| {
        missing(
            "viscous friction",
            "motor_viscous or viscous (or a URDF <dynamics damping>)",
        )
    })?;
    let coulomb = side(
        ("motor_coulomb", entry.motor_coulomb),
        ("coulomb", entry.coulomb),
        magnitude,
    )?
    .or(urdf.friction)
    .ok_or_else(|| {
        missing(
            "Coulomb friction",
            "motor_coulomb or coulomb (or a URDF <dynamics friction>)",
        )
    })?;
    let coulomb_width = entry.coulomb_width.unwrap_or(DriveTrain::RIGID.coulomb_width);
    if !(coulomb_width.is_finite() && coulomb_width > 0.0) {
        return Err(bad(
            "coulomb_width",
            coulomb_width,
            "the Coulomb smoothing width must be finite and > 0",
        ));
    }
    let torque_limit = entry.torque_limit.or(urdf.effort).ok_or_else(|| {
        missing(
            "torque limit",
            "torque_limit (inf for none) or a URDF <limit effort>",
        )
    })?;
    if torque_limit.is_nan() || torque_limit <= 0.0 {
        return Err(bad(
            "torque_limit",
            torque_limit,
            "a torque limit must be > 0 (inf for none)",
        ));
    }
    Ok(DriveTrain {
        gear_ratio: gear_ratio.unwrap_or(1.0),
        armature,
        viscous,
        coulomb,
        coulomb_width,
        torque_limit,
    })
}

fn check_non_negative(joint: &str, field: &'static str, value: f64) -> Result<(), DriveFileError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(DriveFileError::BadValue {
            joint: joint.into(),
            field,
            value,
            rule: "it must be finite and >= 0",
        })
    }
}
