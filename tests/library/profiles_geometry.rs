//! The geometry the engine asks of a profile, the roughness statistics and the generators.

use shearbox::joints::generate::SelfAffine;
use shearbox::joints::jrc::hurst_for_jrc;
use shearbox::joints::roughness::{z2_at, z2_of_points};
use shearbox::joints::{
    Datum, Profile, ProfileError, SawTooth, builtin, jrc_jang, jrc_tse_cruden, planar,
    roughness_report, z2, z2_from_jrc_jang, z2_from_jrc_tse_cruden,
};

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

/// A tent: (0,0) → (1,1) → (3,0).
fn tent() -> Profile {
    Profile::from_points("tent", "test", vec![(0.0, 0.0), (1.0, 1.0), (3.0, 0.0)]).unwrap()
}

#[test]
fn height_slope_normal_by_segment() {
    let p = tent();
    assert_eq!(p.height_at(0.5), 0.5);
    assert_eq!(p.height_at(2.0), 0.5); // 1 + (0 − 1)·(2 − 1)/(3 − 1)
    assert_eq!(p.height_at(1.0), 1.0);
    assert_eq!(p.slope_at(0.5), 1.0);
    assert_eq!(p.slope_at(2.0), -0.5);
    assert_eq!(
        p.slope_at(1.0),
        -0.5,
        "a vertex belongs to the segment on its right"
    );
    assert_eq!(
        p.slope_at(3.0),
        -0.5,
        "the last point belongs to the last segment"
    );
    assert_eq!(p.segment_at(1.0), Some(1));
    assert_eq!(p.segment_at(3.0), Some(1));
    let (nx, ny) = p.unit_normal_at(0.5);
    let h = std::f64::consts::FRAC_1_SQRT_2;
    assert!(close(nx, -h, 1e-15) && close(ny, h, 1e-15));
    let (tx, ty) = p.unit_tangent_at(2.0);
    assert!(close(tx, 2.0 / 5f64.sqrt(), 1e-15) && close(ty, -1.0 / 5f64.sqrt(), 1e-15));
    assert!(close(p.segment_angle_deg_at(0.5), 45.0, 1e-12));
    // Beyond the ends: the horizontal continuation at the end heights.
    assert_eq!(p.height_at(-1.0), 0.0);
    assert_eq!(p.height_at(4.0), 0.0);
    assert_eq!(p.slope_at(-1.0), 0.0);
    assert_eq!(p.unit_normal_at(4.0), (-0.0, 1.0));
    assert_eq!(p.segment_at(-1.0), None);
    assert!(p.height_at(f64::NAN).is_nan() && p.slope_at(f64::NAN).is_nan());
}

#[test]
fn lengths_and_datums() {
    let p = tent();
    assert_eq!(p.length_mm(), 3.0);
    assert!(close(p.trace_length_mm(), 2f64.sqrt() + 5f64.sqrt(), 1e-15));
    // ∫y dx = 0.5·1·1 + 0.5·1·2 = 1.5 over 3 mm.
    assert_eq!(p.mean_height_mm(), 0.5);
    let m = p.shifted(10.0, 2.0).normalised(Datum::MeanZero);
    assert_eq!(m.points, vec![(0.0, -0.5), (1.0, 0.5), (3.0, -0.5)]);
    let z = p.shifted(10.0, 2.0).normalised(Datum::MinZero);
    assert_eq!(z.points, p.points);
    assert_eq!((p.min_height_mm(), p.max_height_mm()), (0.0, 1.0));
}

#[test]
fn resample_by_linear_interpolation() {
    let r = tent().resample(0.5).unwrap();
    let ys: Vec<f64> = r.points.iter().map(|q| q.1).collect();
    // Up 1 mm/mm to (1, 1), then down 0.5 mm/mm to (3, 0).
    assert_eq!(ys, vec![0.0, 0.5, 1.0, 0.75, 0.5, 0.25, 0.0]);
    assert_eq!(r.points.len(), 7);
    assert_eq!(r.sampling_mm, 0.5);
    // 3 mm / 0.7 mm = 4.29: four segments, the 0.2 mm remainder dropped.
    let r = tent().resample(0.7).unwrap();
    assert_eq!(r.points.len(), 5);
    assert!(close(r.x_last_mm(), 2.8, 1e-12));
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY, 3.5] {
        assert!(
            matches!(tent().resample(bad), Err(ProfileError::BadParameter { .. })),
            "{bad}"
        );
    }
    // A 100 mm profile at 0.5 mm resamples to itself.
    let s = builtin("jrc10-12").unwrap();
    assert_eq!(s.resample(0.5).unwrap().points, s.points);
}

#[test]
fn from_points_validates() {
    assert!(matches!(
        Profile::from_points("p", "s", vec![(0.0, 0.0)]),
        Err(ProfileError::TooFewPoints { count: 1, .. })
    ));
    assert!(matches!(
        Profile::from_points("p", "s", vec![(0.0, 0.0), (0.0, 1.0)]),
        Err(ProfileError::NotIncreasing { line: 2, .. })
    ));
    assert!(matches!(
        Profile::from_points("p", "s", vec![(0.0, 0.0), (1.0, f64::NAN)]),
        Err(ProfileError::OutOfRange { line: 2, .. })
    ));
    // Hand-built profiles with no points do not panic anywhere.
    let empty = Profile {
        name: "e".into(),
        source: String::new(),
        sampling_mm: 0.5,
        points: vec![],
    };
    assert!(empty.height_at(1.0).is_nan());
    assert_eq!(empty.slope_at(1.0), 0.0);
    assert!(empty.validate().is_err() && empty.resample(0.5).is_err() && z2(&empty).is_err());
    assert!(empty.validate_span(100.0).is_err());
}

/// Z2 = tan θ for a symmetric saw-tooth whose tips fall on the 0.5 mm grid (20 mm teeth:
/// tips every 10 mm); the heights are rounded to 1 nm, so the slopes are good to
/// 2e-6 mm / 0.5 mm = 4e-6.
#[test]
fn sawtooth_z2_is_tan_theta() {
    for theta in [15.0_f64, 25.0, 35.0] {
        let tan = theta.to_radians().tan();
        let p = SawTooth::new(theta).generate().unwrap();
        assert_eq!(p.points.len(), 201);
        let z = z2(&p).unwrap();
        assert!(close(z, tan, 1e-5), "θ {theta}: Z2 {z} vs tan θ {tan}");
        let shipped = builtin(&format!("sawtooth{theta}")).unwrap();
        assert_eq!(shipped, p);
        // Height, slope and normal of the teeth.
        let h = 10.0 * tan;
        assert!(close(p.height_at(10.0), h, 1e-6) && close(p.height_at(20.0), 0.0, 1e-6));
        assert!(close(p.slope_at(5.0), tan, 1e-5) && close(p.slope_at(15.0), -tan, 1e-5));
        let (nx, ny) = p.unit_normal_at(5.0);
        let r = theta.to_radians();
        assert!(close(nx, -r.sin(), 1e-5) && close(ny, r.cos(), 1e-5));
        assert!(close(SawTooth::new(theta).tooth_height_mm(), h, 1e-12));
    }
    // Z2 is judged after resampling at 0.5 mm: a 0.1 mm sampling gives the same.
    let fine = SawTooth {
        spacing_mm: 0.1,
        ..SawTooth::new(25.0)
    }
    .generate()
    .unwrap();
    assert_eq!(fine.points.len(), 1001);
    assert!(close(z2(&fine).unwrap(), 25f64.to_radians().tan(), 1e-5));
}

/// When the tips fall between samples (20.3 mm teeth: tips at 10.15 + 20.3k mm), each
/// straddling segment is flatter than tan θ, so tan θ·√(1 − k/N) ≤ Z2 ≤ tan θ with k the
/// number of tips and valleys inside the profile and N = 200 segments.
#[test]
fn sawtooth_tips_off_grid_within_sampling_error() {
    let tooth = SawTooth {
        tooth_length_mm: 20.3,
        ..SawTooth::new(35.0)
    };
    let tan = 35f64.to_radians().tan();
    let z = z2(&tooth.generate().unwrap()).unwrap();
    let k = (1..)
        .map(|m| m as f64 * 10.15)
        .take_while(|&x| x < 100.0)
        .count();
    assert_eq!(k, 9);
    let lower = tan * (1.0 - k as f64 / 200.0).sqrt();
    assert!(
        lower <= z && z <= tan + 1e-5,
        "Z2 {z} not in [{lower}, {tan}]"
    );
    assert!(z < tan - 1e-3, "the cut tips must show: {z}");
}

#[test]
fn generator_parameters_are_checked() {
    for theta in [0.0, 90.0, -5.0, f64::NAN] {
        assert!(SawTooth::new(theta).generate().is_err(), "{theta}");
    }
    assert!(planar(0.0, 0.5).is_err() && planar(100.0, 0.0).is_err());
    assert!(planar(100.0, f64::NAN).is_err() && planar(100.0, 200.0).is_err());
    let p = planar(100.0, 0.5).unwrap();
    assert_eq!(p.points.len(), 201);
    assert_eq!(z2(&p).unwrap(), 0.0);
    let sa = SelfAffine {
        length_mm: 100.0,
        spacing_mm: 0.5,
        hurst: 0.8,
        seed: 1,
        z2: 0.2,
    };
    for hurst in [0.0, 1.2, f64::NAN] {
        assert!(SelfAffine { hurst, ..sa }.points().is_err());
    }
    assert!(SelfAffine { z2: 0.0, ..sa }.points().is_err());
}

#[test]
fn self_affine_is_seeded_and_tuned() {
    let sa = SelfAffine {
        length_mm: 50.0,
        spacing_mm: 0.25,
        hurst: 0.75,
        seed: 42,
        z2: 0.3,
    };
    let a = sa.points().unwrap();
    assert_eq!(a, sa.points().unwrap(), "same seed, same profile");
    assert_ne!(a, SelfAffine { seed: 43, ..sa }.points().unwrap());
    assert_eq!(a.len(), 201);
    assert!(close(z2_of_points(&a), 0.3, 1e-4));
    // Detrended: the least-squares slope of the heights is zero.
    let n = a.len() as f64;
    let mx = a.iter().map(|p| p.0).sum::<f64>() / n;
    let my = a.iter().map(|p| p.1).sum::<f64>() / n;
    let sxy: f64 = a.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = a.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum();
    assert!((sxy / sxx).abs() < 1e-6);
    // A smoother (higher H) profile of the same Z2 carries more of its height in long waves.
    let ptv = |h: f64| {
        let q = SelfAffine { hurst: h, ..sa }.points().unwrap();
        let mx = q.iter().map(|p| p.1).fold(f64::MIN, f64::max);
        let mn = q.iter().map(|p| p.1).fold(f64::MAX, f64::min);
        mx - mn
    };
    assert!(ptv(0.95) > ptv(0.3));
}

#[test]
fn hurst_interpolates_the_anchors() {
    assert_eq!(hurst_for_jrc(0.4), 0.7);
    assert_eq!(hurst_for_jrc(4.0), 0.7);
    assert!(close(hurst_for_jrc(5.8), 0.76, 1e-12)); // 0.7 + 0.1·1.8/3
    assert!(close(hurst_for_jrc(7.0), 0.8, 1e-12));
    assert!(close(hurst_for_jrc(9.5), 0.8 + 0.1 * 2.5 / 3.0, 1e-12));
    assert_eq!(hurst_for_jrc(18.7), 0.9);
}

/// Hand values: log10(tan 15°) = log10(0.267949) = −0.571948, so
/// Tse & Cruden 32.2 + 32.47·(−0.571948) = 13.6289; Jang: ln 0.267949 = −1.316958,
/// ×0.531 = −0.699305, e^ = 0.496931, 51.16·0.496931 − 11.44 = 13.9830. Inverses at JRC 10: 10^(−22.2/32.47) = 0.207153 and
/// (21.44/51.16)^(1/0.531) = 0.194397.
#[test]
fn jrc_correlations_and_inverses() {
    let z = 15f64.to_radians().tan();
    assert!(close(jrc_tse_cruden(z), 13.6289, 1e-4));
    assert!(close(jrc_jang(z), 13.9830, 1e-4));
    assert!(close(z2_from_jrc_tse_cruden(10.0), 0.207153, 1e-6));
    assert!(close(z2_from_jrc_jang(10.0), 0.194397, 1e-6));
    for jrc in [0.4, 2.8, 6.7, 12.8, 18.7] {
        assert!(close(
            jrc_tse_cruden(z2_from_jrc_tse_cruden(jrc)),
            jrc,
            1e-10
        ));
        assert!(close(jrc_jang(z2_from_jrc_jang(jrc)), jrc, 1e-10));
    }
    assert_eq!(jrc_tse_cruden(0.0), f64::NEG_INFINITY);
    assert_eq!(jrc_jang(0.0), -11.44);
    assert!(jrc_jang(-0.1).is_nan() && z2_from_jrc_jang(-12.0).is_nan());
}

#[test]
fn report_for_the_command_line() {
    let r = roughness_report(&builtin("sawtooth15").unwrap()).unwrap();
    assert_eq!(r.name, "sawtooth15");
    assert_eq!((r.points, r.length_mm), (201, 100.0));
    assert!(close(r.z2, 0.267949, 1e-5));
    assert!(close(r.jrc_tse_cruden.unwrap(), 13.6289, 1e-3));
    assert!(close(r.jrc_jang, 13.9830, 1e-3));
    let text = r.to_string();
    assert!(text.contains("sawtooth15") && text.contains("0.2679") && text.contains("13.63"));

    let flat = roughness_report(&builtin("planar").unwrap()).unwrap();
    assert_eq!(flat.z2, 0.0);
    assert_eq!(flat.jrc_tse_cruden, None);
    assert!(flat.to_string().contains("undefined"));
    // Z2 at other spacings is available too.
    assert!(z2_at(&builtin("planar").unwrap(), 1.0).unwrap() == 0.0);
}

#[test]
fn profile_round_trips_through_serde_json() {
    let p = builtin("jrc4-6").unwrap();
    let json = serde_json::to_string(&p).unwrap();
    let back: Profile = serde_json::from_str(&json).unwrap();
    assert_eq!(back, p);
}
