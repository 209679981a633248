//! The parameters every unit of one closed loop agrees on: the start state, the
//! drive's and the task loop's gains, and the desired motion. An export writes them
//! into each FMU's `resources/export.json` (the FMU's start values come from there),
//! into the system's `.ssv` files, and a design file carries them too.

use super::signals::{
    CIRCLE, CIRCLE_AXIS1, CIRCLE_AXIS2, CONSTANT, DURATION, GAMMA, KI, KP, NULL_SPACE_GAIN, PERIOD, Q0, QD0,
    QUINTIC, RADIUS, RAMP, REST_POSITION, SHAPE, T_START, TABLE, TASK_GAIN, X0, X1, XI0,
};
use super::unit_kind::UnitKind;
use super::variables::Start;
use crate::control::trajectory::{Shape, Trajectory};
use crate::control::trajectory_table::TrajectoryTable;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::sync::Arc;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LoopParameters {
    /// Joint positions at t0 (rad or m), base to tip.
    pub q0: Vec<f64>,
    /// Joint velocities at t0.
    pub qd0: Vec<f64>,
    pub drive: DriveGains,
    /// Rmrc's diagonal task gain K (1/s), one per task coordinate.
    pub task_gain: Vec<f64>,
    /// Rmrc's null-space gain k0 (1/s; 0: the paper's law, no null-space term).
    pub null_space_gain: f64,
    /// The joint positions the null-space term moves a redundant arm towards.
    pub q_rest: Vec<f64>,
    pub trajectory: Trajectory,
}

/// The joint velocity PI drive per joint i (the paper's eq. 22-26 with a diagonal
/// gain): Kp_i = kp_i + gamma_i, Ki_i = ki_i + (ki_i / kp_i) gamma_i. Equal entries are
/// the paper's scalar case.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DriveGains {
    pub kp: Vec<f64>,
    pub ki: Vec<f64>,
    pub gamma: Vec<f64>,
    /// The integral state at t0: g(q0) / Ki holds the arm against gravity from the start.
    pub xi0: Vec<f64>,
}

impl DriveGains {
    /// (Kp_i, Ki_i) of joint i.
    pub fn totals(&self, i: usize) -> (f64, f64) {
        pi_totals(self.kp[i], self.ki[i], self.gamma[i])
    }
}

/// (Kp, Ki) = (kp + gamma, ki + alpha gamma) with alpha = ki / kp (eq. 24-26).
#[inline]
pub fn pi_totals(kp: f64, ki: f64, gamma: f64) -> (f64, f64) {
    (kp + gamma, ki + ki / kp * gamma)
}

/// The units whose start values a loop's parameters set, in a design's order.
pub const LOOP_UNITS: [UnitKind; 5] = [
    UnitKind::Trajectory,
    UnitKind::Rmrc,
    UnitKind::PiDrive,
    UnitKind::Manipulator,
    UnitKind::DrivenManipulator,
];

impl LoopParameters {
    /// The start values unit `unit` takes from these parameters, by FMU variable name.
    /// (Derived start values, such as Rmrc's q = q0, are left out: they follow.)
    pub fn unit_values(&self, unit: UnitKind) -> Vec<(String, Start)> {
        let mut out = Vec::new();
        let mut vector = |name: &str, values: &[f64]| {
            for (i, &x) in values.iter().enumerate() {
                out.push((format!("{name}[{}]", i + 1), Start::Real(x)));
            }
        };
        let d = &self.drive;
        match unit {
            UnitKind::Trajectory => return trajectory_values(&self.trajectory),
            UnitKind::Rmrc => {
                vector(TASK_GAIN.name, &self.task_gain);
                vector(REST_POSITION.name, &self.q_rest);
                out.push((NULL_SPACE_GAIN.name.to_owned(), Start::Real(self.null_space_gain)));
            }
            UnitKind::PiDrive | UnitKind::DrivenManipulator => {
                if unit == UnitKind::DrivenManipulator {
                    vector(Q0.name, &self.q0);
                    vector(QD0.name, &self.qd0);
                }
                vector(KP.name, &d.kp);
                vector(KI.name, &d.ki);
                vector(GAMMA.name, &d.gamma);
                vector(XI0.name, &d.xi0);
            }
            UnitKind::Manipulator => {
                vector(Q0.name, &self.q0);
                vector(QD0.name, &self.qd0);
            }
        }
        out
    }

    /// Reads the parameters back from per-unit start values as [`LoopParameters::unit_values`]
    /// writes them, for n joints and m task coordinates; `table` holds the samples of a
    /// table trajectory (Trajectory.shape = 3), which are no start values. Every value must be there,
    /// and nothing else; the DrivenManipulator must agree with the PiDrive and the
    /// Manipulator (one loop has one drive and one start state).
    pub fn from_unit_values(
        values: &BTreeMap<UnitKind, BTreeMap<String, Start>>,
        n: usize,
        m: usize,
        table: Option<Arc<TrajectoryTable>>,
    ) -> Result<Self, String> {
        let reals = |unit: UnitKind, name: &str, len: usize| -> Result<Vec<f64>, String> {
            (1..=len)
                .map(
                    |i| match values.get(&unit).and_then(|s| s.get(&format!("{name}[{i}]"))) {
                        Some(Start::Real(x)) if x.is_finite() => Ok(*x),
                        Some(other) => Err(format!("{unit}.{name}[{i}] = {other:?} is not a finite number")),
                        None => Err(format!("{unit} has no {name}[{i}] ({name} has {len} entries)")),
                    },
                )
                .collect()
        };
        let trajectory = trajectory_from_values(values.get(&UnitKind::Trajectory), m, table)?;
        let parameters = LoopParameters {
            q0: reals(UnitKind::Manipulator, Q0.name, n)?,
            qd0: reals(UnitKind::Manipulator, QD0.name, n)?,
            drive: DriveGains {
                kp: reals(UnitKind::PiDrive, KP.name, n)?,
                ki: reals(UnitKind::PiDrive, KI.name, n)?,
                gamma: reals(UnitKind::PiDrive, GAMMA.name, n)?,
                xi0: reals(UnitKind::PiDrive, XI0.name, n)?,
            },
            task_gain: reals(UnitKind::Rmrc, TASK_GAIN.name, m)?,
            null_space_gain: match values
                .get(&UnitKind::Rmrc)
                .and_then(|s| s.get(NULL_SPACE_GAIN.name))
            {
                Some(Start::Real(x)) if x.is_finite() && *x >= 0.0 => *x,
                Some(other) => return Err(format!("Rmrc.k0 = {other:?} is not a finite number >= 0")),
                None => return Err("Rmrc has no k0 (the null-space gain; 0 for none)".into()),
            },
            q_rest: reals(UnitKind::Rmrc, REST_POSITION.name, n)?,
            trajectory,
        };
        for unit in LOOP_UNITS {
            let expected: BTreeMap<String, Start> = parameters.unit_values(unit).into_iter().collect();
            let given = values.get(&unit).cloned().unwrap_or_default();
            for (name, value) in &given {
                match expected.get(name) {
                    None => {
                        let valid: Vec<&str> = expected.keys().map(String::as_str).collect();
                        return Err(format!(
                            "unknown {unit} value '{name}'; the design's {unit} values are {}",
                            valid.join(", ")
                        ));
                    }
                    Some(want) if want != value => {
                        return Err(format!(
                            "{unit}.{name} = {value:?} differs from {want:?} given for the same loop in another unit (the DrivenManipulator takes the PiDrive's gains and the Manipulator's start state)"
                        ));
                    }
                    Some(_) => {}
                }
            }
            if let Some(missing) = expected.keys().find(|name| !given.contains_key(*name)) {
                return Err(format!("{unit} has no {missing}"));
            }
        }
        Ok(parameters)
    }
}

/// The Trajectory FMU's parameters for a trajectory.
fn trajectory_values(trajectory: &Trajectory) -> Vec<(String, Start)> {
    let (shape, extra): (i32, Vec<(&str, Start)>) = match trajectory.shape {
        Shape::Constant => (CONSTANT, vec![]),
        Shape::Circle {
            radius,
            period,
            axes: [a, b],
            ramp,
        } => (
            CIRCLE,
            vec![
                (RADIUS.name, Start::Real(radius)),
                (PERIOD.name, Start::Real(period)),
                (CIRCLE_AXIS1.name, Start::Integer(a as i32 + 1)),
                (CIRCLE_AXIS2.name, Start::Integer(b as i32 + 1)),
                (RAMP.name, Start::Real(ramp)),
            ],
        ),
        Shape::Quintic { duration } => (QUINTIC, vec![(DURATION.name, Start::Real(duration))]),
        Shape::Table(_) => (TABLE, vec![]),
    };
    let mut out = vec![(SHAPE.name.to_owned(), Start::Integer(shape))];
    for (name, values) in [(X0.name, &trajectory.x0), (X1.name, &trajectory.x1)] {
        for (j, &x) in values.iter().enumerate() {
            out.push((format!("{name}[{}]", j + 1), Start::Real(x)));
        }
    }
    out.extend(extra.into_iter().map(|(name, value)| (name.to_owned(), value)));
    out.push((T_START.name.to_owned(), Start::Real(trajectory.t_start)));
    out
}

fn trajectory_from_values(
    values: Option<&BTreeMap<String, Start>>,
    m: usize,
    table: Option<Arc<TrajectoryTable>>,
) -> Result<Trajectory, String> {
    let empty = BTreeMap::new();
    let values = values.unwrap_or(&empty);
    let real = |name: &str| match values.get(name) {
        Some(Start::Real(x)) if x.is_finite() => Ok(*x),
        Some(other) => Err(format!("Trajectory.{name} = {other:?} is not a finite number")),
        None => Err(format!("Trajectory has no {name}")),
    };
    let integer = |name: &str| match values.get(name) {
        Some(Start::Integer(k)) => Ok(*k),
        Some(other) => Err(format!("Trajectory.{name} = {other:?} is not an integer")),
        None => Err(format!("Trajectory has no {name}")),
    };
    let vector = |name: &str| {
        (1..=m)
            .map(|j| real(&format!("{name}[{j}]")))
            .collect::<Result<Vec<f64>, _>>()
    };
    let axis = |name: &str| -> Result<usize, String> {
        let k = integer(name)?;
        if (1..=m as i32).contains(&k) {
            Ok(k as usize - 1)
        } else {
            Err(format!(
                "Trajectory.{name} = {k} is not a task coordinate in 1..={m}"
            ))
        }
    };
    let shape = match integer(SHAPE.name)? {
        CONSTANT => Shape::Constant,
        CIRCLE => Shape::Circle {
            radius: real(RADIUS.name)?,
            period: real(PERIOD.name)?,
            axes: [axis(CIRCLE_AXIS1.name)?, axis(CIRCLE_AXIS2.name)?],
            ramp: real(RAMP.name)?,
        },
        QUINTIC => Shape::Quintic {
            duration: real(DURATION.name)?,
        },
        TABLE => match table {
            Some(table) if table.first().len() == m => Shape::Table(table),
            Some(table) => {
                return Err(format!(
                    "the Trajectory's table has {} coordinates; the task has m = {m}",
                    table.first().len()
                ));
            }
            None => {
                return Err(format!(
                    "Trajectory.shape = {TABLE} (table), but the Trajectory has no table of samples (write the design with `robofmu tune --trajectory table=FILE --params-out`)"
                ));
            }
        },
        other => {
            return Err(format!(
                "Trajectory.shape = {other} is not 0 (constant), 1 (circle), 2 (quintic) or 3 (table)"
            ));
        }
    };
    Ok(Trajectory {
        shape,
        t_start: real(T_START.name)?,
        x0: vector(X0.name)?,
        x1: vector(X1.name)?,
    })
}
