//! A long analysis's progress on the terminal: a spinner showing what the work says it is doing and the time
//! elapsed, drawn on stderr only when that is a terminal (a pipe or a log file stays clean).
use std::time::Duration;

pub struct Spinner(indicatif::ProgressBar);

impl Spinner {
    /// A spinner for the command `what` (e.g. "diagnose exp.toml"); hidden when `show` is false.
    pub fn start(what: &str, show: bool) -> Spinner {
        if !show {
            return Spinner(indicatif::ProgressBar::hidden());
        }
        let bar = indicatif::ProgressBar::new_spinner();
        let style =
            indicatif::ProgressStyle::with_template("{spinner} {prefix}: {msg} ({elapsed})").unwrap_or_else(|_| indicatif::ProgressStyle::default_spinner());
        bar.set_style(style);
        bar.set_prefix(what.to_string());
        bar.enable_steady_tick(Duration::from_millis(200));
        Spinner(bar)
    }

    /// The stage the work is at now.
    pub fn stage(&self, what: &str) {
        self.0.set_message(what.to_string());
    }
}

impl Drop for Spinner {
    fn drop(&mut self) {
        self.0.finish_and_clear();
    }
}
