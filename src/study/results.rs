//! The finished runs of a plan, read back from their folders: the report is made from
//! what is on disk, so it is the same whether the runs finished now or in an earlier,
//! interrupted session.

use std::path::Path;

use super::StudyError;
use super::plan::{Plan, PlannedRun};
use super::run_files;
use crate::genesis::GenesisReport;
use crate::labs::direct_shear::{ShearRecord, ShearSummary};

#[derive(Clone, Debug)]
pub struct RunResult {
    pub run: PlannedRun,
    pub summary: ShearSummary,
    pub history: Vec<ShearRecord>,
    /// The specimen's genesis reports, as its summary keeps them (empty in a summary
    /// without them): what tells two runs on one specimen (`frontier::Comparison`).
    pub genesis: Vec<GenesisReport>,
}

impl RunResult {
    pub fn joint_length_mm(&self) -> f64 {
        self.run.spec.specimen.length_mm
    }

    pub fn mean_diameter_mm(&self) -> f64 {
        self.run.spec.specimen.mean_diameter_mm()
    }
}

/// The finished runs in plan order, and the names of the planned runs not finished.
pub fn collect(plan: &Plan, out: &Path) -> Result<(Vec<RunResult>, Vec<String>), StudyError> {
    let mut done = Vec::new();
    let mut missing = Vec::new();
    for run in &plan.runs {
        let dir = plan.run_dir(out, run);
        match run_files::read_summary(&dir) {
            Some(summary) => done.push(RunResult {
                run: run.clone(),
                summary,
                history: run_files::read_history(&dir)?,
                genesis: run_files::read_genesis(&dir),
            }),
            None => missing.push(run.name.clone()),
        }
    }
    Ok((done, missing))
}
