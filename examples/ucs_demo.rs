use shearbox::labs::uniaxial::{self, UniaxialSpec};
use shearbox::material::RockMaterial;
fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let mut spec = UniaxialSpec::study(
        RockMaterial::hawkesbury_table1(),
        a.get(2).copied().unwrap_or(1.0) as u64,
    );
    spec.sample.width_mm = a.first().copied().unwrap_or(10.0);
    spec.sample.height_mm = a.get(1).copied().unwrap_or(20.0);
    let mut last = std::time::Instant::now();
    let mut obs = |_s: &shearbox::Simulation, p: &shearbox::labs::Progress| {
        if last.elapsed().as_secs_f64() > 2.0 {
            println!(
                "{} step {} cracks {}/{}",
                p.phase, p.step, p.cracks_tensile, p.cracks_shear
            );
            last = std::time::Instant::now();
        }
        true
    };
    let r = uniaxial::run(&spec, &mut obs).unwrap();
    println!(
        "UCS {:.2} MPa E {:.3} GPa nu {:.3} eps_peak {:.4} cracks {} / {} (at peak {} / {}) particles {} steps {} {:.1} s",
        r.ucs_mpa,
        r.youngs_modulus_gpa,
        r.poisson_ratio,
        r.axial_strain_at_peak,
        r.cracks_tensile,
        r.cracks_shear,
        r.cracks_tensile_at_peak,
        r.cracks_shear_at_peak,
        r.particles,
        r.steps,
        r.wall_seconds
    );
    for ph in &r.genesis.phases {
        println!("  {ph}");
    }
    for rec in r.records.iter().step_by((r.records.len() / 25).max(1)) {
        println!(
            "  {:.5} {:.5} {:.3} {} {}",
            rec.axial_strain,
            rec.lateral_strain,
            rec.axial_stress_mpa,
            rec.cracks_tensile,
            rec.cracks_shear
        );
    }
}
