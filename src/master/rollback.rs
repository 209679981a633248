//! Step rejection with rollback (`simulate --retry N`). Before every communication step
//! the master saves every FMU's state (fmi2GetFMUstate) and the outputs it holds. A step
//! that an FMU refuses (Discard or Error) or after which an output is not finite is undone
//! (fmi2SetFMUstate) and taken as two steps of h/2, each of which may fail and be halved
//! again, up to N halvings; then the grid resumes. The points in between are connected and
//! stepped as a run with the shorter step connects and steps them, at the times that run
//! computes (start + j h/2^d, exact for halvings), so that a retried step gives bit for bit
//! what a fresh run with the shorter step gives over it. They are not observed: the record
//! and the tracking keep the grid.

use super::component::Component;
use super::exchange::Exchange;
use super::run::{Failure, Master, Scheme, Timing};

/// The most halvings `--retry` takes: h / 2^30 is a billionth of the step.
const MAX_HALVINGS: u32 = 30;

/// How many retried steps the summary lists by time (it counts them all).
const LISTED: usize = 1000;

/// A grid step that failed and was taken in shorter steps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RetriedStep {
    /// The communication point the step started from.
    pub time: f64,
    /// The deepest halving it needed (its shortest step is h / 2^halvings).
    pub halvings: u32,
}

/// The retried steps of a run.
#[derive(Default, Debug)]
pub struct RetriedSteps {
    pub count: usize,
    /// The first [`LISTED`] of them.
    pub first: Vec<RetriedStep>,
}

/// Why `components` cannot run with `halvings` halvings of a failed step, if they cannot.
pub fn refusal(components: &[Component], halvings: u32) -> Option<String> {
    if halvings > MAX_HALVINGS {
        return Some(format!(
            "--retry {halvings} halves a step more often than the {MAX_HALVINGS} times it may (h / 2^{MAX_HALVINGS})"
        ));
    }
    let why = components.iter().find_map(Component::why_no_saved_state)?;
    Some(format!(
        "--retry restores every FMU's state before it retries a step, but {why}; run without --retry"
    ))
}

/// What a retried step restores, and what the retries were.
pub struct Rollback {
    halvings: u32,
    /// The outputs the master held at the saved point: the next point connects from them.
    outputs: Vec<f64>,
    retried: RetriedSteps,
}

impl Rollback {
    /// A rollback of up to `halvings` halvings for `components` (which [`refusal`]
    /// accepted), each FMU's state made here, so that the loop only overwrites them.
    pub fn new(components: &mut [Component], exchange: &Exchange, halvings: u32) -> Result<Rollback, String> {
        for c in components.iter_mut() {
            c.save_state().map_err(|e| {
                format!(
                    "component '{}': {} returned {} (--retry)",
                    c.name, e.call, e.status
                )
            })?;
        }
        Ok(Rollback {
            halvings,
            outputs: exchange.outputs.clone(),
            retried: RetriedSteps::default(),
        })
    }

    /// The steps it retried.
    pub fn into_retried(self) -> RetriedSteps {
        self.retried
    }

    /// Grid step `k` from its communication point (connected), retried on failure.
    pub(super) fn advance(
        &mut self,
        master: &mut Master,
        order: &[usize],
        scheme: Scheme,
        timing: &Timing,
        k: usize,
    ) -> Result<(), Failure> {
        let t = timing.start + k as f64 * timing.step;
        self.save(master, t)?;
        let mut deepest = 0;
        let sweep = scheme == Scheme::GaussSeidel;
        let result = self.step(master, order, sweep, timing, (k as u64, 0), &mut deepest);
        if deepest > 0 {
            self.retried.count += 1;
            if self.retried.first.len() < LISTED {
                self.retried.first.push(RetriedStep {
                    time: t,
                    halvings: deepest,
                });
            }
        }
        result
    }

    /// The step from point `j` of the grid halved `d` times, `(j, d)`, whose state is
    /// saved: on failure restored, and taken as the two halves.
    fn step(
        &mut self,
        master: &mut Master,
        order: &[usize],
        sweep: bool,
        timing: &Timing,
        (j, d): (u64, u32),
        deepest: &mut u32,
    ) -> Result<(), Failure> {
        // Dividing by a power of two is exact: these are the shorter run's own h and times.
        let h = timing.step / (1u64 << d) as f64;
        let t = timing.start + j as f64 * h;
        let mut failure = match master.advance(t, h) {
            Ok(()) => return Ok(()),
            Err(failure) => failure,
        };
        if !failure.restorable {
            return Err(failure);
        }
        if d == self.halvings {
            failure.what += &format!(" (after {d} halving(s) of the step, to h = {h} s: --retry {d})");
            return Err(failure);
        }
        self.restore(master, t)?;
        *deepest = (*deepest).max(d + 1);
        self.step(master, order, sweep, timing, (2 * j, d + 1), deepest)?;
        let middle = 2 * j + 1;
        let t_middle = timing.start + middle as f64 * (h / 2.0);
        master.communication_point(order, sweep, t_middle)?;
        self.save(master, t_middle)?;
        self.step(master, order, sweep, timing, (middle, d + 1), deepest)
    }

    fn save(&mut self, master: &mut Master, time: f64) -> Result<(), Failure> {
        for c in 0..master.components.len() {
            master.call(c, time, "fmi2GetFMUstate", |component, _| component.save_state())?;
        }
        self.outputs.copy_from_slice(&master.exchange.outputs);
        Ok(())
    }

    fn restore(&mut self, master: &mut Master, time: f64) -> Result<(), Failure> {
        for c in 0..master.components.len() {
            master.call(c, time, "fmi2SetFMUstate", |component, _| {
                component.restore_state()
            })?;
        }
        master.exchange.outputs.copy_from_slice(&self.outputs);
        Ok(())
    }
}
