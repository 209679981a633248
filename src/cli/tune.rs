//! `robofmu tune`: controller gains with a guaranteed tracking-error bound (the
//! paper's tuning procedure, corrected as the README lists, inside a self-consistency loop).

use super::bounds::RegionArgs;
use super::progress_bar::with_stages;
use super::{fail, positive, refuse};
use robofmu::contract::DesignFile;
use robofmu::design::{
    DesignInput, DriveLimits, merge, paper_certificate, paper_design_file, practical, rounds_table,
    significant, tune_paper, tuned_json, tuned_table,
};
use robofmu::package::linux_library;
use robofmu::tuning::{GainChoice, GainRequest};
use serde_json::json;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Compute kp, ki, gamma and the task gain K with the guaranteed bounds |z(t)| <=
/// sigma and, after the settling time T, |z(t)| <= c, for the state z = (x~, xi, v~).
/// The model bounds are taken over the region of a tube about the trajectory, and the
/// tube is widened or narrowed until it contains sigma.
#[derive(clap::Args, Debug)]
pub struct TuneArgs {
    #[command(flatten)]
    region: RegionArgs,
    /// The initial error |z(t0)| = |(x~, xi, v~)(t0)| [--practical: default 0].
    #[arg(long = "z0", value_name = "NORM", required_unless_present = "practical")]
    z0: Option<f64>,
    /// Gains a real drive can run instead of the guaranteed ones: one velocity-loop
    /// bandwidth on every joint (Kp_i = b max M_ii + viscous_i / 2) within --bandwidth
    /// and the co-simulation step limit at --step; reports the trajectory's peak
    /// torque against tau_max, the step limits, the paper's conditions (39), (40),
    /// (46), the gamma its guarantee would need, and the closed loop run natively.
    #[arg(long, conflicts_with_all = ["search", "kp", "task_gain"])]
    practical: bool,
    /// Upper limit of the velocity loops' bandwidth (Hz) [default: 50, an industrial
    /// robot joint's velocity loop; servo drives reach 100-300 Hz on stiff loads].
    #[arg(long, value_name = "HZ", default_value_t = 50.0)]
    bandwidth: f64,
    /// The co-simulation step the gains must work at (s): the separate PiDrive +
    /// Manipulator pair stays inside its step limit, and --practical runs the loop at it.
    #[arg(long, value_name = "H", default_value_t = 1e-3)]
    step: f64,
    /// Stop time of --practical's closed-loop run [default: the ramp and two turns of a circle;
    /// a table's duration and 1 s, two passes of a repeated one].
    #[arg(long, value_name = "T", requires = "practical")]
    stop: Option<f64>,
    /// Do not run the closed loop (--practical).
    #[arg(long, requires = "practical")]
    no_run: bool,
    /// The robofmu shared library for --practical's run [default: librobofmu.so next
    /// to this program].
    #[arg(long, value_name = "FILE", requires = "practical")]
    library: Option<PathBuf>,
    /// Proportional velocity gain kp [default: the kp with ki = sqrt(lambda_min{M}
    /// lambda_max{M}) / 2, which keeps sqrt(lambda2 / lambda1) near its least value].
    #[arg(long, value_name = "V", conflicts_with = "search")]
    kp: Option<f64>,
    /// Search kp, the ki fraction, K and theta for the smallest gamma.
    #[arg(long)]
    search: bool,
    /// With --search: the smallest gamma whose ultimate bound c (|z(t)| <= c after T) is
    /// at most C.
    #[arg(long = "c", value_name = "C", requires = "search")]
    c_target: Option<f64>,
    /// ki = F ki_max with ki_max from the strict (40); F in (0, 1).
    #[arg(long, value_name = "F", default_value_t = 0.5, conflicts_with = "search")]
    ki_fraction: f64,
    /// Task gain K = V I; must satisfy the strict (46) V kp > kJ^2 / 4
    /// [default: twice that bound].
    #[arg(long = "K", value_name = "V", conflicts_with = "search")]
    task_gain: Option<f64>,
    /// eps = theta lambda3 / s2, theta in (0, 1).
    #[arg(long, value_name = "F", default_value_t = 0.5, conflicts_with = "search")]
    theta: f64,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    json: bool,
    /// Write the complete design (robot, URDF hash, tip, task, each unit's start values
    /// and the guarantee) to this JSON file, for `robofmu export --params`,
    /// `robofmu simulate --params` and fmpy's start_values.
    #[arg(long, value_name = "FILE")]
    params_out: Option<PathBuf>,
}

pub fn run(args: &TuneArgs) -> ExitCode {
    let input = match args.region.load(|| check_ranges(args)) {
        Ok(input) => input,
        Err(e) => return refuse(e),
    };
    if args.practical {
        return run_practical(args, &input);
    }
    let z0 = args.z0.expect("clap requires --z0 without --practical");
    let gains = if args.search {
        GainChoice::Search {
            c_target: args.c_target,
        }
    } else {
        GainChoice::Request(GainRequest {
            kp: args.kp,
            ki_fraction: args.ki_fraction,
            task_gain: args.task_gain,
            theta: args.theta,
        })
    };
    let tuned = with_stages("tune", |progress| tune_paper(&input, z0, gains, progress));
    let tuned = match tuned {
        Ok(tuned) => tuned,
        Err(e) => {
            eprint!("{}", rounds_table(e.rounds()));
            return fail(e, 1);
        }
    };
    if let Some(path) = &args.params_out {
        let written = paper_design_file(&input, &tuned).and_then(|design| write_design(path, &design));
        if let Err(message) = written {
            return fail(message, 1);
        }
    }
    let certificate = with_stages("tune", |progress| paper_certificate(&input, &tuned, z0, progress));
    let limits = DriveLimits::of(&input.robot, &tuned, args.bandwidth);
    if args.json {
        let mut out = args.region.json_head(&input);
        merge(&mut out, json!({"search": args.search}));
        merge(&mut out, tuned_json(&tuned));
        merge(&mut out, json!({"drive_limits": limits.to_json()}));
        let certificate = match &certificate {
            Ok(certificate) => certificate.to_json(),
            Err(e) => json!({"error": e}),
        };
        merge(&mut out, json!({"certificate": certificate}));
        println!("{out}");
    } else {
        print!("{}", tuned_table(&input.robot, &args.region.trajectory, &tuned));
        print!("{}", limits.table());
        match &certificate {
            Ok(certificate) => {
                print!(
                    "{}",
                    certificate
                        .summary("these kp, alpha and K, from the same |z0| (as |x~(t0)|), for c_x <= c")
                );
                if let Some((_, Ok(found))) = &certificate.run.target {
                    println!(
                        "  the paper's gamma is {} times the sharper certificate's for the same c",
                        significant(tuned.design.gamma / found.gamma)
                    );
                }
            }
            Err(e) => println!("the sharper certificate: {e}"),
        }
    }
    ExitCode::SUCCESS
}

fn run_practical(args: &TuneArgs, input: &DesignInput) -> ExitCode {
    let design = with_stages("tune", |progress| {
        let mut design = practical(input, args.z0.unwrap_or(0.0), args.step, args.bandwidth, progress)?;
        if !args.no_run {
            linux_library(args.library.as_deref())
                .and_then(|library| design.run_closed_loop(input, args.step, args.stop, library, progress))
                .map_err(|message| format!("the closed-loop run: {message}"))?;
        }
        Ok::<_, String>(design)
    });
    let design = match design {
        Ok(design) => design,
        Err(message) => return fail(message, 1),
    };
    if let Some(path) = &args.params_out
        && let Err(message) = write_design(path, &design.design_file(input))
    {
        return fail(message, 1);
    }
    if args.json {
        let mut out = args.region.json_head(input);
        merge(
            &mut out,
            json!({"practical": true, "step": args.step, "bandwidth_hz": args.bandwidth}),
        );
        merge(&mut out, design.to_json());
        println!("{out}");
    } else {
        print!("{}", design.table(&input.robot, args.bandwidth, args.step));
    }
    ExitCode::SUCCESS
}

fn write_design(path: &Path, design: &DesignFile) -> Result<(), String> {
    let text = serde_json::to_string_pretty(&design.to_json()).expect("JSON values serialise");
    std::fs::write(path, text + "\n").map_err(|e| format!("{}: cannot write: {e}", path.display()))
}

fn check_ranges(args: &TuneArgs) -> Result<(), String> {
    if let Some(z0) = args.z0
        && !(z0 >= 0.0 && z0.is_finite())
    {
        return Err(format!("--z0 {z0} must be >= 0"));
    }
    positive("bandwidth", args.bandwidth, " a frequency", " (Hz)")?;
    positive("step", args.step, "", " (s)")?;
    if let Some(stop) = args.stop {
        positive("stop", stop, "", " (s)")?;
    }
    if let Some(kp) = args.kp {
        positive("kp", kp, "", "")?;
    }
    if let Some(c) = args.c_target {
        positive("c", c, "", "")?;
    }
    fraction("ki-fraction", args.ki_fraction, "(40) ki < ki_max is strict")?;
    if let Some(k) = args.task_gain {
        positive("K", k, "", "")?;
    }
    fraction("theta", args.theta, "(57) needs 0 < eps < lambda3 / s2")
}

/// Err unless the value of `--flag` is in (0, 1), which `why` needs.
fn fraction(flag: &str, value: f64, why: &str) -> Result<(), String> {
    if value > 0.0 && value < 1.0 {
        Ok(())
    } else {
        Err(format!("--{flag} {value} must be in (0, 1): {why}"))
    }
}
