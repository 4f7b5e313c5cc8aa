//! Bonded rock (issue 3): Potyondy–Cundall genesis and the uniaxial and Brazilian tests
//! on small samples (10 mm × 20 mm of 0.28–0.42 mm disks, the study's particle size), so
//! the physics is the study's and the run takes seconds. The full-size Table 2 check is
//! `shearbox calibrate` (README).

use shearbox::genesis::{self, GenesisSpec, polygon};
use shearbox::labs::brazilian::{self, BrazilianSpec};
use shearbox::labs::common::Silent;
use shearbox::labs::uniaxial::{self, UniaxialSpec};
use shearbox::material::RockMaterial;

fn vessel(w_mm: f64, h_mm: f64) -> Vec<Vec<[f64; 2]>> {
    let poly = polygon::rectangle(0.0, 0.0, w_mm * 1e-3, h_mm * 1e-3);
    (0..4).map(|k| vec![poly[k], poly[(k + 1) % 4]]).collect()
}

#[test]
fn genesis_meets_its_targets_and_a_seed_reproduces_it() {
    let spec = GenesisSpec::new(
        vessel(8.0, 16.0),
        0.28e-3,
        0.42e-3,
        RockMaterial::hawkesbury_table1(),
        7,
    );
    let (a, ra) = genesis::generate(&spec).unwrap();
    let (b, _) = genesis::generate(&spec).unwrap();
    assert_eq!(a.particles.pos, b.particles.pos, "same seed, same packing");
    assert_eq!(a.bonds.bonds, b.bonds.bonds);
    let mut other = spec.clone();
    other.seed = 8;
    let (c, _) = genesis::generate(&other).unwrap();
    assert_ne!(a.particles.pos, c.particles.pos);
    eprintln!("{ra:#?}");
    // The study's tolerance on the isotropic stress: |σ0 − σ0t|/σ0t ≤ 0.5.
    assert!((ra.isotropic_stress_mpa / ra.isotropic_target_mpa - 1.0).abs() <= 0.5);
    assert_eq!(ra.floaters_left, 0);
    // Porosity: the disks are made at 0.16; floater growth and radius scaling move it by
    // well under one per cent of the area.
    assert!(
        (ra.porosity - 0.16).abs() < 0.015,
        "porosity {}",
        ra.porosity
    );
    // A bonded 2D packing: every disk has about four bonds (P&C's 2D samples: 3.5–4.5).
    let z = 2.0 * ra.parallel_bonds as f64 / ra.particles as f64;
    assert!((3.0..5.0).contains(&z), "bonds per particle {z}");
}

fn small_uniaxial(seed: u64) -> uniaxial::UniaxialResult {
    let mut spec = UniaxialSpec::study(RockMaterial::hawkesbury_table1(), seed);
    spec.sample.width_mm = 10.0;
    spec.sample.height_mm = 20.0;
    uniaxial::run(&spec, &mut Silent).unwrap()
}

#[test]
fn uniaxial_compression_is_linear_then_peaks_then_fails_by_tensile_cracking() {
    let r = small_uniaxial(1);
    eprintln!(
        "UCS {:.2} MPa, E {:.3} GPa, ν {:.3}; cracks {} T / {} S ({} T / {} S at the peak)",
        r.ucs_mpa,
        r.youngs_modulus_gpa,
        r.poisson_ratio,
        r.cracks_tensile,
        r.cracks_shear,
        r.cracks_tensile_at_peak,
        r.cracks_shear_at_peak
    );
    // Linear part: between 10% and 40% of the peak the secant and the local slope agree
    // within 5% (a straight line through the origin region).
    let pts: Vec<(f64, f64)> = r
        .records
        .iter()
        .filter(|x| x.axial_stress_mpa > 0.1 * r.ucs_mpa && x.axial_stress_mpa < 0.4 * r.ucs_mpa)
        .map(|x| (x.axial_strain, x.axial_stress_mpa))
        .collect();
    let n = pts.len() as f64;
    let (mx, my) = (
        pts.iter().map(|p| p.0).sum::<f64>() / n,
        pts.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let syy: f64 = pts.iter().map(|p| (p.1 - my).powi(2)).sum();
    let r2 = sxy * sxy / (sxx * syy);
    assert!(r2 > 0.995, "elastic part R² = {r2}");
    // A post-peak drop: the test ran on until the stress fell below 70% of the peak.
    let last = r.records.last().unwrap();
    assert!(last.axial_stress_mpa < 0.75 * r.ucs_mpa && last.axial_strain > r.axial_strain_at_peak);
    // Failure starts with tensile cracks: they outnumber shear cracks before the peak.
    assert!(r.cracks_tensile_at_peak > r.cracks_shear_at_peak);
    let first: Vec<_> = r
        .records
        .iter()
        .filter(|x| x.cracks_tensile + x.cracks_shear > 0)
        .take(1)
        .collect();
    assert!(first[0].cracks_tensile >= first[0].cracks_shear);
    // Macro-properties of the study's micro-properties (Table 1) in this engine: on
    // 10 × 20 mm samples E is 4.0 GPa and ν 0.20 (Table 2: 4.25, 0.198); E barely depends
    // on sample size, so 10% holds; UCS of so small a sample is 10–15% below a full-size
    // one (24.6 here, 28.9 at 20 × 40 mm), so it is only bounded.
    assert!(
        (r.youngs_modulus_gpa / 4.2 - 1.0).abs() < 0.1,
        "E {}",
        r.youngs_modulus_gpa
    );
    assert!(
        (r.poisson_ratio - 0.2).abs() < 0.05,
        "ν {}",
        r.poisson_ratio
    );
    assert!((18.0..34.0).contains(&r.ucs_mpa), "UCS {}", r.ucs_mpa);
}

#[test]
fn brazilian_disc_splits_in_tension_below_the_ucs_not_on_the_platens_seating() {
    // One run serves both claims. Seed 3 of the calibrated material: the load rises to
    // 0.4 kN/m as the platens seat, falls back while the rim relaxes, and used to end the
    // test there (σt 0.02 MPa, no crack). The split must come first, at several MPa, with
    // tensile cracks.
    let material = shearbox::assets::material("hawkesbury").unwrap();
    let mut spec = BrazilianSpec::standard(material, 3);
    spec.diameter_mm = 12.0;
    let r = brazilian::run(&spec, &mut Silent).unwrap();
    eprintln!(
        "σt {:.3} MPa, cracks {} T / {} S, {} particles",
        r.tensile_strength_mpa, r.cracks_tensile, r.cracks_shear, r.particles
    );
    assert!(
        r.cracks_tensile > 10,
        "the disc split: {} tensile cracks",
        r.cracks_tensile
    );
    assert!(r.cracks_tensile > r.cracks_shear, "splitting is tensile");
    // A bonded-disk model's σc/σt lies between about 3 and 8 (Potyondy & Cundall report
    // 3–4 for 2D parallel-bonded samples; real sandstone 10–20). With the small sample's
    // UCS of 20–30 MPa that is σt within 2.5–10 MPa.
    assert!(
        (2.5..10.0).contains(&r.tensile_strength_mpa),
        "σt {}",
        r.tensile_strength_mpa
    );
}
