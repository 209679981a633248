//! A sharper certificate of the closed loop's tracking error, of order 1/gamma
//! (docs/certificate.md; the equation labels below are its).
//!
//! The loop: vd = J^+ (xd' + K x~), K = k I; tau = D v~ + alpha D xi, xi' = v~,
//! D = diag(kp_i + gamma_i); M(q) qdd + C(q, qd) qd + g(q) + tau_f(qd) = tau (armature
//! inside M; the drive trains' friction tau_f, viscous inside the ideal torque p, Coulomb a
//! bounded disturbance: A1), continuous in time (A7), started at the design start |x~(t0)| <= z0,
//! v~(t0) = 0, xi(t0) = (alpha D)^-1 g(q0). The null-space term of robofmu's RMRC is
//! taken as absent (k0 = 0). The three scalars X = |x~|, Z = |xit| (xit = xi -
//! (alpha D)^-1 g(q)) and E = |D^(-1/2) e| / sqrt(d_min) (e = D (v~ + alpha xit) - p, p the
//! torque of the ideal RMRC motion) obey D+y <= A y + b with a Metzler A built from region
//! bounds (C). If -A is a nonsingular M-matrix (R1) and its least invariant box fits the
//! box it was built on (R3), then for all t >= t0
//!
//! ```text
//! |x~(t)| <= sigma_x,   |xit(t)| <= B_Z,   |v~(t)| <= sigma_v,
//! |x~(t)| <= c_x = (1 + eta) y_inf_X   for t >= t0 + T,   y_inf = -A^-1 b,
//! ```
//!
//! with c_x ~ (1 + eta) [JP0 + kJ (P0 + G0/alpha)] / (k (kp + gamma)) for large gamma (R8).
//!
//! - [`certificate_bounds`]: the region bounds of section 3 ([`figures`] per configuration,
//!   maximised over the region by the same search as the paper's bounds).
//! - [`certify`]: the certificate for given gains (sections 6 and 7, [`comparison`]).
//! - [`threshold_gamma`], [`gamma_for_target`]: the least gamma for which it holds, or for
//!   which c_x <= c, by bisection (R7).
//!
//! Redundant tasks (n > m) are covered only when the null space of J is spanned by joints
//! whose columns of J vanish on the region (A3, the PUMA 560's position task with the wrist
//! centre as tip); the region then includes a box of those joints. The certified motion
//! never asks a joint for its torque limit (R9), so the limit does not change it.

mod bounds;
mod certify;
pub mod comparison;
pub mod figures;
mod gamma_search;
mod ideal_motion;

pub use bounds::{
    CERTIFICATE_SAMPLING, CertificateBounds, CertificateProblem, JointDrive, NullSpace, VANISHING_COLUMN,
    certificate_bounds,
};
pub use certify::{
    Certificate, CertificateError, CertificateGains, ETA, TORQUE_MARGIN, TorqueBound, certify,
};
pub use figures::{Bound, CertificateFigureEvaluator, CertificateFigures};
pub use gamma_search::{CertifiedGamma, GAMMA_CEILING, GainPattern, gamma_for_target, threshold_gamma};
pub use ideal_motion::{IdealMotion, MotionSingularity};
