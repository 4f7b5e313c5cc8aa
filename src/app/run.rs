//! `shearbox run SCENE --batch`: a direct shear test without a terminal interface, and
//! `shearbox resume DIR`. Results are written atomically; Ctrl-C writes a checkpoint and
//! the partial results before it exits.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result, bail};
use shearbox::folder_run::{Advance, Checkpoints, FolderRun, RunEnd};
use shearbox::labs::cost::{self, RunCost};
use shearbox::labs::direct_shear::{DirectShear, ShearSpec};
use shearbox::labs::limits;
use shearbox::run_folder;
use shearbox::scene::{Overrides, Quality, Scene};

use super::cli::{ResumeArgs, RunArgs};
use super::flags;
use super::progress::{Pace, Progress};
use super::run_outputs::Outputs;

/// A scene with the command line's overrides applied, and the lab spec it resolves to (the
/// one check of the scene, `Scene::resolve`).
pub fn load_scene(args: &RunArgs) -> Result<(Scene, ShearSpec)> {
    let mut scene = Scene::load(&args.scene)?;
    let as_loaded = scene.clone();
    for s in &args.set {
        let (path, value) = s.split_once('=').with_context(|| {
            format!("--set {s}: must be PATH=VALUE, e.g. test.normal_stress_mpa=2")
        })?;
        scene.set(path.trim(), value)?;
    }
    // The common cases of --set, with their own names in the messages.
    for (flag, path, value) in [
        ("--profile", "joint.profile", &args.profile),
        ("--method", "joint.method", &args.method),
    ] {
        if let Some(v) = value {
            scene.set_from(&format!("{flag} {v}"), path, v)?;
        }
    }
    let quality = match &args.quality {
        None => None,
        Some(q) => Some(
            Quality::parse(q)
                .with_context(|| format!("--quality {q}: must be draft, standard or paper"))?,
        ),
    };
    // The flags are checked against the schema's ranges here only so the message names
    // the flag; the scene's own check follows.
    flags::opt(
        "--normal-stress",
        args.normal_stress,
        limits::NORMAL_STRESS_MPA,
    )?;
    flags::opt("--max-shear-mm", args.max_shear_mm, limits::MAX_SHEAR_MM)?;
    flags::opt(
        "--checkpoint-every",
        args.checkpoint_every,
        limits::CHECKPOINT_EVERY_MM,
    )?;
    flags::opt("--vtk-every", args.vtk_every, limits::FRAME_EVERY_MM)?;
    scene.apply(&Overrides {
        normal_stress_mpa: args.normal_stress,
        max_shear_mm: args.max_shear_mm,
        seed: args.seed,
        quality,
        figures: if args.no_figures {
            Some(false)
        } else {
            args.figures.then_some(true)
        },
        animation: args.animation.then_some(true),
        checkpoint_every_mm: args.checkpoint_every,
        vtk_every_mm: args.vtk_every,
    });
    let spec = scene.resolve(&args.scene)?;
    // A description written for the file's own σn, profile or method would mislabel the
    // run once a flag changed one of them: it then says what runs.
    let what = |s: &Scene| {
        (
            s.test.normal_stress_mpa,
            s.test.loading,
            s.joint.profile.clone(),
            s.joint.method,
        )
    };
    if what(&scene) != what(&as_loaded) {
        scene.description = shearbox::scene::presets::caption(&scene);
    }
    Ok((scene, spec))
}

pub fn out_dir(args: &RunArgs, scene: &Scene) -> PathBuf {
    args.out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(&scene.name))
}

/// `eprintln!` unless `--quiet`.
macro_rules! say {
    ($quiet:expr, $($t:tt)*) => {
        if !$quiet {
            eprintln!($($t)*);
        }
    };
}

pub fn batch(args: RunArgs) -> Result<()> {
    let quiet = args.quiet;
    let (scene, spec) = load_scene(&args)?;
    let dir = out_dir(&args, &scene);
    run_folder::claim(&dir, &scene.run_toml()?, args.replace)?;
    say!(
        quiet,
        "{}: {} — {} quality, seed {}, σn = {} MPa, up to {} mm of shear → {}",
        scene.name,
        scene.description,
        scene.quality.name(),
        scene.seed,
        spec.normal_stress_mpa,
        spec.max_shear_mm,
        dir.display()
    );
    let inertial = spec.inertial_number();
    if inertial >= shearbox::labs::direct_shear::DYNAMIC_INERTIAL_NUMBER {
        eprintln!(
            "warning: inertial number {inertial:.2e}: this shear velocity is too fast for a quasi-static test; the summary will say so"
        );
    }
    // Before any work: what the run will cost, from a rate measured here and now.
    let estimate = RunCost::estimate(&spec);
    let rate = cost::packing_rate(200);
    if rate.is_none() {
        super::signals::exit_if_interrupted(
            "the cost estimate, before the genesis",
            "nothing was run; run the same command again",
        );
    }
    say!(quiet, "  estimate: {}", estimate.describe(rate));
    let t0 = Instant::now();
    let test = DirectShear::prepare(spec);
    if test.is_err() {
        super::signals::exit_if_interrupted(
            "the genesis",
            "the specimen was not finished, so there is no state to keep; run the same command again",
        );
    }
    let test = test?;
    for (k, g) in test.genesis.iter().enumerate() {
        say!(
            quiet,
            "  genesis of block {k}: {} particles, porosity {:.3}, {} bonds",
            g.particles,
            g.porosity,
            g.parallel_bonds + g.contact_bonds
        );
        for ph in &g.phases {
            say!(quiet, "    {ph}");
        }
    }
    say!(
        quiet,
        "  specimen ready in {:.0} s: {} particles, Δt = {:.3e} s",
        t0.elapsed().as_secs_f64(),
        test.sim.particles.len(),
        test.sim.dt
    );
    drive(test, &scene, &dir, quiet)
}

pub fn resume(args: ResumeArgs) -> Result<()> {
    let quiet = args.quiet;
    let dir = args.dir;
    // The checkpoint first: it is checked against the scene.toml and the results beside it.
    let (test, notice) = run_folder::read_checkpoint(&dir)?;
    if let Some(n) = notice {
        eprintln!("notice: {n}");
    }
    let scene_path = dir.join("scene.toml");
    let text = std::fs::read_to_string(&scene_path)
        .with_context(|| format!("cannot read {}", scene_path.display()))?;
    let scene = Scene::parse(&text, &scene_path.display().to_string())?;
    say!(
        quiet,
        "{}: resuming at {:.3} mm of shear, step {}",
        scene.name,
        test.shear_disp_mm(),
        test.sim.steps
    );
    drive(test, &scene, &dir, quiet)
}

/// A checkpoint file read and checked (format, checksum, every array and range), of
/// whichever run: the workbench reads one for a past run's picture.
pub fn read_checkpoint(path: &Path) -> Result<DirectShear> {
    Ok(run_folder::read_checkpoint_file(path, None)?.0)
}

/// Steps the test to the end (`ShearRun`: checkpoints, frames and results as the scene
/// asks), printing progress; Ctrl-C leaves a checkpoint and the results so far.
fn drive(test: DirectShear, scene: &Scene, dir: &Path, quiet: bool) -> Result<()> {
    let mut outputs = Outputs::new(scene, dir);
    outputs.pick_up(&test)?;
    let mut progress = Progress::new(quiet);
    let mut pace = Pace::new(test.sim.steps);
    // The model re-based on the built specimen (its particles and its time step).
    let cost = RunCost::with_timestep(&test.spec, test.sim.particles.len(), test.sim.dt);
    let every_ckpt = scene.output.checkpoint_every_mm;
    let mut run = FolderRun::new(test, outputs, dir, Checkpoints::by_shear(every_ckpt, true));
    let mut unsaved = None;
    let end = run.run(200, &mut |test, step| {
        let entered = matches!(step, Advance::Going { entered: true, .. });
        // A run that cannot save its state should not go on as if it could.
        if let Advance::Going {
            saved: Some(Err(why)),
            ..
        } = step
        {
            unsaved = Some(why.clone());
            return false;
        }
        let rate = pace.rate(test.sim.steps, true);
        if progress.due(entered) {
            show_progress(&mut progress, test, &cost, rate);
        }
        !shearbox::stop::requested()
    });
    progress.finish();
    let test = &run.test;
    match end {
        RunEnd::Finished(written) => {
            print_figures(&written.map_err(anyhow::Error::msg)?);
        }
        RunEnd::Failed { why, written } => {
            // A NaN or a refused step: what was measured before it is kept.
            print_figures(&written.map_err(anyhow::Error::msg)?);
            bail!(
                "{why}: the run stopped at {:.3} mm of shear (step {}); results so far are in {}",
                test.shear_disp_mm().max(0.0),
                test.sim.steps,
                dir.display()
            );
        }
        RunEnd::Stopped(saved) => {
            if let Some(why) = unsaved {
                bail!(
                    "the periodic checkpoint could not be written ({why}); the run stopped at {:.3} mm of shear",
                    test.shear_disp_mm().max(0.0)
                );
            }
            let ck = saved.map_err(anyhow::Error::msg)?;
            eprintln!(
                "interrupted: checkpoint {} and partial results written; continue with `shearbox resume {}`",
                ck.display(),
                dir.display()
            );
            std::process::exit(130);
        }
    }
    let s = test.summary();
    for w in &s.warnings {
        eprintln!("warning: {w}");
    }
    let hold = s.normal_stress_hold.map_or(String::new(), |h| {
        format!(
            ", σn off its target by {:.2}% rms ({:.1}% at most over 0.3 mm)",
            h.rms_percent, h.filtered_max_percent
        )
    });
    outln!(
        "peak τ {:.3} MPa at {:.3} mm, peak dilation {:.2}°, residual {:.3} MPa, cracks {} tensile / {} shear{hold}, {} particles, {:.0} s → {}",
        s.peak_shear_stress_mpa,
        s.shear_disp_at_peak_mm,
        s.peak_dilation_deg,
        s.residual_shear_stress_mpa,
        s.cracks_tensile,
        s.cracks_shear,
        s.particles,
        s.wall_seconds,
        dir.display()
    );
    Ok(())
}

/// The progress line: where the test stands and, at the rate just measured, each phase's
/// own remaining steps (the shear's exactly, the consolidation's by its model,
/// `labs::cost`).
fn show_progress(progress: &mut Progress, test: &DirectShear, cost: &RunCost, rate: f64) {
    let eta = if rate > 0.0 {
        cost::remaining_steps(test, cost) / rate
    } else {
        f64::NAN
    };
    let r = test.history.last().copied().unwrap_or_default();
    let text = format!(
        "{:?}  shear {:.3} mm  τ {:.3} MPa  σn {:.3} MPa  dn {:+.4} mm  cracks {} T / {} S  {:.0} steps/s  ETA {}",
        test.phase,
        r.shear_disp_mm,
        r.shear_stress_mpa,
        test.normal_stress_mpa(),
        r.normal_disp_mm,
        r.cracks_tensile,
        r.cracks_shear,
        rate,
        if eta.is_finite() {
            cost::duration(eta)
        } else {
            "—".into()
        }
    );
    progress.update(test.progress(), &text);
}

fn print_figures(files: &[String]) {
    if !files.is_empty() {
        eprintln!("  figures: {}", files.join(", "));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(set: &[&str]) -> RunArgs {
        RunArgs {
            scene: "planar-genesis".into(),
            batch: true,
            out: None,
            normal_stress: None,
            max_shear_mm: None,
            seed: None,
            quality: None,
            figures: false,
            no_figures: false,
            animation: false,
            checkpoint_every: None,
            vtk_every: None,
            profile: None,
            method: None,
            set: set.iter().map(|s| s.to_string()).collect(),
            replace: false,
            quiet: false,
        }
    }

    #[test]
    fn set_reaches_the_scene_and_the_flags_win_over_it() {
        let mut a = args(&[
            "test.shear_velocity_m_s=0.05",
            "joint.profile=jrc8-10",
            "seed=9",
        ]);
        a.seed = Some(4);
        let (scene, spec) = load_scene(&a).unwrap();
        assert_eq!(spec.shear_velocity_m_s, 0.05);
        assert_eq!(scene.joint.profile, "jrc8-10");
        assert_eq!(scene.seed, 4, "--seed is applied after --set");
    }

    #[test]
    fn the_vtk_interval_reaches_the_scene_and_a_negative_one_names_the_flag() {
        let mut a = args(&[]);
        a.vtk_every = Some(0.25);
        assert_eq!(load_scene(&a).unwrap().0.output.vtk_every_mm, 0.25);
        a.vtk_every = Some(-1.0);
        let e = load_scene(&a).unwrap_err().to_string();
        assert!(
            e.contains("--vtk-every -1") && e.contains("[0, ∞) mm"),
            "{e}"
        );
    }

    #[test]
    fn a_bad_set_names_the_field_and_what_is_allowed() {
        let e = load_scene(&args(&["test.normal_stress_mpa=-2"]))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("test.normal_stress_mpa") && e.contains("(0, 200] MPa"),
            "{e}"
        );
        let e = load_scene(&args(&["test.normal_stres=2"]))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("no such field") && e.contains("test.normal_stress_mpa"),
            "{e}"
        );
        let e = load_scene(&args(&["test.normal_stress_mpa"]))
            .unwrap_err()
            .to_string();
        assert!(e.contains("PATH=VALUE"), "{e}");
    }
}
