//! Patton's bilinear criterion against values worked by hand.

use shearbox::criteria::patton::{PattonBranch, transition_stress_mpa};
use shearbox::criteria::{CriterionError, Patton};

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

/// φμ = 37.62° (the study's planar friction angle), i = 15° (saw-tooth 15°), σn = 1 MPa:
/// φμ + i = 52.62°, tan 52.62° = 1.308892, τ = 1 × 1.308892 = 1.308892 MPa.
#[test]
fn sliding_branch_at_one_mpa() {
    let p = Patton {
        phi_mu_deg: 37.62,
        i_deg: 15.0,
        cj_mpa: 1.0,
        phi_r_deg: 30.0,
        sigma_transition_mpa: 3.0,
    };
    assert!(close(p.shear_strength_mpa(1.0).unwrap(), 1.308892, 1e-6));
    assert_eq!(p.branch(1.0).unwrap(), PattonBranch::Sliding);
    // Above σT = 3: τ = c_j + σn·tan φr = 1 + 4 × tan 30° = 1 + 4 × 0.577350 = 3.309401.
    assert!(close(p.shear_strength_mpa(4.0).unwrap(), 3.309401, 1e-6));
    assert_eq!(
        p.branch(3.0).unwrap(),
        PattonBranch::Shearing,
        "σn = σT shears"
    );
}

/// The two lines meet where σT·tan(φμ + i) = c_j + σT·tan φr:
/// σT = c_j/(tan 52.62° − tan 30°) = 1/(1.308892 − 0.577350) = 1/0.731542 = 1.366975 MPa,
/// where τ = 1.366975 × 1.308892 = 1.789223 = 1 + 1.366975 × 0.577350.
#[test]
fn transition_from_the_intersection() {
    let s_t = transition_stress_mpa(37.62, 15.0, 1.0, 30.0).unwrap();
    assert!(close(s_t, 1.366975, 1e-6));
    let p = Patton::with_intersection(37.62, 15.0, 1.0, 30.0).unwrap();
    assert_eq!(p.sigma_transition_mpa, s_t);
    let below = p.shear_strength_mpa(s_t * (1.0 - 1e-12)).unwrap();
    let at = p.shear_strength_mpa(s_t).unwrap();
    assert!(
        close(below, 1.789223, 1e-6) && close(at, 1.789223, 1e-6),
        "continuous"
    );
    // At 2 MPa: 1 + 2 × 0.577350 = 2.154701.
    assert!(close(p.shear_strength_mpa(2.0).unwrap(), 2.154701, 1e-6));
    // c_j = 0 puts the intersection at the origin.
    assert_eq!(transition_stress_mpa(37.62, 15.0, 0.0, 30.0).unwrap(), 0.0);
}

#[test]
fn limits() {
    let p = Patton::with_intersection(37.62, 15.0, 1.0, 30.0).unwrap();
    // σn = 0: the sliding line through the origin.
    assert_eq!(p.shear_strength_mpa(0.0).unwrap(), 0.0);
    assert!(matches!(
        p.shear_strength_mpa(-0.1),
        Err(CriterionError::NormalStress { .. })
    ));
    assert!(matches!(
        p.shear_strength_mpa(f64::NAN),
        Err(CriterionError::NotFinite { .. })
    ));
    // φμ + i = 60° + 30° = 90°: tan blows up.
    let steep = Patton {
        phi_mu_deg: 60.0,
        i_deg: 30.0,
        ..p
    };
    assert!(matches!(
        steep.shear_strength_mpa(1.0),
        Err(CriterionError::AngleTooLarge { angle_deg, .. }) if angle_deg == 90.0
    ));
    assert!(transition_stress_mpa(60.0, 35.0, 1.0, 30.0).is_err());
    // The sliding line must be the steeper for the lines to meet at σn ≥ 0.
    assert!(matches!(
        transition_stress_mpa(30.0, 5.0, 1.0, 35.0),
        Err(CriterionError::OutOfRange {
            field: "phi_r_deg",
            ..
        })
    ));
    assert!(transition_stress_mpa(30.0, 5.0, -1.0, 20.0).is_err());
    assert!(
        Patton {
            sigma_transition_mpa: -1.0,
            ..p
        }
        .shear_strength_mpa(1.0)
        .is_err()
    );
    assert!(Patton { i_deg: -5.0, ..p }.shear_strength_mpa(1.0).is_err());
    // σT = +∞: sliding at any stress.
    let slide_only = Patton {
        sigma_transition_mpa: f64::INFINITY,
        ..p
    };
    assert!(close(
        slide_only.shear_strength_mpa(100.0).unwrap(),
        130.8892,
        1e-4
    ));
    let msg = steep.shear_strength_mpa(1.0).unwrap_err().to_string();
    assert!(msg.contains("90") && msg.contains("Patton"), "{msg}");
}
