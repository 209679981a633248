//! The start of a table trajectory: the configuration on its first sample reached from
//! a seed, from which the arm follows the whole table inside its joint limits.

use super::follow_path::{PathLimits, follow_path};
use super::ready_pose::Conditioning;
use crate::control::trajectory::Trajectory;
use crate::model::Robot;
use crate::workspace::Workspace;

/// Points checked on each segment between two samples, besides the samples.
const POINTS_PER_SEGMENT: usize = 8;
/// The path may touch the joint limits but not cross them: the user chose it.
const TABLE_LIMITS: PathLimits = PathLimits {
    limit_margin: 0.0,
    least_conditioning: 1e-6,
};

/// The configurations along one pass of `trajectory` (a table), the start on its
/// first sample first, solved from `seed`. The error says where the path fails.
pub fn start_table(
    robot: &Robot,
    ws: &mut Workspace,
    trajectory: &Trajectory,
    knots: &[f64],
    seed: &[f64],
    conditioning: &mut Conditioning,
) -> Result<Vec<Vec<f64>>, String> {
    let mut times = vec![trajectory.t_start + knots[0]];
    for w in knots.windows(2) {
        times.extend(
            (1..=POINTS_PER_SEGMENT)
                .map(|k| trajectory.t_start + w[0] + (w[1] - w[0]) * k as f64 / POINTS_PER_SEGMENT as f64),
        );
    }
    let at = |t: f64| format!("at t = {t:.3} s of the table");
    follow_path(
        robot,
        ws,
        trajectory,
        &times,
        &at,
        seed,
        conditioning,
        TABLE_LIMITS,
    )
}
