use shearbox::genesis::{self, GenesisSpec, polygon};
use shearbox::material::RockMaterial;
fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let (w, h) = (
        a.first().copied().unwrap_or(10.0) * 1e-3,
        a.get(1).copied().unwrap_or(20.0) * 1e-3,
    );
    let poly = polygon::rectangle(0.0, 0.0, w, h);
    let mut walls: Vec<Vec<[f64; 2]>> = Vec::new();
    for k in 0..4 {
        walls.push(vec![poly[k], poly[(k + 1) % 4]]);
    }
    let spec = GenesisSpec::new(
        walls,
        0.28e-3,
        0.42e-3,
        RockMaterial::hawkesbury_table1(),
        1,
    );
    let t = std::time::Instant::now();
    let (sim, rep) = genesis::generate(&spec).unwrap();
    println!(
        "{rep:#?}\n{:.2} s, dt {:.3e}\n{:?}",
        t.elapsed().as_secs_f64(),
        sim.dt,
        sim.stage_times()
    );
}
