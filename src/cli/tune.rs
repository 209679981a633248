//! `robofmu tune`: controller gains with a guaranteed tracking-error bound (the
//! paper's tuning procedure, corrected as the README lists, inside a self-consistency loop).

use super::bounds::{
    RegionArgs, RegionInput, TerminalProgress, bounds_json, bounds_table, merge, row, significant,
};
use super::certificate::{Beside, certificate_json};
use super::practical::practical;
use super::{USAGE_ERROR, fail};
use nalgebra::DVector;
use robofmu::Workspace;
use robofmu::contract::{DesignFile, DesignTarget, Guarantee};
use robofmu::contract::{DriveGains, LoopParameters};
use robofmu::dynamics::gravity;
use robofmu::kinematics::InverseKinematics;
use robofmu::tuning::certificate::GainPattern;
use robofmu::tuning::{
    ETA_PRIME_FACTOR, GainChoice, GainRequest, PseudoInverseRateForm, Round, Sampling, TuneProblem, Tuned,
    tune,
};
use serde_json::{Value, json};
use std::path::PathBuf;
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
    /// Stop time of --practical's closed-loop run [default: the ramp and two turns].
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
    let input = match args.region.load() {
        Ok(input) => input,
        Err((message, code)) => return fail(message, code),
    };
    if let Err(message) = check_ranges(args) {
        return fail(message, USAGE_ERROR);
    }
    if args.practical {
        return run_practical(args, &input);
    }
    let z0 = args.z0.expect("clap requires --z0 without --practical");
    let gains = if args.search {
        GainChoice::Search
    } else {
        GainChoice::Request(GainRequest {
            kp: args.kp,
            ki_fraction: args.ki_fraction,
            task_gain: args.task_gain,
            theta: args.theta,
        })
    };
    let problem = TuneProblem {
        robot: &input.robot,
        space: input.space,
        trajectory: &input.trajectory,
        q0: input.q0.clone(),
        z0,
        tube_radius: args.region.tube,
        sampling: Sampling::default(),
        gains,
    };
    let mut progress = TerminalProgress::new();
    let tuned = tune(&problem, &mut progress);
    drop(progress);
    let tuned = match tuned {
        Ok(tuned) => tuned,
        Err(e) => {
            eprint!("{}", rounds_text(e.rounds()));
            return fail(e, 1);
        }
    };
    if let Some(path) = &args.params_out {
        let design = match design_file(&input, &tuned) {
            Ok(design) => design,
            Err(message) => return fail(message, 1),
        };
        let text = serde_json::to_string_pretty(&design.to_json()).expect("JSON values serialise");
        if let Err(e) = std::fs::write(path, text + "\n") {
            return fail(format!("{}: cannot write: {e}", path.display()), 1);
        }
    }
    let d = &tuned.design;
    let n = input.robot.dof();
    let pattern = GainPattern {
        kp: vec![d.gains.kp; n],
        alpha: d.alpha,
        task_gain: d.gains.task_gain,
    };
    let mut progress = TerminalProgress::new();
    let beside = Beside::compute(
        &input,
        tuned.bounds.tube_radius,
        pattern,
        &vec![d.gamma; n],
        z0,
        Some(d.c),
        &mut progress,
    );
    drop(progress);
    if args.json {
        let mut out = json!({
            "robot": input.robot.name,
            "task": input.space.to_string(),
            "trajectory": args.region.trajectory,
            "search": args.search,
        });
        merge(&mut out, design_json(&tuned));
        let limits = DriveLimits::of(&input.robot, &tuned, args.bandwidth);
        merge(&mut out, json!({"drive_limits": limits.to_json()}));
        let certificate = match &beside {
            Ok(b) => certificate_json(&b.bounds, &b.run),
            Err(e) => json!({"error": e}),
        };
        merge(&mut out, json!({"certificate": certificate}));
        println!("{out}");
    } else {
        print!("{}", design_table(&input.robot, &args.region.trajectory, &tuned));
        print!(
            "{}",
            DriveLimits::of(&input.robot, &tuned, args.bandwidth).table()
        );
        match &beside {
            Ok(b) => {
                print!(
                    "{}",
                    b.summary("these kp, alpha and K, from the same |z0| (as |x~(t0)|), for c_x <= c")
                );
                if let Some((_, Ok(found))) = &b.run.target {
                    println!(
                        "  the paper's gamma is {} times the sharper certificate's for the same c",
                        significant(d.gamma / found.gamma)
                    );
                }
            }
            Err(e) => println!("the sharper certificate: {e}"),
        }
    }
    ExitCode::SUCCESS
}

fn run_practical(args: &TuneArgs, input: &RegionInput) -> ExitCode {
    let mut progress = TerminalProgress::new();
    let design = practical(
        input,
        args.region.tube,
        args.z0.unwrap_or(0.0),
        args.step,
        args.bandwidth,
        &mut progress,
    );
    drop(progress);
    let mut design = match design {
        Ok(design) => design,
        Err(message) => return fail(message, 1),
    };
    if !args.no_run
        && let Err(message) = design.run_closed_loop(input, args.step, args.stop, args.library.as_deref())
    {
        return fail(format!("the closed-loop run: {message}"), 1);
    }
    if let Some(path) = &args.params_out {
        let text = serde_json::to_string_pretty(&design.design_file(input).to_json())
            .expect("JSON values serialise");
        if let Err(e) = std::fs::write(path, text + "\n") {
            return fail(format!("{}: cannot write: {e}", path.display()), 1);
        }
    }
    if args.json {
        let mut out = json!({
            "robot": input.robot.name,
            "task": input.space.to_string(),
            "trajectory": args.region.trajectory,
            "practical": true,
            "step": args.step,
            "bandwidth_hz": args.bandwidth,
        });
        merge(&mut out, super::practical::to_json(&design));
        println!("{out}");
    } else {
        print!(
            "{}",
            super::practical::table(&input.robot, &design, args.bandwidth, args.step)
        );
    }
    ExitCode::SUCCESS
}

fn check_ranges(args: &TuneArgs) -> Result<(), String> {
    if let Some(z0) = args.z0
        && !(z0 >= 0.0 && z0.is_finite())
    {
        return Err(format!("--z0 {z0} must be >= 0"));
    }
    if !(args.bandwidth > 0.0 && args.bandwidth.is_finite()) {
        return Err(format!(
            "--bandwidth {} must be a frequency > 0 (Hz)",
            args.bandwidth
        ));
    }
    if !(args.step > 0.0 && args.step.is_finite()) {
        return Err(format!("--step {} must be > 0 (s)", args.step));
    }
    if let Some(stop) = args.stop
        && !(stop > 0.0 && stop.is_finite())
    {
        return Err(format!("--stop {stop} must be > 0 (s)"));
    }
    if let Some(kp) = args.kp
        && !(kp > 0.0 && kp.is_finite())
    {
        return Err(format!("--kp {kp} must be > 0"));
    }
    if !(args.ki_fraction > 0.0 && args.ki_fraction < 1.0) {
        return Err(format!(
            "--ki-fraction {} must be in (0, 1): (40) ki < ki_max is strict",
            args.ki_fraction
        ));
    }
    if let Some(k) = args.task_gain
        && !(k > 0.0 && k.is_finite())
    {
        return Err(format!("--K {k} must be > 0"));
    }
    if !(args.theta > 0.0 && args.theta < 1.0) {
        return Err(format!(
            "--theta {} must be in (0, 1): (57) needs 0 < eps < lambda3 / s2",
            args.theta
        ));
    }
    Ok(())
}

/// How the guaranteed gains compare with what a drive can do: the fastest velocity
/// mode (Kp / lambda_min{M}) against the bandwidth, and the drive torque the bound
/// allows, |Kp v~ + Ki xi| <= sqrt(Kp^2 + Ki^2) sigma, against the torque limits.
struct DriveLimits {
    fastest_mode_hz: f64,
    bandwidth_hz: f64,
    torque_bound: f64,
    /// The smallest torque limit and its joint.
    torque_limit: f64,
    joint: String,
}

impl DriveLimits {
    fn of(robot: &robofmu::Robot, tuned: &Tuned, bandwidth_hz: f64) -> Self {
        let d = &tuned.design;
        let (joint, torque_limit) = robot
            .joints
            .iter()
            .map(|j| (j.name.clone(), j.drive.torque_limit))
            .fold(
                (String::new(), f64::INFINITY),
                |a, b| if b.1 < a.1 { b } else { a },
            );
        DriveLimits {
            fastest_mode_hz: d.kp_total / tuned.bounds.mass_min.value / std::f64::consts::TAU,
            bandwidth_hz,
            torque_bound: d.kp_total.hypot(d.ki_total) * d.sigma,
            torque_limit,
            joint,
        }
    }

    fn table(&self) -> String {
        let mut out = String::from("against a real drive\n");
        let bandwidth = self.fastest_mode_hz / self.bandwidth_hz;
        row(
            &mut out,
            "fastest velocity mode",
            self.fastest_mode_hz,
            &if bandwidth > 1.0 {
                format!(
                    "Hz, Kp / lambda_min{{M}}: {} times the --bandwidth {} Hz",
                    significant(bandwidth),
                    self.bandwidth_hz
                )
            } else {
                format!("Hz: within the --bandwidth {} Hz", self.bandwidth_hz)
            },
        );
        let torque = self.torque_bound / self.torque_limit;
        row(
            &mut out,
            "drive torque bound",
            self.torque_bound,
            &if torque > 1.0 {
                format!(
                    "sqrt(Kp^2 + Ki^2) sigma: {} times the smallest torque limit, {} of joint '{}'",
                    significant(torque),
                    self.torque_limit,
                    self.joint
                )
            } else {
                format!(
                    "sqrt(Kp^2 + Ki^2) sigma: within every torque limit (the smallest {})",
                    self.torque_limit
                )
            },
        );
        out
    }

    fn to_json(&self) -> Value {
        json!({
            "fastest_mode_hz": self.fastest_mode_hz,
            "bandwidth_hz": self.bandwidth_hz,
            "bandwidth_exceeded_by": self.fastest_mode_hz / self.bandwidth_hz,
            "torque_bound": self.torque_bound,
            "smallest_torque_limit": self.torque_limit,
            "torque_limit_joint": self.joint,
            "torque_limit_exceeded_by": self.torque_bound / self.torque_limit,
        })
    }
}

/// README, correction 7, printed whenever n > m.
const REDUNDANT_CAVEAT: &str = "caveat (n > m, redundant): z = (x~, xi, v~) does not determine q, so the closed loop (31) is not closed in z and the guarantee does not close: motion in the null space of J is not bounded by sigma, and the bounds hold only on the sampled IK branch (minimum-norm continuation from q0).";

fn rounds_text(rounds: &[Round]) -> String {
    let mut out = String::from("self-consistency rounds (sigma <= rho keeps the state in the region):\n");
    for (k, r) in rounds.iter().enumerate() {
        let outcome = match (r.sigma, r.gamma) {
            (Some(sigma), Some(gamma)) => format!(
                "sigma = {} ({}), gamma = {}",
                significant(sigma),
                if sigma <= r.tube_radius {
                    "consistent"
                } else {
                    "leaves the tube"
                },
                significant(gamma)
            ),
            _ => "failed".to_owned(),
        };
        out += &format!(
            "  round {}: rho = {} -> {outcome}\n",
            k + 1,
            significant(r.tube_radius)
        );
    }
    out
}

fn design_json(tuned: &Tuned) -> Value {
    let d = &tuned.design;
    let mut out = bounds_json(&tuned.bounds);
    merge(
        &mut out,
        json!({
            "z0": d.z0,
            "kp": d.gains.kp,
            "ki_fraction": d.gains.ki_fraction,
            "ki_max": d.ki_max,
            "ki": d.ki,
            "alpha": d.alpha,
            "lambda_K": d.gains.task_gain,
            "lambda_K_min": d.task_gain_min,
            "theta": d.gains.theta,
            "kdJp_form": d.rate_form.name(),
            "qd_max": d.qd_max,
            "qd_max_state_bound": d.speed_state_bound,
            "kdJp": d.kdjp,
            "s0": d.s0,
            "s1": d.s1,
            "s2": d.s2,
            "lambda1_paper": d.lambda1_paper,
            "lambda1": d.lambda1,
            "lambda2": d.lambda2,
            "lambda3": d.lambda3,
            "eps": d.eps,
            "eta": d.eta,
            "sigma": d.sigma,
            "gamma": d.gamma,
            "eta_prime": d.eta_prime,
            "c": d.c,
            "T": d.settling_time,
            "T_sublevel": d.settling_time_sublevel,
            "Kp": d.kp_total,
            "Ki": d.ki_total,
            "h_max_gauss_seidel": d.step_gauss_seidel,
            "h_max_jacobi": d.step_jacobi,
            "rounds": tuned.rounds.iter().map(|r| json!({
                "rho": r.tube_radius, "sigma": r.sigma, "gamma": r.gamma,
            })).collect::<Vec<_>>(),
            "caveat": if tuned.bounds.redundant() { Value::from(REDUNDANT_CAVEAT) } else { Value::Null },
        }),
    );
    out
}

fn design_table(robot: &robofmu::Robot, trajectory: &str, tuned: &Tuned) -> String {
    let d = &tuned.design;
    let mut out = rounds_text(&tuned.rounds);
    out += &bounds_table(robot, trajectory, &tuned.bounds);
    out += "gains (steps 1-4)\n";
    row(&mut out, "kp", d.gains.kp, "step 1");
    row(
        &mut out,
        "ki_max",
        d.ki_max,
        "(40): 2 kp^2 lmin / (lmax^2 - lmin^2), strict",
    );
    row(
        &mut out,
        "ki",
        d.ki,
        &format!("{} ki_max", significant(d.gains.ki_fraction)),
    );
    row(&mut out, "alpha", d.alpha, "ki / kp (27)");
    row(&mut out, "lambda{K}", d.gains.task_gain, "K = lambda{K} I");
    row(
        &mut out,
        "kJ^2 / (4 kp)",
        d.task_gain_min,
        "(46): lambda_min{K} must be above, strict",
    );
    out += "disturbance bound |d| <= s2 |z|^2 + s1 |z| + s0 (step 5, Appendix A)\n";
    row(
        &mut out,
        "qd_max",
        d.qd_max,
        &format!("at |z| <= {}", significant(d.speed_state_bound)),
    );
    row(
        &mut out,
        "kdJp(qd_max)",
        d.kdjp,
        match d.rate_form {
            PseudoInverseRateForm::AtSpeedBound => "a constant on |z| <= sigma (smaller gamma here)",
            PseudoInverseRateForm::GrowingWithSpeed => {
                "kept growing with |z|: adds kM k (kJp lK + 1) lK to s2 (smaller gamma here)"
            }
        },
    );
    row(&mut out, "s0", d.s0, "");
    row(&mut out, "s1", d.s1, "");
    row(&mut out, "s2", d.s2, "");
    out += "Lyapunov bounds lambda1 |z|^2 <= V <= lambda2 |z|^2, Vdot <= -lambda3 |z|^2 (step 6)\n";
    row(&mut out, "lambda1 (paper)", d.lambda1_paper, "lambda_min{P1}");
    row(
        &mut out,
        "lambda1",
        d.lambda1,
        "min(1/2, lambda_min of the sharper block), used",
    );
    row(&mut out, "lambda2", d.lambda2, "lambda_max{P2}");
    row(&mut out, "lambda3", d.lambda3, "lambda_min{Q}");
    out += "guarantee (steps 7-10)\n";
    row(
        &mut out,
        "eps",
        d.eps,
        &format!("theta lambda3 / s2 (57), theta = {}", significant(d.gains.theta)),
    );
    row(&mut out, "eta", d.eta, "(59)");
    row(&mut out, "sigma", d.sigma, "(58): |z(t)| <= sigma for all t");
    row(&mut out, "gamma", d.gamma, "(56)");
    row(&mut out, "eta'", d.eta_prime, &format!("{ETA_PRIME_FACTOR} eta"));
    row(
        &mut out,
        "c",
        d.c,
        "sqrt(lambda2/lambda1) eta': |z(t)| <= c for t >= t0 + T",
    );
    row(&mut out, "T", d.settling_time, "s (Appendix B)");
    row(
        &mut out,
        "T (sublevel sets)",
        d.settling_time_sublevel,
        "s: int 2 lambda2 r / -g(r) dr from eta' to |z0|, also valid",
    );
    if d.c >= d.sigma {
        out +=
            "  (c >= sigma: |z0| <= eta, so the uniform bound sigma is already the tighter ultimate bound)\n";
    }
    row(
        &mut out,
        "rho",
        tuned.bounds.tube_radius,
        "tube the bounds hold in; sigma <= rho",
    );
    out += "drive (step 11)\n";
    row(&mut out, "Kp", d.kp_total, "(kp + gamma) I");
    row(&mut out, "Ki", d.ki_total, "(ki + alpha gamma) I");
    out += "co-simulation step with the PI torque held over h\n";
    row(
        &mut out,
        "h (Gauss-Seidel)",
        d.step_gauss_seidel,
        "s: h < 2 lambda_min{M} / (kp + gamma)",
    );
    row(
        &mut out,
        "h (Jacobi)",
        d.step_jacobi,
        "s: h < lambda_min{M} / (kp + gamma)",
    );
    if tuned.bounds.redundant() {
        out += REDUNDANT_CAVEAT;
        out += "\n";
    }
    out
}

/// The loop's start on the trajectory: q0 by inverse kinematics from --q0 to xd(t0)
/// (the branch connected to --q0), qd0 = J^+ xd_dot(t0).
pub fn start_on_trajectory(input: &RegionInput) -> Result<(Vec<f64>, Vec<f64>), String> {
    let robot = &input.robot;
    let mut ws = Workspace::new(robot);
    let mut ik = InverseKinematics::new(input.space, robot);
    let (xd, xd_dot, _) = input.trajectory.at(input.trajectory.t_start);
    let mut q0 = input.q0.clone();
    ik.follow(robot, &mut ws, &xd, &mut q0, 0.02)
        .map_err(|e| format!("the trajectory's start is not reached from --q0: {e}"))?;
    ik.evaluate(robot, &mut ws, &q0).map_err(|e| e.to_string())?;
    let j = &ik.task.jacobian;
    let qd0 = (j * j.transpose())
        .cholesky()
        .map(|c| j.transpose() * c.solve(&DVector::from_column_slice(&xd_dot)))
        .ok_or("the task Jacobian is singular at the trajectory's start")?;
    Ok((q0, qd0.iter().copied().collect()))
}

/// The complete design: what it is for, the loop's start state on the trajectory's
/// start (q0 by inverse kinematics from --q0, qd0 = J^+ xd_dot(t0), the arm held
/// against gravity), the scalar gains of the guarantee and the guarantee itself.
fn design_file(input: &RegionInput, tuned: &Tuned) -> Result<DesignFile, String> {
    let robot = &input.robot;
    let (n, m) = (robot.dof(), input.space.dim());
    let mut ws = Workspace::new(robot);
    let (q0, qd0) = start_on_trajectory(input)?;
    let d = &tuned.design;
    let ki_total = d.ki_total;
    let g = gravity(robot, &mut ws, &q0);
    let xi0 = g.iter().map(|gi| gi / ki_total).collect();
    Ok(DesignFile {
        target: DesignTarget::of(robot, &input.urdf_text, input.space),
        parameters: LoopParameters {
            q_rest: q0.clone(),
            q0,
            qd0,
            drive: DriveGains {
                kp: vec![d.gains.kp; n],
                ki: vec![d.ki; n],
                gamma: vec![d.gamma; n],
                xi0,
            },
            task_gain: vec![d.gains.task_gain; m],
            // The guarantee is for the paper's law: no null-space term.
            null_space_gain: 0.0,
            trajectory: input.trajectory.clone(),
        },
        guarantee: Some(Guarantee {
            sigma: d.sigma,
            c: d.c,
            settling_time: d.settling_time,
            settling_time_sublevel: d.settling_time_sublevel,
            z0: d.z0,
        }),
    })
}
