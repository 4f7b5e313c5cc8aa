//! `--merge DIR…` (issue 17; docs/studies/cluster.md): the finished runs of a study's
//! parts, each run on a node of a cluster into its own folder or all into one, gathered
//! into one study folder, from which the report is then written as after a run in one
//! go (`report::write_report` reads only the run folders).
//!
//! Runs are copied, not read in place: the merged folder is then a whole study folder
//! (a rerun skips its runs, `--report-only` rewrites its report, the parts' scratch
//! folders may go). Every folder is checked before a file is copied: a run folder that is
//! not a run of this plan, or holds another scene than the plan's run of its name (another
//! study file, quality or version), is refused, and so are two folders holding different
//! results of one run; runs are deterministic, so one of them is not this plan's.

use std::path::{Path, PathBuf};

use super::lock::StudyLock;
use super::plan::{Plan, PlannedRun};
use super::run_files::{self, RunStatus};
use super::{StudyError, io_error};
use crate::output;
use crate::run_folder;

/// What a merge found and did.
#[derive(Debug, Default)]
pub struct Merged {
    /// (run, the folder it was copied from), in plan order.
    pub copied: Vec<(String, PathBuf)>,
    /// Runs the merged folder held finished already.
    pub kept: usize,
    /// Planned runs finished in none of the folders.
    pub missing: Vec<String>,
    /// Run folders not taken, and why (unfinished, or a summary not trusted).
    pub passed_over: Vec<(PathBuf, String)>,
}

fn refused(path: &Path, why: String) -> StudyError {
    StudyError::Io {
        path: path.display().to_string(),
        why,
    }
}

/// Copies into `out/runs/` every run of `plan` finished in `DIR/runs/` of one of
/// `sources` and not finished in `out` already (a source may be `out` itself).
pub fn merge(plan: &Plan, sources: &[PathBuf], out: &Path) -> Result<Merged, StudyError> {
    let here = std::fs::canonicalize(out).ok();
    let mut folders: Vec<PathBuf> = vec![out.to_path_buf()];
    for src in sources {
        check_source(plan, src)?;
        if std::fs::canonicalize(src).ok() != here && !folders.contains(src) {
            folders.push(src.clone());
        }
    }
    let mut merged = Merged::default();
    // (run, folder holding it finished) of the runs to copy; all checked before any copy.
    let mut copies: Vec<(&PlannedRun, PathBuf)> = Vec::new();
    for run in &plan.runs {
        // The first folder holding it finished (`out` is looked at first), by index.
        let mut found: Option<(usize, PathBuf)> = None;
        for (k, folder) in folders.iter().enumerate() {
            let dir = plan.run_dir(folder, run);
            if !dir.is_dir() {
                continue;
            }
            match finished_run(&dir, run)? {
                Ok(()) => match &found {
                    None => found = Some((k, dir)),
                    Some((_, first)) => same_results(first, &dir, run)?,
                },
                Err(why) => merged.passed_over.push((dir, why)),
            }
        }
        match found {
            None => merged.missing.push(run.name.clone()),
            Some((0, _)) => merged.kept += 1,
            Some((_, dir)) => copies.push((run, dir)),
        }
    }
    for (run, from) in copies {
        copy_run(&from, &plan.run_dir(out, run))?;
        merged.copied.push((run.name.clone(), from));
    }
    Ok(merged)
}

/// A source must be a study folder, of this study when it says which.
fn check_source(plan: &Plan, src: &Path) -> Result<(), StudyError> {
    let runs = src.join("runs");
    if !runs.is_dir() {
        return Err(refused(
            src,
            "has no runs/ folder: give the --out folder of a `shearbox study … --shard` (or of a whole study)".into(),
        ));
    }
    if let Ok(text) = std::fs::read_to_string(src.join("study.toml"))
        && let Ok(spec) = super::StudySpec::parse(&text, "study.toml")
        && spec.name != plan.spec.name
    {
        return Err(refused(
            src,
            format!(
                "holds study `{}`, not `{}`: merge only the folders of this study",
                spec.name, plan.spec.name
            ),
        ));
    }
    let entries = std::fs::read_dir(&runs).map_err(|e| io_error(&runs, e))?;
    for entry in entries {
        let entry = entry.map_err(|e| io_error(&runs, e))?;
        let name = entry.file_name().to_string_lossy().into_owned();
        if entry.path().is_dir() && !plan.runs.iter().any(|r| r.name == name) {
            return Err(refused(
                &entry.path(),
                format!(
                    "is not a run of study `{}` ({} runs, the first `{}`): the folder holds another study's runs; merge only the folders of this study",
                    plan.spec.name,
                    plan.runs.len(),
                    plan.runs.first().map_or("", |r| r.name.as_str())
                ),
            ));
        }
    }
    Ok(())
}

/// `Ok(Ok(()))`: `dir` holds this very run, finished; `Ok(Err(why))`: not finished (or
/// not trusted), so it is passed over; `Err`: it holds another run, and the merge stops.
fn finished_run(dir: &Path, run: &PlannedRun) -> Result<Result<(), String>, StudyError> {
    let theirs = run_folder::run_id_of(dir).unwrap_or_default();
    let scene = run.scene.run_toml().map_err(|e| io_error(dir, e))?;
    let ours = run_folder::run_id(&scene);
    match run_files::status(dir, &run.scene) {
        Ok(RunStatus::Finished(_)) => {}
        Ok(RunStatus::Pending) => return Ok(Err("not finished".into())),
        Ok(RunStatus::Rerun(why)) => return Ok(Err(why)),
        Err(StudyError::Stale { .. }) => {
            return Err(refused(
                dir,
                format!(
                    "holds run {theirs}, another scene than this study's `{}` (run {ours}): it was run from another study file, quality or version; it is not merged",
                    run.name
                ),
            ));
        }
        Err(e) => return Err(e),
    }
    // The summary names the scene it was written beside (`run_folder::run_id`).
    if let Some(id) = run_folder::summary_run_id(dir)
        && id != theirs
    {
        return Err(refused(
            &dir.join(run_files::SUMMARY),
            format!(
                "belongs to run {id}, but the scene.toml beside it is run {theirs}: the folder mixes two runs"
            ),
        ));
    }
    Ok(Ok(()))
}

/// Two finished folders of one run must hold one history: the engine is deterministic.
fn same_results(a: &Path, b: &Path, run: &PlannedRun) -> Result<(), StudyError> {
    let read = |d: &Path| {
        let p = d.join(run_files::HISTORY);
        std::fs::read(&p).map_err(|e| io_error(&p, e))
    };
    if read(a)? != read(b)? {
        return Err(refused(
            b,
            format!(
                "holds another history of run `{}` than {}: runs are deterministic, so one of them was not computed from this scene by this engine; delete the wrong one",
                run.name,
                a.display()
            ),
        ));
    }
    Ok(())
}

/// The run's files, each atomically, `summary.json` last (its presence marks the run
/// finished); a checkpoint the target held goes, as when a run finishes.
fn copy_run(from: &Path, to: &Path) -> Result<(), StudyError> {
    let _lock = StudyLock::take_run(to)?;
    let entries = std::fs::read_dir(from).map_err(|e| io_error(from, e))?;
    let mut names: Vec<String> = Vec::new();
    for entry in entries {
        let entry = entry.map_err(|e| io_error(from, e))?;
        let name = entry.file_name().to_string_lossy().into_owned();
        let skip = [run_files::CHECKPOINT, run_files::SUMMARY].contains(&name.as_str());
        if entry.path().is_file() && run_folder::is_run_file(&name) && !skip {
            names.push(name);
        }
    }
    names.sort();
    names.push(run_files::SUMMARY.into());
    for name in &names {
        let bytes = std::fs::read(from.join(name)).map_err(|e| io_error(&from.join(name), e))?;
        output::atomic_write(&to.join(name), &bytes)?;
    }
    let ck = to.join(run_files::CHECKPOINT);
    if ck.exists() {
        std::fs::remove_file(&ck).map_err(|e| io_error(&ck, e))?;
    }
    Ok(())
}
