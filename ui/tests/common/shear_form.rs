//! A direct shear form as a binary would supply one, for the interface's own tests: the
//! interface keeps no domain defaults, the binary builds its form from the scene schema
//! (and tests that form itself). Shared by the unit tests (`form.rs`) and these tests.

use shearbox_ui::{EnabledWhen, FieldSpec, Follows, FormSpec, OrderRule};

fn titled(f: FieldSpec) -> FieldSpec {
    FieldSpec {
        in_title: true,
        ..f
    }
}

/// Dmin or Dmax following the quality, as the binary's does.
fn by_quality(f: FieldSpec, draft: &str, standard: &str, paper: &str) -> FieldSpec {
    let pair = |q: &str, v: &str| (vec![q.to_string()], v.to_string());
    FieldSpec {
        follows: Some(Follows {
            keys: vec!["quality".into()],
            values: vec![
                pair("draft", draft),
                pair("standard", standard),
                pair("paper", paper),
            ],
        }),
        ..f
    }
}

/// A profile list in the shape (and with the names) of the engine's: planar, three
/// saw-tooth angles, ten JRC classes.
pub fn default_profiles() -> Vec<String> {
    let mut profiles = vec![
        "planar".to_string(),
        "sawtooth15".to_string(),
        "sawtooth25".to_string(),
        "sawtooth35".to_string(),
    ];
    profiles.extend((0..10).map(|i| format!("jrc{}-{}", 2 * i, 2 * i + 2)));
    profiles
}

/// A direct shear form.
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
            titled(FieldSpec::choice(
                "profile",
                "profile",
                &profile_refs,
                "planar",
            )),
            titled(FieldSpec::choice(
                "joint_method",
                "joint method",
                &["bond-removal", "smooth-joint", "genesis"],
                "genesis",
            )),
            titled(FieldSpec::float(
                "normal_stress_mpa",
                "normal stress",
                "MPa",
                0.05,
                20.0,
                1.0,
            )),
            titled(FieldSpec::choice(
                "boundary",
                "boundary",
                &["CNL", "CNS"],
                "CNL",
            )),
            cns_stiffness,
            FieldSpec::float(
                "shear_velocity_m_s",
                "shear velocity",
                "m/s",
                0.001,
                1.0,
                0.1,
            ),
            by_quality(
                FieldSpec::float("dmin_mm", "Dmin", "mm", 0.05, 2.0, 0.28),
                "0.8",
                "0.28",
                "0.14",
            ),
            by_quality(
                FieldSpec::float("dmax_mm", "Dmax", "mm", 0.05, 3.0, 0.42),
                "1.2",
                "0.42",
                "0.21",
            ),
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
        extent_key: Some("max_shear_disp_mm".into()),
    }
}

/// The run screen the binary gives a direct shear test (`scene_form::run_layout`), its
/// x axis spanning `max_shear_mm`.
pub fn run_layout(max_shear_mm: f64) -> shearbox_ui::RunLayout {
    use shearbox_ui::{ChartLabels, RunLayout};
    RunLayout {
        chart: ChartLabels::new("shear stress (MPa)", "mm"),
        second_chart: Some(ChartLabels::new("normal displacement (mm)", "mm")),
        x_min_span: max_shear_mm,
        x_unit: "mm".into(),
        y_unit: "MPa".into(),
        peak_label: "peak τ".into(),
        level: Some(("σn".into(), "MPa".into())),
        energy: true,
        single_step: true,
        checkpoints: true,
        export: true,
    }
}
