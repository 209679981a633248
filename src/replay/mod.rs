//! The 3D replay of a run (`robofmu animate`, `simulate --animate`): the robot moving
//! along its joint positions, the desired and the actual tip path, the tip error and
//! the torques, in one self-contained HTML page.

mod mesh_files;
mod mesh_parts;
mod page;
mod run_table;

pub use mesh_parts::TRIANGLE_BUDGET;
pub use run_table::{FRAME_RATE, RunTable};

use crate::kinematics::TaskSpace;
use crate::kinematics::forward_kinematics;
use crate::model::Robot;
use crate::workspace::Workspace;
use mesh_parts::{EncodedPart, MeshPart, fit_budget, load_parts};
use page::{JointInfo, Payload, render};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// What a replay shows, besides the run's table.
pub struct ReplayRequest<'a> {
    pub title: String,
    /// The robot with its drive trains (torque limits), and the URDF text it came from.
    pub robot: &'a Robot,
    pub urdf_text: &'a str,
    /// The URDF's folder, where its relative and `package://` meshes are looked for first.
    pub urdf_folder: Option<&'a Path>,
    /// More folders to find meshes in (`package://PKG/...` in `DIR/PKG`).
    pub mesh_folders: &'a [PathBuf],
    /// The task whose `xd` columns give the desired tip path (None: not drawn).
    pub task: Option<TaskSpace>,
    /// The joint position columns, in joint order (None: found by name).
    pub q_columns: Option<&'a [String]>,
}

/// A written replay: the page and what the user should know of it.
pub struct Replay {
    pub html: String,
    pub frames: usize,
    pub messages: Vec<String>,
}

/// The replay page of the run `table`.
pub fn replay(table: &RunTable, request: &ReplayRequest) -> Result<Replay, String> {
    let robot = request.robot;
    let n = robot.dof();
    let joint_names: Vec<&str> = robot.joints.iter().map(|j| j.name.as_str()).collect();
    let q_columns = match request.q_columns {
        Some(names) if names.len() != n => {
            return Err(format!(
                "--q-columns names {} columns; the chain has {n} joints ({})",
                names.len(),
                joint_names.join(", ")
            ));
        }
        Some(names) => table.named(names)?,
        None => table.vector("q", n, &joint_names).ok_or_else(|| {
            format!(
                "no joint position columns: expected q[1] .. q[{n}] (with or without a component prefix, e.g. Manipulator.q[1]), or the joints' names ({}); name them with --q-columns. The columns are {}",
                joint_names.join(", "),
                table.shown_columns()
            )
        })?,
    };
    let frames = table.frames();
    let time_column = table.time_column();
    let row =
        |r: usize, columns: &[usize]| -> Vec<f64> { columns.iter().map(|&c| table.value(r, c)).collect() };
    let mut ws = Workspace::new(robot);
    let mut q = Vec::with_capacity(frames.len());
    let mut tip_actual = Vec::with_capacity(frames.len());
    for &r in &frames {
        let qr = row(r, &q_columns);
        if let Some(k) = qr.iter().position(|v| !v.is_finite()) {
            let t = table.value(r, time_column);
            return Err(format!(
                "the joint position {} is {} at t = {t} s",
                joint_names[k], qr[k]
            ));
        }
        forward_kinematics(robot, &mut ws, &qr);
        tip_actual.push(ws.tip_placement.translation.map(|v| v as f32).into());
        q.push(qr.iter().map(|&v| v as f32).collect());
    }
    let desired = request.task.and_then(|task| {
        let rows = task.position_rows();
        let columns = table.vector("xd", task.dim(), &[])?;
        Some(
            frames
                .iter()
                .zip(&tip_actual)
                .map(|(&r, actual): (&usize, &[f32; 3])| {
                    // A planar task leaves the tip's other coordinate where it is.
                    let mut point = *actual;
                    for (j, &axis) in rows.iter().enumerate() {
                        point[axis] = table.value(r, columns[j]) as f32;
                    }
                    point
                })
                .collect::<Vec<[f32; 3]>>(),
        )
    });
    let tip_error = desired.as_ref().map(|desired| {
        desired
            .iter()
            .zip(&tip_actual)
            .map(|(d, a)| ((d[0] - a[0]).powi(2) + (d[1] - a[1]).powi(2) + (d[2] - a[2]).powi(2)).sqrt())
            .collect()
    });
    let tau = table.vector("tau", n, &[]).map(|columns| {
        frames
            .iter()
            .map(|&r| row(r, &columns).iter().map(|&v| v as f32).collect())
            .collect()
    });
    let (meshes, messages) = meshes(request)?;
    let payload = Payload {
        format: 1,
        title: request.title.clone(),
        robot: robot.name.clone(),
        urdf: request.urdf_text.to_owned(),
        base: robot.root_link.clone(),
        tip: robot.tip_link.clone(),
        meshes,
        joints: robot
            .joints
            .iter()
            .map(|j| JointInfo {
                name: j.name.clone(),
                lower: j.limits.has_position_limits().then_some(j.limits.lower),
                upper: j.limits.has_position_limits().then_some(j.limits.upper),
                tau_max: Some(j.drive.torque_limit).filter(|t| t.is_finite()),
            })
            .collect(),
        time: frames.iter().map(|&r| table.value(r, time_column)).collect(),
        q,
        tip_actual,
        tip_desired: desired,
        tip_error,
        tau,
        messages: messages.clone(),
    };
    Ok(Replay {
        html: render(&payload),
        frames: frames.len(),
        messages,
    })
}

/// The page's meshes, by the URDF's filename.
type Meshes = BTreeMap<String, Vec<EncodedPart>>;

/// Every visual mesh that can be found, fitted to the page's budget, and what was
/// missing or simplified.
fn meshes(request: &ReplayRequest) -> Result<(Meshes, Vec<String>), String> {
    let search = mesh_files::search_folders(request.mesh_folders);
    let mut messages = Vec::new();
    let mut loaded: Vec<(String, Vec<MeshPart>)> = Vec::new();
    for name in mesh_files::visual_meshes(request.urdf_text)? {
        match mesh_files::resolve(&name, request.urdf_folder, &search) {
            Some(path) => loaded.push((name, load_parts(&path)?)),
            None => messages.push(format!(
                "mesh {name} not found (beside the URDF, in a folder above it named as its package, or in --mesh-path and ROS_PACKAGE_PATH); its link is drawn without it"
            )),
        }
    }
    let mut parts: Vec<&mut MeshPart> = loaded
        .iter_mut()
        .flat_map(|(_, parts)| parts.iter_mut())
        .collect();
    if let Some((before, after)) = fit_budget(&mut parts, TRIANGLE_BUDGET) {
        messages.push(format!(
            "the meshes hold {before} triangles, more than the page's {TRIANGLE_BUDGET}: simplified to {after} (meshoptimizer)"
        ));
    }
    let encoded = loaded
        .iter()
        .map(|(name, parts)| (name.clone(), parts.iter().map(EncodedPart::from).collect()))
        .collect();
    Ok((encoded, messages))
}

/// The robot and task of a run's robofmu plant, from its resources.
pub fn robot_of_run(resources: &crate::master::RobotResources) -> Result<(Robot, TaskSpace), String> {
    let checked = crate::contract::CheckedResources::read(&resources.settings, &resources.urdf)
        .map_err(|e| format!("the plant's {e}"))?;
    let task = checked.settings.task.parse()?;
    Ok((checked.robot, task))
}
