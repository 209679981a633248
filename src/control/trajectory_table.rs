//! A desired trajectory given as a table of timed samples (a CSV file): time and the
//! task coordinates, or time and the joint positions, which the forward kinematics
//! turns into task coordinates. A cubic spline interpolates the samples (C2, with
//! exact derivatives); at the end the motion holds its last sample or repeats.
//!
//! The file: a header row `time,<columns>`, then one row of numbers per sample, time
//! strictly increasing (s); the columns are the task's coordinate names in order
//! (`x,y,z,roll,pitch,yaw` for pose, `x,y,z` for position, `x,y` for planar-xy), or
//! the joints `q1,..,qn` or the chain's joint names, base to tip. Blank lines and
//! lines starting with `#` are skipped. Angles (roll, pitch, yaw) are unwrapped
//! before fitting, so a yaw passing +-pi does not spin the arm round.

use super::spline::{CubicSpline, SplineEnds};
use crate::kinematics::{TaskKinematics, TaskSpace};
use crate::model::Robot;
use crate::workspace::Workspace;
use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, TAU};

/// What the motion does after the table's last sample.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TableEnd {
    /// Rest at the last sample; the spline starts and ends at zero velocity, so the
    /// rests before and after it are C1 (the acceleration steps to zero there).
    Hold,
    /// Start over; the last sample must equal the first, and the spline is periodic
    /// (C2 across the wrap).
    Repeat,
}

impl std::str::FromStr for TableEnd {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "hold" => Ok(TableEnd::Hold),
            "repeat" => Ok(TableEnd::Repeat),
            other => Err(format!("end={other}; expected hold or repeat")),
        }
    }
}

/// The samples a table holds in task coordinates, as written into an FMU.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct TableSamples {
    end: TableEnd,
    /// Seconds from the first sample.
    time: Vec<f64>,
    /// One row of task coordinates per sample.
    points: Vec<Vec<f64>>,
}

/// A checked task table and its spline; time runs from 0 at the first sample.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "TableSamples", into = "TableSamples")]
pub struct TrajectoryTable {
    end: TableEnd,
    spline: CubicSpline,
}

/// A repeated table's last row may differ from its first by this much (m or rad).
const CLOSURE_TOLERANCE: f64 = 1e-6;

impl TrajectoryTable {
    /// The table of task samples `points` at `time`; `angles[j]` marks the angle
    /// coordinates, unwrapped here. `source` names the samples in errors.
    pub fn new(
        time: &[f64],
        points: &[Vec<f64>],
        angles: &[bool],
        end: TableEnd,
        source: &str,
    ) -> Result<Self, String> {
        let m = angles.len();
        let rows = time.len();
        let least = if end == TableEnd::Repeat { 4 } else { 2 };
        if rows < least || points.len() != rows {
            return Err(format!(
                "{source}: {rows} samples; a table needs at least {least} ({})",
                if end == TableEnd::Repeat {
                    "a repeated one: three points and the first again"
                } else {
                    "a start and an end"
                }
            ));
        }
        for (k, row) in points.iter().enumerate() {
            if row.len() != m {
                return Err(format!(
                    "{source}: sample {} has {} coordinates; the task has {m}",
                    k + 1,
                    row.len()
                ));
            }
            if let Some(j) = row.iter().position(|x| !x.is_finite()) {
                return Err(format!(
                    "{source}: sample {} coordinate {} is {}; every value must be a finite number",
                    k + 1,
                    j + 1,
                    row[j]
                ));
            }
        }
        if let Some(k) = time.iter().position(|t| !t.is_finite()) {
            return Err(format!("{source}: sample {} has time {}", k + 1, time[k]));
        }
        if let Some(k) = time.windows(2).position(|w| w[1] <= w[0]) {
            return Err(format!(
                "{source}: sample {} has time {} s, not after the {} s before it; time must increase strictly",
                k + 2,
                time[k + 1],
                time[k]
            ));
        }
        let mut values: Vec<f64> = points.iter().flatten().copied().collect();
        for (j, _) in angles.iter().enumerate().filter(|(_, a)| **a) {
            for k in 1..rows {
                let step = values[k * m + j] - values[(k - 1) * m + j];
                values[k * m + j] -= TAU * ((step + PI) / TAU).floor();
            }
        }
        if end == TableEnd::Repeat {
            let last = (rows - 1) * m;
            for j in 0..m {
                let (first, end_value) = (values[j], values[last + j]);
                if (end_value - first).abs() > CLOSURE_TOLERANCE {
                    return Err(format!(
                        "{source}: a repeated table ends where it starts, but coordinate {} is {end_value} at the last sample and {first} at the first{}",
                        j + 1,
                        if angles[j] { " (after unwrapping)" } else { "" }
                    ));
                }
                values[last + j] = first;
            }
        }
        let t0 = time[0];
        let time = time.iter().map(|t| t - t0).collect();
        let ends = match end {
            TableEnd::Hold => SplineEnds::Clamped,
            TableEnd::Repeat => SplineEnds::Periodic,
        };
        Ok(TrajectoryTable {
            end,
            spline: CubicSpline::new(time, values, m, ends),
        })
    }

    pub fn end(&self) -> TableEnd {
        self.end
    }

    pub fn spline(&self) -> &CubicSpline {
        &self.spline
    }

    /// The time from the first sample to the last (s).
    pub fn duration(&self) -> f64 {
        self.spline.duration()
    }

    pub fn first(&self) -> &[f64] {
        self.spline.row(0)
    }

    pub fn last(&self) -> &[f64] {
        self.spline.row(self.spline.knots().len() - 1)
    }
}

impl TryFrom<TableSamples> for TrajectoryTable {
    type Error = String;
    /// The samples are already unwrapped; a second unwrap would change nothing.
    fn try_from(s: TableSamples) -> Result<Self, String> {
        let m = s.points.first().map_or(0, Vec::len);
        TrajectoryTable::new(&s.time, &s.points, &vec![false; m], s.end, "the trajectory table")
    }
}

impl From<TrajectoryTable> for TableSamples {
    fn from(table: TrajectoryTable) -> Self {
        let knots = table.spline.knots();
        TableSamples {
            end: table.end,
            time: knots.to_vec(),
            points: (0..knots.len()).map(|k| table.spline.row(k).to_vec()).collect(),
        }
    }
}

/// The columns a table file gives after its time.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum TableColumns {
    Task,
    Joints,
}

/// A table file read: the task table, and the first row's joint positions if the
/// file gives joints (a seed for the start's inverse kinematics).
#[derive(Clone, Debug)]
pub struct TableFile {
    pub table: TrajectoryTable,
    pub first_joints: Option<Vec<f64>>,
}

/// Reads a table file's text: `file` names it in errors. The columns after `time`
/// are the task's coordinates or the robot's joints (see the module's doc).
pub fn read_table(
    text: &str,
    file: &str,
    robot: &Robot,
    task: TaskSpace,
    end: TableEnd,
) -> Result<TableFile, String> {
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, line)| (i + 1, line.trim()))
        .filter(|(_, line)| !line.is_empty() && !line.starts_with('#'));
    let (header_line, header) = lines
        .next()
        .ok_or_else(|| format!("{file}: empty; expected a header row time,..."))?;
    let names: Vec<&str> = header.split(',').map(str::trim).collect();
    let task_names: Vec<&str> = (0..task.dim()).map(|j| task.coordinate_name(j)).collect();
    let numbered: Vec<String> = (1..=robot.dof()).map(|i| format!("q{i}")).collect();
    let numbered_names: Vec<&str> = numbered.iter().map(String::as_str).collect();
    let joint_names: Vec<&str> = robot.joints.iter().map(|j| j.name.as_str()).collect();
    let columns = if names[1..] == task_names[..] {
        TableColumns::Task
    } else if names[1..] == numbered_names[..] || names[1..] == joint_names[..] {
        TableColumns::Joints
    } else {
        return Err(format!(
            "{file} line {header_line}: the header is '{header}'; expected time,{} (the {task} task's coordinates), time,{} or time,{} (the joints, base to tip)",
            task_names.join(","),
            numbered_names.join(","),
            joint_names.join(",")
        ));
    };
    if names[0] != "time" {
        return Err(format!(
            "{file} line {header_line}, column 1: '{}' where the header names 'time' (s)",
            names[0]
        ));
    }
    let width = names.len();
    let mut time = Vec::new();
    let mut rows = Vec::new();
    for (line_number, line) in lines {
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        if cells.len() != width {
            return Err(format!(
                "{file} line {line_number}: {} columns; the header has {width} ({header})",
                cells.len()
            ));
        }
        let mut row = Vec::with_capacity(width);
        for (c, cell) in cells.iter().enumerate() {
            let value = cell
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    format!(
                        "{file} line {line_number}, column {} ({}): '{cell}' is not a finite number",
                        c + 1,
                        names[c]
                    )
                })?;
            row.push(value);
        }
        if let Some(&before) = time.last()
            && row[0] <= before
        {
            return Err(format!(
                "{file} line {line_number}, column 1 (time): {} s is not after {before} s on the row before; time must increase strictly",
                row[0]
            ));
        }
        time.push(row[0]);
        rows.push(row.split_off(1));
    }
    let (points, first_joints) = match columns {
        TableColumns::Task => (rows, None),
        TableColumns::Joints => (task_points(robot, task, &rows, file)?, rows.first().cloned()),
    };
    let angles: Vec<bool> = (0..task.dim()).map(|j| task.is_angle(j)).collect();
    Ok(TableFile {
        table: TrajectoryTable::new(&time, &points, &angles, end, file)?,
        first_joints,
    })
}

/// The task coordinates of each row of joint positions, by the forward kinematics.
fn task_points(
    robot: &Robot,
    task: TaskSpace,
    rows: &[Vec<f64>],
    file: &str,
) -> Result<Vec<Vec<f64>>, String> {
    let mut ws = Workspace::new(robot);
    let mut kinematics = TaskKinematics::new(task, robot);
    rows.iter()
        .enumerate()
        .map(|(k, q)| {
            kinematics
                .compute_at_rest(robot, &mut ws, q)
                .map_err(|e| format!("{file}: sample {}: {e}", k + 1))?;
            Ok(kinematics.x.iter().copied().collect())
        })
        .collect()
}
