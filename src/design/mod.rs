//! The design layer: everything that turns a robot, a task and the user's options into a
//! design — the loop's start on the trajectory, the export's defaults or a design file,
//! practical gains, the paper's tuning, the sharper certificate and the design file
//! written — with a typed API that every front end (the CLI, tests, a batch runner)
//! calls. Results give their JSON (`to_json`), the form `--json` prints and scripts read,
//! and their tables (`table`), for people.

mod bounds_table;
mod certificate;
mod certificate_table;
mod export_plan;
mod input;
mod inspection;
mod json;
mod paper;
mod paper_table;
mod practical;
mod practical_table;
mod robot_source;
mod start;
mod table;

pub use bounds_table::bounds_table;
pub use certificate::{CertificateRequest, CertificateRun, FREE_JOINT_BOX, RegionCertificate};
pub use export_plan::{
    ExportPlan, ExportRequest, LoopSource, default_name, default_stop_time, read_design, read_design_for,
};
pub use input::{DesignInput, InputError};
pub use inspection::{Inspection, inspect};
pub use json::{bounds_json, merge};
pub use paper::{
    DriveLimits, REDUNDANT_CAVEAT, paper_certificate, paper_design_file, tune_paper, tuned_json,
};
pub use paper_table::{rounds_table, tuned_table};
pub use practical::{Conditions, LOWERED_KI_FRACTION, Observed, Practical, practical};
pub use robot_source::{AUTO_DRIVES, LoadedRobot, RobotSource};
pub use start::start_on_trajectory;
pub use table::{significant, vector};
