//! `shearbox study SPEC --out DIR`: a whole validation study (issue 5). Runs the sweep's
//! unfinished runs over the cores with a line per finished run and an ETA, then writes
//! the tables, figures and REPORT.md. Rerunning the same command continues a killed or
//! interrupted study; Ctrl-C checkpoints the runs in flight first.
//!
//! On a cluster (issue 17; docs/studies/cluster.md): `--list` prints one command per run,
//! `--shard I/N` runs one part of the plan without the report, and `--merge DIR…` gathers
//! the parts' runs and writes the report as a run in one go does.

use std::path::{Path, PathBuf};
use std::sync::atomic::Ordering;
use std::time::Duration;

use anyhow::{Context, Result, bail};
use clap::Args;
use shearbox::scene::Quality;
use shearbox::study::lock::StudyLock;
use shearbox::study::shard::{self, Shard};
use shearbox::study::time_limit::TimeLimit;
use shearbox::study::{
    Plan, RunnerOptions, StudyEvent, merge, presets, report, run_files, run_plan,
};

#[derive(Args, Debug)]
pub struct StudyArgs {
    /// Embedded study (`shearbox study --list`) or a study TOML file.
    pub spec: Option<String>,
    /// Output folder: runs/<run>/ for every run, then the tables, figures and REPORT.md.
    /// Default: out/study-<name>.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Without a study: list the embedded studies. With one: print one shell command per
    /// run, in plan order (run k of n is `--shard k/n`), for a job array, GNU parallel or
    /// xargs; each writes its run's folder under --out.
    #[arg(long, conflicts_with_all = ["plan", "report_only", "shard", "merge"])]
    pub list: bool,
    /// Override the study's quality: draft, standard or paper.
    #[arg(long)]
    pub quality: Option<String>,
    /// Print the runs (of the part, with --shard) and which are finished, and exit.
    #[arg(long)]
    pub plan: bool,
    /// Only rewrite the tables, figures and report from the finished runs.
    #[arg(long)]
    pub report_only: bool,
    /// Run only part I of N (1 ≤ I ≤ N): the I-th of N contiguous blocks of the plan, into
    /// --out, without the report. Parts may share a folder or each have their own.
    #[arg(long, value_name = "I/N", value_parser = Shard::parse,
          conflicts_with_all = ["report_only", "merge"])]
    pub shard: Option<Shard>,
    /// Gather the finished runs of these study folders (the --out of each part) into
    /// --out, then write the tables, figures and REPORT.md from them.
    #[arg(long, value_name = "DIR", num_args = 1.., conflicts_with_all = ["report_only", "plan"])]
    pub merge: Vec<PathBuf>,
    /// Stop this long after the start (2h30m, 90min, 45s): the runs in flight write their
    /// checkpoints and stop, as on Ctrl-C, the report covers the finished runs, and the
    /// study exits with status 75; the same command continues it. For a job with a
    /// wall-time limit (docs/studies/cluster.md, "Time limits").
    #[arg(long, value_name = "DURATION", value_parser = parse_time_limit,
          conflicts_with_all = ["list", "plan", "report_only", "merge"])]
    pub time_limit: Option<Duration>,
    /// With --time-limit: start a run from scratch only if it is predicted to end within
    /// the time left (the cost model, 1.25× until a run of this call has finished, then
    /// scaled by what the finished runs took); a later run in plan order that fits goes
    /// instead. For machines whose checkpoints do not outlive the job.
    #[arg(long, requires = "time_limit")]
    pub only_what_fits: bool,
    /// Runs side by side (default: one per thread): each shares the threads, so fewer at
    /// once finish each sooner, as a time limit may need (1: one run on every thread).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..=1024),
          conflicts_with_all = ["list", "report_only", "merge"])]
    pub runs_at_once: Option<u16>,
}

/// The exit status of a study that stopped at its time limit or left runs for later.
pub const EXIT_RUNS_LEFT: i32 = 75;

/// The longest limit taken: a year is past any job's wall time, and what is added to
/// the clock stays far from its overflow.
const LONGEST_TIME_LIMIT: Duration = Duration::from_secs(366 * 24 * 3600);

fn parse_time_limit(text: &str) -> Result<Duration, String> {
    let d = humantime::parse_duration(text.trim()).map_err(|e| {
        format!("{e}; write a duration such as 2h30m, 90min or 45s, from 0 to 366 days")
    })?;
    if d > LONGEST_TIME_LIMIT {
        return Err("must lie in [0, 366 days]".into());
    }
    Ok(d)
}

pub fn run(args: StudyArgs) -> Result<()> {
    let Some(name) = &args.spec else {
        if args.list {
            for name in presets::names() {
                let s = presets::preset(name).expect("listed study")?;
                outln!("{name}\t{} runs\t{}", s.run_count(), s.description);
            }
            return Ok(());
        }
        bail!("give a study (an embedded name or a TOML file), or --list to see the embedded ones");
    };
    let (mut spec, file) = presets::load(name)?;
    if let Some(q) = &args.quality {
        if Quality::parse(q).is_none() {
            bail!("--quality {q}: must be draft, standard or paper");
        }
        spec.quality = q.clone();
    }
    let plan = Plan::new(spec, &file)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(format!("study-{}", plan.spec.name)));
    if args.list {
        return list_commands(&plan, name, &out);
    }
    if args.plan {
        let part = args
            .shard
            .map_or(0..plan.runs.len(), |s| s.runs(plan.runs.len()));
        return print_plan(&plan, &plan.runs[part], &out, args.runs_at_once);
    }
    std::fs::create_dir_all(&out).with_context(|| format!("cannot create {}", out.display()))?;
    // The parts of a study share its folder: each holds the runs it runs instead
    // (`runner`), and the report is the merge's.
    let lock = match args.shard {
        Some(_) => None,
        None => Some(StudyLock::take(&out)?),
    };
    if let Some(pid) = lock.as_ref().and_then(|l| l.took_over) {
        eprintln!("notice: took over the lock of process {pid}, which no longer runs");
    }
    if !args.merge.is_empty() {
        return merged(&plan, name, &args.merge, &out);
    }
    write_study_file(&plan, &out)?;
    let mut interrupted = false;
    // (runs not finished, the limit reached, runs deferred) of a study cut by its limit.
    let mut runs_left = None;
    if !args.report_only {
        let stop = shearbox::stop::flag();
        let part = match args.shard {
            Some(s) => {
                let r = s.runs(plan.runs.len());
                match r.len() {
                    0 => format!("part {s}: no run of "),
                    _ => format!("part {s}: runs {}–{} of ", r.start + 1, r.end),
                }
            }
            None => String::new(),
        };
        eprintln!(
            "study {} ({}): {part}{} runs, {} quality → {}",
            plan.spec.name,
            file,
            plan.runs.len(),
            plan.spec.quality,
            out.display()
        );
        let opts = RunnerOptions {
            threads: rayon::current_num_threads(),
            shard: args.shard,
            time_limit: args
                .time_limit
                .map(|d| TimeLimit::after(d, args.only_what_fits)),
            runs_at_once: args.runs_at_once.map_or(0, usize::from),
        };
        let rep = run_plan(&plan, &out, &opts, stop, &print_event)?;
        eprintln!(
            "ran {} run(s) ({} from a checkpoint) on {} specimen(s) built and {} read back, {} already finished, {} failed, {} stopped, in {}",
            rep.ran,
            rep.resumed,
            rep.specimens_built,
            rep.specimens_loaded,
            rep.already_finished,
            rep.failed.len(),
            rep.stopped,
            duration(rep.seconds)
        );
        for (run, why) in &rep.failed {
            eprintln!("  failed: {run}: {why}");
        }
        for (run, why) in &rep.reran {
            eprintln!("  run again: {run}: {why}");
        }
        interrupted = stop.load(Ordering::SeqCst);
        let left = rep.total - rep.already_finished - rep.ran - rep.failed.len();
        if !interrupted && left > 0 && (rep.timed_out || !rep.deferred.is_empty()) {
            runs_left = Some(left_for_later(left, &rep));
        }
        if let Some(s) = args.shard {
            if !rep.failed.is_empty() && !interrupted {
                bail!(
                    "{} run(s) of part {s} failed (see above); the same command runs them again",
                    rep.failed.len()
                );
            }
            if !interrupted && runs_left.is_none() {
                outln!(
                    "part {s}: {} of its {} run(s) finished in {}; once every part has: shearbox study {} --merge DIR… --out DIR",
                    rep.ran + rep.already_finished,
                    rep.total,
                    out.display(),
                    shard::shell_word(name)
                );
            }
        } else if !rep.failed.is_empty() && !interrupted {
            write(&plan, &out)?;
            bail!(
                "{} run(s) failed (see above); the report covers the others",
                rep.failed.len()
            );
        }
    }
    if args.shard.is_none() {
        write(&plan, &out)?;
    }
    if interrupted {
        drop(lock); // exit skips destructors
        eprintln!(
            "interrupted: runs in flight were checkpointed; run the same command again to continue"
        );
        std::process::exit(130);
    }
    if let Some(message) = runs_left {
        drop(lock);
        eprintln!("{message}; run the same command again to continue");
        std::process::exit(EXIT_RUNS_LEFT);
    }
    Ok(())
}

/// `--plan`: each run, finished or to run (in the order the runs will start) with the
/// cost model's wall time on this machine (docs/cost.md), and the whole: what a call would run, and about how long it
/// takes with the threads shared as the runner shares them (`--runs-at-once`).
fn print_plan(
    plan: &Plan,
    runs: &[shearbox::study::PlannedRun],
    out: &Path,
    runs_at_once: Option<u16>,
) -> Result<()> {
    use shearbox::study::specimens::{self, SpecimenStore};
    let to_run: Vec<bool> = runs
        .iter()
        .map(|r| run_files::read_summary(&plan.run_dir(out, r)).is_none())
        .collect();
    let pending = to_run.iter().filter(|t| **t).count();
    let (workers, threads) = shearbox::study::runner::share_threads(
        rayon::current_num_threads(),
        runs_at_once.map_or(0, usize::from),
        pending,
    );
    // The packing's rate on one run's threads, measured now (a second or so).
    let rate = match pending {
        0 => None,
        _ => rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .ok()
            .and_then(|pool| pool.install(|| shearbox::labs::cost::packing_rate(1000))),
    };
    let store = SpecimenStore::new(out);
    let mut built = std::collections::HashSet::new();
    let mut total_s = 0.0;
    // The finished runs in the plan's order, then the others in the order they will start.
    let (finished, todo): (Vec<_>, Vec<_>) = runs.iter().zip(to_run).partition(|(_, t)| !t);
    for (run, _) in finished {
        outln!("{}\tfinished", run.name);
    }
    let todo = todo.into_iter().map(|(r, _)| r).collect();
    for run in shearbox::study::runner::run_order(plan, todo, workers) {
        // The first run of a specimen builds it, the others mount it.
        let first = built.insert(specimens::key(&run.spec.specimen));
        let ready = !first || store.is_ready(&run.spec.specimen);
        match rate {
            Some(rate) => {
                let s = shearbox::study::time_limit::model_seconds(&run.spec, rate, ready);
                total_s += s;
                outln!("{}\tto run\tabout {}", run.name, duration(s));
            }
            None => outln!("{}\tto run", run.name),
        }
    }
    match rate {
        Some(rate) if pending > 0 => outln!(
            "# {pending} of {} runs to run, {workers} at once on {threads} thread(s) each: about {} on this machine (the cost model at {:.1} M particle-steps/s measured now; docs/cost.md)",
            runs.len(),
            duration(total_s / workers as f64),
            rate / 1e6
        ),
        _ => outln!("# {} of {} runs finished", runs.len() - pending, runs.len()),
    }
    Ok(())
}

/// Why runs are left after a call with a time limit, and how many.
fn left_for_later(left: usize, rep: &shearbox::study::RunReport) -> String {
    let mut why = Vec::new();
    if rep.stopped > 0 {
        why.push(format!(
            "{} stopped at the time limit (checkpointed)",
            rep.stopped
        ));
    }
    if !rep.deferred.is_empty() {
        why.push(format!(
            "{} not started: predicted not to finish in the time left",
            rep.deferred.len()
        ));
    }
    let rest = left.saturating_sub(rep.stopped + rep.deferred.len());
    if rest > 0 {
        why.push(format!("{rest} not reached before the time limit"));
    }
    format!("{left} run(s) left: {}", why.join("; "))
}

/// The study as it was run, beside its results (the scene of each run is in its folder).
fn write_study_file(plan: &Plan, out: &Path) -> Result<()> {
    let text = toml::to_string(&plan.spec).context("cannot encode the study as TOML")?;
    shearbox::output::atomic_write(&out.join("study.toml"), text.as_bytes())?;
    Ok(())
}

/// `study SPEC --list`: run k of n as `--shard k/n`, with absolute paths and this very
/// executable, so a line runs the same from any folder or node that sees them.
fn list_commands(plan: &Plan, name: &str, out: &Path) -> Result<()> {
    let exe = std::env::current_exe().map_or("shearbox".into(), |p| p.display().to_string());
    let spec = match presets::preset(name) {
        Some(_) => name.to_string(),
        None => std::path::absolute(name)?.display().to_string(),
    };
    let out = std::path::absolute(out)?.display().to_string();
    for line in shard::commands(&exe, &spec, &plan.spec.quality, &out, plan.runs.len()) {
        outln!("{line}");
    }
    Ok(())
}

/// `--merge`: the parts' runs into `out`, then the report as after a run in one go.
fn merged(plan: &Plan, name: &str, sources: &[PathBuf], out: &Path) -> Result<()> {
    let m = merge::merge(plan, sources, out)?;
    write_study_file(plan, out)?;
    for (dir, why) in &m.passed_over {
        eprintln!("  not taken: {}: {why}", dir.display());
    }
    eprintln!(
        "merged {} run(s) into {} ({} there already); {} of {} runs finished",
        m.copied.len(),
        out.display(),
        m.kept,
        m.copied.len() + m.kept,
        plan.runs.len()
    );
    write(plan, out)?;
    if !m.missing.is_empty() {
        let first: Vec<&str> = m.missing.iter().take(6).map(String::as_str).collect();
        let more = m.missing.len() - first.len();
        bail!(
            "{} run(s) are finished in none of the folders: {}{}; the report covers the others. Run the parts that hold them again (`shearbox study {} --plan --shard I/N` lists a part's runs), then merge again",
            m.missing.len(),
            first.join(", "),
            if more > 0 {
                format!(" and {more} more")
            } else {
                String::new()
            },
            shard::shell_word(name)
        );
    }
    Ok(())
}

fn write(plan: &Plan, out: &std::path::Path) -> Result<()> {
    let r = report::write_report(plan, out)?;
    if let Some(e) = &r.figures_error {
        eprintln!("  no figures: {e}");
    }
    if !plan.spec.variants.is_empty() {
        for v in &r.frontier {
            let pct = |x: Option<f64>| x.map_or("—".into(), |x| format!("{:+.1}%", 100.0 * x));
            outln!(
                "  {}: {} cases, {} a test{}, peak {}, dilation {}",
                v.variant,
                v.cases,
                v.seconds_at_rate.map_or("—".into(), |s| format!(
                    "{:.1} G particle-steps, {:.1} min",
                    v.particle_steps_per_test / 1e9,
                    s / 60.0
                )),
                v.speedup.map_or(String::new(), |s| format!(
                    " ({s:.2}× less work than the reference's)"
                )),
                pct(v.peak_error),
                v.peak_dilation_error_deg
                    .map_or("—".into(), |x| format!("{x:+.2}°")),
            );
        }
        outln!(
            "{} of {} runs finished; {} variants against the reference → {}",
            r.rows.len(),
            plan.runs.len(),
            r.frontier.len(),
            out.join(report::REPORT).display()
        );
        return Ok(());
    }
    let judged: Vec<_> = r
        .findings
        .iter()
        .filter(|f| f.verdict != shearbox::study::findings::Verdict::NotJudged)
        .collect();
    let agree = judged
        .iter()
        .filter(|f| f.verdict == shearbox::study::findings::Verdict::Agrees)
        .count();
    outln!(
        "{} of {} runs finished; {agree} of {} judged findings agree with the study → {}",
        r.rows.len(),
        plan.runs.len(),
        judged.len(),
        out.join(report::REPORT).display()
    );
    Ok(())
}

fn duration(s: f64) -> String {
    if !s.is_finite() {
        return "—".into();
    }
    let s = s.round() as u64;
    match s {
        0..60 => format!("{s} s"),
        60..3600 => format!("{} min {:02} s", s / 60, s % 60),
        _ => format!("{} h {:02} min", s / 3600, s % 3600 / 60),
    }
}

fn print_event(ev: &StudyEvent) {
    match ev {
        StudyEvent::Planned {
            total,
            finished,
            workers,
            threads_per_run,
        } => eprintln!(
            "  {finished} of {total} runs already finished; {} to run on {workers} worker(s) of {threads_per_run} thread(s)",
            total - finished
        ),
        StudyEvent::Started { run, resumed_at_mm } => match resumed_at_mm {
            Some(u) => eprintln!("  start {} (from its checkpoint at {u:.3} mm)", run.name),
            None => eprintln!("  start {}", run.name),
        },
        StudyEvent::Finished {
            run,
            summary: s,
            seconds,
            done,
            total,
            eta_s,
        } => eprintln!(
            "[{done:>w$}/{total}] {}: peak τ {:.3} MPa at {:.2} mm, dilation {:.1}°, residual {:.3} MPa, cracks {} T / {} S, {} — ETA {}",
            run.name,
            s.peak_shear_stress_mpa,
            s.shear_disp_at_peak_mm,
            s.peak_dilation_deg,
            s.residual_shear_stress_mpa,
            s.cracks_tensile,
            s.cracks_shear,
            duration(*seconds),
            if done == total {
                "done".to_string()
            } else {
                eta_s.map_or("—".into(), duration)
            },
            w = total.to_string().len()
        ),
        StudyEvent::Failed { run, error } => eprintln!("  FAILED {}: {error}", run.name),
        StudyEvent::Notice { run, message } => eprintln!("  notice: {}: {message}", run.name),
        StudyEvent::Deferred {
            run,
            predicted_s,
            left_s,
        } => eprintln!(
            "  not started {}: predicted {}, {} left of the time limit",
            run.name,
            duration(*predicted_s),
            duration(*left_s)
        ),
        StudyEvent::Stopped { run, at_mm } => {
            eprintln!(
                "  stopped {} at {at_mm:.3} mm (checkpoint written)",
                run.name
            )
        }
        StudyEvent::Heartbeat {
            done,
            total,
            running,
            eta_s,
        } => eprintln!(
            "  … {done}/{total} finished; running {}; ETA {}",
            running
                .iter()
                .map(|(n, f)| format!("{n} {:.0}%", 100.0 * f))
                .collect::<Vec<_>>()
                .join(", "),
            eta_s.map_or("—".into(), duration)
        ),
    }
}

#[cfg(test)]
mod tests {
    use clap::Args;

    #[test]
    fn the_help_states_the_margin_the_runner_applies_to_its_first_runs() {
        // It once said 1.5× while the runner applied 1.25×.
        let cmd = super::StudyArgs::augment_args(clap::Command::new("study"));
        let help = cmd.clone().render_long_help().to_string();
        let margin = format!("{}×", shearbox::study::time_limit::FIRST_MARGIN);
        assert!(help.contains(&margin), "no {margin} in {help}");
    }
}
