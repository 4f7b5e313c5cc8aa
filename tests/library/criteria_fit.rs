//! Envelope fits: the least-squares line and the two-line envelope with its breakpoint.

use shearbox::criteria::{CriterionError, fit_bilinear, fit_line};

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

/// (1, 2), (2, 3), (3, 5): mean σ = 2, mean τ = 10/3; Sxx = 2, Sxy = (−1)(−4/3) + 0 + (1)(5/3)
/// = 3, slope 1.5, c = 10/3 − 3 = 1/3, φ = atan 1.5 = 56.309932°. Residuals 1/6, −1/3, 1/6:
/// SSE = 1/36 + 4/36 + 1/36 = 1/6; Syy = (16 + 1 + 25)/9 = 14/3; R² = 1 − (1/6)/(14/3) =
/// 1 − 1/28 = 0.964286.
#[test]
fn straight_line_by_hand() {
    let f = fit_line(&[(1.0, 2.0), (2.0, 3.0), (3.0, 5.0)]).unwrap();
    assert!(close(f.slope, 1.5, 1e-12));
    assert!(close(f.cohesion_mpa, 1.0 / 3.0, 1e-12));
    assert!(close(f.friction_angle_deg, 56.309932, 1e-6));
    assert!(close(f.sse, 1.0 / 6.0, 1e-12));
    assert!(close(f.r_squared, 1.0 - 1.0 / 28.0, 1e-12));
    assert_eq!(f.points, 3);
    assert!(close(f.shear_stress_mpa(4.0), 1.0 / 3.0 + 6.0, 1e-12));
}

#[test]
fn line_needs_two_distinct_stresses() {
    assert!(matches!(
        fit_line(&[(1.0, 2.0)]),
        Err(CriterionError::Fit { .. })
    ));
    assert!(fit_line(&[(1.0, 2.0), (1.0, 3.0)]).is_err());
    assert!(fit_line(&[(1.0, 2.0), (f64::NAN, 3.0)]).is_err());
    // All τ equal: a flat line, R² defined as 1.
    let flat = fit_line(&[(1.0, 2.0), (2.0, 2.0)]).unwrap();
    assert_eq!((flat.slope, flat.r_squared), (0.0, 1.0));
}

/// The study's Fig. 6 planar envelope (bond removal): τ = 0.82σn + 0.28 at low σn and
/// τ = 0.43σn + 0.89 at high σn. Points on those lines at 0.5, 1, 1.5 and 2, 3, 4, 5 MPa
/// give back both lines and the crossing σT = (0.89 − 0.28)/(0.82 − 0.43) = 0.61/0.39 =
/// 1.564103 MPa.
#[test]
fn bilinear_recovers_figure_6() {
    let mut pts: Vec<(f64, f64)> = [0.5, 1.0, 1.5]
        .iter()
        .map(|&s| (s, 0.82 * s + 0.28))
        .collect();
    pts.extend([5.0, 3.0, 2.0, 4.0].iter().map(|&s| (s, 0.43 * s + 0.89)));
    let f = fit_bilinear(&pts).unwrap();
    assert!(close(f.low.slope, 0.82, 1e-12) && close(f.low.cohesion_mpa, 0.28, 1e-12));
    assert!(close(f.high.slope, 0.43, 1e-12) && close(f.high.cohesion_mpa, 0.89, 1e-12));
    assert_eq!(f.split_mpa, (1.5, 2.0));
    assert!(close(f.transition_stress_mpa.unwrap(), 1.564103, 1e-6));
    assert!(f.sse < 1e-20 && close(f.r_squared, 1.0, 1e-12));
    // tan⁻¹ 0.82 = 39.35°, tan⁻¹ 0.43 = 23.27°.
    assert!(close(f.low.friction_angle_deg, 39.352, 1e-3));
    assert!(close(f.high.friction_angle_deg, 23.268, 1e-3));
}

/// Repeated tests at one σn stay together; a straight envelope gives parallel lines.
#[test]
fn bilinear_ties_and_parallel_lines() {
    let pts = [
        (1.0, 1.0),
        (1.0, 1.2),
        (2.0, 2.1),
        (3.0, 2.2),
        (3.0, 2.4),
        (4.0, 2.6),
    ];
    let f = fit_bilinear(&pts).unwrap();
    assert!(f.split_mpa.0 < f.split_mpa.1);
    let line: Vec<(f64, f64)> = (1..=6).map(|k| (k as f64, 0.5 + 0.7 * k as f64)).collect();
    let f = fit_bilinear(&line).unwrap();
    assert!(close(f.low.slope, 0.7, 1e-12) && close(f.high.slope, 0.7, 1e-12));
    // Equal slopes up to rounding: no meaningful crossing, or a far one.
    if let Some(t) = f.transition_stress_mpa {
        assert!(!(1.0..=6.0).contains(&t) || f.sse < 1e-20);
    }
}

#[test]
fn bilinear_needs_two_stresses_per_side() {
    assert!(fit_bilinear(&[(1.0, 1.0), (2.0, 2.0), (3.0, 2.5)]).is_err());
    assert!(fit_bilinear(&[(1.0, 1.0), (1.0, 2.0), (2.0, 2.0), (2.0, 2.5)]).is_err());
    assert!(fit_bilinear(&[]).is_err());
    assert!(fit_bilinear(&[(1.0, 1.0), (2.0, 2.0), (3.0, 2.5), (4.0, f64::INFINITY)]).is_err());
}
