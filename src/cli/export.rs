//! `robofmu export`: the co-simulation units of a robot as FMI 2.0 FMUs, and the
//! closed loops they make as SSP systems.

use super::{LoadedRobot, Numbers, RobotArgs, USAGE_ERROR, fail, parse_vector};
use robofmu::Robot;
use robofmu::contract::LoopParameters;
use robofmu::contract::{DEFAULT_STEP_SIZE, UnitKind};
use robofmu::contract::{DesignFile, DesignTarget, Guarantee};
use robofmu::contract::{ExportSettings, identifier};
use robofmu::defaults::{LoopDefaults, PERIOD, StepLimits, loop_defaults};
use robofmu::fmus::{RK4_FRICTION_MARGIN, describe, friction_substep};
use robofmu::kinematics::TaskSpace;
use robofmu::package::{
    FmuArchive, PLATFORMS, PackagedUnit, Plant, PlatformLibrary, SystemSource, export_system,
    read_platform_binary, write_fmu,
};
use robofmu::workspace::Workspace;
use std::path::PathBuf;
use std::process::ExitCode;

/// Write the units <NAME>_Rmrc, _PiDrive, _Manipulator, _DrivenManipulator (the plant
/// with its PI drive inside, for drive gains past the co-simulation step limit) and
/// _Trajectory as FMI 2.0 Co-Simulation FMUs (linux64), and the closed loops they make
/// as SSP 1.0 systems: <NAME>_System.ssp (Trajectory, Rmrc, PiDrive, Manipulator) and
/// <NAME>_DrivenSystem.ssp (Trajectory, Rmrc, DrivenManipulator).
///
/// Every unit starts from the same state: q0 (given, or chosen inside the joint
/// limits and away from singularities), the trajectory a small circle about x(q0),
/// and default gains that track inside the co-simulation step limit at --step. With
/// --params, the units take a design from `robofmu tune --params-out` instead.
///
/// Without arguments: the embedded PUMA 560 with the pose task into fmus/.
#[derive(clap::Args, Debug)]
pub struct ExportArgs {
    #[command(flatten)]
    robot: RobotArgs,
    /// Task space of the controller and trajectory.
    #[arg(long, default_value = "pose", value_parser = TaskSpace::NAMES)]
    task: String,
    /// Folder to write the FMUs and systems to.
    #[arg(long, value_name = "DIR", default_value = "fmus")]
    out: PathBuf,
    /// Name of the export, a C identifier: the FMUs are NAME_Rmrc.fmu, ... and NAME_Rmrc
    /// is the Rmrc's modelIdentifier [default: the URDF's robot name made a C identifier,
    /// with the task appended unless it is pose, e.g. puma560_position].
    #[arg(long, value_name = "NAME")]
    name: Option<String>,
    /// A library built elsewhere for another platform folder of every FMU, e.g.
    /// win64=robofmu.dll, darwin64=librobofmu.dylib (linux64=FILE replaces --library);
    /// checked to be an x86-64 library of that platform exporting every fmi2
    /// Co-Simulation function (repeatable).
    #[arg(long, value_name = "PLATFORM=FILE")]
    binary: Vec<String>,
    /// Overwrite FMUs in --out that hold a different export under the same names (another
    /// robot, chain, task or setting); without it export refuses and writes nothing.
    #[arg(long)]
    force: bool,
    /// Start configuration, comma-separated, base to tip (rad or m) [default: chosen
    /// inside the joint limits, well conditioned for the task, and printed].
    #[arg(long, value_name = "V1,..,VN", value_parser = parse_vector, allow_hyphen_values = true, conflicts_with = "params")]
    q0: Option<Numbers>,
    /// A design from `robofmu tune --params-out`: its start state, gains and
    /// trajectory become every unit's start values and the systems' parameter files.
    #[arg(long, value_name = "FILE")]
    params: Option<PathBuf>,
    /// Communication step the systems run at and the default gains are chosen for (s).
    #[arg(long, value_name = "H", default_value_t = DEFAULT_STEP_SIZE)]
    step: f64,
    /// Stop time of the systems' default experiment [default: the ramp and two turns
    /// of the circle].
    #[arg(long, value_name = "T")]
    stop: Option<f64>,
    /// The robofmu shared library to package [default: librobofmu.so next to this program].
    #[arg(long, value_name = "FILE")]
    library: Option<PathBuf>,
}

/// The loop's parameters and where they came from.
enum Source {
    Defaults(Box<LoopDefaults>),
    Design(Box<DesignFile>),
}

pub fn run(args: &ExportArgs) -> ExitCode {
    let LoadedRobot {
        robot,
        urdf_text,
        drives,
    } = match args.robot.load_with_text() {
        Ok(loaded) => loaded,
        Err(message) => return fail(message, 1),
    };
    let task: TaskSpace = args.task.parse().expect("clap checked the task name");
    if !(args.step > 0.0 && args.step.is_finite()) {
        return fail(format!("--step {} must be a number > 0", args.step), USAGE_ERROR);
    }
    if let Some(stop) = args.stop
        && !(stop > 0.0 && stop.is_finite())
    {
        return fail(format!("--stop {stop} must be a number > 0"), USAGE_ERROR);
    }
    let name = match &args.name {
        Some(name) if *name != identifier(name) => {
            return fail(
                format!(
                    "--name '{name}' is not a C identifier (letters, digits and _, not starting with a digit), which FMI needs for the modelIdentifier NAME_Rmrc; use --name {}",
                    identifier(name)
                ),
                USAGE_ERROR,
            );
        }
        Some(name) => name.clone(),
        None => default_name(&robot.name, task),
    };
    let target = DesignTarget::of(&robot, &urdf_text, task);
    let source = match &args.params {
        Some(path) => match read_design(path, &robot, task, &target) {
            Ok(design) => Source::Design(Box::new(design)),
            Err(message) => return fail(message, 1),
        },
        None => {
            if let Some(q0) = &args.q0
                && let Err(e) = robot.check_len("--q0", &q0.0)
            {
                return fail(e, USAGE_ERROR);
            }
            match loop_defaults(&robot, task, args.q0.as_ref().map(|q| &q.0[..]), args.step) {
                Ok(defaults) => Source::Defaults(Box::new(defaults)),
                Err(e) => return fail(format!("{}: {e}", robot.name), 1),
            }
        }
    };
    let (parameters, guarantee): (&LoopParameters, Option<Guarantee>) = match &source {
        Source::Defaults(d) => (&d.parameters, None),
        Source::Design(d) => (&d.parameters, d.guarantee.clone()),
    };
    let libraries = match platform_libraries(args.library.as_deref(), &args.binary) {
        Ok(libraries) => libraries,
        Err((message, code)) => return fail(message, code),
    };

    println!("drive trains: {drives}");
    print!("{}", describe_loop(&robot, task, &source, args.step));
    let closed_loop = ClosedLoopExport {
        robot: &robot,
        urdf_text: &urdf_text,
        task,
        parameters,
        guarantee,
        name: &name,
        step: args.step,
        stop: args.stop.unwrap_or_else(|| default_stop_time(parameters)),
        force: args.force,
    };
    match closed_loop.write(&libraries, &args.out) {
        Ok(written) => {
            for line in written {
                println!("{line}");
            }
            ExitCode::SUCCESS
        }
        Err(message) => fail(message, 1),
    }
}

/// The robot's name as a C identifier, with the task when it is not the default pose: a
/// pose and a position export of one robot go into one folder side by side.
fn default_name(robot: &str, task: TaskSpace) -> String {
    match task {
        TaskSpace::Pose => identifier(robot),
        _ => identifier(&format!("{robot}_{task}")),
    }
}

/// The libraries every FMU carries: robofmu's linux64 library (`library`, or the one next
/// to this program) unless `--binary linux64=FILE` replaces it, and each `--binary`, read
/// and checked.
fn platform_libraries(
    library: Option<&std::path::Path>,
    binaries: &[String],
) -> Result<Vec<PlatformLibrary>, (String, u8)> {
    let mut libraries: Vec<PlatformLibrary> = Vec::new();
    for given in binaries {
        let (platform, file) = given.split_once('=').ok_or_else(|| {
            (
                format!("--binary {given}: expected PLATFORM=FILE, e.g. win64=robofmu.dll"),
                USAGE_ERROR,
            )
        })?;
        let &(platform, extension) = PLATFORMS.iter().find(|(p, _)| *p == platform).ok_or_else(|| {
            let names: Vec<&str> = PLATFORMS.iter().map(|(p, _)| *p).collect();
            (
                format!(
                    "--binary {given}: unknown platform '{platform}'; FMI 2.0's are {}",
                    names.join(", ")
                ),
                USAGE_ERROR,
            )
        })?;
        if libraries.iter().any(|l| l.platform == platform) {
            return Err((
                format!("--binary {given}: {platform} is given twice"),
                USAGE_ERROR,
            ));
        }
        let bytes =
            std::fs::read(file).map_err(|e| (format!("--binary {given}: cannot read {file}: {e}"), 1))?;
        let binary = read_platform_binary(platform, &bytes)
            .map_err(|e| (format!("--binary {given}: {file} is {e}"), 1))?;
        if !binary.missing.is_empty() {
            return Err((
                format!(
                    "--binary {given}: {file} does not export {}",
                    binary.missing.join(", ")
                ),
                1,
            ));
        }
        libraries.push(PlatformLibrary {
            platform,
            extension,
            bytes,
        });
    }
    if !libraries.iter().any(|l| l.platform == "linux64") {
        let bytes = read_library(library).map_err(|e| (e, 1))?;
        libraries.insert(
            0,
            PlatformLibrary {
                platform: "linux64",
                extension: "so",
                bytes,
            },
        );
    }
    Ok(libraries)
}

/// The bytes of the robofmu shared library every FMU carries: `library`, or
/// librobofmu.so next to this program.
pub fn read_library(library: Option<&std::path::Path>) -> Result<Vec<u8>, String> {
    let path = match library {
        Some(path) => path.to_owned(),
        None => std::env::current_exe()
            .map_err(|e| format!("cannot locate this program to find librobofmu.so: {e}"))?
            .with_file_name("librobofmu.so"),
    };
    std::fs::read(&path).map_err(|e| {
        format!(
            "cannot read the FMU library {}: {e}; build it with `cargo build --release` or pass --library",
            path.display()
        )
    })
}

/// One closed loop to write: every unit's FMU and the two systems.
pub struct ClosedLoopExport<'a> {
    pub robot: &'a Robot,
    pub urdf_text: &'a str,
    pub task: TaskSpace,
    pub parameters: &'a LoopParameters,
    pub guarantee: Option<Guarantee>,
    pub name: &'a str,
    pub step: f64,
    pub stop: f64,
    /// Overwrite FMUs of another export with the same names.
    pub force: bool,
}

impl ClosedLoopExport<'_> {
    /// Writes the FMUs and systems into `out`; returns a line per file written. Unless
    /// `force`, nothing is written when an FMU there holds another export.
    pub fn write(&self, libraries: &[PlatformLibrary], out: &std::path::Path) -> Result<Vec<String>, String> {
        let described = UnitKind::ALL
            .into_iter()
            .map(|unit| {
                let settings = ExportSettings::new(
                    unit,
                    self.name,
                    self.robot,
                    self.urdf_text,
                    self.task,
                    self.parameters.clone(),
                );
                let description = describe(&settings, self.robot, self.urdf_text)?;
                Ok((unit, settings, description))
            })
            .collect::<Result<Vec<_>, String>>()?;
        if !self.force {
            for (_, settings, description) in &described {
                let path = out.join(format!("{}.fmu", settings.model_identifier()));
                refuse_overwrite(&path, &description.guid)?;
            }
        }
        let mut written = Vec::new();
        let mut units = Vec::new();
        for (unit, settings, description) in described {
            let fmu = write_fmu(settings, description, self.urdf_text, libraries, out)?;
            written.push(format!("{}  {}", fmu.path.display(), fmu.guid));
            units.push(PackagedUnit {
                unit,
                path: fmu.path,
                table: fmu.table,
            });
        }
        let system = SystemSource {
            name: self.name,
            target: DesignTarget::of(self.robot, self.urdf_text, self.task),
            guarantee: self.guarantee.clone(),
            units: &units,
            step_size: self.step,
            stop_time: self.stop,
        };
        for plant in Plant::ALL {
            written.push(export_system(&system, plant, out)?.display().to_string());
        }
        Ok(written)
    }
}

/// Err when `path` holds an FMU other than the one with `guid` (a re-export of the same
/// unit has the same GUID and is overwritten).
fn refuse_overwrite(path: &std::path::Path, guid: &str) -> Result<(), String> {
    if !path.exists() {
        return Ok(());
    }
    let existing = FmuArchive::open(path)
        .and_then(|fmu| fmu.model_description())
        .map(|description| description.attribute("guid").unwrap_or_default().to_string());
    match existing {
        Ok(existing) if existing == guid => Ok(()),
        Ok(existing) => Err(format!(
            "{} exists and holds another export (GUID {existing}; this one is {guid}: another robot, chain, task or setting); export under another --name, or give --force to overwrite it",
            path.display()
        )),
        Err(e) => Err(format!(
            "{} exists and is not an FMU ({e}); move it away, or give --force to overwrite it",
            path.display()
        )),
    }
}

/// A design for this robot, chain and task.
fn read_design(
    path: &std::path::Path,
    robot: &Robot,
    task: TaskSpace,
    target: &DesignTarget,
) -> Result<DesignFile, String> {
    let at = |e: String| format!("{}: {e}", path.display());
    let text = std::fs::read_to_string(path).map_err(|e| at(format!("cannot read: {e}")))?;
    DesignFile::target_of(&text)
        .and_then(|designed| designed.check_matches(target, "this export"))
        .map_err(at)?;
    DesignFile::from_json(&text, robot.dof(), task.dim()).map_err(at)
}

/// The ramp and two turns of a circle, the move and one second for a quintic, 4 s
/// for a constant target.
pub fn default_stop_time(parameters: &LoopParameters) -> f64 {
    use robofmu::control::trajectory::Shape;
    let t = &parameters.trajectory;
    match t.shape {
        Shape::Circle { period, ramp, .. } => t.t_start + ramp + 2.0 * period,
        Shape::Quintic { duration } => t.t_start + duration + 1.0,
        Shape::Constant => t.t_start + PERIOD,
    }
}

fn vector(v: &[f64]) -> String {
    let items: Vec<String> = v.iter().map(|x| format!("{x:.4}")).collect();
    format!("[{}]", items.join(", "))
}

/// What the loop starts from and how it is tuned, for the user to read.
fn describe_loop(robot: &Robot, task: TaskSpace, source: &Source, step: f64) -> String {
    use std::fmt::Write;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "robot {}: {} DoF chain {} -> {}, task {task}",
        robot.name,
        robot.dof(),
        robot.root_link,
        robot.tip_link
    );
    if !robot.locked_joints.is_empty() {
        let _ = writeln!(
            out,
            "locked off-chain joints (held at 0, carried as payload): {}",
            robot.locked_joints.join(", ")
        );
    }
    let parameters = match source {
        Source::Defaults(d) => &d.parameters,
        Source::Design(d) => &d.parameters,
    };
    let _ = writeln!(out, "q0 = {}", vector(&parameters.q0));
    let substep = friction_substep(robot, &mut Workspace::new(robot), &parameters.q0);
    if substep < 1e-3 {
        let _ = writeln!(
            out,
            "  note: the friction is stiff against the joints' inertia (lambda_max(M^-1 D_f) = {:.3e} 1/s at q0): the Manipulator's RK4 takes substeps of at most {substep:.2e} s, {} per 1 ms; the DrivenManipulator takes the friction implicitly and needs none",
            RK4_FRICTION_MARGIN / substep,
            (1e-3 / substep).ceil()
        );
    }
    let _ = writeln!(out, "x0 = x(q0) = {}", vector(&parameters.trajectory.x0));
    match source {
        Source::Defaults(d) => {
            let _ = writeln!(
                out,
                "  {} (task Jacobian conditioning {:.3})",
                if d.chosen {
                    "chosen inside the joint limits, away from singularities"
                } else {
                    "as given"
                },
                d.conditioning
            );
            let _ = writeln!(
                out,
                "trajectory: circle of radius {} m in the plane of task coordinates 1, 2 about x0, period {PERIOD} s, its radius grown over the first turn",
                d.radius
            );
            let drive = &d.drive;
            let _ = writeln!(
                out,
                "drive: Kp_i = {} rad/s * max M_ii + viscous_i / 2, Ki_i = {:.3} 1/s * Kp_i (slowest velocity mode {:.1} rad/s); task gain K = {} 1/s",
                drive.bandwidth,
                d.parameters.drive.ki[0] / d.parameters.drive.kp[0],
                drive.slowest_mode,
                drive.task_gain
            );
            print_step_limits(&mut out, &drive.step_limits, step);
            let turn_rate = std::f64::consts::TAU / PERIOD;
            if drive.slowest_mode < 10.0 * turn_rate {
                let _ = writeln!(
                    out,
                    "  warning: the slowest velocity mode ({:.1} rad/s) is within 10x of the circle's {turn_rate:.2} rad/s: the arm's inertia is so unevenly coupled that, inside the step limit at h = {step} s, the loop lags the circle; a smaller --step raises every gain as 1/h",
                    drive.slowest_mode
                );
            }
        }
        Source::Design(design) => {
            let _ = writeln!(out, "design for {}", design.target);
            let mut ws = Workspace::new(robot);
            let kp_total: Vec<f64> = (0..robot.dof())
                .map(|i| design.parameters.drive.totals(i).0)
                .collect();
            let limits = StepLimits::of(robot, &mut ws, std::slice::from_ref(&parameters.q0), &kp_total);
            print_step_limits(&mut out, &limits, step);
            if step >= limits.gauss_seidel {
                let _ = writeln!(
                    out,
                    "  warning: at h = {step} s the separate PiDrive + Manipulator pair is unstable with these gains; run the DrivenSystem, whose plant integrates the drive inside"
                );
            }
        }
    }
    out
}

fn print_step_limits(out: &mut String, limits: &StepLimits, step: f64) {
    use std::fmt::Write;
    let _ = writeln!(
        out,
        "step limit of the separate PiDrive + Manipulator pair: h < {:.3e} s (Gauss-Seidel), h < {:.3e} s (Jacobi); the systems run at h = {step} s",
        limits.gauss_seidel, limits.jacobi
    );
}
