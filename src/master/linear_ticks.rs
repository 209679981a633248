//! The ticks of a linear axis: a step of 1, 2 or 5 times a power of ten giving at most
//! MAX_TICKS labels, each with the digits the step needs (plotters prints "0.0" for
//! every tick of an axis in 1e-5).

use super::axis::Ticks;

const MAX_TICKS: f64 = 8.0;

/// The ticks of [lo, hi] (lo < hi), with light ones at a fifth of the step.
pub fn linear_ticks(lo: f64, hi: f64) -> Ticks {
    let raw = (hi - lo) / MAX_TICKS;
    let power = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * power)
        .find(|&s| s >= raw * (1.0 - 1e-12))
        .unwrap_or(10.0 * power);
    let multiples =
        |step: f64| ((lo / step).ceil() as i64..=(hi / step).floor() as i64).map(move |k| k as f64 * step);
    let largest = lo.abs().max(hi.abs());
    Ticks {
        keys: multiples(step).map(|v| (v, label(v, step, largest))).collect(),
        light: multiples(step / 5.0).collect(),
    }
}

/// `v` with the decimals of `step`; in e-notation on an axis whose values reach past
/// 1e5 or stay under 1e-3.
fn label(v: f64, step: f64, largest: f64) -> String {
    if v.abs() < step / 2.0 {
        return "0".into();
    }
    let exponent = |x: f64| x.log10().floor() as i32;
    let (top, fine) = (exponent(largest), exponent(step * (1.0 + 1e-9)));
    if !(-3..5).contains(&top) {
        let decimals = (exponent(v.abs()) - fine).max(0) as usize;
        format!("{v:.decimals$e}")
    } else {
        let decimals = (-fine).max(0) as usize;
        format!("{v:.decimals$}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn labels(lo: f64, hi: f64) -> Vec<String> {
        linear_ticks(lo, hi).keys.into_iter().map(|k| k.1).collect()
    }

    #[test]
    fn labels_carry_the_digits_of_their_step_and_never_repeat() {
        assert_eq!(labels(-13.7, 23.3), ["-10", "-5", "0", "5", "10", "15", "20"]);
        assert_eq!(labels(-0.41, 0.02), ["-0.4", "-0.3", "-0.2", "-0.1", "0"]);
        for (lo, hi) in [(-3.3e-5, 3.2e-5), (-0.41, 0.02), (0.0, 1e7), (1.5, 1.50001)] {
            let labels = labels(lo, hi);
            assert!(labels.len() >= 3 && labels.len() <= 9, "{lo}..{hi}: {labels:?}");
            let mut unique = labels.clone();
            unique.dedup();
            assert_eq!(unique, labels, "{lo}..{hi}");
        }
        assert_eq!(
            labels(-3.3e-5, 3.2e-5),
            ["-3e-5", "-2e-5", "-1e-5", "0", "1e-5", "2e-5", "3e-5"]
        );
    }
}
