//! The default desired motion: a small circle about the tip's start pose, reachable
//! without leaving the joint limits or nearing a singularity.

use super::follow_path::{PathLimits, follow_path};
use super::ready_pose::Conditioning;
use crate::control::trajectory::{Shape, Trajectory};
use crate::kinematics::TaskSpace;
use crate::model::Robot;
use crate::workspace::Workspace;

/// Radii tried, largest first (m).
pub const RADII: [f64; 4] = [0.05, 0.025, 0.0125, 0.00625];
/// One revolution takes this long, and the radius grows over the first one (s).
pub const PERIOD: f64 = 4.0;
/// Points of the circle checked, each solved from the one before.
const CIRCLE_POINTS: usize = 72;
/// Every joint stays this fraction of its range away from its limits.
const LIMIT_MARGIN: f64 = 0.02;
/// The conditioning may not fall below this fraction of its value at q0.
const CONDITIONING_DROP: f64 = 0.3;

/// The circle of radius `radius` in the plane of the first two task coordinates about
/// x0, its radius grown over the first revolution.
pub fn circle(x0: &[f64], radius: f64) -> Trajectory {
    Trajectory {
        shape: Shape::Circle {
            radius,
            period: PERIOD,
            axes: [0, 1],
            ramp: PERIOD,
        },
        t_start: 0.0,
        x0: x0.to_vec(),
        x1: x0.to_vec(),
    }
}

/// The largest circle of [`RADII`] about x(q0) that the arm follows from q0 within its
/// limits and away from singularities, and the configurations along it (q0 first).
/// The error says why the smallest circle failed.
pub fn start_circle(
    robot: &Robot,
    task: TaskSpace,
    ws: &mut Workspace,
    q0: &[f64],
) -> Result<(Trajectory, Vec<Vec<f64>>), String> {
    let mut conditioning = Conditioning::new(robot, task);
    let start = conditioning
        .at(robot, ws, q0)
        .ok_or("the start pose is within 60 degrees of pitch = +-90 degrees (roll-pitch-yaw singularity)")?;
    let x0 = conditioning.x().to_vec();
    let mut last_failure = String::new();
    for radius in RADII {
        let trajectory = circle(&x0, radius);
        // The ring of full radius, which the ramp's spiral stays inside.
        let ramp = trajectory.duration() - PERIOD;
        let times: Vec<f64> = (0..=CIRCLE_POINTS)
            .map(|k| ramp + PERIOD * k as f64 / CIRCLE_POINTS as f64)
            .collect();
        let limits = PathLimits {
            limit_margin: LIMIT_MARGIN,
            least_conditioning: CONDITIONING_DROP * start,
        };
        let phase = |t: f64| format!("at phase {:.0} degrees", 360.0 * (t - ramp) / PERIOD);
        match follow_path(
            robot,
            ws,
            &trajectory,
            &times,
            &phase,
            q0,
            &mut conditioning,
            limits,
        ) {
            Ok(mut samples) => {
                samples.insert(0, q0.to_vec());
                return Ok((trajectory, samples));
            }
            Err(reason) => last_failure = format!("a circle of radius {radius} m about x(q0): {reason}"),
        }
    }
    Err(last_failure)
}
