//! How much the particles' order in memory costs a step: the bench's dense packing
//! (`shearbox::bench::dense_packing`, built row by row, so neighbours sit close in memory)
//! against the same packing with its particles in a random order (as a genesis that draws
//! positions uniformly leaves them), one thread, alternating, best of ROUNDS:
//! `cargo run --release --example particle_order -- SIZES ROUNDS WORK`
//! (e.g. `10000,40000,160000 3 4000000`).
use std::time::Instant;

use shearbox::Simulation;
use shearbox::bench::dense_packing;
use shearbox::rng::Rng;
use shearbox::state::ParticleSet;

/// The same packing, its particles permuted at random (positions, radii, velocities).
fn shuffled(sim: &Simulation) -> Simulation {
    let p = &sim.particles;
    let mut order: Vec<usize> = (0..p.len()).collect();
    let mut rng = Rng::new(7);
    for k in (1..order.len()).rev() {
        order.swap(k, rng.below(k + 1));
    }
    let mut q = ParticleSet::default();
    for m in &p.materials {
        q.add_material(*m);
    }
    for &k in &order {
        let n = q.add(p.pos[k], p.radius[k], p.material[k], p.group[k]);
        q.vel[n] = p.vel[k];
    }
    Simulation::new(q, sim.walls.clone(), sim.config.clone())
}

fn timed(sim: &Simulation, steps: u64) -> f64 {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let mut s = sim.clone();
    pool.install(|| {
        s.run(20).unwrap();
        let t = Instant::now();
        s.run(steps).unwrap();
        t.elapsed().as_secs_f64() / steps as f64
    })
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let sizes: Vec<usize> = args
        .get(1)
        .map(|s| s.split(',').map(|x| x.parse().unwrap()).collect())
        .unwrap_or(vec![10_000, 40_000, 160_000]);
    let rounds: usize = args.get(2).map(|s| s.parse().unwrap()).unwrap_or(3);
    let work: u64 = args.get(3).map(|s| s.parse().unwrap()).unwrap_or(4_000_000);
    println!("particles\tordered ms/step\tshuffled ms/step\tshuffled/ordered");
    for n in sizes {
        let a = dense_packing(n, 1);
        let b = shuffled(&a);
        let steps = (work / n as u64).max(10);
        let (mut ta, mut tb) = (f64::MAX, f64::MAX);
        for _ in 0..rounds {
            ta = ta.min(timed(&a, steps));
            tb = tb.min(timed(&b, steps));
        }
        println!("{n}\t{:.3}\t{:.3}\t{:.2}", ta * 1e3, tb * 1e3, tb / ta);
    }
}
