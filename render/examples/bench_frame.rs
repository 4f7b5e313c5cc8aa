//! Times the rendering of a whole-sample frame (150 000 particles, ~300 000 force chains,
//! 3 000 cracks at 2400 × 1000 px) and writes it to render/tests/output/bench_frame.png
//! (git-ignored) for a look.
//!
//! cargo run --release -p shearbox-render --example bench_frame [particles] [width] [height]

use shearbox_render::{bench_frame, synthetic_frame};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let particles: usize = args
        .next()
        .map(|a| a.parse())
        .transpose()?
        .unwrap_or(150_000);
    let width: u32 = args.next().map(|a| a.parse()).transpose()?.unwrap_or(2400);
    let height: u32 = args.next().map(|a| a.parse()).transpose()?.unwrap_or(1000);
    let r = bench_frame(particles, width, height, 7)?;
    println!(
        "{} particles, {} force chains, {} cracks at {}x{} px",
        r.particles, r.force_chains, r.cracks, r.width, r.height
    );
    println!(
        "render: median {:.1} ms (min {:.1}, max {:.1}) over {} repetitions, one thread",
        r.render_median_ms, r.render_min_ms, r.render_max_ms, r.repetitions
    );
    println!(
        "png encode: {:.1} ms, {} bytes",
        r.png_encode_ms, r.png_bytes
    );
    let mib = |b: u64| b as f64 / (1024.0 * 1024.0);
    println!("canvas buffer: {:.1} MiB", mib(r.canvas_bytes as u64));
    match r.peak_rss_growth_bytes {
        Some(b) => println!("peak RSS growth during renders: {:.1} MiB (VmHWM)", mib(b)),
        None => println!("peak RSS growth: unavailable (no /proc/self/status)"),
    }
    let out = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/output");
    std::fs::create_dir_all(&out)?;
    let path = out.join("bench_frame.png");
    std::fs::write(
        &path,
        synthetic_frame(particles, 2013).render_png(width, height)?,
    )?;
    println!("wrote {}", path.display());
    Ok(())
}
