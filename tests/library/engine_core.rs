//! The engine core against analytic results and conservation laws (issue 2).

use shearbox::state::{BallMaterial, ParticleSet, Wall, WallSet};
use shearbox::{Simulation, StepConfig, TimeStep};

const KN: f64 = 1.0e6;
const R: f64 = 1.0e-3;
const RHO: f64 = 2650.0;

fn material(friction: f64) -> BallMaterial {
    BallMaterial {
        kn: KN,
        ks: KN,
        friction,
        density: RHO,
        rolling_friction: 0.0,
    }
}

fn undamped(dt: f64) -> StepConfig {
    StepConfig {
        timestep: TimeStep::Fixed(dt),
        damping: 0.0,
        rotation: false,
        ..StepConfig::default()
    }
}

/// Steps until the disks separate; returns (steps in contact, velocity after).
fn collide(sim: &mut Simulation, touching: impl Fn(&Simulation) -> bool) -> (u64, [f64; 2]) {
    let mut in_contact = 0;
    let mut seen = false;
    for _ in 0..1_000_000 {
        sim.step().unwrap();
        if touching(sim) {
            in_contact += 1;
            seen = true;
        } else if seen {
            break;
        }
    }
    (in_contact, sim.particles.vel[0])
}

#[test]
fn head_on_collision_of_two_disks_lasts_half_a_period_and_is_elastic() {
    let mut p = ParticleSet::default();
    let m = p.add_material(material(0.0));
    p.add([0.0, 0.0], R, m, 0);
    p.add([2.0 * R + 1e-5, 0.0], R, m, 0);
    let v0 = 0.1;
    p.vel[0] = [v0, 0.0];
    p.vel[1] = [-v0, 0.0];
    let mass = p.mass[0];
    // Reduced mass m/2 on the series stiffness k_n/2: duration π√(m*/k) = π√(m/k_n).
    let k = KN / 2.0;
    let duration = std::f64::consts::PI * (mass / 2.0 / k).sqrt();
    let dt = duration / 2000.0;
    let mut sim = Simulation::new(p, WallSet::default(), undamped(dt));
    let (steps, v_after) = collide(&mut sim, |s| {
        let d = s.particles.pos[1][0] - s.particles.pos[0][0];
        d < 2.0 * R
    });
    let measured = steps as f64 * dt;
    // ±1 step of counting is 0.05% of the duration, well inside the 1% asked.
    assert!(
        (measured / duration - 1.0).abs() < 0.01,
        "{measured} vs {duration}"
    );
    let restitution = -v_after[0] / v0;
    eprintln!(
        "collision: duration ratio {}, restitution {restitution}",
        measured / duration
    );
    assert!(
        (restitution - 1.0).abs() < 0.01,
        "restitution {restitution}"
    );
}

#[test]
fn disk_bouncing_on_a_wall_uses_the_series_stiffness() {
    let mut p = ParticleSet::default();
    let m = p.add_material(material(0.0));
    p.add([0.0, R + 1e-5], R, m, 0);
    let v0 = 0.1;
    p.vel[0] = [0.0, -v0];
    let mass = p.mass[0];
    let kw = 2.0 * KN;
    let k = KN * kw / (KN + kw);
    let duration = std::f64::consts::PI * (mass / k).sqrt();
    let dt = duration / 2000.0;
    let mut walls = WallSet::default();
    // Listed left to right, its left normal points up: a one-sided floor.
    walls.add(Wall::new(
        "floor",
        vec![[-0.01, 0.0], [0.01, 0.0]],
        kw,
        kw,
        0.0,
    ));
    let mut sim = Simulation::new(p, walls, undamped(dt));
    let (steps, v_after) = collide(&mut sim, |s| s.particles.pos[0][1] < R);
    let measured = steps as f64 * dt;
    assert!(
        (measured / duration - 1.0).abs() < 0.01,
        "{measured} vs {duration}"
    );
    assert!(
        (v_after[1] / v0 - 1.0).abs() < 0.01,
        "restitution {}",
        v_after[1] / v0
    );
}

/// A disk resting on a wall inclined at θ, under gravity, held without rotation so it
/// slides like a block.
fn incline(theta_deg: f64, mu: f64, steps: u64) -> (f64, f64) {
    let th = theta_deg.to_radians();
    let g = 9.81;
    let mut p = ParticleSet::default();
    let m = p.add_material(material(mu));
    let kw = 1.0e8;
    // Start at the static overlap m g cos θ / k so no normal oscillation masks the slide.
    let mass = RHO * std::f64::consts::PI * R * R;
    let k = KN * kw / (KN + kw);
    let overlap = mass * g * th.cos() / k;
    let nrm = [-th.sin(), th.cos()];
    let d = R - overlap;
    p.add([nrm[0] * d, nrm[1] * d], R, m, 0);
    let mut walls = WallSet::default();
    let a = [-0.1 * th.cos(), -0.1 * th.sin()];
    let b = [0.1 * th.cos(), 0.1 * th.sin()];
    walls.add(Wall::new("slope", vec![a, b], kw, kw, 1.0));
    let mut cfg = undamped(0.0);
    cfg.gravity = Some([0.0, -g]);
    cfg.timestep = TimeStep::Auto { safety: 0.5 };
    let mut sim = Simulation::new(p, walls, cfg);
    let dir = [th.cos(), th.sin()];
    let along = |s: &Simulation| s.particles.vel[0][0] * dir[0] + s.particles.vel[0][1] * dir[1];
    sim.run(steps / 2).unwrap();
    let (t1, v1) = (sim.time, along(&sim));
    sim.run(steps / 2).unwrap();
    let (t2, v2) = (sim.time, along(&sim));
    // Down-slope acceleration (positive = sliding down).
    (-(v2 - v1) / (t2 - t1), v2)
}

#[test]
fn disk_slides_down_an_incline_at_g_sin_minus_mu_cos() {
    let (theta, mu) = (30.0f64, 0.2);
    // 4000 steps of 45 µs: 0.18 s, 5 cm down a 10 cm half-slope.
    let (acc, _) = incline(theta, mu, 4_000);
    let th = theta.to_radians();
    let expected = 9.81 * (th.sin() - mu * th.cos());
    eprintln!("incline: {acc} vs {expected}");
    assert!((acc / expected - 1.0).abs() < 0.01, "{acc} vs {expected}");
}

#[test]
fn disk_sticks_on_an_incline_flatter_than_its_friction_angle() {
    // tan 20° = 0.364 < μ = 0.5: the shear spring holds it, the velocity stays at the
    // level of the elastic creep (micrometres per second), nowhere near sliding.
    let (acc, v) = incline(20.0, 0.5, 4_000);
    let sliding = 9.81 * (20f64.to_radians().sin() - 0.5 * 20f64.to_radians().cos());
    assert!(sliding < 0.0);
    assert!(acc.abs() < 0.01 * 9.81, "acceleration {acc}");
    assert!(v.abs() < 1e-3, "velocity {v}");
}

/// A box of frictionless walls, listed anticlockwise (normals inwards).
fn closed_box(w: f64, h: f64, kw: f64) -> WallSet {
    let mut walls = WallSet::default();
    walls.add(Wall::new("bottom", vec![[0.0, 0.0], [w, 0.0]], kw, kw, 0.0));
    walls.add(Wall::new("right", vec![[w, 0.0], [w, h]], kw, kw, 0.0));
    walls.add(Wall::new("top", vec![[w, h], [0.0, h]], kw, kw, 0.0));
    walls.add(Wall::new("left", vec![[0.0, h], [0.0, 0.0]], kw, kw, 0.0));
    walls
}

fn lattice(p: &mut ParticleSet, m: u16, nx: usize, ny: usize, spacing: f64, jitter_seed: u64) {
    let mut rng = shearbox::rng::Rng::new(jitter_seed);
    for iy in 0..ny {
        for ix in 0..nx {
            let r = R * rng.uniform_in(0.8, 1.0);
            p.add(
                [spacing * (ix as f64 + 0.5), spacing * (iy as f64 + 0.5)],
                r,
                m,
                0,
            );
        }
    }
}

#[test]
fn pile_at_rest_on_a_floor_weighs_its_weight() {
    let mut p = ParticleSet::default();
    let m = p.add_material(material(0.5));
    lattice(&mut p, m, 10, 8, 2.2 * R, 1);
    let weight: f64 = p.mass.iter().sum::<f64>() * 9.81;
    let walls = closed_box(10.0 * 2.2 * R, 0.1, 1.0e7);
    let cfg = StepConfig {
        damping: 0.7,
        gravity: Some([0.0, -9.81]),
        ..StepConfig::default()
    };
    let mut sim = Simulation::new(p, walls, cfg);
    sim.run(60_000).unwrap();
    let floor = sim.walls.by_name("bottom").unwrap();
    let reaction = -sim.walls.walls[floor].force[1];
    let side: f64 = ["left", "right"]
        .iter()
        .map(|n| sim.walls.walls[sim.walls.by_name(n).unwrap()].force[1].abs())
        .sum();
    assert!(
        side < 1e-9 * weight,
        "frictionless side walls carry no weight: {side}"
    );
    // Once at rest the floor carries everything (the residual imbalance of local damping
    // at rest is far below 0.1%).
    eprintln!(
        "pile: reaction/weight - 1 = {:.3e}",
        reaction / weight - 1.0
    );
    assert!(
        (reaction / weight - 1.0).abs() < 1e-3,
        "reaction {reaction} vs weight {weight}"
    );
}

fn gas(n_side: usize, friction: f64, seed: u64) -> Simulation {
    let mut p = ParticleSet::default();
    let m = p.add_material(material(friction));
    lattice(&mut p, m, n_side, n_side, 4.0 * R, seed);
    let mut rng = shearbox::rng::Rng::new(seed + 100);
    for v in p.vel.iter_mut() {
        *v = [rng.uniform_in(-0.5, 0.5), rng.uniform_in(-0.5, 0.5)];
    }
    let side = n_side as f64 * 4.0 * R;
    let walls = closed_box(side, side, 2.0 * KN);
    let cfg = StepConfig {
        timestep: TimeStep::Auto { safety: 0.3 },
        energy: true,
        rotation: true,
        ..StepConfig::default()
    };
    Simulation::new(p, walls, cfg)
}

#[test]
fn undamped_gas_conserves_energy_over_1e5_steps() {
    let mut sim = gas(18, 0.0, 5); // 324 disks
    sim.step().unwrap();
    let e0 = sim.energy.total_held();
    let mut worst: f64 = 0.0;
    for _ in 0..100 {
        sim.run(1000).unwrap();
        worst = worst.max((sim.energy.total_held() / e0 - 1.0).abs());
    }
    assert!(sim.steps >= 100_000);
    eprintln!(
        "gas: worst energy drift {worst:.3e} over {} steps",
        sim.steps
    );
    assert!(worst < 0.005, "energy drift {worst}");
}

#[test]
fn damped_compression_balances_its_energy_ledger() {
    // A frictional gas squeezed by the top wall: the wall's work must reappear as kinetic
    // and strain energy plus friction and damping losses.
    let mut sim = gas(14, 0.5, 9);
    sim.config.damping = 0.7;
    let top = sim.walls.by_name("top").unwrap();
    sim.walls.walls[top].velocity = [0.0, -0.5];
    let side = 14.0 * 4.0 * R;
    while sim.walls.walls[top].vertices[0][1] > 0.6 * side {
        sim.step().unwrap();
    }
    let e = sim.energy;
    assert!(e.boundary > 0.0 && e.strain > 0.0 && e.damping > 0.0 && e.friction > 0.0);
    let err = e.balance_error().abs() / e.boundary;
    eprintln!("damped compression: balance error {err:.3e} of the work; {e:?}");
    assert!(
        err < 0.01,
        "balance error {err} of the work done; ledger {e:?}"
    );
}

fn run_with_threads(threads: usize) -> Vec<[f64; 2]> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| {
        // 3600 disks: several force and integration chunks, so two threads really split
        // the work.
        let mut sim = gas(60, 0.5, 11);
        sim.config.damping = 0.7;
        sim.config.gravity = Some([0.0, -9.81]);
        sim.run(400).unwrap();
        let mut out = sim.particles.pos.clone();
        out.extend(sim.particles.vel.iter().copied());
        out.push([sim.energy.kinetic, sim.energy.strain]);
        out
    })
}

#[test]
fn one_and_two_threads_give_identical_histories() {
    let a = run_with_threads(1);
    let b = run_with_threads(2);
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(x[0].to_bits(), y[0].to_bits());
        assert_eq!(x[1].to_bits(), y[1].to_bits());
    }
}

#[test]
fn checkpoint_round_trip_resumes_bit_identically() {
    let mut a = gas(20, 0.5, 3);
    a.config.damping = 0.7;
    a.run(300).unwrap();
    let saved = serde_json::to_string(&a).unwrap();
    a.run(300).unwrap();
    let mut b: Simulation = serde_json::from_str(&saved).unwrap();
    b.run(300).unwrap();
    for (x, y) in a.particles.pos.iter().zip(&b.particles.pos) {
        assert_eq!(x, y);
    }
    assert_eq!(a.energy, b.energy);
}
