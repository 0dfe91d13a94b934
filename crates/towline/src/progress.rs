//! Progress display for long work (hidden when stderr is not a terminal, or with --quiet).

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use towline_app::Observer;

fn target(quiet: bool) -> ProgressDrawTarget {
    if quiet {
        ProgressDrawTarget::hidden()
    } else {
        ProgressDrawTarget::stderr()
    }
}

/// A progress bar over a run's simulated time; it also prints the run's notes.
pub struct Progress {
    bar: ProgressBar,
    scale: f64,
}

impl Progress {
    /// A bar from 0 to `duration` seconds of simulated time.
    pub fn new(duration: f64, quiet: bool) -> Self {
        let scale = 1000.0;
        let bar = ProgressBar::with_draw_target(Some((duration * scale).ceil() as u64), target(quiet));
        bar.set_style(
            ProgressStyle::with_template("{spinner} [{elapsed_precise}] {bar:40} t = {msg} (eta {eta})")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        Self { bar, scale }
    }

    /// Removes the bar.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }

    /// A bar over `total` items of `what`.
    pub fn count(total: u64, what: &str, quiet: bool) -> Count {
        let bar = ProgressBar::with_draw_target(Some(total), target(quiet));
        bar.set_style(
            ProgressStyle::with_template("{spinner} [{elapsed_precise}] {bar:40} {pos}/{len} {msg} (eta {eta})")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        bar.set_message(what.to_string());
        Count { bar }
    }
}

impl Observer for Progress {
    fn progress(&mut self, t: f64, _duration: f64) -> bool {
        self.bar.set_position((t * self.scale) as u64);
        self.bar.set_message(format!("{t:.2} s"));
        true
    }

    fn note(&mut self, message: &str) {
        let line = if message.starts_with("warning:") { format!("towline: {message}") } else { format!("towline: note: {message}") };
        if self.bar.is_hidden() {
            eprintln!("{line}");
        } else {
            self.bar.println(line);
        }
    }
}

/// A progress bar over a count of work items, with an ETA.
pub struct Count {
    bar: ProgressBar,
}

impl Count {
    /// `n` more items done.
    pub fn advance(&self, n: u64) {
        self.bar.inc(n);
    }

    /// Removes the bar.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}
