//! `robofmu inspect`: the model at one state as JSON, or a human summary.

use super::{Numbers, RobotArgs, USAGE_ERROR, fail, parse_vector};
use nalgebra::Vector3;
use robofmu::Robot;
use robofmu::design::inspect;
use robofmu::kinematics::TaskSpace;
use std::process::ExitCode;

/// Print the robot model at a state as one JSON object (with --q), or a summary
/// of the chain (without).
///
/// JSON keys: joints, locked_joints, dof, armature (the drive trains' G^2 Jm, on M's
/// diagonal), M, C, g, rnea (tau for q, qd, qdd), aba (qdd for q, qd, tau),
/// friction (the drive trains' tau_f at qd, which rnea and aba leave out, as
/// Pinocchio does), tip_pose (4x4, base frame), J (6 x n geometric Jacobian at the
/// tip, base-frame axes), x, J_task, Jdot_qd (task space). Matrices are arrays of
/// rows. Units SI: rad, m, N m, N.
#[derive(clap::Args, Debug)]
pub struct InspectArgs {
    #[command(flatten)]
    robot: RobotArgs,
    /// Task space for x, J_task and Jdot_qd.
    #[arg(long, default_value = "pose", value_parser = TaskSpace::NAMES)]
    task: String,
    /// Joint positions, comma-separated, base to tip (rad or m).
    #[arg(long, value_name = "V1,..,VN", value_parser = parse_vector, allow_hyphen_values = true)]
    q: Option<Numbers>,
    /// Joint velocities [default: 0].
    #[arg(long, value_name = "V1,..,VN", value_parser = parse_vector, allow_hyphen_values = true)]
    qd: Option<Numbers>,
    /// Joint accelerations for rnea [default: 0].
    #[arg(long, value_name = "V1,..,VN", value_parser = parse_vector, allow_hyphen_values = true)]
    qdd: Option<Numbers>,
    /// Joint torques/forces for aba [default: 0].
    #[arg(long, value_name = "V1,..,VN", value_parser = parse_vector, allow_hyphen_values = true)]
    tau: Option<Numbers>,
    /// Gravity vector in the base frame (m/s^2).
    #[arg(long, value_name = "GX,GY,GZ", value_parser = parse_vector, allow_hyphen_values = true, default_value = "0,0,-9.81")]
    gravity: Numbers,
}

pub fn run(args: &InspectArgs) -> ExitCode {
    let (mut robot, drives) = match args.robot.load_for_inspection() {
        Ok(loaded) => (loaded.robot, loaded.drives),
        Err(message) => return fail(message, 1),
    };
    let [gx, gy, gz] = args.gravity.0[..] else {
        return fail(
            format!(
                "--gravity has {} entries; it needs 3 (gx,gy,gz)",
                args.gravity.0.len()
            ),
            USAGE_ERROR,
        );
    };
    robot.gravity = Vector3::new(gx, gy, gz);
    let Some(q) = &args.q else {
        if args.qd.is_some() || args.qdd.is_some() || args.tau.is_some() {
            return fail("--qd, --qdd and --tau need --q", USAGE_ERROR);
        }
        print!("{}", summary(&robot, &drives));
        return ExitCode::SUCCESS;
    };
    let zeros = vec![0.0; robot.dof()];
    let mut vectors = [
        ("--q", &q.0[..]),
        ("--qd", or_zeros(&args.qd, &zeros)),
        ("--qdd", or_zeros(&args.qdd, &zeros)),
        ("--tau", or_zeros(&args.tau, &zeros)),
    ];
    for (flag, v) in &mut vectors {
        if let Err(e) = robot.check_len(flag, v) {
            return fail(e, USAGE_ERROR);
        }
    }
    let [(_, q), (_, qd), (_, qdd), (_, tau)] = vectors;
    let task: TaskSpace = args.task.parse().expect("clap checked the task name");
    print_state(&robot, task, q, qd, qdd, tau)
}

fn or_zeros<'a>(given: &'a Option<Numbers>, zeros: &'a [f64]) -> &'a [f64] {
    given.as_ref().map_or(zeros, |n| &n.0)
}

fn print_state(robot: &Robot, task: TaskSpace, q: &[f64], qd: &[f64], qdd: &[f64], tau: &[f64]) -> ExitCode {
    let inspection = inspect(robot, task, q, qd, qdd, tau);
    if let Some(singular) = &inspection.singular {
        eprintln!("robofmu: warning: {singular}");
    }
    println!("{}", inspection.json);
    ExitCode::SUCCESS
}

fn summary(robot: &Robot, drives: &str) -> String {
    use std::fmt::Write;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "robot {}: {} DoF chain from '{}' to '{}'",
        robot.name,
        robot.dof(),
        robot.root_link,
        robot.tip_link
    );
    let _ = writeln!(
        out,
        "  {:<3} {:<24} {:<10} {:>22} {:>10}",
        "#", "joint", "type", "limits", "velocity"
    );
    for (i, joint) in robot.joints.iter().enumerate() {
        let l = &joint.limits;
        let unit = if joint.kind.is_prismatic() { "m" } else { "rad" };
        let limits = if l.has_position_limits() {
            format!("[{:.4}, {:.4}] {unit}", l.lower, l.upper)
        } else {
            "none".into()
        };
        let _ = writeln!(
            out,
            "  {:<3} {:<24} {:<10} {:>22} {:>10}",
            i + 1,
            joint.name,
            joint.kind.name(),
            limits,
            fmt_limit(l.velocity)
        );
    }
    let _ = writeln!(out, "drive trains at the joint (SI, rad-based), from {drives}:");
    let _ = writeln!(
        out,
        "  {:<3} {:<24} {:>9} {:>11} {:>10} {:>10} {:>10} {:>10}",
        "#", "joint", "gear", "armature", "viscous", "coulomb", "width", "tau_max"
    );
    for (i, joint) in robot.joints.iter().enumerate() {
        let d = &joint.drive;
        let _ = writeln!(
            out,
            "  {:<3} {:<24} {:>9} {:>11.5} {:>10.4} {:>10.4} {:>10} {:>10}",
            i + 1,
            joint.name,
            d.gear_ratio,
            d.armature,
            d.viscous,
            d.coulomb,
            d.coulomb_width,
            fmt_limit(d.torque_limit)
        );
    }
    let _ = writeln!(out, "total moving mass: {:.4} kg", robot.total_mass());
    if robot.locked_joints.is_empty() {
        let _ = writeln!(out, "locked joints: none");
    } else {
        let _ = writeln!(
            out,
            "locked joints (held at 0, carried as rigid payload): {}",
            robot.locked_joints.join(", ")
        );
    }
    let _ = writeln!(
        out,
        "gravity: [{}, {}, {}] m/s^2",
        robot.gravity.x, robot.gravity.y, robot.gravity.z
    );
    out
}

/// urdf-rs reads an absent effort/velocity limit as 0 (URDF < 1.2) or infinity.
fn fmt_limit(v: f64) -> String {
    if v == 0.0 || v.is_infinite() {
        "none".into()
    } else {
        format!("{v}")
    }
}
