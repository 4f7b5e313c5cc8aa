//! One run's folder, in the layout of `shearbox run --batch` (scene.toml, history.csv,
//! cracks.csv, summary.json, checkpoint.json while it runs), every file written
//! atomically. `summary.json` is written last and only when the run has finished, so its
//! presence is what marks a run done; a killed run leaves at most a checkpoint.

use std::path::Path;

use super::{StudyError, io_error};
use crate::labs::direct_shear::{DirectShear, ShearRecord, ShearSpec, ShearSummary};
use crate::output;
pub use crate::run_folder::{CHECKPOINT, HISTORY, SCENE, SUMMARY};
use crate::scene::Scene;

/// What a run folder holds for the run the plan asks for.
#[derive(Debug)]
pub enum RunStatus {
    /// A finished summary of this very scene: nothing to do.
    Finished(Box<ShearSummary>),
    /// Nothing finished (maybe nothing at all): the run is to be done.
    Pending,
}

/// A finished summary in `dir`, if there is one that parses.
pub fn read_summary(dir: &Path) -> Option<ShearSummary> {
    let text = std::fs::read_to_string(dir.join(SUMMARY)).ok()?;
    let s: ShearSummary = serde_json::from_str(&text).ok()?;
    s.finished.then_some(s)
}

pub fn read_history(dir: &Path) -> Result<Vec<ShearRecord>, StudyError> {
    let path = dir.join(HISTORY);
    let mut r = csv::Reader::from_path(&path).map_err(|e| io_error(&path, e))?;
    r.deserialize()
        .collect::<Result<Vec<ShearRecord>, _>>()
        .map_err(|e| io_error(&path, e))
}

/// Finished (and of the same scene) or pending. A finished run of another scene is an
/// error: the study file changed under an existing output folder.
pub fn status(dir: &Path, scene: &Scene) -> Result<RunStatus, StudyError> {
    let Some(summary) = read_summary(dir) else {
        return Ok(RunStatus::Pending);
    };
    let same = std::fs::read_to_string(dir.join(SCENE))
        .ok()
        .and_then(|t| Scene::parse(&t, SCENE).ok())
        .is_some_and(|s| s == *scene);
    if same {
        Ok(RunStatus::Finished(Box::new(summary)))
    } else {
        Err(StudyError::Stale {
            dir: dir.display().to_string(),
        })
    }
}

pub fn write_scene(dir: &Path, scene: &Scene) -> Result<(), StudyError> {
    let text = toml::to_string(scene).map_err(|e| io_error(&dir.join(SCENE), e))?;
    output::atomic_write(&dir.join(SCENE), text.as_bytes())?;
    Ok(())
}

/// The run's checkpoint if there is one of this very lab spec; an unreadable or foreign
/// one is ignored (the run starts again from scratch).
pub fn read_checkpoint(dir: &Path, spec: &ShearSpec) -> Option<DirectShear> {
    let text = std::fs::read_to_string(dir.join(CHECKPOINT)).ok()?;
    let test: DirectShear = serde_json::from_str(&text).ok()?;
    (test.spec == *spec).then_some(test)
}

pub fn write_checkpoint(dir: &Path, test: &DirectShear) -> Result<(), StudyError> {
    let path = dir.join(CHECKPOINT);
    let text = serde_json::to_string(test).map_err(|e| io_error(&path, e))?;
    output::atomic_write(&path, text.as_bytes())?;
    Ok(())
}

/// history.csv, cracks.csv, then summary.json; the checkpoint goes once they are written.
pub fn write_results(dir: &Path, test: &DirectShear, scene: &Scene) -> Result<(), StudyError> {
    crate::run_folder::write_shear_results(dir, test, &scene.name, scene.quality.name())?;
    let ck = dir.join(CHECKPOINT);
    if ck.exists() {
        std::fs::remove_file(&ck).map_err(|e| io_error(&ck, e))?;
    }
    Ok(())
}
