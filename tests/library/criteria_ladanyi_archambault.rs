//! Ladanyi–Archambault with Fairhurst's S_R against values worked by hand.
//!
//! Inputs throughout: σc = 27.4 MPa (Hawkesbury sandstone), n = σc/σt = 10 (σt = 2.74 MPa),
//! σT = σc = 27.4 MPa (Goodman's default), φμ = 37.62°, i = 15°, k1 = 1.5, k2 = 4.
//! tan φμ = 0.770660, tan i = 0.267949, (√(1 + n) − 1)/n = (3.316625 − 1)/10 = 0.231662,
//! so S_R = 27.4 × 0.231662 × √(1 + 10σn/27.4) = 6.347552 × √(1 + σn/2.74).

use shearbox::criteria::ladanyi_archambault::fairhurst_intact_strength_mpa;
use shearbox::criteria::{CriterionError, LadanyiArchambault};

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

fn la() -> LadanyiArchambault {
    LadanyiArchambault::new(37.62, 15.0, 27.4, 10.0, 27.4)
}

/// σn = 0.5: r = 1 − 0.5/27.4 = 0.981752; a_s = 1 − r^1.5 = 1 − 0.972753 = 0.027247;
/// v̇ = r^4·tan i = 0.928981 × 0.267949 = 0.248920; S_R = 6.347552 × √1.182482 = 6.902453.
/// Numerator 0.5 × 0.972753 × (0.248920 + 0.770660) + 0.027247 × 6.902453 = 0.495900 +
/// 0.188071 = 0.683971; denominator 1 − 0.972753 × 0.248920 × 0.770660 = 0.813394;
/// τ = 0.683971/0.813394 = 0.840885 MPa.
#[test]
fn at_half_an_mpa() {
    let s = la().evaluate(0.5).unwrap();
    assert!(close(s.sheared_area_ratio, 0.027247, 1e-6));
    assert!(close(s.dilation_rate, 0.248920, 1e-6));
    assert!(close(s.intact_strength_mpa, 6.902453, 1e-6));
    assert!(close(s.shear_strength_mpa, 0.840885, 1e-6));
}

/// σn = 1: r = 0.963504, a_s = 1 − 0.945758 = 0.054242, v̇ = 0.861814 × 0.267949 = 0.230922,
/// S_R = 6.347552 × √1.364964 = 7.415950; numerator 1 × 0.945758 × 1.001582 + 0.054242 ×
/// 7.415950 = 0.947254 + 0.402256 = 1.349510; denominator 1 − 0.945758 × 0.230922 × 0.770660
/// = 0.831690; τ = 1.622611 MPa.
/// σn = 3: r = 0.890511, a_s = 0.159653, v̇ = 0.168504, S_R = 9.187279, τ = 3.834444/0.890873
/// = 4.304141 MPa. σn = 5: r = 0.817518, a_s = 0.260827, v̇ = 0.119686, S_R = 10.668453,
/// τ = 6.073217/0.931821 = 6.517580 MPa.
#[test]
fn across_the_study_range() {
    for (sigma_n, a_s, v_dot, s_r, tau) in [
        (1.0, 0.054242, 0.230922, 7.415950, 1.622611),
        (3.0, 0.159653, 0.168504, 9.187279, 4.304141),
        (5.0, 0.260827, 0.119686, 10.668453, 6.517580),
    ] {
        let s = la().evaluate(sigma_n).unwrap();
        assert!(close(s.sheared_area_ratio, a_s, 1e-6), "{sigma_n}");
        assert!(close(s.dilation_rate, v_dot, 1e-6), "{sigma_n}");
        assert!(close(s.intact_strength_mpa, s_r, 1e-6), "{sigma_n}");
        assert!(close(s.shear_strength_mpa, tau, 1e-6), "{sigma_n}");
    }
}

/// σn ≥ σT: the intact strength. σn = 27.4: S_R = 6.347552 × √11 = 6.347552 × 3.316625 =
/// 21.052448. σn = 30: S_R = 6.347552 × √(1 + 300/27.4) = 6.347552 × 3.456719 = 21.941702.
#[test]
fn intact_branch_at_and_above_the_transition() {
    for (sigma_n, tau) in [(27.4, 21.052448), (30.0, 21.941702)] {
        let s = la().evaluate(sigma_n).unwrap();
        assert_eq!((s.sheared_area_ratio, s.dilation_rate), (1.0, 0.0));
        assert!(close(s.shear_strength_mpa, tau, 1e-6));
        assert_eq!(s.shear_strength_mpa, s.intact_strength_mpa);
    }
    // Just below σT the two branches agree (a_s → 1, v̇ → 0).
    let below = la().shear_strength_mpa(27.4 - 1e-9).unwrap();
    assert!(close(below, 21.052448, 1e-5));
}

/// τ(0) = 0 and the initial slope: a_s ≈ k1·σn/σT, so dτ/dσn at 0 = tan(φμ + i) +
/// k1·S_R(0)/(σT·(1 − tan i·tan φμ)) = 1.308892 + 1.5 × 6.347552/(27.4 × 0.793502) =
/// 1.308892 + 0.437924 = 1.746816.
#[test]
fn zero_stress_and_initial_slope() {
    assert_eq!(la().shear_strength_mpa(0.0).unwrap(), 0.0);
    let h = 1e-7;
    let slope = la().shear_strength_mpa(h).unwrap() / h;
    assert!(close(slope, 1.746816, 1e-5), "{slope}");
}

/// Fairhurst's S_R vanishes at σn = −σt = −2.74 MPa and is refused below.
#[test]
fn fairhurst_vanishes_at_minus_tensile_strength() {
    assert!(close(
        fairhurst_intact_strength_mpa(27.4, 10.0, -2.74).unwrap(),
        0.0,
        1e-6
    ));
    assert!(close(
        fairhurst_intact_strength_mpa(27.4, 10.0, 0.0).unwrap(),
        6.347552,
        1e-6
    ));
    assert!(fairhurst_intact_strength_mpa(27.4, 10.0, -3.0).is_err());
    assert!(fairhurst_intact_strength_mpa(27.4, 0.0, 1.0).is_err());
}

#[test]
fn limits() {
    assert!(matches!(
        la().shear_strength_mpa(-1.0),
        Err(CriterionError::NormalStress { .. })
    ));
    // φμ + i ≥ 90°: the denominator 1 − tan i·tan φμ would be ≤ 0.
    let steep = LadanyiArchambault {
        i_deg: 52.38,
        ..la()
    };
    assert!(matches!(
        steep.shear_strength_mpa(1.0),
        Err(CriterionError::AngleTooLarge { .. })
    ));
    for bad in [
        LadanyiArchambault { n: 0.0, ..la() },
        LadanyiArchambault {
            sigma_c_mpa: -1.0,
            ..la()
        },
        LadanyiArchambault {
            sigma_transition_mpa: 0.0,
            ..la()
        },
        LadanyiArchambault {
            k1: f64::NAN,
            ..la()
        },
        LadanyiArchambault { k2: -4.0, ..la() },
        LadanyiArchambault {
            phi_mu_deg: 95.0,
            ..la()
        },
    ] {
        assert!(bad.shear_strength_mpa(1.0).is_err(), "{bad:?}");
    }
    // The study's σT = 26.3 MPa (Mogi) is accepted and reaches the intact branch sooner.
    let mogi = LadanyiArchambault::new(37.62, 15.0, 27.4, 10.0, 26.3);
    assert_eq!(mogi.evaluate(26.3).unwrap().sheared_area_ratio, 1.0);
}
