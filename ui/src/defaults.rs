//! The default direct shear form, used when the binary supplies none and by the tests.
//!
//! Ranges bracket the study's conditions (paper.md §5: σn 0.5–5 MPa, 0.1 m/s, Dmin 0.28 mm,
//! Dmax 0.42 mm) with room to explore; the binary may replace the whole spec.

use crate::field::{EnabledWhen, FieldSpec, FormSpec, OrderRule};

/// The study's profiles (paper.md §7): planar, three saw-tooth angles, Barton's ten JRC.
pub fn default_profiles() -> Vec<String> {
    let mut profiles = vec![
        "planar".to_string(),
        "sawtooth-15".to_string(),
        "sawtooth-25".to_string(),
        "sawtooth-35".to_string(),
    ];
    profiles.extend((0..10).map(|i| format!("jrc-{}-{}", 2 * i, 2 * i + 2)));
    profiles
}

/// The scene form of a direct shear test.
pub fn default_form_spec() -> FormSpec {
    let profiles = default_profiles();
    let profile_refs: Vec<&str> = profiles.iter().map(String::as_str).collect();
    let mut cns_stiffness = FieldSpec::float(
        "cns_stiffness_mpa_per_mm",
        "CNS stiffness",
        "MPa/mm",
        0.01,
        100.0,
        1.0,
    );
    cns_stiffness.enabled_when = Some(EnabledWhen {
        key: "boundary".into(),
        equals: "CNS".into(),
    });
    FormSpec {
        fields: vec![
            FieldSpec::choice("profile", "profile", &profile_refs, "planar"),
            FieldSpec::choice(
                "joint_method",
                "joint method",
                &["bond-removal", "smooth-joint", "genesis"],
                "genesis",
            ),
            FieldSpec::float("normal_stress_mpa", "normal stress", "MPa", 0.05, 20.0, 1.0),
            FieldSpec::choice("boundary", "boundary", &["CNL", "CNS"], "CNL"),
            cns_stiffness,
            FieldSpec::float(
                "shear_velocity_m_s",
                "shear velocity",
                "m/s",
                0.001,
                1.0,
                0.1,
            ),
            FieldSpec::float("dmin_mm", "Dmin", "mm", 0.05, 2.0, 0.28),
            FieldSpec::float("dmax_mm", "Dmax", "mm", 0.05, 3.0, 0.42),
            FieldSpec::float(
                "max_shear_disp_mm",
                "max shear displacement",
                "mm",
                0.1,
                20.0,
                4.0,
            ),
            FieldSpec::choice(
                "quality",
                "quality",
                &["draft", "standard", "paper"],
                "standard",
            ),
            FieldSpec::seed(),
        ],
        order_rules: vec![OrderRule {
            lower: "dmin_mm".into(),
            upper: "dmax_mm".into(),
        }],
    }
}
