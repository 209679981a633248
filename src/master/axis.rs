//! A chart axis whose ticks and labels are computed here (linear_ticks, log_ticks), not by
//! plotters, whose labels of a short or small range repeat ("0.0 0.0") or overprint.

use plotters::coord::ranged1d::{KeyPointHint, NoDefaultFormatting, Ranged, ValueFormatter};
use plotters::coord::types::RangedCoordf64;
use std::ops::Range;

/// Labelled ticks (value, label) and light ones, in the axis' coordinate.
#[derive(Debug, PartialEq)]
pub struct Ticks {
    pub keys: Vec<(f64, String)>,
    pub light: Vec<f64>,
}

pub struct Axis {
    inner: RangedCoordf64,
    ticks: Ticks,
}

impl Axis {
    pub fn new(range: Range<f64>, ticks: Ticks) -> Self {
        Self {
            inner: range.into(),
            ticks,
        }
    }
}

impl Ranged for Axis {
    type FormatOption = NoDefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.inner.map(value, limit)
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            self.ticks.light.clone()
        } else {
            self.ticks.keys.iter().map(|k| k.0).collect()
        }
    }

    fn range(&self) -> Range<f64> {
        self.inner.range()
    }
}

impl ValueFormatter<f64> for Axis {
    fn format_ext(&self, value: &f64) -> String {
        self.ticks
            .keys
            .iter()
            .find(|k| k.0 == *value)
            .map(|k| k.1.clone())
            .unwrap_or_default()
    }
}
