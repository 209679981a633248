//! What an export writes: its name, the loop's parameters (the defaults, or a design
//! file's) and the systems' experiment, checked before anything is written.

use super::input::{InputError, read_trajectory_table};
use super::robot_source::LoadedRobot;
use crate::Robot;
use crate::bounded_file::read_text;
use crate::contract::LoopParameters;
use crate::contract::identifier;
use crate::contract::{DesignFile, DesignTarget, Guarantee};
use crate::control::trajectory::Shape;
use crate::control::trajectory_table::{TableEnd, TableFile};
use crate::defaults::{LoopDefaults, PERIOD, StepLimits, loop_defaults, loop_defaults_for};
use crate::fmus::friction_substep;
use crate::kinematics::TaskSpace;
use crate::model::input_limits::MAX_INPUT_FILE_BYTES;
use crate::package::{ClosedLoopExport, FmiVersion};
use crate::workspace::Workspace;
use serde_json::Value;
use std::path::Path;
use std::sync::Arc;

/// What to export.
#[derive(Clone, Debug)]
pub struct ExportRequest<'a> {
    pub task: TaskSpace,
    /// A C identifier [default: the robot's name, with the task unless it is pose].
    pub name: Option<&'a str>,
    /// The start configuration [default: chosen]; not with `design`.
    pub q0: Option<&'a [f64]>,
    /// A design file (`robofmu tune --params-out`) to take the parameters from.
    pub design: Option<&'a Path>,
    /// The communication step the systems run at and the defaults are made for.
    pub step: f64,
    /// The systems' stop time [default: [`default_stop_time`]].
    pub stop: Option<f64>,
    /// A table file to follow instead of the default circle, and its end; not with `design`.
    pub table: Option<(&'a Path, TableEnd)>,
}

/// The loop's parameters and where they came from.
pub enum LoopSource {
    Defaults(Box<LoopDefaults>),
    Design(Box<DesignFile>),
}

/// An export, checked, and what the user should know about it.
pub struct ExportPlan {
    pub name: String,
    pub task: TaskSpace,
    pub source: LoopSource,
    pub step: f64,
    pub stop: f64,
    /// The Manipulator's RK4 substep the friction needs at q0 (s).
    pub friction_substep: f64,
    /// The step limits of the separate PiDrive + Manipulator pair: the defaults' over the
    /// circle, a design's at its q0.
    pub step_limits: StepLimits,
}

impl ExportPlan {
    pub fn new(loaded: &LoadedRobot, request: &ExportRequest) -> Result<ExportPlan, InputError> {
        let robot = &loaded.robot;
        let task = request.task;
        let step = request.step;
        if !(step > 0.0 && step.is_finite()) {
            return Err(InputError::Invalid(format!("--step {step} must be a number > 0")));
        }
        if let Some(stop) = request.stop
            && !(stop > 0.0 && stop.is_finite())
        {
            return Err(InputError::Invalid(format!("--stop {stop} must be a number > 0")));
        }
        let name = match request.name {
            Some(name) if name != identifier(name) => {
                return Err(InputError::Invalid(format!(
                    "--name '{name}' is not a C identifier (letters, digits and _, not starting with a digit), which FMI needs for the modelIdentifier NAME_Rmrc; use --name {}",
                    identifier(name)
                )));
            }
            Some(name) => name.to_owned(),
            None => default_name(&robot.name, task),
        };
        let source = match request.design {
            Some(_) if request.table.is_some() => {
                return Err(InputError::Invalid(
                    "--trajectory-table and --params both give the trajectory; give one".into(),
                ));
            }
            Some(path) => {
                let target = DesignTarget::of(robot, &loaded.urdf_text, task);
                let design = read_design_for(path, robot, task, &target).map_err(InputError::Failed)?;
                LoopSource::Design(Box::new(design))
            }
            None => {
                if let Some(q0) = request.q0 {
                    robot
                        .check_len("--q0", q0)
                        .map_err(|e| InputError::Invalid(e.to_string()))?;
                }
                let defaults = match request.table {
                    None => loop_defaults(robot, task, request.q0, step),
                    Some((path, end)) => {
                        let TableFile { table, first_joints } =
                            read_trajectory_table(path, robot, task, end)?;
                        let seed = request.q0.map(<[f64]>::to_vec).or(first_joints);
                        loop_defaults_for(robot, task, seed.as_deref(), step, Some(&Arc::new(table)))
                    }
                }
                .map_err(|e| InputError::Failed(format!("{}: {e}", robot.name)))?;
                LoopSource::Defaults(Box::new(defaults))
            }
        };
        let parameters = source.parameters();
        let mut ws = Workspace::new(robot);
        let step_limits = match &source {
            LoopSource::Defaults(defaults) => defaults.drive.step_limits,
            LoopSource::Design(design) => {
                let kp_total: Vec<f64> = (0..robot.dof())
                    .map(|i| design.parameters.drive.totals(i).0)
                    .collect();
                StepLimits::of(robot, &mut ws, std::slice::from_ref(&parameters.q0), &kp_total)
                    .map_err(|e| InputError::Failed(format!("{}: the step limit: {e}", robot.name)))?
            }
        };
        Ok(ExportPlan {
            friction_substep: friction_substep(robot, &mut ws, &parameters.q0).map_err(|e| {
                InputError::Failed(format!(
                    "{}: the RK4 substep that damps the friction at q0 = {:?}: {e}",
                    robot.name, parameters.q0
                ))
            })?,
            stop: request.stop.unwrap_or_else(|| default_stop_time(parameters)),
            name,
            task,
            source,
            step,
            step_limits,
        })
    }

    /// The FMUs and systems to write for `loaded`.
    pub fn closed_loop<'a>(
        &'a self,
        loaded: &'a LoadedRobot,
        force: bool,
        versions: &'a [FmiVersion],
    ) -> ClosedLoopExport<'a> {
        ClosedLoopExport {
            robot: &loaded.robot,
            urdf_text: &loaded.urdf_text,
            task: self.task,
            parameters: self.source.parameters(),
            guarantee: self.source.guarantee().cloned(),
            name: &self.name,
            step: self.step,
            stop: self.stop,
            force,
            versions,
        }
    }
}

impl LoopSource {
    pub fn parameters(&self) -> &LoopParameters {
        match self {
            LoopSource::Defaults(d) => &d.parameters,
            LoopSource::Design(d) => &d.parameters,
        }
    }

    pub fn guarantee(&self) -> Option<&Guarantee> {
        match self {
            LoopSource::Defaults(_) => None,
            LoopSource::Design(d) => d.guarantee.as_ref(),
        }
    }
}

/// The robot's name as a C identifier, with the task when it is not the default pose: a
/// pose and a position export of one robot go into one folder side by side.
pub fn default_name(robot: &str, task: TaskSpace) -> String {
    match task {
        TaskSpace::Pose => identifier(robot),
        _ => identifier(&format!("{robot}_{task}")),
    }
}

/// The ramp and two turns of a circle, the move and one second for a quintic, 4 s
/// for a constant target, a held table and one second, two passes of a repeated one.
pub fn default_stop_time(parameters: &LoopParameters) -> f64 {
    let t = &parameters.trajectory;
    match t.shape {
        Shape::Circle { period, ramp, .. } => t.t_start + ramp + 2.0 * period,
        Shape::Quintic { duration } => t.t_start + duration + 1.0,
        Shape::Constant => t.t_start + PERIOD,
        // Two passes of a repeated table; a held one's pass and a second to settle.
        Shape::Table(ref table) => match table.end() {
            TableEnd::Repeat => t.t_start + 2.0 * table.duration(),
            TableEnd::Hold => t.t_start + table.duration() + 1.0,
        },
    }
}

/// The design file at `path`, made for this robot, chain and task.
pub fn read_design_for(
    path: &Path,
    robot: &Robot,
    task: TaskSpace,
    target: &DesignTarget,
) -> Result<DesignFile, String> {
    let at = |e: String| format!("{}: {e}", path.display());
    let text = read_text(path, MAX_INPUT_FILE_BYTES).map_err(|e| e.to_string())?;
    DesignFile::target_of(&text)
        .and_then(|designed| designed.check_matches(target, "this export"))
        .map_err(at)?;
    DesignFile::from_json(&text, robot.dof(), task.dim()).map_err(at)
}

/// The design file at `path`, for any system: its sizes come from the design itself (the
/// units check them against the FMUs).
pub fn read_design(path: &Path) -> Result<DesignFile, String> {
    let text = read_text(path, MAX_INPUT_FILE_BYTES).map_err(|e| e.to_string())?;
    let value: Value =
        serde_json::from_str(&text).map_err(|e| format!("{}: not JSON: {e}", path.display()))?;
    let count = |section: &str, base: &str| {
        value[section].as_object().map_or(0, |s| {
            s.keys().filter(|k| k.starts_with(&format!("{base}["))).count()
        })
    };
    DesignFile::from_json(&text, count("Manipulator", "q0"), count("Rmrc", "K"))
        .map_err(|e| format!("{}: {e}", path.display()))
}
