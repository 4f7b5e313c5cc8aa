//! The direct shear rig and the three joint methods against the study's findings and the
//! analytic criteria (issue 4), on small, coarse specimens that run in seconds:
//! 60 mm × 24 mm, disks of 0.8–1.2 mm (draft quality), 1.5 mm of shear. Tolerances are
//! those such coarse particles allow, and each is justified where it is asserted; the
//! full-size runs are documented commands in the README.

use shearbox::labs::direct_shear::ShearSpec;
use shearbox::labs::direct_shear::{DirectShear, NormalLoading, Phase, ShearRecord, ShearSummary};
use shearbox::measure::joint_load::joint_load;
use shearbox::scene::{Quality, joint_defaults, presets};

/// μ_j of the draft scenes' smooth joints: the calibration at draft's particle size.
fn sj_friction() -> f64 {
    let dmin = Quality::Draft
        .particle_size_mm(shearbox::scene::Method::Genesis)
        .0;
    joint_defaults::nearest(dmin).friction
}
use shearbox::specimens::{LOWER, Specimen, UPPER};
use std::sync::{Arc, Mutex, OnceLock};

fn run(
    preset: &str,
    normal_stress: f64,
    max_shear: f64,
    tweak: impl FnOnce(&mut shearbox::scene::Scene),
) -> (Vec<ShearRecord>, ShearSummary) {
    let mut t = mounted(preset, normal_stress, max_shear, tweak);
    while t.advance(1_000_000).unwrap() != Phase::Finished {}
    let summary = t.summary();
    (t.history, summary)
}

/// The 60 × 24 mm draft test of `preset`, on the shared genesis of its specimen.
fn mounted(
    preset: &str,
    normal_stress: f64,
    max_shear: f64,
    tweak: impl FnOnce(&mut shearbox::scene::Scene),
) -> DirectShear {
    let mut s = presets::preset(preset).unwrap();
    s.quality = Quality::Draft;
    s.specimen.length_mm = 60.0;
    s.specimen.height_mm = 24.0;
    s.test.normal_stress_mpa = normal_stress;
    s.test.max_shear_mm = max_shear;
    tweak(&mut s);
    let spec = s.resolve(preset).unwrap();
    DirectShear::mount(spec.clone(), specimen(&spec)).unwrap()
}

/// One genesis per specimen, shared by the tests that shear it (the three saw-tooth tests
/// differ only in their loading, which the genesis does not see): a mounted copy gives the
/// numbers of a fresh genesis to the bit (`determinism::one_genesis_serves_several_tests_exactly_as_fresh_ones`).
fn specimen(spec: &ShearSpec) -> Specimen {
    // Keyed by the whole specimen spec, so a test that changes the specimen gets its own.
    let key = serde_json::to_string(&spec.specimen).unwrap();
    static BUILT: Mutex<Vec<(String, Arc<OnceLock<Specimen>>)>> = Mutex::new(Vec::new());
    let cell = {
        let mut built = BUILT.lock().unwrap();
        match built.iter().find(|(k, _)| *k == key) {
            Some((_, c)) => c.clone(),
            None => {
                let c = Arc::new(OnceLock::new());
                built.push((key, c.clone()));
                c
            }
        }
    };
    // Built outside the list's lock, so tests of other presets build theirs meanwhile.
    cell.get_or_init(|| shearbox::specimens::build(&spec.specimen).unwrap())
        .clone()
}

/// Patton's τ/σn for the 15° saw-tooth: tan(φ + 15°), φ the basic friction the smooth
/// joints mobilise when sliding (a planar joint of them slides at 0.96 μ_j).
fn patton_15() -> f64 {
    ((0.96 * sj_friction()).atan().to_degrees() + 15.0)
        .to_radians()
        .tan()
}

fn mean(rs: &[ShearRecord], from: f64, to: f64, f: fn(&ShearRecord) -> f64) -> f64 {
    let v: Vec<f64> = rs
        .iter()
        .filter(|r| r.shear_disp_mm >= from && r.shear_disp_mm <= to)
        .map(f)
        .collect();
    v.iter().sum::<f64>() / v.len() as f64
}

#[test]
fn planar_genesis_joint_slides_on_a_plateau_at_its_friction_without_dilating() {
    let (h, s) = run("planar-genesis", 1.0, 1.2, |_| {});
    let plateau = mean(&h, 0.5, 1.2, |r| r.shear_stress_mpa);
    eprintln!(
        "planar genesis: peak {:.3}, plateau {plateau:.3}, residual {:.3} MPa, max dn {:.4} mm, σn hold {:?}",
        s.peak_shear_stress_mpa,
        s.residual_shear_stress_mpa,
        s.max_normal_disp_mm,
        s.normal_stress_hold
    );
    // μ_j = sj_friction() (0.8063). Once sliding, every smooth joint sits on its Coulomb limit
    // and the joint's normals are vertical, so the plateau is μ_j σn; with 1 mm disks only
    // ~20 pairs cross a 60 mm joint at a time and each new pair's shear spring starts
    // unloaded, so it ripples by a few per cent: asserted within 7% of μ_j (measured
    // 0.769 = 0.95 μ_j here at draft's 0.5 m/s; 0.777 with the 2 000-step servo integral
    // draft had before, 0.766 with it at 0.2 m/s).
    assert!(
        (plateau / sj_friction() - 1.0).abs() < 0.07,
        "plateau τ/σn = {plateau}"
    );
    // A flat plateau: the residual within 5% of the peak (issue 4; measured 2.7% at
    // draft's 0.5 m/s, 1.4% at 0.2 m/s). The box reaches its velocity along a ramp:
    // started at full speed it kicked the upper block and the peak overshot the plateau by
    // 20% at 1 MPa.
    assert!(
        s.residual_shear_stress_mpa > 0.95 * s.peak_shear_stress_mpa,
        "peak {} vs residual {}",
        s.peak_shear_stress_mpa,
        s.residual_shear_stress_mpa
    );
    // Negligible dilation: a smooth joint between flat faces does not ride up. 0.05 mm is
    // one twentieth of a disk diameter.
    assert!(
        s.max_normal_disp_mm < 0.05,
        "dilation {} mm",
        s.max_normal_disp_mm
    );
    // The servo holds σn on a sliding plane (docs/measurements.md, "The normal stress's
    // hold"): a record samples one step, so the pairs forming and parting across the
    // joint show as a deviation of 0.82% rms (1.9% at most), and σn averaged over the
    // peak's 0.3 mm window stays within 0.37% of 1 MPa. Asserted with a third in hand: a
    // servo that lags (draft's 2 000-step integral before: 1.79% rms, 1.12% over 0.3 mm)
    // or oscillates (α 1.2: 88%) fails.
    let hold = s.normal_stress_hold.expect("shear records");
    assert!(
        hold.rms_percent < 1.1 && hold.filtered_max_percent < 0.5,
        "{hold:?}"
    );
}

#[test]
fn a_long_servo_integral_lags_the_coarse_teeth() {
    // The 15° saw-tooth of the next test but one with the integral time every quality had
    // before draft's became 100 steps (`Quality::servo_integral_steps`): the platen lags
    // each tooth's rise. Measured at draft: 2.63% rms a record, 2.53% at most over 0.3 mm,
    // against 0.63% and 0.35% with 100 (docs/measurements.md, "The normal stress's hold").
    // Asserted above 2% and 1.5%: the scene's value must reach the servo, and a change that
    // makes 100 steps no better than 2 000 should be seen here.
    let (_, s) = run("sawtooth15-genesis", 1.0, 1.2, |s| {
        s.test.servo_integral_steps = Some(2000.0);
    });
    let hold = s.normal_stress_hold.expect("shear records");
    eprintln!("saw-tooth 15° at 1 MPa, 2 000-step integral: σn hold {hold:?}");
    assert!(
        hold.rms_percent > 2.0 && hold.filtered_max_percent > 1.5,
        "{hold:?}"
    );
}

#[test]
fn smooth_joint_in_one_assembly_locks_up_past_dmin() {
    // The study's mechanism (Fig. 10): a disk whose centre crosses the joint plane as the
    // blocks slide meets a disk of the other block on its own side, and that new contact
    // is an ordinary one, not a smooth joint, so the disks lock. It needs disks whose
    // centres sit just above the trace, so the study's full 100 mm × 40 mm specimen; with
    // seed 3 the first locking contact forms at 0.65 mm (`examples/joint_load_share.rs`,
    // docs/studies/fig9.md). 1 mm of shear covers it.
    let mut s = presets::preset("planar-smooth-joint").unwrap();
    s.quality = Quality::Draft;
    s.seed = 3;
    s.specimen.length_mm = 100.0;
    s.specimen.height_mm = 40.0;
    s.test.normal_stress_mpa = 1.0;
    s.test.max_shear_mm = 1.0;
    let spec = s.resolve("planar-smooth-joint").unwrap();
    let dmin = spec.specimen.dmin_mm;
    let mut t = DirectShear::prepare(spec).unwrap();
    let mut samples = Vec::new();
    let mut next = 0.0;
    while t.advance(500).unwrap() != Phase::Finished {
        if t.phase == Phase::Shearing && t.shear_disp_mm() >= next {
            samples.push((t.shear_disp_mm(), joint_load(&t.sim, UPPER, LOWER)));
            next += 0.025;
        }
    }
    let h = &t.history;
    // Before half of Dmin no disk has crossed: every force between the blocks is a smooth
    // joint's (the share is a ratio of sums of the same forces: zero means zero).
    for (u, j) in samples.iter().filter(|(u, _)| *u <= 0.5 * dmin) {
        assert_eq!(
            j.linear.contacts, 0,
            "an ordinary contact across the joint at {u} mm"
        );
        assert_eq!(j.bonded.contacts, 0, "a bond across the joint at {u} mm");
    }
    // Past Dmin the locked disks carry a real part of the normal load (measured 0.47 at
    // 0.97 mm; asserted above a fifth so another packing's first lock-up still counts).
    let locked = samples
        .iter()
        .filter(|(u, _)| *u >= dmin)
        .map(|(_, j)| j.non_joint_normal_share())
        .fold(0.0, f64::max);
    assert!(locked > 0.2, "non-joint share of σn past Dmin: {locked}");
    // And the shear stress rises above the joint's own sliding stress: measured 1.032
    // against 0.80 MPa (1.29×); asserted at 1.1×.
    let before = mean(h, 0.15, 0.5 * dmin, |r| r.shear_stress_mpa);
    let after = h
        .iter()
        .filter(|r| r.shear_disp_mm > 0.5 * dmin)
        .map(|r| r.shear_stress_mpa)
        .fold(f64::MIN, f64::max);
    let dn_before = h
        .iter()
        .filter(|r| r.shear_disp_mm <= 0.5 * dmin)
        .map(|r| r.normal_disp_mm.abs())
        .fold(0.0, f64::max);
    eprintln!(
        "one-assembly smooth joint: τ {before:.3} then up to {after:.3} MPa, non-joint share {locked:.3}, |dn| before {dn_before:.4} mm"
    );
    // Before the lock-up it is a planar joint: friction, no dilation (0.03 mm is a
    // twenty-fifth of a disk).
    assert!(
        (before / sj_friction() - 1.0).abs() < 0.07,
        "τ/σn before Dmin {before}"
    );
    assert!(dn_before < 0.03, "dilation before Dmin: {dn_before}");
    assert!(after > 1.1 * before, "no lock-up: {before} then {after}");
}

#[test]
fn bond_removal_gives_a_fake_cohesion_and_dilation() {
    // At 0.5 MPa a planar frictionless-band joint should slide at τ ≈ 0.005 σn; the
    // micro-roughness of the band instead resists like a rough joint (the study's Fig. 6:
    // τ = 0.82 σn + 0.28 MPa, i.e. 0.69 MPa at 0.5 MPa) and dilates.
    let (_, s) = run("planar-bond-removal", 0.5, 1.0, |_| {});
    eprintln!("bond removal: {s:?}");
    // The band's own friction would carry 0.0025 MPa; asking for τp/σn above 0.5, a
    // hundred times that (measured 0.78 at draft; the study's 1.38), tests the fake
    // roughness without leaning on the smooth joint's friction, which this joint has none of.
    assert!(
        s.peak_shear_stress_mpa / 0.5 > 0.5,
        "peak {}",
        s.peak_shear_stress_mpa
    );
    assert!(
        s.max_normal_disp_mm > 0.05,
        "dilation {}",
        s.max_normal_disp_mm
    );
}

#[test]
fn sawtooth15_slides_near_patton_at_low_normal_stress() {
    let (h, s) = run("sawtooth15-genesis", 1.0, 1.2, |_| {});
    // Patton: τ = σn tan(φ + i), i = 15°, with φ the basic friction the smooth joints
    // mobilise when sliding: a planar joint of them slides at 0.96 μ_j (above), so
    // φ = atan(0.96 × 0.8063) = 37.7° and τ = 1.314 MPa at 1 MPa (1.370 with μ_j itself).
    // Measured 1.300 at draft's 0.5 m/s (1.287 with a 2 000-step servo integral, 1.289
    // with it at 0.2 m/s): since the rising block's damping is measured from the box's
    // averaged rise, the plateau no longer depends on the rate (measured from rest it was
    // 1.473 and 1.370; docs/model.md, "Local damping"). The teeth are three disks high and
    // the plateau ripples: 5%.
    let patton = patton_15();
    let plateau = mean(&h, 0.5, 1.2, |r| r.shear_stress_mpa);
    // Sliding up the teeth: dilation at the asperity angle, within 4° (disk-scale bumps).
    let dil = ((h.last().unwrap().normal_disp_mm - mean(&h, 0.45, 0.55, |r| r.normal_disp_mm))
        / (h.last().unwrap().shear_disp_mm - 0.5))
        .atan()
        .to_degrees();
    eprintln!(
        "saw-tooth 15° at 1 MPa: plateau {plateau:.3} vs Patton {patton:.3}, dilation angle {dil:.1}°, cracks {}/{}, σn hold {:?}",
        s.cracks_tensile, s.cracks_shear, s.normal_stress_hold
    );
    assert!((plateau / patton - 1.0).abs() < 0.05);
    assert!((dil - 15.0).abs() < 4.0);
    // The platen rises at tan 15° of the shear speed and draft's 100-step servo integral
    // keeps σn on it (issue 16, item 4: within 1%): 0.63% rms a record, 0.35% at most
    // averaged over 0.3 mm (docs/measurements.md, "The normal stress's hold"). Asserted
    // with a third in hand.
    let hold = s.normal_stress_hold.expect("shear records");
    assert!(
        hold.rms_percent < 0.85 && hold.filtered_max_percent < 0.5,
        "{hold:?}"
    );
    assert!(
        s.cracks_tensile + s.cracks_shear < 20,
        "sliding should break few bonds"
    );
}

#[test]
fn sawtooth15_shears_asperities_off_at_high_normal_stress() {
    let (_, s) = run("sawtooth15-genesis", 6.0, 1.5, |_| {});
    eprintln!("saw-tooth 15° at 6 MPa: {s:?}");
    // The asperities break: many cracks, most of them tensile (asperity damage starts in
    // tension, §9), and the joint rises far less than its teeth: over the whole shear the
    // mean dilation angle stays under half of i = 15° (sliding at 1 MPa rises at ~15°;
    // measured 4.8° here). The local slope at the peak is no measure of it: the peak may
    // fall on the ride over the sheared debris, whose slope is steep for a few records.
    assert!(s.cracks_tensile + s.cracks_shear > 30);
    assert!(s.cracks_tensile > s.cracks_shear);
    let mean_dilation = (s.max_normal_disp_mm / 1.5).atan().to_degrees();
    assert!(mean_dilation < 7.5, "mean dilation {mean_dilation}°");
}

#[test]
fn constant_normal_stiffness_raises_the_normal_stress_with_dilation() {
    let k = 5.0;
    let (h, _) = run("sawtooth15-genesis", 1.0, 1.2, |s| {
        s.test.loading = shearbox::scene::Loading::Cns;
        s.test.cns_stiffness_mpa_per_mm = k;
    });
    let last = h.last().unwrap();
    let expected = 1.0 + k * last.normal_disp_mm;
    eprintln!(
        "CNS: dn {:.4} mm, σn {:.4} vs {expected:.4} MPa",
        last.normal_disp_mm, last.normal_stress_mpa
    );
    assert!(last.normal_disp_mm > 0.1, "the saw-tooth must dilate");
    // The servo tracks its moving target to within 5% (it lags by a few steps).
    assert!((last.normal_stress_mpa / expected - 1.0).abs() < 0.05);
    let _ = NormalLoading::Cnl;
}

#[test]
fn the_energy_ledger_balances_through_a_shear_test() {
    let mut s = presets::preset("sawtooth25-genesis").unwrap();
    s.quality = Quality::Draft;
    s.specimen.length_mm = 60.0;
    s.specimen.height_mm = 24.0;
    s.test.normal_stress_mpa = 2.0;
    s.test.max_shear_mm = 1.0;
    s.output.energy = true;
    let mut t = DirectShear::prepare(s.resolve("energy").unwrap()).unwrap();
    while t.advance(1_000_000).unwrap() != Phase::Finished {}
    let e = t.sim.energy;
    eprintln!("ledger {e:?}, relative error {:.4}", e.relative_error());
    assert!(
        e.damping >= 0.0 && e.friction >= 0.0,
        "losses are losses: {e:?}"
    );
    assert!(e.boundary > 0.0, "the box does work on the specimen");
    // With the smooth joints' formation fade and hold-gap exits booked (joint_formation,
    // -4.7 J of 145 J here) the ledger closes to 0.07% of the energy that flowed (the gas
    // and the damped compression in engine_core close to 0.3%; the default scene stays
    // under 1% through consolidation, `cargo run --release --example energy_ledger`).
    // Without that line it was 3% here and 40-700% in consolidation; 0.5% catches it.
    assert!(
        e.joint_formation != 0.0,
        "shear box genesis joints form with a preload"
    );
    assert!(
        e.relative_error() < 0.005,
        "balance error {}",
        e.relative_error()
    );
}

#[test]
fn the_platen_servo_settles_at_a_small_time_step() {
    // At 0.28 of the critical step (the step of standard-quality particles) the platen
    // servo once swung σn between 0.50 and 4.3 MPa for 1 MPa and never settled: the upper
    // block's vertical damping was measured from the servo-driven platen (docs/model.md,
    // "Local damping"). Measured from rest, this specimen settles to 1.0000 MPa in 11 000
    // steps with draft's 100-step servo integral (about 15 000 with 2 000); 60 000 leaves
    // room for another packing, against 200 000 spent swinging.
    let mut t = mounted("planar-genesis", 1.0, 0.1, |s| {
        s.test.timestep_safety = 0.28
    });
    while t.phase == Phase::Consolidating {
        t.advance(1_000).unwrap();
    }
    let steps = t.consolidation_steps();
    let settled = t.normal_stress_mpa();
    eprintln!("servo at 0.28 of critical: settled in {steps} steps at {settled:.4} MPa");
    assert!(steps < 60_000, "consolidation took {steps} steps");
    // The settling test itself asks for 1%.
    assert!(
        (settled - 1.0).abs() < 0.01,
        "σn {settled} after consolidation"
    );
    while t.advance(100_000).unwrap() != Phase::Finished {}
    // The summary keeps how the consolidation went.
    let summary = t.summary();
    assert_eq!(
        (summary.consolidation_steps, summary.consolidation_settled),
        (steps, true)
    );
    // While the box starts shearing a flat joint, σn holds: measured within 0.05%; the
    // swing was ±60%. 2% is the servo's lag while the first contacts slip.
    for r in &t.history {
        assert!(
            (r.normal_stress_mpa - 1.0).abs() < 0.02,
            "σn {} at {} mm",
            r.normal_stress_mpa,
            r.shear_disp_mm
        );
    }
}

#[test]
fn density_scaling_stretches_the_step_by_its_square_root_and_keeps_a_slow_slide() {
    // Every inertial mass and moment ×4: the critical step, √(m/k), doubles exactly (the
    // automatic step is 0.8 of it either way), and so does the inertial number, which takes
    // the scaled density. A planar joint sliding at 0.1 m/s (I = 2.1·10⁻³, 4.3·10⁻³ scaled)
    // is quasi-static either way: its plateau over 0.4–0.8 mm measured 0.1% apart. 1% is the
    // accuracy the quasi-static flag promises below I = 10⁻² (direct_shear.rs,
    // DYNAMIC_INERTIAL_NUMBER).
    let slow = |s: &mut shearbox::scene::Scene| s.test.shear_velocity_m_s = Some(0.1);
    let mut plain = mounted("planar-genesis", 1.0, 0.8, slow);
    let mut scaled = mounted("planar-genesis", 1.0, 0.8, |s| {
        slow(s);
        s.test.density_scale = 4.0;
    });
    assert!(
        (scaled.sim.dt / plain.sim.dt - 2.0).abs() < 1e-12,
        "{} vs {}",
        scaled.sim.dt,
        plain.sim.dt
    );
    for t in [&mut plain, &mut scaled] {
        while t.advance(1_000_000).unwrap() != Phase::Finished {}
    }
    let (a, b) = (plain.summary(), scaled.summary());
    assert!((b.inertial_number / a.inertial_number - 2.0).abs() < 1e-12);
    let tau = |h: &[ShearRecord]| mean(h, 0.4, 0.8, |r| r.shear_stress_mpa);
    let (ta, tb) = (tau(&plain.history), tau(&scaled.history));
    assert!((tb / ta - 1.0).abs() < 0.01, "plateau {ta} vs {tb} MPa");
    // The shear itself took about half the steps.
    let shear_steps =
        |t: &DirectShear| t.history.last().unwrap().step - t.history.first().unwrap().step;
    let ratio = shear_steps(&scaled) as f64 / shear_steps(&plain) as f64;
    assert!((ratio - 0.5).abs() < 0.02, "shear steps ratio {ratio}");
}
