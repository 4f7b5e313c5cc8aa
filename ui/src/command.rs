//! What the interface asks the binary to do. The binary executes; the interface never
//! touches the engine.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::params::ParamValues;

/// A validated request to start a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunRequest {
    /// The preset the form started from, if any.
    pub preset: Option<String>,
    /// Every enabled field's value, already range-checked.
    pub values: ParamValues,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Command {
    Pause,
    Resume,
    /// Advance this many steps (at least one), then stay paused; only sent while paused.
    Steps(u64),
    /// Advance to the history's next record (a shear test records every 0.01–0.02 mm of
    /// shear, far more visible than one step); only sent while paused.
    StepRecord,
    /// Write a PNG of the particles and the plots now.
    ExportFrame,
    SaveCheckpoint,
    StartRun(RunRequest),
    /// What this form's run would cost (particles, time step, steps, wall time): the
    /// binary answers with telemetry holding `estimate`. Sent whenever the form's values
    /// change and are all valid.
    Estimate(RunRequest),
    /// Show a past run from its output folder; the binary answers with telemetry holding the
    /// full history (`history_start = 0`) and status `Finished`.
    OpenRun(PathBuf),
    /// The interface came back to home: answer with telemetry holding `recent_runs`.
    RefreshRecentRuns,
    /// The interface is closing; stop the engine.
    Quit,
}
