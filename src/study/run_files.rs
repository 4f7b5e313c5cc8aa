//! One run's folder, in the layout of `shearbox run --batch` (scene.toml, history.csv,
//! cracks.csv, summary.json, checkpoint.json while it runs), written by `folder_run`, every
//! file atomically. `summary.json` is written last; its `"finished": true` is what marks a
//! run done (a stopped or failed run leaves an unfinished one beside its checkpoint).

use std::path::Path;

use super::{StudyError, io_error};
use crate::labs::direct_shear::{DirectShear, ShearRecord, ShearSpec, ShearSummary};
use crate::output;
pub use crate::run_folder::{CHECKPOINT, HISTORY, SCENE, SUMMARY};
use crate::scene::Scene;

/// What a run folder holds for the run the plan asks for.
#[derive(Debug)]
pub enum RunStatus {
    /// A finished summary of this very scene, agreeing with its history: nothing to do.
    Finished(Box<ShearSummary>),
    /// Nothing finished (maybe nothing at all): the run is to be done.
    Pending,
    /// A summary that cannot be trusted (unreadable, or not what its own history gives),
    /// and why: the run is done again.
    Rerun(String),
}

/// A finished summary in `dir`, if there is one that parses.
pub fn read_summary(dir: &Path) -> Option<ShearSummary> {
    verified_summary(dir).ok()
}

/// The genesis reports a summary in `dir` keeps beside its numbers (empty without them).
pub fn read_genesis(dir: &Path) -> Vec<crate::genesis::GenesisReport> {
    #[derive(serde::Deserialize)]
    struct Head {
        #[serde(default)]
        genesis: Vec<crate::genesis::GenesisReport>,
    }
    std::fs::read_to_string(dir.join(SUMMARY))
        .ok()
        .and_then(|t| serde_json::from_str::<Head>(&t).ok())
        .map_or_else(Vec::new, |h| h.genesis)
}

/// The finished summary in `dir`, cross-checked against `history.csv`: the peak, its
/// displacement, the peak dilation, the residual and the crack counts recomputed from the
/// history must be the summary's (both files are written from one state and round-trip
/// f64 exactly, so anything beyond rounding is an edit or damage). `Err("")` when there
/// is no summary, else why it is not trusted.
pub fn verified_summary(dir: &Path) -> Result<ShearSummary, String> {
    let path = dir.join(SUMMARY);
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Err(String::new()),
        Err(e) => return Err(format!("summary.json cannot be read: {e}")),
    };
    let s: ShearSummary = serde_json::from_str(&text)
        .map_err(|e| format!("summary.json is damaged or cut short ({e})"))?;
    if !s.finished {
        return Err(String::new());
    }
    let revision = crate::labs::direct_shear::MODEL_REVISION;
    if s.model_revision != revision {
        return Err(format!(
            "it was run by model revision {} and this build is revision {revision}: the model changed since (docs/model.md, \"Model revisions\")",
            s.model_revision
        ));
    }
    let h = read_history(dir).map_err(|e| format!("its history cannot be read: {e}"))?;
    let Some(last) = h.last() else {
        return Err("history.csv has no records".into());
    };
    let m = crate::labs::direct_shear::curve_metrics(&h);
    let same = |a: f64, b: f64| (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1e-12);
    for (what, summary, history) in [
        (
            "peak shear stress",
            s.peak_shear_stress_mpa,
            m.peak_shear_stress_mpa,
        ),
        (
            "shear at the peak",
            s.shear_disp_at_peak_mm,
            m.shear_disp_at_peak_mm,
        ),
        ("peak dilation", s.peak_dilation_deg, m.peak_dilation_deg),
        (
            "residual",
            s.residual_shear_stress_mpa,
            m.residual_shear_stress_mpa,
        ),
        (
            "tensile cracks",
            s.cracks_tensile as f64,
            last.cracks_tensile as f64,
        ),
        (
            "shear cracks",
            s.cracks_shear as f64,
            last.cracks_shear as f64,
        ),
    ] {
        if !same(summary, history) {
            return Err(format!(
                "summary.json disagrees with history.csv: {what} {summary} in the summary, {history} from the history"
            ));
        }
    }
    Ok(s)
}

pub fn read_history(dir: &Path) -> Result<Vec<ShearRecord>, StudyError> {
    let path = dir.join(HISTORY);
    let mut r = csv::Reader::from_path(&path).map_err(|e| io_error(&path, e))?;
    r.deserialize()
        .collect::<Result<Vec<ShearRecord>, _>>()
        .map_err(|e| io_error(&path, e))
}

/// Finished (and of the same scene), pending, or to be rerun. A finished run of another
/// scene is an error: the study file changed under an existing output folder.
pub fn status(dir: &Path, scene: &Scene) -> Result<RunStatus, StudyError> {
    let summary = match verified_summary(dir) {
        Ok(s) => s,
        Err(why) if why.is_empty() => return Ok(RunStatus::Pending),
        Err(why) => return Ok(RunStatus::Rerun(why)),
    };
    let same = std::fs::read_to_string(dir.join(SCENE))
        .ok()
        .and_then(|t| Scene::parse(&t, SCENE).ok())
        // The file as written, against this scene as it would be written: a field the file
        // left out takes this build's default only if the scene would leave it out too
        // (draft's servo integral was left out at 2 000 steps and is written at 100).
        .is_some_and(|s| s == scene.for_run());
    if same {
        Ok(RunStatus::Finished(Box::new(summary)))
    } else {
        Err(StudyError::Stale {
            dir: dir.display().to_string(),
        })
    }
}

pub fn write_scene(dir: &Path, scene: &Scene) -> Result<(), StudyError> {
    let text = scene
        .run_toml()
        .map_err(|e| io_error(&dir.join(SCENE), e))?;
    output::atomic_write(&dir.join(SCENE), text.as_bytes())?;
    Ok(())
}

/// The run's checkpoint if there is one of this very run (its scene.toml) and lab spec,
/// whole and valid (`run_folder::read_checkpoint_file`); otherwise why not, and the run
/// starts again from scratch.
pub fn read_checkpoint(dir: &Path, spec: &ShearSpec) -> Result<DirectShear, String> {
    let path = dir.join(CHECKPOINT);
    if !path.exists() {
        return Err(String::new());
    }
    let id = crate::run_folder::run_id_of(dir).map_err(|e| e.to_string())?;
    let (test, _) =
        crate::run_folder::read_checkpoint_file(&path, Some(&id)).map_err(|e| e.to_string())?;
    if test.spec != *spec {
        return Err(format!(
            "{} holds another test than the plan's; starting again",
            path.display()
        ));
    }
    Ok(test)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::labs::direct_shear::curve_metrics;

    /// A folder with a history and the summary it gives, as a finished run leaves them.
    fn finished_run(dir: &Path) -> ShearSummary {
        let h: Vec<ShearRecord> = (0..=300)
            .map(|k| {
                let u = k as f64 * 0.01;
                ShearRecord {
                    shear_disp_mm: u,
                    shear_stress_mpa: 0.8 * (1.0 - (-u / 0.2).exp()) + 0.01 * (7.0 * u).sin(),
                    normal_disp_mm: 0.001 * u,
                    normal_stress_mpa: 1.0,
                    cracks_tensile: k / 100,
                    ..ShearRecord::default()
                }
            })
            .collect();
        let m = curve_metrics(&h);
        let s = ShearSummary {
            peak_shear_stress_mpa: m.peak_shear_stress_mpa,
            shear_disp_at_peak_mm: m.shear_disp_at_peak_mm,
            peak_dilation_deg: m.peak_dilation_deg,
            residual_shear_stress_mpa: m.residual_shear_stress_mpa,
            cracks_tensile: 3,
            finished: true,
            model_revision: crate::labs::direct_shear::MODEL_REVISION,
            ..ShearSummary::default()
        };
        crate::output::write_csv(&dir.join(HISTORY), &h).unwrap();
        crate::output::write_json(&dir.join(SUMMARY), &s).unwrap();
        s
    }

    #[test]
    fn an_edited_or_cut_summary_is_not_trusted_and_says_why() {
        let dir = std::env::temp_dir().join(format!("shearbox-verify-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let s = finished_run(&dir);
        assert_eq!(
            verified_summary(&dir).unwrap().peak_shear_stress_mpa,
            s.peak_shear_stress_mpa
        );
        // Edited to 99 MPa.
        let text = std::fs::read_to_string(dir.join(SUMMARY)).unwrap();
        let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
        v["peak_shear_stress_mpa"] = 99.0.into();
        std::fs::write(dir.join(SUMMARY), v.to_string()).unwrap();
        let why = verified_summary(&dir).unwrap_err();
        assert!(why.contains("peak shear stress 99"), "{why}");
        // Cut short.
        std::fs::write(dir.join(SUMMARY), &text[..text.len() / 2]).unwrap();
        let why = verified_summary(&dir).unwrap_err();
        assert!(why.contains("damaged or cut short"), "{why}");
        // No summary: simply not finished, nothing to say.
        std::fs::remove_file(dir.join(SUMMARY)).unwrap();
        assert_eq!(verified_summary(&dir).unwrap_err(), "");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_draft_run_of_the_long_servo_integral_is_another_scene() {
        // A finished draft run whose scene.toml left the servo's integral time out ran
        // with the 2 000 steps every quality had then; today's draft scene runs 100.
        let dir = std::env::temp_dir().join(format!("shearbox-servo-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        finished_run(&dir);
        let mut scene = crate::scene::presets::preset("sawtooth15-genesis").unwrap();
        scene.quality = crate::scene::Quality::Draft;
        let mut before = scene.for_run();
        before.test.servo_integral_steps = None;
        std::fs::write(dir.join(SCENE), toml::to_string(&before).unwrap()).unwrap();
        assert!(matches!(
            status(&dir, &scene),
            Err(StudyError::Stale { .. })
        ));
        // The same run at standard left it out and still does: finished.
        let mut standard = scene.clone();
        standard.quality = crate::scene::Quality::Standard;
        write_scene(&dir, &standard).unwrap();
        assert!(
            !std::fs::read_to_string(dir.join(SCENE))
                .unwrap()
                .contains("servo_integral_steps")
        );
        assert!(matches!(
            status(&dir, &standard),
            Ok(RunStatus::Finished(_))
        ));
        write_scene(&dir, &scene).unwrap();
        assert!(matches!(status(&dir, &scene), Ok(RunStatus::Finished(_))));
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_run_of_another_model_revision_is_run_again() {
        let dir = std::env::temp_dir().join(format!("shearbox-revision-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        finished_run(&dir);
        // A summary written before revisions were recorded has none: revision 0.
        let text = std::fs::read_to_string(dir.join(SUMMARY)).unwrap();
        let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
        v.as_object_mut().unwrap().remove("model_revision");
        std::fs::write(dir.join(SUMMARY), v.to_string()).unwrap();
        let why = verified_summary(&dir).unwrap_err();
        let now = crate::labs::direct_shear::MODEL_REVISION;
        assert!(
            why.contains(&format!(
                "model revision 0 and this build is revision {now}"
            )),
            "{why}"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}
