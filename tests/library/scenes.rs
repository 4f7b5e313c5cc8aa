//! Scene files (issue 8): good ones resolve; each kind of mistake is refused before any
//! work starts, with an error that names the file, the field and the value; no input
//! makes the parser or the checks panic.

use proptest::prelude::*;
use shearbox::scene::Scene;

fn check(path: &str) -> Result<(), String> {
    let scene = Scene::load(path).map_err(|e| e.to_string())?;
    scene.resolve(path).map(|_| ()).map_err(|e| e.to_string())
}

#[test]
fn good_scenes_resolve() {
    for f in [
        "tests/scenes/good/minimal.toml",
        "tests/scenes/good/full.toml",
    ] {
        check(f).unwrap_or_else(|e| panic!("{f}: {e}"));
    }
}

#[test]
fn every_bad_scene_is_refused_naming_its_mistake() {
    // (file, words the one-line error must contain)
    let cases: &[(&str, &[&str])] = &[
        ("unknown_field", &["normal_stres_mpa"]),
        ("negative_normal_stress", &["test.normal_stress_mpa", "-1"]),
        ("nan_velocity", &["test.shear_velocity_m_s", "NaN"]),
        ("unknown_method", &["joint.method", "glue"]),
        ("unknown_profile", &["joint.profile", "jrc99"]),
        ("dmax_below_dmin", &["specimen.dmax_mm", "0.4"]),
        ("size_ratio_above_3", &["specimen.dmax_mm", "[1, 3]"]),
        ("too_many_particles", &["specimen.dmin_mm", "particles"]),
        ("max_shear_too_long", &["test.max_shear_mm", "80"]),
        ("cns_without_stiffness", &["test.cns_stiffness_mpa_per_mm"]),
        ("unknown_loading", &["test.loading", "cnx"]),
        ("damping_one", &["test.damping", "[0, 1)"]),
        (
            "negative_orientation_chord",
            &["joint.sj_orientation_mm", "-0.5", "[0, 25]"],
        ),
        ("porosity_out_of_range", &["specimen.porosity", "0.7"]),
        ("missing_joint", &["joint"]),
        ("wrong_type", &["normal_stress_mpa"]),
        ("unknown_quality", &["ultra"]),
        (
            "unknown_material",
            &["specimen.material", "granite-of-nowhere"],
        ),
        ("frame_too_wide", &["output.frame_width_px", "100000"]),
        ("negative_frame_time", &["output.frames_at_mm", "-1"]),
        ("short_profile_file", &["joint.profile", "too_short"]),
        ("not_toml", &["not_toml.toml"]),
    ];
    let files = std::fs::read_dir("tests/scenes/bad").unwrap().count();
    assert_eq!(files, cases.len(), "every bad fixture has a case");
    for (name, words) in cases {
        let path = format!("tests/scenes/bad/{name}.toml");
        let err = check(&path).expect_err(&path);
        assert!(
            !err.contains('\n') || err.lines().count() <= 3,
            "{path}: one clear line: {err}"
        );
        assert!(
            err.contains(&path) || err.contains(name),
            "{path}: the file is named: {err}"
        );
        for w in *words {
            assert!(err.contains(w), "{path}: error should mention {w:?}: {err}");
        }
    }
}

fn field_value() -> impl Strategy<Value = String> {
    prop_oneof![
        any::<f64>().prop_map(|v| format!("{v:?}")),
        any::<i64>().prop_map(|v| v.to_string()),
        "[a-z\\-]{0,12}".prop_map(|s| format!("\"{s}\"")),
        Just("nan".to_string()),
        Just("inf".to_string()),
        Just("-inf".to_string()),
        Just("[1.0, -2.0]".to_string()),
        Just("true".to_string()),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1500))]

    /// Random values in every numeric field: resolving never panics.
    #[test]
    fn any_field_value_is_checked_without_panicking(
        section in prop::sample::select(vec!["specimen", "test", "output", "joint"]),
        key in prop::sample::select(vec![
            "length_mm", "height_mm", "dmin_mm", "dmax_mm", "porosity", "isotropic_stress_mpa",
            "normal_stress_mpa", "cns_stiffness_mpa_per_mm", "shear_velocity_m_s", "max_shear_mm",
            "record_every_mm", "box_gap_mm", "damping", "frame_every_mm", "checkpoint_every_mm",
            "frame_width_px", "band_width_mm", "joint_friction", "sj_friction", "loading",
        ]),
        value in field_value(),
    ) {
        let extra = if section == "joint" { String::new() } else { format!("[{section}]\n{key} = {value}\n") };
        let joint_extra = if section == "joint" { format!("{key} = {value}\n") } else { String::new() };
        let text = format!("name = \"fuzz\"\nquality = \"draft\"\n[joint]\nprofile = \"planar\"\nmethod = \"bond-removal\"\n{joint_extra}{extra}");
        if let Ok(scene) = Scene::parse(&text, "fuzz.toml") {
            let _ = scene.resolve("fuzz.toml");
        }
    }

    /// Random text: the parser returns an error or a scene, never a panic.
    #[test]
    fn random_text_never_panics(text in "\\PC{0,300}") {
        if let Ok(scene) = Scene::parse(&text, "fuzz.toml") {
            let _ = scene.resolve("fuzz.toml");
        }
    }
}
