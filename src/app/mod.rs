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
mod lab;
mod profiles;

use anyhow::Result;
use clap::Parser;

pub use cli::{Cli, Command};

pub fn main() -> Result<()> {
    let cli = Cli::parse();
    if let Some(t) = cli.threads {
        if t == 0 || t > 1024 {
            anyhow::bail!("--threads {t}: must be between 1 and 1024");
        }
        rayon::ThreadPoolBuilder::new()
            .num_threads(t)
            .build_global()?;
    }
    match cli.command {
        Command::Lab(args) => lab::run(args),
        Command::Calibrate(args) => lab::calibrate(args),
        Command::Profiles(args) => profiles::run(args),
        Command::Bench(args) => bench::run(args),
    }
}
