//! The co-simulation loop. At every communication point t_k:
//! - Gauss-Seidel: the components in sweep order each get their inputs from the
//!   outputs as they stand (those of components earlier in the sweep already at t_k)
//!   and, when their outputs depend on those inputs, have them read again;
//! - Jacobi: every component gets its inputs from the outputs read after the
//!   previous step (each direct-feedthrough unit adds a step of delay; the first
//!   point is connected as in Gauss-Seidel, so the outputs start consistent);
//!
//! then the point is observed, every component steps to t_k + h, and every output
//! is read. Nothing is allocated in the loop; every status worse than a warning and
//! every output that is not finite ends the run, unless `rollback` takes the step again
//! in shorter steps; so does an isolated FMU whose process ended (it crashed, hung or
//! ran out of memory).

use super::allocation_count::allocations;
use super::component::{CallError, Component, Returned};
use super::exchange::{Exchange, Ports};
use super::log_capture::last_lines;
use super::wiring::Wiring;
use crate::progress::Progress;
use std::ops::Range;
use std::time::{Duration, Instant};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scheme {
    GaussSeidel,
    Jacobi,
}

/// The scheme by the name `--master` and a batch line's "master" give.
impl std::str::FromStr for Scheme {
    type Err = String;
    fn from_str(s: &str) -> Result<Scheme, String> {
        match s {
            "gauss-seidel" => Ok(Scheme::GaussSeidel),
            "jacobi" => Ok(Scheme::Jacobi),
            other => Err(format!("master '{other}': expected gauss-seidel or jacobi")),
        }
    }
}

/// Every this many steps, each FMU call of the step is timed: the time inside the FMUs
/// per step comes from those steps, less what reading the clock costs, and the
/// master's own time is what the other steps take beyond it.
const TIMED_EVERY: usize = 16;
/// The progress bar is redrawn at most this often.
const PROGRESS_EVERY: Duration = Duration::from_millis(100);

pub struct Timing {
    pub start: f64,
    pub step: f64,
    pub steps: usize,
}

/// Why a run ended early.
pub struct Failure {
    pub component: String,
    pub call: &'static str,
    pub time: f64,
    pub what: String,
    /// The component's last log lines.
    pub log: Vec<String>,
    /// Whether the FMUs may still be set to a state saved before (the call returned
    /// Discard or Error, or an output was not finite), as a retried step needs.
    pub restorable: bool,
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(
            f,
            "component '{}': {} at t = {} s: {}",
            self.component, self.call, self.time, self.what
        )?;
        if self.log.is_empty() {
            write!(f, "\n  (the FMU logged nothing)")
        } else {
            write!(f, "\n  its last log lines:")?;
            for line in &self.log {
                write!(f, "\n    {line}")?;
            }
            Ok(())
        }
    }
}

/// A call that returned fmi2Warning, kept once per component and call.
pub struct Warning {
    pub component: String,
    pub call: &'static str,
    pub time: f64,
    pub log: Option<String>,
    pub count: usize,
}

#[derive(Default)]
pub struct Statistics {
    /// Communication points observed (steps done + 1).
    pub points: usize,
    pub loop_time: Duration,
    /// Estimated time inside FMU calls over the whole loop.
    pub inside_fmus: Duration,
    /// Heap allocations made by the loop (outside progress drawing).
    pub allocations: u64,
    pub warnings: Vec<Warning>,
}

/// A grid step `k` from its connected communication point that, when it fails, is taken
/// again in shorter steps (`rollback`).
pub(super) type RetryingStep<'r> = dyn FnMut(&mut Master<'_>, usize) -> Result<(), Failure> + 'r;

/// What timing one call adds to the time measured inside it: one clock read.
fn clock_cost() -> Duration {
    let reads = 1000;
    let started = Instant::now();
    for _ in 0..reads {
        std::hint::black_box(Instant::now());
    }
    started.elapsed() / reads
}

/// The master's state between calls.
pub(super) struct Master<'a> {
    pub(super) components: &'a mut [Component],
    pub(super) exchange: &'a mut Exchange,
    statistics: Statistics,
    timed: bool,
    inside: Duration,
    timed_calls: u32,
    /// Whether any component is isolated (its steps are awaited apart from their start).
    isolated: bool,
}

impl Master<'_> {
    fn failure(&self, c: usize, call: &'static str, time: f64, what: String, restorable: bool) -> Failure {
        let component = self.components[c].name.clone();
        Failure {
            log: last_lines(&component),
            component,
            call,
            time,
            what,
            restorable,
        }
    }

    /// Checks a call's status: warnings are counted, anything worse fails.
    #[inline]
    fn checked(
        &mut self,
        c: usize,
        time: f64,
        name: &'static str,
        result: Result<Returned, CallError>,
    ) -> Result<(), Failure> {
        match result {
            Ok(Returned::Ok) => Ok(()),
            other => self.not_ok(c, time, name, other),
        }
    }

    #[cold]
    #[inline(never)]
    fn not_ok(
        &mut self,
        c: usize,
        time: f64,
        name: &'static str,
        result: Result<Returned, CallError>,
    ) -> Result<(), Failure> {
        match result {
            Ok(Returned::Ok) => Ok(()),
            Ok(Returned::Warning) => {
                self.warned(c, name, time);
                Ok(())
            }
            Ok(Returned::Pending) => Err(self.failure(
                c,
                name,
                time,
                "returned fmi2Pending, which this master does not wait for".into(),
                false,
            )),
            Err(error) => {
                let what = self.components[c].what_failed(&error);
                Err(self.failure(c, error.call, time, what, error.recoverable))
            }
        }
    }

    #[cold]
    fn warned(&mut self, c: usize, call: &'static str, time: f64) {
        let name = &self.components[c].name;
        match self
            .statistics
            .warnings
            .iter_mut()
            .find(|w| &w.component == name && w.call == call)
        {
            Some(w) => w.count += 1,
            None => self.statistics.warnings.push(Warning {
                component: name.clone(),
                call,
                time,
                log: last_lines(name).pop(),
                count: 1,
            }),
        }
    }

    /// Runs one FMU call (`name` for messages), timed on timed steps.
    #[inline]
    pub(super) fn call(
        &mut self,
        c: usize,
        time: f64,
        name: &'static str,
        call: impl FnOnce(&mut Component, &mut Exchange) -> Result<Returned, CallError>,
    ) -> Result<(), Failure> {
        let result = if self.timed {
            let started = Instant::now();
            let result = call(&mut self.components[c], self.exchange);
            self.inside += started.elapsed();
            self.timed_calls += 1;
            result
        } else {
            call(&mut self.components[c], self.exchange)
        };
        self.checked(c, time, name, result)
    }

    fn set_inputs(&mut self, c: usize, time: f64) -> Result<(), Failure> {
        if self.exchange.ports[c].inputs.is_empty() {
            return Ok(());
        }
        self.exchange.gather(c);
        let name = self.components[c].calls.set_real;
        self.call(c, time, name, |component, x| {
            let r = x.ports[c].inputs.clone();
            component.set_real(&x.input_vrs[r.clone()], &x.inputs[r])
        })
    }

    /// Reads the outputs `which` selects of component c.
    fn get_outputs(&mut self, c: usize, time: f64, which: fn(&Ports) -> Range<usize>) -> Result<(), Failure> {
        let range = which(&self.exchange.ports[c]);
        if range.is_empty() {
            return Ok(());
        }
        let name = self.components[c].calls.get_real;
        self.call(c, time, name, |component, x| {
            component.get_real(&x.output_vrs[range.clone()], &mut x.outputs[range.clone()])
        })?;
        // A NaN or infinity makes the sum one too; the sum of finite values rarely overflows,
        // and then the search below finds nothing.
        if self.exchange.outputs[range.clone()]
            .iter()
            .sum::<f64>()
            .is_finite()
        {
            return Ok(());
        }
        if let Some(slot) = range.clone().find(|&s| !self.exchange.outputs[s].is_finite()) {
            let (_, k) = self.exchange.output_variables[slot];
            let what = format!(
                "output '{}' is {}",
                self.components[c].model.variables[k].name, self.exchange.outputs[slot]
            );
            return Err(self.failure(c, self.components[c].calls.get_real, time, what, true));
        }
        Ok(())
    }

    fn get_extras(&mut self, c: usize, time: f64) -> Result<(), Failure> {
        let range = self.exchange.ports[c].extras.clone();
        if range.is_empty() {
            return Ok(());
        }
        let name = self.components[c].calls.get_real;
        self.call(c, time, name, |component, x| {
            component.get_real(&x.extra_vrs[range.clone()], &mut x.extras[range.clone()])
        })
    }

    fn sweep(&mut self, order: &[usize], time: f64) -> Result<(), Failure> {
        for &c in order {
            self.set_inputs(c, time)?;
            self.get_outputs(c, time, |p| p.feedthrough.clone())?;
        }
        Ok(())
    }

    /// Connects the communication point at `time`: with `sweep` as Gauss-Seidel does, else
    /// every component from the outputs read after the previous step (Jacobi); then the
    /// extras are read.
    pub(super) fn communication_point(
        &mut self,
        order: &[usize],
        sweep: bool,
        time: f64,
    ) -> Result<(), Failure> {
        if sweep {
            self.sweep(order, time)?;
        } else {
            for c in 0..self.components.len() {
                self.set_inputs(c, time)?;
            }
        }
        for c in 0..self.components.len() {
            self.get_extras(c, time)?;
        }
        Ok(())
    }

    /// Steps every component from `time` by `h`, then reads the outputs a step changes.
    /// Isolated components' steps are all started before any is awaited.
    pub(super) fn advance(&mut self, time: f64, h: f64) -> Result<(), Failure> {
        for c in 0..self.components.len() {
            let name = self.components[c].calls.do_step;
            self.call(c, time, name, |component, _| component.do_step(time, h))?;
        }
        if self.isolated {
            for c in 0..self.components.len() {
                let name = self.components[c].calls.do_step;
                self.call(c, time, name, |component, _| component.finish_step())?;
            }
        }
        for c in 0..self.components.len() {
            self.get_outputs(c, time + h, |p| p.after_step.clone())?;
        }
        Ok(())
    }
}

/// Runs the loop from `timing.start` for `timing.steps` steps; `observe` sees every
/// communication point. The components must be initialized. With `retrying`, every
/// step is taken by it instead. Returns the statistics and, when the run ended early, why.
#[allow(clippy::too_many_arguments)]
pub fn run(
    components: &mut [Component],
    wiring: &Wiring,
    exchange: &mut Exchange,
    scheme: Scheme,
    timing: &Timing,
    mut retrying: Option<&mut RetryingStep>,
    progress: &mut dyn Progress,
    observe: &mut dyn FnMut(f64, &Exchange),
) -> (Statistics, Option<Failure>) {
    let count = components.len();
    let isolated = components.iter().any(Component::is_isolated);
    let mut master = Master {
        components,
        exchange,
        statistics: Statistics::default(),
        timed: false,
        inside: Duration::ZERO,
        timed_calls: 0,
        isolated,
    };
    // Before the count starts: a progress bar may allocate its label.
    progress.begin("simulating", timing.steps as u64);
    let started = Instant::now();
    let allocations_before = allocations();
    let mut reported = 0;
    let mut progress_allocations = 0;
    let mut last_drawn = started;
    let mut timed_wall = Duration::ZERO;
    let mut timed_steps = 0u32;
    let mut outcome = Ok(());
    for c in 0..count {
        if let Err(failure) = master.get_outputs(c, timing.start, |p| p.outputs.clone()) {
            outcome = Err(failure);
        }
    }
    let mut k = 0;
    while outcome.is_ok() {
        let t = timing.start + k as f64 * timing.step;
        master.timed = k % TIMED_EVERY == 0;
        let step_started = master.timed.then(Instant::now);
        timed_steps += master.timed as u32;
        let point = master.communication_point(&wiring.order, k == 0 || scheme == Scheme::GaussSeidel, t);
        if let Err(failure) = point {
            outcome = Err(failure);
            break;
        }
        observe(t, master.exchange);
        master.statistics.points += 1;
        if k == timing.steps {
            break;
        }
        let step = match retrying.as_deref_mut() {
            None => master.advance(t, timing.step),
            Some(retrying) => retrying(&mut master, k),
        };
        if let Some(step_started) = step_started {
            timed_wall += step_started.elapsed();
        }
        if let Err(failure) = step {
            outcome = Err(failure);
            break;
        }
        k += 1;
        if k % 1024 == 0 && last_drawn.elapsed() > PROGRESS_EVERY {
            let before = allocations();
            progress.advance((k - reported) as u64);
            reported = k;
            last_drawn = Instant::now();
            progress_allocations += allocations() - before;
        }
    }
    let mut statistics = master.statistics;
    statistics.loop_time = started.elapsed();
    statistics.allocations = allocations() - allocations_before - progress_allocations;
    let untimed_steps = statistics.points as u32 - timed_steps;
    if timed_steps > 0 && untimed_steps > 0 {
        let inside_per_step = master.inside.saturating_sub(clock_cost() * master.timed_calls) / timed_steps;
        let wall_per_step = statistics.loop_time.saturating_sub(timed_wall) / untimed_steps;
        statistics.inside_fmus = statistics
            .loop_time
            .mul_f64((inside_per_step.as_secs_f64() / wall_per_step.as_secs_f64()).min(1.0));
    }
    (statistics, outcome.err())
}
