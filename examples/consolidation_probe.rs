use shearbox::labs::direct_shear::{DirectShear, Phase};
use shearbox::scene::{Quality, presets};
fn main() {
    let mut s = presets::preset("planar-genesis").unwrap();
    s.quality = Quality::Draft;
    let spec = s.resolve("x").unwrap();
    let mut ds = DirectShear::prepare(spec).unwrap();
    let t = std::time::Instant::now();
    for k in 0..40 {
        ds.advance(2500).unwrap();
        println!(
            "{} sn {:.4} ratio {:.2e} ke {:.3e} {:?} {:.1}s",
            (k + 1) * 2500,
            ds.normal_stress_mpa(),
            shearbox::genesis::relax::unbalanced_ratio(&ds.sim),
            ds.sim.particles.kinetic_energy(),
            ds.phase,
            t.elapsed().as_secs_f64()
        );
        if ds.phase != Phase::Consolidating {
            break;
        }
    }
}
