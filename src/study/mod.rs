//! A validation study (issue 5; docs/model.md, "Shear strength criteria" and "Study
//! findings and figures"): a sweep of direct shear runs over profiles × joint methods ×
//! normal stresses × seeds, run over the cores and resumable, then judged against the
//! criteria and the study's published findings in tables, figures and a `REPORT.md` to put
//! beside the paper.
//!
//! The pieces, each usable alone: [`StudySpec`] (the TOML file) → [`Plan`] (the runs and
//! their folders under `DIR/runs/`) → [`runner::run_plan`] (executes what is not finished)
//! → [`report::write_report`] (reads the run folders back and writes the results). On a
//! cluster, [`shard`] cuts the plan into parts run apart and [`merge`] gathers their run
//! folders into one before the report (docs/studies/cluster.md).

pub mod analysis;
pub mod clash;
pub mod envelopes;
#[cfg(feature = "figures")]
pub mod figures;
pub mod findings;
pub mod frontier;
pub mod frontier_bar;
pub mod frontier_presets;
mod frontier_report;
pub mod joint_calibration;
pub mod lock;
pub mod merge;
pub mod mode;
pub mod plan;
pub mod presets;
pub mod report;
pub mod results;
pub mod run_files;
mod run_one;
pub mod runner;
pub mod scatter;
pub mod shard;
pub mod spec;
pub mod specimens;
pub mod tables;
pub mod time_limit;
pub mod variants;

pub use plan::{Plan, PlannedRun};
pub use runner::{RunReport, RunnerOptions, StudyEvent, run_plan};
pub use spec::{CriteriaInputs, StudySpec};

use crate::output::OutputError;
use crate::scene::SceneError;

#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    #[error("{file}: {why}")]
    Parse { file: String, why: String },
    #[error("{file}: {field} = {value} is invalid: {why}")]
    Field {
        file: String,
        field: String,
        value: String,
        why: String,
    },
    /// A run's scene, built from the study's overrides, did not resolve.
    #[error("{0}")]
    Scene(#[from] SceneError),
    #[error("{path}: {why}")]
    Io { path: String, why: String },
    #[error(transparent)]
    Output(#[from] OutputError),
    #[error(transparent)]
    Folder(#[from] crate::run_folder::FolderError),
    /// A finished run folder that holds a different scene than the plan asks for: the
    /// study file changed since it ran. Reusing it would mix two studies.
    #[error(
        "{dir} was run with a different scene than this study file now asks for; \
         write to another --out folder or delete that run folder to run it again"
    )]
    Stale { dir: String },
    /// The stop flag was seen; what was kept, and where.
    #[error("stopped: {0}; the same command continues from there")]
    Stopped(String),
}

pub(crate) fn io_error(path: &std::path::Path, e: impl std::fmt::Display) -> StudyError {
    StudyError::Io {
        path: path.display().to_string(),
        why: e.to_string(),
    }
}
