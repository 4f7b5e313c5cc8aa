//! Runs one benchmark configuration for a profiler: `engine_profile N THREADS STEPS`.
fn main() {
    let a: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let (n, t, steps) = (
        a.first().copied().unwrap_or(40_000),
        a.get(1).copied().unwrap_or(1),
        a.get(2).copied().unwrap_or(500),
    );
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(t)
        .build()
        .unwrap();
    pool.install(|| {
        let mut sim = shearbox::bench::dense_packing(n, 1);
        sim.run(200).unwrap();
        sim.run(steps as u64).unwrap();
        println!("{:?}", sim.stage_times());
    });
}
