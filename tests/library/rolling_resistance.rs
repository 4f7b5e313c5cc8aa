//! Rolling resistance (`laws::rolling`, docs/model.md "Rolling resistance") against the
//! closed-form motion of two touching disks turned against each other. Both disks are a
//! million million times heavier in translation than in rotation, so the normal force
//! between them (their overlap) stays what it was set to and only their spins move; they
//! turn in opposite senses at equal rates, so their surfaces do not slip at the contact and
//! the shear spring stays at zero: the rolling spring alone acts, on the relative rotation
//! θ = θ_j − θ_i, with I θ̈ = −2 M and M = k_r θ (elastic) or μ_r R̄ F_n (sliding).

use std::f64::consts::PI;

use shearbox::state::{BallMaterial, ParticleSet, WallSet};
use shearbox::{Simulation, StepConfig, TimeStep};

const KN: f64 = 1.0e6;
const R: f64 = 1.0e-3;
const RHO: f64 = 2650.0;
const OVERLAP: f64 = 1.0e-5;

struct Pair {
    sim: Simulation,
    inertia: f64,
    /// k_r = k_s R̄² with the pair's k_s (the balls' in series) and R̄ = R/2.
    kr: f64,
    /// μ_r R̄ F_n.
    cap: f64,
}

fn pair(rolling_friction: f64, omega0: f64, steps_per_period: f64) -> Pair {
    let mut p = ParticleSet::default();
    let m = p.add_material(BallMaterial {
        kn: KN,
        ks: KN,
        friction: 0.5,
        density: RHO,
        rolling_friction,
    });
    p.add([0.0, 0.0], R, m, 0);
    p.add([2.0 * R - OVERLAP, 0.0], R, m, 0);
    for k in 0..2 {
        p.inv_mass[k] *= 1e-12;
    }
    p.omega = vec![-omega0, omega0];
    let inertia = 1.0 / p.inv_inertia[0];
    let (kn, ks) = (KN / 2.0, KN / 2.0);
    let rbar = R / 2.0;
    let kr = ks * rbar * rbar;
    let cap = rolling_friction * rbar * kn * OVERLAP;
    let period = 2.0 * PI * (inertia / (2.0 * kr)).sqrt();
    let cfg = StepConfig {
        timestep: TimeStep::Fixed(period / steps_per_period),
        damping: 0.0,
        rotation: true,
        energy: true,
        resort_every: 0,
        ..StepConfig::default()
    };
    Pair {
        sim: Simulation::new(p, WallSet::default(), cfg),
        inertia,
        kr,
        cap,
    }
}

/// Steps until disk j's spin first changes sign; the time of the crossing, interpolated
/// linearly between the half steps its spin lives on.
fn first_stop(sim: &mut Simulation, max_steps: usize) -> f64 {
    let mut before = sim.particles.omega[1];
    for _ in 0..max_steps {
        sim.step().unwrap();
        let w = sim.particles.omega[1];
        assert_eq!(
            w.to_bits(),
            (-sim.particles.omega[0]).to_bits(),
            "the disks turn at equal and opposite rates"
        );
        if w <= 0.0 {
            // ω is a half-step value: ω(t − Δt/2) before, ω(t + Δt/2) now.
            let dt = sim.dt;
            let t_now = sim.time - 0.5 * dt;
            return t_now - dt * w / (w - before);
        }
        before = w;
    }
    panic!("the spin never stopped in {max_steps} steps");
}

#[test]
fn an_elastic_rolling_spring_turns_the_pair_back_after_a_quarter_period() {
    // Amplitude of the moment: k_r θ_max with θ_max = 2ω0/Ω, Ω² = 2k_r/I; ω0 chosen so
    // that it reaches half the cap (μ_r = 1).
    let probe = pair(1.0, 1.0, 400.0);
    let omega_osc = (2.0 * probe.kr / probe.inertia).sqrt();
    let omega0 = 0.5 * probe.cap * omega_osc / (2.0 * probe.kr);
    let mut t = pair(1.0, omega0, 400.0);
    let stop = first_stop(&mut t.sim, 1000);
    // The springs take each step's increment from the velocities the step starts with
    // (those that brought the disks to where they are, x₀ = x₋₁ + v₋½ Δt), so the spins
    // given at t = 0 have already turned the spring through one step: it started at −Δt.
    let quarter = 0.5 * PI / omega_osc - t.sim.dt;
    // Central differences shorten the period by x/24, x = (Ω Δt)² = (2π/400)²: 1e-5; the
    // interpolation of the crossing between half steps is second order in Δt as well.
    // 1e-4 leaves a decade for both.
    assert!(
        (stop / quarter - 1.0).abs() < 1e-4,
        "stopped at {stop:e} s, quarter period less a step {quarter:e} s"
    );
    let e = &t.sim.energy;
    assert!(
        e.friction == 0.0,
        "elastic: nothing slid ({:e} J)",
        e.friction
    );
    assert!(e.strain > 0.0);
    // The scheme's kinetic energy, ½ I ω₋ω₊, makes the balance exact for a linear spring:
    // what is left is round-off.
    assert!(
        e.balance_error().abs() < 1e-9 * e.initial,
        "balance {:e} of {:e} J",
        e.balance_error(),
        e.initial
    );
    let fs = t.sim.contacts.contacts[0].fs;
    assert!(
        fs.abs() < 1e-9 * t.cap / R,
        "no tangential slip, so no shear force: {fs:e} N"
    );
}

#[test]
fn a_sliding_rolling_contact_stops_the_pair_at_its_capped_moment() {
    let probe = pair(0.01, 1.0, 400.0);
    // ω0 such that the elastic moment would reach forty times the cap: the contact slides
    // at once and decelerates each disk at cap/I.
    let omega_osc = (2.0 * probe.kr / probe.inertia).sqrt();
    let omega0 = 40.0 * probe.cap * omega_osc / (2.0 * probe.kr);
    let mut t = pair(0.01, omega0, 400.0);
    let steps = (probe.inertia * omega0 / probe.cap / t.sim.dt * 1.2) as usize;
    let stop = first_stop(&mut t.sim, steps);
    // Sliding from the start the disks stop at I ω0 / cap; the elastic ramp to the cap
    // (θ = cap/k_r at a relative rate 2ω0, while the moment averages half the cap) delays
    // that by half its length.
    let ramp = t.cap / t.kr / (2.0 * omega0);
    let expected = t.inertia * omega0 / t.cap + 0.5 * ramp;
    // The ramp is 1/80 of a quarter period here, a few steps; the step resolves the
    // crossing to second order: 1e-3 covers the ramp's shape within its few steps.
    assert!(
        (stop / expected - 1.0).abs() < 1e-3,
        "stopped at {stop:e} s, expected {expected:e} s"
    );
    // At the cap, which follows F_n: the disks are heavy, not fixed, and their overlap
    // creeps by parts in 10⁹ over the run.
    let m = t.sim.contacts.rolling[0].state.moment;
    assert!(
        (m.abs() / t.cap - 1.0).abs() < 1e-6,
        "the moment sits at the cap: {m:e}"
    );
    let e = &t.sim.energy;
    // The spins' energy, I ω0² for the two, went into the slip but for the rolling
    // spring's, at the cap, and what spin is left within the last step (a step of the
    // deceleration, ω ≤ cap Δt / I): together far below a thousandth here.
    let spin = t.inertia * omega0 * omega0;
    let spring = 0.5 * t.cap * t.cap / t.kr;
    assert!(
        (e.friction - (spin - spring)).abs() < 1e-3 * spin,
        "slip {:e} J of the spins' {spin:e} J",
        e.friction
    );
    assert!(
        e.balance_error().abs() < 1e-9 * e.initial,
        "balance {:e} of {:e} J",
        e.balance_error(),
        e.initial
    );
}

#[test]
fn without_rolling_friction_the_pair_spins_on_untouched() {
    let mut t = pair(0.0, 10.0, 400.0);
    for _ in 0..200 {
        t.sim.step().unwrap();
    }
    assert!(
        t.sim.contacts.rolling.is_empty(),
        "the study's model has no rolling contacts"
    );
    assert_eq!(t.sim.particles.omega, vec![-10.0, 10.0]);
}
