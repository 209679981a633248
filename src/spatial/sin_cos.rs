// The polynomial coefficients are fdlibm's, digit for digit.
#![allow(clippy::excessive_precision)]

use std::f64::consts::FRAC_2_PI;

// pi/2 = PIO2_HI + PIO2_LO to 86 bits; PIO2_HI has 33 bits, so n PIO2_HI is exact for
// |n| < 2^20 (fdlibm's pio2_1 and pio2_1t).
const PIO2_HI: f64 = f64::from_bits(0x3FF9_21FB_5440_0000);
const PIO2_LO: f64 = f64::from_bits(0x3DD0_B461_1A62_6331);

const ROUNDING_SHIFT: f64 = 6_755_399_441_055_744.0;

/// Beyond this |x| the two-part reduction loses bits and libm's is used.
const REDUCTION_LIMIT: f64 = 1.0e5;

/// `(sin x, cos x)` within an ulp, inlined: joint angles make the libm call a large
/// share of the forward kinematics. x = n pi/2 + r with |r| <= pi/4 (Cody-Waite
/// reduction, r carried as head + tail), fdlibm's minimax polynomials for sin and cos
/// on [-pi/4, pi/4], and n mod 4 picks the order and signs. NaN, infinities and
/// |x| >= 1e5 go to libm.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.is_nan() || x.abs() >= REDUCTION_LIMIT {
        return x.sin_cos();
    }
    // Adding and subtracting 1.5 2^52 rounds to the nearest integer without a libm call.
    let n = (x * FRAC_2_PI + ROUNDING_SHIFT) - ROUNDING_SHIFT;
    let reduced = x - n * PIO2_HI;
    let w = n * PIO2_LO;
    let head = reduced - w;
    let tail = (reduced - head) - w;
    let (s, c) = (kernel_sin(head, tail), kernel_cos(head, tail));
    match (n as i64) & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

/// sin(x + y) for |x| <= pi/4, |y| <= ulp(x) / 2 (fdlibm's __kernel_sin).
#[inline]
fn kernel_sin(x: f64, y: f64) -> f64 {
    const S1: f64 = -1.666_666_666_666_663_243_48e-01;
    const S2: f64 = 8.333_333_333_322_489_461_24e-03;
    const S3: f64 = -1.984_126_982_985_794_931_34e-04;
    const S4: f64 = 2.755_731_370_707_006_767_89e-06;
    const S5: f64 = -2.505_076_025_340_686_341_95e-08;
    const S6: f64 = 1.589_690_995_211_550_102_21e-10;
    let z = x * x;
    let w = z * z;
    let r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    let v = z * x;
    x - ((z * (0.5 * y - v * r) - y) - v * S1)
}

/// cos(x + y) for |x| <= pi/4, |y| <= ulp(x) / 2 (fdlibm's __kernel_cos).
#[inline]
fn kernel_cos(x: f64, y: f64) -> f64 {
    const C1: f64 = 4.166_666_666_666_660_190_37e-02;
    const C2: f64 = -1.388_888_888_887_410_957_49e-03;
    const C3: f64 = 2.480_158_728_947_672_941_78e-05;
    const C4: f64 = -2.755_731_435_139_066_330_35e-07;
    const C5: f64 = 2.087_572_321_298_174_827_90e-09;
    const C6: f64 = -1.135_964_755_778_819_482_65e-11;
    let z = x * x;
    let w = z * z;
    let r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let half_z = 0.5 * z;
    let w = 1.0 - half_z;
    w + (((1.0 - w) - half_z) + (z * r - x * y))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_libm_to_an_ulp() {
        let mut worst: f64 = 0.0;
        let quarter_turns = (0..=40).map(|k| (k as f64 - 20.0) * std::f64::consts::FRAC_PI_2);
        let grid = (0..200_001).map(|k| -20.0 + k as f64 * 2e-4);
        for x in grid
            .chain(quarter_turns)
            .chain([0.0, -0.0, 1e-300, 7e4, 1e5, 1e300])
        {
            let (s, c) = sin_cos(x);
            let (s_libm, c_libm) = x.sin_cos();
            worst = worst.max((s - s_libm).abs()).max((c - c_libm).abs());
        }
        assert!(worst <= f64::EPSILON, "worst difference {worst:e}");
        let (s, c) = sin_cos(f64::NAN);
        assert!(s.is_nan() && c.is_nan());
    }
}
