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
mod joint_cal;
mod lab;
mod measure;
mod presets;
mod profiles;
mod run;
mod run_outputs;
mod study;
mod tui;

use anyhow::Result;
use clap::Parser;

pub use cli::{Cli, Command};

pub fn main() -> Result<()> {
    let cli = Cli::parse();
    let threads = cli.threads.unwrap_or(0);
    if threads > 1024 {
        anyhow::bail!("--threads {threads}: must be between 1 and 1024");
    }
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
    match command {
        Command::Presets => presets::run(),
        Command::Run(args) => {
            if args.batch {
                run::batch(args)
            } else {
                tui::run(args)
            }
        }
        Command::Resume(args) => run::resume(args),
        Command::Lab(args) => lab::run(args),
        Command::Calibrate(args) => lab::calibrate(args),
        Command::CalibrateJoint(args) => joint_cal::run(args),
        Command::Profiles(args) => profiles::run(args),
        Command::Bench(args) => bench::run(args),
        Command::Study(args) => study::run(args),
        Command::Measure(args) => measure::run(args),
    }
}
