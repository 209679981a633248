//! The defaults an export ships: a start configuration inside the limits and away from
//! singularities, a circle about x(q0) the arm follows within its limits, and drive
//! gains whose fastest velocity mode stays inside the Jacobi step limit.

mod common;

use common::repo_path;
use robofmu::control::trajectory::{Shape, Trajectory};
use robofmu::defaults::{
    Conditioning, DefaultsError, STEP_MARGIN, StepLimits, loop_defaults, velocity_modes,
};
use robofmu::dynamics::{crba, gravity};
use robofmu::kinematics::{InverseKinematics, TaskSpace};
use robofmu::tuning::TrajectoryNorms;
use robofmu::{Robot, Workspace};

const STEP: f64 = 1e-3;

/// The shipped robots with their drive files.
fn shipped() -> Vec<(Robot, TaskSpace)> {
    [
        ("robots/cicese_2dof.urdf", "planar-xz"),
        ("robots/puma560.urdf", "pose"),
        ("robots/puma560.urdf", "position"),
        ("robots/ur5.urdf", "pose"),
    ]
    .into_iter()
    .map(|(path, task)| (Robot::load(repo_path(path), None).unwrap(), task.parse().unwrap()))
    .collect()
}

#[test]
fn the_start_configuration_is_inside_the_limits_and_well_conditioned() {
    for (robot, task) in shipped() {
        let d = loop_defaults(&robot, task, None, STEP).unwrap();
        assert!(d.chosen);
        for (i, joint) in robot.joints.iter().enumerate() {
            let (q, l) = (d.parameters.q0[i], &joint.limits);
            if l.has_position_limits() {
                let margin = 0.2 * (l.upper - l.lower);
                assert!(
                    q > l.lower + margin && q < l.upper - margin,
                    "{} {}: q0 = {q}",
                    robot.name,
                    joint.name
                );
            }
        }
        let mut ws = Workspace::new(&robot);
        let mut conditioning = Conditioning::new(&robot, task);
        let score = conditioning.at(&robot, &mut ws, &d.parameters.q0).unwrap();
        assert!(score > 0.05, "{} {task}: conditioning {score}", robot.name);
        // x0 = x(q0), and the arm starts at rest on it.
        for (x, x0) in conditioning.x().iter().zip(&d.parameters.trajectory.x0) {
            assert_eq!(x, x0, "{} {task}", robot.name);
        }
        assert!(d.parameters.qd0.iter().all(|&v| v == 0.0));
    }
}

#[test]
fn the_default_circle_starts_on_the_arm_and_stays_reachable() {
    for (robot, task) in shipped() {
        let d = loop_defaults(&robot, task, None, STEP).unwrap();
        let trajectory = &d.parameters.trajectory;
        let Shape::Circle { radius, ramp, .. } = trajectory.shape else {
            panic!("{}: the default motion is a circle", robot.name)
        };
        assert!(radius > 0.0 && ramp > 0.0);
        let (xd, xd_dot, _) = trajectory.at(0.0);
        assert_eq!(
            xd, trajectory.x0,
            "{}: the ramp starts the circle at x0",
            robot.name
        );
        assert!(xd_dot.iter().all(|&v| v == 0.0));
        // Follow the whole motion by IK: every joint stays within its limits.
        let mut ws = Workspace::new(&robot);
        let mut ik = InverseKinematics::new(task, &robot);
        let mut q = d.parameters.q0.clone();
        for k in 0..=200 {
            let t = trajectory.duration() * k as f64 / 200.0;
            ik.follow(&robot, &mut ws, &trajectory.at(t).0, &mut q, 0.005)
                .unwrap_or_else(|e| panic!("{} at t = {t}: {e}", robot.name));
            for (i, joint) in robot.joints.iter().enumerate() {
                let l = &joint.limits;
                assert!(
                    !l.has_position_limits() || (q[i] > l.lower && q[i] < l.upper),
                    "{} at t = {t}: {} = {}",
                    robot.name,
                    joint.name,
                    q[i]
                );
            }
        }
    }
}

#[test]
fn drive_gains_are_inside_the_step_limit_and_hold_the_arm() {
    for (robot, task) in shipped() {
        let d = loop_defaults(&robot, task, None, STEP).unwrap();
        let gains = &d.parameters.drive;
        let mut ws = Workspace::new(&robot);
        let q0 = &d.parameters.q0;
        // Kp_i = b D_i + B_i / 2: one bandwidth for every joint, and half the friction.
        let mass = crba(&robot, &mut ws, q0).clone();
        for i in 0..robot.dof() {
            let viscous = robot.joints[i].drive.viscous;
            assert!(gains.kp[i] - viscous / 2.0 >= d.drive.bandwidth * mass[(i, i)] * (1.0 - 1e-12));
            assert_eq!(gains.gamma[i], 0.0);
        }
        // The frictionless part of the gains stays at the margin of the Jacobi limit.
        let frictionless: Vec<f64> = (0..robot.dof())
            .map(|i| gains.kp[i] - robot.joints[i].drive.viscous / 2.0)
            .collect();
        let (_, fastest) = velocity_modes(&robot, &mut ws, std::slice::from_ref(q0), &frictionless).unwrap();
        assert!(
            fastest * STEP <= STEP_MARGIN * (1.0 + 1e-9),
            "{}: h lambda_max(M^-1 Kp) = {}",
            robot.name,
            fastest * STEP
        );
        // With the friction, the whole gains stay inside both limits, with room.
        let limits = StepLimits::of(&robot, &mut ws, std::slice::from_ref(q0), &gains.kp).unwrap();
        assert!(
            STEP < 0.5 * limits.jacobi && limits.jacobi < limits.gauss_seidel,
            "{}: {limits:?}",
            robot.name
        );
        // Ki xi0 = g(q0).
        let g = gravity(&robot, &mut ws, q0).clone();
        for i in 0..robot.dof() {
            let held = gains.totals(i).1 * gains.xi0[i];
            assert!(
                (held - g[i]).abs() <= 1e-9 * g[i].abs().max(1.0),
                "{} joint {i}",
                robot.name
            );
        }
        // The task loop is slower than the slowest velocity mode.
        assert!(
            d.parameters
                .task_gain
                .iter()
                .all(|&k| k > 0.0 && k < d.drive.slowest_mode)
        );
    }
}

#[test]
fn a_given_start_configuration_is_checked() {
    let robot = Robot::from_urdf_file(repo_path("robots/puma560.urdf"), None).unwrap();
    let outside = [0.0, 4.5, -1.0, 0.0, 0.5, 0.0];
    match loop_defaults(&robot, TaskSpace::Pose, Some(&outside), STEP) {
        Err(DefaultsError::OutsideLimits { joint, index, .. }) => {
            assert_eq!((joint.as_str(), index), ("joint_2", 2))
        }
        other => panic!("{:?}", other.err()),
    }
    // Wrist singular (q5 = 0): joints 4 and 6 turn about one axis.
    let singular = [0.0, 0.8, -2.8, 0.2, 0.0, 0.3];
    assert!(matches!(
        loop_defaults(&robot, TaskSpace::Pose, Some(&singular), STEP),
        Err(DefaultsError::Singular { .. })
    ));
    let good = [0.0, 0.8, -2.8, 0.2, -0.7, 0.3];
    let d = loop_defaults(&robot, TaskSpace::Pose, Some(&good), STEP).unwrap();
    assert!(!d.chosen);
    assert_eq!(d.parameters.q0, good);
    let cicese = Robot::from_urdf_file(repo_path("robots/cicese_2dof.urdf"), None).unwrap();
    let e = loop_defaults(&cicese, TaskSpace::Pose, None, STEP).err().unwrap();
    assert_eq!(
        e,
        DefaultsError::TaskTooLarge {
            task: TaskSpace::Pose,
            n: 2
        }
    );
    assert!(e.to_string().contains("at most 2 coordinates"));
}

#[test]
fn the_ramped_circle_has_exact_derivatives_and_bounded_norms() {
    let trajectory = Trajectory::parse(
        "shape=circle;x0=0.1,0.2,0.3;radius=0.05;period=2;axes=1,3;ramp=1.5;t_start=0.25",
        3,
    )
    .unwrap();
    assert_eq!(Trajectory::parse(&trajectory.spec(), 3).unwrap(), trajectory);
    let norms = TrajectoryNorms::of(&trajectory);
    let h = 1e-6;
    let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    let (mut speed, mut acceleration) = (0.0f64, 0.0f64);
    for k in 1..4000 {
        let t = 4.0 * k as f64 / 4000.0;
        let (x_minus, v_minus, _) = trajectory.at(t - h);
        let (_, v, a) = trajectory.at(t);
        let (x_plus, v_plus, _) = trajectory.at(t + h);
        for j in 0..3 {
            let dx = (x_plus[j] - x_minus[j]) / (2.0 * h);
            let dv = (v_plus[j] - v_minus[j]) / (2.0 * h);
            assert!(
                (dx - v[j]).abs() < 1e-7,
                "t = {t}: d xd / dt {dx} vs xd_dot {}",
                v[j]
            );
            assert!(
                (dv - a[j]).abs() < 1e-6,
                "t = {t}: d xd_dot / dt {dv} vs xd_ddot {}",
                a[j]
            );
        }
        speed = speed.max(norm(&v));
        acceleration = acceleration.max(norm(&a));
    }
    // The sup norms the tuning uses bound what the trajectory does (and are tight).
    assert!(
        speed <= norms.velocity * (1.0 + 1e-9) && speed > 0.99 * norms.velocity,
        "{speed} vs {}",
        norms.velocity
    );
    assert!(
        acceleration <= norms.acceleration * (1.0 + 1e-9) && acceleration > 0.99 * norms.acceleration,
        "{acceleration} vs {}",
        norms.acceleration
    );
}

#[test]
fn the_ready_poses_in_robots_readme_are_the_ones_export_chooses() {
    let readme = std::fs::read_to_string(repo_path("robots/README.md")).unwrap();
    let table = readme
        .split("## Ready poses")
        .nth(1)
        .expect("robots/README.md has the ready poses");
    let rows: Vec<Vec<&str>> = table
        .lines()
        .filter(|l| l.starts_with("| ") && !l.starts_with("| robot") && !l.starts_with("| ---"))
        .map(|l| l.trim_matches('|').split('|').map(str::trim).collect())
        .collect();
    assert_eq!(rows.len(), 4, "{rows:?}");
    for row in rows {
        let robot = Robot::load(repo_path(&format!("robots/{}.urdf", row[0])), None).unwrap();
        let task: TaskSpace = row[1].parse().unwrap();
        let listed: Vec<f64> = row[2].split(',').map(|v| v.trim().parse().unwrap()).collect();
        let q0 = loop_defaults(&robot, task, None, STEP).unwrap().parameters.q0;
        for (chosen, shown) in q0.iter().zip(&listed) {
            assert!(
                (chosen - shown).abs() <= 0.5e-4 + 1e-12,
                "{} {}: export chooses {q0:.4?}, robots/README.md says {listed:?}",
                row[0],
                row[1]
            );
        }
    }
}
