//! The default direct shear form, used when the binary supplies none and by the tests.
//!
//! Ranges bracket the study's conditions (paper.md §5: σn 0.5–5 MPa, 0.1 m/s, Dmin 0.28 mm,
//! Dmax 0.42 mm) with room to explore; the binary may replace the whole spec.

use crate::field::{EnabledWhen, FieldKind, FieldSpec, FormSpec, OrderRule};
use crate::params::ParamValue;

fn choice(key: &str, label: &str, options: &[&str], default: &str) -> FieldSpec {
    FieldSpec {
        key: key.into(),
        label: label.into(),
        unit: String::new(),
        kind: FieldKind::Choice {
            options: options.iter().map(|s| s.to_string()).collect(),
        },
        default: ParamValue::Choice(default.into()),
        enabled_when: None,
    }
}

fn float(key: &str, label: &str, unit: &str, min: f64, max: f64, default: f64) -> FieldSpec {
    FieldSpec {
        key: key.into(),
        label: label.into(),
        unit: unit.into(),
        kind: FieldKind::Float { min, max },
        default: ParamValue::Float(default),
        enabled_when: None,
    }
}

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
    let mut cns_stiffness = float(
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
            choice("profile", "profile", &profile_refs, "planar"),
            choice(
                "joint_method",
                "joint method",
                &["bond-removal", "smooth-joint", "genesis"],
                "genesis",
            ),
            float("normal_stress_mpa", "normal stress", "MPa", 0.05, 20.0, 1.0),
            choice("boundary", "boundary", &["CNL", "CNS"], "CNL"),
            cns_stiffness,
            float(
                "shear_velocity_m_s",
                "shear velocity",
                "m/s",
                0.001,
                1.0,
                0.1,
            ),
            float("dmin_mm", "Dmin", "mm", 0.05, 2.0, 0.28),
            float("dmax_mm", "Dmax", "mm", 0.05, 3.0, 0.42),
            float(
                "max_shear_disp_mm",
                "max shear displacement",
                "mm",
                0.1,
                20.0,
                4.0,
            ),
            choice(
                "quality",
                "quality",
                &["draft", "standard", "paper"],
                "standard",
            ),
            FieldSpec {
                key: "seed".into(),
                label: "seed".into(),
                unit: String::new(),
                kind: FieldKind::Integer {
                    min: 0,
                    max: u32::MAX as i64,
                },
                default: ParamValue::Int(1),
                enabled_when: None,
            },
        ],
        order_rules: vec![OrderRule {
            lower: "dmin_mm".into(),
            upper: "dmax_mm".into(),
        }],
    }
}
