//! `robofmu certificate`: the sharper certificate of docs/certificate.md (|x~| of order
//! 1/gamma): region bounds, the comparison system, the threshold gamma, the guaranteed
//! bounds at given gains and the least gamma for a target c.

use super::bounds::RegionArgs;
use super::progress_bar::with_stages;
use super::{Numbers, USAGE_ERROR, fail, parse_vector, positive, refuse};
use robofmu::design::{CertificateRequest, FREE_JOINT_BOX, RegionCertificate, merge};
use robofmu::tuning::certificate::GainPattern;
use std::process::ExitCode;

/// Certify the continuous closed loop (RMRC vd = J^+ (xd' + K x~), PI drive
/// tau = Kp v~ + Ki xi with Kp = diag(kp_i + gamma_i), Ki = alpha Kp, the plant with its
/// drive trains: armature, viscous and Coulomb friction) from the design start
/// |x~(t0)| <= z0, v~(t0) = 0, xi(t0) = Ki^-1 g(q0): |x~(t)| <= sigma_x for all t and
/// |x~(t)| <= c_x after T, with c_x falling like 1/gamma, and no joint's torque reaching
/// its drive's limit, so the limit changes nothing (docs/certificate.md). The bounds are
/// taken over the region of the tube.
#[derive(clap::Args, Debug)]
pub struct CertificateArgs {
    #[command(flatten)]
    region: RegionArgs,
    /// Task gain K = V I (1/s).
    #[arg(long = "K", value_name = "V")]
    task_gain: f64,
    /// alpha = ki / kp, the same for every joint (1/s).
    #[arg(long, value_name = "V")]
    alpha: f64,
    /// kp, one value for every joint or one per joint (V1,..,VN).
    #[arg(long, value_name = "V|V1,..,VN", value_parser = parse_vector)]
    kp: Numbers,
    /// gamma, one value for every joint or one per joint; repeat for several certificates
    /// [default: the threshold gamma, the least common gamma that certifies].
    #[arg(long, value_name = "V|V1,..,VN", value_parser = parse_vector)]
    gamma: Vec<Numbers>,
    /// The initial error |x~(t0)| (task units; v~(t0) = 0 and the integral holds gravity).
    #[arg(long = "z0", value_name = "NORM")]
    z0: f64,
    /// A target for the ultimate bound c_x: also the least common gamma that certifies it.
    #[arg(long, value_name = "TARGET")]
    c: Option<f64>,
    /// gamma raises every joint's gain in proportion to its kp, d_i = kp_i (1 + gamma /
    /// min kp), instead of adding to each; the bounds then take kp's pattern (sharper for
    /// unequal kp; a --gamma must keep d_i / d_min >= kp_i / min kp).
    #[arg(long)]
    proportional: bool,
    /// For n > m, the box |q_W - q_W(t0)| <= RAD of the joints the task does not move
    /// (whose columns of J vanish, e.g. the PUMA 560's wrist in the position task).
    #[arg(long, value_name = "RAD", default_value_t = FREE_JOINT_BOX)]
    free_joint_box: f64,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    json: bool,
}

/// A value per joint from one value or a list.
fn per_joint(what: &str, v: &Numbers, n: usize) -> Result<Vec<f64>, String> {
    match v.0.len() {
        1 => Ok(vec![v.0[0]; n]),
        len if len == n => Ok(v.0.clone()),
        len => Err(format!(
            "--{what} has {len} values; give one or one per joint ({n})"
        )),
    }
}

fn check_ranges(args: &CertificateArgs) -> Result<(), String> {
    positive("K", args.task_gain, "", "")?;
    positive("alpha", args.alpha, "", "")?;
    positive("free-joint-box", args.free_joint_box, "", "")?;
    if let Some(c) = args.c {
        positive("c", c, "", "")?;
    }
    if !(args.z0 >= 0.0 && args.z0 < args.region.tube) {
        return Err(format!(
            "--z0 {} must be >= 0 and below the tube radius {}",
            args.z0, args.region.tube
        ));
    }
    if let Some(kp) = args.kp.0.iter().find(|&&kp| kp <= 0.0 || !kp.is_finite()) {
        return Err(format!("--kp {kp} must be > 0"));
    }
    Ok(())
}

pub fn run(args: &CertificateArgs) -> ExitCode {
    let input = match args.region.load(|| check_ranges(args)) {
        Ok(input) => input,
        Err(e) => return refuse(e),
    };
    let n = input.robot.dof();
    let kp = match per_joint("kp", &args.kp, n) {
        Ok(kp) => kp,
        Err(message) => return fail(message, USAGE_ERROR),
    };
    let gammas: Vec<Vec<f64>> = match args.gamma.iter().map(|g| per_joint("gamma", g, n)).collect() {
        Ok(gammas) => gammas,
        Err(message) => return fail(message, USAGE_ERROR),
    };
    let request = CertificateRequest {
        tube: input.tube,
        free_joint_radius: args.free_joint_box,
        pattern: GainPattern {
            kp,
            alpha: args.alpha,
            task_gain: args.task_gain,
            proportional: args.proportional,
        },
        gammas,
        z0: args.z0,
        target: args.c,
    };
    let certificate = with_stages("certificate", |progress| {
        RegionCertificate::compute(&input, &request, progress)
    });
    let certificate = match certificate {
        Ok(certificate) => certificate,
        Err(e) => return fail(e, 1),
    };
    if args.json {
        let mut out = args.region.json_head(&input);
        merge(&mut out, certificate.to_json());
        println!("{out}");
    } else {
        println!("region of {} about {}", input.robot.name, args.region.trajectory);
        print!("{}", certificate.table());
    }
    if certificate.run.succeeded() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}
