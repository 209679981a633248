use super::jacobian;
use crate::model::Robot;
use crate::workspace::Workspace;
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use std::fmt;
use std::str::FromStr;

/// The task coordinates x = h(q) the outer loop controls.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TaskSpace {
    /// Tip position and roll-pitch-yaw, R = Rz(yaw) Ry(pitch) Rx(roll); m = 6.
    Pose,
    /// Tip position; m = 3.
    Position,
    /// Two tip position components (0 = x, 1 = y, 2 = z); m = 2.
    Planar([usize; 2]),
}

impl TaskSpace {
    pub const NAMES: [&'static str; 5] = ["pose", "position", "planar-xy", "planar-xz", "planar-yz"];

    pub fn dim(self) -> usize {
        match self {
            TaskSpace::Pose => 6,
            TaskSpace::Position => 3,
            TaskSpace::Planar(_) => 2,
        }
    }

    /// Task coordinate j (0-based) is an angle: the roll-pitch-yaw rows of the pose task.
    pub fn is_angle(self, j: usize) -> bool {
        self == TaskSpace::Pose && j >= 3
    }

    /// The name of task coordinate j: x, y, z, roll, pitch, yaw.
    pub fn coordinate_name(self, j: usize) -> &'static str {
        const NAMES: [&str; 6] = ["x", "y", "z", "roll", "pitch", "yaw"];
        match self {
            TaskSpace::Pose => NAMES[j],
            TaskSpace::Position | TaskSpace::Planar(_) => NAMES[self.position_rows()[j]],
        }
    }

    /// Which tip position components the task uses.
    pub fn position_rows(self) -> &'static [usize] {
        match self {
            TaskSpace::Pose | TaskSpace::Position => &[0, 1, 2],
            TaskSpace::Planar([0, 1]) => &[0, 1],
            TaskSpace::Planar([0, 2]) => &[0, 2],
            TaskSpace::Planar(_) => &[1, 2],
        }
    }
}

impl FromStr for TaskSpace {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "pose" => Ok(TaskSpace::Pose),
            "position" => Ok(TaskSpace::Position),
            "planar-xy" => Ok(TaskSpace::Planar([0, 1])),
            "planar-xz" => Ok(TaskSpace::Planar([0, 2])),
            "planar-yz" => Ok(TaskSpace::Planar([1, 2])),
            _ => Err(format!(
                "unknown task '{s}'; expected one of {}",
                TaskSpace::NAMES.join(", ")
            )),
        }
    }
}

impl fmt::Display for TaskSpace {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        let name = match self {
            TaskSpace::Pose => "pose",
            TaskSpace::Position => "position",
            TaskSpace::Planar([0, 1]) => "planar-xy",
            TaskSpace::Planar([0, 2]) => "planar-xz",
            TaskSpace::Planar(_) => "planar-yz",
        };
        f.write_str(name)
    }
}

/// Below this |cos(pitch)| the roll-pitch-yaw rates are treated as undefined.
pub const RPY_SINGULAR_COS: f64 = 1e-6;

/// The pose task's representation singularity: at pitch = +-pi/2 roll and yaw
/// rotate about the same axis and their rates are undefined.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RpySingularity {
    pub pitch: f64,
}

impl fmt::Display for RpySingularity {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(
            f,
            "roll-pitch-yaw is singular at pitch = {} rad (|cos pitch| < {RPY_SINGULAR_COS}): the pose task Jacobian is undefined there; use the position task or stay away from pitch = +-pi/2",
            self.pitch
        )
    }
}

impl std::error::Error for RpySingularity {}

/// Task coordinates `x`, analytic Jacobian `jacobian` (dx/dt = J qd) and drift
/// `drift` = dJ/dt qd, with preallocated storage.
#[derive(Clone, Debug)]
pub struct TaskKinematics {
    pub space: TaskSpace,
    pub x: DVector<f64>,
    pub jacobian: DMatrix<f64>,
    pub drift: DVector<f64>,
}

impl TaskKinematics {
    pub fn new(space: TaskSpace, robot: &Robot) -> Self {
        let m = space.dim();
        TaskKinematics {
            space,
            x: DVector::zeros(m),
            jacobian: DMatrix::zeros(m, robot.dof()),
            drift: DVector::zeros(m),
        }
    }

    /// Evaluates x(q), J(q) and dJ/dt qd. For the pose task the orientation rows
    /// are E(rpy)^-1 times the angular rows of the geometric Jacobian, where
    /// omega = E(rpy) d(rpy)/dt; near pitch = +-pi/2 only `x` and the position rows
    /// are updated.
    pub fn compute(
        &mut self,
        robot: &Robot,
        ws: &mut Workspace,
        q: &[f64],
        qd: &[f64],
    ) -> Result<(), RpySingularity> {
        assert_eq!(qd.len(), robot.dof(), "qd has one entry per joint");
        self.compute_at_rest(robot, ws, q)?;
        self.compute_drift(ws, qd);
        Ok(())
    }

    /// dJ/dt qd at the configuration [`TaskKinematics::compute_at_rest`] evaluated last,
    /// whose axes and tip `ws` still holds (and which was not singular): the drift for
    /// many qd at one q without the forward kinematics again.
    pub fn compute_drift(&mut self, ws: &Workspace, qd: &[f64]) {
        let p = ws.tip_placement.translation;

        // Tip velocity and classical acceleration at qdd = 0, from the world-frame
        // velocity-product accelerations a = sum_j (v_j x S_j) qd_j.
        let mut v = crate::spatial::Motion::ZERO;
        let mut a = crate::spatial::Motion::ZERO;
        for (s, &rate) in ws.axes.iter().zip(qd) {
            v += *s * rate;
            a += v.cross(s) * rate;
        }
        let omega = v.ang;
        let tip_velocity = v.lin + omega.cross(&p);
        let tip_acceleration = a.lin + a.ang.cross(&p) + omega.cross(&tip_velocity);
        for (r, &k) in self.space.position_rows().iter().enumerate() {
            self.drift[r] = tip_acceleration[k];
        }
        if self.space != TaskSpace::Pose {
            return;
        }
        let (sp, cp) = libm::sincos(self.x[4]);
        let (sy, cy) = libm::sincos(self.x[5]);
        let tp = sp / cp;
        let e_inv = rpy_rate_map(sp, cp, sy, cy);
        let rpy_rate = e_inv * omega;
        let (pitch_rate, yaw_rate) = (rpy_rate[1], rpy_rate[2]);
        let c2 = cp * cp;
        let e_inv_rate = Matrix3::new(
            -sy * yaw_rate / cp + cy * sp * pitch_rate / c2,
            cy * yaw_rate / cp + sy * sp * pitch_rate / c2,
            0.0,
            -cy * yaw_rate,
            -sy * yaw_rate,
            0.0,
            -sy * tp * yaw_rate + cy * pitch_rate / c2,
            cy * tp * yaw_rate + sy * pitch_rate / c2,
            0.0,
        );
        let drift = e_inv * a.ang + e_inv_rate * omega;
        self.drift.fixed_rows_mut::<3>(3).copy_from(&drift);
    }

    /// Evaluates x(q) and J(q) at rest: dJ/dt qd = 0 for qd = 0, without the velocity
    /// products (Rmrc and the inverse kinematics need no more). Column i of J is the
    /// task rows of the geometric column i, its angular part mapped by E(rpy)^-1.
    pub fn compute_at_rest(
        &mut self,
        robot: &Robot,
        ws: &mut Workspace,
        q: &[f64],
    ) -> Result<(), RpySingularity> {
        jacobian(robot, ws, q);
        let tip = ws.tip_placement;
        self.drift.fill(0.0);
        let rows = self.space.position_rows();
        for (r, &k) in rows.iter().enumerate() {
            self.x[r] = tip.translation[k];
        }
        let geometric = &ws.jacobian;
        let columns = self.jacobian.column_iter_mut().zip(geometric.column_iter());
        if self.space != TaskSpace::Pose {
            for (mut task, geometric) in columns {
                for (r, &k) in rows.iter().enumerate() {
                    task[r] = geometric[k];
                }
            }
            return Ok(());
        }
        let (rpy, [sp, cp, sy, cy]) = roll_pitch_yaw(&tip.rotation);
        self.x.fixed_rows_mut::<3>(3).copy_from(&rpy);
        let singular = cp.abs() < RPY_SINGULAR_COS;
        // At the singularity only the position rows are defined.
        let e_inv = (!singular).then(|| rpy_rate_map(sp, cp, sy, cy));
        for (mut task, geometric) in columns {
            task.fixed_rows_mut::<3>(0)
                .copy_from(&geometric.fixed_rows::<3>(0));
            if let Some(e_inv) = &e_inv {
                task.fixed_rows_mut::<3>(3)
                    .copy_from(&(e_inv * geometric.fixed_rows::<3>(3)));
            }
        }
        if singular {
            return Err(RpySingularity { pitch: rpy[1] });
        }
        Ok(())
    }
}

/// E^-1 for omega = E(rpy) d(rpy)/dt, E = [Rz Ry e_x, Rz e_y, e_z], from the sines and
/// cosines of pitch and yaw.
fn rpy_rate_map(sp: f64, cp: f64, sy: f64, cy: f64) -> Matrix3<f64> {
    let tp = sp / cp;
    Matrix3::new(cy / cp, sy / cp, 0.0, -sy, cy, 0.0, cy * tp, sy * tp, 1.0)
}

/// (roll, pitch, yaw) with R = Rz(yaw) Ry(pitch) Rx(roll), pitch in [-pi/2, pi/2], and
/// [sin, cos](pitch), [sin, cos](yaw) read off R without evaluating the sines:
/// R e_x = (cp cy, cp sy, -sp). Where cp = 0 yaw is arbitrary and (sy, cy) = (0, 1).
fn roll_pitch_yaw(r: &Matrix3<f64>) -> (Vector3<f64>, [f64; 4]) {
    let (r00, r10, r20) = (r[(0, 0)], r[(1, 0)], r[(2, 0)]);
    let horizontal = (r00 * r00 + r10 * r10).sqrt();
    let length = (horizontal * horizontal + r20 * r20).sqrt();
    let (sy, cy) = if horizontal > 0.0 {
        (r10 / horizontal, r00 / horizontal)
    } else {
        (0.0, 1.0)
    };
    let rpy = Vector3::new(
        libm::atan2(r[(2, 1)], r[(2, 2)]),
        libm::atan2(-r20, horizontal),
        libm::atan2(r10, r00),
    );
    (rpy, [-r20 / length, horizontal / length, sy, cy])
}
