//! `robofmu simulate`: a co-simulation master for SSP systems of FMI 2.0 and FMI 3.0
//! Co-Simulation FMUs (either, or both in one system), robofmu's or anyone's, imported
//! with the `fmi` crate. The
//! wiring comes from the system description alone; robofmu's systems add an
//! annotation that names the closed loop's signals, so that the run can be judged.

pub mod allocation_count;
mod axis;
mod batch;
mod call_result;
mod component;
mod drive_check;
mod exchange;
mod fmi3_import;
mod fmi3_instance;
// The process host of `--isolate` needs Unix (the Windows build is the FMUs' DLL alone).
#[cfg(unix)]
mod fmu_host;
#[cfg(unix)]
mod host_protocol;
#[cfg(unix)]
mod isolated;
#[cfg_attr(not(unix), path = "isolated_unsupported.rs")]
#[cfg(not(unix))]
mod isolated;
mod isolation;
mod linear_ticks;
mod log_capture;
mod log_ticks;
mod model;
mod model_fmi3;
mod parameters;
mod plot;
mod plot_panel;
mod recorder;
mod rollback;
mod run;
mod summary;
mod system;
mod torque_scale;
mod tracking;
mod unpacked;
mod wiring;

pub use batch::{Batch, BatchRun, result_line};
#[cfg(unix)]
pub use fmu_host::serve_fmu;
#[cfg(not(unix))]
pub use isolated::serve_fmu;
pub use isolation::{HOST_COMMAND, Isolation};
pub use plot::{Figure, PlotColumns, plot};
pub use recorder::Recorder;
pub use rollback::{RetriedStep, RetriedSteps};
pub use run::{Failure, Scheme, Statistics};
pub use summary::Rates;
pub use system::{LoadedSystem, load_system};
pub use tracking::{Extremes, Tracking};

use crate::contract::{DesignFile, SETTINGS_FILE, URDF_FILE};
use crate::progress::Progress;
use crate::ssp::{ClosedLoop, Role};
use component::Component;
use drive_check::StepLimitMemo;
use exchange::Exchange;
use rollback::Rollback;
use std::path::Path;
use tracking::{Probe, role_variables};

pub struct Request<'a> {
    pub system: &'a Path,
    pub scheme: Scheme,
    /// Communication step [default: the system's].
    pub step: Option<f64>,
    /// Stop time [default: the system's].
    pub stop: Option<f64>,
    pub design: Option<&'a DesignFile>,
    /// `COMPONENT.VARIABLE=VALUE` settings.
    pub settings: &'a [String],
    /// Record one point in this many (None: no record, unless `record_interval`).
    pub record_every: Option<usize>,
    /// Without `record_every`: record a point at least every this many seconds of
    /// simulated time (one in ceil(interval / step)), e.g. the frames of a replay.
    pub record_interval: Option<f64>,
    /// The time from which the settled metrics are taken (None: the last quarter).
    pub settle: Option<f64>,
    /// Refuse to run drive gains past the separate pair's step limit (else a warning).
    pub strict: bool,
    /// Take a step that fails (Discard or Error, or an output not finite) again as two
    /// of half the length, each again so, up to this many halvings (0: a failed step
    /// ends the run). Every FMU must be FMI 2.0 and declare canGetAndSetFMUstate.
    pub retry: u32,
    /// Run FMUs in processes of their own, each call timed out and the memory limited
    /// (None: every FMU in this process).
    pub isolation: Option<Isolation>,
}

pub struct Report {
    pub system: String,
    pub components: Vec<String>,
    pub scheme: Scheme,
    pub step: f64,
    pub steps: usize,
    /// The sweep order (component names), and the algebraic loops broken.
    pub order: Vec<String>,
    pub broken_loops: Vec<String>,
    pub statistics: Statistics,
    /// The steps that failed and were taken again in shorter steps (`--retry`).
    pub retried: RetriedSteps,
    pub tracking: Option<Tracking>,
    pub recorder: Option<Recorder>,
    pub plot_columns: Option<PlotColumns>,
    /// Why the run ended early (what was computed up to then is still here).
    pub failure: Option<Failure>,
    /// A bound guarantee was not checked: `--set` changed the values it was made for.
    pub guarantee_set_aside: bool,
    /// What the user should know about the values the run started with.
    pub warnings: Vec<String>,
    /// The robot of a robofmu plant (the component with the joint positions), as its
    /// resources hold it: for a replay of the run.
    pub robot: Option<RobotResources>,
}

/// A robofmu FMU's `resources/export.json` and `resources/robot.urdf`, as text.
pub struct RobotResources {
    pub settings: String,
    pub urdf: String,
}

/// Whether a `COMPONENT.VARIABLE=VALUE` setting changes what a guarantee was made for:
/// anything but the start state (whose size the guarantee states as z0) and the
/// integrators' step.
fn changes_the_design(setting: &str) -> bool {
    const KEEP_THE_GUARANTEE: [&str; 4] = ["q0", "qd0", "xi0", "max_step"];
    let name = setting.split('=').next().unwrap_or_default();
    let variable = name.rsplit('.').next().unwrap_or_default();
    let base = variable.split('[').next().unwrap_or_default();
    !KEEP_THE_GUARANTEE.contains(&base)
}

/// The closed loop's role variables that are not outputs: read every step besides them.
fn extra_variables(
    loop_: Option<&ClosedLoop>,
    components: &[Component],
) -> Result<Vec<(usize, usize)>, String> {
    let mut extras = Vec::new();
    if let Some(loop_) = loop_ {
        for role in Role::ALL {
            for (c, k) in role_variables(loop_, role, components)?.unwrap_or_default() {
                let variable = &components[c].model.variables[k];
                if variable.causality != "output" && !extras.contains(&(c, k)) {
                    extras.push((c, k));
                }
            }
        }
    }
    Ok(extras)
}

fn positive(value: f64, what: &str) -> Result<f64, SimulateError> {
    if value > 0.0 && value.is_finite() {
        Ok(value)
    } else {
        Err(SimulateError::Usage(format!(
            "{what} {value} must be a finite number > 0"
        )))
    }
}

/// Why a system did not run.
#[derive(Debug)]
pub enum SimulateError {
    /// The request must change: a value out of range, an unknown variable, a file of
    /// the wrong kind.
    Usage(String),
    /// The system could not be loaded or set up.
    Failed(String),
}

impl From<String> for SimulateError {
    fn from(message: String) -> Self {
        SimulateError::Failed(message)
    }
}

impl std::fmt::Display for SimulateError {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        match self {
            SimulateError::Usage(message) | SimulateError::Failed(message) => f.write_str(message),
        }
    }
}

/// Runs the system of `request`, telling `progress` how far it has got.
pub fn simulate(request: &Request, progress: &mut dyn Progress) -> Result<Report, SimulateError> {
    simulate_loaded(&load_system(request.system)?, request, progress)
}

/// Runs `system` (loaded from `request.system`) as `request` says, with fresh instances
/// of its components, freed when the run ends.
pub fn simulate_loaded(
    system: &LoadedSystem,
    request: &Request,
    progress: &mut dyn Progress,
) -> Result<Report, SimulateError> {
    log_capture::install();
    let mut memo = StepLimitMemo::default();
    let mut components = system.instantiate(request.isolation.as_ref())?;
    run_instances(system, &mut components, request, &mut memo, progress)
}

/// Runs `system` on `components`, its instances as they are after instantiation (or a
/// reset); `memo` keeps what the step-limit check can reuse from the system's last run.
fn run_instances(
    system: &LoadedSystem,
    components: &mut [Component],
    request: &Request,
    memo: &mut StepLimitMemo,
    progress: &mut dyn Progress,
) -> Result<Report, SimulateError> {
    let at = request.system.display().to_string();
    if request.retry > 0
        && let Some(why) = rollback::refusal(components, request.retry)
    {
        return Err(SimulateError::Usage(why));
    }
    let experiment = system.description.experiment;
    let step = positive(
        request.step.or(experiment.step_size).ok_or_else(|| {
            SimulateError::Usage(format!(
                "{at} gives no step size (no OSP FixedStepAlgorithm annotation): give --step"
            ))
        })?,
        "the step",
    )?;
    let start = experiment.start_time;
    let stop = request
        .stop
        .or(experiment.stop_time)
        .ok_or_else(|| SimulateError::Usage(format!("{at} gives no stop time: give --stop")))?;
    if !(stop > start && stop.is_finite()) {
        return Err(SimulateError::Usage(format!(
            "the stop time {stop} must be after the start time {start}"
        )));
    }
    // Communication points t_k = start + k h; the last one reaches stop within rounding.
    let steps = ((stop - start) / step - 1e-9).ceil().max(1.0) as usize;
    let end = start + steps as f64 * step;

    let wiring = wiring::wire(&system.description, components)?;
    let mut assignments = parameters::from_bindings(
        components,
        &system.parameters,
        &system.system_parameters,
        &system.description.units,
    )?;
    let overrides = assignments.len();
    if let Some(design) = request.design {
        assignments.extend(parameters::from_design(components, design)?);
    }
    for setting in request.settings {
        assignments.push(parameters::from_setting(components, setting).map_err(SimulateError::Usage)?);
    }
    let integral_starts = drive_check::integral_starts(components, &assignments, overrides);
    assignments.extend(integral_starts);
    parameters::apply(components, &assignments)?;
    for c in components.iter_mut() {
        let setup = c.setup(start, Some(end));
        setup.map_err(|e| initialization_failed(c, &e, " at initialization"))?;
    }
    for c in components.iter_mut() {
        let exit = c.exit_initialization();
        exit.map_err(|e| initialization_failed(c, &e, ""))?;
    }

    let mut warnings = Vec::new();
    match drive_check::step_limit_violation(components, step, request.scheme, memo) {
        Ok(None) => {}
        Ok(Some(violation)) if request.strict => {
            return Err(SimulateError::Failed(format!("{violation} (--strict)")));
        }
        Ok(Some(violation)) => warnings.push(violation),
        Err(why) => warnings.push(format!(
            "the step limit of the drive gains was not checked: {why}"
        )),
    }
    let closed_loop = system.description.closed_loop.as_ref();
    let extras = extra_variables(closed_loop, components)?;
    let mut exchange = Exchange::new(
        components,
        &wiring.links,
        &extras,
        request.scheme == Scheme::Jacobi,
    );
    let probe = |c: usize, k: usize| match exchange.output_slot(c, k) {
        Some(slot) => Probe::Output(slot),
        None => Probe::Extra(
            exchange
                .extra_slot(c, k)
                .expect("role variables are read as extras"),
        ),
    };
    let bound = request
        .design
        .and_then(|d| d.guarantee.clone())
        .or_else(|| closed_loop.and_then(|l| l.guarantee.clone()));
    let guarantee_set_aside = bound.is_some() && request.settings.iter().any(|s| changes_the_design(s));
    let guarantee = bound.filter(|_| !guarantee_set_aside);
    let mut tracking = match closed_loop {
        Some(loop_) => Tracking::new(
            loop_,
            components,
            &probe,
            start,
            end,
            request.settle,
            guarantee.clone(),
        )?,
        None => None,
    };
    let every = request.record_every.or_else(|| {
        request
            .record_interval
            .map(|dt| ((dt / step - 1e-9).ceil() as usize).max(1))
    });
    let mut recorder = match every {
        Some(every) => Some(Recorder::new(components, &exchange, steps + 1, every)?),
        None => None,
    };
    let plot_columns = match (closed_loop, &recorder) {
        (Some(loop_), Some(recorder)) => {
            let limits = torque_limits(loop_, components);
            let mut columns = plot_columns(loop_, components, &probe, recorder, exchange.outputs.len())?;
            columns.torque_limits = limits;
            Some(columns)
        }
        _ => None,
    };
    let robot = robot_resources(closed_loop, components);
    let timing = run::Timing { start, step, steps };
    let mut rollback = match request.retry {
        0 => None,
        halvings => Some(Rollback::new(components, &exchange, halvings)?),
    };
    let (order, scheme, grid) = (&wiring.order, request.scheme, &timing);
    let mut retrying = rollback
        .as_mut()
        .map(|rollback| move |master: &mut run::Master, k| rollback.advance(master, order, scheme, grid, k));
    let mut observe = |t: f64, x: &Exchange| {
        if let Some(tracking) = &mut tracking {
            tracking.observe(t, x);
        }
        if let Some(recorder) = &mut recorder {
            recorder.observe(t, x);
        }
    };
    let (statistics, failure) = run::run(
        components,
        &wiring,
        &mut exchange,
        request.scheme,
        &timing,
        retrying.as_mut().map(|r| r as &mut run::RetryingStep),
        progress,
        &mut observe,
    );
    let retried = rollback.map(Rollback::into_retried).unwrap_or_default();
    if failure.is_none() {
        for c in components.iter_mut() {
            c.terminate();
        }
    }
    Ok(Report {
        system: system.description.name.clone(),
        components: components.iter().map(|c| c.name.clone()).collect(),
        scheme: request.scheme,
        step,
        steps,
        order: wiring.order.iter().map(|&c| components[c].name.clone()).collect(),
        broken_loops: wiring.broken_loops,
        statistics,
        retried,
        tracking,
        recorder,
        plot_columns,
        failure,
        guarantee_set_aside,
        warnings,
        robot,
    })
}

/// Why component `c`'s call `e` failed (`when`), with its last log line, and how its
/// process ended if it was isolated and did.
fn initialization_failed(c: &Component, e: &component::CallError, when: &str) -> String {
    let lines = log_capture::last_lines(&c.name);
    format!(
        "component '{}': {} failed{when}{}{}",
        c.name,
        e.call,
        c.ended().map(|how| format!(" ({how})")).unwrap_or_default(),
        lines.last().map(|l| format!(": {l}")).unwrap_or_default()
    )
}

/// The resources of the component holding the closed loop's joint positions, when it
/// is robofmu's.
fn robot_resources(loop_: Option<&ClosedLoop>, components: &[Component]) -> Option<RobotResources> {
    let signal = loop_?.signals.iter().find(|s| s.role == Role::JointPosition)?;
    let component = components.iter().find(|c| c.name == signal.component)?;
    let resources = component.directory.join("resources");
    Some(RobotResources {
        settings: std::fs::read_to_string(resources.join(SETTINGS_FILE)).ok()?,
        urdf: std::fs::read_to_string(resources.join(URDF_FILE)).ok()?,
    })
}

fn plot_columns(
    loop_: &ClosedLoop,
    components: &[Component],
    probe: &dyn Fn(usize, usize) -> Probe,
    recorder: &Recorder,
    outputs: usize,
) -> Result<PlotColumns, String> {
    let columns = |role| -> Result<Option<Vec<usize>>, String> {
        Ok(role_variables(loop_, role, components)?.map(|v| {
            v.iter()
                .map(|&(c, k)| recorder.column(probe(c, k), outputs))
                .collect()
        }))
    };
    let task: Option<crate::kinematics::TaskSpace> = loop_.target.task.parse().ok();
    let task_error = columns(Role::TaskError)?
        .unwrap_or_default()
        .into_iter()
        .enumerate()
        .map(|(j, c)| (c, task.is_some_and(|t| t.is_angle(j))))
        .collect();
    let units = |roles: &[Role]| -> Result<String, String> {
        let mut units: Vec<String> = Vec::new();
        let mut variables = Vec::new();
        for &role in roles {
            variables.extend(role_variables(loop_, role, components)?.unwrap_or_default());
        }
        for (c, k) in variables {
            let unit = components[c].model.variables[k]
                .unit
                .clone()
                .unwrap_or_else(|| "-".into());
            if !units.contains(&unit) {
                units.push(unit);
            }
        }
        Ok(units.join(", "))
    };
    Ok(PlotColumns {
        task_error,
        task_position: columns(Role::TaskPosition)?,
        desired_position: columns(Role::DesiredTaskPosition)?,
        joint_position: columns(Role::JointPosition)?,
        path_axes: match task {
            Some(task) if task.dim() >= 2 => [task.coordinate_name(0), task.coordinate_name(1)],
            _ => ["x1", "x2"],
        },
        joint_position_unit: units(&[Role::JointPosition])?,
        joint_torque: columns(Role::JointTorque)?,
        joint_torque_unit: units(&[Role::JointTorque])?,
        torque_limits: None,
        drive_integral: columns(Role::DriveIntegral)?,
        velocity_error: columns(Role::VelocityError)?,
        velocity_error_unit: units(&[Role::VelocityError])?,
        state_unit: units(&[Role::TaskError, Role::DriveIntegral, Role::VelocityError])?,
    })
}

/// The torque limits `tau_max[i]` of the unit that gives the loop's torques, as set up
/// (None for a unit without them, e.g. a third party's).
fn torque_limits(loop_: &ClosedLoop, components: &mut [Component]) -> Option<Vec<f64>> {
    let torques = role_variables(loop_, Role::JointTorque, components).ok()??;
    let c = torques.first()?.0;
    let model = &components[c].model;
    let vrs: Vec<u32> = (1..=torques.len())
        .map(|i| {
            model
                .index(&format!("tau_max[{i}]"))
                .map(|k| model.variables[k].vr)
        })
        .collect::<Option<_>>()?;
    let mut limits = vec![0.0; vrs.len()];
    components[c].get_real(&vrs, &mut limits).ok()?;
    Some(limits)
}
