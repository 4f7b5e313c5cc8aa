//! `shearbox bench`: speed and scaling, printed as rates and ratios (the README records
//! them). Nothing here is a pass/fail test: shared machines are noisy.

use anyhow::Result;
use shearbox::bench::{self, EngineBench};

use super::cli::{BenchArgs, BenchCode, BenchPart};

pub fn run(args: BenchArgs) -> Result<()> {
    args.validate()?;
    if args.what.contains(&BenchPart::Engine) {
        engine(&args)?;
    }
    if args.what.contains(&BenchPart::Render) {
        render()?;
    }
    if args.what.contains(&BenchPart::Labs) {
        labs()?;
    }
    if args.what.contains(&BenchPart::Cost) {
        cost()?;
    }
    Ok(())
}

/// The README's main job cut to 1 mm of shear, estimated then run, phase by phase; the
/// packing's rate measured just before and just after, so the ratio of the run's rate to
/// it (the constant the estimate uses) is measured side by side.
fn cost() -> Result<()> {
    use shearbox::labs::cost::{self, BONDED_OVER_PACKING, GENESIS_OVER_PACKING, RunCost};
    use shearbox::labs::direct_shear::{DirectShear, Phase};
    use std::time::Instant;
    let mut scene = shearbox::scene::presets::preset("default").expect("the default preset");
    scene.quality = shearbox::scene::Quality::Draft;
    scene.test.max_shear_mm = 1.0;
    let spec = scene.resolve("default")?;
    let est = RunCost::estimate(&spec);
    let interrupted = || anyhow::anyhow!("interrupted while the packing rate was timed");
    let before = cost::packing_rate(700).ok_or_else(interrupted)?;
    let t0 = Instant::now();
    let mut test = DirectShear::prepare(spec)?;
    let genesis_s = t0.elapsed().as_secs_f64();
    let genesis_steps = test.sim.steps as f64;
    let genesis_work = shearbox::genesis::particle_steps(&test.genesis);
    let t1 = Instant::now();
    while test.advance(500)? == Phase::Consolidating {}
    let consolidation_s = t1.elapsed().as_secs_f64();
    let consolidation_steps = test.consolidation_steps() as f64;
    let t2 = Instant::now();
    let s0 = test.sim.steps;
    while test.advance(2_000)? != Phase::Finished {}
    let shear_s = t2.elapsed().as_secs_f64();
    let shear_steps = (test.sim.steps - s0) as f64;
    let after = cost::packing_rate(700).ok_or_else(interrupted)?;
    let n = test.sim.particles.len() as f64;
    println!("cost: the default scene at draft, 1 mm of shear; estimate against the run");
    println!(
        "{:>14} {:>12} {:>12} {:>10} {:>10}",
        "phase", "est. steps", "steps", "seconds", "Mps/s"
    );
    let packing = 0.5 * (before + after);
    for (name, e, steps, work, secs) in [
        (
            "genesis",
            est.genesis.steps,
            genesis_steps,
            genesis_work,
            genesis_s,
        ),
        (
            "consolidation",
            est.consolidation.steps,
            consolidation_steps,
            consolidation_steps * n,
            consolidation_s,
        ),
        (
            "shear",
            est.shear.steps,
            shear_steps,
            shear_steps * n,
            shear_s,
        ),
    ] {
        let rate = work / secs.max(1e-9);
        println!(
            "{name:>14} {e:>12.0} {steps:>12.0} {secs:>10.1} {:>10.2}  {:.3} of the packing's rate",
            rate / 1e6,
            rate / packing
        );
    }
    println!(
        "particles {} (est. {}), Δt {:.4e} s (est. {:.4e} s)",
        n, est.particles, test.sim.dt, est.timestep_s
    );
    println!(
        "packing {:.2} M particle-steps/s before, {:.2} after (the estimate takes {GENESIS_OVER_PACKING} of it for the genesis, {BONDED_OVER_PACKING} for the bonded phases)",
        before / 1e6,
        after / 1e6,
    );
    println!(
        "wall time: estimated {:.0} s from the rate before, took {:.0} s",
        est.wall_seconds(before),
        genesis_s + consolidation_s + shear_s
    );
    Ok(())
}

/// One uniaxial test per sample size (the study's particles, 0.28–0.42 mm): wall time, how
/// it splits between genesis and loading, and how it grows with the particle count. A
/// calibration is a few such tests per iteration.
fn labs() -> Result<()> {
    use shearbox::labs::uniaxial::{self, UniaxialSpec};
    println!("labs: uniaxial compression, Table 1 material, 0.28–0.42 mm disks");
    println!(
        "{:>11} {:>9} {:>9} {:>10} {:>10} {:>9}",
        "sample mm", "particles", "steps", "genesis", "seconds", "UCS MPa"
    );
    let mut rows: Vec<(usize, f64)> = Vec::new();
    for (w, h) in [(10.0, 20.0), (14.0, 28.0), (20.0, 40.0)] {
        let mut spec =
            UniaxialSpec::study(shearbox::material::RockMaterial::hawkesbury_table1(), 1);
        spec.sample.width_mm = w;
        spec.sample.height_mm = h;
        let r = uniaxial::run(&spec, &mut shearbox::labs::common::Silent)?;
        println!(
            "{:>11} {:>9} {:>9} {:>9.0}% {:>10.1} {:>9.2}",
            format!("{w}×{h}"),
            r.particles,
            r.steps,
            100.0 * r.genesis.steps as f64 / r.steps as f64,
            r.wall_seconds,
            r.ucs_mpa
        );
        rows.push((r.particles, r.wall_seconds));
    }
    if let (Some(a), Some(b)) = (rows.first(), rows.last()) {
        let k = (b.1 / a.1).ln() / (b.0 as f64 / a.0 as f64).ln();
        println!(
            "time grows as particles^{k:.2} (steps grow with the sample's height, work per step with the count); a 42×84 mm test has ≈30 400 particles: ≈{:.0} s by that law",
            b.1 * (30_400.0 / b.0 as f64).powf(k)
        );
    }
    Ok(())
}

fn engine(args: &BenchArgs) -> Result<()> {
    use shearbox::step::simd;
    if args.rolling_friction > 0.0 {
        outln!(
            "engine: dense packings, linear contacts with friction and rolling resistance μr = {}, local damping, rotation",
            args.rolling_friction
        );
    } else {
        outln!("engine: dense packings, linear contacts with friction, local damping, rotation");
    }
    // Where the CPU has AVX2, the baseline copy of the hot loops is timed right before the
    // wide one at every size and thread count, so their ratio is measured side by side.
    let copies: &[bool] = match args.code {
        BenchCode::Both if simd::available() => &[false, true],
        BenchCode::Both | BenchCode::Baseline => &[false],
        BenchCode::Wide => &[true],
    };
    let chosen = simd::wide();
    outln!(
        "{:>9} {:>7} {:>9} {:>11} {:>13} {:>13} {:>14}  code",
        "particles",
        "threads",
        "contacts",
        "ms/step",
        "Mcontacts/s",
        "per core",
        "ns/particle"
    );
    // Every round's rows; the summary reads each configuration's median time.
    let mut runs: Vec<(bool, EngineBench)> = Vec::new();
    for round in 1..=args.rounds {
        if args.rounds > 1 {
            outln!("round {round} of {}", args.rounds);
        }
        for &n in &args.sizes {
            for &threads in &args.thread_counts {
                let steps = (args.work / n as u64).clamp(20, 100_000);
                for &wide in copies {
                    simd::set_wide(wide);
                    let b = bench::engine_rolling(n, threads, steps, args.rolling_friction)
                        .map_err(|e| anyhow::anyhow!("{n} disks on {threads} threads: {e}"))?;
                    outln!(
                        "{:>9} {:>7} {:>9} {:>11.3} {:>13.1} {:>13.1} {:>14.1}  {}",
                        b.particles,
                        b.threads,
                        b.touching_contacts,
                        b.seconds_per_step * 1e3,
                        b.contact_updates_per_s / 1e6,
                        b.per_core() / 1e6,
                        b.seconds_per_step_per_particle() * 1e9,
                        b.code
                    );
                    runs.push((wide, b));
                }
            }
        }
    }
    simd::set_wide(chosen);
    let of_rounds = if args.rounds > 1 {
        format!(", median of {} rounds", args.rounds)
    } else {
        String::new()
    };
    // The median time a step of one configuration (of an even count, the faster of the
    // middle two), and the run whose time it is.
    let median = |n: usize, t: usize, wide: bool| -> Option<&EngineBench> {
        let mut same: Vec<&EngineBench> = runs
            .iter()
            .filter(|(w, b)| *w == wide && b.particles == n && b.threads == t)
            .map(|(_, b)| b)
            .collect();
        same.sort_by(|a, b| a.seconds_per_step.total_cmp(&b.seconds_per_step));
        same.get(same.len().saturating_sub(1) / 2).copied()
    };
    if copies.len() == 2 {
        for &n in &args.sizes {
            for &t in &args.thread_counts {
                if let (Some(a), Some(b)) = (median(n, t, false), median(n, t, true)) {
                    outln!(
                        "AVX2 + FMA over baseline at {n}, {t} thread{}: {:.2}×{of_rounds}",
                        if t > 1 { "s" } else { "" },
                        a.seconds_per_step / b.seconds_per_step
                    );
                }
            }
        }
    }
    // The scaling lines below compare what a run uses.
    let used = if copies.len() == 1 { copies[0] } else { chosen };
    let per_particle =
        |n: usize, t: usize| median(n, t, used).map(|b| b.seconds_per_step_per_particle());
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
            outln!("speed-up 1 → 2 threads at {n}: {:.2}×{of_rounds}", a / b);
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
