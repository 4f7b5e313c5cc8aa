//! Samples the top platen's stress every step during shear (servo diagnostics).
use shearbox::labs::direct_shear::{DirectShear, Phase};
use shearbox::scene::{Quality, presets};
fn main() {
    let mut s = presets::preset("sawtooth15-genesis").unwrap();
    s.quality = Quality::Draft;
    s.specimen.length_mm = 60.0;
    s.specimen.height_mm = 24.0;
    s.test.max_shear_mm = 1.0;
    let mut t = DirectShear::prepare(s.resolve("x").unwrap()).unwrap();
    while t.phase != Phase::Shearing {
        t.advance(1000).unwrap();
    }
    while t.shear_disp_mm() < 0.4 {
        t.advance(1000).unwrap();
    }
    let top = t.sim.walls.by_name("top").unwrap();
    let (mut sum, mut n, mut lo, mut hi, mut vs) = (0.0, 0, f64::MAX, f64::MIN, 0.0);
    for _ in 0..20000 {
        t.advance(1).unwrap();
        let sn = t.normal_stress_mpa();
        sum += sn;
        n += 1;
        lo = lo.min(sn);
        hi = hi.max(sn);
        vs += t.sim.walls.walls[top].velocity[1];
    }
    println!(
        "σn mean {:.4} min {:.4} max {:.4}; mean platen vy {:.4} m/s; contacts {}",
        sum / n as f64,
        lo,
        hi,
        vs / n as f64,
        t.sim.walls.walls[top].active_contacts
    );
}
