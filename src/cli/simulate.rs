//! `robofmu simulate`: runs an SSP system of FMI 2.0 and 3.0 Co-Simulation FMUs.

use super::animate::write_page;
use super::bounded_lines::next_line;
use super::progress_bar::with_progress;
use super::{USAGE_ERROR, fail};
use robofmu::contract::DesignFile;
use robofmu::design::read_design;
use robofmu::master::{
    Batch, BatchRun, Extremes, Isolation, Report, Request, Scheme, SimulateError, plot, result_line, simulate,
};
use robofmu::progress::Silent;
use robofmu::replay::{FRAME_RATE, ReplayRequest, RunTable, replay, robot_of_run};
use std::collections::HashMap;
use std::io::{BufRead, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Run a system (an .ssp, a folder with SystemStructure.ssd, or the .ssd) of FMI 2.0
/// or FMI 3.0 Co-Simulation FMUs (or both), robofmu's or anyone's, with a fixed
/// communication step. The system names an FMI 3.0 array's elements as FMI 2.0 names
/// scalars, q[1], q[2], ... (SSP 1.0 connects scalars).
///
/// The wiring comes from the system's connections (with their linear
/// transformations and unit conversions), parameters from its bindings (.ssv files or
/// inline values, with prefixes, .ssm or inline mappings and unit conversions). Input
/// that must change exits with code 2. The Gauss-Seidel sweep order
/// follows each FMU's ModelStructure; an algebraic loop (an output without
/// dependencies counts as depending on every input) is broken by a one-step delay,
/// with a warning that names it. Every status worse than a warning and every
/// output that is not finite stops the run with the component, the call, the time
/// and the FMU's last log lines (exit code 1); what was computed until then is still
/// written. For a system of robofmu's, the tracking result is printed.
///
/// An .ssp and its FMUs are unpacked once per content into a cache folder that
/// concurrent runs share: $ROBOFMU_CACHE (off: unpack privately for each run), else
/// $XDG_CACHE_HOME/robofmu, else ~/.cache/robofmu; the 64 most recently used entries are
/// kept, none unused for 30 days.
#[derive(clap::Args, Debug)]
pub struct SimulateArgs {
    /// The system: .ssp, a folder holding SystemStructure.ssd, or the .ssd.
    system: PathBuf,
    /// Stop time (s) [default: the system's DefaultExperiment stopTime].
    #[arg(long, value_name = "T")]
    stop: Option<f64>,
    /// Communication step (s) [default: the system's OSP FixedStepAlgorithm baseStepSize].
    #[arg(long, value_name = "H")]
    step: Option<f64>,
    /// gauss-seidel: components in order, each reading the others' outputs of this
    /// point; jacobi: every component reads the outputs of the previous step.
    #[arg(long, default_value = "gauss-seidel", value_parser = ["gauss-seidel", "jacobi"])]
    master: String,
    /// Set a value before initialization, after the .ssv files and --params, e.g.
    /// --set Rmrc.K[1]=5 (repeatable). A bound guarantee is then not checked, unless only
    /// the start state (q0, qd0, xi0) or max_step is set.
    #[arg(long, value_name = "COMPONENT.VARIABLE=VALUE")]
    set: Vec<String>,
    /// A design from `robofmu tune --params-out` for the system's robofmu units:
    /// refused if made for another robot, tip or task; the run starts from its q0.
    #[arg(long, value_name = "FILE")]
    params: Option<PathBuf>,
    /// Write every recorded point: time, then component.variable of every output.
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Draw the task error, path, joint positions, torques and |z| (with the
    /// guarantee's sigma and c when a design is bound) as PNG.
    #[arg(long, value_name = "FILE.png")]
    plot: Option<PathBuf>,
    /// Write a 3D replay of the run as one HTML page that opens offline in any browser
    /// (see `robofmu animate --help`): the robot and task from the plant's resources
    /// (a robofmu system's), one point about every 1/60 s recorded.
    #[arg(long, value_name = "RUN.html")]
    animate: Option<PathBuf>,
    /// A folder to find the replay's meshes in (see `robofmu animate --help`; repeatable).
    #[arg(long, value_name = "DIR", requires = "animate")]
    mesh_path: Vec<PathBuf>,
    /// Run the system once per line of RUNS.jsonl (`-`: standard input), each line a JSON
    /// object of what the run changes: "set" (an object of COMPONENT.VARIABLE values, or a
    /// list of --set strings), "stop", "step", "settle", "master", "params" (a design
    /// file), and a "key" given back; the options given here are every run's defaults.
    /// The system is read and its FMUs loaded once; each run gets fresh instances and
    /// prints one line, in order: its --json summary with its key, or its key and the
    /// "error" that stopped it.
    #[arg(long, value_name = "RUNS.jsonl", conflicts_with_all = ["csv", "plot", "animate", "json"])]
    batch: Option<PathBuf>,
    /// Record one communication point in N for --csv and --plot.
    #[arg(long, value_name = "N", default_value_t = 1)]
    record_every: usize,
    /// The time from which the settled (ultimate) errors are taken [default: the last
    /// quarter of the run].
    #[arg(long, value_name = "T")]
    settle: Option<f64>,
    /// Print the summary as one JSON object.
    #[arg(long)]
    json: bool,
    /// Refuse to run when the drive gains (after --set and --params) put a robofmu PiDrive + Manipulator pair past its co-simulation step limit at this step and master; without it, that is a warning naming the joint. Gains set without xi0 always get xi0 = (old Ki xi0) / new Ki, so that the integral starts with the torque the system's files gave it (g(q0) in an export)
    #[arg(long)]
    strict: bool,
    /// Take a step again that an FMU refuses (Discard or Error) or after which an output
    /// is not finite: every FMU's state is restored and the step taken as two of h/2, each
    /// again so, up to N halvings; then the grid resumes (the record and tracking keep the
    /// grid's points). Needs FMI 2.0 FMUs that declare canGetAndSetFMUstate; the summary
    /// counts the retried steps. 0: a failed step ends the run.
    #[arg(long, value_name = "N", default_value_t = 0)]
    retry: u32,
    /// Run each FMU that robofmu did not generate (its generationTool) in a process of
    /// its own: a segfault, an abort, a call that hangs past --call-timeout or an FMU
    /// that runs out of --memory-limit then ends only that process, and the run stops
    /// with the component, the call, the time, how the process ended and its last log
    /// lines (exit code 1), what was computed until then still written. Each call of an
    /// isolated FMU then crosses a pipe, 12 to 35 us on a busy 2-core machine: the CICESE
    /// System isolated whole (--isolate-all, 12 calls a step) ran 6,700 steps/s instead
    /// of 240,000, 145 us more per step; with a PythonFMU velocity PI isolated alone (4
    /// calls a step), 4,000 instead of 9,000, 130 us more (BENCHMARKS.md).
    #[arg(long)]
    isolate: bool,
    /// As --isolate, for every FMU, robofmu's too.
    #[arg(long)]
    isolate_all: bool,
    /// With --isolate: the longest one FMU call may take before its process is killed.
    #[arg(long, value_name = "SECONDS", default_value_t = 10.0)]
    call_timeout: f64,
    /// With --isolate: the address space each FMU's process may use (RLIMIT_AS).
    #[arg(long, value_name = "MB", default_value_t = 4096)]
    memory_limit: u64,
}

/// The isolation `args` ask for, or why it cannot be had.
fn isolation(args: &SimulateArgs) -> Result<Option<Isolation>, String> {
    if !(args.isolate || args.isolate_all) {
        return Ok(None);
    }
    if !(args.call_timeout > 0.0 && args.call_timeout.is_finite()) {
        return Err(format!(
            "--call-timeout {} must be a finite number of seconds > 0",
            args.call_timeout
        ));
    }
    if args.memory_limit == 0 {
        return Err("--memory-limit must be at least 1 MB".into());
    }
    let host = std::env::current_exe().map_err(|e| {
        format!("--isolate runs FMUs in processes of this program, which cannot be found: {e}")
    })?;
    Ok(Some(Isolation {
        host,
        all: args.isolate_all,
        call_timeout: std::time::Duration::from_secs_f64(args.call_timeout),
        memory_limit_mb: args.memory_limit,
    }))
}

pub fn run(args: &SimulateArgs) -> ExitCode {
    if args.record_every == 0 {
        return fail("--record-every must be at least 1", USAGE_ERROR);
    }
    let isolation = match isolation(args) {
        Ok(isolation) => isolation,
        Err(message) => return fail(message, USAGE_ERROR),
    };
    if let Some(runs) = &args.batch {
        return run_batch(args, runs, isolation);
    }
    let design = match &args.params {
        Some(path) => match read_design(path) {
            Ok(design) => Some(design),
            Err(message) => return fail(message, 1),
        },
        None => None,
    };
    let request = Request {
        system: &args.system,
        scheme: scheme(&args.master),
        step: args.step,
        stop: args.stop,
        design: design.as_ref(),
        settings: &args.set,
        record_every: (args.csv.is_some() || args.plot.is_some()).then_some(args.record_every),
        record_interval: args.animate.is_some().then_some(1.0 / FRAME_RATE),
        settle: args.settle,
        strict: args.strict,
        retry: args.retry,
        isolation,
    };
    let report = with_progress(|progress| simulate(&request, progress));
    let report = match report {
        Ok(report) => report,
        Err(SimulateError::Usage(message)) => return fail(message, USAGE_ERROR),
        Err(SimulateError::Failed(message)) => return fail(message, 1),
    };
    for message in report.broken_loops.iter().chain(&report.warnings) {
        eprintln!("robofmu: warning: {message}");
    }
    let mut failed = false;
    let mut figure = None;
    if let (Some(path), Some(recorder)) = (&args.csv, &report.recorder) {
        match recorder.write_csv(path) {
            Ok(()) if !args.json => println!("wrote {}", path.display()),
            Ok(()) => {}
            Err(message) => {
                eprintln!("robofmu: error: {message}");
                failed = true;
            }
        }
    }
    if let (Some(path), Some(recorder), Some(columns)) = (&args.plot, &report.recorder, &report.plot_columns)
    {
        let title = format!(
            "{} ({}, h = {} s)",
            report.system,
            report.scheme.name(),
            report.step
        );
        let guarantee = report.tracking.as_ref().and_then(|t| t.guarantee.as_ref());
        match plot(path, &title, recorder, columns, guarantee) {
            Ok(drawn) => {
                if !args.json {
                    println!("wrote {}", path.display());
                }
                figure = Some(drawn);
            }
            Err(message) => {
                eprintln!("robofmu: error: {message}");
                failed = true;
            }
        }
    } else if args.plot.is_some() {
        eprintln!(
            "robofmu: warning: --plot needs the system's closed-loop annotation (robofmu's systems have one); no plot written"
        );
    }
    if let Some(out) = &args.animate
        && animate(&report, out, &args.mesh_path) != ExitCode::SUCCESS
    {
        failed = true;
    }
    if args.json {
        let mut json = report.to_json();
        if let Some(figure) = &figure {
            json["plot"] = figure.to_json();
        }
        println!("{json}");
    } else {
        print!("{}", summary(&report));
    }
    if let Some(failure) = &report.failure {
        return fail(format!("the run stopped: {failure}"), 1);
    }
    if failed {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    }
}

/// Runs every line of `runs` on the system loaded once, printing a line per run.
fn run_batch(args: &SimulateArgs, runs: &Path, isolation: Option<Isolation>) -> ExitCode {
    let mut batch = match Batch::load(&args.system) {
        Ok(batch) => batch,
        Err(SimulateError::Usage(message)) => return fail(message, USAGE_ERROR),
        Err(SimulateError::Failed(message)) => return fail(message, 1),
    };
    let mut input: Box<dyn BufRead> = if runs == Path::new("-") {
        Box::new(std::io::stdin().lock())
    } else {
        match std::fs::File::open(runs) {
            Ok(file) => Box::new(std::io::BufReader::new(file)),
            Err(e) => return fail(format!("cannot read {}: {e}", runs.display()), 1),
        }
    };
    let mut out = std::io::stdout().lock();
    let mut designs: HashMap<PathBuf, DesignFile> = HashMap::new();
    for k in 0.. {
        let line = match next_line(&mut *input, k + 1) {
            Ok(Some(line)) => line,
            Ok(None) => break,
            Err(e) => return fail(format!("{}: {e}", runs.display()), 1),
        };
        if line.trim().is_empty() {
            continue;
        }
        let key = serde_json::from_str::<serde_json::Value>(&line)
            .ok()
            .and_then(|v| v.get("key").cloned());
        let result = BatchRun::parse(&line, k + 1)
            .and_then(|run| batch_run(args, &mut batch, &run, &mut designs, isolation.clone()));
        let printed = writeln!(out, "{}", result_line(key.as_ref(), result)).and_then(|()| out.flush());
        if printed.is_err() {
            // The reader went away (e.g. a closed pipe): nothing more to say to anyone.
            return ExitCode::from(1);
        }
    }
    ExitCode::SUCCESS
}

/// One run of a batch: its summary, or why it did not run.
fn batch_run(
    args: &SimulateArgs,
    batch: &mut Batch,
    run: &BatchRun,
    designs: &mut HashMap<PathBuf, DesignFile>,
    isolation: Option<Isolation>,
) -> Result<serde_json::Value, String> {
    let params = run.params.as_ref().or(args.params.as_ref());
    let design = match params {
        Some(path) if !designs.contains_key(path) => {
            designs.insert(path.clone(), read_design(path)?);
            designs.get(path)
        }
        Some(path) => designs.get(path),
        None => None,
    };
    let settings: Vec<String> = args.set.iter().chain(&run.settings).cloned().collect();
    let request = Request {
        system: &args.system,
        scheme: run.scheme.unwrap_or_else(|| scheme(&args.master)),
        step: run.step.or(args.step),
        stop: run.stop.or(args.stop),
        design,
        settings: &settings,
        record_every: None,
        record_interval: None,
        settle: run.settle.or(args.settle),
        strict: args.strict,
        retry: args.retry,
        isolation,
    };
    let report = batch.run(&request, &mut Silent).map_err(|e| e.to_string())?;
    Ok(report.to_json())
}

fn scheme(master: &str) -> Scheme {
    master.parse().expect("clap checked the master's name")
}

/// Writes the replay of `report`'s run.
fn animate(report: &Report, out: &Path, mesh_folders: &[PathBuf]) -> ExitCode {
    let (Some(recorder), Some(resources)) = (&report.recorder, &report.robot) else {
        eprintln!(
            "robofmu: error: --animate needs a robofmu plant in the system (its resources name the robot); no replay written"
        );
        return ExitCode::from(1);
    };
    let (robot, task) = match robot_of_run(resources) {
        Ok(found) => found,
        Err(message) => return fail(message, 1),
    };
    let table = RunTable {
        columns: recorder.columns.clone(),
        values: recorder.values.clone(),
    };
    let request = ReplayRequest {
        title: format!(
            "{} ({}, h = {} s)",
            report.system,
            report.scheme.name(),
            report.step
        ),
        robot: &robot,
        urdf_text: &resources.urdf,
        urdf_folder: None,
        mesh_folders,
        task: Some(task),
        q_columns: None,
    };
    match replay(&table, &request) {
        Ok(replay) => write_page(&replay, out),
        Err(message) => fail(message, 1),
    }
}

fn summary(report: &Report) -> String {
    use std::fmt::Write;
    let rates = report.rates();
    let s = &report.statistics;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{}: {} master over {}, h = {} s, {} of {} steps",
        report.system,
        report.scheme.name(),
        report.order.join(" -> "),
        report.step,
        s.points.saturating_sub(1),
        report.steps
    );
    if let Some(t) = &report.tracking {
        let line = |name: &str, unit: &str, e: &Extremes| {
            let settled = if e.max_settled.is_nan() {
                "not reached".to_string()
            } else {
                format!("{:.3e} {unit}", e.max_settled)
            };
            format!(
                "  {name}: final {:.3e} {unit}, max {:.3e} {unit}, max from t = {} s {settled}\n",
                e.last, e.max, t.settled_after
            )
        };
        out += &line("task position error |x~|", "m", &t.position);
        if let Some(o) = &t.orientation {
            out += &line("task orientation error", "rad", o);
        }
        if let Some(peak) = &t.torque_peak {
            let items: Vec<String> = peak.iter().map(|p| format!("{p:.4}")).collect();
            let _ = writeln!(out, "  peak drive torque per joint: [{}]", items.join(", "));
        }
        if let (Some(z), Some(g)) = (&t.z, &t.guarantee) {
            let _ = writeln!(
                out,
                "  guarantee: max |z| {:.3e} <= sigma {:.3e}: {}; max |z| after T = {:.3} s {}",
                z.max,
                g.sigma,
                if z.max <= g.sigma { "holds" } else { "VIOLATED" },
                g.settling_time_sublevel,
                match t.z_after_settling {
                    Some(after) => format!(
                        "{after:.3e} <= c {:.3e}: {}",
                        g.c,
                        if after <= g.c { "holds" } else { "VIOLATED" }
                    ),
                    None => "(T is after the run)".into(),
                }
            );
        }
        if report.guarantee_set_aside {
            out += "  guarantee: not checked, --set changed the gains or the model it was made for\n";
        }
    }
    let _ = writeln!(
        out,
        "  wall time {:.3} s, {:.0} steps/s, {:.1} % inside the FMUs, {} heap allocations in the loop",
        rates.wall_seconds,
        rates.steps_per_second,
        100.0 * rates.inside_fmus,
        s.allocations
    );
    let retried = &report.retried;
    if let Some(first) = retried.first.first() {
        let deepest = retried.first.iter().map(|r| r.halvings).max().unwrap_or_default();
        let _ = writeln!(
            out,
            "  {} step(s) failed and were taken again in shorter steps (down to h / 2^{deepest} among the first {}), first from t = {} s",
            retried.count,
            retried.first.len(),
            first.time
        );
    }
    for w in &s.warnings {
        let _ = writeln!(
            out,
            "  warning: {} {} returned a warning {} time(s), first at t = {} s{}",
            w.component,
            w.call,
            w.count,
            w.time,
            w.log.as_ref().map(|l| format!(": {l}")).unwrap_or_default()
        );
    }
    out
}
