//! `shearbox calibrate-joint`: the smooth-joint parameters against Table 3 of the study
//! (system normal stiffness 28.77 MPa/mm, system shear stiffness 6.42 MPa/mm, friction
//! angle 37.62° of a sawn planar joint), by normal deformability and planar direct shear
//! tests on shear box genesis specimens.

use std::time::Instant;

use anyhow::{Context, Result};
use shearbox::labs::joint_calibration::{self, JointIteration, JointTargets};
use shearbox::labs::normal_deformability::NormalDeformabilitySpec;
use shearbox::laws::SmoothJointProps;
use shearbox::output;
use shearbox::scene::{Quality, presets};
use shearbox::study::StudyError;
use shearbox::study::joint_calibration::{CalibrationRuns, TestEvent};
use shearbox::study::lock::StudyLock;

use super::cli::CalibrateJointArgs;

fn line(it: &JointIteration) -> String {
    let p = &it.props;
    let m = &it.measured;
    format!(
        "iteration {}: k̄n {:.1} MPa/mm, k̄s {:.2} MPa/mm, μj {:.4} → Kn {:.2} MPa/mm, Ks {:.3} MPa/mm, φ {:.2}° (peaks {}){}",
        it.number,
        p.kn_per_area / 1e9,
        p.ks_per_area / 1e9,
        p.friction,
        m.normal_stiffness_mpa_per_mm,
        m.shear_stiffness_mpa_per_mm,
        m.friction_angle_deg,
        m.peaks
            .iter()
            .map(|(s, t)| format!("{s}: {t:.3}"))
            .collect::<Vec<_>>()
            .join(", "),
        if it.converged { " (converged)" } else { "" }
    )
}

fn toml_for(p: &SmoothJointProps, header: &str) -> String {
    format!(
        "{header}sj_normal_stiffness_mpa_per_mm = {:.3}\nsj_shear_stiffness_mpa_per_mm = {:.4}\nsj_friction = {:.4}\n",
        p.kn_per_area / 1e9,
        p.ks_per_area / 1e9,
        p.friction
    )
}

pub fn run(args: CalibrateJointArgs) -> Result<()> {
    let quality = Quality::parse(&args.quality).with_context(|| {
        format!(
            "--quality {}: must be draft, standard or paper",
            args.quality
        )
    })?;
    let mut scene = presets::preset("planar-genesis").expect("planar-genesis preset");
    scene.quality = quality;
    if let Some(v) = args.start_normal_stiffness {
        scene.joint.sj_normal_stiffness_mpa_per_mm = Some(v);
    }
    if let Some(v) = args.start_shear_stiffness {
        scene.joint.sj_shear_stiffness_mpa_per_mm = Some(v);
    }
    if let Some(v) = args.start_friction {
        scene.joint.sj_friction = Some(v);
    }
    scene.test.max_shear_mm = args.max_shear_mm;
    let base = scene.resolve("planar-genesis")?;
    scene.name = "joint-calibration".into();
    let normal = NormalDeformabilitySpec {
        specimen: base.specimen.clone(),
        velocity_m_s: args.normal_velocity,
        max_stress_mpa: 0.5 * args.ucs_mpa,
        secant_from_mpa: 0.5,
        secant_to_mpa: 5.0,
    };
    let targets = JointTargets {
        normal_stiffness_mpa_per_mm: args.normal_stiffness,
        shear_stiffness_mpa_per_mm: args.shear_stiffness,
        friction_angle_deg: args.friction_angle,
        ..JointTargets::hawkesbury()
    };
    let rock = args.e_gpa * 1e3 / base.specimen.height_mm;
    eprintln!(
        "calibrating the smooth joint ({} quality) against Kn {} MPa/mm, Ks {} MPa/mm, φ {}°; rock E/H = {rock:.1} MPa/mm; planar tests at {:?} MPa",
        quality.name(),
        targets.normal_stiffness_mpa_per_mm,
        targets.shear_stiffness_mpa_per_mm,
        targets.friction_angle_deg,
        args.normal_stresses
    );
    let work = args
        .work
        .clone()
        .unwrap_or_else(|| args.out.with_extension("runs"));
    eprintln!(
        "every test is kept in {} (planar tests checkpointed every {} mm): the same command continues a stopped calibration",
        work.display(),
        args.checkpoint_every_mm
    );
    std::fs::create_dir_all(&work).with_context(|| format!("--work {}", work.display()))?;
    // Two calibrations in one folder would each take the other's tests for their own.
    let _lock = StudyLock::take(&work)?;
    let runs = CalibrationRuns::new(
        &work,
        scene,
        normal,
        &args.normal_stresses,
        args.checkpoint_every_mm,
    );
    let t0 = Instant::now();
    let mut log = String::new();
    let progress = args.out.with_extension("in-progress.toml");
    let mut report = |it: &JointIteration| {
        let l = line(it);
        eprintln!("{l}  [{:.0} s]", t0.elapsed().as_secs_f64());
        log.push_str(&format!("# {l}\n"));
        let _ = output::atomic_write(
            &progress,
            toml_for(
                &it.props,
                &format!("# Unverified: a smooth-joint calibration in progress.\n{log}"),
            )
            .as_bytes(),
        );
    };
    let on_event = |ev: TestEvent| {
        let at = t0.elapsed().as_secs_f64();
        match ev {
            TestEvent::Reused(n) => eprintln!("  {n}: finished earlier, its files are used"),
            TestEvent::Resumed(n, mm) => {
                eprintln!("  {n}: continues from its checkpoint at {mm:.3} mm  [{at:.0} s]")
            }
            TestEvent::Started(n) => eprintln!("  {n}: started  [{at:.0} s]"),
            TestEvent::Discarded(n, why) => eprintln!("  {n}: starts again: {why}"),
            TestEvent::Finished(n) => eprintln!("  {n}: finished  [{at:.0} s]"),
        }
    };
    let (props, its) = match joint_calibration::calibrate(
        base.specimen.smooth_joint,
        &targets,
        rock,
        args.max_iterations,
        &mut |number, p| runs.measure(number, p, &on_event),
        &mut report,
    ) {
        Err(StudyError::Stopped(what)) => {
            eprintln!("interrupted: {what}; run the same command to continue");
            std::process::exit(130);
        }
        r => r?,
    };
    let converged = its.last().is_some_and(|i| i.converged);
    let header = format!(
        "# Smooth-joint parameters calibrated by `shearbox calibrate-joint --quality {}` against\n# Kn {} MPa/mm, Ks {} MPa/mm, φ {}° (Table 3 of the study); converged: {converged}.\n{}",
        quality.name(),
        targets.normal_stiffness_mpa_per_mm,
        targets.shear_stiffness_mpa_per_mm,
        targets.friction_angle_deg,
        its.iter()
            .map(|i| format!("# {}\n", line(i)))
            .collect::<String>()
    );
    output::atomic_write(&args.out, toml_for(&props, &header).as_bytes())?;
    let _ = std::fs::remove_file(&progress);
    // The stored genesis is large and rebuilt on demand; the run folders stay as the
    // record the values rest on.
    let _ = runs.clear_specimens();
    outln!("{}", toml_for(&props, ""));
    outln!("wrote {}", args.out.display());
    Ok(())
}
