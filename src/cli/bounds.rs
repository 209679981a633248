//! `robofmu bounds`: the model and kinematic bounds the tuning needs, over the
//! joint configurations a task visits. Also what `tune` shares with it: the region
//! options, the progress bar and the table formatting.

use super::{LoadedRobot, Numbers, RobotArgs, USAGE_ERROR, fail, parse_vector};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use robofmu::Robot;
use robofmu::contract::DEFAULT_STEP_SIZE;
use robofmu::control::trajectory::Trajectory;
use robofmu::defaults::loop_defaults;
use robofmu::kinematics::TaskSpace;
use robofmu::tuning::{Extreme, Progress, RegionBounds, Sampling, region_bounds};
use serde_json::{Value, json};
use std::io::IsTerminal;
use std::process::ExitCode;
use std::time::{Duration, Instant};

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
    /// ramp), or `default`: the circle `robofmu export` makes, from its start
    /// configuration (--q0, or the one export chooses).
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

/// What [`RegionArgs`] describe, checked.
pub struct RegionInput {
    pub robot: Robot,
    /// The URDF text the robot came from.
    pub urdf_text: String,
    pub space: TaskSpace,
    pub trajectory: Trajectory,
    pub q0: Vec<f64>,
}

impl RegionArgs {
    /// The checked input, or the message and exit code to fail with.
    pub fn load(&self) -> Result<RegionInput, (String, u8)> {
        let LoadedRobot { robot, urdf_text, .. } =
            self.robot.load_with_text().map_err(|message| (message, 1))?;
        let space: TaskSpace = self.task.parse().expect("clap checked the task name");
        if !(self.tube > 0.0 && self.tube.is_finite()) {
            return Err((format!("--tube {} must be > 0", self.tube), USAGE_ERROR));
        }
        if let Some(q0) = &self.q0 {
            robot
                .check_len("--q0", &q0.0)
                .map_err(|e| (e.to_string(), USAGE_ERROR))?;
        }
        let given_q0 = self.q0.as_ref().map(|q| q.0.clone());
        let (trajectory, q0) = if self.trajectory == "default" {
            let defaults = loop_defaults(&robot, space, given_q0.as_deref(), DEFAULT_STEP_SIZE)
                .map_err(|e| (format!("--trajectory default: {e}"), 1))?;
            (defaults.parameters.trajectory, defaults.parameters.q0)
        } else {
            let trajectory = Trajectory::parse(&self.trajectory, space.dim())
                .map_err(|e| (format!("--trajectory: {e}"), USAGE_ERROR))?;
            (trajectory, given_q0.unwrap_or_else(|| vec![0.0; robot.dof()]))
        };
        Ok(RegionInput {
            robot,
            urdf_text,
            space,
            trajectory,
            q0,
        })
    }
}

pub fn run(args: &BoundsArgs) -> ExitCode {
    let input = match args.region.load() {
        Ok(input) => input,
        Err((message, code)) => return fail(message, code),
    };
    let mut progress = TerminalProgress::new();
    let bounds = region_bounds(
        &input.robot,
        input.space,
        &input.trajectory,
        args.region.tube,
        &input.q0,
        &Sampling::default(),
        &mut progress,
    );
    drop(progress);
    let bounds = match bounds {
        Ok(bounds) => bounds,
        Err(e) => return fail(e, 1),
    };
    if args.json {
        let mut out = json!({
            "robot": input.robot.name,
            "task": input.space.to_string(),
            "trajectory": args.region.trajectory,
        });
        merge(&mut out, bounds_json(&bounds));
        println!("{out}");
    } else {
        print!("{}", bounds_table(&input.robot, &args.region.trajectory, &bounds));
    }
    ExitCode::SUCCESS
}

/// Adds the keys of `extra` (an object) to `out` (an object).
pub fn merge(out: &mut Value, extra: Value) {
    if let (Value::Object(out), Value::Object(extra)) = (out, extra) {
        out.extend(extra);
    }
}

fn extreme_json(e: &Extreme) -> Value {
    json!({"value": e.value, "t": e.at.t, "q": e.at.q, "offset": e.at.offset})
}

/// The bounds as JSON keys named after the paper's symbols.
pub fn bounds_json(b: &RegionBounds) -> Value {
    let kjp = b.pseudo_inverse.value;
    json!({
        "dof": b.dof,
        "m": b.space.dim(),
        "rho": b.tube_radius,
        "samples": b.samples,
        "lambda_min_M": b.mass_min.value,
        "lambda_max_M": b.mass_max.value,
        "kM": b.mass_max.value,
        "kC": b.coriolis.value,
        "kg": b.gravity.value,
        "kJ": b.jacobian.value,
        "kJp": kjp,
        "kdJ": b.jacobian_rate.value,
        "kJp2_kdJ": b.pseudo_inverse_rate.value,
        "kdJp_factor": b.pseudo_inverse_rate_factor(),
        "kdJp_per_joint_speed": b.pseudo_inverse_rate_bound(1.0),
        // qd_max = qd_max_constant + (kJp lambda_max{K} + 1) sigma.
        "qd_max_constant": kjp * b.trajectory.velocity,
        "xd_norm": b.trajectory.position,
        "xd_dot_norm": b.trajectory.velocity,
        "xd_ddot_norm": b.trajectory.acceleration,
        "friction_viscous": b.friction.viscous,
        "friction_coulomb": b.friction.coulomb,
        "redundant": b.redundant(),
        "extremes": {
            "lambda_min_M": extreme_json(&b.mass_min),
            "lambda_max_M": extreme_json(&b.mass_max),
            "kC": extreme_json(&b.coriolis),
            "kg": extreme_json(&b.gravity),
            "kJ": extreme_json(&b.jacobian),
            "kJp": extreme_json(&b.pseudo_inverse),
            "kdJ": extreme_json(&b.jacobian_rate),
            "kJp2_kdJ": extreme_json(&b.pseudo_inverse_rate),
        },
    })
}

/// A number with 6 significant digits, in exponent form when very large or small.
pub fn significant(x: f64) -> String {
    let magnitude = x.abs();
    if x == 0.0 || !x.is_finite() {
        format!("{x}")
    } else if (1e-3..1e6).contains(&magnitude) {
        let decimals = (5 - magnitude.log10().floor() as i32).max(0) as usize;
        format!("{x:.decimals$}")
    } else {
        format!("{x:.5e}")
    }
}

fn vector(v: &[f64]) -> String {
    let items: Vec<String> = v.iter().map(|x| format!("{x:.4}")).collect();
    format!("[{}]", items.join(", "))
}

/// A table row: name, value, and what it means.
pub fn row(out: &mut String, name: &str, value: f64, note: &str) {
    use std::fmt::Write;
    let _ = writeln!(out, "  {name:<22} {:>14}  {note}", significant(value));
}

/// The bounds as a human table, each with where it was found.
pub fn bounds_table(robot: &Robot, trajectory: &str, b: &RegionBounds) -> String {
    use std::fmt::Write;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "region of {} (n = {}), task {} (m = {}): tube of radius {} about {trajectory}",
        robot.name,
        b.dof,
        b.space,
        b.space.dim(),
        significant(b.tube_radius)
    );
    let _ = writeln!(
        out,
        "  {} configurations sampled (dense, then local maximisation of each bound)",
        b.samples
    );
    let extremes = [
        ("lambda_min{M}", &b.mass_min, "smallest eigenvalue of M"),
        ("lambda_max{M} = kM", &b.mass_max, "||M|| <= kM"),
        ("kC", &b.coriolis, "||C(q,w) y|| <= kC ||w|| ||y||"),
        ("kg", &b.gravity, "||g|| <= kg"),
        ("kJ", &b.jacobian, "||J|| <= kJ"),
        ("kJp", &b.pseudo_inverse, "||J^+|| = 1/sigma_min(J) <= kJp"),
        ("kdJ", &b.jacobian_rate, "||dJ/dt|| <= kdJ ||qd||"),
        ("max kJp(q)^2 kdJ(q)", &b.pseudo_inverse_rate, "<= kJp^2 kdJ"),
    ];
    for (name, e, note) in extremes {
        row(&mut out, name, e.value, note);
        let _ = writeln!(
            out,
            "  {:<22} {:>14}  at t = {:.4}, q = {}",
            "",
            "",
            e.at.t,
            vector(&e.at.q)
        );
    }
    row(&mut out, "||xd||_M", b.trajectory.position, "sup |xd(t)|");
    row(&mut out, "||xd_dot||_M", b.trajectory.velocity, "sup |xd_dot(t)|");
    row(
        &mut out,
        "||xd_ddot||_M",
        b.trajectory.acceleration,
        "sup |xd_ddot(t)|",
    );
    row(
        &mut out,
        "friction f1",
        b.friction.viscous,
        "max viscous_i: |tau_f| <= f1 |qd| + f0 (a disturbance in d)",
    );
    row(&mut out, "friction f0", b.friction.coulomb, "|coulomb|");
    let factor = b.pseudo_inverse_rate_factor();
    let _ = writeln!(
        out,
        "  kdJp is not a constant: kdJp(qd_max) = {} max(kJp(q)^2 kdJ(q)) qd_max = {} qd_max, {}",
        if b.redundant() { "sqrt 2" } else { "1" },
        significant(b.pseudo_inverse_rate_bound(1.0)),
        if factor > 1.0 {
            "(n > m: J^+ Jdot J^+ and (I - J^+ J) Jdot^T (J J^T)^-1 are orthogonal)"
        } else {
            "(n = m: d(J^+)/dt = -J^+ Jdot J^+)"
        }
    );
    let kjp = b.pseudo_inverse.value;
    let _ = writeln!(
        out,
        "  qd_max = kJp ||xd_dot||_M + (kJp lambda_max{{K}} + 1) sigma = {} + ({} lambda_max{{K}} + 1) sigma",
        significant(kjp * b.trajectory.velocity),
        significant(kjp)
    );
    out
}

/// A progress bar on stderr, shown only when stdout is a terminal and the run has
/// taken more than a second (quick runs and scripts see nothing).
pub struct TerminalProgress {
    bar: ProgressBar,
    started: Instant,
    interactive: bool,
    visible: bool,
}

const SHOW_AFTER: Duration = Duration::from_secs(1);

impl TerminalProgress {
    pub fn new() -> Self {
        let bar = ProgressBar::hidden();
        bar.set_style(
            ProgressStyle::with_template("{msg} [{bar:30}] {percent}% ({elapsed})")
                .expect("the template is valid")
                .progress_chars("=> "),
        );
        TerminalProgress {
            bar,
            started: Instant::now(),
            interactive: std::io::stdout().is_terminal(),
            visible: false,
        }
    }

    fn show_when_slow(&mut self) {
        if self.interactive && !self.visible && self.started.elapsed() > SHOW_AFTER {
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
            self.visible = true;
        }
    }
}

impl Progress for TerminalProgress {
    fn begin(&mut self, stage: &str, total: u64) {
        self.bar.set_message(stage.to_owned());
        self.bar.set_length(total);
        self.bar.set_position(0);
        self.show_when_slow();
    }

    fn advance(&mut self, steps: u64) {
        self.bar.inc(steps);
        self.show_when_slow();
    }
}

impl Drop for TerminalProgress {
    fn drop(&mut self) {
        self.bar.finish_and_clear();
    }
}
