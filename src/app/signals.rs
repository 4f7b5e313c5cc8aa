//! One signal handling for every batch command: SIGINT (Ctrl-C), SIGTERM (a scheduler's
//! kill, a shutdown) and SIGHUP (a closed terminal) all set the library's stop flag
//! (`shearbox::stop`). A direct shear run then writes a checkpoint and its partial
//! results and exits 130; a study checkpoints its runs in flight; a genesis, a lab test or
//! a calibration ends at its next block of steps. The workbench installs its own handler
//! (it restores the terminal first).

use anyhow::{Context, Result};

pub fn install() -> Result<()> {
    ctrlc::set_handler(shearbox::stop::request)
        .context("cannot install the handler for SIGINT, SIGTERM and SIGHUP")
}

/// After a failure: if the failure was the stop request, say so and exit 130 (the shell's
/// code for an interrupted command) instead of reporting an error.
pub fn exit_if_interrupted(during: &str, left: &str) {
    if shearbox::stop::requested() {
        eprintln!("interrupted during {during}; {left}");
        std::process::exit(130);
    }
}
