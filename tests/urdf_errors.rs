//! Every way a URDF can be unusable gives an error that names the culprit.

use robofmu::Robot;
use robofmu::model::{LoadError, ModelError};

/// A two-joint arm; tests replace parts of it.
const ARM: &str = r#"<robot name="arm">
  <link name="base"/>
  <link name="l1"><inertial><origin xyz="0 0 0.2"/><mass value="2"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial></link>
  <link name="l2"><inertial><origin xyz="0.1 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <visual><geometry><mesh filename="package://missing_package/meshes/l2.stl"/></geometry></visual></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.4"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
</robot>"#;

fn load(text: &str) -> Result<Robot, ModelError> {
    Robot::from_urdf_str(text, None)
}

fn error_of(text: &str, tip: Option<&str>) -> ModelError {
    Robot::from_urdf_str(text, tip).expect_err("the URDF is refused")
}

fn edited(from: &str, to: &str) -> String {
    assert!(ARM.contains(from), "test edits what is there: {from}");
    ARM.replacen(from, to, 1)
}

fn add(element: &str) -> String {
    ARM.replace("</robot>", &format!("{element}</robot>"))
}

#[test]
fn the_template_loads_and_never_opens_mesh_files() {
    let robot = load(ARM).unwrap();
    assert_eq!(robot.dof(), 2);
    assert_eq!(robot.tip_link, "l2");
}

#[test]
fn unreadable_and_malformed_files_name_the_file() {
    let missing = Robot::from_urdf_file("no/such/robot.urdf", None).unwrap_err();
    assert!(matches!(missing, LoadError::Read(_)));
    assert!(
        missing.to_string().starts_with("no/such/robot.urdf: cannot read"),
        "{missing}"
    );

    let path = std::env::temp_dir().join(format!("robofmu_malformed_{}.urdf", std::process::id()));
    std::fs::write(&path, "<robot name='x'><link name='a'></robot>").unwrap();
    let malformed = Robot::from_urdf_file(&path, None).unwrap_err();
    std::fs::remove_file(&path).unwrap();
    assert!(
        matches!(
            malformed,
            LoadError::Model {
                source: ModelError::Malformed(_),
                ..
            }
        ),
        "{malformed}"
    );
    assert!(malformed.to_string().starts_with(&path.display().to_string()));
}

#[test]
fn tip_must_exist_and_be_unambiguous() {
    let two_leaves = add(
        r#"<link name="cam"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
        <joint name="cam_fixed" type="fixed"><parent link="l1"/><child link="cam"/></joint>"#,
    );
    assert_eq!(
        error_of(&two_leaves, None),
        ModelError::AmbiguousTip(vec!["l2".into(), "cam".into()])
    );
    let robot = Robot::from_urdf_str(&two_leaves, Some("l2")).unwrap();
    assert_eq!(robot.dof(), 2);
    assert_eq!(
        error_of(ARM, Some("gripper")),
        ModelError::UnknownTip {
            tip: "gripper".into(),
            close: vec![],
            leaves: vec!["l2".into()]
        }
    );
    let message = Robot::from_urdf_str(ARM, Some("gripper"))
        .unwrap_err()
        .to_string();
    assert!(
        message.contains("'gripper'") && message.contains("l2"),
        "{message}"
    );
}

#[test]
fn floating_planar_and_mimic_joints_are_refused_on_the_chain() {
    for kind in ["floating", "planar"] {
        let text = edited(
            r#"name="j2" type="revolute""#,
            &format!(r#"name="j2" type="{kind}""#),
        );
        assert_eq!(
            error_of(&text, None),
            ModelError::UnsupportedJoint {
                joint: "j2".into(),
                kind: kind.into()
            }
        );
    }
    let mimic = edited(
        r#"<axis xyz="0 1 0"/>"#,
        r#"<axis xyz="0 1 0"/><mimic joint="j1" multiplier="2"/>"#,
    );
    assert_eq!(
        error_of(&mimic, None),
        ModelError::MimicJoint {
            joint: "j2".into(),
            mimics: "j1".into()
        }
    );
}

#[test]
fn off_chain_movable_joints_are_locked_and_their_links_carried() {
    let text = add(
        r#"<link name="hand"><inertial><mass value="0.5"/><inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial></link>
        <joint name="hand_joint" type="floating"><parent link="l1"/><child link="hand"/></joint>"#,
    );
    let robot = Robot::from_urdf_str(&text, Some("l2")).unwrap();
    assert_eq!(robot.locked_joints, ["hand_joint"]);
    assert!((robot.total_mass() - 3.5).abs() < 1e-15);
}

#[test]
fn bad_inertials_name_the_link() {
    let negative = edited(r#"<mass value="1"/>"#, r#"<mass value="-1"/>"#);
    assert_eq!(
        error_of(&negative, None),
        ModelError::NegativeMass {
            link: "l2".into(),
            mass: -1.0
        }
    );
    let not_psd = edited(
        r#"iyy="0.01" iyz="0" izz="0.01"/></inertial>"#,
        r#"iyy="-0.01" iyz="0" izz="0.01"/></inertial>"#,
    );
    assert!(matches!(load(&not_psd), Err(ModelError::InertiaNotPositive { link, .. }) if link == "l2"));
    let triangle = edited(
        r#"iyy="0.01" iyz="0" izz="0.01"/></inertial>"#,
        r#"iyy="0.01" iyz="0" izz="0.03"/></inertial>"#,
    );
    assert!(matches!(load(&triangle), Err(ModelError::InertiaTriangle { link, .. }) if link == "l2"));
}

#[test]
fn massless_and_singular_chains_name_the_joint() {
    let massless = edited(
        r#"<inertial><origin xyz="0.1 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>"#,
        "",
    );
    assert_eq!(error_of(&massless, None), ModelError::MasslessJoint("j2".into()));
    // A point mass on joint 2's axis: mass, but no inertia about the axis.
    let on_axis = edited(
        r#"<inertial><origin xyz="0.1 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>"#,
        r#"<inertial><origin xyz="0 0.3 0"/><mass value="1"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>"#,
    );
    assert_eq!(
        error_of(&on_axis, None),
        ModelError::SingularMassMatrix("j2".into())
    );
    let message = load(&on_axis).unwrap_err().to_string();
    assert!(message.contains("'j2'"), "{message}");
}

#[test]
fn zero_axes_and_non_finite_numbers_are_refused() {
    let zero = edited(r#"<axis xyz="0 1 0"/>"#, r#"<axis xyz="0 0 0"/>"#);
    assert_eq!(error_of(&zero, None), ModelError::ZeroAxis("j2".into()));
    for (from, to, element) in [
        (
            r#"<origin xyz="0 0 0.4"/>"#,
            r#"<origin xyz="0 NaN 0.4"/>"#,
            "joint 'j2' origin y",
        ),
        (
            r#"<mass value="1"/>"#,
            r#"<mass value="inf"/>"#,
            "link 'l2' inertial mass",
        ),
        (
            r#"<origin xyz="0.1 0 0"/>"#,
            r#"<origin xyz="0.1 0 0" rpy="0 0 -inf"/>"#,
            "link 'l2' inertial origin yaw",
        ),
        (
            r#"<axis xyz="0 1 0"/>"#,
            r#"<axis xyz="0 nan 0"/>"#,
            "joint 'j2' axis y",
        ),
    ] {
        match load(&edited(from, to)) {
            Err(ModelError::NotFinite { element: e, .. }) => assert_eq!(e, element),
            other => panic!("{to}: expected NotFinite, got {other:?}"),
        }
    }
}

#[test]
fn broken_trees_are_refused() {
    let duplicate_link = add(r#"<link name="l1"/>"#);
    assert_eq!(
        error_of(&duplicate_link, None),
        ModelError::DuplicateLink("l1".into())
    );
    let duplicate_joint = add(
        r#"<link name="l3"/><joint name="j1" type="fixed"><parent link="l2"/><child link="l3"/></joint>"#,
    );
    assert_eq!(
        error_of(&duplicate_joint, None),
        ModelError::DuplicateJoint("j1".into())
    );
    let unknown = add(r#"<joint name="j3" type="fixed"><parent link="l2"/><child link="ghost"/></joint>"#);
    assert_eq!(
        error_of(&unknown, None),
        ModelError::UnknownLink {
            joint: "j3".into(),
            link: "ghost".into()
        }
    );
    let two_parents = add(r#"<joint name="j3" type="fixed"><parent link="base"/><child link="l2"/></joint>"#);
    assert_eq!(
        error_of(&two_parents, None),
        ModelError::TwoParents {
            link: "l2".into(),
            first: "j2".into(),
            second: "j3".into()
        }
    );
    let two_roots = add(r#"<link name="floating_part"/>"#);
    assert_eq!(
        error_of(&two_roots, None),
        ModelError::RootCount(vec!["base".into(), "floating_part".into()])
    );
    let cycle = add(r#"<link name="a"/><link name="b"/>
        <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
        <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint>"#);
    assert_eq!(
        error_of(&cycle, None),
        ModelError::Cycle {
            root: "base".into(),
            links: vec!["a".into(), "b".into()]
        }
    );
    let fixed_only = edited(r#"name="j1" type="revolute""#, r#"name="j1" type="fixed""#).replacen(
        r#"name="j2" type="revolute""#,
        r#"name="j2" type="fixed""#,
        1,
    );
    assert_eq!(
        error_of(&fixed_only, None),
        ModelError::NoMovingJoint {
            root: "base".into(),
            tip: "l2".into()
        }
    );
    assert!(matches!(
        load("<robot name='x'><link name='a'>"),
        Err(ModelError::Malformed(_))
    ));
}
