//! The ticks of a logarithmic axis, drawn as a linear axis in log10(y): plotters' own log
//! axis labels every mantissa of a short range and prints its labels over each other.

use super::axis::Ticks;

/// At most this many labelled decades.
const MAX_DECADES: usize = 8;

/// The ticks of the axis [lo, hi] (log10(y), hi - lo >= 1): the decades, every few of
/// them on a long axis; on an axis of under three decades also 2 and 5 of each.
pub fn log_ticks(lo: f64, hi: f64) -> Ticks {
    let (first, last) = (lo.ceil() as i32, hi.floor() as i32);
    let decades = (last - first + 1).max(1) as usize;
    let every = decades.div_ceil(MAX_DECADES) as i32;
    let inside = |v: &f64| (lo..=hi).contains(v);
    let mut keys: Vec<f64> = (first..=last)
        .filter(|d| (d - first) % every == 0)
        .map(f64::from)
        .collect();
    let mut light = Vec::new();
    for decade in first - 1..=last {
        for mantissa in 2..=9 {
            let v = f64::from(decade) + f64::from(mantissa).log10();
            if !inside(&v) {
                continue;
            }
            if decades < 3 && (mantissa == 2 || mantissa == 5) {
                keys.push(v);
            } else if every == 1 {
                light.push(v);
            }
        }
    }
    keys.sort_by(f64::total_cmp);
    Ticks {
        keys: keys.into_iter().map(|v| (v, log_label(v))).collect(),
        light,
    }
}

/// The label of the tick at log10(y) = v: "1e-5", "2e-5".
fn log_label(v: f64) -> String {
    let mut exponent = v.floor();
    let mut mantissa = 10f64.powf(v - exponent).round();
    if mantissa >= 10.0 {
        mantissa = 1.0;
        exponent += 1.0;
    }
    format!("{mantissa}e{exponent}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_long_axis_labels_decades_only_and_at_most_eight() {
        let ticks = log_ticks(-12.3, -4.7);
        let keys: Vec<f64> = ticks.keys.iter().map(|k| k.0).collect();
        assert_eq!(keys, (-12..=-5).map(f64::from).collect::<Vec<_>>());
        let ticks = log_ticks(-300.0, 0.0);
        assert!(
            ticks.keys.len() <= MAX_DECADES && ticks.keys.len() >= 4,
            "{:?}",
            ticks.keys
        );
        assert!(ticks.light.is_empty());
    }

    #[test]
    fn a_short_axis_adds_two_and_five_and_no_label_repeats() {
        // |z| of a run against sigma and c: 7e-3 .. 0.22.
        let ticks = log_ticks(7e-3f64.log10(), 0.22f64.log10());
        let labels: Vec<&str> = ticks.keys.iter().map(|k| k.1.as_str()).collect();
        assert_eq!(labels, ["1e-2", "2e-2", "5e-2", "1e-1", "2e-1"]);
        assert_eq!(log_label(0.0), "1e0");
        assert_eq!(log_label(10f64.log10() - 1e-12), "1e1");
    }
}
