//! What a design is asked for: a robot, a task, a desired trajectory and the tube about it
//! whose joint configurations the model bounds are taken over, checked.

use super::robot_source::LoadedRobot;
use crate::Robot;
use crate::bounded_file::read_text;
use crate::contract::DEFAULT_STEP_SIZE;
use crate::control::trajectory::Trajectory;
use crate::control::trajectory_table::{TableEnd, TableFile, read_table};
use crate::defaults::{loop_defaults, loop_defaults_for};
use crate::kinematics::TaskSpace;
use crate::model::input_limits::MAX_INPUT_FILE_BYTES;
use std::fmt;
use std::path::Path;

/// Why a request cannot be designed for.
#[derive(Clone, Debug, PartialEq)]
pub enum InputError {
    /// A value is malformed or out of its range (the user's input must change).
    Invalid(String),
    /// The values are well formed but nothing fits them (no robot, no reachable start).
    Failed(String),
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        match self {
            InputError::Invalid(message) | InputError::Failed(message) => f.write_str(message),
        }
    }
}

/// The robot, task, trajectory and tube of a design, checked.
pub struct DesignInput {
    pub robot: Robot,
    /// The URDF text the robot came from.
    pub urdf_text: String,
    pub space: TaskSpace,
    pub trajectory: Trajectory,
    /// Where inverse kinematics starts; the region is the branch connected to it.
    pub q0: Vec<f64>,
    /// The tube radius rho about the trajectory (task units: m, rad).
    pub tube: f64,
}

impl DesignInput {
    /// `trajectory` is the Trajectory FMU's parameters ("shape=circle;x0=..."), `default`,
    /// the circle `robofmu export` makes from `q0` (or from the start it chooses), or
    /// `table=FILE` (`;end=repeat` to repeat it), the table `robofmu export
    /// --trajectory-table FILE` exports, started where that export starts it.
    pub fn new(
        loaded: LoadedRobot,
        space: TaskSpace,
        trajectory: &str,
        tube: f64,
        q0: Option<&[f64]>,
    ) -> Result<DesignInput, InputError> {
        let LoadedRobot { robot, urdf_text, .. } = loaded;
        if !(tube > 0.0 && tube.is_finite()) {
            return Err(InputError::Invalid(format!("--tube {tube} must be > 0")));
        }
        if let Some(q0) = q0 {
            robot
                .check_len("--q0", q0)
                .map_err(|e| InputError::Invalid(e.to_string()))?;
        }
        let (trajectory, q0) = if let Some(table_spec) = trajectory.strip_prefix("table=") {
            let (file, end) = table_spec_parts(table_spec)?;
            let TableFile { table, first_joints } =
                read_trajectory_table(Path::new(file), &robot, space, end)?;
            let table = std::sync::Arc::new(table);
            let seed = q0.map(<[f64]>::to_vec).or(first_joints);
            let defaults = loop_defaults_for(&robot, space, seed.as_deref(), DEFAULT_STEP_SIZE, Some(&table))
                .map_err(|e| InputError::Failed(format!("--trajectory table={file}: {e}")))?;
            (defaults.parameters.trajectory, defaults.parameters.q0)
        } else if trajectory == "default" {
            let defaults = loop_defaults(&robot, space, q0, DEFAULT_STEP_SIZE)
                .map_err(|e| InputError::Failed(format!("--trajectory default: {e}")))?;
            (defaults.parameters.trajectory, defaults.parameters.q0)
        } else {
            let trajectory = Trajectory::parse(trajectory, space.dim())
                .map_err(|e| InputError::Invalid(format!("--trajectory: {e}")))?;
            (
                trajectory,
                q0.map_or_else(|| vec![0.0; robot.dof()], <[f64]>::to_vec),
            )
        };
        Ok(DesignInput {
            robot,
            urdf_text,
            space,
            trajectory,
            q0,
            tube,
        })
    }
}

/// FILE and the end of `FILE[;end=hold|repeat]`.
fn table_spec_parts(spec: &str) -> Result<(&str, TableEnd), InputError> {
    let mut items = spec.split(';').map(str::trim);
    let file = items.next().unwrap_or_default();
    let mut end = TableEnd::Hold;
    for item in items.filter(|s| !s.is_empty()) {
        end = match item.strip_prefix("end=") {
            Some(value) => value
                .parse()
                .map_err(|e| InputError::Invalid(format!("--trajectory table={spec}: {e}")))?,
            None => {
                return Err(InputError::Invalid(format!(
                    "--trajectory table={spec}: '{item}' is not end=hold or end=repeat"
                )));
            }
        };
    }
    Ok((file, end))
}

/// The table file at `path` for `robot` and `task` (see
/// [`crate::control::trajectory_table`]).
pub fn read_trajectory_table(
    path: &Path,
    robot: &Robot,
    task: TaskSpace,
    end: TableEnd,
) -> Result<TableFile, InputError> {
    let text = read_text(path, MAX_INPUT_FILE_BYTES)
        .map_err(|e| InputError::Invalid(format!("the trajectory table: {e}")))?;
    read_table(&text, &path.display().to_string(), robot, task, end).map_err(InputError::Invalid)
}
