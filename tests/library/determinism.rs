//! Determinism and exact resumption (issues 2 and 8): the same scene and seed give
//! bit-identical results on one thread and on two, through genesis, bonding and crack
//! formation; a run stopped, written to a checkpoint and resumed continues exactly as one
//! that never stopped.

use shearbox::labs::common::Silent;
use shearbox::labs::direct_shear::{DirectShear, Phase};
use shearbox::labs::uniaxial::{self, UniaxialSpec};
use shearbox::material::RockMaterial;
use shearbox::scene::{Quality, presets};

fn in_pool<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    // Chunks of 64 items, one per task, so a sample of a thousand disks is really shared
    // between two threads.
    shearbox::step::parallel::set_granularity(64, 1);
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(f)
}

#[test]
fn a_bonded_sample_cracks_identically_on_one_and_two_threads() {
    let run = || {
        let mut spec = UniaxialSpec::study(RockMaterial::hawkesbury_table1(), 5);
        spec.sample.width_mm = 6.0;
        spec.sample.height_mm = 12.0;
        uniaxial::run(&spec, &mut Silent).unwrap()
    };
    let a = in_pool(1, run);
    let b = in_pool(2, run);
    assert!(
        a.cracks_tensile + a.cracks_shear > 20,
        "the test must break bonds"
    );
    assert_eq!(a.records.len(), b.records.len());
    for (x, y) in a.records.iter().zip(&b.records) {
        assert_eq!(x.axial_stress_mpa.to_bits(), y.axial_stress_mpa.to_bits());
        assert_eq!(x.lateral_strain.to_bits(), y.lateral_strain.to_bits());
        assert_eq!(
            (x.cracks_tensile, x.cracks_shear),
            (y.cracks_tensile, y.cracks_shear)
        );
    }
    assert_eq!(a.ucs_mpa.to_bits(), b.ucs_mpa.to_bits());
}

/// A 40 mm × 16 mm saw-tooth specimen at 3 MPa, 0.6 mm of shear: cracks form. Its genesis
/// is built once and shared by the tests below (a copy is exact, see the last test; the
/// genesis itself is checked on one and two threads by the uniaxial test above, whose
/// sample is built the same way).
fn small_shear() -> DirectShear {
    static SPECIMEN: std::sync::OnceLock<shearbox::specimens::Specimen> =
        std::sync::OnceLock::new();
    let mut s = presets::preset("sawtooth25-genesis").unwrap();
    s.quality = Quality::Draft;
    s.specimen.length_mm = 40.0;
    s.specimen.height_mm = 16.0;
    s.test.normal_stress_mpa = 3.0;
    s.test.max_shear_mm = 0.6;
    s.output.energy = true;
    let spec = s.resolve("test").unwrap();
    let specimen = SPECIMEN
        .get_or_init(|| shearbox::specimens::build(&spec.specimen).unwrap())
        .clone();
    DirectShear::mount(spec, specimen).unwrap()
}

#[test]
fn a_shear_test_resumed_from_a_checkpoint_matches_one_that_never_stopped() {
    in_pool(2, || {
        let mut a = small_shear();
        while a.phase != Phase::Shearing || a.history.len() < 10 {
            a.advance(1_000).unwrap();
        }
        assert_eq!(a.phase, Phase::Shearing, "stop mid-shear");
        let saved = serde_json::to_string(&a).unwrap();
        while a.advance(50_000).unwrap() != Phase::Finished {}
        let mut b: DirectShear = serde_json::from_str(&saved).unwrap();
        // Resumed in chunks of another size: records fall on fixed steps, not on calls.
        while b.advance(7_777).unwrap() != Phase::Finished {}
        assert!(a.history.len() > 20);
        assert_eq!(a.history, b.history, "history after resuming");
        assert_eq!(a.sim.particles.pos, b.sim.particles.pos);
        assert_eq!(a.sim.cracks.cracks, b.sim.cracks.cracks);
        assert_eq!(a.sim.energy, b.sim.energy);
    });
}

#[test]
fn a_shear_test_is_identical_on_one_and_two_threads() {
    let run = || {
        let mut t = small_shear();
        while t.advance(100_000).unwrap() != Phase::Finished {}
        (t.history, t.sim.cracks.cracks)
    };
    let (h1, c1) = in_pool(1, run);
    let (h2, c2) = in_pool(2, run);
    assert!(
        !c1.is_empty(),
        "no crack formed: the test would not cover their order"
    );
    assert_eq!(h1, h2);
    assert_eq!(c1, c2);
}

/// A preset at draft on a 30 × 12 mm specimen, 0.2 mm of shear: a few hundred disks.
fn small_draft_spec(preset: &str) -> shearbox::labs::direct_shear::ShearSpec {
    let mut s = presets::preset(preset).unwrap();
    s.quality = Quality::Draft;
    s.specimen.length_mm = 30.0;
    s.specimen.height_mm = 12.0;
    s.test.max_shear_mm = 0.2;
    s.resolve("test").unwrap()
}

#[test]
fn one_genesis_serves_several_tests_exactly_as_fresh_ones() {
    let spec = small_draft_spec("planar-genesis");
    let specimen = shearbox::specimens::build(&spec.specimen).unwrap();
    let finish = |mut t: DirectShear| {
        while t.advance(100_000).unwrap() != Phase::Finished {}
        t.history
    };
    let fresh = finish(DirectShear::prepare(spec.clone()).unwrap());
    let a = finish(DirectShear::mount(spec.clone(), specimen.clone()).unwrap());
    let b = finish(DirectShear::mount(spec, specimen).unwrap());
    assert_eq!(fresh, a);
    assert_eq!(a, b);
}

/// Outside any thread pool (a script's main thread, a test harness) a stage runs as a plain
/// loop over the same chunks (`step::parallel::serial`), inside a two-thread pool in
/// parallel: positions, velocities and the energy ledger agree to the bit.
#[test]
fn a_model_stepped_outside_any_pool_matches_two_threads_to_the_bit() {
    let run = || {
        let mut s = shearbox::bench::dense_packing(2_000, 3);
        s.config.energy = true;
        s.run(400).unwrap();
        s
    };
    let inside = in_pool(2, run);
    assert!(
        rayon::current_thread_index().is_none(),
        "the harness thread is outside"
    );
    let outside = run();
    let bits = |s: &shearbox::Simulation| -> Vec<u64> {
        let p = &s.particles;
        p.pos
            .iter()
            .chain(&p.vel)
            .flat_map(|v| [v[0].to_bits(), v[1].to_bits()])
            .chain(p.omega.iter().map(|w| w.to_bits()))
            .collect()
    };
    assert_eq!(bits(&inside), bits(&outside));
    let e = |s: &shearbox::Simulation| {
        [
            s.energy.kinetic,
            s.energy.strain,
            s.energy.friction,
            s.energy.damping,
        ]
        .map(f64::to_bits)
    };
    assert_eq!(e(&inside), e(&outside));
    assert!(
        outside.energy.friction > 0.0,
        "the contacts slipped: the ledger was exercised"
    );
}

/// Rolling resistance on every contact of a dense packing: its pass runs in parallel
/// chunks (`forces::rolling_pass`) and applies them in table order, so one thread, two
/// threads and a plain loop outside any pool agree to the bit, energy ledger included.
#[test]
fn rolling_contacts_step_identically_on_one_and_two_threads_and_outside_a_pool() {
    let run = || {
        let mut s = shearbox::bench::dense_packing(2_000, 3);
        s.particles.materials[0].rolling_friction = 0.3;
        s.invalidate();
        s.config.energy = true;
        s.run(400).unwrap();
        s
    };
    let bits = |s: &shearbox::Simulation| -> Vec<u64> {
        let p = &s.particles;
        let e = &s.energy;
        p.pos
            .iter()
            .chain(&p.vel)
            .flat_map(|v| [v[0].to_bits(), v[1].to_bits()])
            .chain(p.omega.iter().map(|w| w.to_bits()))
            .chain(s.contacts.rolling.iter().map(|r| r.state.moment.to_bits()))
            .chain([e.kinetic, e.strain, e.friction, e.damping].map(f64::to_bits))
            .collect()
    };
    let one = in_pool(1, run);
    let two = in_pool(2, run);
    let outside = run();
    let rolling = one.contacts.rolling.iter().filter(|e| e.alive).count();
    assert!(
        rolling > 2_000,
        "{rolling} rolling contacts: the pass must be split into many chunks"
    );
    assert!(one.energy.friction > 0.0, "the contacts slipped");
    assert_eq!(bits(&one), bits(&two));
    assert_eq!(bits(&one), bits(&outside));
}

/// The AVX2 + FMA copies of the contact, bond and integration loops (`step::simd`) give the
/// baseline copies' numbers to the bit, through consolidation, shear, cracks and the
/// energy ledger: the same results on any x86-64 CPU. (Where the CPU lacks AVX2 both runs
/// take the baseline copy and the comparison is empty; the test says so.)
#[test]
fn the_wide_copy_of_the_hot_loops_matches_the_baseline_to_the_bit() {
    use shearbox::step::simd;
    if !simd::available() {
        eprintln!("this CPU has no AVX2 + FMA: only the baseline copy exists here");
    }
    let run = |wide: bool| {
        // Other tests of this binary may step meanwhile on whichever copy is chosen: by
        // what this test checks, their numbers do not depend on it.
        simd::set_wide(wide);
        in_pool(2, || {
            let mut t = small_shear();
            while t.advance(100_000).unwrap() != Phase::Finished {}
            t
        })
    };
    let base = run(false);
    let wide = run(true);
    simd::set_wide(true);
    assert!(
        !base.sim.cracks.cracks.is_empty(),
        "no crack formed: the bond and crack paths would go unchecked"
    );
    assert_eq!(base.history, wide.history);
    assert_eq!(base.sim.cracks.cracks, wide.sim.cracks.cracks);
    assert_eq!(base.sim.particles.pos, wide.sim.particles.pos);
    assert_eq!(base.sim.particles.omega, wide.sim.particles.omega);
    assert_eq!(base.sim.energy, wide.sim.energy);
}

/// The critical step's stiffness sums of the particles of `t`, as one pass over the pair
/// lists in order adds them: the sequential code the per-particle gather replaced
/// (`step::timestep::stiffness_sums`), kept here as the reference it must match.
fn stiffness_in_list_order(sim: &shearbox::step::Simulation) -> (Vec<f64>, Vec<f64>) {
    let p = &sim.particles;
    let joints: &[_] = if sim.config.joint_rules.is_empty() {
        &[]
    } else {
        &sim.config.joints
    };
    let (mut kt, mut kr) = (vec![0.0; p.len()], vec![0.0; p.len()]);
    for c in &sim.contacts.contacts {
        let (i, j) = (c.i as usize, c.j as usize);
        let pp = sim.contacts.props(c);
        let mut k = pp.kn.max(pp.ks);
        for sj in joints {
            k = k.max(sj.kn_per_area.max(sj.ks_per_area) * sj.area(p.radius[i], p.radius[j]));
        }
        kt[i] += k;
        kt[j] += k;
        kr[i] += pp.ks * p.radius[i] * p.radius[i];
        kr[j] += pp.ks * p.radius[j] * p.radius[j];
    }
    for b in sim.bonds.bonds.iter().filter(|b| !b.broken) {
        let (i, j) = (b.i as usize, b.j as usize);
        let ka = b.kn.max(b.ks) * b.area();
        let krot = b.kn * b.second_moment();
        kt[i] += ka;
        kt[j] += ka;
        kr[i] += krot + b.ks * b.area() * p.radius[i] * p.radius[i];
        kr[j] += krot + b.ks * b.area() * p.radius[j] * p.radius[j];
    }
    for wc in &sim.wall_contacts {
        let b = wc.ball as usize;
        let m = &p.materials[p.material[b] as usize];
        let w = &sim.walls.walls[wc.wall as usize];
        let kn = shearbox::laws::linear::series(m.kn, w.kn);
        let ks = shearbox::laws::linear::series(m.ks, w.ks);
        kt[b] += kn.max(ks);
        kr[b] += ks * p.radius[b] * p.radius[b];
    }
    for k in 0..p.len() {
        let m = &p.materials[p.material[k] as usize];
        kt[k] = kt[k].max(m.kn.max(m.ks));
        kr[k] = kr[k].max(m.ks * p.radius[k] * p.radius[k]);
    }
    (kt, kr)
}

/// The time step is re-estimated at every neighbour rebuild from each particle's summed
/// stiffnesses, gathered per particle in parallel chunks; a step whose last bit moved
/// would change every number after it. So the sums must have the bits of one pass over the
/// lists in order, at any thread count: checked mid-shear on the cracking saw-tooth (its
/// bonds, some broken since the last rebuild, its walls) and on a smooth joint on a plane
/// (its joint properties enter every contact's stiffness).
#[test]
fn the_time_step_s_stiffness_sums_have_the_bits_of_a_pass_over_the_pair_lists() {
    use shearbox::step::{pair_index::PairIndex, timestep};
    let check = |sim: &shearbox::step::Simulation, what: &str| {
        let n = sim.particles.len();
        let contacts = PairIndex::build(n, sim.contacts.contacts.iter().map(|c| (c.i, c.j)));
        let bonds = PairIndex::build(n, sim.bonds.bonds.iter().map(|b| (b.i, b.j)));
        let joints: &[_] = if sim.config.joint_rules.is_empty() {
            &[]
        } else {
            &sim.config.joints
        };
        let s = timestep::stiffness_sums(
            &sim.particles,
            &sim.contacts,
            &sim.bonds,
            &sim.wall_contacts,
            &sim.walls,
            joints,
            &contacts,
            &bonds,
        );
        let (kt, kr) = stiffness_in_list_order(sim);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(
            bits(&s.translational),
            bits(&kt),
            "{what}: translational sums"
        );
        assert_eq!(bits(&s.rotational), bits(&kr), "{what}: rotational sums");
        // The particle that sets the step: the first with the smallest, as a pass finds it.
        let reference = timestep::Stiffness {
            translational: kt,
            rotational: kr,
        };
        let p = &sim.particles;
        let mut first: Option<(f64, usize)> = None;
        for k in 0..n {
            if p.inv_mass[k] == 0.0 {
                continue;
            }
            let mut dt = (1.0 / (p.inv_mass[k] * reference.translational[k])).sqrt();
            if sim.config.rotation && p.inv_inertia[k] > 0.0 {
                dt = dt.min((1.0 / (p.inv_inertia[k] * reference.rotational[k])).sqrt());
            }
            if first.is_none_or(|(b, _)| dt < b) {
                first = Some((dt, k));
            }
        }
        let got = timestep::critical(p, &s, sim.config.rotation).unwrap();
        assert_eq!(
            (got.0.to_bits(), got.1),
            (first.unwrap().0.to_bits(), first.unwrap().1)
        );
        assert!(
            !sim.bonds.bonds.is_empty() || what.contains("smooth"),
            "{what}: no bonds"
        );
    };
    in_pool(2, || {
        let mut t = small_shear();
        while t.sim.cracks.cracks.is_empty() || t.sim.bonds.bonds.iter().all(|b| !b.broken) {
            assert_ne!(t.advance(2_000).unwrap(), Phase::Finished, "no bond broke");
        }
        check(&t.sim, "saw-tooth mid-shear");
        let spec = small_draft_spec("planar-smooth-joint");
        let specimen = shearbox::specimens::build(&spec.specimen).unwrap();
        let mut j = DirectShear::mount(spec, specimen).unwrap();
        while j.phase != Phase::Shearing {
            j.advance(2_000).unwrap();
        }
        assert!(
            !j.sim.config.joint_rules.is_empty(),
            "the scene has no joint rule"
        );
        check(&j.sim, "smooth joint on a plane");
    });
}
