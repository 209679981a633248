//! The tasks the tuning tests and benches run on, and configurations of their regions
//! drawn at random, independently of the bounds' own (Halton and hill-climbing) sampling.

#![allow(dead_code)]

use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use robofmu::control::trajectory::Trajectory;
use robofmu::kinematics::{TaskKinematics, TaskSpace, task_error};
use robofmu::progress::Silent;
use robofmu::tuning::{Region, RegionBounds, RegionError, RegionPoint, Sampling, region_bounds};
use robofmu::{Robot, Workspace};

#[derive(Clone)]
pub struct Case {
    pub name: &'static str,
    pub robot: Robot,
    pub space: TaskSpace,
    pub spec: &'static str,
    pub trajectory: Trajectory,
    pub q0: Vec<f64>,
    pub tube: f64,
}

impl Case {
    /// The region bounds of the case in a tube of radius `tube`, default sampling.
    pub fn try_bounds(&self, tube: f64) -> Result<RegionBounds, RegionError> {
        region_bounds(
            &self.robot,
            self.space,
            &self.trajectory,
            tube,
            &self.q0,
            &Sampling::default(),
            &mut Silent,
        )
    }

    /// The region bounds of the case's own tube.
    pub fn bounds(&self) -> RegionBounds {
        self.try_bounds(self.tube)
            .unwrap_or_else(|e| panic!("{}: {e}", self.name))
    }

    /// The region of the case's own tube, with `times` centres along the trajectory.
    pub fn region(&self, ws: &mut Workspace, times: usize) -> Region<'_> {
        Region::new(
            &self.robot,
            ws,
            self.space,
            &self.trajectory,
            self.tube,
            &self.q0,
            times,
        )
        .unwrap()
    }
}

/// The robot of `urdf` (relative to the crate's folder) on the trajectory `spec` in
/// `space`, from `q0`, in a tube of radius `tube`.
pub fn case(name: &'static str, urdf: &str, space: &str, spec: &'static str, q0: &[f64], tube: f64) -> Case {
    let robot = Robot::from_urdf_file(format!("{}/{urdf}", env!("CARGO_MANIFEST_DIR")), None).unwrap();
    let space: TaskSpace = space.parse().unwrap();
    Case {
        name,
        trajectory: Trajectory::parse(spec, space.dim()).unwrap(),
        robot,
        space,
        spec,
        q0: q0.to_vec(),
        tube,
    }
}

pub const CICESE_CIRCLE: &str = "shape=circle;x0=0.3,-0.6;radius=0.05;period=4;axes=1,2";
pub const PUMA_CIRCLE: &str = "shape=circle;x0=0.5,-0.15,0.5;radius=0.05;period=4;axes=1,2";
pub const UR5_CIRCLE: &str = "shape=circle;x0=0.6,0.1,0.3,-3.1,0,-1.57;radius=0.05;period=4;axes=1,2";

/// The CICESE arm on a small circle in its x-z plane, elbow bent (q2 < 0).
pub fn cicese() -> Case {
    case(
        "cicese",
        "robots/cicese_2dof.urdf",
        "planar-xz",
        CICESE_CIRCLE,
        &[-0.3, -1.2],
        0.05,
    )
}

/// The PUMA 560's wrist centre on a horizontal circle (n = 6 > m = 3).
pub fn puma() -> Case {
    case(
        "puma560",
        "robots/puma560.urdf",
        "position",
        PUMA_CIRCLE,
        &[0.0, 0.3, -0.5, 0.0, 0.5, 0.0],
        0.05,
    )
}

/// The UR5's tool pose on a horizontal circle (n = m = 6).
pub fn ur5() -> Case {
    case(
        "ur5",
        "robots/ur5.urdf",
        "pose",
        UR5_CIRCLE,
        &[0.0, -1.2, 1.5, -1.9, -1.57, 0.0],
        0.05,
    )
}

/// A point uniform in the ball of `radius` in R^m.
pub fn in_ball(rng: &mut StdRng, m: usize, radius: f64) -> Vec<f64> {
    loop {
        let u: Vec<f64> = (0..m).map(|_| rng.random_range(-1.0..1.0)).collect();
        if u.iter().map(|x| x * x).sum::<f64>() <= 1.0 {
            return u.into_iter().map(|x| x * radius).collect();
        }
    }
}

/// A unit vector in R^n.
pub fn unit(rng: &mut StdRng, n: usize) -> Vec<f64> {
    let u = in_ball(rng, n, 1.0);
    let norm = u.iter().map(|x| x * x).sum::<f64>().sqrt();
    u.into_iter().map(|x| x / norm).collect()
}

/// `count` configurations with h(q) = xd(t) + u, t uniform in the pass and u uniform
/// in the ball of `radius`, each checked to lie in the tube.
pub fn random_region_points(case: &Case, radius: f64, count: usize, seed: u64) -> Vec<RegionPoint> {
    let mut rng = StdRng::seed_from_u64(seed);
    let mut ws = Workspace::new(&case.robot);
    let mut region = case.region(&mut ws, 64);
    let (t0, t1) = region.pass();
    let centres = region.centre.clone();
    let mut task = TaskKinematics::new(case.space, &case.robot);
    let zero = vec![0.0; case.robot.dof()];
    let m = case.space.dim();
    let mut error = nalgebra::DVector::zeros(m);
    (0..count)
        .map(|_| {
            let t = if t1 > t0 { rng.random_range(t0..t1) } else { t0 };
            let u = in_ball(&mut rng, m, radius);
            let nearest = centres
                .iter()
                .min_by(|a, b| (a.t - t).abs().total_cmp(&(b.t - t).abs()))
                .unwrap();
            let point = region.point(&case.robot, &mut ws, t, &u, nearest).unwrap();
            task.compute(&case.robot, &mut ws, &point.q, &zero).unwrap();
            let (xd, _, _) = case.trajectory.at(t);
            task_error(case.space, &xd, &task.x, &mut error);
            assert!(
                error.norm() <= radius * (1.0 + 1e-9) + 1e-9,
                "{}: a sample left the tube: |x - xd| = {}",
                case.name,
                error.norm()
            );
            point
        })
        .collect()
}
