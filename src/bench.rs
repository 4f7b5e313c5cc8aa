//! Benchmark scenes and measurements for `shearbox bench`. Figures are ratios and rates
//! measured on this machine; nothing here asserts a time.

use std::time::Instant;

use crate::rng::Rng;
use crate::state::{BallMaterial, ParticleSet, WallSet};
use crate::step::StepError;
use crate::{Simulation, StepConfig, TimeStep};

/// A dense, slightly compressed polydisperse packing of `n` disks (triangular lattice,
/// radii 0.500–0.505 of the spacing, so every lattice neighbour touches with an overlap
/// under 1% of a radius: about three contacts per disk and nearly at rest) in a box,
/// with Hawkesbury-like stiffness, friction 0.5, local damping and random velocities.
pub fn dense_packing(n: usize, seed: u64) -> Simulation {
    let spacing = 0.35e-3;
    let cols = ((n as f64) * 2.0 / 3f64.sqrt()).sqrt().ceil() as usize;
    let rows = n.div_ceil(cols);
    let dy = spacing * 3f64.sqrt() / 2.0;
    let mut rng = Rng::new(seed);
    let mut p = ParticleSet::default();
    let m = p.add_material(BallMaterial::from_modulus(2.8e9, 1.45, 0.5, 2205.0));
    'fill: for r in 0..rows {
        for c in 0..cols {
            if p.len() == n {
                break 'fill;
            }
            let x = spacing * (c as f64 + 0.5 + 0.5 * (r % 2) as f64);
            let y = dy * (r as f64 + 0.5);
            let rad = spacing * rng.uniform_in(0.500, 0.505);
            let k = p.add([x, y], rad, m, 0);
            p.vel[k] = [rng.uniform_in(-1e-4, 1e-4), rng.uniform_in(-1e-4, 1e-4)];
        }
    }
    let w = spacing * (cols as f64 + 1.0);
    let h = dy * (rows as f64 + 1.0);
    let kw = 1.1 * p.materials[0].kn;
    let mut walls = WallSet::default();
    walls.add_vessel("box", &[[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]], kw, kw);
    let cfg = StepConfig {
        timestep: TimeStep::Auto { safety: 0.8 },
        damping: 0.7,
        rotation: true,
        ..StepConfig::default()
    };
    Simulation::new(p, walls, cfg)
}

#[derive(Clone, Debug)]
pub struct EngineBench {
    pub particles: usize,
    pub threads: usize,
    pub steps: u64,
    pub touching_contacts: usize,
    pub pairs_tracked: usize,
    pub seconds_per_step: f64,
    /// Touching contacts evaluated per second, whole run.
    pub contact_updates_per_s: f64,
    pub rebuilds: u64,
    /// The copy of the hot loops that ran (`step::simd::describe`).
    pub code: &'static str,
}

impl EngineBench {
    pub fn per_core(&self) -> f64 {
        self.contact_updates_per_s / self.threads as f64
    }

    pub fn seconds_per_step_per_particle(&self) -> f64 {
        self.seconds_per_step / self.particles as f64
    }
}

/// Times `steps` steps of a dense packing of `n` disks on `threads` threads, after a
/// warm-up that builds the lists and settles the first contacts, on the hot loops'
/// current copy (`step::simd`). The only error is the stop request (`shearbox::stop`),
/// which ends the timing like any other run.
pub fn engine(n: usize, threads: usize, steps: u64) -> Result<EngineBench, StepError> {
    engine_rolling(n, threads, steps, 0.0)
}

/// `engine` with rolling resistance μ_r on every contact of the packing (0: none): what
/// the option costs, side by side with the packing without it.
pub fn engine_rolling(
    n: usize,
    threads: usize,
    steps: u64,
    rolling_friction: f64,
) -> Result<EngineBench, StepError> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("thread pool");
    pool.install(|| {
        let mut sim = dense_packing(n, 1);
        if rolling_friction > 0.0 {
            sim.particles.materials[0].rolling_friction = rolling_friction;
            sim.invalidate();
        }
        sim.run(20)?;
        let touching = sim.contacts.touching();
        let pairs = sim.contacts.len();
        let rebuilds0 = sim.stage_times().rebuilds;
        let t = Instant::now();
        sim.run(steps)?;
        let secs = t.elapsed().as_secs_f64();
        Ok(EngineBench {
            particles: n,
            threads,
            steps,
            touching_contacts: touching,
            pairs_tracked: pairs,
            seconds_per_step: secs / steps as f64,
            contact_updates_per_s: touching as f64 * steps as f64 / secs,
            rebuilds: sim.stage_times().rebuilds - rebuilds0,
            code: crate::step::simd::describe(),
        })
    })
}
