use shearbox::genesis::{self, GenesisSpec, polygon, relax};
use shearbox::material::RockMaterial;
fn main() {
    let poly = polygon::rectangle(0.0, 0.0, 10e-3, 20e-3);
    let walls: Vec<Vec<[f64; 2]>> = (0..4).map(|k| vec![poly[k], poly[(k + 1) % 4]]).collect();
    let mut spec = GenesisSpec::new(
        walls,
        0.28e-3,
        0.42e-3,
        RockMaterial::hawkesbury_table1(),
        1,
    );
    spec.install_bonds = false;
    let (mut sim, _) = genesis::generate(&spec).unwrap();
    for m in sim.particles.materials.iter_mut() {
        m.friction = 0.0;
    }
    for k in 0..sim.particles.len() {
        let r = sim.particles.radius[k] * 1.002;
        sim.particles.set_radius(k, r);
    }
    sim.invalidate();
    for i in 0..40 {
        sim.run(250).unwrap();
        println!(
            "{} ratio {:.2e} ke {:.3e}",
            (i + 1) * 250,
            relax::unbalanced_ratio(&sim),
            sim.particles.kinetic_energy()
        );
    }
}
