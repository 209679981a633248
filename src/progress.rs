//! Told how far a long computation has got, so that a front end can draw a progress bar.

/// Told how far a long computation has got (e.g. to draw a progress bar).
pub trait Progress {
    /// A stage of `total` steps begins.
    fn begin(&mut self, stage: &str, total: u64);
    fn advance(&mut self, steps: u64);
}

/// Reports nothing.
pub struct Silent;

impl Progress for Silent {
    fn begin(&mut self, _stage: &str, _total: u64) {}
    fn advance(&mut self, _steps: u64) {}
}
