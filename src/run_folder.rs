//! The files of one direct-shear run folder, shared by `shearbox run --batch`, `resume`
//! and the study so that scripts read one layout: history.csv, cracks.csv and
//! summary.json (written last, so its presence marks the results complete), each written
//! atomically.
//!
//! A folder belongs to one run. Its identity is the hash of the resolved scene written to
//! `scene.toml` (the seed is in it): the summary and the checkpoint carry it, so a resume
//! can tell that all three belong together, and a new run can tell a folder holds another.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::checkpoint;
use crate::genesis::GenesisReport;
use crate::labs::direct_shear::{DirectShear, ShearSummary};
use crate::output::{self, OutputError};
use crate::state::CrackKind;

pub const SCENE: &str = "scene.toml";
pub const HISTORY: &str = "history.csv";
pub const CRACKS: &str = "cracks.csv";
pub const SUMMARY: &str = "summary.json";
pub const CHECKPOINT: &str = "checkpoint.json";
pub const SHEAR_CURVES_PNG: &str = "shear_curves.png";
pub const SHEAR_CURVES_SVG: &str = "shear_curves.svg";
pub const FIG22_PNG: &str = "fig22.png";
pub const ANIMATION_GIF: &str = "animation.gif";

/// Version of `summary.json`'s keys: 2 added `schema_version` and `run_id`.
pub const SUMMARY_SCHEMA_VERSION: u32 = 2;

#[derive(Debug, thiserror::Error)]
pub enum FolderError {
    #[error("{path}: {why}")]
    Refused { path: String, why: String },
    /// The folder holds the files of a run (another one, or this one with results).
    #[error("{path}: {why}")]
    Occupied { path: String, why: String },
    #[error(transparent)]
    Output(#[from] OutputError),
}

fn refused(path: &Path, why: impl Into<String>) -> FolderError {
    FolderError::Refused {
        path: path.display().to_string(),
        why: why.into(),
    }
}

#[derive(Serialize)]
struct SummaryFile<'a> {
    schema_version: u32,
    run_id: &'a str,
    #[serde(flatten)]
    summary: ShearSummary,
    scene: &'a str,
    quality: &'a str,
    genesis: &'a [GenesisReport],
}

/// What a folder's summary says about whose it is and how far it got.
#[derive(Deserialize)]
struct SummaryHead {
    #[serde(default)]
    run_id: String,
    #[serde(default)]
    finished: bool,
    #[serde(default)]
    steps: u64,
    #[serde(default)]
    scene: String,
}

/// The identity of a run: FNV-1a 64 of its `scene.toml` text.
pub fn run_id(scene_toml: &str) -> String {
    format!("{:016x}", crate::rng::fnv1a64(scene_toml.as_bytes()))
}

/// The identity of the run whose `scene.toml` is in `dir`.
pub fn run_id_of(dir: &Path) -> Result<String, FolderError> {
    let path = dir.join(SCENE);
    let text = std::fs::read_to_string(&path)
        .map_err(|e| refused(&path, format!("cannot be read: {e}")))?;
    Ok(run_id(&text))
}

/// A file a run writes: its data, its checkpoint, its figures.
pub fn is_run_file(name: &str) -> bool {
    [
        SCENE,
        HISTORY,
        CRACKS,
        SUMMARY,
        CHECKPOINT,
        SHEAR_CURVES_PNG,
        SHEAR_CURVES_SVG,
        FIG22_PNG,
        ANIMATION_GIF,
    ]
    .contains(&name)
        || ((name.starts_with("frame_")
            || name.starts_with("shear_curves_u")
            || name.starts_with("fig22_u"))
            && name.ends_with(".png"))
        || (name.starts_with("shear_curves_u") && name.ends_with(".svg"))
}

fn run_files_in(dir: &Path) -> Vec<PathBuf> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut files: Vec<PathBuf> = entries
        .filter_map(|e| e.ok())
        .filter(|e| e.path().is_file() && is_run_file(&e.file_name().to_string_lossy()))
        .map(|e| e.path())
        .collect();
    // A run's VTK series (docs/run-folders.md) is its own too, in its subfolder.
    if let Ok(entries) = std::fs::read_dir(dir.join(crate::vtk::FOLDER)) {
        files.extend(
            entries
                .filter_map(|e| e.ok())
                .map(|e| e.path())
                .filter(|p| p.is_file() && p.extension().is_some_and(|x| x == "vtp" || x == "pvd")),
        );
    }
    files.sort();
    files
}

/// Makes `dir` the folder of the run `id` (whose scene text is `scene_toml`) before any
/// work: a folder holding files of a run is refused unless `replace`, and then those
/// files are removed first, so no file of the old run can be read as the new one's. The
/// new run's `scene.toml` is written last.
pub fn claim(dir: &Path, scene_toml: &str, replace: bool) -> Result<(), FolderError> {
    if dir.exists() && !dir.is_dir() {
        return Err(refused(
            dir,
            "is a file, not a folder; give a folder for the results",
        ));
    }
    std::fs::create_dir_all(dir).map_err(|e| refused(dir, format!("cannot be created: {e}")))?;
    let files = run_files_in(dir);
    let id = run_id(scene_toml);
    let ours = run_id_of(dir).is_ok_and(|theirs| theirs == id);
    let summary = read_summary_head(dir);
    // Only this run's scene.toml: a start that never got to results, nothing to lose.
    let only_our_scene = ours && files.len() == 1 && files[0].file_name() == Some(SCENE.as_ref());
    // This very run, finished: running it again reproduces the same files (runs are
    // deterministic), so they may go without asking.
    let ours_finished = ours
        && summary
            .as_ref()
            .is_some_and(|s| s.finished && s.run_id == id);
    if !files.is_empty() && !only_our_scene {
        if !replace && !ours_finished {
            return Err(FolderError::Occupied {
                path: dir.display().to_string(),
                why: describe_occupant(dir, ours, summary.as_ref()),
            });
        }
        for f in &files {
            std::fs::remove_file(f).map_err(|e| refused(f, format!("cannot be removed: {e}")))?;
        }
    }
    output::atomic_write(&dir.join(SCENE), scene_toml.as_bytes())?;
    Ok(())
}

/// `dir`, or when it holds another run, the first free `dir-2`, `dir-3`, …: the
/// workbench starts a run where the user can find it without ever writing over one.
pub fn claim_fresh(dir: &Path, scene_toml: &str) -> Result<PathBuf, FolderError> {
    let name = dir
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "run".into());
    for k in 1..=999 {
        let d = if k == 1 {
            dir.to_path_buf()
        } else {
            dir.with_file_name(format!("{name}-{k}"))
        };
        match claim(&d, scene_toml, false) {
            Ok(()) => return Ok(d),
            Err(FolderError::Occupied { .. }) => continue,
            Err(e) => return Err(e),
        }
    }
    Err(refused(
        dir,
        "it and its 998 numbered siblings all hold runs",
    ))
}

/// Why a folder is taken, and what to do about it.
fn describe_occupant(dir: &Path, ours: bool, summary: Option<&SummaryHead>) -> String {
    let name = summary
        .map(|s| s.scene.clone())
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| "another scene".into());
    let has_checkpoint = dir.join(CHECKPOINT).is_file();
    match ours {
        true if has_checkpoint => format!(
            "holds this run, unfinished: continue it with `shearbox resume {}`, or pass --replace to start again",
            dir.display()
        ),
        true => {
            "holds partial results of this run but no checkpoint; pass --replace to start again"
                .into()
        }
        false => format!(
            "holds the files of another run ({name}); choose another --out, or pass --replace to delete them and run here"
        ),
    }
}

/// The run id a folder's `summary.json` names (none: no summary, or one without an id).
pub fn summary_run_id(dir: &Path) -> Option<String> {
    read_summary_head(dir)
        .map(|h| h.run_id)
        .filter(|id| !id.is_empty())
}

fn read_summary_head(dir: &Path) -> Option<SummaryHead> {
    let text = std::fs::read_to_string(dir.join(SUMMARY)).ok()?;
    serde_json::from_str(&text).ok()
}

/// Saves the test as the checkpoint of the run whose `scene.toml` is in `dir`.
pub fn write_checkpoint(dir: &Path, test: &DirectShear) -> Result<PathBuf, FolderError> {
    let id = run_id_of(dir)?;
    let path = dir.join(CHECKPOINT);
    let text =
        checkpoint::encode("checkpoint", &id, test).map_err(|e| refused(&path, e.to_string()))?;
    output::atomic_write(&path, text.as_bytes())?;
    Ok(path)
}

/// A checkpoint read and checked: the envelope (format, version, checksum), the run it
/// belongs to (that of `scene.toml` beside it) and every array and range of the state.
/// `notice` says when the file predates checksums.
pub fn read_checkpoint_file(
    path: &Path,
    run_id: Option<&str>,
) -> Result<(DirectShear, Option<String>), FolderError> {
    let text =
        std::fs::read_to_string(path).map_err(|e| refused(path, format!("cannot be read: {e}")))?;
    let loaded = checkpoint::decode::<DirectShear>("checkpoint", &text)
        .map_err(|e| refused(path, e.to_string()))?;
    if let Some(id) = run_id
        && loaded.checksum_verified
        && loaded.run_id != id
    {
        return Err(refused(
            path,
            format!(
                "belongs to run {}, but the scene.toml beside it is run {id}: the folder mixes two runs",
                loaded.run_id
            ),
        ));
    }
    loaded
        .state
        .check_loaded()
        .map_err(|why| refused(path, format!("holds a state that cannot be run: {why}")))?;
    let notice = (!loaded.checksum_verified).then(|| {
        format!(
            "{} was written before checkpoints carried a checksum and a run id; its content was checked, its origin cannot be",
            path.display()
        )
    });
    Ok((loaded.state, notice))
}

/// The checkpoint of the run in `dir`, checked against its scene and its results: a
/// finished run or results newer than the checkpoint are refused (resuming would rewind
/// them).
pub fn read_checkpoint(dir: &Path) -> Result<(DirectShear, Option<String>), FolderError> {
    let id = run_id_of(dir)?;
    let path = dir.join(CHECKPOINT);
    let (test, notice) = read_checkpoint_file(&path, Some(&id))?;
    if let Some(s) = read_summary_head(dir) {
        if !s.run_id.is_empty() && s.run_id != id {
            return Err(refused(
                &dir.join(SUMMARY),
                format!(
                    "belongs to run {}, but scene.toml is run {id}: the folder mixes two runs",
                    s.run_id
                ),
            ));
        }
        if s.finished {
            return Err(refused(
                dir,
                "the run is finished (summary.json): there is nothing to resume, and resuming from its checkpoint would rewind its results",
            ));
        }
        if s.steps > test.sim.steps {
            return Err(refused(
                &path,
                format!(
                    "is at step {}, older than the results beside it (step {}): resuming would rewind them",
                    test.sim.steps, s.steps
                ),
            ));
        }
    }
    Ok((test, notice))
}

/// One broken bond, in the units of the rest of the outputs (mm, degrees).
#[derive(Serialize, Default)]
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

/// history.csv, cracks.csv, then summary.json (naming the scene and its quality).
pub fn write_shear_results(
    dir: &Path,
    test: &DirectShear,
    scene: &str,
    quality: &str,
) -> Result<(), FolderError> {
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
    let id = run_id_of(dir)?;
    let summary = SummaryFile {
        schema_version: SUMMARY_SCHEMA_VERSION,
        run_id: &id,
        summary: test.summary(),
        scene,
        quality,
        genesis: &test.genesis,
    };
    Ok(output::write_json(&dir.join(SUMMARY), &summary)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_runs_vtk_series_is_its_own_and_other_files_are_not() {
        let d = std::env::temp_dir().join(format!("shearbox-runfiles-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(d.join(crate::vtk::FOLDER)).unwrap();
        for f in [
            "scene.toml",
            "shear_curves.svg",
            "shear_curves_u0.50mm.svg",
            "notes.txt",
            "vtk/particles_0.000mm.vtp",
            "vtk/particles.pvd",
            "vtk/readme.txt",
        ] {
            std::fs::write(d.join(f), "x").unwrap();
        }
        let names: Vec<String> = run_files_in(&d)
            .iter()
            .map(|p| p.strip_prefix(&d).unwrap().display().to_string())
            .collect();
        assert_eq!(
            names,
            [
                "scene.toml",
                "shear_curves.svg",
                "shear_curves_u0.50mm.svg",
                "vtk/particles.pvd",
                "vtk/particles_0.000mm.vtp"
            ]
        );
        std::fs::remove_dir_all(&d).unwrap();
    }
}
