//! Barton–Choubey peak strength and dilation against values worked by hand, and the
//! limits as defined in src/criteria/barton_choubey.rs.
//!
//! JRC = 10, JCS = σc = 27.4 MPa, φr = φb = 37.62° (unweathered Hawkesbury sandstone).

use shearbox::criteria::{BartonChoubey, CriterionError};

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

fn bc() -> BartonChoubey {
    BartonChoubey {
        jrc: 10.0,
        jcs_mpa: 27.4,
        phi_r_deg: 37.62,
    }
}

/// σn = 0.5: JCS/σn = 54.8, log10 54.8 = 1.738781; angle 37.62 + 10 × 1.738781 = 55.007806°,
/// tan = 1.428562, τ = 0.5 × 1.428562 = 0.714281 MPa.
/// M = 10/(12 × 1.738781) + 0.70 = 0.479263 + 0.70 = 1.179263; d_n = 17.387806/1.179263 =
/// 14.744637°.
#[test]
fn at_half_an_mpa() {
    let b = bc();
    assert!(close(b.roughness_angle_deg(0.5).unwrap(), 17.387806, 1e-6));
    assert!(close(
        b.peak_friction_angle_deg(0.5).unwrap(),
        55.007806,
        1e-6
    ));
    assert!(close(b.shear_strength_mpa(0.5).unwrap(), 0.714281, 1e-6));
    assert!(close(b.damage_coefficient(0.5).unwrap(), 1.179263, 1e-6));
    assert!(close(b.peak_dilation_deg(0.5).unwrap(), 14.744637, 1e-6));
}

/// σn = 5: JCS/σn = 5.48, log10 5.48 = 0.738781; angle 37.62 + 7.387806 = 45.007806°,
/// tan = 1.000273, τ = 5.001363 MPa. M = 10/(12 × 0.738781) + 0.70 = 1.127984 + 0.70 =
/// 1.827984; d_n = 7.387806/1.827984 = 4.041502°.
#[test]
fn at_five_mpa() {
    let b = bc();
    assert!(close(b.shear_strength_mpa(5.0).unwrap(), 5.001363, 1e-6));
    assert!(close(b.damage_coefficient(5.0).unwrap(), 1.827984, 1e-6));
    assert!(close(b.peak_dilation_deg(5.0).unwrap(), 4.041502, 1e-6));
}

/// σn = JCS: log term 0, τ = 27.4 × tan 37.62° = 27.4 × 0.770660 = 21.116081, d_n = 0
/// (the limit of JRC·L/(JRC/(12L) + 0.7) as L → 0), M = +∞.
#[test]
fn at_jcs_the_roughness_is_gone() {
    let b = bc();
    assert!(close(b.shear_strength_mpa(27.4).unwrap(), 21.116081, 1e-6));
    assert_eq!(b.peak_dilation_deg(27.4).unwrap(), 0.0);
    assert_eq!(b.damage_coefficient(27.4).unwrap(), f64::INFINITY);
    // Dilation falls continuously to that limit.
    assert!(b.peak_dilation_deg(27.3).unwrap() < 0.05);
}

#[test]
fn above_jcs_is_an_error() {
    let err = bc().shear_strength_mpa(30.0).unwrap_err();
    assert_eq!(
        err,
        CriterionError::AboveJcs {
            sigma_n_mpa: 30.0,
            jcs_mpa: 27.4
        }
    );
    assert!(err.to_string().contains("exceeds JCS"));
    assert!(bc().peak_dilation_deg(30.0).is_err());
}

#[test]
fn zero_and_negative_stress_are_errors() {
    for s in [0.0, -1.0] {
        assert!(matches!(
            bc().shear_strength_mpa(s),
            Err(CriterionError::NormalStress { .. })
        ));
        assert!(bc().peak_dilation_deg(s).is_err());
    }
    assert!(bc().shear_strength_mpa(f64::INFINITY).is_err());
}

/// JRC 20 at σn = 0.05: log10(548) = 2.738781, angle 37.62 + 54.775611 = 92.395611° ≥ 90°.
#[test]
fn angle_past_ninety_is_an_error() {
    let rough = BartonChoubey { jrc: 20.0, ..bc() };
    assert!(matches!(
        rough.shear_strength_mpa(0.05),
        Err(CriterionError::AngleTooLarge { angle_deg, .. }) if close(angle_deg, 92.395611, 1e-6)
    ));
    // The dilation is still defined there.
    assert!(rough.peak_dilation_deg(0.05).unwrap() > 0.0);
    // At 0.5 MPa it is fine: 37.62 + 20 × 1.738781 = 72.395611°.
    assert!(close(
        rough.peak_friction_angle_deg(0.5).unwrap(),
        72.395611,
        1e-6
    ));
}

#[test]
fn smooth_joint_and_bad_parameters() {
    // JRC 0: τ = σn·tan φr, no dilation, M = 0.70.
    let smooth = BartonChoubey { jrc: 0.0, ..bc() };
    assert!(close(
        smooth.shear_strength_mpa(2.0).unwrap(),
        2.0 * 0.770660,
        1e-6
    ));
    assert_eq!(smooth.peak_dilation_deg(2.0).unwrap(), 0.0);
    assert_eq!(smooth.damage_coefficient(2.0).unwrap(), 0.70);
    for bad in [
        BartonChoubey { jrc: -1.0, ..bc() },
        BartonChoubey {
            jrc: f64::NAN,
            ..bc()
        },
        BartonChoubey {
            jcs_mpa: 0.0,
            ..bc()
        },
        BartonChoubey {
            phi_r_deg: 90.0,
            ..bc()
        },
    ] {
        assert!(bad.shear_strength_mpa(1.0).is_err(), "{bad:?}");
    }
}
