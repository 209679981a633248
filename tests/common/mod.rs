//! Robots and seeded random states shared by the integration tests.

#![allow(dead_code)]

pub mod cli;
pub mod counting_allocator;
pub mod fmu;
pub mod fuzz_settings;
pub mod random_chain;

use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use robofmu::Robot;
use robofmu::design::{ExportPlan, ExportRequest, RobotSource};
use robofmu::kinematics::TaskSpace;
use robofmu::master::{Request, Scheme};
use robofmu::package::{FmiVersion, linux_library};
use std::path::{Path, PathBuf};
use std::process::Command;

pub fn repo_path(relative: &str) -> String {
    format!("{}/{relative}", env!("CARGO_MANIFEST_DIR"))
}

/// A file of example-robot-data's robots, from the Python environment `scripts/setup`
/// makes (`.venv/lib/python3.*/site-packages/cmeel.prefix/share/example-robot-data/robots`).
pub fn example_robot_data(relative: &str) -> std::path::PathBuf {
    let lib = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(".venv/lib");
    let robots = std::fs::read_dir(&lib)
        .into_iter()
        .flatten()
        .flatten()
        .map(|python| {
            python
                .path()
                .join("site-packages/cmeel.prefix/share/example-robot-data/robots")
        })
        .find(|robots| robots.is_dir())
        .unwrap_or_else(|| {
            panic!(
                "example-robot-data not found under {}: run scripts/setup python requirements.txt",
                lib.display()
            )
        });
    robots.join(relative)
}

/// librobofmu.so of this code, built with this test's profile: `cargo test` builds the
/// library only as the rlib the tests link.
pub fn library_of_this_build() -> PathBuf {
    let profile_dir = std::env::current_exe()
        .unwrap()
        .parent()
        .unwrap()
        .parent()
        .unwrap()
        .to_owned();
    let mut build = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    build
        .args(["build", "--lib"])
        .current_dir(env!("CARGO_MANIFEST_DIR"));
    if !cfg!(debug_assertions) {
        build.arg("--release");
    }
    let status = build.status().unwrap();
    assert!(status.success(), "cargo build --lib failed");
    profile_dir.join("librobofmu.so")
}

/// Every robot the identities are checked on, with a name for messages; the PUMA 560
/// with its drive trains (armature on M's diagonal), and a chain of 12 joints about
/// random axes (no joint about a coordinate axis, no placement a coordinate turn).
pub fn robots() -> Vec<(&'static str, Robot)> {
    let mut robots: Vec<_> = [
        ("cicese_2dof", "robots/cicese_2dof.urdf", None),
        ("puma560", "robots/puma560.urdf", None),
        ("ur5", "robots/ur5.urdf", None),
        ("tree_arm", "tests/data/tree_arm.urdf", Some("tool")),
        ("slider_arm", "tests/data/slider_arm.urdf", None),
    ]
    .into_iter()
    .map(|(name, path, tip)| (name, Robot::load(repo_path(path), tip).unwrap()))
    .collect();
    let chain = random_chain::random_chain(12, 12);
    robots.push(("random_chain", Robot::from_urdf_str(&chain, None).unwrap()));
    robots
}

pub struct States {
    rng: StdRng,
}

impl States {
    pub fn new(seed: u64) -> Self {
        States {
            rng: StdRng::seed_from_u64(seed),
        }
    }

    /// Positions inside the joint limits (+-pi where there are none).
    pub fn q(&mut self, robot: &Robot) -> Vec<f64> {
        robot
            .joints
            .iter()
            .map(|j| {
                let l = &j.limits;
                let (lo, hi) = if l.has_position_limits() {
                    (l.lower, l.upper)
                } else {
                    (-std::f64::consts::PI, std::f64::consts::PI)
                };
                self.rng.random_range(lo..hi)
            })
            .collect()
    }

    /// Uniform in [-scale, scale] per joint.
    pub fn vector(&mut self, robot: &Robot, scale: f64) -> Vec<f64> {
        (0..robot.dof())
            .map(|_| self.rng.random_range(-scale..scale))
            .collect()
    }
}

/// max |a - b| / max(1, max |b|).
pub fn relative_error<'a>(
    a: impl IntoIterator<Item = &'a f64>,
    b: impl IntoIterator<Item = &'a f64> + Clone,
) -> f64 {
    let scale = b.clone().into_iter().fold(1.0_f64, |m, v| m.max(v.abs()));
    a.into_iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
        / scale
}

/// A Gauss-Seidel run of `system` to `stop` with `settings` (`COMPONENT.VARIABLE=VALUE`)
/// at the system's step, every point recorded, a failed step ending the run.
pub fn recording_request<'a>(system: &'a Path, stop: f64, settings: &'a [String]) -> Request<'a> {
    Request {
        system,
        scheme: Scheme::GaussSeidel,
        step: None,
        stop: Some(stop),
        design: None,
        settings,
        record_every: Some(1),
        record_interval: None,
        settle: None,
        strict: false,
        retry: 0,
        isolation: None,
    }
}

/// Exports the closed loop of `urdf` (a path in the repository; None: the embedded PUMA
/// 560) for `task` with the defaults into `out`, as `versions`; returns the export's name.
pub fn export_closed_loop(
    urdf: Option<&str>,
    task: TaskSpace,
    library: &Path,
    out: &Path,
    versions: &[FmiVersion],
) -> String {
    let source = RobotSource {
        urdf: urdf.map(|u| Path::new(env!("CARGO_MANIFEST_DIR")).join(u)),
        ..RobotSource::default()
    };
    let loaded = source.load().unwrap();
    let request = ExportRequest {
        task,
        name: None,
        q0: None,
        design: None,
        step: 1e-3,
        stop: None,
        table: None,
    };
    let plan = ExportPlan::new(&loaded, &request).unwrap();
    let library = linux_library(Some(library)).unwrap();
    plan.closed_loop(&loaded, false, versions)
        .write(&[library], out)
        .unwrap();
    plan.name
}
