//! The co-simulation units. A unit's file declares its signals from
//! [`crate::contract::signals`] and holds its math; `pi_gains`, `torque_limit`, `rosenbrock` and
//! `plant_state` are the parts several units share, and `resources` builds the unit
//! an FMU's resources describe. Nothing here knows the FMI C API that runs the units.

mod driven_manipulator;
mod manipulator;
mod pi_drive;
mod pi_gains;
mod plant_state;
mod resources;
mod rmrc;
mod rosenbrock;
mod torque_limit;
mod trajectory;

pub use driven_manipulator::DrivenManipulator;
pub use manipulator::{Manipulator, RK4_FRICTION_MARGIN, friction_substep};
pub use pi_drive::PiDrive;
pub use resources::{LoadedUnit, describe, load};
pub use rmrc::Rmrc;
pub use trajectory::Trajectory;

use crate::contract::{LoopParameters, UnitKind, Values, VariableTable};
use crate::kinematics::TaskSpace;
use crate::model::Robot;
use std::fmt;

/// Builds the unit `kind` for a robot and task, with the loop's parameters as start values.
pub fn build(kind: UnitKind, robot: Robot, task: TaskSpace, defaults: &LoopParameters) -> Box<dyn Unit> {
    match kind {
        UnitKind::Rmrc => Box::new(Rmrc::new(robot, task, defaults)),
        UnitKind::PiDrive => Box::new(PiDrive::new(&robot, &defaults.drive)),
        UnitKind::Manipulator => Box::new(Manipulator::new(robot, defaults)),
        UnitKind::DrivenManipulator => Box::new(DrivenManipulator::new(robot, defaults)),
        UnitKind::Trajectory => Box::new(Trajectory::new(task, &defaults.trajectory)),
    }
}

/// Where a unit reports what the importer should hear about (fmi2Warning lines).
pub trait Log {
    fn warning(&mut self, message: fmt::Arguments);
}

/// The math of one unit. Every value that makes up its state lives in `Values`,
/// so the FMI layer can copy, restore and serialize it.
pub trait Unit: Send {
    fn table(&self) -> &VariableTable;

    /// Checks the parameters; called before initialization ends and after a
    /// tunable parameter changes. The message names the parameter and the rule.
    fn check_parameters(&self, values: &Values) -> Result<(), String>;

    /// Sets the initial state from the parameters (exitInitializationMode). An error
    /// message says what the parameters make impossible to derive.
    fn initialize(&mut self, values: &mut Values, time: f64, log: &mut dyn Log) -> Result<(), String>;

    /// Brings what the unit derives from its fixed parameters (gravity, drive trains)
    /// up to date with `values`, after an FMU state was restored.
    fn apply_parameters(&mut self, _values: &Values) -> Result<(), String> {
        Ok(())
    }

    /// Brings the outputs up to date with the inputs at `time` (direct feedthrough).
    fn update_outputs(&mut self, values: &mut Values, time: f64, log: &mut dyn Log);

    /// Advances from `time` by `h` with the inputs held, then updates the outputs.
    /// An error message says what diverged.
    fn do_step(&mut self, values: &mut Values, time: f64, h: f64, log: &mut dyn Log) -> Result<(), String>;
}
