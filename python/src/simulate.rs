//! `robofmu.simulate`: one run of a system through the library's master, every point recorded.

use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyBytes;
use robofmu::design::read_design;
use robofmu::master::{Request, SimulateError, simulate as run};
use robofmu::progress::Silent;
use std::path::PathBuf;

/// The record's column names and its rows as native-endian f64 bytes, the summary as
/// `--json` prints it, the warnings, and why the run stopped early (None when it ran to the end).
type Run = (Vec<String>, Py<PyBytes>, String, Vec<String>, Option<String>);

/// Runs `system` with `settings` (COMPONENT.VARIABLE=VALUE, as `--set` takes them).
#[pyfunction]
#[pyo3(signature = (system, settings, stop=None, step=None, master="gauss-seidel", params=None, settle=None, strict=false))]
#[allow(clippy::too_many_arguments)]
pub fn simulate(
    py: Python<'_>,
    system: PathBuf,
    settings: Vec<String>,
    stop: Option<f64>,
    step: Option<f64>,
    master: &str,
    params: Option<PathBuf>,
    settle: Option<f64>,
    strict: bool,
) -> PyResult<Run> {
    let scheme = master.parse().map_err(PyValueError::new_err)?;
    let report = py.detach(|| {
        let design = params
            .as_deref()
            .map(read_design)
            .transpose()
            .map_err(PyValueError::new_err)?;
        let request = Request {
            system: &system,
            scheme,
            step,
            stop,
            design: design.as_ref(),
            settings: &settings,
            record_every: Some(1),
            record_interval: None,
            settle,
            strict,
            retry: 0,
            isolation: None,
        };
        run(&request, &mut Silent).map_err(|e| match e {
            SimulateError::Usage(message) => PyValueError::new_err(message),
            SimulateError::Failed(message) => PyRuntimeError::new_err(message),
        })
    })?;
    let recorder = report
        .recorder
        .as_ref()
        .expect("a run asked to record every point has a record");
    let bytes: Vec<u8> = recorder.values.iter().flat_map(|v| v.to_ne_bytes()).collect();
    let warnings = report
        .broken_loops
        .iter()
        .chain(&report.warnings)
        .cloned()
        .collect();
    Ok((
        recorder.columns.clone(),
        PyBytes::new(py, &bytes).unbind(),
        report.to_json().to_string(),
        warnings,
        report.failure.as_ref().map(|f| f.to_string()),
    ))
}
