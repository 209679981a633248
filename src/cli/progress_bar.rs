//! A progress bar on stderr for the long computations.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use robofmu::progress::Progress;
use std::io::IsTerminal;
use std::time::{Duration, Instant};

/// A progress bar on stderr, shown only when stdout is a terminal and the run has
/// taken more than a second (quick runs and scripts see nothing).
struct TerminalProgress {
    bar: ProgressBar,
    started: Instant,
    interactive: bool,
    visible: bool,
}

const SHOW_AFTER: Duration = Duration::from_secs(1);

/// Runs `work` with a progress bar, cleared when it is done.
pub fn with_progress<T>(work: impl FnOnce(&mut dyn Progress) -> T) -> T {
    work(&mut TerminalProgress::new())
}

impl TerminalProgress {
    fn new() -> Self {
        let bar = ProgressBar::hidden();
        bar.set_style(
            ProgressStyle::with_template("{msg} [{bar:30}] {percent}% ({elapsed})")
                .expect("the template is valid")
                .progress_chars("=> "),
        );
        TerminalProgress {
            bar,
            started: Instant::now(),
            interactive: std::io::stdout().is_terminal(),
            visible: false,
        }
    }

    fn show_when_slow(&mut self) {
        if self.interactive && !self.visible && self.started.elapsed() > SHOW_AFTER {
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
            self.visible = true;
        }
    }
}

impl Progress for TerminalProgress {
    fn begin(&mut self, stage: &str, total: u64) {
        self.bar.set_message(stage.to_owned());
        self.bar.set_length(total);
        self.bar.set_position(0);
        self.show_when_slow();
    }

    fn advance(&mut self, steps: u64) {
        self.bar.inc(steps);
        self.show_when_slow();
    }
}

impl Drop for TerminalProgress {
    fn drop(&mut self) {
        self.bar.finish_and_clear();
    }
}
