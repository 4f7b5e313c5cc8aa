//! Runs a plan: the runs not yet finished are spread over worker threads (one per core by
//! default), each run on its own rayon pool of `threads / workers` threads (one thread
//! when there are at least as many runs as cores). The engine's results do not depend on
//! the thread count, so neither does a study's.
//!
//! Resuming: a run whose folder holds a finished `summary.json` of the same scene is not
//! run again. An unfinished run continues from its `checkpoint.json` when it has one of
//! the same lab spec (written every `checkpoint_every_mm` and when the stop flag is set),
//! and otherwise starts from scratch.
//!
//! Several processes may run parts of one plan in one folder (`RunnerOptions::shard`,
//! docs/studies/cluster.md): each run is run under its own lock (`lock::StudyLock::
//! take_run`) and looked at again once held, a specimen is shared through the folder's
//! store (written atomically, so two processes building one at once both write the same
//! whole file), and a stored specimen is deleted only once every run of the plan that
//! mounts it has finished, when no process can still want it.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::Path;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::Instant;

use super::lock::StudyLock;
use super::plan::{Plan, PlannedRun};
use super::run_files::{self, RunStatus};
use super::run_one::{Outcome, Progress, execute};
use super::shard::Shard;
use super::specimens::{self, SpecimenStore};
use super::time_limit::{self, Calibration, TimeLimit};
use super::{StudyError, io_error};
use crate::labs::direct_shear::ShearSummary;

/// Seconds between two heartbeat events while runs are in flight.
const HEARTBEAT_S: f64 = 60.0;

#[derive(Clone, Copy, Debug, Default)]
pub struct RunnerOptions {
    /// Threads in all (0: every core).
    pub threads: usize,
    /// Only this part of the plan (`shard::Shard::runs`); `None`: every run.
    pub shard: Option<Shard>,
    /// When to stop, and whether to start only the runs that fit (`time_limit`).
    pub time_limit: Option<TimeLimit>,
    /// Runs side by side, sharing the threads (0: one per thread, as many as there are
    /// runs). Fewer runs at once finish each sooner, which a time limit may need.
    pub runs_at_once: usize,
}

/// What the runner tells its caller as it goes (from the worker threads).
#[derive(Debug)]
pub enum StudyEvent<'a> {
    /// The plan is known: how many runs are finished already and how many are to run.
    Planned {
        total: usize,
        finished: usize,
        workers: usize,
        threads_per_run: usize,
    },
    /// A run starts, from scratch or from its checkpoint at `resumed_at_mm`.
    Started {
        run: &'a PlannedRun,
        resumed_at_mm: Option<f64>,
    },
    Finished {
        run: &'a PlannedRun,
        summary: &'a ShearSummary,
        seconds: f64,
        /// Finished runs of the study so far (including earlier sessions), and all runs.
        done: usize,
        total: usize,
        eta_s: Option<f64>,
    },
    Failed {
        run: &'a PlannedRun,
        error: String,
    },
    /// Something the user should know about a run that does not stop it (a checkpoint
    /// that could not be used, a summary that disagrees with its history).
    Notice {
        run: &'a PlannedRun,
        message: String,
    },
    /// Not started: predicted to take `predicted_s` with `left_s` of the time limit left.
    Deferred {
        run: &'a PlannedRun,
        predicted_s: f64,
        left_s: f64,
    },
    /// The stop flag was seen or the time limit reached: a checkpoint was written at `at_mm`.
    Stopped {
        run: &'a PlannedRun,
        at_mm: f64,
    },
    /// Every minute while runs are in flight.
    Heartbeat {
        done: usize,
        total: usize,
        running: Vec<(String, f64)>,
        eta_s: Option<f64>,
    },
}

/// What one call of [`run_plan`] did.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RunReport {
    pub total: usize,
    /// Finished before this call: not run again.
    pub already_finished: usize,
    /// Run to the end in this call (from scratch or from a checkpoint).
    pub ran: usize,
    /// Of `ran` and `stopped`, those that continued from a checkpoint.
    pub resumed: usize,
    /// Interrupted by the stop flag or the time limit (each left a checkpoint).
    pub stopped: usize,
    /// (run, predicted wall seconds) of runs not started because they would not have
    /// finished within the time limit (`TimeLimit::only_what_fits`).
    pub deferred: Vec<(String, f64)>,
    /// The time limit was reached while runs were in flight or still to start.
    pub timed_out: bool,
    /// (run, error) of runs that failed; the others still ran.
    pub failed: Vec<(String, String)>,
    /// (run, why) of runs whose finished summary was not trusted and that were run again.
    pub reran: Vec<(String, String)>,
    /// Geneses run in this call, and specimens read back from an earlier call's store;
    /// the other fresh runs mounted a copy of one of these.
    pub specimens_built: usize,
    pub specimens_loaded: usize,
    pub seconds: f64,
}

/// Progress shared by the workers, for the ETA.
struct Shared {
    started: Instant,
    workers: usize,
    total: usize,
    done: usize,
    not_started: usize,
    /// Fraction done of each worker's current run, with the fraction it started from.
    slots: Vec<Option<(String, f64, f64)>>,
    /// Wall seconds of the runs finished in this call, and how much of each they did.
    finished_s: f64,
    finished_work: f64,
    last_beat: Instant,
    /// The runs of this call started from scratch and finished: the time-limit model's
    /// factor.
    calibration: Calibration,
}

impl Shared {
    /// Seconds left: the time per unit of work so far (finished runs first, in-flight
    /// fractions before any has finished) times the work left, over the workers.
    fn eta_s(&self) -> Option<f64> {
        let in_flight = self.slots.iter().flatten();
        let left: f64 = self.not_started as f64 + in_flight.clone().map(|s| 1.0 - s.1).sum::<f64>();
        if self.finished_work > 0.0 {
            let per_run = self.finished_s / self.finished_work;
            return Some(per_run * left / self.workers as f64);
        }
        let done: f64 = in_flight.map(|s| s.1 - s.2).sum();
        // Before a run is a few per cent in (genesis, consolidation) the rate means nothing.
        (done > 0.03).then(|| self.started.elapsed().as_secs_f64() * left / done)
    }
}

/// The order the pending runs of `plan` start in. Seed by seed (stably, so the plan's
/// order holds within a seed): a study that takes several sessions gives every case its
/// first seed before it repeats one, so its report covers the whole sweep early and later
/// seeds add the scatter; a profile's runs at one seed stay together and share their
/// genesis. A study of variants keeps its variants in the plan's order (the frontier lists
/// them cheapest first) and goes seed by seed within each, so a cheap candidate's further
/// seeds do not wait behind every costly variant's first. With several workers the first
/// run of every specimen then goes first, so the workers build different specimens side
/// by side and the other runs find theirs ready.
pub fn run_order<'a>(
    plan: &Plan,
    mut pending: Vec<&'a PlannedRun>,
    workers: usize,
) -> Vec<&'a PlannedRun> {
    // Each run's (variant's place in the file, seed's place in the variant's seeds).
    let spec = &plan.spec;
    let rank = |r: &PlannedRun| {
        let variant = spec.variants.iter().position(|v| v.name == r.variant);
        let seeds = variant.map_or(&spec.seeds[..], |k| spec.variants[k].seeds(&spec.seeds));
        (variant, seeds.iter().position(|&s| s == r.seed))
    };
    pending.sort_by_cached_key(|r| rank(r));
    if workers <= 1 {
        return pending;
    }
    let mut seen = std::collections::HashSet::new();
    let (first, rest): (Vec<&PlannedRun>, Vec<&PlannedRun>) = pending
        .into_iter()
        .partition(|r| seen.insert(specimens::key(&r.spec.specimen)));
    first.into_iter().chain(rest).collect()
}

/// Runs every unfinished run of the plan into `out/runs/<name>/`. Returns when all have
/// finished, failed or stopped (the stop flag makes each worker checkpoint and return).
pub fn run_plan(
    plan: &Plan,
    out: &Path,
    opts: &RunnerOptions,
    stop: &AtomicBool,
    on_event: &(dyn Fn(&StudyEvent) + Sync),
) -> Result<RunReport, StudyError> {
    let t0 = Instant::now();
    let runs_dir = out.join("runs");
    std::fs::create_dir_all(&runs_dir).map_err(|e| io_error(&runs_dir, e))?;
    let mut pending: Vec<&PlannedRun> = Vec::new();
    let mut reran = Vec::new();
    let selected = match opts.shard {
        Some(shard) => &plan.runs[shard.runs(plan.runs.len())],
        None => &plan.runs[..],
    };
    for run in selected {
        match run_files::status(&plan.run_dir(out, run), &run.scene)? {
            RunStatus::Finished(_) => {}
            RunStatus::Pending => pending.push(run),
            RunStatus::Rerun(why) => {
                on_event(&StudyEvent::Notice {
                    run,
                    message: format!("run again: {why}"),
                });
                reran.push((run.name.clone(), why));
                pending.push(run);
            }
        }
    }
    let total = selected.len();
    let already = total - pending.len();
    let cores = if opts.threads == 0 {
        std::thread::available_parallelism().map_or(1, |n| n.get())
    } else {
        opts.threads
    };
    let (workers, threads_per_run) = share_threads(cores, opts.runs_at_once, pending.len());
    let pending = run_order(plan, pending, workers);
    let store = SpecimenStore::new(out);
    for run in &pending {
        store.expect(&run.spec.specimen);
    }
    on_event(&StudyEvent::Planned {
        total,
        finished: already,
        workers,
        threads_per_run,
    });
    let shared = Mutex::new(Shared {
        started: Instant::now(),
        workers,
        total,
        done: already,
        not_started: pending.len(),
        slots: vec![None; workers],
        finished_s: 0.0,
        finished_work: 0.0,
        last_beat: Instant::now(),
        calibration: Calibration::default(),
    });
    let report = Mutex::new(RunReport {
        total,
        already_finished: already,
        reran,
        ..RunReport::default()
    });
    let next = AtomicUsize::new(0);
    // With a time limit the runs watch `halt`, which a watcher raises at the limit or when
    // the caller's stop flag is set; without one they watch the stop flag itself.
    let out_of_time = AtomicBool::new(false);
    let halt_flag = AtomicBool::new(false);
    let halt: &AtomicBool = if opts.time_limit.is_some() {
        &halt_flag
    } else {
        stop
    };
    let workers_left = AtomicUsize::new(workers);
    std::thread::scope(|scope| {
        if let Some(limit) = opts.time_limit {
            let (workers_left, out_of_time, halt_flag) = (&workers_left, &out_of_time, &halt_flag);
            scope.spawn(move || {
                while workers_left.load(Ordering::SeqCst) > 0 {
                    if limit.reached() {
                        out_of_time.store(true, Ordering::SeqCst);
                    }
                    if stop.load(Ordering::SeqCst) || out_of_time.load(Ordering::SeqCst) {
                        halt_flag.store(true, Ordering::SeqCst);
                        break;
                    }
                    std::thread::sleep(std::time::Duration::from_millis(100));
                }
            });
        }
        for slot in 0..workers {
            let (shared, report, next, pending, store) =
                (&shared, &report, &next, &pending, &store);
            let workers_left = &workers_left;
            scope.spawn(move || {
                // The worker's last act, however it leaves its loop: the watcher stops
                // once every worker has.
                struct Leaving<'a>(&'a AtomicUsize);
                impl Drop for Leaving<'_> {
                    fn drop(&mut self) {
                        self.0.fetch_sub(1, Ordering::SeqCst);
                    }
                }
                let _leaving = Leaving(workers_left);
                let pool = match rayon::ThreadPoolBuilder::new()
                    .num_threads(threads_per_run)
                    .build()
                {
                    Ok(p) => p,
                    Err(e) => {
                        let mut r = report.lock().unwrap();
                        r.failed.push(("worker".into(), e.to_string()));
                        return;
                    }
                };
                // The packing rate of this worker's pool, measured while the others
                // measure theirs, for the predictions of `only_what_fits`; not when every
                // pending run has a checkpoint, as those start unpredicted (the second it
                // takes was once the whole of a short limit on a loaded machine).
                let fit = opts.time_limit.filter(|t| t.only_what_fits).filter(|_| {
                    pending
                        .iter()
                        .any(|r| !plan.run_dir(out, r).join(run_files::CHECKPOINT).exists())
                });
                // (A rate that cannot be measured predicts nothing: every run starts, and
                // the limit still stops them.)
                let rate = fit.and_then(|_| pool.install(|| crate::labs::cost::packing_rate(1000)));
                loop {
                    if halt.load(Ordering::SeqCst) {
                        break;
                    }
                    let k = next.fetch_add(1, Ordering::SeqCst);
                    let Some(run) = pending.get(k).copied() else {
                        break;
                    };
                    shared.lock().unwrap().not_started -= 1;
                    let dir = plan.run_dir(out, run);
                    // A run with a checkpoint always starts: what it does before the limit
                    // is kept wherever its checkpoint is.
                    let model_s = match (fit, rate) {
                        (Some(limit), Some(rate)) if !dir.join(run_files::CHECKPOINT).exists() => {
                            let ready = store.is_ready(&run.spec.specimen);
                            let model_s = time_limit::model_seconds(&run.spec, rate, ready);
                            let predicted_s = shared.lock().unwrap().calibration.predict(model_s);
                            let left_s = limit.left_s();
                            if predicted_s > left_s {
                                report
                                    .lock()
                                    .unwrap()
                                    .deferred
                                    .push((run.name.clone(), predicted_s));
                                on_event(&StudyEvent::Deferred {
                                    run,
                                    predicted_s,
                                    left_s,
                                });
                                continue;
                            }
                            Some(model_s)
                        }
                        _ => None,
                    };
                    let held = StudyLock::take_run(&dir).and_then(|lock| {
                        // Another process may have finished it since the plan was read.
                        let status = run_files::status(&dir, &run.scene)?;
                        Ok((lock, matches!(status, RunStatus::Finished(_))))
                    });
                    let _lock = match held {
                        Ok((lock, finished_elsewhere)) => {
                            if finished_elsewhere {
                                report.lock().unwrap().already_finished += 1;
                                shared.lock().unwrap().done += 1;
                                continue;
                            }
                            if let Some(pid) = lock.took_over {
                                on_event(&StudyEvent::Notice {
                                    run,
                                    message: format!(
                                        "took over its {} of process {pid}, which no longer runs",
                                        super::lock::RUN_LOCK
                                    ),
                                });
                            }
                            lock
                        }
                        Err(e) => {
                            let error = e.to_string();
                            report
                                .lock()
                                .unwrap()
                                .failed
                                .push((run.name.clone(), error.clone()));
                            on_event(&StudyEvent::Failed { run, error });
                            continue;
                        }
                    };
                    let started = Instant::now();
                    let mut resumed = false;
                    let result = pool.install(|| {
                        catch_unwind(AssertUnwindSafe(|| {
                            execute(
                                run,
                                &dir,
                                plan.spec.checkpoint_every_mm,
                                store,
                                halt,
                                &mut |ev| {
                                    if let Progress::Resumed(_) = ev {
                                        resumed = true;
                                    }
                                    progress(shared, slot, run, ev, on_event)
                                },
                            )
                        }))
                    });
                    let seconds = started.elapsed().as_secs_f64();
                    let result = match result {
                        Ok(r) => r.map_err(|e| e.to_string()),
                        Err(p) => Err(panic_message(p)),
                    };
                    let mut sh = shared.lock().unwrap();
                    let from = sh.slots[slot].as_ref().map_or(0.0, |s| s.2);
                    sh.slots[slot] = None;
                    let mut rep = report.lock().unwrap();
                    if resumed {
                        rep.resumed += 1;
                    }
                    match result {
                        Ok(Outcome::Finished(summary)) => {
                            if let (Some(model_s), false) = (model_s, resumed) {
                                sh.calibration.record(model_s, seconds);
                            }
                            sh.done += 1;
                            sh.finished_s += seconds;
                            sh.finished_work += (1.0 - from).max(1e-3);
                            rep.ran += 1;
                            let (done, eta) = (sh.done, sh.eta_s());
                            drop((sh, rep));
                            on_event(&StudyEvent::Finished {
                                run,
                                summary: &summary,
                                seconds,
                                done,
                                total,
                                eta_s: eta,
                            });
                        }
                        Ok(Outcome::Stopped(at_mm)) => {
                            rep.stopped += 1;
                            drop((sh, rep));
                            on_event(&StudyEvent::Stopped { run, at_mm });
                        }
                        Err(error) => {
                            rep.failed.push((run.name.clone(), error.clone()));
                            drop((sh, rep));
                            on_event(&StudyEvent::Failed { run, error });
                        }
                    }
                }
            });
        }
    });
    let mut report = report.into_inner().unwrap();
    (report.specimens_built, report.specimens_loaded) = store.counts();
    report.timed_out = out_of_time.load(Ordering::SeqCst);
    if !halt.load(Ordering::SeqCst) {
        release_specimens(plan, out, &store).map_err(|e| io_error(&out.join(specimens::DIR), e))?;
    }
    report.seconds = t0.elapsed().as_secs_f64();
    Ok(report)
}

/// (runs side by side, threads each) for `pending` runs on `cores` threads, at most
/// `runs_at_once` at once (0: one per thread): what a call runs with, and what `--plan`
/// estimates with.
pub fn share_threads(cores: usize, runs_at_once: usize, pending: usize) -> (usize, usize) {
    let at_once = match runs_at_once {
        0 => cores,
        n => n.min(cores),
    };
    let workers = at_once.min(pending).max(1);
    (workers, (cores / workers).max(1))
}

/// Deletes each stored specimen whose runs all have their results in `out` (from this
/// process or another), and the store once every run has. Whoever still builds or
/// mounts a specimen has an unfinished run of it, so nothing deleted is still wanted,
/// and the folder goes only when no process can be writing into it.
fn release_specimens(plan: &Plan, out: &Path, store: &SpecimenStore) -> std::io::Result<()> {
    // Per specimen: a run that mounts it, and whether all that do have finished.
    let mut served: std::collections::HashMap<String, (&PlannedRun, bool)> = Default::default();
    for run in &plan.runs {
        let finished = run_files::read_summary(&plan.run_dir(out, run)).is_some();
        served
            .entry(specimens::key(&run.spec.specimen))
            .or_insert((run, true))
            .1 &= finished;
    }
    if served.values().all(|s| s.1) {
        return store.clear();
    }
    for (run, _) in served.values().filter(|s| s.1) {
        store.remove(&run.spec.specimen)?;
    }
    Ok(())
}

fn progress(
    shared: &Mutex<Shared>,
    slot: usize,
    run: &PlannedRun,
    ev: Progress,
    on_event: &(dyn Fn(&StudyEvent) + Sync),
) {
    let mut sh = shared.lock().unwrap();
    match ev {
        Progress::Discarded(why) => {
            drop(sh);
            on_event(&StudyEvent::Notice {
                run,
                message: format!("its checkpoint is not used: {why}"),
            });
        }
        Progress::Resumed(at_mm) => {
            drop(sh);
            on_event(&StudyEvent::Started {
                run,
                resumed_at_mm: Some(at_mm),
            });
        }
        Progress::Fresh => {
            sh.slots[slot] = Some((run.name.clone(), 0.0, 0.0));
            drop(sh);
            on_event(&StudyEvent::Started {
                run,
                resumed_at_mm: None,
            });
        }
        Progress::Fraction(f) => {
            match &mut sh.slots[slot] {
                Some(s) => s.1 = f,
                None => sh.slots[slot] = Some((run.name.clone(), f, f)),
            }
            if sh.last_beat.elapsed().as_secs_f64() >= HEARTBEAT_S {
                sh.last_beat = Instant::now();
                let running = sh
                    .slots
                    .iter()
                    .flatten()
                    .map(|s| (s.0.clone(), s.1))
                    .collect();
                let (done, total, eta_s) = (sh.done, sh.total, sh.eta_s());
                drop(sh);
                on_event(&StudyEvent::Heartbeat {
                    done,
                    total,
                    running,
                    eta_s,
                });
            }
        }
    }
}

fn panic_message(p: Box<dyn std::any::Any + Send>) -> String {
    let what = p
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into());
    format!("the run panicked: {what}")
}
