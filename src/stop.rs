//! The process's request to stop (the binary sets it on SIGINT, SIGTERM and SIGHUP).
//!
//! A direct shear test is resumable, so its drivers (batch, study) look at the flag
//! between `advance` calls and write a checkpoint. Work that has no resumable state
//! (a genesis, a laboratory test, a calibration's tests) ends at its next
//! `Simulation::run` call with `StepError::Interrupted` instead of running on for minutes
//! after the user asked it to stop. Nothing in the library sets the flag; the workbench
//! never does, so its threads are not affected.

use std::sync::atomic::{AtomicBool, Ordering};

static STOP: AtomicBool = AtomicBool::new(false);

pub fn request() {
    STOP.store(true, Ordering::SeqCst);
}

pub fn requested() -> bool {
    STOP.load(Ordering::Relaxed)
}

/// The flag itself, for code that takes a stop flag (the study runner).
pub fn flag() -> &'static AtomicBool {
    &STOP
}
