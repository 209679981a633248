//! A run's time series as the replay reads them: a table of named columns (a CSV of
//! `robofmu simulate --csv`, of `scripts/cosim.py`, of any master; or a run's record),
//! its columns matched to the robot's joints, and the frames kept for the page.

use std::path::Path;

/// Frames per second of simulated time the page keeps at most.
pub const FRAME_RATE: f64 = 60.0;

/// Named columns, one row per time point.
pub struct RunTable {
    pub columns: Vec<String>,
    /// Rows of `columns.len()` values.
    pub values: Vec<f64>,
}

impl RunTable {
    /// Reads a CSV with a header row (a column `time`, or the first column, is the time).
    pub fn from_csv(path: &Path) -> Result<RunTable, String> {
        let shown = path.display();
        let mut reader = csv::Reader::from_path(path).map_err(|e| format!("{shown}: cannot read: {e}"))?;
        let columns: Vec<String> = reader
            .headers()
            .map_err(|e| format!("{shown}: no header row: {e}"))?
            .iter()
            .map(|c| c.trim().to_owned())
            .collect();
        let mut values = Vec::new();
        for (k, record) in reader.records().enumerate() {
            let record = record.map_err(|e| format!("{shown}: row {}: {e}", k + 2))?;
            if record.len() != columns.len() {
                return Err(format!(
                    "{shown}: row {} has {} values for {} columns",
                    k + 2,
                    record.len(),
                    columns.len()
                ));
            }
            for (cell, column) in record.iter().zip(&columns) {
                let value = cell.trim().parse::<f64>().map_err(|_| {
                    format!(
                        "{shown}: row {}, column '{column}': '{cell}' is not a number",
                        k + 2
                    )
                })?;
                values.push(value);
            }
        }
        if values.is_empty() {
            return Err(format!("{shown}: no rows after the header"));
        }
        Ok(RunTable { columns, values })
    }

    pub fn rows(&self) -> usize {
        self.values.len() / self.columns.len().max(1)
    }

    pub fn value(&self, row: usize, column: usize) -> f64 {
        self.values[row * self.columns.len() + column]
    }

    /// The time column: `time`, else the first.
    pub fn time_column(&self) -> usize {
        self.columns.iter().position(|c| c == "time").unwrap_or(0)
    }

    /// The rows the page keeps: the first, then each one at least 1 / FRAME_RATE after the
    /// last kept, and the last.
    pub fn frames(&self) -> Vec<usize> {
        let time = self.time_column();
        let mut kept = Vec::new();
        let mut next = f64::NEG_INFINITY;
        for row in 0..self.rows() {
            let t = self.value(row, time);
            if t >= next - 1e-9 / FRAME_RATE {
                kept.push(row);
                next = t + 1.0 / FRAME_RATE;
            }
        }
        let last = self.rows() - 1;
        if kept.last() != Some(&last) {
            kept.push(last);
        }
        kept
    }

    /// The columns of vector `base` with `n` elements (`base[1]` ... `base[n]`, with or
    /// without a `COMPONENT.` prefix, the first prefix that has them all), else those
    /// named `names` (with or without a prefix); None when neither is there.
    pub fn vector(&self, base: &str, n: usize, names: &[&str]) -> Option<Vec<usize>> {
        let prefixes = self.columns.iter().filter_map(|c| {
            c.strip_suffix(&format!("{base}[1]"))
                .filter(|p| p.is_empty() || p.ends_with('.'))
        });
        for prefix in prefixes {
            let found: Option<Vec<usize>> = (1..=n)
                .map(|i| self.column(&format!("{prefix}{base}[{i}]")))
                .collect();
            if found.is_some() {
                return found;
            }
        }
        if names.len() != n || names.is_empty() {
            return None;
        }
        names
            .iter()
            .map(|name| {
                self.column(name)
                    .or_else(|| self.columns.iter().position(|c| c.ends_with(&format!(".{name}"))))
            })
            .collect()
    }

    /// The columns named `names` exactly, or why not (naming the first missing one).
    pub fn named(&self, names: &[String]) -> Result<Vec<usize>, String> {
        names
            .iter()
            .map(|name| {
                self.column(name)
                    .ok_or_else(|| format!("no column '{name}' (the columns are {})", self.shown_columns()))
            })
            .collect()
    }

    fn column(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c == name)
    }

    /// The first columns, for messages.
    pub fn shown_columns(&self) -> String {
        let shown: Vec<&str> = self.columns.iter().take(12).map(String::as_str).collect();
        let more = self.columns.len().saturating_sub(shown.len());
        if more == 0 {
            shown.join(", ")
        } else {
            format!("{}, ... ({more} more)", shown.join(", "))
        }
    }
}
