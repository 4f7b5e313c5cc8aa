//! The study file (TOML): what to sweep (profiles × joint methods × normal stresses ×
//! seeds), how every run is set up (quality, shear distance, optional specimen, test and
//! joint overrides in the scene's own section and field names), and the inputs of the
//! criteria the runs are judged against (docs/model.md, "Shear strength criteria"). Every
//! field is checked before a run starts; an error names the file, the field, the value and
//! what is allowed.

use serde::{Deserialize, Serialize};

use super::StudyError;
use crate::joints;
use crate::scene::{Quality, presets as scene_presets};

/// More runs than this is a typing mistake, not a study (the paper's whole validation is
/// 78 runs).
pub const MAX_RUNS: usize = 10_000;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudySpec {
    /// Letters, digits, `.`, `_` and `-`: it titles the report and may name folders.
    pub name: String,
    #[serde(default)]
    pub description: String,
    /// draft, standard or paper (particle size and shear velocity, see `Quality`).
    #[serde(default = "default_quality")]
    pub quality: String,
    /// Embedded profile names (`shearbox profiles`): the criteria need each one's
    /// asperity angle or JRC, which a user file does not carry.
    pub profiles: Vec<String>,
    /// bond-removal, smooth-joint, genesis.
    pub methods: Vec<String>,
    pub normal_stresses_mpa: Vec<f64>,
    #[serde(default = "default_seeds")]
    pub seeds: Vec<u64>,
    #[serde(default = "default_max_shear")]
    pub max_shear_mm: f64,
    /// A run writes a checkpoint every this many mm of shear (0: never), so a killed study
    /// resumes its unfinished runs from there instead of from scratch.
    #[serde(default = "default_checkpoint")]
    pub checkpoint_every_mm: f64,
    /// Write the study's figures (needs the `figures` feature).
    #[serde(default = "yes")]
    pub figures: bool,
    #[serde(default)]
    pub specimen: SpecimenOverrides,
    #[serde(default)]
    pub test: TestOverrides,
    #[serde(default)]
    pub joint: JointOverrides,
    #[serde(default)]
    pub criteria: CriteriaInputs,
    /// Settings to compare, the whole sweep once each (`variants`); none: one setting.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub variants: Vec<super::variants::Variant>,
    /// What the variants are measured against (the speed–accuracy frontier).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub frontier: Option<super::variants::FrontierSpec>,
}

fn default_quality() -> String {
    "standard".into()
}
fn default_seeds() -> Vec<u64> {
    vec![1]
}
fn default_max_shear() -> f64 {
    5.0
}
fn default_checkpoint() -> f64 {
    0.5
}
fn yes() -> bool {
    true
}

/// Scene `[specimen]` fields a study may set for all its runs (unset: the scene default).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SpecimenOverrides {
    pub length_mm: Option<f64>,
    pub height_mm: Option<f64>,
    pub dmin_mm: Option<f64>,
    pub dmax_mm: Option<f64>,
    pub porosity: Option<f64>,
    pub material: Option<String>,
    pub isotropic_stress_mpa: Option<f64>,
}

/// Scene `[test]` fields a study may set for all its runs.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TestOverrides {
    pub loading: Option<crate::scene::Loading>,
    pub cns_stiffness_mpa_per_mm: Option<f64>,
    pub shear_velocity_m_s: Option<f64>,
    pub record_every_mm: Option<f64>,
    pub box_gap_mm: Option<f64>,
    pub damping: Option<f64>,
    pub consolidation_max_steps: Option<u64>,
    pub timestep_s: Option<f64>,
    pub timestep_safety: Option<f64>,
    pub reduce_timestep: Option<bool>,
}

/// Scene `[joint]` fields a study may set for all its runs.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct JointOverrides {
    pub band_width_mm: Option<f64>,
    pub joint_friction: Option<f64>,
    pub sj_normal_stiffness_mpa_per_mm: Option<f64>,
    pub sj_shear_stiffness_mpa_per_mm: Option<f64>,
    pub sj_friction: Option<f64>,
    pub sj_spin: Option<bool>,
}

/// The material constants the criteria need (docs/model.md, "Shear strength criteria"), in
/// MPa and degrees.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CriteriaInputs {
    /// σc, the laboratory UCS of Hawkesbury sandstone (Table 2).
    pub ucs_mpa: f64,
    /// σt, for Ladanyi–Archambault's n = σc/σt. The study does not report one; the default
    /// is the mean of Shearbox's own Brazilian tests of the default (calibrated) material,
    /// 12 mm discs, seeds 1–5: 3.29, 4.48, 4.59, 3.06, 4.25 MPa, mean 3.93, SD 0.7
    /// (`shearbox lab brazilian --width-mm 12 --seed N`). The Table 1 material gives a
    /// mean of 4.69 MPa over the same seeds.
    pub tensile_strength_mpa: f64,
    /// φb, the basic friction angle of the sawn planar joint (Table 3, laboratory).
    pub basic_friction_deg: f64,
    /// σT, the brittle–ductile transition stress: 26.3 MPa by Mogi's approach, as the study.
    pub transition_stress_mpa: f64,
    /// JCS for Barton–Choubey; unset, σc (an unweathered joint).
    pub jcs_mpa: Option<f64>,
}

impl Default for CriteriaInputs {
    fn default() -> Self {
        CriteriaInputs {
            ucs_mpa: 27.4,
            tensile_strength_mpa: 3.9,
            basic_friction_deg: 37.62,
            transition_stress_mpa: 26.3,
            jcs_mpa: None,
        }
    }
}

impl CriteriaInputs {
    pub fn jcs(&self) -> f64 {
        self.jcs_mpa.unwrap_or(self.ucs_mpa)
    }

    /// Ladanyi–Archambault's n = σc/σt.
    pub fn n(&self) -> f64 {
        self.ucs_mpa / self.tensile_strength_mpa
    }
}

impl StudySpec {
    pub fn parse(text: &str, file: &str) -> Result<StudySpec, StudyError> {
        // One line naming the field, as a scene file's error does.
        let spec: StudySpec = toml::from_str(text).map_err(|e| {
            let why = match crate::scene::toml_error(&e, text, file) {
                crate::scene::SceneError::Parse { why, .. } => why,
                other => other.to_string(),
            };
            StudyError::Parse {
                file: file.to_string(),
                why,
            }
        })?;
        spec.validate(file)?;
        Ok(spec)
    }

    pub fn quality(&self) -> Quality {
        Quality::parse(&self.quality).unwrap_or_default()
    }

    /// The specimen length the runs will have (the override or the scene default).
    pub fn length_mm(&self) -> f64 {
        self.specimen.length_mm.unwrap_or(100.0)
    }

    /// The runs the plan will hold. A variant's `cases` are checked to be distinct cases of
    /// the sweep before this counts them (`validate`).
    pub fn run_count(&self) -> usize {
        let all = self.profiles.len() * self.normal_stresses_mpa.len();
        let runs: usize = if self.variants.is_empty() {
            all * self.seeds.len()
        } else {
            self.variants
                .iter()
                .map(|v| {
                    let cases = if v.cases.is_empty() {
                        all
                    } else {
                        v.cases.len()
                    };
                    cases * v.seeds(&self.seeds).len()
                })
                .sum()
        };
        runs * self.methods.len()
    }

    /// Checks the study's own fields; the scene fields are checked when the plan resolves
    /// every run's scene (`Plan::new`).
    pub fn validate(&self, file: &str) -> Result<(), StudyError> {
        let err = |field: &str, value: &dyn std::fmt::Display, why: &str| StudyError::Field {
            file: file.to_string(),
            field: field.to_string(),
            value: crate::labs::limits::tidy(value.to_string()),
            why: why.to_string(),
        };
        let plain = |s: &str| {
            !s.is_empty()
                && s.len() <= 64
                && s.chars()
                    .all(|c| c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-'))
        };
        if !plain(&self.name) {
            return Err(err(
                "name",
                &format!("{:?}", self.name),
                "must be 1 to 64 letters, digits, '.', '_' or '-'",
            ));
        }
        if Quality::parse(&self.quality).is_none() {
            return Err(err(
                "quality",
                &format!("{:?}", self.quality),
                "must be draft, standard or paper",
            ));
        }
        let quoted = |s: &String| format!("{s:?}");
        list_of(&self.profiles, quoted, |p| {
            scene_presets::PROFILES.contains(&p.as_str())
        })
        .map_err(|(v, why)| {
            err(
                "profiles",
                &v,
                &why.unwrap_or_else(|| {
                    format!(
                        "must be embedded profile names: {}",
                        joints::builtin_names().join(", ")
                    )
                }),
            )
        })?;
        list_of(&self.methods, quoted, |m| {
            scene_presets::METHODS.contains(&m.as_str())
        })
        .map_err(|(v, why)| {
            err(
                "methods",
                &v,
                &why.unwrap_or_else(|| "must be bond-removal, smooth-joint or genesis".into()),
            )
        })?;
        list_of(
            &self.normal_stresses_mpa,
            |s| s.to_string(),
            |s| s.is_finite() && *s > 0.0 && *s <= 200.0,
        )
        .map_err(|(v, why)| {
            err(
                "normal_stresses_mpa",
                &v,
                &why.unwrap_or_else(|| "every normal stress must lie in (0, 200] MPa".into()),
            )
        })?;
        list_of(&self.seeds, |s| s.to_string(), |_| true)
            .map_err(|(v, why)| err("seeds", &v, &why.unwrap_or_default()))?;
        let half = 0.5 * self.length_mm();
        let m = self.max_shear_mm;
        if !(m.is_finite() && m > 0.0 && m <= half) {
            return Err(err(
                "max_shear_mm",
                &m,
                &format!("must lie in (0, {half}] mm (half the specimen length)"),
            ));
        }
        let c = self.checkpoint_every_mm;
        if !(c.is_finite() && c >= 0.0) {
            return Err(err(
                "checkpoint_every_mm",
                &c,
                "must be ≥ 0 mm (0: no checkpoints)",
            ));
        }
        super::variants::validate(
            &self.variants,
            self.frontier.as_ref(),
            (&self.profiles, &self.normal_stresses_mpa),
            file,
        )?;
        let n = self.run_count();
        if n > MAX_RUNS {
            return Err(err(
                "normal_stresses_mpa",
                &format!("{} stresses", self.normal_stresses_mpa.len()),
                &format!("the sweep has {n} runs, more than the {MAX_RUNS} a study may have"),
            ));
        }
        self.validate_criteria(file)
    }

    fn validate_criteria(&self, file: &str) -> Result<(), StudyError> {
        let c = &self.criteria;
        let err = |field: &str, value: f64, why: &str| StudyError::Field {
            file: file.to_string(),
            field: format!("criteria.{field}"),
            value: crate::labs::limits::tidy(value.to_string()),
            why: why.to_string(),
        };
        let in_range = |field: &str, v: f64, lo: f64, hi: f64| {
            if v.is_finite() && v > lo && v <= hi {
                Ok(())
            } else {
                Err(err(field, v, &format!("must lie in ({lo}, {hi}] MPa")))
            }
        };
        in_range("ucs_mpa", c.ucs_mpa, 0.0, 1000.0)?;
        let t = c.tensile_strength_mpa;
        if !(t.is_finite() && t > 0.0 && t < c.ucs_mpa) {
            return Err(err(
                "tensile_strength_mpa",
                t,
                &format!("must lie in (0, ucs_mpa = {}) MPa", c.ucs_mpa),
            ));
        }
        let f = c.basic_friction_deg;
        if !(f.is_finite() && f > 0.0 && f < 90.0) {
            return Err(err("basic_friction_deg", f, "must lie in (0, 90) degrees"));
        }
        in_range(
            "transition_stress_mpa",
            c.transition_stress_mpa,
            0.0,
            1000.0,
        )?;
        if let Some(j) = c.jcs_mpa {
            in_range("jcs_mpa", j, 0.0, 1000.0)?;
        }
        Ok(())
    }
}

/// A non-empty list without repeats whose every item passes `ok`; on failure the bad
/// value as `show` writes it and, for an empty list or a repeat, why (otherwise the
/// caller says what is allowed).
fn list_of<T: PartialEq>(
    items: &[T],
    show: impl Fn(&T) -> String,
    ok: impl Fn(&T) -> bool,
) -> Result<(), (String, Option<String>)> {
    if items.is_empty() {
        return Err(("[]".into(), Some("must list at least one".into())));
    }
    for (k, it) in items.iter().enumerate() {
        if !ok(it) {
            return Err((show(it), None));
        }
        if items[..k].contains(it) {
            return Err((show(it), Some("is listed twice".into())));
        }
    }
    Ok(())
}
