fn main() {
    let args: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let sizes = if args.is_empty() {
        vec![10_000, 40_000, 160_000]
    } else {
        args
    };
    for &n in &sizes {
        for &t in &[1usize, 2] {
            let steps = (4_000_000 / n as u64).max(20);
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(t)
                .build()
                .unwrap();
            pool.install(|| {
                let mut sim = shearbox::bench::dense_packing(n, 1);
                sim.run(200).unwrap();
                let t0 = sim.stage_times();
                let start = std::time::Instant::now();
                sim.run(steps).unwrap();
                let secs = start.elapsed().as_secs_f64();
                let t1 = sim.stage_times();
                let c = sim.contacts.touching();
                println!(
                    "n={n:>7} threads={t} contacts={c:>7} step={:.3} ms {:.1} M c/s | nb {:.2} ct {:.2} bd {:.2} wl {:.2} in {:.2} rec {:.2} ms/step, rebuilds {}",
                    secs / steps as f64 * 1e3,
                    c as f64 * steps as f64 / secs / 1e6,
                    (t1.neighbours - t0.neighbours).as_secs_f64() * 1e3 / steps as f64,
                    (t1.contacts - t0.contacts).as_secs_f64() * 1e3 / steps as f64,
                    (t1.bonds - t0.bonds).as_secs_f64() * 1e3 / steps as f64,
                    (t1.walls - t0.walls).as_secs_f64() * 1e3 / steps as f64,
                    (t1.integrate - t0.integrate).as_secs_f64() * 1e3 / steps as f64,
                    (t1.records - t0.records).as_secs_f64() * 1e3 / steps as f64,
                    t1.rebuilds - t0.rebuilds,
                );
            });
        }
    }
}
