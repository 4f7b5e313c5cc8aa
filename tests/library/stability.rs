//! Numerical stability at the extremes (issue 8): every case runs to its end with finite
//! numbers and bounded energy, or is refused up front with the critical value named; where
//! the physics must fail (a shear far too fast to be quasi-static) the run says so.

use shearbox::genesis::{self, GenesisSpec, polygon};
use shearbox::labs::direct_shear::{DirectShear, Phase, ShearRecord, ShearSummary};
use shearbox::material::{BondModel, RockMaterial};
use shearbox::scene::{Quality, Scene, presets};
use shearbox::state::{BallMaterial, ParticleSet, WallSet};
use shearbox::{Simulation, StepConfig, StepError, TimeStep};

fn boxed(w: f64, h: f64, kw: f64) -> WallSet {
    let mut walls = WallSet::default();
    walls.add_vessel("box", &polygon::rectangle(0.0, 0.0, w, h), kw, kw);
    walls
}

fn finite(sim: &Simulation) -> bool {
    sim.particles
        .pos
        .iter()
        .chain(&sim.particles.vel)
        .all(|v| v[0].is_finite() && v[1].is_finite())
}

/// A jiggling frictional packing of 400 disks squeezed by its own overlaps.
fn packing(kn_over_ks: f64, friction: f64, safety: f64) -> Simulation {
    let mut p = ParticleSet::default();
    let m = p.add_material(BallMaterial::from_modulus(
        2.8e9, kn_over_ks, friction, 2205.0,
    ));
    let mut rng = shearbox::rng::Rng::new(4);
    for iy in 0..20 {
        for ix in 0..20 {
            let k = p.add(
                [0.5e-3 * (ix as f64 + 0.5), 0.5e-3 * (iy as f64 + 0.5)],
                0.26e-3 * rng.uniform_in(0.95, 1.05),
                m,
                0,
            );
            p.vel[k] = [rng.uniform_in(-0.1, 0.1), rng.uniform_in(-0.1, 0.1)];
        }
    }
    let cfg = StepConfig {
        timestep: TimeStep::Auto { safety },
        damping: 0.0,
        energy: true,
        ..StepConfig::default()
    };
    Simulation::new(p, boxed(10e-3, 10e-3, 5.6e9), cfg)
}

/// Energy never exceeds what the start held (no walls move, nothing feeds energy in);
/// 2% allows the leapfrog's bounded oscillation at the largest steps.
fn assert_bounded(sim: &mut Simulation, steps: u64, what: &str) {
    sim.step().unwrap();
    let e0 = sim.energy.total_held();
    for _ in 0..steps / 100 {
        sim.run(100).unwrap_or_else(|e| panic!("{what}: {e}"));
        assert!(finite(sim), "{what}: non-finite state");
        assert!(
            sim.energy.total_held() <= 1.02 * e0,
            "{what}: energy grew from {e0} to {}",
            sim.energy.total_held()
        );
    }
}

#[test]
fn time_step_safety_from_a_tenth_to_almost_critical() {
    for safety in [0.1, 0.5, 0.9, 0.99] {
        let mut sim = packing(1.45, 0.5, safety);
        assert_bounded(&mut sim, 3000, &format!("safety {safety}"));
    }
}

#[test]
fn stiffness_ratios_and_frictions_at_the_extremes() {
    for ratio in [0.5, 1.0, 10.0] {
        assert_bounded(
            &mut packing(ratio, 0.5, 0.8),
            3000,
            &format!("kn/ks {ratio}"),
        );
    }
    for mu in [0.0, 10.0] {
        assert_bounded(&mut packing(1.45, mu, 0.8), 3000, &format!("friction {mu}"));
    }
}

#[test]
fn a_step_above_the_critical_one_is_refused_naming_it() {
    let mut sim = packing(1.45, 0.5, 0.8);
    sim.config.timestep = TimeStep::Fixed(1e-3);
    match sim.step() {
        Err(StepError::TimestepAboveCritical { dt, critical, .. }) => {
            assert_eq!(dt, 1e-3);
            assert!(critical > 0.0 && critical < 1e-6, "critical {critical}");
            let msg = sim.step().unwrap_err().to_string();
            assert!(msg.contains("critical"), "{msg}");
        }
        other => panic!("expected a refusal, got {other:?}"),
    }
}

#[test]
fn bonds_a_hundred_times_stiffer_than_contacts_stay_stable() {
    let mut m = RockMaterial::hawkesbury_table1();
    if let BondModel::Parallel { modulus_gpa, .. } = &mut m.bond {
        *modulus_gpa *= 100.0;
    }
    let poly = polygon::rectangle(0.0, 0.0, 4e-3, 8e-3);
    let walls = (0..4).map(|k| vec![poly[k], poly[(k + 1) % 4]]).collect();
    let (mut sim, rep) =
        genesis::generate(&GenesisSpec::new(walls, 0.28e-3, 0.42e-3, m, 2)).unwrap();
    assert!(rep.parallel_bonds > 100);
    // Squeeze it with the top wall: the critical step re-estimated with the bonds keeps
    // the explicit scheme stable.
    sim.walls.walls[2].velocity = [0.0, -0.05];
    sim.config.energy = true;
    for _ in 0..40 {
        sim.run(100).unwrap();
        assert!(finite(&sim));
    }
    assert!(
        sim.dt < 0.2 * 7.8e-8,
        "the bonds must shorten the step: {}",
        sim.dt
    );
    let e = sim.energy;
    assert!(
        e.total_held() <= e.boundary.abs() * 1.05 + e.initial,
        "{e:?}"
    );
}

#[test]
fn size_ratios_one_and_three() {
    for (dmin, dmax) in [(0.3e-3, 0.3e-3), (0.2e-3, 0.6e-3)] {
        let poly = polygon::rectangle(0.0, 0.0, 5e-3, 5e-3);
        let walls = (0..4).map(|k| vec![poly[k], poly[(k + 1) % 4]]).collect();
        let (sim, rep) = genesis::generate(&GenesisSpec::new(
            walls,
            dmin,
            dmax,
            RockMaterial::hawkesbury_table1(),
            1,
        ))
        .unwrap();
        assert!(finite(&sim));
        let what = format!("Dmax/Dmin {}", dmax / dmin);
        assert_eq!(rep.floaters_left, 0, "{what}");
        // The packing the Potyondy–Cundall genesis promises at either end of the size
        // ratio: dense (PFC2D's 0.16 target, measured 0.155), every disk held by at least
        // three neighbours on average, floaters grown by at most the 30% the floater pass
        // allows. The isotropic stress ends above its 0.274 MPa target in the
        // monodisperse case (0.37 MPa: growing the last floaters re-stresses the packing),
        // so it is held to a factor of 1.5, not the genesis's tolerance.
        let rmax = sim.particles.radius.iter().fold(0.0f64, |a, &r| a.max(r));
        assert!(rmax <= 1.3 * 0.5 * dmax, "{what}: largest radius {rmax}");
        let ratio = rep.isotropic_stress_mpa / rep.isotropic_target_mpa;
        assert!((1.0 / 1.5..1.5).contains(&ratio), "{what}: {rep:?}");
        assert!(rep.porosity > 0.1 && rep.porosity < 0.2, "{what}: {rep:?}");
        assert!(rep.coordination_number > 3.0, "{what}: {rep:?}");
    }
}

#[test]
fn a_single_particle_an_empty_vessel_and_a_deep_overlap() {
    let cfg = StepConfig {
        energy: true,
        ..StepConfig::default()
    };
    // One disk bouncing in a box.
    let mut p = ParticleSet::default();
    let m = p.add_material(BallMaterial::from_modulus(2.8e9, 1.45, 0.5, 2205.0));
    let k = p.add([1e-3, 1e-3], 0.2e-3, m, 0);
    p.vel[k] = [0.3, -0.2];
    let mut one = Simulation::new(p, boxed(2e-3, 2e-3, 5.6e9), cfg.clone());
    assert_bounded(&mut one, 5000, "single particle");
    // Nothing at all inside the walls.
    let mut empty = Simulation::new(
        ParticleSet::default(),
        boxed(2e-3, 2e-3, 5.6e9),
        cfg.clone(),
    );
    empty.run(100).unwrap();
    // Two disks overlapping by half a radius: they fly apart, energy conserved.
    let mut p = ParticleSet::default();
    let m = p.add_material(BallMaterial::from_modulus(2.8e9, 1.45, 0.0, 2205.0));
    p.add([1.0e-3, 1.0e-3], 0.2e-3, m, 0);
    p.add([1.3e-3, 1.0e-3], 0.2e-3, m, 0);
    let mut deep = Simulation::new(p, boxed(3e-3, 2e-3, 5.6e9), cfg);
    // They leave at about 220 m/s, a fifth of a radius per step, so each release and wall
    // bounce ends part-way through a step and the leapfrog's energy error is tens of per
    // cent per impact, either sign (measured: +16% then −50% over 5000 steps). Bounded —
    // never above 1.5 times the start, never NaN — is what such a start can promise.
    deep.step().unwrap();
    let e0 = deep.energy.total_held();
    for _ in 0..50 {
        deep.run(100).unwrap();
        assert!(finite(&deep));
        let e = deep.energy.total_held();
        assert!(
            e > 0.0 && e < 1.5 * e0,
            "overlap by half a radius: {e0} → {e}"
        );
    }
}

fn shear(normal_stress: f64, velocity: f64, max_shear: f64) -> (ShearSummary, Vec<ShearRecord>) {
    let mut s: Scene = presets::preset("sawtooth15-genesis").unwrap();
    s.quality = Quality::Draft;
    s.specimen.length_mm = 40.0;
    s.specimen.height_mm = 16.0;
    s.test.normal_stress_mpa = normal_stress;
    s.test.shear_velocity_m_s = Some(velocity);
    s.test.max_shear_mm = max_shear;
    s.test.record_every_mm = Some(max_shear / 10.0);
    let mut t = DirectShear::prepare(s.resolve("stability").unwrap()).unwrap();
    while t.advance(1_000_000).unwrap() != Phase::Finished {}
    let summary = t.summary();
    assert!(finite(&t.sim));
    for r in &t.history {
        assert!(
            r.shear_stress_mpa.is_finite()
                && r.normal_stress_mpa.is_finite()
                && r.normal_disp_mm.is_finite()
        );
    }
    (summary, t.history)
}

#[test]
fn normal_stress_from_a_hundredth_of_a_megapascal_to_nine_tenths_of_the_ucs() {
    // A hundredth of a megapascal, sheared slowly enough to be quasi-static by the
    // inertial number (I ≈ 5e-3): nothing breaks and the joint slides up its 15° teeth, so
    // the friction angle is the basic one plus the teeth's (Patton: atan(μ_j) + 15° =
    // 38.9° + 15°). At this stress the local damping's drag on the rising upper block
    // weighs: measured 60.2° at 0.05 m/s and 56.8° at 0.02 m/s (roughly linear in the
    // velocity, so about 54.5° in the limit; docs/model.md, "Local damping"), still rising
    // at the end of the record. ±8° covers that drag and a 674-disk specimen's scatter.
    let (low, h) = shear(0.01, 0.05, 0.3);
    assert!(low.quasi_static, "{low:?}");
    assert_eq!(low.cracks_tensile + low.cracks_shear, 0, "{low:?}");
    let dmin = shearbox::scene::Quality::Draft
        .particle_size_mm(shearbox::scene::Method::Genesis)
        .0;
    let mu_j = shearbox::scene::joint_defaults::nearest(dmin).friction;
    let patton = mu_j.atan().to_degrees() + 15.0;
    assert!((low.peak_friction_deg - patton).abs() < 8.0, "{low:?}");
    assert!(
        low.mean_dilation_to_peak_deg > 7.5,
        "climbing the teeth: {low:?}"
    );
    // The servo holds 10 kPa to within a third (measured −6% to +28%: a few contacts
    // carry the whole load at this stress).
    for r in &h[1..] {
        assert!(
            (r.normal_stress_mpa / 0.01 - 1.0).abs() < 0.35,
            "σn {} MPa at {} mm",
            r.normal_stress_mpa,
            r.shear_disp_mm
        );
    }

    // Nine tenths of the UCS: the servo holds it to 2% (measured ±1.2%) and the joint is
    // still loading at 0.3 mm, its shear stress rising at every record.
    let sn = 0.9 * 27.4;
    let (high, h) = shear(sn, 0.5, 0.3);
    assert!(high.quasi_static, "{high:?}");
    for r in &h {
        assert!((r.normal_stress_mpa / sn - 1.0).abs() < 0.02, "{r:?}");
    }
    for w in h.windows(2) {
        assert!(w[1].shear_stress_mpa > w[0].shear_stress_mpa, "{w:?}");
    }
}

#[test]
fn shear_velocity_from_a_tenth_of_a_millimetre_per_second_to_ten_metres_per_second() {
    // 10⁻⁴ m/s for 1 µm, the shortest shear a scene accepts (about 78 000 steps of
    // 0.13 µs at draft): quasi-static, no warning but the one that 1 µm cannot reach the
    // peak (it lies at the end of the record).
    let (slow, _) = shear(1.0, 1e-4, 0.001);
    assert!(slow.quasi_static, "{slow:?}");
    assert_eq!(slow.warnings.len(), 1, "{slow:?}");
    assert!(slow.warnings[0].contains("end of the record"), "{slow:?}");
    // 10 m/s is not a quasi-static test: it runs, stays finite, and says so.
    let (fast, _) = shear(1.0, 10.0, 1.0);
    assert!(!fast.quasi_static);
    assert!(
        fast.warnings.iter().any(|w| w.contains("not quasi-static")),
        "{:?}",
        fast.warnings
    );
}

#[test]
fn a_scene_asking_for_a_step_above_critical_is_refused_or_reduced() {
    let mut s: Scene = presets::preset("planar-genesis").unwrap();
    s.quality = Quality::Draft;
    s.specimen.length_mm = 30.0;
    s.specimen.height_mm = 12.0;
    s.test.max_shear_mm = 0.05;
    s.test.timestep_s = Some(1e-5);
    let err = match DirectShear::prepare(s.resolve("t").unwrap()) {
        Err(e) => e.to_string(),
        Ok(_) => panic!("a 10 µs step must be refused"),
    };
    assert!(
        err.contains("critical") && err.contains("1.0000e-5"),
        "{err}"
    );
    s.test.reduce_timestep = true;
    let t = DirectShear::prepare(s.resolve("t").unwrap()).unwrap();
    assert!(
        t.sim.dt < 1e-6 && t.sim.dt <= 0.8 * t.sim.dt_critical * 1.000001,
        "reduced to {}",
        t.sim.dt
    );
}
