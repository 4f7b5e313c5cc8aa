//! Progress of a batch run on stderr: a bar redrawn in place when stderr is a terminal
//! (indicatif), one line every two seconds when it is a file or a pipe (a log, CI, a
//! cluster job), nothing with `--quiet`. Each update carries the same text; only the
//! way it is shown differs.

use std::io::IsTerminal;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// How often a plain line is written: often enough to follow a run, rare enough for a log.
const LINE_EVERY: Duration = Duration::from_secs(2);
/// How often the bar's text is rebuilt (indicatif redraws at most 20 times a second).
const BAR_EVERY: Duration = Duration::from_millis(100);

pub enum Progress {
    Quiet,
    Lines {
        last: Option<Instant>,
    },
    Bar {
        bar: ProgressBar,
        last: Option<Instant>,
    },
}

impl Progress {
    /// A bar when stderr is a terminal that can redraw (not `TERM=dumb`), else lines.
    pub fn new(quiet: bool) -> Self {
        if quiet {
            return Progress::Quiet;
        }
        let dumb = std::env::var("TERM").is_ok_and(|t| t == "dumb");
        if std::io::stderr().is_terminal() && !dumb {
            let bar = ProgressBar::with_draw_target(Some(1000), ProgressDrawTarget::stderr());
            bar.set_style(
                ProgressStyle::with_template("  {bar:30} {percent:>3}%  {wide_msg}")
                    .expect("a valid template")
                    .progress_chars("█▉▊▋▌▍▎▏ "),
            );
            Progress::Bar { bar, last: None }
        } else {
            Progress::Lines { last: None }
        }
    }

    /// Whether an update now would be shown (callers skip building its text otherwise).
    pub fn due(&self, forced: bool) -> bool {
        match self {
            Progress::Quiet => false,
            Progress::Lines { last } => forced || last.is_none_or(|t| t.elapsed() >= LINE_EVERY),
            Progress::Bar { last, .. } => forced || last.is_none_or(|t| t.elapsed() >= BAR_EVERY),
        }
    }

    /// `done` in [0, 1]; `text` the run's state (phase, shear, stresses, cracks, ETA).
    pub fn update(&mut self, done: f64, text: &str) {
        match self {
            Progress::Quiet => {}
            Progress::Lines { last } => {
                eprintln!("  {:>5.1}%  {text}", 100.0 * done);
                *last = Some(Instant::now());
            }
            Progress::Bar { bar, last } => {
                bar.set_position((done.clamp(0.0, 1.0) * 1000.0) as u64);
                bar.set_message(text.to_string());
                *last = Some(Instant::now());
            }
        }
    }

    /// Clears the bar before the final result lines.
    pub fn finish(&self) {
        if let Progress::Bar { bar, .. } = self {
            bar.finish_and_clear();
        }
    }
}

/// Steps per second over the last half second or so, for the batch's progress and the
/// workbench's telemetry alike (the ETA divides the cost model's remaining steps by it).
#[derive(Debug, Clone)]
pub struct Pace {
    window_start: (Instant, u64),
    rate: f64,
}

impl Pace {
    pub fn new(steps: u64) -> Self {
        Pace {
            window_start: (Instant::now(), steps),
            rate: 0.0,
        }
    }

    /// Steps per second, refreshed once at least half a second has passed.
    pub fn rate(&mut self, steps: u64, running: bool) -> f64 {
        if !running {
            self.window_start = (Instant::now(), steps);
            self.rate = 0.0;
            return 0.0;
        }
        let (t0, s0) = self.window_start;
        let dt = t0.elapsed().as_secs_f64();
        if dt >= 0.5 {
            self.rate = steps.saturating_sub(s0) as f64 / dt;
            self.window_start = (Instant::now(), steps);
        }
        self.rate
    }
}
