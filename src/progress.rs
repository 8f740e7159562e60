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

/// Progress through a count of items (a sweep's runs): a bar when stderr is a terminal; in a log (a pipe, a
/// file, a CI job) a line each time another tenth is done or `LOG_EVERY` has passed, so that a long job's log
/// shows it moving; nothing when not shown.
pub struct Counter {
    what: &'static str,
    total: usize,
    bar: Option<indicatif::ProgressBar>,
    log: Option<std::sync::Mutex<LogLines>>,
}

/// The longest a log goes without a progress line while items finish.
const LOG_EVERY: Duration = Duration::from_secs(10);

struct LogLines {
    start: std::time::Instant,
    last: std::time::Instant,
    last_tenth: usize,
}

impl Counter {
    /// Progress through `total` items called `what` ("runs").
    pub fn start(what: &'static str, total: usize, show: bool) -> Counter {
        use std::io::IsTerminal;
        let (bar, log) = match (show, std::io::stderr().is_terminal()) {
            (false, _) => (None, None),
            (true, true) => {
                let bar = indicatif::ProgressBar::new(total as u64);
                let template = format!("{{bar:30}} {{pos}}/{{len}} {what}, {{elapsed}} elapsed, {{eta}} left  {{msg}}");
                bar.set_style(indicatif::ProgressStyle::with_template(&template).unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()));
                (Some(bar), None)
            }
            (true, false) => {
                let now = std::time::Instant::now();
                (None, Some(std::sync::Mutex::new(LogLines { start: now, last: now, last_tenth: 0 })))
            }
        };
        Counter { what, total, bar, log }
    }

    /// `done` of the items are finished, `failed` of them failed.
    pub fn set(&self, done: usize, failed: usize) {
        if let Some(bar) = &self.bar {
            bar.set_position(done as u64);
            bar.set_message(if failed > 0 { format!("{failed} failed") } else { String::new() });
        }
        if let Some(log) = &self.log {
            let mut l = log.lock().unwrap_or_else(|e| e.into_inner());
            let tenth = done * 10 / self.total.max(1);
            if tenth > l.last_tenth || l.last.elapsed() >= LOG_EVERY || done == self.total {
                let now = std::time::Instant::now();
                eprintln!("{done}/{} {} done, {failed} failed, {:.1} s", self.total, self.what, now.duration_since(l.start).as_secs_f64());
                (l.last, l.last_tenth) = (now, tenth);
            }
        }
    }

    /// A message above the bar (or a line of the log).
    pub fn println(&self, line: &str) {
        match &self.bar {
            Some(bar) => bar.println(line),
            None if self.log.is_some() => eprintln!("{line}"),
            None => {}
        }
    }
}

impl Drop for Counter {
    fn drop(&mut self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}
