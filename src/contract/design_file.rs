//! design.json: a complete design of the closed loop. It names the robot (with the
//! hash of its URDF), the chain's tip and the task it was made for, holds the loop's
//! parameters as each unit's start values by FMU variable name (so that fmpy's
//! `simulate_fmu(start_values=design["PiDrive"])` takes a section as it is), and, from
//! `robofmu tune`, the guarantee.

use super::export_settings::{ExportSettings, drives_sha256, sha256_hex};
use super::loop_parameters::{LOOP_UNITS, LoopParameters};
use super::signals::{CIRCLE_AXIS1, CIRCLE_AXIS2, SHAPE};
use super::unit_kind::UnitKind;
use super::variables::Start;
use crate::control::trajectory::Shape;
use crate::control::trajectory_table::TrajectoryTable;
use crate::kinematics::TaskSpace;
use crate::model::Robot;
use serde_json::{Map, Value, json};
use std::sync::Arc;

/// The Trajectory section's entry holding a table's samples (task coordinates, time
/// from the first sample), which are no FMU start values.
const TABLE_KEY: &str = "table";
use std::collections::BTreeMap;
use std::fmt;

/// What a design, a system or an FMU was made for.
#[derive(Clone, Debug, PartialEq)]
pub struct DesignTarget {
    pub robot: String,
    pub urdf_sha256: String,
    /// SHA-256 of the drive trains (see [`drives_sha256`]): a design's gains hold for
    /// the armature and friction they were made with.
    pub drives_sha256: String,
    pub tip: String,
    pub task: String,
}

impl DesignTarget {
    pub fn of(robot: &Robot, urdf_text: &str, task: TaskSpace) -> Self {
        DesignTarget {
            robot: robot.name.clone(),
            urdf_sha256: sha256_hex(urdf_text.as_bytes()),
            drives_sha256: drives_sha256(&robot.drives()),
            tip: robot.tip_link.clone(),
            task: task.to_string(),
        }
    }

    /// What an exported FMU was made for.
    pub fn of_settings(settings: &ExportSettings) -> Self {
        DesignTarget {
            robot: settings.robot.clone(),
            urdf_sha256: settings.urdf_sha256.clone(),
            drives_sha256: drives_sha256(&settings.drives),
            tip: settings.tip.clone(),
            task: settings.task.clone(),
        }
    }

    /// Ok, or the first thing that differs, naming both values.
    pub fn check_matches(&self, actual: &DesignTarget, what: &str) -> Result<(), String> {
        let fields = [
            ("robot", &self.robot, &actual.robot),
            ("URDF (SHA-256)", &self.urdf_sha256, &actual.urdf_sha256),
            (
                "drive trains (SHA-256)",
                &self.drives_sha256,
                &actual.drives_sha256,
            ),
            ("tip", &self.tip, &actual.tip),
            ("task", &self.task, &actual.task),
        ];
        for (name, designed, given) in fields {
            if designed != given {
                return Err(format!(
                    "the design was made for {name} '{designed}', but {what} has {name} '{given}'"
                ));
            }
        }
        Ok(())
    }
}

impl fmt::Display for DesignTarget {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(f, "robot '{}' (tip {}, task {})", self.robot, self.tip, self.task)
    }
}

/// The guaranteed bounds of a tuned design: |z(t)| <= sigma for all t, and |z(t)| <= c
/// after the settling time, for |z(t0)| <= z0.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Guarantee {
    pub sigma: f64,
    pub c: f64,
    #[serde(rename = "T")]
    pub settling_time: f64,
    #[serde(rename = "T_sublevel")]
    pub settling_time_sublevel: f64,
    pub z0: f64,
}

#[derive(Clone, Debug, PartialEq)]
pub struct DesignFile {
    pub target: DesignTarget,
    pub parameters: LoopParameters,
    pub guarantee: Option<Guarantee>,
}

fn json_value(value: &Start) -> Value {
    match *value {
        Start::Real(x) => json!(x),
        Start::Integer(k) => json!(k),
        Start::Boolean(b) => json!(b),
    }
}

/// A JSON start value: integers for Integer variables (shape, circle axes), else reals.
fn start_value(value: &Value, integer: bool) -> Option<Start> {
    match value {
        Value::Bool(b) => Some(Start::Boolean(*b)),
        Value::Number(n) if integer => n.as_i64().and_then(|k| i32::try_from(k).ok()).map(Start::Integer),
        Value::Number(n) => n.as_f64().map(Start::Real),
        _ => None,
    }
}

impl DesignFile {
    pub fn to_json(&self) -> Value {
        let mut out = Map::new();
        out.insert("robot".into(), json!(self.target.robot));
        out.insert("urdf_sha256".into(), json!(self.target.urdf_sha256));
        out.insert("drives_sha256".into(), json!(self.target.drives_sha256));
        out.insert("tip".into(), json!(self.target.tip));
        out.insert("task".into(), json!(self.target.task));
        for unit in LOOP_UNITS {
            let mut section: Map<String, Value> = self
                .parameters
                .unit_values(unit)
                .iter()
                .map(|(name, value)| (name.clone(), json_value(value)))
                .collect();
            if let (UnitKind::Trajectory, Shape::Table(table)) = (unit, &self.parameters.trajectory.shape) {
                section.insert(
                    TABLE_KEY.into(),
                    serde_json::to_value(&**table).expect("a table serializes"),
                );
            }
            out.insert(unit.to_string(), Value::Object(section));
        }
        if let Some(guarantee) = &self.guarantee {
            out.insert(
                "guarantee".into(),
                serde_json::to_value(guarantee).expect("numbers serialize"),
            );
        }
        Value::Object(out)
    }

    /// What a design was made for, read before anything else of it.
    pub fn target_of(text: &str) -> Result<DesignTarget, String> {
        let value: Value = serde_json::from_str(text).map_err(|e| format!("not JSON: {e}"))?;
        let string = |key: &str| -> Result<String, String> {
            value
                .get(key)
                .and_then(Value::as_str)
                .map(str::to_owned)
                .ok_or_else(|| {
                    format!(
                        "the design has no \"{key}\" (a string); write it with `robofmu tune --params-out`"
                    )
                })
        };
        Ok(DesignTarget {
            robot: string("robot")?,
            urdf_sha256: string("urdf_sha256")?,
            drives_sha256: string("drives_sha256")?,
            tip: string("tip")?,
            task: string("task")?,
        })
    }

    /// Reads a design for a chain of n joints and a task of m coordinates; every key
    /// is checked (see [`LoopParameters::from_unit_values`]).
    pub fn from_json(text: &str, n: usize, m: usize) -> Result<DesignFile, String> {
        let target = DesignFile::target_of(text)?;
        let Value::Object(object) = serde_json::from_str(text).map_err(|e| format!("not JSON: {e}"))? else {
            return Err("a design is a JSON object".into());
        };
        let mut sections = BTreeMap::new();
        let mut table = None;
        for (key, section) in &object {
            if [
                "robot",
                "urdf_sha256",
                "drives_sha256",
                "tip",
                "task",
                "guarantee",
            ]
            .contains(&key.as_str())
            {
                continue;
            }
            let Some(unit) = LOOP_UNITS.iter().find(|u| u.to_string() == *key) else {
                let units: Vec<String> = LOOP_UNITS.iter().map(|u| u.to_string()).collect();
                return Err(format!(
                    "unknown key \"{key}\"; a design has robot, urdf_sha256, drives_sha256, tip, task, guarantee and the sections {}",
                    units.join(", ")
                ));
            };
            let Value::Object(values) = section else {
                return Err(format!("\"{key}\" must be an object of start values"));
            };
            let mut parsed = BTreeMap::new();
            for (name, value) in values {
                if *unit == UnitKind::Trajectory && name == TABLE_KEY {
                    let samples: TrajectoryTable = serde_json::from_value(value.clone())
                        .map_err(|e| format!("{key}.{TABLE_KEY}: {e}"))?;
                    table = Some(Arc::new(samples));
                    continue;
                }
                let integer = *unit == UnitKind::Trajectory
                    && [SHAPE.name, CIRCLE_AXIS1.name, CIRCLE_AXIS2.name].contains(&name.as_str());
                let value = start_value(value, integer).ok_or_else(|| {
                    format!(
                        "{key}.{name} = {value} is not a {}",
                        if integer { "integer" } else { "number" }
                    )
                })?;
                parsed.insert(name.clone(), value);
            }
            sections.insert(*unit, parsed);
        }
        let parameters = LoopParameters::from_unit_values(&sections, n, m, table)?;
        let guarantee = match object.get("guarantee") {
            None | Some(Value::Null) => None,
            Some(g) => Some(serde_json::from_value(g.clone()).map_err(|e| format!("\"guarantee\": {e}"))?),
        };
        Ok(DesignFile {
            target,
            parameters,
            guarantee,
        })
    }
}
