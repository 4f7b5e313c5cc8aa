//! The shipped profiles in profiles/ are exactly what the generators write, their
//! roughness is what the targets ask, and profiles/README.md's table matches them.
//!
//! `SHEARBOX_REGEN_PROFILES=1 cargo test --no-default-features --test library profiles_builtin`
//! rewrites the files and the table instead of failing (then rebuild: the files are
//! embedded with include_str!).

use std::path::PathBuf;

use shearbox::joints::builtin::{
    builtin_path, builtin_roughness_table, builtin_text, generate_builtin, generated_builtin_text,
    roughness_table,
};
use shearbox::joints::jrc::{JRC_CLASSES, jrc_class};
use shearbox::joints::roughness::{z2_band, z2_of_points};
use shearbox::joints::{
    builtin, builtin_names, parse_profile, z2, z2_from_jrc_jang, z2_from_jrc_tse_cruden,
};

fn regen() -> bool {
    std::env::var("SHEARBOX_REGEN_PROFILES").is_ok_and(|v| v == "1")
}

fn profiles_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("profiles")
}

const TABLE_START: &str = "<!-- roughness-table:start -->\n";
const TABLE_END: &str = "<!-- roughness-table:end -->";

#[test]
fn shipped_files_are_what_the_generators_write() {
    let mut stale = Vec::new();
    for name in builtin_names() {
        let expected = generated_builtin_text(name).unwrap().unwrap();
        let path = profiles_dir().join(builtin_path(name).unwrap());
        let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
        if on_disk != expected {
            if regen() {
                std::fs::create_dir_all(path.parent().unwrap()).unwrap();
                std::fs::write(&path, &expected).unwrap();
                eprintln!("rewrote {}", path.display());
            } else {
                stale.push(path.display().to_string());
            }
        }
    }
    assert!(
        stale.is_empty(),
        "profiles differ from their generators (SHEARBOX_REGEN_PROFILES=1 rewrites them): {stale:?}"
    );
}

#[test]
fn embedded_profiles_parse_to_the_generated_numbers() {
    if regen() {
        return; // the embedded copies are those of the previous build
    }
    for name in builtin_names() {
        let (generated, _) = generate_builtin(name).unwrap().unwrap();
        let loaded = builtin(name).unwrap_or_else(|| panic!("{name} does not parse"));
        assert_eq!(loaded, generated, "{name}");
        assert_eq!(
            parse_profile(builtin_text(name).unwrap(), name).unwrap(),
            generated
        );
        loaded.validate().unwrap();
        loaded.validate_span(100.0).unwrap();
        assert_eq!(loaded.points.len(), 201, "{name}");
        assert_eq!(loaded.sampling_mm, 0.5);
    }
    assert_eq!(builtin("jrc20-22"), None);
}

#[test]
fn readme_table_matches_the_profiles() {
    let generated: Vec<_> = builtin_names()
        .iter()
        .map(|n| generate_builtin(n).unwrap().unwrap().0)
        .collect();
    let table = roughness_table(&generated).unwrap();
    if !regen() {
        assert_eq!(builtin_roughness_table().unwrap(), table);
    }
    let path = profiles_dir().join("README.md");
    let readme = std::fs::read_to_string(&path).unwrap();
    let start = readme
        .find(TABLE_START)
        .expect("README lacks the table start marker")
        + TABLE_START.len();
    let end = readme
        .find(TABLE_END)
        .expect("README lacks the table end marker");
    if readme[start..end] != table {
        if regen() {
            let updated = format!("{}{}{}", &readme[..start], table, &readme[end..]);
            std::fs::write(&path, updated).unwrap();
            return;
        }
        panic!(
            "profiles/README.md's table is stale (SHEARBOX_REGEN_PROFILES=1 rewrites it); expected:\n{table}"
        );
    }
}

/// Each JRC profile's Z2 lies between the two correlations' Z2 for its class's JRC,
/// inclusive, with 5% slack (jrc-targets.md), and near the midpoint it was tuned to.
#[test]
fn jrc_profiles_have_z2_in_the_allowed_band() {
    for class in &JRC_CLASSES {
        let p = builtin(class.name).unwrap_or_else(|| class.profile().unwrap());
        let z = z2(&p).unwrap();
        let (lo, hi) = class.z2_band();
        assert!(
            lo <= z && z <= hi,
            "{}: Z2 {z} outside [{lo}, {hi}]",
            class.name
        );
        // The 1 nm rounding of the heights moves Z2 by well under 1e-4.
        assert!(
            (z - class.z2_target()).abs() < 1e-4,
            "{}: Z2 {z}",
            class.name
        );
        assert!(
            p.source
                .contains("NOT Barton & Choubey's digitised profile")
        );
        assert!(p.source.contains(&format!("seed {}", class.seed)));
        // Detrended, mean height about zero: no overall inclination of the joint.
        assert!(p.mean_height_mm().abs() < 1e-3, "{}", class.name);
        let z_raw = z2_of_points(&p.points);
        assert_eq!(z, z_raw, "a 0.5 mm profile resamples to itself");
    }
}

/// The band formula reproduces the targets table of jrc-targets.md (3 decimals).
#[test]
fn band_matches_the_targets_table() {
    let table = [
        ("jrc0-2", 0.105, 0.064),
        ("jrc2-4", 0.124, 0.090),
        ("jrc4-6", 0.154, 0.129),
        ("jrc6-8", 0.164, 0.142),
        ("jrc8-10", 0.200, 0.186),
        ("jrc10-12", 0.219, 0.208),
        ("jrc12-14", 0.253, 0.245),
        ("jrc14-16", 0.285, 0.278),
        ("jrc16-18", 0.333, 0.324),
        ("jrc18-20", 0.384, 0.369),
    ];
    for (name, tc, jang) in table {
        let c = jrc_class(name).unwrap();
        assert!(
            (z2_from_jrc_tse_cruden(c.jrc) - tc).abs() < 0.0006,
            "{name}"
        );
        assert!((z2_from_jrc_jang(c.jrc) - jang).abs() < 0.0006, "{name}");
        let (lo, hi) = z2_band(c.jrc);
        assert!((lo - 0.95 * tc.min(jang)).abs() < 0.001);
        assert!((hi - 1.05 * tc.max(jang)).abs() < 0.001);
    }
}

/// Different classes are different random profiles, not one shape rescaled.
#[test]
fn jrc_profiles_are_distinct_shapes() {
    let shapes: Vec<Vec<f64>> = JRC_CLASSES
        .iter()
        .map(|c| {
            let p = c.profile().unwrap();
            let z = z2_of_points(&p.points);
            p.points.iter().map(|q| q.1 / z).collect()
        })
        .collect();
    for i in 0..shapes.len() {
        for j in i + 1..shapes.len() {
            let d: f64 = shapes[i]
                .iter()
                .zip(&shapes[j])
                .map(|(a, b)| (a - b).abs())
                .sum();
            assert!(d > 1.0, "classes {i} and {j} share a shape");
        }
    }
}
