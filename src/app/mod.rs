//! Command dispatch.

/// println! that ends the process quietly when stdout is a closed pipe (`shearbox … | head`)
/// instead of panicking.
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let mut out = std::io::stdout().lock();
        if let Err(e) = writeln!(out, $($arg)*) {
            if e.kind() == std::io::ErrorKind::BrokenPipe {
                std::process::exit(0);
            }
        }
    }};
}

mod bench;
mod cli;
mod flags;
mod joint_cal;
mod lab;
mod lab_folder;
mod measure;
mod presets;
mod profiles;
mod progress;
mod run;
mod run_outputs;
mod signals;
mod study;
mod tui;

use anyhow::Result;
use clap::Parser;

pub use cli::{Cli, Command};

pub fn main() -> Result<()> {
    let cli = Cli::parse();
    flags::threads(cli.threads)?;
    let threads = cli.threads.unwrap_or(0);
    // Everything runs inside the pool, so the engine's parallel stages start from a
    // worker thread: a small model then never hands work across threads.
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()?;
    pool.install(|| dispatch(cli.command))
}

fn dispatch(command: Option<Command>) -> Result<()> {
    let Some(command) = command else {
        return tui::home();
    };
    let batch = match &command {
        Command::Run(a) => a.batch,
        Command::Resume(_)
        | Command::Lab(_)
        | Command::Calibrate(_)
        | Command::CalibrateJoint(_)
        | Command::Study(_) => true,
        _ => false,
    };
    if batch {
        signals::install()?;
    }
    match command {
        Command::Presets(args) => presets::run(args),
        Command::Run(args) => {
            if args.batch {
                run::batch(args)
            } else {
                tui::run(args)
            }
        }
        Command::Resume(args) => run::resume(args),
        Command::Lab(args) => {
            args.validate()?;
            interruptible(lab::run(args), "the laboratory test")
        }
        Command::Calibrate(args) => {
            args.validate()?;
            interruptible(lab::calibrate(args), "the calibration")
        }
        Command::CalibrateJoint(args) => {
            args.validate()?;
            interruptible(joint_cal::run(args), "the joint calibration")
        }
        Command::Profiles(args) => profiles::run(args),
        Command::Bench(args) => bench::run(args),
        Command::Study(args) => study::run(args),
        Command::Measure(args) => measure::run(args),
    }
}

/// A lab test or calibration that failed because it was asked to stop exits 130 with
/// what was kept (each calibration iteration is saved as it finishes).
fn interruptible(r: Result<()>, what: &str) -> Result<()> {
    if r.is_err() {
        signals::exit_if_interrupted(
            what,
            "finished iterations of a calibration are in its .in-progress.toml; a lab test stopped while its sample was being made keeps nothing (once loading, a stop writes its checkpoint)",
        );
    }
    r
}
