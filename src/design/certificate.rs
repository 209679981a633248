//! The sharper certificate of docs/certificate.md for a design's gains: its region bounds
//! over the tube, the threshold gamma, the certificate at given gammas and the least gamma
//! for a target c_x.

use super::input::DesignInput;
use super::json::{extreme_json, merge};
use crate::progress::Progress;
use crate::tuning::certificate::{
    Bound, CERTIFICATE_SAMPLING, Certificate, CertificateBounds, CertificateError, CertificateGains,
    CertificateProblem, CertifiedGamma, GainPattern, NullSpace, TORQUE_MARGIN, certificate_bounds, certify,
    gamma_for_target, threshold_gamma,
};
use nalgebra::{Matrix3, Vector3};
use serde_json::{Value, json};

/// The box of the joints a redundant task does not move, unless one is given.
pub const FREE_JOINT_BOX: f64 = 0.02;

/// What to certify.
#[derive(Clone, Debug)]
pub struct CertificateRequest {
    /// The tube radius the bounds are taken over.
    pub tube: f64,
    /// For n > m, the box |q_W - q_W(t0)| <= radius of the joints the task does not move.
    pub free_joint_radius: f64,
    pub pattern: GainPattern,
    /// Certificates at these gammas (one value per joint).
    pub gammas: Vec<Vec<f64>>,
    /// The initial error |x~(t0)|.
    pub z0: f64,
    /// A target for c_x: also the least common gamma that certifies it.
    pub target: Option<f64>,
}

/// Everything computed from the bounds.
#[derive(Clone, Debug)]
pub struct CertificateRun {
    pub pattern: GainPattern,
    pub z0: f64,
    /// The least common gamma that certifies, with its certificate.
    pub threshold: Result<CertifiedGamma, CertificateError>,
    /// The certificates at given gains.
    pub at_gains: Vec<(CertificateGains, Result<Certificate, CertificateError>)>,
    /// The target c and the least common gamma with c_x <= c.
    pub target: Option<(f64, Result<CertifiedGamma, CertificateError>)>,
}

impl CertificateRun {
    /// The threshold, the certificate at each of `gammas` (one value per joint) and the
    /// least gamma for the target `c`, for gains of the pattern.
    pub fn new(
        bounds: &CertificateBounds,
        pattern: &GainPattern,
        gammas: &[Vec<f64>],
        z0: f64,
        c: Option<f64>,
    ) -> CertificateRun {
        CertificateRun {
            pattern: pattern.clone(),
            z0,
            threshold: threshold_gamma(bounds, pattern, z0),
            at_gains: gammas
                .iter()
                .map(|gamma| {
                    let gains = CertificateGains {
                        gamma: gamma.clone(),
                        ..pattern.with_gamma(0.0)
                    };
                    let result = certify(bounds, &gains, z0);
                    (gains, result)
                })
                .collect(),
            target: c.map(|c| (c, gamma_for_target(bounds, pattern, z0, c))),
        }
    }

    /// Whether everything asked for was certified.
    pub fn succeeded(&self) -> bool {
        self.threshold.is_ok()
            && self.at_gains.iter().all(|(_, r)| r.is_ok())
            && self.target.as_ref().is_none_or(|(_, r)| r.is_ok())
    }
}

/// The certificate's bounds over the region and what they certify.
pub struct RegionCertificate {
    pub bounds: CertificateBounds,
    pub run: CertificateRun,
}

impl RegionCertificate {
    pub fn compute(
        input: &DesignInput,
        request: &CertificateRequest,
        progress: &mut dyn Progress,
    ) -> Result<RegionCertificate, String> {
        let (z0, tube) = (request.z0, request.tube);
        if z0.is_nan() || z0 >= tube {
            return Err(format!("|z0| = {z0} is not inside the tube of radius {tube}"));
        }
        let problem = CertificateProblem {
            robot: &input.robot,
            space: input.space,
            trajectory: &input.trajectory,
            q0: input.q0.clone(),
            tube_radius: tube,
            task_gain: request.pattern.task_gain,
            free_joint_radius: request.free_joint_radius,
            drive_pattern: request.pattern.drive_pattern(),
        };
        let bounds =
            certificate_bounds(&problem, &CERTIFICATE_SAMPLING, progress).map_err(|e| e.to_string())?;
        let run = CertificateRun::new(&bounds, &request.pattern, &request.gammas, z0, request.target);
        Ok(RegionCertificate { bounds, run })
    }

    /// The bounds, the threshold, the certificate at the given gains and the target's gamma
    /// (bound keys are docs/certificate.md's symbols).
    pub fn to_json(&self) -> Value {
        let (bounds, run) = (&self.bounds, &self.run);
        let n = bounds.dof;
        let extremes: serde_json::Map<String, Value> = Bound::ALL
            .iter()
            .map(|&b| (b.symbol().to_owned(), extreme_json(bounds.extreme(b))))
            .collect();
        json!({
            "dof": n,
            "m": bounds.space.dim(),
            "rho": bounds.tube_radius,
            "K": bounds.task_gain,
            "samples": bounds.samples,
            "null_space": null_space_json(&bounds.null_space),
            "friction": {
                "viscous": bounds.friction.viscous,
                "coulomb": bounds.friction.coulomb,
            },
            "joints": bounds.joints.iter().zip(&bounds.joint_torque).map(|(joint, torque)| json!({
                "name": joint.name,
                "drive": joint.drive,
                "TQ": extreme_json(torque),
            })).collect::<Vec<_>>(),
            "bounds": extremes,
            "drive_pattern": bounds.drive_pattern,
            "kp": run.pattern.kp,
            "alpha": run.pattern.alpha,
            "z0": run.z0,
            "threshold": searched_json(&run.pattern, &run.threshold),
            "at_gains": run.at_gains.iter().map(|(gains, result)| result_json(&gains.gamma, result)).collect::<Vec<_>>(),
            "target": run.target.as_ref().map(|(c, result)| {
                let mut out = json!({"c": c});
                merge(&mut out, searched_json(&run.pattern, result));
                out
            }),
        })
    }
}

fn matrix_json(a: &Matrix3<f64>) -> Value {
    json!(
        (0..3)
            .map(|i| (0..3).map(|j| a[(i, j)]).collect::<Vec<_>>())
            .collect::<Vec<_>>()
    )
}

fn vector_json(v: &Vector3<f64>) -> Value {
    json!(v.iter().copied().collect::<Vec<_>>())
}

/// One certificate as JSON, with the gamma it is for.
fn one_certificate_json(gamma: &[f64], c: &Certificate) -> Value {
    let s = &c.system;
    json!({
        "gamma": gamma,
        "d_min": c.drive.d_min,
        "d_max": c.drive.d_max,
        "follows_pattern": c.drive.follows_pattern,
        "s_D": c.drive.spread(),
        "A": matrix_json(&s.a),
        "b": vector_json(&s.b),
        "y0": vector_json(&s.y0),
        "Xbar": s.box_x,
        "Vbar": s.box_v,
        "cE": s.rate_coupling,
        "v0": s.v0,
        "v_row": vector_json(&s.v_row),
        "B": vector_json(&c.invariant_box),
        "sigma_x": c.sigma_x,
        "sigma_xit": c.sigma_xit,
        "sigma_v": c.sigma_v,
        "sigma_zt": c.sigma_zt,
        "y_inf": vector_json(&c.y_inf),
        "mu": c.mu,
        "pi": vector_json(&c.pi),
        "theta": c.theta,
        "eta": c.eta,
        "c_x": c.c_x,
        "v_inf": c.v_inf,
        "c_zt": c.c_zt,
        "c_z": c.c_z,
        "T": c.settling_time,
        "T_perron": c.settling_time_perron,
        "free_joint_drift": c.free_joint_drift,
        "joint_torque": c.joint_torque.iter().map(|t| json!({
            "joint": t.joint,
            "bound": t.bound,
            "ideal": t.ideal,
            // null: no limit known.
            "limit": t.limit.is_finite().then_some(t.limit),
        })).collect::<Vec<_>>(),
        "torque_margin": TORQUE_MARGIN,
    })
}

fn result_json(gamma: &[f64], result: &Result<Certificate, CertificateError>) -> Value {
    match result {
        Ok(c) => json!({"holds": true, "certificate": one_certificate_json(gamma, c)}),
        Err(e) => json!({"holds": false, "gamma": gamma, "error": e.to_string()}),
    }
}

fn searched_json(pattern: &GainPattern, result: &Result<CertifiedGamma, CertificateError>) -> Value {
    match result {
        Ok(found) => json!({
            "gamma": found.gamma,
            "certificate": one_certificate_json(&pattern.with_gamma(found.gamma).gamma, &found.certificate),
        }),
        Err(e) => json!({"gamma": Value::Null, "error": e.to_string()}),
    }
}

fn null_space_json(null_space: &NullSpace) -> Value {
    let one_based = |joints: &[usize]| joints.iter().map(|j| j + 1).collect::<Vec<_>>();
    match null_space {
        NullSpace::Square => json!({"kind": "square"}),
        NullSpace::FreeJoints(free) => {
            json!({"kind": "free_joints", "joints": one_based(&free.joints), "radius": free.radius})
        }
        NullSpace::Unsupported {
            vanishing, needed, ..
        } => {
            json!({"kind": "unsupported", "joints": one_based(vanishing), "needed": needed})
        }
    }
}
