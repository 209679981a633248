//! `robofmu.export`: the units and systems of one export, written as `robofmu export` writes them.

use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use robofmu::design::{ExportPlan, ExportRequest, InputError, RobotSource};
use robofmu::package::{FmiVersion, linux_library};
use std::path::PathBuf;

/// Writes the FMUs and systems into `out` with `library` (the package's librobofmu.so)
/// in every FMU; returns the files written and the notes the user should read.
#[pyfunction]
#[pyo3(signature = (library, out, robot=None, tip=None, drives=None, task="pose", name=None, q0=None,
                    params=None, step=robofmu::contract::DEFAULT_STEP_SIZE, stop=None,
                    trajectory_table=None, table_end="hold", fmi="both", force=false))]
#[allow(clippy::too_many_arguments)]
pub fn export(
    py: Python<'_>,
    library: PathBuf,
    out: PathBuf,
    robot: Option<PathBuf>,
    tip: Option<String>,
    drives: Option<PathBuf>,
    task: &str,
    name: Option<String>,
    q0: Option<Vec<f64>>,
    params: Option<PathBuf>,
    step: f64,
    stop: Option<f64>,
    trajectory_table: Option<PathBuf>,
    table_end: &str,
    fmi: &str,
    force: bool,
) -> PyResult<(Vec<PathBuf>, Vec<String>)> {
    let task = task.parse().map_err(PyValueError::new_err)?;
    let table_end = table_end
        .parse()
        .map_err(|e| PyValueError::new_err(format!("table_end: {e}")))?;
    let versions = FmiVersion::parse_selection(fmi).map_err(PyValueError::new_err)?;
    py.detach(|| {
        let loaded = RobotSource {
            urdf: robot,
            tip,
            drives,
        }
        .load()
        .map_err(PyValueError::new_err)?;
        let request = ExportRequest {
            task,
            name: name.as_deref(),
            q0: q0.as_deref(),
            design: params.as_deref(),
            step,
            stop,
            table: trajectory_table.as_deref().map(|path| (path, table_end)),
        };
        let plan = ExportPlan::new(&loaded, &request).map_err(|e| match e {
            InputError::Invalid(_) => PyValueError::new_err(e.to_string()),
            InputError::Failed(_) => PyRuntimeError::new_err(e.to_string()),
        })?;
        let library = linux_library(Some(&library)).map_err(PyRuntimeError::new_err)?;
        let written = plan
            .closed_loop(&loaded, force, &versions)
            .write(&[library], &out)
            .map_err(PyRuntimeError::new_err)?;
        let notes = loaded.notes.iter().chain(&loaded.gain_notes).cloned();
        let warnings = loaded.robot.warnings.iter().map(ToString::to_string);
        Ok((
            written.into_iter().map(|w| w.path).collect(),
            notes.chain(warnings).collect(),
        ))
    })
}
