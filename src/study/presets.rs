//! The study's own sweeps, embedded from `assets/studies/*.toml` so `shearbox study
//! sawtooth` works from any folder.

use super::StudyError;
use super::spec::StudySpec;

/// (name, TOML text), in the order `shearbox study --list` prints them.
pub const STUDIES: &[(&str, &str)] = &[
    (
        "sawtooth",
        include_str!("../../assets/studies/sawtooth.toml"),
    ),
    ("jrc", include_str!("../../assets/studies/jrc.toml")),
    (
        "jrc-fine",
        include_str!("../../assets/studies/jrc-fine.toml"),
    ),
    ("planar", include_str!("../../assets/studies/planar.toml")),
    (
        "bond-removal",
        include_str!("../../assets/studies/bond-removal.toml"),
    ),
    (
        "smooth-joint",
        include_str!("../../assets/studies/smooth-joint.toml"),
    ),
    (
        "reference",
        include_str!("../../assets/studies/reference.toml"),
    ),
    (
        "frontier",
        include_str!("../../assets/studies/frontier.toml"),
    ),
    ("ci", include_str!("../../assets/studies/ci.toml")),
];

pub fn names() -> Vec<&'static str> {
    STUDIES.iter().map(|(n, _)| *n).collect()
}

/// An embedded study by name.
pub fn preset(name: &str) -> Option<Result<StudySpec, StudyError>> {
    STUDIES
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(n, text)| StudySpec::parse(text, &format!("assets/studies/{n}.toml")))
}

/// An embedded study by name, or a study file; also returns the name to cite in errors.
pub fn load(name_or_path: &str) -> Result<(StudySpec, String), StudyError> {
    if let Some(s) = preset(name_or_path) {
        return Ok((s?, format!("assets/studies/{name_or_path}.toml")));
    }
    let text = std::fs::read_to_string(name_or_path).map_err(|e| StudyError::Parse {
        file: name_or_path.to_string(),
        why: format!(
            "not an embedded study ({}) and not a readable file: {e}",
            names().join(", ")
        ),
    })?;
    Ok((
        StudySpec::parse(&text, name_or_path)?,
        name_or_path.to_string(),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::Plan;

    #[test]
    fn every_embedded_study_parses_plans_and_is_named_after_its_file() {
        for (name, _) in STUDIES {
            let spec = preset(name).unwrap().unwrap();
            assert_eq!(spec.name, *name);
            let plan = Plan::new(spec, name).unwrap();
            assert!(!plan.runs.is_empty());
        }
        let jrc = Plan::new(preset("jrc").unwrap().unwrap(), "jrc").unwrap();
        assert_eq!(jrc.runs.len(), 60);
        let saw = Plan::new(preset("sawtooth").unwrap().unwrap(), "sawtooth").unwrap();
        assert_eq!(saw.runs.len(), 18);
        assert_eq!(saw.runs[0].name, "sawtooth15-genesis-sn0.5-seed1");
    }
}
