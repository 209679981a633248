//! `robofmu simulate`: runs an SSP system of FMI 2.0 Co-Simulation FMUs.

use super::{USAGE_ERROR, fail};
use crate::master::{Extremes, Report, Request, Scheme, Tracking, plot, simulate};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use robofmu::contract::DesignFile;
use serde_json::{Value, json};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Run a system (an .ssp, a folder with SystemStructure.ssd, or the .ssd) of FMI 2.0
/// Co-Simulation FMUs, robofmu's or anyone's, with a fixed communication step.
///
/// The wiring comes from the system's connections (with their linear
/// transformations), parameters from its .ssv files. The Gauss-Seidel sweep order
/// follows each FMU's ModelStructure; an algebraic loop (an output without
/// dependencies counts as depending on every input) is broken by a one-step delay,
/// with a warning that names it. Every status worse than fmi2Warning and every
/// output that is not finite stops the run with the component, the call, the time
/// and the FMU's last log lines (exit code 1); what was computed until then is still
/// written. For a system of robofmu's, the tracking result is printed.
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
}

fn read_design(path: &Path) -> Result<DesignFile, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
    // The sizes come from the design itself; the units check them against the FMUs.
    let value: Value =
        serde_json::from_str(&text).map_err(|e| format!("{}: not JSON: {e}", path.display()))?;
    let count = |section: &str, base: &str| {
        value[section].as_object().map_or(0, |s| {
            s.keys().filter(|k| k.starts_with(&format!("{base}["))).count()
        })
    };
    DesignFile::from_json(&text, count("Manipulator", "q0"), count("Rmrc", "K"))
        .map_err(|e| format!("{}: {e}", path.display()))
}

pub fn run(args: &SimulateArgs) -> ExitCode {
    if args.record_every == 0 {
        return fail("--record-every must be at least 1", USAGE_ERROR);
    }
    let design = match &args.params {
        Some(path) => match read_design(path) {
            Ok(design) => Some(design),
            Err(message) => return fail(message, 1),
        },
        None => None,
    };
    let interactive = std::io::stderr().is_terminal() && !args.json;
    let bar = interactive.then(|| {
        let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::stderr());
        bar.set_style(
            ProgressStyle::with_template("simulating [{bar:30}] {pos}/{len} steps ({elapsed}, {per_sec})")
                .expect("the template is valid")
                .progress_chars("=> "),
        );
        bar
    });
    let request = Request {
        system: &args.system,
        scheme: if args.master == "jacobi" {
            Scheme::Jacobi
        } else {
            Scheme::GaussSeidel
        },
        step: args.step,
        stop: args.stop,
        design: design.as_ref(),
        settings: &args.set,
        record_every: (args.csv.is_some() || args.plot.is_some()).then_some(args.record_every),
        settle: args.settle,
        progress: bar.as_ref(),
    };
    if let (Some(bar), Some(stop)) = (&bar, args.stop) {
        bar.set_length((stop / args.step.unwrap_or(1e-3)) as u64);
    }
    let report = match simulate(&request) {
        Ok(report) => report,
        Err(message) => return fail(message, 1),
    };
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    for message in &report.broken_loops {
        eprintln!("robofmu: warning: {message}");
    }
    let mut failed = false;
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
            scheme_name(report.scheme),
            report.step
        );
        let guarantee = report.tracking.as_ref().and_then(|t| t.guarantee.as_ref());
        match plot(path, &title, recorder, columns, guarantee) {
            Ok(()) if !args.json => println!("wrote {}", path.display()),
            Ok(()) => {}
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
    if args.json {
        println!("{}", summary_json(&report));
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

fn scheme_name(scheme: Scheme) -> &'static str {
    match scheme {
        Scheme::GaussSeidel => "Gauss-Seidel",
        Scheme::Jacobi => "Jacobi",
    }
}

fn rates(report: &Report) -> (f64, f64, f64) {
    let s = &report.statistics;
    let wall = s.loop_time.as_secs_f64();
    let steps = s.points.saturating_sub(1) as f64;
    let inside = if wall > 0.0 {
        s.inside_fmus.as_secs_f64() / wall
    } else {
        0.0
    };
    (wall, if wall > 0.0 { steps / wall } else { 0.0 }, inside)
}

fn extremes_json(e: &Extremes) -> Value {
    json!({"final": e.last, "max": e.max, "max_settled": e.max_settled})
}

fn tracking_json(t: &Tracking) -> Value {
    json!({
        "settled_from": t.settled_after,
        "position_error": extremes_json(&t.position),
        "orientation_error": t.orientation.as_ref().map(extremes_json),
        "z": t.z.as_ref().map(extremes_json),
        "torque_peak": t.torque_peak,
        "guarantee": t.guarantee.as_ref().map(|g| json!({
            "sigma": g.sigma, "c": g.c, "T_sublevel": g.settling_time_sublevel, "z0": g.z0,
            "sigma_holds": t.z.as_ref().map(|z| z.max <= g.sigma),
            "max_z_after_T": t.z_after_settling,
            "c_holds": t.z_after_settling.map(|z| z <= g.c),
        })),
    })
}

fn summary_json(report: &Report) -> Value {
    let (wall, rate, inside) = rates(report);
    let s = &report.statistics;
    json!({
        "system": report.system,
        "components": report.components,
        "master": scheme_name(report.scheme),
        "order": report.order,
        "algebraic_loops": report.broken_loops,
        "step": report.step,
        "steps": report.steps,
        "points": s.points,
        "wall_seconds": wall,
        "steps_per_second": rate,
        "inside_fmus_share": inside,
        "allocations_in_loop": s.allocations,
        "warnings": s.warnings.iter().map(|w| json!({
            "component": w.component, "call": w.call, "time": w.time, "count": w.count, "log": w.log,
        })).collect::<Vec<_>>(),
        "tracking": report.tracking.as_ref().map(tracking_json),
        "guarantee_set_aside": report.guarantee_set_aside,
        "failure": report.failure.as_ref().map(|f| json!({
            "component": f.component, "call": f.call, "time": f.time, "what": f.what, "log": f.log,
        })),
    })
}

fn summary(report: &Report) -> String {
    use std::fmt::Write;
    let (wall, rate, inside) = rates(report);
    let s = &report.statistics;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{}: {} master over {}, h = {} s, {} of {} steps",
        report.system,
        scheme_name(report.scheme),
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
        "  wall time {wall:.3} s, {rate:.0} steps/s, {:.1} % inside the FMUs, {} heap allocations in the loop",
        100.0 * inside,
        s.allocations
    );
    for w in &s.warnings {
        let _ = writeln!(
            out,
            "  warning: {} {} returned fmi2Warning {} time(s), first at t = {} s{}",
            w.component,
            w.call,
            w.count,
            w.time,
            w.log.as_ref().map(|l| format!(": {l}")).unwrap_or_default()
        );
    }
    out
}
