//! Steps a run folder's checkpoint for a profiler, stage by stage:
//! `checkpoint_profile RUN_FOLDER STEPS [THREADS]`. Under callgrind, collect only the
//! stepping (`--collect-atstart=no --toggle-collect=checkpoint_profile::stepped`), so the
//! load and the genesis the folder's run already paid for are not counted.
use std::path::Path;

#[inline(never)]
fn stepped(sim: &mut shearbox::Simulation, steps: u64) {
    sim.run(steps).unwrap();
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let dir = args
        .first()
        .expect("usage: checkpoint_profile RUN_FOLDER STEPS [THREADS]");
    let steps: u64 = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(200);
    let threads: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1);
    let (mut test, _) =
        shearbox::run_folder::read_checkpoint_file(&Path::new(dir).join("checkpoint.json"), None)
            .unwrap();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| {
        // The first step rebuilds the indices a checkpoint does not store.
        test.sim.run(1).unwrap();
        let t = std::time::Instant::now();
        stepped(&mut test.sim, steps);
        let s = test.sim.stage_times();
        println!(
            "{} disks, {} contacts touching, {} bonds: {:.1} µs/step; {:?}",
            test.sim.particles.len(),
            test.sim.contacts.touching(),
            test.sim.intact_bonds(),
            1e6 * t.elapsed().as_secs_f64() / steps as f64,
            s
        );
    });
}
