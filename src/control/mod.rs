//! The control scheme's laws shared by the FMUs and the tuning: the task trajectory,
//! the spline a table trajectory follows and the table itself.

pub mod spline;
pub mod trajectory;
pub mod trajectory_table;
