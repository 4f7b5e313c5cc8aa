//! Graded resolution (issue 16, item 3; docs/model.md, "Graded resolution"): a specimen
//! whose disks are fine only in a band along the joint and coarser beyond, in one bonded
//! assembly per block, at the porosity of a uniform one and with the particle count the
//! cost model predicts.

use shearbox::genesis::grading::SizeField;
use shearbox::labs::cost;
use shearbox::scene::{Quality, presets};
use shearbox::specimens::{self, LOWER};

/// A draft planar genesis specimen of 60 × 24 mm, graded by `scale` from 2.5 mm off the
/// joint over 2.5 mm (so a 7 mm far field in each block).
fn spec(scale: f64) -> shearbox::specimens::SpecimenSpec {
    let mut s = presets::preset("planar-genesis").unwrap();
    s.quality = Quality::Draft;
    s.specimen.length_mm = 60.0;
    s.specimen.height_mm = 24.0;
    s.specimen.far_field_scale = scale;
    s.specimen.fine_band_mm = Some(2.5);
    s.specimen.grading_mm = Some(2.5);
    s.resolve("planar-genesis").unwrap().specimen
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

#[test]
fn a_graded_specimen_is_fine_at_the_joint_coarse_beyond_and_as_dense_as_a_uniform_one() {
    let uniform = specimens::build(&spec(1.0)).unwrap();
    let graded_spec = spec(2.0);
    let graded = specimens::build(&graded_spec).unwrap();
    let (nu, ng) = (uniform.sim.particles.len(), graded.sim.particles.len());
    // A fine band of 2 × 2.5 mm, ramps of 2 × 2.5 mm at a mean 1/s² of 1/2 and a far
    // field of 2 × 7 mm at 1/4, of 24 mm: (5 + 2.5 + 3.5)/24 = 0.46 of the uniform count
    // (the vessels' walls and the floaters move it by a few per cent).
    let share = ng as f64 / nu as f64;
    assert!((share - 11.0 / 24.0).abs() < 0.03, "{ng} of {nu} particles");
    // The cost model counts the same field: the genesis removes floaters and escaped
    // disks, about 1%.
    let predicted = cost::particles(&graded_spec) as f64;
    assert!(
        (ng as f64 / predicted - 1.0).abs() < 0.02,
        "{ng} vs {predicted}"
    );
    // Each block is one bonded assembly at the target porosity, graded or not (the
    // genesis reaches its porosity to within the floaters it fixes: 0.01).
    for (u, g) in uniform.genesis.iter().zip(&graded.genesis) {
        assert!(
            (g.porosity - u.porosity).abs() < 0.01,
            "{} vs {}",
            g.porosity,
            u.porosity
        );
        assert!(g.parallel_bonds > 0 && g.floaters_left == 0, "{g:?}");
    }
    // The disks follow the field: those in the fine band have the fine sizes, those in
    // the far field twice them (medians; the isotropic-stress step scales every radius by
    // one factor, so the ratio is exact in expectation; 5% is the median's sampling).
    let field = SizeField {
        trace: graded.trace.clone(),
        fine_half_width_m: 2.5e-3,
        transition_m: 2.5e-3,
        coarse_factor: 2.0,
    };
    let p = &graded.sim.particles;
    let (mut fine, mut far) = (Vec::new(), Vec::new());
    for k in 0..p.len() {
        match field.scale(p.pos[k]) {
            1.0 => fine.push(2e3 * p.radius[k]),
            2.0 => far.push(2e3 * p.radius[k]),
            _ => {}
        }
    }
    let ratio = median(far) / median(fine.clone());
    assert!(
        (ratio - 2.0).abs() < 0.1,
        "far/fine median diameter {ratio}"
    );
    let uniform_median = median(
        uniform
            .sim
            .particles
            .radius
            .iter()
            .map(|r| 2e3 * r)
            .collect(),
    );
    assert!((median(fine) / uniform_median - 1.0).abs() < 0.05);
    // Every block still has its own group and the joint's smooth-joint rule.
    assert!(p.group.contains(&LOWER));
    assert_eq!(graded.sim.config.joint_rules.len(), 1);
}

#[test]
fn a_graded_scene_is_checked_field_by_field() {
    let mut s = presets::preset("planar-genesis").unwrap();
    s.quality = Quality::Draft;
    s.specimen.far_field_scale = 5.0;
    let e = s.resolve("x.toml").unwrap_err().to_string();
    assert!(
        e.contains("specimen.far_field_scale") && e.contains("5"),
        "{e}"
    );
    s.specimen.far_field_scale = 2.0;
    s.specimen.fine_band_mm = Some(30.0);
    let e = s.resolve("x.toml").unwrap_err().to_string();
    assert!(e.contains("specimen.fine_band_mm"), "{e}");
    // Defaults: the profile's height plus five fine Dmax, three coarse Dmax of grading.
    s.specimen.fine_band_mm = None;
    let g = s.resolve("x.toml").unwrap().specimen.grading.unwrap();
    assert!((g.fine_band_mm - 5.0 * 1.2).abs() < 1e-12, "{g:?}");
    assert!((g.grading_mm - 3.0 * 2.4).abs() < 1e-12, "{g:?}");
    // A uniform scene has no grading and keeps its run id (the field is left out).
    s.specimen.far_field_scale = 1.0;
    assert!(s.resolve("x.toml").unwrap().specimen.grading.is_none());
    assert!(!toml::to_string(&s).unwrap().contains("far_field_scale"));
}

#[test]
fn the_rock_is_the_same_material_at_any_particle_size() {
    // Why the far field needs no material of its own: in 2D the ball stiffness
    // k_n = 2 t E_c, the bond's k̄_n A = Ē_c t 2R̄/(R_A + R_B), the strengths (stresses) and
    // the density do not depend on the disk size, so a sample twice as large with disks
    // twice as large is the same problem scaled by 2 (times and steps by 2 too), which
    // binary floating point scales exactly. Measured on the 21 × 42 mm calibration sample
    // against a 42 × 84 mm one with 0.56–0.84 mm disks: UCS 26.793 MPa, E 4.1530 GPa,
    // ν 0.1973 both, to the last digit. What does change with the size is the resolution
    // of a region: the same 21 × 42 mm sample with 0.56–0.84 mm disks is 5% softer (E
    // 3.93 GPa over seeds 1–3, 4.15 fine), the platens' layer of disks being a larger part
    // of a sample 30 disks high. Here the same at draft size, 10 × 20 mm against 20 × 40.
    use shearbox::labs::uniaxial::{self, UniaxialSpec};
    use shearbox::material::RockMaterial;
    let run = |k: f64| {
        let mut spec = UniaxialSpec::study(RockMaterial::hawkesbury_table1(), 3);
        spec.sample.width_mm = 10.0 * k;
        spec.sample.height_mm = 20.0 * k;
        spec.sample.dmin_mm = 0.8 * k;
        spec.sample.dmax_mm = 1.2 * k;
        uniaxial::run(&spec, &mut shearbox::labs::common::Silent).unwrap()
    };
    let (a, b) = (run(1.0), run(2.0));
    assert_eq!(a.particles, b.particles);
    assert_eq!(a.ucs_mpa, b.ucs_mpa, "UCS");
    assert_eq!(a.youngs_modulus_gpa, b.youngs_modulus_gpa, "E");
    assert_eq!(a.poisson_ratio, b.poisson_ratio, "ν");
    assert_eq!(
        (a.cracks_tensile, a.cracks_shear),
        (b.cracks_tensile, b.cracks_shear)
    );
}
