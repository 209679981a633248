//! `robofmu bounds`: the model and kinematic bounds the tuning needs, over the
//! joint configurations a task visits. Also the region options `tune` and `certificate`
//! share with it.

use super::progress_bar::with_stages;
use super::{Numbers, RobotArgs, fail, parse_vector, refuse};
use robofmu::design::{DesignInput, InputError, bounds_json, bounds_table, merge};
use robofmu::kinematics::TaskSpace;
use robofmu::tuning::{Sampling, region_bounds};
use serde_json::{Value, json};
use std::process::ExitCode;

/// Bound M, C, g, J, J^+ and dJ/dt over the region of a task: the joint
/// configurations whose task point is within the tube radius of the desired
/// trajectory at some instant of one pass, on the inverse-kinematics branch reached
/// from --q0. Each bound is the largest value found by dense sampling and local
/// maximisation, with the (t, q) where it was found.
#[derive(clap::Args, Debug)]
pub struct BoundsArgs {
    #[command(flatten)]
    pub region: RegionArgs,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
}

/// The robot, task, trajectory and tube; shared by `bounds` and `tune`.
#[derive(clap::Args, Debug)]
pub struct RegionArgs {
    #[command(flatten)]
    pub robot: RobotArgs,
    /// Task space of the controller.
    #[arg(long, value_parser = TaskSpace::NAMES)]
    pub task: String,
    /// Desired trajectory as the Trajectory FMU's parameters, e.g.
    /// "shape=circle;x0=0.45,0.1,0.5;radius=0.05;period=4;axes=1,2" (keys shape
    /// constant|circle|quintic, x0, x1, radius, period, axes (1-based), t_start, duration,
    /// ramp), `default`: the circle `robofmu export` makes, from its start
    /// configuration (--q0, or the one export chooses), or `table=FILE` (`;end=repeat`):
    /// the table `robofmu export --trajectory-table FILE` follows, from the start it
    /// takes.
    #[arg(long, value_name = "SPEC")]
    pub trajectory: String,
    /// Tube radius rho about the trajectory (task units: m, rad).
    #[arg(long, value_name = "RHO")]
    pub tube: f64,
    /// Joint positions the inverse kinematics starts from; the region is the branch
    /// connected to them [default: 0].
    #[arg(long, value_name = "V1,..,VN", value_parser = parse_vector, allow_hyphen_values = true)]
    pub q0: Option<Numbers>,
}

impl RegionArgs {
    /// What a result is for: the first keys of its JSON.
    pub fn json_head(&self, input: &DesignInput) -> Value {
        json!({"robot": input.robot.name, "task": input.space.to_string(), "trajectory": self.trajectory})
    }

    /// The checked input, or why there is none; `check` (a subcommand's ranges of its own
    /// options) runs once the input is loaded.
    pub fn load(&self, check: impl FnOnce() -> Result<(), String>) -> Result<DesignInput, InputError> {
        let loaded = self.robot.load().map_err(InputError::Failed)?;
        if self.robot.drives_auto() {
            eprintln!("robofmu: drive trains: {}", loaded.drives);
        }
        let space: TaskSpace = self.task.parse().expect("clap checked the task name");
        let q0 = self.q0.as_ref().map(|q| &q.0[..]);
        let input = DesignInput::new(loaded, space, &self.trajectory, self.tube, q0)?;
        check().map_err(InputError::Invalid)?;
        Ok(input)
    }
}

pub fn run(args: &BoundsArgs) -> ExitCode {
    let input = match args.region.load(|| Ok(())) {
        Ok(input) => input,
        Err(e) => return refuse(e),
    };
    let bounds = with_stages("bounds", |progress| {
        region_bounds(
            &input.robot,
            input.space,
            &input.trajectory,
            input.tube,
            &input.q0,
            &Sampling::default(),
            progress,
        )
    });
    let bounds = match bounds {
        Ok(bounds) => bounds,
        Err(e) => return fail(e, 1),
    };
    if args.json {
        let mut out = args.region.json_head(&input);
        merge(&mut out, bounds_json(&bounds));
        println!("{out}");
    } else {
        print!("{}", bounds_table(&input.robot, &args.region.trajectory, &bounds));
    }
    ExitCode::SUCCESS
}
