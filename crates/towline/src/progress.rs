//! Progress display for long runs (hidden when stderr is not a terminal).

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// A progress bar over simulated time.
pub struct Progress {
    bar: ProgressBar,
    scale: f64,
}

impl Progress {
    /// A bar from 0 to `duration` seconds of simulated time.
    pub fn new(duration: f64, quiet: bool) -> Self {
        let scale = 1000.0;
        let bar = ProgressBar::with_draw_target(
            Some((duration * scale).ceil() as u64),
            if quiet { ProgressDrawTarget::hidden() } else { ProgressDrawTarget::stderr() },
        );
        bar.set_style(
            ProgressStyle::with_template("{spinner} [{elapsed_precise}] {bar:40} t = {msg} (eta {eta})")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        Self { bar, scale }
    }

    /// Shows simulated time `t` (s) since the start.
    pub fn update(&self, t: f64) {
        self.bar.set_position((t * self.scale) as u64);
        self.bar.set_message(format!("{t:.2} s"));
    }

    /// Removes the bar.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

/// A progress bar over a count of work items, with an ETA (hidden when stderr is not a
/// terminal, or when `quiet`).
pub struct Count {
    bar: ProgressBar,
}

impl Progress {
    /// A bar over `total` items of `what`.
    pub fn count(total: u64, what: &str, quiet: bool) -> Count {
        let bar =
            ProgressBar::with_draw_target(Some(total), if quiet { ProgressDrawTarget::hidden() } else { ProgressDrawTarget::stderr() });
        bar.set_style(
            ProgressStyle::with_template("{spinner} [{elapsed_precise}] {bar:40} {pos}/{len} {msg} (eta {eta})")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        bar.set_message(what.to_string());
        Count { bar }
    }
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
