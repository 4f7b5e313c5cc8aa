//! `shearbox study SPEC --out DIR`: a whole validation study (issue 5). Runs the sweep's
//! unfinished runs over the cores with a line per finished run and an ETA, then writes
//! the tables, figures and REPORT.md. Rerunning the same command continues a killed or
//! interrupted study; Ctrl-C checkpoints the runs in flight first.

use std::path::PathBuf;
use std::sync::atomic::Ordering;

use anyhow::{Context, Result, bail};
use clap::Args;
use shearbox::scene::Quality;
use shearbox::study::{Plan, RunnerOptions, StudyEvent, presets, report, run_files, run_plan};

#[derive(Args, Debug)]
pub struct StudyArgs {
    /// Embedded study (`shearbox study --list`) or a study TOML file.
    pub spec: Option<String>,
    /// Output folder: runs/<run>/ for every run, then the tables, figures and REPORT.md.
    /// Default: out/study-<name>.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// List the embedded studies and exit.
    #[arg(long)]
    pub list: bool,
    /// Override the study's quality: draft, standard or paper.
    #[arg(long)]
    pub quality: Option<String>,
    /// Print the runs and which are finished, and exit without running.
    #[arg(long)]
    pub plan: bool,
    /// Only rewrite the tables, figures and report from the finished runs.
    #[arg(long)]
    pub report_only: bool,
}

pub fn run(args: StudyArgs) -> Result<()> {
    if args.list {
        for name in presets::names() {
            let s = presets::preset(name).expect("listed study")?;
            outln!("{name}\t{} runs\t{}", s.run_count(), s.description);
        }
        return Ok(());
    }
    let Some(name) = &args.spec else {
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
    if args.plan {
        for run in &plan.runs {
            let done = run_files::read_summary(&plan.run_dir(&out, run)).is_some();
            outln!("{}\t{}", run.name, if done { "finished" } else { "to run" });
        }
        return Ok(());
    }
    std::fs::create_dir_all(&out).with_context(|| format!("cannot create {}", out.display()))?;
    let lock = shearbox::study::lock::StudyLock::take(&out)?;
    if let Some(pid) = lock.took_over {
        eprintln!("notice: took over the lock of process {pid}, which no longer runs");
    }
    // The study as it was run, beside its results (the scene of each run is in its folder).
    let text = toml::to_string(&plan.spec).context("cannot encode the study as TOML")?;
    shearbox::output::atomic_write(&out.join("study.toml"), text.as_bytes())?;
    let mut interrupted = false;
    if !args.report_only {
        let stop = shearbox::stop::flag();
        eprintln!(
            "study {} ({}): {} runs, {} quality → {}",
            plan.spec.name,
            file,
            plan.runs.len(),
            plan.spec.quality,
            out.display()
        );
        let opts = RunnerOptions {
            threads: rayon::current_num_threads(),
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
        if !rep.failed.is_empty() && !interrupted {
            write(&plan, &out)?;
            bail!(
                "{} run(s) failed (see above); the report covers the others",
                rep.failed.len()
            );
        }
    }
    write(&plan, &out)?;
    if interrupted {
        drop(lock); // exit skips destructors
        eprintln!(
            "interrupted: runs in flight were checkpointed; run the same command again to continue"
        );
        std::process::exit(130);
    }
    Ok(())
}

fn write(plan: &Plan, out: &std::path::Path) -> Result<()> {
    let r = report::write_report(plan, out)?;
    if let Some(e) = &r.figures_error {
        eprintln!("  no figures: {e}");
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
