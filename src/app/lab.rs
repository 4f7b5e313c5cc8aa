//! `shearbox lab …` and `shearbox calibrate`: batch laboratory tests writing their curve
//! (CSV) and a summary (JSON).

use std::time::Instant;

use anyhow::{Context, Result};
use shearbox::labs::calibrate::{self, CalibrationTargets, MacroProperties};
use shearbox::labs::common::SampleSpec;
use shearbox::labs::{Progress, biaxial, brazilian, uniaxial};
use shearbox::output;

use super::cli::{CalibrateArgs, LabArgs};
use shearbox::labs::lab::{LabKind, LabOutcome, LabSpec};

/// Prints a progress line at most every two seconds.
pub struct Printer {
    last: Instant,
}

impl Printer {
    pub fn new() -> Self {
        Printer {
            last: Instant::now(),
        }
    }

    pub fn show(&mut self, p: &Progress) -> bool {
        if self.last.elapsed().as_secs_f64() >= 2.0 {
            eprintln!(
                "  {:>5.1}%  {}  step {}  cracks {} tensile, {} shear",
                100.0 * p.fraction,
                p.phase,
                p.step,
                p.cracks_tensile,
                p.cracks_shear
            );
            self.last = Instant::now();
        }
        true
    }
}

fn sample(args: &LabArgs, default_w: f64, default_h: f64) -> SampleSpec {
    SampleSpec {
        width_mm: args.width_mm.unwrap_or(default_w),
        height_mm: args.height_mm.unwrap_or(default_h),
        dmin_mm: args.dmin_mm.unwrap_or(0.28),
        dmax_mm: args.dmax_mm.unwrap_or(0.42),
        porosity: 0.16,
        seed: args.seed,
    }
}

pub fn run(args: LabArgs) -> Result<()> {
    let material = shearbox::assets::material(&args.material)?;
    let mut printer = Printer::new();
    let mut obs = |_: &shearbox::Simulation, p: &Progress| printer.show(p);
    let spec = match args.test {
        LabKind::Uniaxial => {
            let mut spec = uniaxial::UniaxialSpec::study(material, args.seed);
            spec.sample = sample(&args, 42.0, 84.0);
            LabSpec::Uniaxial(spec)
        }
        LabKind::Brazilian => {
            let mut spec = brazilian::BrazilianSpec::standard(material, args.seed);
            if let Some(d) = args.width_mm {
                spec.diameter_mm = d;
            }
            spec.dmin_mm = args.dmin_mm.unwrap_or(spec.dmin_mm);
            spec.dmax_mm = args.dmax_mm.unwrap_or(spec.dmax_mm);
            LabSpec::Brazilian(spec)
        }
        LabKind::Biaxial => {
            let mut base = uniaxial::UniaxialSpec::study(material, args.seed);
            base.sample = sample(&args, 42.0, 84.0);
            LabSpec::Biaxial(biaxial::BiaxialSpec {
                base,
                confining_stress_mpa: args.confining_mpa,
            })
        }
    };
    // The folder (spec, curve, summary) is written as the test ends.
    let outcome = run_resumable(&spec, &args.out, &mut obs)?;
    match &outcome {
        LabOutcome::Uniaxial(r) => outln!(
            "UCS {:.2} MPa, E {:.3} GPa, ν {:.3}; cracks {} tensile, {} shear; {} particles, {:.0} s",
            r.ucs_mpa,
            r.youngs_modulus_gpa,
            r.poisson_ratio,
            r.cracks_tensile,
            r.cracks_shear,
            r.particles,
            r.wall_seconds
        ),
        LabOutcome::Brazilian(r) => outln!(
            "σt {:.3} MPa (peak load {:.2} kN/m); cracks {} tensile, {} shear; {:.0} s",
            r.tensile_strength_mpa,
            r.peak_load_kn_per_m,
            r.cracks_tensile,
            r.cracks_shear,
            r.wall_seconds
        ),
        LabOutcome::Biaxial(r) => outln!(
            "σ1 peak {:.2} MPa at σ3 = {} MPa; cracks {} tensile, {} shear; {:.0} s",
            r.peak_axial_stress_mpa,
            r.confining_stress_mpa,
            r.cracks_tensile,
            r.cracks_shear,
            r.wall_seconds
        ),
    }
    outln!("wrote {}", args.out.display());
    Ok(())
}

/// Runs a lab test in `dir` (`lab_folder::run_in_folder`): continued from an earlier run's
/// checkpoint of the same spec, checkpointed every five minutes; a stop (Ctrl-C, SIGTERM)
/// writes the checkpoint and exits 130. A checkpoint of another spec is refused, never
/// continued into the wrong folder.
fn run_resumable(
    spec: &LabSpec,
    dir: &std::path::Path,
    obs: &mut dyn shearbox::labs::Observer,
) -> Result<LabOutcome> {
    use super::lab_folder::{FolderRunEnd, LabHooks, run_in_folder};
    use shearbox::labs::lab::{Lab, LabTest};
    struct Batch<'a>(&'a mut dyn shearbox::labs::Observer);
    impl LabHooks for Batch<'_> {
        fn resumed(&mut self, _: &LabTest, from: &std::path::Path) {
            eprintln!("continuing from {}", from.display());
        }
        fn record(&mut self, test: &LabTest) -> bool {
            self.0.progress(test.simulation(), &test.progress());
            !shearbox::stop::requested()
        }
    }
    match run_in_folder(spec, dir, &mut Batch(obs)).map_err(anyhow::Error::msg)? {
        FolderRunEnd::Finished(outcome) => Ok(outcome),
        FolderRunEnd::Stopped { phase, checkpoint } => {
            let path = checkpoint.map_err(anyhow::Error::msg)?;
            eprintln!(
                "interrupted at {phase}: checkpoint {} written; run the same command to continue",
                path.display()
            );
            std::process::exit(130);
        }
    }
}

fn test_line(seed: u64, r: &uniaxial::UniaxialResult) -> String {
    format!(
        "    seed {seed}: UCS {:.2} MPa, E {:.3} GPa, ν {:.3}, {} particles, {:.0} s",
        r.ucs_mpa, r.youngs_modulus_gpa, r.poisson_ratio, r.particles, r.wall_seconds
    )
}

pub fn calibrate(args: CalibrateArgs) -> Result<()> {
    let start = shearbox::assets::material(&args.material)?;
    let mut base = uniaxial::UniaxialSpec::study(start.clone(), 1);
    base.sample.width_mm = args.width_mm;
    base.sample.height_mm = args.height_mm;
    base.validate()?;
    let mut check_base = base.clone();
    check_base.sample.width_mm = args.check_width_mm;
    check_base.sample.height_mm = args.check_height_mm;
    check_base.validate()?;
    let targets = CalibrationTargets {
        ucs_mpa: args.ucs_mpa,
        youngs_modulus_gpa: args.e_gpa,
        poisson_ratio: args.poisson,
        ..CalibrationTargets::hawkesbury()
    };
    let t0 = Instant::now();
    let mut on_test = |seed: u64, r: &uniaxial::UniaxialResult| {
        eprintln!(
            "{}  [{:.0} s]",
            test_line(seed, r),
            t0.elapsed().as_secs_f64()
        );
    };
    let mut log = String::new();
    let (mut material, converged, iterations) = if args.check_only {
        eprintln!("checking {} as it is (no calibration)", start.name);
        // The file's own comment lines (e.g. the iterations of the calibration that made
        // it) go on into the checked file, with "Unverified" marks dropped.
        let path = std::path::Path::new(&args.material);
        if path.is_file() {
            let text = std::fs::read_to_string(path)
                .with_context(|| format!("reading {}", path.display()))?;
            for l in text.lines().filter_map(|l| l.strip_prefix("# ")) {
                if !l.starts_with("Unverified") {
                    log.push_str(l);
                    log.push('\n');
                }
            }
        }
        (start.clone(), true, 0)
    } else {
        let seeds: Vec<u64> = (1..=args.seeds).collect();
        eprintln!(
            "calibrating {} against UCS {} MPa, E {} GPa, ν {} on {} × {} mm samples, {} seeds per iteration",
            start.name,
            args.ucs_mpa,
            args.e_gpa,
            args.poisson,
            args.width_mm,
            args.height_mm,
            args.seeds
        );
        let out_path = args.out.clone();
        let mut on_iteration = |it: &calibrate::Iteration| {
            let m = &it.measured;
            let mat = it.material.as_ref().expect("iteration material");
            let line = format!(
                "iteration {}: UCS {:.2} ± {:.2} MPa, E {:.3} ± {:.3} GPa, ν {:.3} ± {:.3} | E_c {:.3} GPa, kn/ks {:.3}, bond {} {}",
                it.number,
                m.ucs_mpa.mean,
                m.ucs_mpa.sd,
                m.youngs_modulus_gpa.mean,
                m.youngs_modulus_gpa.sd,
                m.poisson_ratio.mean,
                m.poisson_ratio.sd,
                mat.ball_modulus_gpa,
                mat.ball_kn_over_ks,
                bond_summary(mat),
                if it.converged { "(converged)" } else { "" }
            );
            eprintln!("{line}  [{:.0} s]", t0.elapsed().as_secs_f64());
            log.push_str(&line);
            log.push('\n');
            // A calibration takes hours: every iteration's material is saved as it
            // finishes, marked unverified, so an interrupted calibration leaves its guess.
            if let Ok(text) = toml::to_string(mat) {
                let note = format!(
                    "# Unverified: iteration {} of a calibration in progress.\n{}{text}",
                    it.number,
                    log.lines().map(|l| format!("# {l}\n")).collect::<String>()
                );
                let _ = output::atomic_write(
                    &out_path.with_extension("in-progress.toml"),
                    note.as_bytes(),
                );
            }
        };
        let result = calibrate::calibrate(
            &base,
            &start,
            &targets,
            &seeds,
            args.max_iterations,
            &mut on_iteration,
            &mut on_test,
        )?;
        let m = result
            .material
            .clone()
            .context("calibration produced no material")?;
        (m, result.converged, result.iterations.len())
    };
    material.name = args.name.clone();
    eprintln!(
        "checking with {} seeds on {} × {} mm samples …",
        args.check_seeds, args.check_width_mm, args.check_height_mm
    );
    let check_seeds: Vec<u64> =
        (args.check_first_seed..args.check_first_seed + args.check_seeds).collect();
    let (check, results) = calibrate::measure(&check_base, &material, &check_seeds, &mut on_test)?;
    let table = check.table(Some(&targets));
    outln!("{table}");
    material.ucs_mpa = Some((check.ucs_mpa.mean * 100.0).round() / 100.0);
    let toml_text = format!(
        "{}{}# Check on {} × {} mm samples, seeds {:?}:\n{}\n{}",
        if args.check_only {
            format!(
                "# Checked by `shearbox calibrate --check-only --material {}`.\n",
                args.material
            )
        } else {
            format!(
                "# Calibrated by `shearbox calibrate` against UCS {} MPa, E {} GPa, ν {} on {} × {} mm\n# samples ({} seeds per iteration, {} iterations, converged: {}).\n",
                args.ucs_mpa,
                args.e_gpa,
                args.poisson,
                args.width_mm,
                args.height_mm,
                args.seeds,
                iterations,
                converged
            )
        },
        log.lines().map(|l| format!("# {l}\n")).collect::<String>(),
        args.check_width_mm,
        args.check_height_mm,
        check_seeds,
        table
            .lines()
            .map(|l| format!("# {l}\n"))
            .collect::<String>(),
        toml::to_string(&material)?
    );
    output::atomic_write(&args.out, toml_text.as_bytes())?;
    let report = CalibrationReport {
        iterations: log,
        converged,
        check,
        check_results: results
            .iter()
            .map(|r| (r.ucs_mpa, r.youngs_modulus_gpa, r.poisson_ratio))
            .collect(),
    };
    // Versioned like a laboratory test's summary, so a script can tell its keys apart.
    shearbox::lab_folder::write_summary(&args.out.with_extension("report.json"), &report)?;
    let _ = std::fs::remove_file(args.out.with_extension("in-progress.toml"));
    outln!("wrote {}", args.out.display());
    Ok(())
}

#[derive(serde::Serialize)]
struct CalibrationReport {
    iterations: String,
    converged: bool,
    check: MacroProperties,
    check_results: Vec<(f64, f64, f64)>,
}

fn bond_summary(m: &shearbox::material::RockMaterial) -> String {
    match &m.bond {
        shearbox::material::BondModel::Parallel {
            modulus_gpa,
            tensile_strength_mpa,
            shear_strength_mpa,
            ..
        } => format!(
            "Ē_c {:.3} GPa, σ̄c {:.2} ± {:.2}, τ̄c {:.2} ± {:.2} MPa",
            modulus_gpa,
            tensile_strength_mpa.mean,
            tensile_strength_mpa.sd,
            shear_strength_mpa.mean,
            shear_strength_mpa.sd
        ),
        shearbox::material::BondModel::Contact {
            tensile_strength_mpa,
            shear_strength_mpa,
        } => format!(
            "contact bonds {:.2} / {:.2} MPa",
            tensile_strength_mpa.mean, shear_strength_mpa.mean
        ),
        shearbox::material::BondModel::None => "unbonded".into(),
    }
}
