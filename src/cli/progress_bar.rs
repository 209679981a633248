//! A progress bar on stderr for the long computations.

use super::stage_log::StageLog;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use robofmu::progress::Progress;
use std::io::IsTerminal;
use std::time::{Duration, Instant};

/// A progress bar on stderr, as wide as the terminal leaves beside the stage's name,
/// shown only when `interactive` and the run has taken more than a second (quick runs
/// see nothing).
struct TerminalProgress {
    bar: ProgressBar,
    started: Instant,
    interactive: bool,
    visible: bool,
}

const SHOW_AFTER: Duration = Duration::from_secs(1);

/// Runs `work` with a progress bar, cleared when it is done.
pub fn with_progress<T>(work: impl FnOnce(&mut dyn Progress) -> T) -> T {
    work(&mut TerminalProgress::new(std::io::stdout().is_terminal()))
}

/// Runs `command`'s `work` with a progress bar when stderr is a terminal, else with one
/// line per stage on stderr ([`StageLog`]): a long run is never silent, and stdout
/// stays the result alone.
pub fn with_stages<T, E>(
    command: &'static str,
    work: impl FnOnce(&mut dyn Progress) -> Result<T, E>,
) -> Result<T, E> {
    if std::io::stderr().is_terminal() {
        return work(&mut TerminalProgress::new(true));
    }
    let mut log = StageLog::new(command);
    let result = work(&mut log);
    log.finish(result.is_ok());
    result
}

impl TerminalProgress {
    fn new(interactive: bool) -> Self {
        let bar = ProgressBar::hidden();
        bar.set_style(
            ProgressStyle::with_template("{msg} [{wide_bar}] {percent}% ({elapsed})")
                .expect("the template is valid")
                .progress_chars("=> "),
        );
        TerminalProgress {
            bar,
            started: Instant::now(),
            interactive,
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
