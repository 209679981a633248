//! Inverse kinematics keeps the joints inside their position limits: a redundant arm
//! reaches the target with its other joints, and a target only reachable past a limit
//! is refused with the joint named.

use robofmu::kinematics::{IkError, InverseKinematics, TaskSpace};
use robofmu::{Robot, Workspace};

/// Three links of 0.4 m in the x-z plane, joints about y; the last two are limited.
fn arm(middle_limits: (f64, f64), last_limits: (f64, f64)) -> Robot {
    let link = |name: &str| {
        format!(
            r#"<link name="{name}"><inertial><origin xyz="0.2 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>"#
        )
    };
    let joint = |name: &str, parent: &str, child: &str, x: f64, (lo, hi): (f64, f64)| {
        format!(
            r#"<joint name="{name}" type="revolute"><parent link="{parent}"/><child link="{child}"/><origin xyz="{x} 0 0"/><axis xyz="0 1 0"/><limit lower="{lo}" upper="{hi}" effort="10" velocity="1"/></joint>"#
        )
    };
    let wide = (-3.0, 3.0);
    let text = format!(
        r#"<robot name="planar3"><link name="base"/>{}{}{}<link name="tip"/>{}{}{}<joint name="tool" type="fixed"><parent link="l3"/><child link="tip"/><origin xyz="0.4 0 0"/></joint></robot>"#,
        link("l1"),
        link("l2"),
        link("l3"),
        joint("j1", "base", "l1", 0.0, wide),
        joint("j2", "l1", "l2", 0.4, middle_limits),
        joint("j3", "l2", "l3", 0.4, last_limits),
    );
    Robot::from_urdf_str(&text, None).unwrap()
}

/// The arm with a workspace and an inverse kinematics of its tip in the x-z plane.
fn arm_with_solver(
    middle_limits: (f64, f64),
    last_limits: (f64, f64),
) -> (Robot, Workspace, InverseKinematics) {
    let robot = arm(middle_limits, last_limits);
    let ws = Workspace::new(&robot);
    let ik = InverseKinematics::new(TaskSpace::Planar([0, 2]), &robot);
    (robot, ws, ik)
}

#[test]
fn a_redundant_arm_reaches_the_target_within_its_limits() {
    // From a straight arm, the minimum-norm steps to a near target would bend j2 the most;
    // j2 may only bend 0.2 rad, so j1 and j3 make up for it.
    let (robot, mut ws, mut ik) = arm_with_solver((-0.2, 0.2), (-3.0, 3.0));
    let mut q = vec![0.0, 0.0, 0.0];
    let target = [0.7, -0.4];
    ik.follow(&robot, &mut ws, &target, &mut q, 0.02).unwrap();
    assert!(
        q[1] >= -0.2 && q[1] <= 0.2,
        "j2 = {} is outside [-0.2, 0.2]",
        q[1]
    );
    ik.evaluate(&robot, &mut ws, &q).unwrap();
    for (x, want) in ik.task.x.iter().zip(target) {
        assert!((x - want).abs() < 1e-9);
    }
    // Without the limit the same solve bends j2 further.
    let (free, mut free_ws, mut ik) = arm_with_solver((-3.0, 3.0), (-3.0, 3.0));
    let mut q_free = vec![0.0, 0.0, 0.0];
    ik.follow(&free, &mut free_ws, &target, &mut q_free, 0.02)
        .unwrap();
    assert!(
        q_free[1].abs() > 0.2,
        "the test needs a target that bends j2 past 0.2 (got {})",
        q_free[1]
    );
}

#[test]
fn a_target_only_reachable_past_a_limit_names_the_joint() {
    // The tip 0.5 m from the base needs the arm folded: j3 at 2.6 rad with j2 straight,
    // or j2 bent; j2 may bend 0.01 rad and j3 1.5 rad.
    let (robot, mut ws, mut ik) = arm_with_solver((-0.01, 0.01), (-1.5, 1.5));
    let mut q = vec![0.0, 0.0, 0.5];
    let error = ik.solve(&robot, &mut ws, &[0.5, 0.0], &mut q).unwrap_err();
    let IkError::AtJointLimit {
        joint, lower, upper, ..
    } = &error
    else {
        panic!("expected a joint at its limit, got {error}");
    };
    assert!(joint == "j2" || joint == "j3", "{error}");
    assert!(
        error
            .to_string()
            .contains(&format!("joint '{joint}' beyond its limits [{lower}, {upper}]")),
        "{error}"
    );
    assert!(
        q.iter().zip([3.0, 0.01, 1.5]).all(|(qi, l)| qi.abs() <= l),
        "{q:?}"
    );
}
