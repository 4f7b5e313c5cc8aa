//! Two threads against one, stage by stage, on the README's main job (the draft default
//! scene, sheared) and on dense packings, for the parallel stages' granularity given:
//! `cargo run --release --example thread_scaling -- STEPS CHUNK:MIN_CHUNKS …`
//! (e.g. `20000 2048:4 512:2 256:1`). The same start state runs on one thread and on two,
//! back to back, and the two end states must agree to the bit.
use std::time::Instant;

use shearbox::Simulation;
use shearbox::labs::direct_shear::{DirectShear, Phase};
use shearbox::scene::{Quality, presets};

fn timed(sim: &Simulation, threads: usize, steps: u64) -> (f64, Simulation) {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    let mut s = sim.clone();
    pool.install(|| {
        s.run(50).unwrap();
        let t = Instant::now();
        s.run(steps).unwrap();
        (t.elapsed().as_secs_f64(), s)
    })
}

fn compare(what: &str, sim: &Simulation, steps: u64) {
    let (t1, a) = timed(sim, 1, steps);
    let (t2, b) = timed(sim, 2, steps);
    let same = a.particles.pos == b.particles.pos && a.particles.vel == b.particles.vel;
    let st = |s: &Simulation| {
        let t = s.stage_times();
        format!(
            "nb {:.2} ct {:.2} bd {:.2} wl {:.2} in {:.2} rc {:.2}",
            t.neighbours.as_secs_f64(),
            t.contacts.as_secs_f64(),
            t.bonds.as_secs_f64(),
            t.walls.as_secs_f64(),
            t.integrate.as_secs_f64(),
            t.records.as_secs_f64()
        )
    };
    // Pair updates a step: every contact the law evaluates (touching) and every intact
    // bond, as `shearbox bench` counts contacts.
    let pairs = (sim.contacts.touching() + sim.intact_bonds()) as f64;
    let n = sim.particles.len() as f64;
    println!(
        "{what:<28} {:>7} disks  1 thread {:>8.1} µs/step  2 threads {:>8.1} µs/step  ×{:.2}  {}",
        sim.particles.len(),
        1e6 * t1 / steps as f64,
        1e6 * t2 / steps as f64,
        t1 / t2,
        if same { "identical" } else { "DIFFER" }
    );
    println!(
        "    {:.0} contacts + bonds a step: {:.1} / {:.1} M pair updates/s, {:.1} / {:.1} M particle-steps/s (1 / 2 threads)",
        pairs,
        pairs * steps as f64 / t1 / 1e6,
        pairs * steps as f64 / t2 / 1e6,
        n * steps as f64 / t1 / 1e6,
        n * steps as f64 / t2 / 1e6
    );
    println!("    1: {}\n    2: {}", st(&a), st(&b));
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let steps: u64 = args.first().and_then(|s| s.parse().ok()).unwrap_or(20_000);
    let grains: Vec<(usize, usize)> = args
        .iter()
        .skip(1)
        .filter_map(|a| {
            let (c, m) = a.split_once(':')?;
            Some((c.parse().ok()?, m.parse().ok()?))
        })
        .collect();
    let grains = if grains.is_empty() {
        vec![(2048, 4)]
    } else {
        grains
    };
    let mut scene = presets::preset("default").ok_or("no default preset")?;
    scene.quality = Quality::Draft;
    let mut test = DirectShear::prepare(scene.resolve("default")?)?;
    while test.advance(1_000)? == Phase::Consolidating {}
    // Into the shear, where bonds break and the grid moves.
    while test.shear_disp_mm() < 0.3 {
        test.advance(1_000)?;
    }
    let packings: Vec<Simulation> = [4_000, 10_000, 40_000]
        .into_iter()
        .map(|n| {
            let mut s = shearbox::bench::dense_packing(n, 1);
            s.run(20).unwrap();
            s
        })
        .collect();
    for (chunk, min) in grains {
        shearbox::step::parallel::set_granularity(chunk, min);
        println!("granularity: {chunk} items a chunk, {min} chunks a task at least");
        compare("default scene, shearing", &test.sim, steps);
        for p in &packings {
            compare("dense packing", p, steps * 4_000 / p.particles.len() as u64);
        }
    }
    Ok(())
}
