//! `robofmu animate`: the 3D replay of a run's CSV as one HTML page.

use super::{RobotArgs, USAGE_ERROR, fail};
use robofmu::kinematics::TaskSpace;
use robofmu::replay::{FRAME_RATE, Replay, ReplayRequest, RunTable, replay};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Write a 3D replay of a run as one HTML file that opens offline in any browser: the
/// robot moving along the run's joint positions, the desired and the actual tip path,
/// the tip error and the torques (against +-tau_max) in a plot that seeks the replay
/// when clicked; play, pause, scrub, speed 0.1x to 10x; joints near a limit and
/// saturated torques coloured.
///
/// RESULT.csv is a CSV with a header row (`robofmu simulate --csv`, `scripts/cosim.py
/// --csv`, or any master's): the column `time` (else the first), the joint positions as
/// q[1] .. q[n] with or without a component prefix (e.g. Manipulator.q[1]; the first
/// prefix with all n), else as the joints' names (joint_1, or Manipulator.joint_1),
/// else as --q-columns names them; the torques as tau[1] .. tau[n] and the desired task
/// coordinates as xd[1] .. xd[m] (m of --task) in the same way, when present. The tip
/// path is the forward kinematics of q. At most 60 frames per second of simulated time
/// are kept. Meshes (STL, COLLADA, OBJ) are found as `package://PKG/...` in a folder
/// named PKG above the URDF or in DIR/PKG for --mesh-path DIR and ROS_PACKAGE_PATH, and
/// relative paths beside the URDF; over 150000 triangles in all they are simplified.
#[derive(clap::Args, Debug)]
pub struct AnimateArgs {
    /// The run's CSV.
    result: PathBuf,
    #[command(flatten)]
    robot: RobotArgs,
    /// The task whose xd columns give the desired tip path.
    #[arg(long, default_value = "pose", value_parser = TaskSpace::NAMES)]
    task: String,
    /// The joint position columns, base to tip, comma-separated (e.g.
    /// Plant.theta1,Plant.theta2) [default: found by name, see above].
    #[arg(long, value_name = "C1,..,CN", value_delimiter = ',')]
    q_columns: Option<Vec<String>>,
    /// A folder to find meshes in: `package://PKG/...` in DIR/PKG, relative paths in DIR
    /// (repeatable; after the URDF's own folder, before ROS_PACKAGE_PATH).
    #[arg(long, value_name = "DIR")]
    mesh_path: Vec<PathBuf>,
    /// The page to write.
    #[arg(short, long, value_name = "RUN.html")]
    out: PathBuf,
}

pub fn run(args: &AnimateArgs) -> ExitCode {
    let loaded = match args.robot.load_for_inspection() {
        Ok(loaded) => loaded,
        Err(message) => return fail(message, 1),
    };
    let table = match RunTable::from_csv(&args.result) {
        Ok(table) => table,
        Err(message) => return fail(message, 1),
    };
    let request = ReplayRequest {
        title: format!("{} ({})", loaded.robot.name, file_name(&args.result)),
        robot: &loaded.robot,
        urdf_text: &loaded.urdf_text,
        urdf_folder: args.robot.robot.as_deref().and_then(Path::parent),
        mesh_folders: &args.mesh_path,
        task: Some(args.task.parse().expect("clap checked the task")),
        q_columns: args.q_columns.as_deref(),
    };
    match replay(&table, &request) {
        Ok(replay) => write_page(&replay, &args.out),
        Err(message) => fail(format!("{}: {message}", args.result.display()), USAGE_ERROR),
    }
}

fn file_name(path: &Path) -> String {
    path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    )
}

/// Writes the page and says what it holds.
pub fn write_page(replay: &Replay, out: &Path) -> ExitCode {
    for message in &replay.messages {
        eprintln!("robofmu: note: {message}");
    }
    if let Err(e) = std::fs::write(out, &replay.html) {
        return fail(format!("cannot write {}: {e}", out.display()), 1);
    }
    println!(
        "wrote {} ({} frames at most {FRAME_RATE} per second, {:.1} MB)",
        out.display(),
        replay.frames,
        replay.html.len() as f64 / 1e6
    );
    ExitCode::SUCCESS
}
