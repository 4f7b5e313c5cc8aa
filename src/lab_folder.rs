//! A laboratory test's folder: `spec.json` (how the sample was made), `curve.csv` (one row
//! per record) and `summary.json` (the result without its records), and `checkpoint.json`
//! while a stopped test waits to be continued. One writer and one reader, for `shearbox
//! lab` and the workbench alike (docs/outputs.md, "What a laboratory test writes"); the
//! test is driven in its folder by `folder_run::FolderRun`, as a shear run is.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::StepError;
use crate::folder_run::{FolderOutputs, FolderTest};
use crate::labs::LabError;
use crate::labs::lab::{
    CHECKPOINT, CHECKPOINT_KIND, Lab, LabKind, LabOutcome, LabResult, LabSpec, LabTest, spec_id,
};
use crate::output::{self, OutputError};

/// The test a folder's checkpoint holds: `Ok(None)` without one; an error naming the file
/// for a damaged one, one of another spec than `spec` (never continued into the wrong
/// folder) or one whose state does not validate.
pub fn read_checkpoint(dir: &Path, spec: Option<&LabSpec>) -> Result<Option<LabTest>, String> {
    let path = dir.join(CHECKPOINT);
    let text = match std::fs::read_to_string(&path) {
        Ok(text) => text,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(format!("cannot read {}: {e}", path.display())),
    };
    let loaded = crate::checkpoint::decode::<LabTest>(CHECKPOINT_KIND, &text)
        .map_err(|e| format!("{} {e}", path.display()))?;
    // The spec itself, not only the digest the envelope carries as its run id.
    if spec.is_some_and(|s| loaded.state.spec() != *s) {
        return Err(format!(
            "{} is the checkpoint of another lab test (not these parameters); \
             choose another folder, or delete it to start this one afresh",
            path.display()
        ));
    }
    loaded
        .state
        .simulation()
        .validate()
        .map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(Some(loaded.state))
}

/// Writes `test` as the folder's checkpoint, atomically (a reader never sees half of one).
pub fn write_checkpoint(dir: &Path, test: &LabTest) -> Result<PathBuf, String> {
    let path = dir.join(CHECKPOINT);
    let text = crate::checkpoint::encode(CHECKPOINT_KIND, &spec_id(&test.spec()), test)
        .map_err(|e| format!("{} {e}", path.display()))?;
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    output::atomic_write(&path, text.as_bytes()).map_err(|e| e.to_string())?;
    Ok(path)
}

/// Version of a laboratory test's `summary.json` keys (docs/outputs.md, "Schema
/// versions"): raised when a key is renamed or removed or its meaning changes. A summary
/// without the key predates it and has the keys of version 1.
pub const LAB_SUMMARY_SCHEMA_VERSION: u32 = 1;

/// A laboratory test's `summary.json`: `schema_version`, then the result's own keys.
pub fn write_summary<T: serde::Serialize>(path: &Path, result: &T) -> Result<(), OutputError> {
    #[derive(serde::Serialize)]
    struct SummaryFile<'a, T> {
        schema_version: u32,
        #[serde(flatten)]
        result: &'a T,
    }
    output::write_json(
        path,
        &SummaryFile {
            schema_version: LAB_SUMMARY_SCHEMA_VERSION,
            result,
        },
    )
}

/// Writes a finished test's folder (each file atomically: a reader never sees half of one).
pub fn write(dir: &Path, spec: &LabSpec, outcome: &LabOutcome) -> Result<(), OutputError> {
    output::write_json(&dir.join("spec.json"), spec)?;
    match outcome {
        LabOutcome::Uniaxial(r) => write_result(dir, r),
        LabOutcome::Brazilian(r) => write_result(dir, r),
        LabOutcome::Biaxial(r) => write_result(dir, r),
    }
}

/// `curve.csv` and `summary.json` of any result with records.
pub fn write_result<R: LabResult>(dir: &Path, result: &R) -> Result<(), OutputError> {
    output::write_csv(&dir.join("curve.csv"), result.records())?;
    write_summary(&dir.join("summary.json"), &result.without_records())
}

/// Which lab wrote a summary, from the field only it has.
pub fn kind_of_summary(summary: &serde_json::Value) -> Option<LabKind> {
    let has = |k: &str| summary.get(k).is_some_and(|v| v.is_number());
    if has("ucs_mpa") {
        Some(LabKind::Uniaxial)
    } else if has("tensile_strength_mpa") {
        Some(LabKind::Brazilian)
    } else if has("peak_axial_stress_mpa") {
        Some(LabKind::Biaxial)
    } else {
        None
    }
}

pub fn read_records<T: for<'de> Deserialize<'de>>(path: &Path) -> Result<Vec<T>, String> {
    csv::Reader::from_path(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?
        .deserialize()
        .collect::<Result<Vec<T>, _>>()
        .map_err(|e| format!("{} is not a lab curve: {e}", path.display()))
}

/// A test's folder read back: its summary with the records of its curve.
pub fn read(dir: &Path) -> Result<LabOutcome, String> {
    let path = dir.join("summary.json");
    let text = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let value: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| format!("{} is not JSON: {e}", path.display()))?;
    let kind = kind_of_summary(&value)
        .ok_or_else(|| format!("{} is not a lab summary", path.display()))?;
    let bad =
        |e: serde_json::Error| format!("{} is not a {} summary: {e}", path.display(), kind.slug());
    let curve = dir.join("curve.csv");
    Ok(match kind {
        LabKind::Uniaxial => {
            let mut r: crate::labs::uniaxial::UniaxialResult =
                serde_json::from_value(value).map_err(bad)?;
            r.records = read_records(&curve)?;
            LabOutcome::Uniaxial(r)
        }
        LabKind::Brazilian => {
            let mut r: crate::labs::brazilian::BrazilianResult =
                serde_json::from_value(value).map_err(bad)?;
            r.records = read_records(&curve)?;
            LabOutcome::Brazilian(r)
        }
        LabKind::Biaxial => {
            let mut r: crate::labs::biaxial::BiaxialResult =
                serde_json::from_value(value).map_err(bad)?;
            r.records = read_records(&curve)?;
            LabOutcome::Biaxial(r)
        }
    })
}

/// How often a lab test under way is checkpointed, besides when it is stopped: a killed
/// run loses at most this much work.
pub const CHECKPOINT_EVERY: std::time::Duration = std::time::Duration::from_secs(300);

impl FolderTest for LabTest {
    const CHECKPOINT: &'static str = CHECKPOINT;
    type Phase = String;

    fn phase(&self) -> String {
        Lab::progress(self).phase
    }

    fn finished(&self) -> bool {
        Lab::finished(self)
    }

    /// A stop signal is seen by `Simulation::run` before a record's first step, so an
    /// interrupted block leaves the test exactly at a record's end, as a finished one does,
    /// and its checkpoint continues exactly.
    fn advance_block(&mut self, max_steps: u64) -> Result<(), String> {
        match Lab::advance(self, max_steps) {
            Ok(_) | Err(LabError::Step(StepError::Interrupted)) => Ok(()),
            Err(e) => Err(e.to_string()),
        }
    }

    fn write_checkpoint(&self, dir: &Path) -> Result<PathBuf, String> {
        write_checkpoint(dir, self)
    }
}

/// A laboratory test's results: its folder (`write`) once it has finished; a stopped test
/// keeps only its checkpoint (a curve without its end would read as a finished test's).
pub struct LabResults {
    pub spec: LabSpec,
}

impl FolderOutputs<LabTest> for LabResults {
    fn write_results(&mut self, test: &LabTest, dir: &Path) -> Result<Vec<String>, String> {
        write(dir, &self.spec, &test.result()).map_err(|e| e.to_string())?;
        Ok(Vec::new())
    }

    fn write_partial(&mut self, _test: &LabTest, _dir: &Path) -> Result<Vec<String>, String> {
        Ok(Vec::new())
    }
}
