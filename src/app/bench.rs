//! `shearbox bench`: speed and scaling, printed as rates and ratios (the README records
//! them). Nothing here is a pass/fail test: shared machines are noisy.

use anyhow::Result;
use shearbox::bench::{self, EngineBench};

use super::cli::BenchArgs;

pub fn run(args: BenchArgs) -> Result<()> {
    if args.what.iter().any(|w| w == "engine") {
        engine(&args)?;
    }
    if args.what.iter().any(|w| w == "render") {
        render()?;
    }
    Ok(())
}

fn engine(args: &BenchArgs) -> Result<()> {
    outln!("engine: dense packings, linear contacts with friction, local damping, rotation");
    outln!(
        "{:>9} {:>7} {:>9} {:>11} {:>13} {:>13} {:>14}",
        "particles",
        "threads",
        "contacts",
        "ms/step",
        "Mcontacts/s",
        "per core",
        "ns/particle"
    );
    let mut rows: Vec<EngineBench> = Vec::new();
    for &n in &args.sizes {
        for threads in [1usize, 2] {
            let steps = (args.work / n as u64).clamp(20, 100_000);
            let b = bench::engine(n, threads, steps);
            outln!(
                "{:>9} {:>7} {:>9} {:>11.3} {:>13.1} {:>13.1} {:>14.1}",
                b.particles,
                b.threads,
                b.touching_contacts,
                b.seconds_per_step * 1e3,
                b.contact_updates_per_s / 1e6,
                b.per_core() / 1e6,
                b.seconds_per_step_per_particle() * 1e9
            );
            rows.push(b);
        }
    }
    let per_particle = |n: usize, t: usize| {
        rows.iter()
            .find(|b| b.particles == n && b.threads == t)
            .map(|b| b.seconds_per_step_per_particle())
    };
    if let (Some(&lo), Some(&hi)) = (args.sizes.iter().min(), args.sizes.iter().max()) {
        for t in [1, 2] {
            if let (Some(a), Some(b)) = (per_particle(lo, t), per_particle(hi, t)) {
                outln!(
                    "scaling ({t} thread{}): time per step per particle at {hi} / at {lo} = {:.2}",
                    if t > 1 { "s" } else { "" },
                    b / a
                );
            }
        }
    }
    for &n in &args.sizes {
        if let (Some(a), Some(b)) = (per_particle(n, 1), per_particle(n, 2)) {
            outln!("speed-up 1 → 2 threads at {n}: {:.2}×", a / b);
        }
    }
    Ok(())
}

fn render() -> Result<()> {
    let r = shearbox_render::bench_frame(150_000, 2400, 1000, 5)?;
    outln!(
        "render: {} particles, {} force chains, {} cracks at {}×{}: median {:.0} ms (min {:.0}, max {:.0}), PNG encode {:.0} ms, {:.1} MB PNG, canvas {:.1} MB, peak RSS growth {}",
        r.particles,
        r.force_chains,
        r.cracks,
        r.width,
        r.height,
        r.render_median_ms,
        r.render_min_ms,
        r.render_max_ms,
        r.png_encode_ms,
        r.png_bytes as f64 / 1e6,
        r.canvas_bytes as f64 / 1e6,
        r.peak_rss_growth_bytes
            .map_or("n/a".into(), |b| format!("{:.1} MB", b as f64 / 1e6))
    );
    Ok(())
}
