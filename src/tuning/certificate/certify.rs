use super::bounds::{CertificateBounds, NullSpace};
use super::comparison::{
    ComparisonSystem, DriveSpread, comparison_system, leading_minors, least_invariant_box, perron_excess,
    perron_pair, perron_settling_time, settling_time,
};
use super::figures::Bound;
use crate::decompositions::NotConverged;
use crate::tuning::Extreme;
use nalgebra::Vector3;
use std::fmt;

/// eta of (R5): c_x = (1 + eta) y_inf_X (the paper's eta' = 1.01 eta).
pub const ETA: f64 = 0.01;
/// The box the comparison system is linearised on is this much wider than the bounds
/// it must hold (R3).
const BOX_MARGIN: f64 = 1e-3;
/// The ideal motion's torques TQ_i are sampled maxima (A6); a torque limit is a hard
/// edge, so (R9) takes them this much larger (the fresh states of tests/test_certificate.py
/// come within 1.1 % of them).
pub const TORQUE_MARGIN: f64 = 0.05;
/// D / d_min and the bounds' pattern are taken as equal to this relative difference.
const PATTERN_TOLERANCE: f64 = 1e-9;
/// Rounds of the box iteration (R3) before it is taken as not settling.
const BOX_ROUNDS: usize = 10_000;

/// The loop's gains: Kp = diag(d_i), d_i = kp_i + gamma_i, Ki = alpha Kp (one alpha),
/// K = task_gain I. Equal entries are the scalar case.
#[derive(Clone, Debug, PartialEq)]
pub struct CertificateGains {
    pub kp: Vec<f64>,
    pub gamma: Vec<f64>,
    pub alpha: f64,
    pub task_gain: f64,
}

impl CertificateGains {
    /// d_i = kp_i + gamma_i.
    pub fn drive(&self) -> Vec<f64> {
        self.kp
            .iter()
            .zip(&self.gamma)
            .map(|(kp, gamma)| kp + gamma)
            .collect()
    }
}

/// What the certificate guarantees for the continuous loop started at the design start
/// (|x~(t0)| <= z0, v~(t0) = 0, xit(t0) = 0), docs/certificate.md section 7.
#[derive(Clone, Debug, PartialEq)]
pub struct Certificate {
    pub z0: f64,
    pub eta: f64,
    pub drive: DriveSpread,
    /// The comparison system on the least consistent box (R3).
    pub system: ComparisonSystem,
    /// B, the least invariant box (R2): y(t) <= B for all t.
    pub invariant_box: Vector3<f64>,
    /// sigma_x = B_X: |x~(t)| <= sigma_x for all t.
    pub sigma_x: f64,
    /// B_Z: |xit(t)| <= sigma_xit.
    pub sigma_xit: f64,
    /// v0 + v_row . B: |v~(t)| <= sigma_v.
    pub sigma_v: f64,
    /// sqrt(B_X^2 + B_Z^2 + sigma_v^2): |zt(t)| = |(x~, xit, v~)| <= sigma_zt.
    pub sigma_zt: f64,
    /// y_inf = -A^-1 b.
    pub y_inf: Vector3<f64>,
    /// The Perron pair A pi = -mu pi.
    pub mu: f64,
    pub pi: Vector3<f64>,
    /// y0 - y_inf <= theta pi.
    pub theta: f64,
    /// (R5): |x~(t)| <= c_x for t >= t0 + T.
    pub c_x: f64,
    /// V_inf = v0 + v_row . y_inf, the ultimate bound of |v~| before the margin eta.
    pub v_inf: f64,
    /// (1 + eta) sqrt(y_inf_X^2 + y_inf_Z^2 + V_inf^2): the ultimate |zt|.
    pub c_zt: f64,
    /// The paper's unshifted |z| = |(x~, xi, v~)|: y_inf_Z + kg / (alpha d_min) for |xi|.
    pub c_z: f64,
    /// The sharper T of (R6).
    pub settling_time: f64,
    /// T = (1/mu) ln(theta pi_X / (eta y_inf_X))^+ (R6).
    pub settling_time_perron: f64,
    /// n > m: |q_W(t) - q_W(t0)| <= B_Z + 2 kgW / (alpha d_min) (R4).
    pub free_joint_drift: Option<f64>,
    /// Per joint, the most torque the certified motion asks of its drive (R9).
    pub joint_torque: Vec<TorqueBound>,
}

/// |tau_i(t)| <= bound = (1 + margin) TQ_i + sqrt(d_i d_min) B_E for all t >= t0 (R9), below the
/// drive's limit: the limit is never reached, so the certificate holds with it.
#[derive(Clone, Debug, PartialEq)]
pub struct TorqueBound {
    pub joint: String,
    pub bound: f64,
    /// (1 + margin) TQ_i, the ideal motion's share of the bound.
    pub ideal: f64,
    pub limit: f64,
}

/// Why there is no certificate, and what would give one.
#[derive(Clone, Debug, PartialEq)]
pub enum CertificateError {
    /// A gain vector has the wrong length.
    GainLength {
        what: &'static str,
        len: usize,
        required: usize,
    },
    /// A gain that must be > 0 is not (`what` names it, e.g. "kp_2 + gamma_2").
    NotPositive { what: String, value: f64 },
    /// The bounds were computed for another K.
    TaskGain { gains: f64, bounds: f64 },
    /// z0 must lie inside the tube the bounds hold in.
    StartOutsideTube { z0: f64, tube_radius: f64 },
    /// n > m without a null space of vanishing columns (A3).
    Redundancy {
        dof: usize,
        m: usize,
        vanishing: Vec<usize>,
        needed: usize,
        largest_column: Option<Extreme>,
    },
    /// A region bound is infinite or NaN (e.g. a singular M).
    InfiniteBound { bound: Bound, extreme: Extreme },
    /// The decomposition that gives `figure` did not converge.
    NotConverged {
        figure: &'static str,
        error: NotConverged,
    },
    /// (R1): a leading principal minor of -A is <= 0 (1: k - JPX/d, 2: the (X, Z)
    /// block, 3: -det A).
    SmallGain {
        minor: usize,
        value: f64,
        d_min: f64,
        box_x: f64,
        box_v: f64,
    },
    /// (R3): the least invariant box leaves the tube.
    LeavesTube { sigma_x: f64, tube_radius: f64 },
    /// (R3, n > m): the free joints' drift leaves their box.
    FreeJointDrift { drift: f64, radius: f64 },
    /// (R3): the box iteration did not settle.
    NoConsistentBox { box_x: f64, box_v: f64 },
    /// No gamma up to `gamma` gives c_x <= c.
    TargetOutOfReach { c: f64, gamma: f64, c_x: f64 },
    /// (R9): the certified motion may ask a joint for more torque than its drive gives.
    TorqueLimit(TorqueBound),
    /// D / d_min is below the bounds' pattern P at a joint (B1P needs D >= d_min P).
    BelowPattern {
        joint: usize,
        gains: Vec<f64>,
        pattern: Vec<f64>,
    },
}

impl CertificateError {
    /// A larger gamma may remove the failure (R7): the gain conditions, not the input.
    pub fn raising_gamma_may_help(&self) -> bool {
        matches!(
            self,
            CertificateError::SmallGain { .. }
                | CertificateError::LeavesTube { .. }
                | CertificateError::FreeJointDrift { .. }
                | CertificateError::NoConsistentBox { .. }
        ) || matches!(self, CertificateError::TorqueLimit(t) if t.ideal < t.limit)
    }
}

impl fmt::Display for CertificateError {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        match self {
            CertificateError::GainLength { what, len, required } => {
                write!(f, "{what} has {len} entries; the robot has {required} joints")
            }
            CertificateError::NotPositive { what, value } => write!(f, "{what} = {value} must be > 0"),
            CertificateError::TaskGain { gains, bounds } => write!(
                f,
                "the gains have K = {gains} I but the bounds were computed for K = {bounds} I (GL, PL, PQ, P1 and PD depend on K); recompute the bounds with K = {gains}"
            ),
            CertificateError::StartOutsideTube { z0, tube_radius } => write!(
                f,
                "z0 = {z0} must be below the tube radius rho = {tube_radius} the bounds hold in; widen the tube or lower z0"
            ),
            CertificateError::Redundancy {
                dof,
                m,
                vanishing,
                needed,
                largest_column,
            } => {
                let joints: Vec<usize> = vanishing.iter().map(|j| j + 1).collect();
                write!(
                    f,
                    "n = {dof} > m = {m}, and the certificate covers a redundant task only when its null space is spanned by {needed} joints whose columns of J vanish on the whole region (A3, e.g. the PUMA 560's position task with the tip at the wrist centre)"
                )?;
                match largest_column {
                    Some(e) => write!(
                        f,
                        ": the columns of joints {joints:?} vanish at the start, but ||J_W|| = {:.3e} at t = {:.4} s, q = {:.4?}",
                        e.value, e.at.t, e.at.q
                    )?,
                    None => write!(f, ": the columns of joints {joints:?} vanish at the start")?,
                }
                write!(
                    f,
                    "; use a task with m = n, or a tip on the axes of the joints the task does not need"
                )
            }
            CertificateError::InfiniteBound { bound, extreme } => write!(
                f,
                "the region bound {} is {} at t = {:.4} s, q = {:.4?} (a singular M: massless links?); the certificate needs every bound finite",
                bound.symbol(),
                extreme.value,
                extreme.at.t,
                extreme.at.q
            ),
            CertificateError::SmallGain {
                minor,
                value,
                d_min,
                box_x,
                box_v,
            } => write!(
                f,
                "the small-gain condition (R1) fails at d_min = {d_min:.6} (on the box |x~| <= {box_x:.4e}, |v~| <= {box_v:.4e}): leading principal minor {minor} of -A is {value:.4e} <= 0, so -A is not a nonsingular M-matrix; raise gamma (the certificate holds from the threshold gamma up)"
            ),
            CertificateError::LeavesTube { sigma_x, tube_radius } => write!(
                f,
                "the least invariant box leaves the tube (R3): sigma_x = {sigma_x:.6} >= rho = {tube_radius}; raise gamma, lower z0, or widen the tube (the bounds grow with it)"
            ),
            CertificateError::NotConverged { figure, error } => write!(
                f,
                "{figure} could not be computed: {error}; the region bounds hold non-finite or extreme values"
            ),
            CertificateError::FreeJointDrift { drift, radius } => write!(
                f,
                "the drift bound B_Z + 2 kgW / (alpha d_min) = {drift:.6} rad of the joints the task does not move reaches their box r_W = {radius} (R3, R4); raise gamma or widen the free joints' box"
            ),
            CertificateError::NoConsistentBox { box_x, box_v } => write!(
                f,
                "the box |x~| <= Xbar, |v~| <= Vbar did not settle after {BOX_ROUNDS} rounds (last Xbar = {box_x:.4e}, Vbar = {box_v:.4e}): the small-gain loop is too close to its limit; raise gamma"
            ),
            CertificateError::TargetOutOfReach { c, gamma, c_x } => write!(
                f,
                "no gamma up to {gamma:e} certifies c = {c}: there c_x = {c_x:.4e}"
            ),
            CertificateError::BelowPattern {
                joint,
                gains,
                pattern,
            } => write!(
                f,
                "the gains' pattern d_i / d_min = {gains:.4?} is below the bounds' pattern {pattern:.4?} at joint {} (B1P): compute the bounds for this pattern, or with none (equal gains)",
                joint + 1
            ),
            CertificateError::TorqueLimit(t) => {
                write!(
                    f,
                    "joint {} may be asked for up to {:.4e} N m (N) but its drive gives at most {} (R9), {:.3} times its limit: the ideal motion in the tube needs up to TQ = {:.4e}",
                    t.joint,
                    t.bound,
                    t.limit,
                    t.bound / t.limit,
                    t.ideal
                )?;
                if t.ideal < t.limit {
                    write!(
                        f,
                        " and the drive's torque error the rest; raise gamma or lower z0"
                    )
                } else {
                    write!(
                        f,
                        " alone, which no gain changes; slow the trajectory, narrow the tube, or raise the limit"
                    )
                }
            }
        }
    }
}

impl std::error::Error for CertificateError {}

/// Checks the gains against the bounds; the drive's spread.
fn check(
    bounds: &CertificateBounds,
    gains: &CertificateGains,
    z0: f64,
) -> Result<DriveSpread, CertificateError> {
    let n = bounds.dof;
    for (what, v) in [("kp", &gains.kp), ("gamma", &gains.gamma)] {
        if v.len() != n {
            return Err(CertificateError::GainLength {
                what,
                len: v.len(),
                required: n,
            });
        }
    }
    let drive = gains.drive();
    for (i, &d) in drive.iter().enumerate() {
        if !(d > 0.0 && d.is_finite()) {
            return Err(CertificateError::NotPositive {
                what: format!("kp_{0} + gamma_{0}", i + 1),
                value: d,
            });
        }
    }
    if !(gains.alpha > 0.0 && gains.alpha.is_finite()) {
        return Err(CertificateError::NotPositive {
            what: "alpha".into(),
            value: gains.alpha,
        });
    }
    if (gains.task_gain - bounds.task_gain).abs() > 1e-12 * bounds.task_gain {
        return Err(CertificateError::TaskGain {
            gains: gains.task_gain,
            bounds: bounds.task_gain,
        });
    }
    if !(z0 >= 0.0 && z0 < bounds.tube_radius) {
        return Err(CertificateError::StartOutsideTube {
            z0,
            tube_radius: bounds.tube_radius,
        });
    }
    if let NullSpace::Unsupported {
        vanishing,
        needed,
        largest_column,
    } = &bounds.null_space
    {
        return Err(CertificateError::Redundancy {
            dof: n,
            m: bounds.space.dim(),
            vanishing: vanishing.clone(),
            needed: *needed,
            largest_column: largest_column.clone(),
        });
    }
    // The comparison system reads every bound but the free joints'.
    for bound in Bound::ALL.into_iter().filter(|b| !b.of_free_joints()) {
        let extreme = bounds.extreme(bound);
        if !extreme.value.is_finite() {
            return Err(CertificateError::InfiniteBound {
                bound,
                extreme: extreme.clone(),
            });
        }
    }
    let d_min = drive.iter().copied().fold(f64::INFINITY, f64::min);
    let own: Vec<f64> = drive.iter().map(|d| d / d_min).collect();
    let pattern = &bounds.drive_pattern;
    if let Some(joint) = (0..n).find(|&i| own[i] < pattern[i] * (1.0 - PATTERN_TOLERANCE)) {
        return Err(CertificateError::BelowPattern {
            joint,
            gains: own,
            pattern: pattern.clone(),
        });
    }
    Ok(DriveSpread {
        d_min,
        d_max: drive.iter().copied().fold(0.0, f64::max),
        alpha: gains.alpha,
        follows_pattern: (0..n).all(|i| (own[i] - pattern[i]).abs() <= PATTERN_TOLERANCE * pattern[i]),
    })
}

/// The comparison system on the least consistent box (R3), and its invariant box: from
/// Xbar = z0, Vbar = 0, repeat Xbar <- min(rho, (1 + 1e-3) B_X), Vbar <- (1 + 1e-3) sigma_v;
/// every entry of A, b, y0 is non-decreasing in Xbar and Vbar, so the boxes increase to
/// the least fixed point when there is one (and (R1) fails on a box that is too small
/// only if it fails on every larger one).
fn consistent_system(
    bounds: &CertificateBounds,
    drive: &DriveSpread,
    z0: f64,
) -> Result<(ComparisonSystem, Vector3<f64>), CertificateError> {
    let rho = bounds.tube_radius;
    let (mut box_x, mut box_v) = (z0, 0.0);
    for _ in 0..BOX_ROUNDS {
        let system = comparison_system(bounds, drive, z0, box_x, box_v);
        if let Some((k, &value)) = leading_minors(&system.a)
            .iter()
            .enumerate()
            .find(|(_, m)| **m <= 0.0)
        {
            return Err(CertificateError::SmallGain {
                minor: k + 1,
                value,
                d_min: drive.d_min,
                box_x,
                box_v,
            });
        }
        let invariant = least_invariant_box(&system.a, &system.b, &system.y0);
        let sigma_v = system.v0 + system.v_row.dot(&invariant);
        if invariant[0] >= rho {
            return Err(CertificateError::LeavesTube {
                sigma_x: invariant[0],
                tube_radius: rho,
            });
        }
        let next_x = rho.min((1.0 + BOX_MARGIN) * invariant[0]);
        let next_v = (1.0 + BOX_MARGIN) * sigma_v;
        let settled = |next: f64, now: f64| (next - now).abs() <= 1e-12 * next;
        if settled(next_x, box_x) && settled(next_v, box_v) && invariant[0] < box_x && sigma_v < box_v {
            return Ok((system, invariant));
        }
        (box_x, box_v) = (next_x, next_v);
    }
    Err(CertificateError::NoConsistentBox { box_x, box_v })
}

/// (R9): tau = D phi + g = p + e + g, so |tau_i| <= TQ_i + |e_i| and |e_i| <=
/// sqrt(d_i) |D^(-1/2) e| = sqrt(d_i d_min) E <= sqrt(d_i d_min) B_E, TQ_i with its margin;
/// Err at the first joint whose bound reaches its limit.
fn torque_bounds(
    bounds: &CertificateBounds,
    gains: &CertificateGains,
    drive: &DriveSpread,
    box_e: f64,
) -> Result<Vec<TorqueBound>, CertificateError> {
    let torques = bounds.joints.iter().zip(&bounds.joint_torque).zip(gains.drive());
    torques
        .map(|((joint, ideal), d)| {
            let ideal = (1.0 + TORQUE_MARGIN) * ideal.value;
            let torque = TorqueBound {
                joint: joint.name.clone(),
                bound: ideal + (d * drive.d_min).sqrt() * box_e,
                ideal,
                limit: joint.drive.torque_limit,
            };
            if torque.bound < torque.limit {
                Ok(torque)
            } else {
                Err(CertificateError::TorqueLimit(torque))
            }
        })
        .collect()
}

/// The certificate of docs/certificate.md section 7 for the gains, from the design start
/// (|x~(t0)| <= z0, v~(t0) = 0, xit(t0) = 0: xi(t0) = Ki^-1 g(q0)).
///
/// (R1) -A a nonsingular M-matrix, (R2) the least invariant box B, (R3) the box it is
/// linearised on holds it (and, n > m, (R4) the free joints stay in their box). Then for
/// all t >= t0: |x~| <= sigma_x = B_X, |xit| <= B_Z, |v~| <= sigma_v, and
/// y(t) <= y_inf + theta e^(-mu (t - t0)) pi, so |x~| <= c_x = (1 + eta) y_inf_X for
/// t >= t0 + T (R5, R6), and (R9) no joint's torque reaches its limit. The null-space
/// gain k0 of robofmu's RMRC is taken as 0; the drive trains' friction is covered (A1).
pub fn certify(
    bounds: &CertificateBounds,
    gains: &CertificateGains,
    z0: f64,
) -> Result<Certificate, CertificateError> {
    let drive = check(bounds, gains, z0)?;
    let (system, invariant) = consistent_system(bounds, &drive, z0)?;
    let sigma_v = system.v0 + system.v_row.dot(&invariant);
    let free_joint_drift = match &bounds.null_space {
        NullSpace::FreeJoints(free) => {
            let drift = invariant[1] + 2.0 * bounds.value(Bound::FreeGravity) / (drive.alpha * drive.d_min);
            if drift >= free.radius {
                return Err(CertificateError::FreeJointDrift {
                    drift,
                    radius: free.radius,
                });
            }
            Some(drift)
        }
        _ => None,
    };
    let joint_torque = torque_bounds(bounds, gains, &drive, invariant[2])?;
    let a = &system.a;
    let y_inf = -a.lu().solve(&system.b).expect("(R1): A is nonsingular");
    let (mu, pi) = perron_pair(a).map_err(|error| CertificateError::NotConverged {
        figure: "the Perron pair of the comparison matrix A",
        error,
    })?;
    let theta = perron_excess(&system.y0, &y_inf, &pi);
    let c_x = (1.0 + ETA) * y_inf[0];
    let v_inf = system.v0 + system.v_row.dot(&y_inf);
    let unshifted = y_inf[1] + bounds.value(Bound::Gravity) / (drive.alpha * drive.d_min);
    Ok(Certificate {
        z0,
        eta: ETA,
        drive,
        invariant_box: invariant,
        sigma_x: invariant[0],
        sigma_xit: invariant[1],
        sigma_v,
        sigma_zt: (invariant[0].powi(2) + invariant[1].powi(2) + sigma_v * sigma_v).sqrt(),
        c_x,
        v_inf,
        c_zt: (1.0 + ETA) * (y_inf[0].powi(2) + y_inf[1].powi(2) + v_inf * v_inf).sqrt(),
        c_z: (1.0 + ETA) * (y_inf[0].powi(2) + unshifted * unshifted + v_inf * v_inf).sqrt(),
        settling_time: settling_time(a, &system.y0, &y_inf, (mu, &pi), c_x),
        settling_time_perron: perron_settling_time(theta, mu, &pi, c_x - y_inf[0]),
        y_inf,
        mu,
        pi,
        theta,
        free_joint_drift,
        joint_torque,
        system,
    })
}
