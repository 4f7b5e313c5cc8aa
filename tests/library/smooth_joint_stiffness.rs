//! A smooth joint through the whole step pipeline has the stiffness it is given: a held,
//! loaded pair of disks across a block interface (shear box genesis's rule) carries
//! exactly k̄n·A·U_n once its formation fade has run, keeps its force over the end band,
//! and lets go beyond it (docs/model.md, "Smooth joint").

use shearbox::laws::smooth_joint::{FORMATION_PERIODS, HOLD_GAP};
use shearbox::laws::{JointRule, SmoothJointProps};
use shearbox::state::{BallMaterial, ParticleSet, WallSet};
use shearbox::{Simulation, StepConfig, TimeStep};

const R: f64 = 1.5e-4;

/// Disk i (lower block, group 0) at the origin and disk j (upper block, group 1) at `pj`,
/// both held in place, with the study's Table 3 joint on a horizontal profile between them.
fn pair(pj: [f64; 2], dt: f64) -> (Simulation, SmoothJointProps) {
    let mut p = ParticleSet::default();
    let m = p.add_material(BallMaterial {
        kn: 1e8,
        ks: 1e8,
        friction: 0.5,
        density: 2650.0,
        rolling_friction: 0.0,
    });
    p.add([0.0, 0.0], R, m, 0);
    p.add(pj, R, m, 1);
    p.fix(0);
    p.fix(1);
    let props = SmoothJointProps::from_mpa_per_mm(200.0, 50.0, 0.78);
    let config = StepConfig {
        timestep: TimeStep::Fixed(dt),
        damping: 0.0,
        rotation: false,
        joints: vec![props],
        joint_rules: vec![JointRule::BlockInterface {
            upper: 1,
            lower: 0,
            profile: vec![[-1.0, R], [1.0, R]],
            joint: 0,
            window: 0.0,
        }],
        ..StepConfig::default()
    };
    (Simulation::new(p, WallSet::default(), config), props)
}

/// Vertical force on the upper disk after one more step with it at `pj`.
fn force_at(sim: &mut Simulation, pj: [f64; 2]) -> f64 {
    sim.particles.pos[1] = pj;
    sim.invalidate();
    sim.step().unwrap();
    sim.particles.force[1][1]
}

#[test]
fn a_held_joint_pair_has_exactly_the_declared_normal_stiffness() {
    let dt = 1e-8;
    let un = 4e-6;
    let (mut sim, props) = pair([0.0, 2.0 * R - un], dt);
    let declared = props.kn_per_area * props.area(R, R);
    let mass = sim.particles.mass[0];
    let period = 2.0 * std::f64::consts::PI * (0.5 * mass / declared).sqrt();
    let fade_steps = (FORMATION_PERIODS * period / dt).ceil() as usize;
    // Half way through the fade the pair carries about half its load: the transient is
    // real, and it is over after `fade_steps` (one step of slack for the first step,
    // which only detects the contact).
    for _ in 0..fade_steps / 2 {
        sim.step().unwrap();
    }
    let half = sim.particles.force[1][1] / (declared * un);
    assert!((0.4..0.6).contains(&half), "half-way share {half}");
    for _ in 0..fade_steps {
        sim.step().unwrap();
    }
    // Formed: two loads, one secant. Forces are ~1e3 N and the U_n step 3 µm, so 1e-9
    // relative is rounding only.
    let (u1, u2) = (un, 7e-6);
    let f1 = force_at(&mut sim, [0.0, 2.0 * R - u1]);
    let f2 = force_at(&mut sim, [0.0, 2.0 * R - u2]);
    let k = (f2 - f1) / (u2 - u1);
    assert!(
        (k / declared - 1.0).abs() < 1e-9,
        "stiffness {k} vs k̄n·A {declared}"
    );
    assert!((f2 / (declared * u2) - 1.0).abs() < 1e-9, "force {f2}");
}

#[test]
fn a_joint_contact_holds_over_its_end_band_and_lets_go_beyond_it() {
    let dt = 1e-8;
    // j offset sideways so that the faces still interpenetrate (U_n = 2 µm) while the
    // circles move apart: the distance between centres grows with the offset.
    let dy = 2.0 * R - 2e-6;
    let dx_for_gap = |gap: f64| (((2.0 * R + gap).powi(2)) - dy * dy).sqrt();
    let (mut sim, props) = pair([0.0, dy], dt);
    for _ in 0..2000 {
        sim.step().unwrap();
    }
    let full = props.kn_per_area * props.area(R, R) * 2e-6;
    assert!((sim.particles.force[1][1] / full - 1.0).abs() < 1e-9);
    // Apart by half the band: still the same joint force (U_n is the faces').
    let inside = force_at(&mut sim, [dx_for_gap(0.5 * HOLD_GAP * R), dy]);
    assert!(
        (inside / full - 1.0).abs() < 1e-9,
        "inside the band: {inside} vs {full}"
    );
    // Beyond the band: the contact has ended.
    let beyond = force_at(&mut sim, [dx_for_gap(1.5 * HOLD_GAP * R), dy]);
    assert_eq!(beyond, 0.0);
}

/// A free disk sliding at `vx` over a fixed one across a block interface, its face
/// interpenetrating by 2 µm, energy ledger on, until it is past the end band; returns the
/// ledger, the largest strain energy held, and whether it left through the band with the
/// faces still interpenetrating (else the faces parted first).
fn slide_off(vx: f64) -> (shearbox::step::energy::EnergyLedger, f64, bool) {
    let dt = 1e-8;
    let dy = 2.0 * R - 2e-6;
    let (mut sim, _) = pair([0.0, dy], dt);
    sim.particles.inv_mass[1] = 1.0 / sim.particles.mass[1];
    sim.particles.vel[1] = [vx, 0.0];
    sim.config.energy = true;
    let mut max_strain: f64 = 0.0;
    for _ in 0..100_000 {
        sim.step().unwrap();
        max_strain = max_strain.max(sim.energy.strain);
        let gap =
            (sim.particles.pos[1][0].powi(2) + sim.particles.pos[1][1].powi(2)).sqrt() - 2.0 * R;
        if gap > HOLD_GAP * R {
            // Past the band: the next force stage ends the contact.
            let loaded = sim.energy.strain > 0.0;
            sim.step().unwrap();
            return (sim.energy, max_strain, loaded);
        }
    }
    panic!("the disk never left the band");
}

/// The formation fade and the hold gap are the model's own energy source and sink, and the
/// ledger books them (`EnergyLedger::joint_formation`): the faded-in preload pushes the
/// free disk off, and either it slides out through the end band still loaded (20 m/s) or
/// the faces part first (2 m/s); the ledger closes in both.
#[test]
fn the_energy_ledger_books_the_formation_fade_and_the_hold_gap() {
    // Without the booking the error is of the order of the preload energy (at 20 m/s
    // 4.6e-6 J let in, 3.8e-6 J held at the exit; in the default scene the balance error
    // was 40-700% through consolidation). With it: rounding at the band's exit (1e-16 J),
    // and 1e-5 of the preload when the faces part (an O(dt) term of the step they part
    // in: halving dt halves it); the bounds are those with a margin of 5-10.
    for (vx, through_band, tol) in [(20.0, true, 1e-9), (2.0, false, 5e-5)] {
        let (e, max_strain, loaded) = slide_off(vx);
        assert_eq!(loaded, through_band, "{vx} m/s: how the contact ended");
        assert!(e.joint_formation > 0.0, "{vx} m/s: the fade is booked");
        assert_eq!(
            e.strain, 0.0,
            "{vx} m/s: nothing is held once the contact ended"
        );
        assert!(
            e.balance_error().abs() < tol * max_strain,
            "{vx} m/s: balance error {:e} against a preload energy {max_strain:e}",
            e.balance_error()
        );
    }
}
