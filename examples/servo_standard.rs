//! Is the platen's servo stable at a scene's quality? Builds the specimen once, then runs
//! consolidation and the first `MAX_MM` of shear once per integral time constant of the
//! servo (in steps; 0 = proportional only), and prints how far σn and the normal
//! displacement swing once shearing (past 0.05 mm) and the mean τ.
//!
//! `cargo run --release --example servo_standard -- PRESET QUALITY SEED MAX_MM SAFETY TI...`
//! e.g. `-- planar-genesis draft 1 0.3 0.28 2000 8000 0`: SAFETY is the time step's share
//! of the critical step (0.8 by default; standard particles' step is 0.28 of draft's). With
//! the upper block's vertical damping measured from the servo-driven platen that swung σn
//! 0.50-4.3 MPa for 1 MPa (docs/model.md, "Local damping").
use shearbox::labs::direct_shear::{DirectShear, Phase};
use shearbox::scene::{Quality, presets};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let preset = a.first().map_or("planar-genesis", String::as_str);
    let quality = Quality::parse(a.get(1).map_or("standard", String::as_str)).ok_or("quality")?;
    let seed: u64 = a.get(2).map_or(Ok(1), |s| s.parse())?;
    let max_mm: f64 = a.get(3).map_or(Ok(0.3), |s| s.parse())?;
    let safety: f64 = a.get(4).map_or(Ok(0.8), |s| s.parse())?;
    let tis: Vec<f64> = a[5.min(a.len())..]
        .iter()
        .map(|s| s.parse())
        .collect::<Result<_, _>>()?;
    let mut scene = presets::preset(preset).ok_or("no such preset")?;
    scene.quality = quality;
    scene.seed = seed;
    scene.test.max_shear_mm = max_mm;
    scene.test.timestep_safety = safety;
    let spec = scene.resolve(preset)?;
    let t0 = std::time::Instant::now();
    let built = serde_json::to_value(DirectShear::prepare(spec)?)?;
    eprintln!("specimen built in {:.0} s", t0.elapsed().as_secs_f64());
    println!(
        "# {preset} {} seed {seed}: per integral time (steps)",
        quality.name()
    );
    println!("# Ti consolidation_steps sn_min sn_max dn_swing_mm tau_mean dt");
    for ti in if tis.is_empty() { vec![2000.0] } else { tis } {
        let mut v = built.clone();
        v["servo"]["integral_steps"] = ti.into();
        v["servo"]["integral_pa_s"] = 0.0.into();
        let mut t: DirectShear = serde_json::from_value(v)?;
        while t.advance(5_000)? != Phase::Finished {}
        let sh: Vec<_> = t
            .history
            .iter()
            .filter(|r| r.shear_disp_mm > 0.05)
            .collect();
        let (mut lo, mut hi, mut dlo, mut dhi, mut tau) =
            (f64::MAX, f64::MIN, f64::MAX, f64::MIN, 0.0);
        for r in &sh {
            lo = lo.min(r.normal_stress_mpa);
            hi = hi.max(r.normal_stress_mpa);
            dlo = dlo.min(r.normal_disp_mm);
            dhi = dhi.max(r.normal_disp_mm);
            tau += r.shear_stress_mpa / sh.len() as f64;
        }
        println!(
            "{ti} {} {lo:.3} {hi:.3} {:.4} {tau:.3} {:.3e}",
            t.consolidation_steps(),
            dhi - dlo,
            t.sim.dt
        );
    }
    Ok(())
}
