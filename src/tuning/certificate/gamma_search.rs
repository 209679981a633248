use super::bounds::CertificateBounds;
use super::certify::{Certificate, CertificateError, CertificateGains, certify};

/// The largest gamma the searches try.
pub const GAMMA_CEILING: f64 = 1e15;
/// The searches stop when the bracket [lo, hi] is this narrow relative to hi.
const RELATIVE_WIDTH: f64 = 1e-6;

/// The gains but gamma: kp_i, alpha and K fixed, and one gamma added to every joint,
/// d_i = kp_i + gamma, or with `proportional` to every joint in proportion to its kp,
/// d_i = kp_i (1 + gamma / min kp), so that D / d_min keeps kp's pattern (the bounds
/// marked P then take it, (B1P)). Every entry of A, b and y0 is non-increasing in d_min
/// and non-decreasing in s_D = sqrt(d_max / d_min), which falls or stays as gamma grows,
/// so the certificate, once it holds, holds for every larger gamma and c_x falls (R7).
#[derive(Clone, Debug, PartialEq)]
pub struct GainPattern {
    pub kp: Vec<f64>,
    pub alpha: f64,
    pub task_gain: f64,
    pub proportional: bool,
}

impl GainPattern {
    pub fn with_gamma(&self, gamma: f64) -> CertificateGains {
        let least = self.kp.iter().copied().fold(f64::INFINITY, f64::min);
        CertificateGains {
            kp: self.kp.clone(),
            gamma: self
                .kp
                .iter()
                .map(|kp| {
                    if self.proportional {
                        kp * gamma / least
                    } else {
                        gamma
                    }
                })
                .collect(),
            alpha: self.alpha,
            task_gain: self.task_gain,
        }
    }

    /// The drive gains' pattern the bounds are for: kp's when proportional, none (equal
    /// gains) otherwise.
    pub fn drive_pattern(&self) -> Vec<f64> {
        if self.proportional {
            self.kp.clone()
        } else {
            Vec::new()
        }
    }
}

/// A least gamma a search found, with its certificate.
#[derive(Clone, Debug, PartialEq)]
pub struct CertifiedGamma {
    pub gamma: f64,
    pub certificate: Certificate,
}

/// The least gamma >= 0 (to a relative 1e-6, rounded up) whose certificate holds and, with
/// a target, has c_x <= target, by bisection (R7), with that certificate.
fn least_gamma(
    bounds: &CertificateBounds,
    pattern: &GainPattern,
    z0: f64,
    target: Option<f64>,
) -> Result<CertifiedGamma, CertificateError> {
    for (i, &kp) in pattern.kp.iter().enumerate() {
        if !(kp > 0.0 && kp.is_finite()) {
            return Err(CertificateError::NotPositive {
                what: format!("kp_{}", i + 1),
                value: kp,
            });
        }
    }
    let attempt = |gamma: f64| certify(bounds, &pattern.with_gamma(gamma), z0);
    let good = |found: &Certificate| target.is_none_or(|c| found.c_x <= c);
    let mut lo = 0.0;
    match attempt(0.0) {
        Ok(found) if good(&found) => {
            return Ok(CertifiedGamma {
                gamma: 0.0,
                certificate: found,
            });
        }
        Err(e) if !e.raising_gamma_may_help() => return Err(e),
        _ => {}
    }
    let mut hi = 1.0;
    let mut found = loop {
        match attempt(hi) {
            Ok(found) if good(&found) => break found,
            Ok(found) if hi >= GAMMA_CEILING => {
                return Err(CertificateError::TargetOutOfReach {
                    c: target.expect("only a target can be out of reach"),
                    gamma: hi,
                    c_x: found.c_x,
                });
            }
            Err(e) if hi >= GAMMA_CEILING || !e.raising_gamma_may_help() => return Err(e),
            _ => {}
        }
        lo = hi;
        hi *= 4.0;
    };
    while hi - lo > RELATIVE_WIDTH * hi {
        let mid = if lo > 0.0 { (lo * hi).sqrt() } else { hi / 2.0 };
        match attempt(mid) {
            Ok(at_mid) if good(&at_mid) => (hi, found) = (mid, at_mid),
            _ => lo = mid,
        }
    }
    Ok(CertifiedGamma {
        gamma: hi,
        certificate: found,
    })
}

/// The least common gamma for which the certificate holds at all, (R1) and (R3)
/// (docs/certificate.md, section 8, step 5), with its certificate.
pub fn threshold_gamma(
    bounds: &CertificateBounds,
    pattern: &GainPattern,
    z0: f64,
) -> Result<CertifiedGamma, CertificateError> {
    least_gamma(bounds, pattern, z0, None)
}

/// The least common gamma whose certificate gives c_x <= c (section 8, step 6), with its
/// certificate.
pub fn gamma_for_target(
    bounds: &CertificateBounds,
    pattern: &GainPattern,
    z0: f64,
    c: f64,
) -> Result<CertifiedGamma, CertificateError> {
    least_gamma(bounds, pattern, z0, Some(c))
}
