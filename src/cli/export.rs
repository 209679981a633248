//! `robofmu export`: the co-simulation units of a robot as FMI 2.0 and FMI 3.0 FMUs,
//! and the closed loops they make as SSP systems.

use super::{Numbers, RobotArgs, USAGE_ERROR, fail, parse_vector, refuse};
use robofmu::Robot;
use robofmu::contract::DEFAULT_STEP_SIZE;
use robofmu::control::trajectory::Shape;
use robofmu::control::trajectory_table::TableEnd;
use robofmu::defaults::{PERIOD, StepLimits};
use robofmu::design::{ExportPlan, ExportRequest, LoopSource, vector};
use robofmu::fmus::RK4_FRICTION_MARGIN;
use robofmu::kinematics::TaskSpace;
use robofmu::package::{
    FmiVersion, PlatformLibrary, built_libraries, default_platforms_folder, export_platform, linux_library,
    platform_library,
};
use std::path::PathBuf;
use std::process::ExitCode;

/// Write the units <NAME>_Rmrc, _PiDrive, _Manipulator, _DrivenManipulator (the plant
/// with its PI drive inside, for drive gains past the co-simulation step limit) and
/// _Trajectory as FMI 2.0 Co-Simulation FMUs (linux64, and win64 and darwin64 where
/// scripts/build-platforms built them: see --platforms), and the closed loops they make
/// as SSP 1.0 systems: <NAME>_System.ssp (Trajectory, Rmrc, PiDrive, Manipulator) and
/// <NAME>_DrivenSystem.ssp (Trajectory, Rmrc, DrivenManipulator). The same units as
/// FMI 3.0 FMUs (x86_64-linux, vectors as arrays) are <NAME>_Rmrc_fmi3.fmu, ... beside
/// them, in <NAME>_System_fmi3.ssp and <NAME>_DrivenSystem_fmi3.ssp (see --fmi).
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
    /// win64=robofmu.dll, darwin64=librobofmu.dylib, aarch64-darwin=librobofmu.dylib (FMI
    /// 3.0 FMUs only; linux64=FILE replaces --library); it replaces the one --platforms
    /// has for that platform. Checked to be a library of that platform exporting every
    /// function of the versions --fmi writes (the 34 fmi2 Co-Simulation functions, the 75
    /// of fmi3Functions.h) and, on Windows, importing system DLLs only (repeatable).
    #[arg(long, value_name = "PLATFORM=FILE")]
    binary: Vec<String>,
    /// The libraries for Windows and macOS that scripts/build-platforms built, each checked
    /// as --binary's, into every FMU: DIR/x86_64-windows/robofmu.dll,
    /// DIR/x86_64-darwin/librobofmu.dylib, DIR/aarch64-darwin/librobofmu.dylib, those
    /// there [default: target/platforms for target/release/robofmu, i.e. the folder
    /// `platforms` beside the program's, when it exists].
    #[arg(long, value_name = "DIR")]
    platforms: Option<PathBuf>,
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
    /// of the circle; a table's duration and 1 s, or two passes of a repeated table].
    #[arg(long, value_name = "T")]
    stop: Option<f64>,
    /// Follow this table instead of the circle: a CSV file with a header row
    /// `time,<task coordinates>` (e.g. time,x,y,z,roll,pitch,yaw for pose) or
    /// `time,q1,..,qn` (joint positions, or the joints' names, turned into task
    /// coordinates by the forward kinematics), one row per sample, time strictly
    /// increasing. A cubic spline through the samples (zero velocity at both ends) is
    /// xd; the arm starts on the first sample (--q0 seeds its inverse kinematics).
    #[arg(long, value_name = "FILE", conflicts_with = "params")]
    trajectory_table: Option<PathBuf>,
    /// After the table's last sample: hold it, or repeat the table (its last row must
    /// equal its first; the spline is then periodic).
    #[arg(long, value_name = "END", default_value = "hold", value_parser = ["hold", "repeat"], requires = "trajectory_table")]
    table_end: String,
    /// The robofmu shared library to package [default: librobofmu.so next to this program].
    #[arg(long, value_name = "FILE")]
    library: Option<PathBuf>,
    /// The FMI versions to write: 2 (NAME_Rmrc.fmu, ..., NAME_System.ssp), 3
    /// (NAME_Rmrc_fmi3.fmu, ..., NAME_System_fmi3.ssp) or both, side by side in --out;
    /// the units of both are the same, with the same numbers.
    #[arg(long, value_name = "VERSION", default_value = "both", value_parser = ["2", "3", "both"])]
    fmi: String,
}

pub fn run(args: &ExportArgs) -> ExitCode {
    let loaded = match args.robot.load() {
        Ok(loaded) => loaded,
        Err(message) => return fail(message, 1),
    };
    let request = ExportRequest {
        task: args.task.parse().expect("clap checked the task name"),
        name: args.name.as_deref(),
        q0: args.q0.as_ref().map(|q| &q.0[..]),
        design: args.params.as_deref(),
        step: args.step,
        stop: args.stop,
        table: args
            .trajectory_table
            .as_deref()
            .map(|path| (path, args.table_end.parse().expect("clap checked the table end"))),
    };
    let plan = match ExportPlan::new(&loaded, &request) {
        Ok(plan) => plan,
        Err(e) => return refuse(e),
    };
    let versions = FmiVersion::parse_selection(&args.fmi).expect("clap checked the FMI version");
    let libraries = match platform_libraries(args, &versions) {
        Ok(libraries) => libraries,
        Err((message, code)) => return fail(message, code),
    };
    println!("drive trains: {}", loaded.drives);
    print!("{}", describe_loop(&loaded.robot, &plan));
    match plan
        .closed_loop(&loaded, args.force, &versions)
        .write(&libraries, &args.out)
    {
        Ok(written) => {
            for line in written {
                println!("{line}");
            }
            ExitCode::SUCCESS
        }
        Err(message) => fail(message, 1),
    }
}

/// The libraries every FMU carries: robofmu's linux64 library (--library, or the one next
/// to this program) unless `--binary linux64=FILE` replaces it, those of --platforms, and
/// each `--binary` in place of --platforms' for its platform, read and checked. Prints
/// where each comes from.
fn platform_libraries(
    args: &ExportArgs,
    versions: &[FmiVersion],
) -> Result<Vec<PlatformLibrary>, (String, u8)> {
    let mut given = Vec::new();
    for binary in &args.binary {
        let (name, file) = binary.split_once('=').ok_or_else(|| {
            (
                format!("--binary {binary}: expected PLATFORM=FILE, e.g. win64=robofmu.dll"),
                USAGE_ERROR,
            )
        })?;
        let platform = export_platform(name).map_err(|e| (format!("--binary {binary}: {e}"), USAGE_ERROR))?;
        if given.iter().any(|(p, _, _)| *p == platform) {
            return Err((format!("--binary {binary}: {name} is given twice"), USAGE_ERROR));
        }
        given.push((platform, PathBuf::from(file), format!("--binary {binary}")));
    }
    let folder = match &args.platforms {
        Some(folder) if !folder.is_dir() => {
            return Err((
                format!(
                    "--platforms {}: no such folder (scripts/build-platforms makes target/platforms)",
                    folder.display()
                ),
                1,
            ));
        }
        Some(folder) => Some(folder.clone()),
        None => default_platforms_folder().filter(|folder| folder.is_dir()),
    };
    let built = folder.as_deref().map(built_libraries).unwrap_or_default();
    for (platform, file) in built {
        if !given.iter().any(|(p, _, _)| *p == platform) {
            let source = format!("--platforms {}", file.display());
            given.push((platform, file, source));
        }
    }
    let mut libraries = Vec::new();
    if !given.iter().any(|(p, _, _)| p.fmi2 == Some("linux64")) {
        libraries.push(linux_library(args.library.as_deref()).map_err(|e| (e, 1))?);
    }
    for (platform, file, source) in given {
        let library =
            platform_library(platform, &file, versions).map_err(|e| (format!("{source}: {e}"), 1))?;
        println!("{} library: {}", platform.name(), file.display());
        libraries.push(library);
    }
    Ok(libraries)
}

/// What the loop starts from and how it is tuned, for the user to read.
fn describe_loop(robot: &Robot, plan: &ExportPlan) -> String {
    use std::fmt::Write;
    let (task, step) = (plan.task, plan.step);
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
    let parameters = plan.source.parameters();
    let _ = writeln!(out, "q0 = {}", vector(&parameters.q0));
    let substep = plan.friction_substep;
    if substep < 1e-3 {
        let _ = writeln!(
            out,
            "  note: the friction is stiff against the joints' inertia (lambda_max(M^-1 D_f) = {:.3e} 1/s at q0): RK4 would need {} substeps per 1 ms, so the Manipulator takes it implicitly (error-controlled ROS2 steps with the friction's damping in W, as the DrivenManipulator does): both systems run at a similar cost",
            RK4_FRICTION_MARGIN / substep,
            (1e-3 / substep).ceil()
        );
    }
    let _ = writeln!(out, "x0 = x(q0) = {}", vector(&parameters.trajectory.x0));
    match &plan.source {
        LoopSource::Defaults(d) => {
            let table = matches!(d.parameters.trajectory.shape, Shape::Table(_));
            let _ = writeln!(
                out,
                "  {} (task Jacobian conditioning {:.3})",
                match (table, d.chosen) {
                    (true, _) =>
                        "on the table's first sample, by inverse kinematics from --q0, the table's first joint row or a ready pose",
                    (false, true) => "chosen inside the joint limits, away from singularities",
                    (false, false) => "as given",
                },
                d.conditioning
            );
            let _ = match &d.parameters.trajectory.shape {
                Shape::Table(table) => writeln!(
                    out,
                    "trajectory: the table's {} samples over {} s, a cubic spline from x0 (its first sample), {} at the end",
                    table.spline().knots().len(),
                    table.duration(),
                    match table.end() {
                        TableEnd::Hold => "held",
                        TableEnd::Repeat => "repeated",
                    }
                ),
                _ => writeln!(
                    out,
                    "trajectory: circle of radius {} m in the plane of task coordinates 1, 2 about x0, period {PERIOD} s, its radius grown over the first turn",
                    d.radius
                ),
            };
            let drive = &d.drive;
            let gains = &d.parameters.drive;
            let alphas: Vec<f64> = robot
                .joints
                .iter()
                .enumerate()
                .map(|(i, joint)| gains.ki[i] / (gains.kp[i] + joint.drive.viscous))
                .collect();
            let (slowest, fastest) = alphas
                .iter()
                .fold((f64::INFINITY, 0.0f64), |(a, b), x| (a.min(*x), b.max(*x)));
            let _ = writeln!(
                out,
                "drive: Kp_i = {} rad/s * max M_ii + viscous_i / 2 (slowest velocity mode {:.1} rad/s); task gain K = {} 1/s",
                drive.bandwidth, drive.slowest_mode, drive.task_gain
            );
            let _ = writeln!(
                out,
                "  integral: Ki_i = alpha_i (Kp_i + viscous_i), alpha_i = min((Kp_i + viscous_i) / max M_ii, 0.4 / h) = {slowest:.4}..{fastest:.4} 1/s: friction and gravity changes are absorbed within about 1 / alpha_i"
            );
            print_step_limits(&mut out, &plan.step_limits, step);
            let turn_rate = std::f64::consts::TAU / PERIOD;
            if !table && drive.slowest_mode < 10.0 * turn_rate {
                let _ = writeln!(
                    out,
                    "  warning: the slowest velocity mode ({:.1} rad/s) is within 10x of the circle's {turn_rate:.2} rad/s: the arm's inertia is so unevenly coupled that, inside the step limit at h = {step} s, the loop lags the circle; a smaller --step raises every gain as 1/h",
                    drive.slowest_mode
                );
            }
        }
        LoopSource::Design(design) => {
            let _ = writeln!(out, "design for {}", design.target);
            print_step_limits(&mut out, &plan.step_limits, step);
            if step >= plan.step_limits.gauss_seidel {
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
