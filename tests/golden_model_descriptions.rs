//! modelDescription/ holds the modelDescription.xml of the default robot's FMUs as
//! `robofmu export` writes them, as reviewable golden files. Regenerate with
//! ROBOFMU_BLESS=1.

use robofmu::Robot;
use robofmu::contract::{DEFAULT_STEP_SIZE, ExportSettings, UnitKind, identifier};
use robofmu::defaults::loop_defaults;
use robofmu::fmus::describe;
use robofmu::kinematics::TaskSpace;
use robofmu::model::DEFAULT_ROBOT_URDF;
use std::path::Path;

#[test]
fn model_descriptions_match_the_golden_files() {
    let robot = Robot::default_robot();
    let parameters = loop_defaults(&robot, TaskSpace::Pose, None, DEFAULT_STEP_SIZE)
        .unwrap()
        .parameters;
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription");
    let bless = std::env::var_os("ROBOFMU_BLESS").is_some();
    for unit in UnitKind::ALL {
        let settings = ExportSettings::new(
            unit,
            &identifier(&robot.name),
            &robot,
            DEFAULT_ROBOT_URDF,
            TaskSpace::Pose,
            parameters.clone(),
        );
        let id = settings.model_identifier();
        let xml = describe(&settings, &robot, DEFAULT_ROBOT_URDF).unwrap().xml;
        let path = dir.join(format!("{id}.xml"));
        if bless {
            std::fs::create_dir_all(&dir).unwrap();
            std::fs::write(&path, &xml).unwrap();
            continue;
        }
        let golden = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(
            golden == xml,
            "{} differs from the generated description; review the change and rerun with ROBOFMU_BLESS=1",
            path.display()
        );
    }
}
