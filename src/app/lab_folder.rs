//! A laboratory test's folder: `spec.json` (how the sample was made), `curve.csv` (one row
//! per record) and `summary.json` (the result without its records), and `checkpoint.json`
//! while a stopped test waits to be continued. One writer and one reader, for `shearbox
//! lab` and the workbench alike (docs/outputs.md, "What a laboratory test writes").

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use serde::Deserialize;
use shearbox::StepError;
use shearbox::labs::LabError;
use shearbox::labs::lab::{
    CHECKPOINT, CHECKPOINT_KIND, Lab, LabKind, LabOutcome, LabResult, LabSpec, LabTest, spec_id,
};
use shearbox::output::{self, OutputError};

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
    let loaded = shearbox::checkpoint::decode::<LabTest>(CHECKPOINT_KIND, &text)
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
    let text = shearbox::checkpoint::encode(CHECKPOINT_KIND, &spec_id(&test.spec()), test)
        .map_err(|e| format!("{} {e}", path.display()))?;
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    output::atomic_write(&path, text.as_bytes()).map_err(|e| e.to_string())?;
    Ok(path)
}

/// What a lab run in its folder tells its caller, and asks of it (`run_in_folder`).
pub trait FolderRun {
    /// The test continues from the folder's checkpoint at `from`.
    fn resumed(&mut self, _test: &LabTest, _from: &Path) {}
    /// The test stands at a record: show it. False stops it; its checkpoint is written.
    fn record(&mut self, test: &LabTest) -> bool;
    /// A checkpoint was written, or failed to be.
    fn saved(&mut self, _test: &LabTest, _written: &Result<PathBuf, String>) {}
}

/// How a lab run in its folder ended.
pub enum FolderRunEnd {
    Finished(LabOutcome),
    /// Stopped at `phase`, its checkpoint written (or not, and why).
    Stopped {
        phase: String,
        checkpoint: Result<PathBuf, String>,
    },
}

/// How often a lab test under way is checkpointed, besides when it is stopped: a killed
/// run loses at most this much work.
pub const CHECKPOINT_EVERY: Duration = Duration::from_secs(300);

/// Runs a lab test in its folder, for `shearbox lab` and the workbench alike: continued
/// from the folder's checkpoint of the same spec (one of another spec is refused), or
/// prepared afresh; then record by record until the end, every record reported, a
/// checkpoint every `CHECKPOINT_EVERY` and on a stop; the checkpoint dropped at the end.
/// A resumed test ends bit-identical to one that never stopped.
pub fn run_in_folder(
    spec: &LabSpec,
    dir: &Path,
    run: &mut dyn FolderRun,
) -> Result<FolderRunEnd, String> {
    let mut test = match read_checkpoint(dir, Some(spec))? {
        Some(test) => {
            run.resumed(&test, &dir.join(CHECKPOINT));
            test
        }
        None => LabTest::prepare(spec).map_err(|e| e.to_string())?,
    };
    let mut saved = Instant::now();
    loop {
        // A stop signal is seen by `Simulation::run` before a record's first step, so an
        // interrupted advance leaves the test exactly at a record's end, as a finished one
        // does, and its checkpoint continues exactly.
        let done = match test.advance(0) {
            Ok(done) => done,
            Err(LabError::Step(StepError::Interrupted)) => false,
            Err(e) => return Err(e.to_string()),
        };
        let go_on = run.record(&test);
        if done {
            break;
        }
        if !go_on {
            let checkpoint = write_checkpoint(dir, &test);
            run.saved(&test, &checkpoint);
            return Ok(FolderRunEnd::Stopped {
                phase: test.progress().phase,
                checkpoint,
            });
        }
        if saved.elapsed() >= CHECKPOINT_EVERY {
            let written = write_checkpoint(dir, &test);
            run.saved(&test, &written);
            saved = Instant::now();
        }
    }
    remove_checkpoint(dir)?;
    Ok(FolderRunEnd::Finished(test.result()))
}

/// Drops the checkpoint of a test that has finished.
pub fn remove_checkpoint(dir: &Path) -> Result<(), String> {
    let path = dir.join(CHECKPOINT);
    match std::fs::remove_file(&path) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
            Err(format!("cannot remove {}: {e}", path.display()))
        }
        _ => Ok(()),
    }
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
            let mut r: shearbox::labs::uniaxial::UniaxialResult =
                serde_json::from_value(value).map_err(bad)?;
            r.records = read_records(&curve)?;
            LabOutcome::Uniaxial(r)
        }
        LabKind::Brazilian => {
            let mut r: shearbox::labs::brazilian::BrazilianResult =
                serde_json::from_value(value).map_err(bad)?;
            r.records = read_records(&curve)?;
            LabOutcome::Brazilian(r)
        }
        LabKind::Biaxial => {
            let mut r: shearbox::labs::biaxial::BiaxialResult =
                serde_json::from_value(value).map_err(bad)?;
            r.records = read_records(&curve)?;
            LabOutcome::Biaxial(r)
        }
    })
}
