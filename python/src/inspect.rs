//! `robofmu.inspect`: the model at one state, what `robofmu inspect --q` prints.

use nalgebra::Vector3;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use robofmu::design::{RobotSource, inspect as at_state};
use std::path::PathBuf;

/// The model of `robot` at (q, qd, qdd, tau) as `robofmu inspect --q` prints its JSON, and
/// the warnings (notes on the chain, a singular task Jacobian).
#[pyfunction]
#[pyo3(signature = (q, robot=None, tip=None, drives=None, task="pose", qd=None, qdd=None, tau=None,
                    gravity=[0.0, 0.0, -9.81]))]
#[allow(clippy::too_many_arguments)]
pub fn inspect(
    q: Vec<f64>,
    robot: Option<PathBuf>,
    tip: Option<String>,
    drives: Option<PathBuf>,
    task: &str,
    qd: Option<Vec<f64>>,
    qdd: Option<Vec<f64>>,
    tau: Option<Vec<f64>>,
    gravity: [f64; 3],
) -> PyResult<(String, Vec<String>)> {
    let task = task.parse().map_err(PyValueError::new_err)?;
    let mut loaded = RobotSource {
        urdf: robot,
        tip,
        drives,
    }
    .load()
    .map_err(PyValueError::new_err)?;
    loaded.robot.gravity = Vector3::from(gravity);
    let zeros = vec![0.0; loaded.robot.dof()];
    let vectors = [
        ("q", &q[..]),
        ("qd", qd.as_deref().unwrap_or(&zeros)),
        ("qdd", qdd.as_deref().unwrap_or(&zeros)),
        ("tau", tau.as_deref().unwrap_or(&zeros)),
    ];
    for (name, v) in vectors {
        loaded
            .robot
            .check_len(name, v)
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
    }
    let [(_, q), (_, qd), (_, qdd), (_, tau)] = vectors;
    let inspection = at_state(&loaded.robot, task, q, qd, qdd, tau);
    let model_warnings = loaded.robot.warnings.iter().map(ToString::to_string);
    let warnings = loaded
        .notes
        .into_iter()
        .chain(model_warnings)
        .chain(inspection.singular);
    Ok((inspection.json.to_string(), warnings.collect()))
}
