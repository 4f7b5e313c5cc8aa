//! Variants of a study: the same sweep run once per named setting, each a list of scene
//! fields set by path (`test.damping = 0.5`, `quality = "draft"`), as `shearbox run --set`
//! takes them. A study of variants compares settings against a reference (`frontier`), one
//! knob at a time, instead of judging one setting against the criteria.

use serde::{Deserialize, Serialize};

use super::StudyError;
use crate::scene::{Quality, Scene};

/// One setting: a name (it ends the runs' folder names) and the fields it sets.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Variant {
    /// Letters, digits, `.` and `_` (no `-`, which separates a run name's parts).
    pub name: String,
    #[serde(default)]
    pub description: String,
    /// `path = value` in TOML syntax, applied in order over the study's own settings.
    #[serde(default)]
    pub set: Vec<String>,
    /// The sweep's cases (profile, normal stress) this variant runs, every method and seed
    /// of each; empty, all of them. A setting that costs as much as the reference or more
    /// (a smaller step, a slower shear) is measured on the cases that answer its question
    /// rather than on every case of the sweep.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub cases: Vec<Case>,
    /// The seeds this variant runs each of its cases on; empty, the study's. A candidate
    /// for a preset runs more seeds than the study's one, as the bar's verdict on it can
    /// only be sure once its own scatter is measured (docs/frontier.md, "The bar").
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub seeds: Vec<u64>,
    /// The quality preset this variant is, as `shearbox run --quality` gives it to a user:
    /// its runs take the preset's own particle sizes, shear velocity and record interval,
    /// none of the study's settings (only its sweep and outputs), and the variant sets
    /// nothing. The report's "Quality presets" table, the README and `--help` read a
    /// preset's measured error and cost from it (issue 16, item 7).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub preset: Option<Quality>,
}

/// One case of a study's sweep.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Case {
    pub profile: String,
    pub normal_stress_mpa: f64,
}

/// What the variants are measured against: a finished study's folder (whose plan holds the
/// same profiles, methods and normal stresses), or one of this study's own variants.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrontierSpec {
    /// A study folder (`--out` of `shearbox study`), relative to the working directory.
    #[serde(default)]
    pub reference_study: Option<String>,
    #[serde(default)]
    pub reference_variant: Option<String>,
    /// The accuracy a variant must keep on every case it runs to be within the report's
    /// bar: peak strength within this many % of the reference's seed mean ...
    #[serde(default = "default_peak_tolerance_pct")]
    pub peak_tolerance_pct: f64,
    /// ... and peak dilation within this many degrees (defaults: issue 16's targets for a
    /// ten-minute test, 5% and 1°).
    #[serde(default = "default_dilation_tolerance_deg")]
    pub dilation_tolerance_deg: f64,
}

fn default_peak_tolerance_pct() -> f64 {
    5.0
}

fn default_dilation_tolerance_deg() -> f64 {
    1.0
}

impl Default for FrontierSpec {
    fn default() -> Self {
        FrontierSpec {
            reference_study: None,
            reference_variant: None,
            peak_tolerance_pct: default_peak_tolerance_pct(),
            dilation_tolerance_deg: default_dilation_tolerance_deg(),
        }
    }
}

/// Fields a variant may not set: the sweep's own axes and what the study sets for every
/// run, which a comparison needs equal on both sides.
const FIXED: [&str; 7] = [
    "name",
    "description",
    "seed",
    "test.normal_stress_mpa",
    "test.max_shear_mm",
    "joint.profile",
    "joint.method",
];

impl Variant {
    /// Whether this variant runs the sweep's case (profile, σn).
    pub fn runs_case(&self, profile: &str, normal_stress_mpa: f64) -> bool {
        self.cases.is_empty()
            || self
                .cases
                .iter()
                .any(|c| c.profile == profile && c.normal_stress_mpa == normal_stress_mpa)
    }

    /// The seeds the variant runs: its own, or the study's.
    pub fn seeds<'a>(&'a self, study: &'a [u64]) -> &'a [u64] {
        if self.seeds.is_empty() {
            study
        } else {
            &self.seeds
        }
    }

    /// Each `set` line as (path, value).
    pub fn assignments(&self) -> Vec<(&str, &str)> {
        self.set
            .iter()
            .map(|line| match line.split_once('=') {
                Some((p, v)) => (p.trim(), v.trim()),
                None => (line.trim(), ""),
            })
            .collect()
    }

    /// Sets the variant's fields on a run's scene; a refusal names the variant's line.
    pub fn apply(&self, scene: &mut Scene, file: &str) -> Result<(), StudyError> {
        for (k, (path, value)) in self.assignments().into_iter().enumerate() {
            let source = format!("{file}: variants.{}.set[{k}]", self.name);
            scene.set_from(&source, path, value)?;
        }
        Ok(())
    }
}

/// Checks names and lines before any scene is built (the values are checked by applying
/// them, `Plan::new`).
pub fn validate(
    variants: &[Variant],
    frontier: Option<&FrontierSpec>,
    sweep: (&[String], &[f64]),
    file: &str,
) -> Result<(), StudyError> {
    let err = |field: String, value: &str, why: &str| StudyError::Field {
        file: file.to_string(),
        field,
        value: value.to_string(),
        why: why.to_string(),
    };
    for (k, v) in variants.iter().enumerate() {
        let plain = !v.name.is_empty()
            && v.name.len() <= 32
            && v.name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || matches!(c, '.' | '_'));
        if !plain {
            return Err(err(
                format!("variants[{k}].name"),
                &format!("{:?}", v.name),
                "must be 1 to 32 letters, digits, '.' or '_'",
            ));
        }
        if variants[..k].iter().any(|o| o.name == v.name) {
            return Err(err(
                format!("variants[{k}].name"),
                &format!("{:?}", v.name),
                "is listed twice",
            ));
        }
        let (profiles, stresses) = sweep;
        for (j, c) in v.cases.iter().enumerate() {
            let field = format!("variants.{}.cases[{j}]", v.name);
            if !profiles.contains(&c.profile) {
                return Err(err(
                    format!("{field}.profile"),
                    &format!("{:?}", c.profile),
                    &format!(
                        "must be one of the study's profiles: {}",
                        profiles.join(", ")
                    ),
                ));
            }
            if !stresses.contains(&c.normal_stress_mpa) {
                let list: Vec<String> = stresses.iter().map(f64::to_string).collect();
                return Err(err(
                    format!("{field}.normal_stress_mpa"),
                    &c.normal_stress_mpa.to_string(),
                    &format!(
                        "must be one of the study's normal stresses: {} MPa",
                        list.join(", ")
                    ),
                ));
            }
            if v.cases[..j].contains(c) {
                return Err(err(
                    field,
                    &format!("{} at {} MPa", c.profile, c.normal_stress_mpa),
                    "is listed twice",
                ));
            }
        }
        for (j, seed) in v.seeds.iter().enumerate() {
            if v.seeds[..j].contains(seed) {
                return Err(err(
                    format!("variants.{}.seeds[{j}]", v.name),
                    &seed.to_string(),
                    "is listed twice",
                ));
            }
        }
        if let Some(q) = v.preset {
            if !v.set.is_empty() {
                return Err(err(
                    format!("variants.{}.set", v.name),
                    &format!("{:?}", v.set),
                    &format!(
                        "must be empty: the variant is the `{}` preset as a user runs it (preset = \"{}\"), so it changes nothing",
                        q.name(),
                        q.name()
                    ),
                ));
            }
            if let Some(o) = variants[..k].iter().find(|o| o.preset == Some(q)) {
                return Err(err(
                    format!("variants.{}.preset", v.name),
                    &format!("{:?}", q.name()),
                    &format!("is already the preset of variant {}", o.name),
                ));
            }
        }
        for (j, (path, value)) in v.assignments().into_iter().enumerate() {
            let field = format!("variants.{}.set[{j}]", v.name);
            if value.is_empty() {
                return Err(err(field, &v.set[j], "must read `path = value`"));
            }
            if FIXED.contains(&path) || path.starts_with("output.") {
                return Err(err(
                    field,
                    path,
                    "is set by the study for every run (its sweep or its outputs), so a variant may not change it",
                ));
            }
        }
    }
    let Some(f) = frontier else {
        return Ok(());
    };
    if variants.is_empty() {
        return Err(err(
            "frontier".into(),
            "[frontier]",
            "compares variants: list at least one [[variants]]",
        ));
    }
    for (field, value, max) in [
        ("frontier.peak_tolerance_pct", f.peak_tolerance_pct, 100.0),
        (
            "frontier.dilation_tolerance_deg",
            f.dilation_tolerance_deg,
            45.0,
        ),
    ] {
        if !(value > 0.0 && value <= max) {
            return Err(err(
                field.into(),
                &value.to_string(),
                &format!("must lie in (0, {max}]"),
            ));
        }
    }
    match (&f.reference_study, &f.reference_variant) {
        (Some(_), None) => Ok(()),
        (None, Some(r)) if variants.iter().any(|v| &v.name == r) => Ok(()),
        (None, Some(r)) => Err(err(
            "frontier.reference_variant".into(),
            &format!("{r:?}"),
            &format!(
                "must name one of the variants: {}",
                variants
                    .iter()
                    .map(|v| v.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        )),
        _ => Err(err(
            "frontier".into(),
            "[frontier]",
            "give exactly one of reference_study (a finished study's folder) and reference_variant",
        )),
    }
}
