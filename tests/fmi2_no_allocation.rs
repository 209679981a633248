//! The hot path of every FMU (set inputs, fmi2DoStep or fmi3DoStep, get outputs) never touches
//! the heap once the instance is initialized.

mod common;

use common::counting_allocator::{Counting, allocations};
use common::fmu::{Unpacked, hot_path, with_fmi3};
use robofmu::Robot;
use robofmu::contract::UnitKind;
use robofmu::control::trajectory::Trajectory;
use robofmu::control::trajectory_table::{TableEnd, TrajectoryTable};
use robofmu::defaults::loop_defaults;
use robofmu::fmi2::types::Status;
use robofmu::kinematics::TaskSpace;
use std::sync::Arc;

#[global_allocator]
static GLOBAL: Counting = Counting;

// The only test in this binary, so no other test thread allocates meanwhile.
#[test]
fn do_step_and_value_access_do_not_allocate() {
    // The PUMA 560 with its drive trains: armature and friction are on the hot path too.
    let text = robofmu::model::DEFAULT_ROBOT_URDF;
    let robot = Robot::default_robot();
    let n = robot.dof();
    let q = [0.1, 0.6, -2.0, 0.3, 0.5, -0.2];
    // A wrist damper too stiff for RK4 at 1 ms: the Manipulator takes its ROS2 steps.
    let mut stiff = robot.clone();
    stiff.joints[5].drive.viscous = 1e3;
    let units = UnitKind::ALL.iter().map(|&unit| (unit, &robot, false));
    // And the Trajectory of a repeated table, its knots 10 ms apart: 49 steps cross
    // knots and the wrap.
    let table = [(UnitKind::Trajectory, &robot, true)];
    for (unit, robot, on_table) in units.chain([(UnitKind::Manipulator, &stiff, false)]).chain(table) {
        let mut parameters = loop_defaults(robot, TaskSpace::Pose, None, 1e-3)
            .unwrap()
            .parameters;
        if on_table {
            let x0 = parameters.trajectory.x0.clone();
            let time: Vec<f64> = (0..5).map(|k| 0.01 * k as f64).collect();
            let points: Vec<Vec<f64>> = [0.0, 0.01, -0.01, 0.02, 0.0]
                .iter()
                .map(|d| x0.iter().map(|x| x + d).collect())
                .collect();
            let table = TrajectoryTable::new(&time, &points, &[false; 6], TableEnd::Repeat, "test").unwrap();
            parameters.trajectory = Trajectory::table(Arc::new(table), 0.0);
        }
        let tag = if on_table { "alloc-table" } else { "alloc" };
        let fmu = Unpacked::export_with(robot, text, unit, TaskSpace::Pose, parameters, tag);
        let slave = fmu.instantiate(&format!("{tag}-{unit}"));
        slave.initialize(0.0);
        let (inputs, values, outputs) = hot_path(&fmu, unit, n, 6, &q);
        let mut out = vec![0.0; outputs.len()];
        let mut run = |k: usize| {
            assert_eq!(slave.set(&inputs, &values), Status::Ok);
            assert_eq!(
                slave.step(k as f64 * 1e-3, 1e-3),
                Status::Ok,
                "{unit}: {:?}",
                common::fmu::log_of(&slave.name)
            );
            assert_eq!(slave.get(&outputs, &mut out), Status::Ok);
        };
        run(0);
        let before = allocations();
        for k in 1..50 {
            run(k);
        }
        let during = allocations() - before;
        assert_eq!(during, 0, "{unit}: 49 steps allocated {during} times");
        // The same through fmi3, whole arrays at a time.
        let fmu3 = with_fmi3(fmu);
        let slave3 = fmu3.instantiate_in_process();
        let (inputs3, outputs3) = (fmu3.arrays_of(&inputs), fmu3.arrays_of(&outputs));
        let mut run3 = |k: usize| {
            assert_eq!(slave3.set(&inputs3, &values), Status::Ok);
            assert_eq!(slave3.step(k as f64 * 1e-3, 1e-3), Status::Ok, "{unit} (FMI 3.0)");
            assert_eq!(slave3.get(&outputs3, &mut out), Status::Ok);
        };
        run3(0);
        let before = allocations();
        for k in 1..50 {
            run3(k);
        }
        let during = allocations() - before;
        assert_eq!(during, 0, "{unit}: 49 fmi3 steps allocated {during} times");
    }
}
