//! One run's folder, in the layout of `shearbox run --batch` (scene.toml, history.csv,
//! cracks.csv, summary.json, checkpoint.json while it runs), every file written
//! atomically. `summary.json` is written last and only when the run has finished, so its
//! presence is what marks a run done; a killed run leaves at most a checkpoint.

use std::path::Path;

use serde::Serialize;

use super::{StudyError, io_error};
use crate::genesis::GenesisReport;
use crate::labs::direct_shear::{DirectShear, ShearRecord, ShearSpec, ShearSummary};
use crate::output;
use crate::scene::Scene;
use crate::state::CrackKind;

pub const SCENE: &str = "scene.toml";
pub const HISTORY: &str = "history.csv";
pub const CRACKS: &str = "cracks.csv";
pub const SUMMARY: &str = "summary.json";
pub const CHECKPOINT: &str = "checkpoint.json";

/// What a run folder holds for the run the plan asks for.
#[derive(Debug)]
pub enum RunStatus {
    /// A finished summary of this very scene: nothing to do.
    Finished(Box<ShearSummary>),
    /// Nothing finished (maybe nothing at all): the run is to be done.
    Pending,
}

#[derive(Serialize)]
struct SummaryFile<'a> {
    #[serde(flatten)]
    summary: ShearSummary,
    scene: &'a str,
    quality: &'a str,
    genesis: &'a [GenesisReport],
}

#[derive(Serialize)]
struct CrackRow {
    kind: &'static str,
    x_mm: f64,
    y_mm: f64,
    angle_deg: f64,
    length_mm: f64,
    shear_disp_mm: f64,
    step: u64,
    time_s: f64,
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
    output::write_csv(&dir.join(HISTORY), &test.history)?;
    let cracks: Vec<CrackRow> = test
        .sim
        .cracks
        .cracks
        .iter()
        .map(|c| CrackRow {
            kind: match c.kind {
                CrackKind::Tensile => "tensile",
                CrackKind::Shear => "shear",
            },
            x_mm: c.position[0] * 1e3,
            y_mm: c.position[1] * 1e3,
            angle_deg: c.angle.to_degrees(),
            length_mm: c.length * 1e3,
            shear_disp_mm: c.load,
            step: c.step,
            time_s: c.time,
        })
        .collect();
    output::write_csv(&dir.join(CRACKS), &cracks)?;
    let summary = SummaryFile {
        summary: test.summary(),
        scene: &scene.name,
        quality: scene.quality.name(),
        genesis: &test.genesis,
    };
    output::write_json(&dir.join(SUMMARY), &summary)?;
    let ck = dir.join(CHECKPOINT);
    if ck.exists() {
        std::fs::remove_file(&ck).map_err(|e| io_error(&ck, e))?;
    }
    Ok(())
}
