//! Presets shipped inside the binary, so every command works from any folder.

use crate::material::RockMaterial;

/// (name, TOML text) of each embedded material.
pub const MATERIALS: &[(&str, &str)] = &[
    (
        "hawkesbury",
        include_str!("../assets/materials/hawkesbury.toml"),
    ),
    (
        "hawkesbury-table1",
        include_str!("../assets/materials/hawkesbury-table1.toml"),
    ),
];

/// The material a scene or a lab test gets when it names none: Hawkesbury sandstone as
/// calibrated in this engine against the study's Table 2 (see the file's header).
pub const DEFAULT_MATERIAL: &str = "hawkesbury";

/// The study's own micro-properties (Table 1), where a calibration starts.
pub const TABLE1_MATERIAL: &str = "hawkesbury-table1";

#[derive(Debug, thiserror::Error)]
pub enum AssetError {
    #[error("material '{name}' is neither an embedded preset ({known}) nor a readable file: {why}")]
    UnknownMaterial {
        name: String,
        known: String,
        why: String,
    },
    #[error("{file}: {why}")]
    Parse { file: String, why: String },
}

pub fn parse_material(text: &str, file: &str) -> Result<RockMaterial, AssetError> {
    let m: RockMaterial = toml::from_str(text).map_err(|e| AssetError::Parse {
        file: file.to_string(),
        why: e.to_string(),
    })?;
    m.validate().map_err(|why| AssetError::Parse {
        file: file.to_string(),
        why,
    })?;
    Ok(m)
}

/// An embedded material by name, or a TOML file by path.
pub fn material(name_or_path: &str) -> Result<RockMaterial, AssetError> {
    if let Some((_, text)) = MATERIALS.iter().find(|(n, _)| *n == name_or_path) {
        return parse_material(text, name_or_path);
    }
    match std::fs::read_to_string(name_or_path) {
        Ok(text) => parse_material(&text, name_or_path),
        Err(e) => Err(AssetError::UnknownMaterial {
            name: name_or_path.to_string(),
            known: MATERIALS
                .iter()
                .map(|(n, _)| *n)
                .collect::<Vec<_>>()
                .join(", "),
            why: e.to_string(),
        }),
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn embedded_materials_parse_and_table1_matches_the_study() {
        for (name, _) in super::MATERIALS {
            super::material(name).unwrap();
        }
        assert_eq!(
            super::material("hawkesbury-table1").unwrap(),
            crate::material::RockMaterial::hawkesbury_table1()
        );
        // The calibrated preset stays within a few per cent of Table 1 (one iteration).
        let cal = super::material(super::DEFAULT_MATERIAL).unwrap();
        let t1 = crate::material::RockMaterial::hawkesbury_table1();
        assert!((cal.ball_modulus_gpa / t1.ball_modulus_gpa - 1.0).abs() < 0.05);
    }

    #[test]
    fn a_rolling_friction_is_read_checked_and_left_out_at_zero() {
        let text = super::MATERIALS
            .iter()
            .find(|(n, _)| *n == super::DEFAULT_MATERIAL)
            .unwrap()
            .1;
        assert!(
            !text.contains("rolling"),
            "the presets have no rolling resistance"
        );
        let m = super::material(super::DEFAULT_MATERIAL).unwrap();
        assert_eq!(m.ball_rolling_friction, 0.0);
        assert!(
            !toml::to_string(&m).unwrap().contains("rolling"),
            "0 stays out of files"
        );
        let with = |v: &str| {
            let t = text.replace(
                "ball_friction = 0.6",
                &format!("ball_friction = 0.6\nball_rolling_friction = {v}"),
            );
            super::parse_material(&t, "m.toml")
        };
        let m = with("0.25").unwrap();
        assert_eq!(m.ball().rolling_friction, 0.25);
        for bad in ["-0.1", "1.5", "nan"] {
            let e = with(bad).unwrap_err().to_string();
            assert!(
                e.contains("ball_rolling_friction") && e.contains("[0, 1]"),
                "{bad}: {e}"
            );
        }
    }
}
