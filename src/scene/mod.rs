//! Scenes: what a direct shear run needs, as a TOML file (or an embedded preset), and
//! nothing more. A scene resolves into the lab's `ShearSpec` plus the outputs it asks for;
//! every field is checked first, and an error names the file, the field, the value and
//! what is allowed.

pub mod presets;

use serde::{Deserialize, Serialize};

use crate::joints::{self, Profile, assembly::JointMethod, assembly::SpecimenSpec};
use crate::labs::direct_shear::{NormalLoading, ShearSpec};
use crate::laws::SmoothJointProps;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Quality {
    /// Coarse particles (0.8–1.2 mm) and a fast shear: about a minute, for smoke tests.
    Draft,
    /// The study's calibration particle size (0.28–0.42 mm).
    #[default]
    Standard,
    /// The study's own setting: 0.14–0.21 mm particles for shear box genesis, 0.1 m/s.
    Paper,
}

impl Quality {
    pub fn parse(s: &str) -> Option<Quality> {
        match s {
            "draft" => Some(Quality::Draft),
            "standard" => Some(Quality::Standard),
            "paper" => Some(Quality::Paper),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Quality::Draft => "draft",
            Quality::Standard => "standard",
            Quality::Paper => "paper",
        }
    }

    /// (Dmin, Dmax) in mm for a joint method.
    pub fn particle_size_mm(self, method: &str) -> (f64, f64) {
        match (self, method) {
            (Quality::Draft, _) => (0.8, 1.2),
            (Quality::Standard, _) => (0.28, 0.42),
            (Quality::Paper, "genesis") => (0.14, 0.21),
            (Quality::Paper, _) => (0.28, 0.42),
        }
    }

    pub fn shear_velocity_m_s(self) -> f64 {
        match self {
            Quality::Draft => 0.5,
            Quality::Standard => 0.2,
            Quality::Paper => 0.1,
        }
    }

    pub fn record_every_mm(self) -> f64 {
        match self {
            Quality::Draft => 0.02,
            Quality::Standard => 0.01,
            Quality::Paper => 0.005,
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    pub name: String,
    #[serde(default)]
    pub description: String,
    #[serde(default = "one")]
    pub seed: u64,
    #[serde(default)]
    pub quality: Quality,
    #[serde(default)]
    pub specimen: SpecimenSection,
    pub joint: JointSection,
    #[serde(default)]
    pub test: TestSection,
    #[serde(default)]
    pub output: OutputSection,
}

fn one() -> u64 {
    1
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SpecimenSection {
    pub length_mm: f64,
    pub height_mm: f64,
    /// Default: from the quality.
    pub dmin_mm: Option<f64>,
    pub dmax_mm: Option<f64>,
    pub porosity: f64,
    /// Embedded material name or TOML file.
    pub material: String,
    /// Isotropic stress of the genesis, MPa (the study: 1% of the UCS).
    pub isotropic_stress_mpa: f64,
}

impl Default for SpecimenSection {
    fn default() -> Self {
        SpecimenSection {
            length_mm: 100.0,
            height_mm: 40.0,
            dmin_mm: None,
            dmax_mm: None,
            porosity: 0.16,
            material: crate::assets::DEFAULT_MATERIAL.to_string(),
            isotropic_stress_mpa: 0.274,
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointSection {
    /// Embedded profile name (`shearbox profiles`) or a CSV file of x_mm,y_mm.
    pub profile: String,
    /// bond-removal, smooth-joint or genesis.
    pub method: String,
    /// Bond removal: unbonded band half-width (default Dmax) and its particles' friction.
    #[serde(default)]
    pub band_width_mm: Option<f64>,
    #[serde(default = "default_joint_friction")]
    pub joint_friction: f64,
    /// Smooth joint micro-properties (calibrated against Table 3 of the study by default).
    #[serde(default = "default_sj_kn")]
    pub sj_normal_stiffness_mpa_per_mm: f64,
    #[serde(default = "default_sj_ks")]
    pub sj_shear_stiffness_mpa_per_mm: f64,
    #[serde(default = "default_sj_mu")]
    pub sj_friction: f64,
    /// Let disk spin enter the smooth joint (PFC's contact-point convention); off, the
    /// joint slides on the blocks' translations only (see `SmoothJointProps::spin`).
    #[serde(default)]
    pub sj_spin: bool,
    /// Chord, mm, over which a smooth joint takes the profile's orientation at its contact.
    /// Default 0: the profile segment under the contact, the study's rule. A chord of about
    /// a particle diameter keeps particles much coarser than the profile's sampling from
    /// climbing bumps they cannot resolve (README, "Physics notes").
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sj_orientation_mm: Option<f64>,
}

fn default_joint_friction() -> f64 {
    0.005
}
/// Smooth-joint micro-properties from `shearbox calibrate-joint --quality draft` against
/// Table 3 of the study (Kn 28.77 MPa/mm, Ks 6.42 MPa/mm, φ 37.62°); the run and its
/// iterations are kept in `assets/calibration/smooth-joint-draft.toml`. The study's own
/// micro-values (200, 50, 0.78) give Kn 38.2 MPa/mm and φ 38.3° in this engine.
pub const SJ_NORMAL_STIFFNESS_MPA_PER_MM: f64 = 94.05;
pub const SJ_SHEAR_STIFFNESS_MPA_PER_MM: f64 = 55.98;
pub const SJ_FRICTION: f64 = 0.7504;

fn default_sj_kn() -> f64 {
    SJ_NORMAL_STIFFNESS_MPA_PER_MM
}
fn default_sj_ks() -> f64 {
    SJ_SHEAR_STIFFNESS_MPA_PER_MM
}
fn default_sj_mu() -> f64 {
    SJ_FRICTION
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TestSection {
    pub normal_stress_mpa: f64,
    /// cnl or cns.
    pub loading: String,
    pub cns_stiffness_mpa_per_mm: f64,
    /// Default: from the quality.
    pub shear_velocity_m_s: Option<f64>,
    pub max_shear_mm: f64,
    pub record_every_mm: Option<f64>,
    pub box_gap_mm: f64,
    pub damping: f64,
    pub consolidation_max_steps: u64,
    /// Time step (s); by default `timestep_safety` × the critical step, re-estimated as the
    /// contacts change. A fixed step above the critical one is refused, with the critical
    /// value named, unless `reduce_timestep` lets it be reduced.
    pub timestep_s: Option<f64>,
    pub timestep_safety: f64,
    pub reduce_timestep: bool,
}

impl Default for TestSection {
    fn default() -> Self {
        TestSection {
            normal_stress_mpa: 1.0,
            loading: "cnl".into(),
            cns_stiffness_mpa_per_mm: 0.0,
            shear_velocity_m_s: None,
            max_shear_mm: 5.0,
            record_every_mm: None,
            box_gap_mm: 1.2,
            damping: 0.7,
            consolidation_max_steps: 200_000,
            timestep_s: None,
            timestep_safety: 0.8,
            reduce_timestep: false,
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OutputSection {
    /// Write the curves and model frames at the peak and at the end.
    pub figures: bool,
    /// Extra model frames at these shear displacements (mm).
    pub frames_at_mm: Vec<f64>,
    /// A model frame every this many mm (0: none), and an animation of them.
    pub frame_every_mm: f64,
    pub animation: bool,
    /// Track the energy ledger (kinetic, strain, friction, damping, boundary work).
    pub energy: bool,
    /// Write a checkpoint every this many mm of shear (0: never).
    pub checkpoint_every_mm: f64,
    /// Pixel size of model frames.
    pub frame_width_px: u32,
    pub frame_height_px: u32,
}

impl Default for OutputSection {
    fn default() -> Self {
        OutputSection {
            figures: false,
            frames_at_mm: Vec::new(),
            frame_every_mm: 0.0,
            animation: false,
            energy: false,
            checkpoint_every_mm: 0.0,
            frame_width_px: 2400,
            frame_height_px: 1000,
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    #[error("{file}: {why}")]
    Parse { file: String, why: String },
    #[error("{file}: {field} = {value} is invalid: {why}")]
    Field {
        file: String,
        field: String,
        value: String,
        why: String,
    },
}

/// Command-line overrides, applied after the scene file and before validation.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Overrides {
    pub normal_stress_mpa: Option<f64>,
    pub max_shear_mm: Option<f64>,
    pub seed: Option<u64>,
    pub quality: Option<Quality>,
    pub figures: Option<bool>,
    pub checkpoint_every_mm: Option<f64>,
}

impl Scene {
    pub fn parse(text: &str, file: &str) -> Result<Scene, SceneError> {
        toml::from_str(text).map_err(|e| toml_error(&e, text, file))
    }

    /// An embedded preset by name, or a TOML file.
    pub fn load(name_or_path: &str) -> Result<Scene, SceneError> {
        if let Some(s) = presets::preset(name_or_path) {
            return Ok(s);
        }
        let text = std::fs::read_to_string(name_or_path).map_err(|e| SceneError::Parse {
            file: name_or_path.to_string(),
            why: format!(
                "not an embedded preset (see `shearbox presets`) and not a readable file: {e}"
            ),
        })?;
        Scene::parse(&text, name_or_path)
    }

    pub fn apply(&mut self, o: &Overrides) {
        if let Some(v) = o.normal_stress_mpa {
            self.test.normal_stress_mpa = v;
        }
        if let Some(v) = o.max_shear_mm {
            self.test.max_shear_mm = v;
        }
        if let Some(v) = o.seed {
            self.seed = v;
        }
        if let Some(q) = o.quality {
            self.quality = q;
        }
        if let Some(f) = o.figures {
            self.output.figures = f;
        }
        if let Some(c) = o.checkpoint_every_mm {
            self.output.checkpoint_every_mm = c;
        }
    }

    /// Checks every field and builds the lab's spec.
    pub fn resolve(&self, file: &str) -> Result<ShearSpec, SceneError> {
        let field = |f: &str, v: &dyn std::fmt::Display, why: &str| SceneError::Field {
            file: file.to_string(),
            field: f.to_string(),
            value: v.to_string(),
            why: why.to_string(),
        };
        let positive = |f: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(v)
            } else {
                Err(field(f, &v, "must be a positive number"))
            }
        };
        let method_name = self.joint.method.as_str();
        let (dmin0, dmax0) = self.quality.particle_size_mm(method_name);
        let sp = &self.specimen;
        let length = positive("specimen.length_mm", sp.length_mm)?;
        let height = positive("specimen.height_mm", sp.height_mm)?;
        let dmin = positive("specimen.dmin_mm", sp.dmin_mm.unwrap_or(dmin0))?;
        let dmax = positive("specimen.dmax_mm", sp.dmax_mm.unwrap_or(dmax0.max(dmin)))?;
        if dmax < dmin {
            return Err(field(
                "specimen.dmax_mm",
                &dmax,
                &format!("must be at least dmin_mm = {dmin}"),
            ));
        }
        if dmax > 3.0 * dmin {
            return Err(field(
                "specimen.dmax_mm",
                &dmax,
                &format!("Dmax/Dmin must lie in [1, 3] (dmin_mm = {dmin})"),
            ));
        }
        if height < 10.0 * dmax {
            return Err(field(
                "specimen.dmax_mm",
                &dmax,
                &format!("the {height} mm specimen must be at least ten particles high"),
            ));
        }
        let particles = crate::genesis::particle_count(
            length * height * 1e-6,
            sp.porosity,
            dmin * 1e-3,
            dmax * 1e-3,
        );
        if particles > 3_000_000 {
            return Err(field(
                "specimen.dmin_mm",
                &dmin,
                &format!("{particles} particles is more than the 3 million a run may have"),
            ));
        }
        if !(sp.porosity > 0.05 && sp.porosity < 0.5) {
            return Err(field(
                "specimen.porosity",
                &sp.porosity,
                "must lie in (0.05, 0.5)",
            ));
        }
        let material = crate::assets::material(&sp.material)
            .map_err(|e| field("specimen.material", &sp.material, &e.to_string()))?;
        let iso = positive("specimen.isotropic_stress_mpa", sp.isotropic_stress_mpa)?;
        let profile = resolve_profile(&self.joint.profile)
            .map_err(|e| field("joint.profile", &self.joint.profile, &e))?;
        profile
            .validate_span(length)
            .map_err(|e| field("joint.profile", &self.joint.profile, &e.to_string()))?;
        let j = &self.joint;
        let method = match method_name {
            "bond-removal" => {
                let band = j.band_width_mm.unwrap_or(dmax);
                if !(band.is_finite() && band >= 0.0 && band < 0.25 * height) {
                    return Err(field(
                        "joint.band_width_mm",
                        &band,
                        "must be ≥ 0 and below a quarter of the height",
                    ));
                }
                if !(j.joint_friction.is_finite()
                    && j.joint_friction >= 0.0
                    && j.joint_friction <= 10.0)
                {
                    return Err(field(
                        "joint.joint_friction",
                        &j.joint_friction,
                        "must lie in [0, 10]",
                    ));
                }
                JointMethod::BondRemoval {
                    band_width_mm: band,
                    joint_friction: j.joint_friction,
                }
            }
            "smooth-joint" => JointMethod::SmoothJoint,
            "genesis" => JointMethod::Genesis,
            other => {
                return Err(field(
                    "joint.method",
                    &other,
                    "must be bond-removal, smooth-joint or genesis",
                ));
            }
        };
        let kn = positive(
            "joint.sj_normal_stiffness_mpa_per_mm",
            j.sj_normal_stiffness_mpa_per_mm,
        )?;
        let ks = positive(
            "joint.sj_shear_stiffness_mpa_per_mm",
            j.sj_shear_stiffness_mpa_per_mm,
        )?;
        if !(j.sj_friction.is_finite() && j.sj_friction >= 0.0 && j.sj_friction <= 10.0) {
            return Err(field(
                "joint.sj_friction",
                &j.sj_friction,
                "must lie in [0, 10]",
            ));
        }
        let window = match j.sj_orientation_mm {
            Some(w) if !(w.is_finite() && (0.0..=0.25 * length).contains(&w)) => {
                return Err(field(
                    "joint.sj_orientation_mm",
                    &w,
                    &format!(
                        "must lie in [0, {}] mm (a quarter of the length)",
                        0.25 * length
                    ),
                ));
            }
            Some(w) => w,
            None => 0.0,
        };
        let t = &self.test;
        let loading = match t.loading.as_str() {
            "cnl" => NormalLoading::Cnl,
            "cns" => {
                let k = t.cns_stiffness_mpa_per_mm;
                if !(k.is_finite() && k > 0.0 && k <= 1e4) {
                    return Err(field(
                        "test.cns_stiffness_mpa_per_mm",
                        &k,
                        "must lie in (0, 10000] MPa/mm for cns loading",
                    ));
                }
                NormalLoading::Cns {
                    stiffness_mpa_per_mm: k,
                }
            }
            other => return Err(field("test.loading", &other, "must be cnl or cns")),
        };
        let sn = t.normal_stress_mpa;
        if !(sn.is_finite() && sn > 0.0 && sn <= 200.0) {
            return Err(field(
                "test.normal_stress_mpa",
                &sn,
                "must lie in (0, 200] MPa",
            ));
        }
        let v = t
            .shear_velocity_m_s
            .unwrap_or(self.quality.shear_velocity_m_s());
        if !(v.is_finite() && v > 0.0 && v <= 100.0) {
            return Err(field(
                "test.shear_velocity_m_s",
                &v,
                "must lie in (0, 100] m/s",
            ));
        }
        let max = t.max_shear_mm;
        if !(max.is_finite() && max > 0.0 && max <= 0.5 * length) {
            return Err(field(
                "test.max_shear_mm",
                &max,
                &format!("must lie in (0, {}] mm (half the specimen)", 0.5 * length),
            ));
        }
        let rec = t
            .record_every_mm
            .unwrap_or(self.quality.record_every_mm())
            .min(max);
        if !(rec.is_finite() && rec > 0.0) {
            return Err(field("test.record_every_mm", &rec, "must be positive"));
        }
        if !(t.box_gap_mm.is_finite() && t.box_gap_mm >= 0.0 && t.box_gap_mm < 0.25 * height) {
            return Err(field(
                "test.box_gap_mm",
                &t.box_gap_mm,
                "must be ≥ 0 and below a quarter of the height",
            ));
        }
        if !(t.damping.is_finite() && t.damping >= 0.0 && t.damping < 1.0) {
            return Err(field("test.damping", &t.damping, "must lie in [0, 1)"));
        }
        let timestep = match t.timestep_s {
            None => {
                let sf = t.timestep_safety;
                if !(sf.is_finite() && sf > 0.0 && sf < 1.0) {
                    return Err(field("test.timestep_safety", &sf, "must lie in (0, 1)"));
                }
                crate::TimeStep::Auto { safety: sf }
            }
            Some(dt) => {
                if !(dt.is_finite() && dt > 0.0 && dt < 1e-3) {
                    return Err(field("test.timestep_s", &dt, "must lie in (0, 1e-3) s"));
                }
                if t.reduce_timestep {
                    crate::TimeStep::AtMost(dt)
                } else {
                    crate::TimeStep::Fixed(dt)
                }
            }
        };
        if t.consolidation_max_steps == 0 {
            return Err(field(
                "test.consolidation_max_steps",
                &0,
                "must be at least 1",
            ));
        }
        let o = &self.output;
        for (f, x) in [
            ("output.frame_every_mm", o.frame_every_mm),
            ("output.checkpoint_every_mm", o.checkpoint_every_mm),
        ] {
            if !(x.is_finite() && x >= 0.0) {
                return Err(field(f, &x, "must be ≥ 0 (0 switches it off)"));
            }
        }
        if let Some(x) = o
            .frames_at_mm
            .iter()
            .find(|x| !(x.is_finite() && **x >= 0.0))
        {
            return Err(field(
                "output.frames_at_mm",
                x,
                "every displacement must be ≥ 0",
            ));
        }
        for (f, px) in [
            ("output.frame_width_px", o.frame_width_px),
            ("output.frame_height_px", o.frame_height_px),
        ] {
            if !(64..=16384).contains(&px) {
                return Err(field(f, &px, "must lie in [64, 16384] pixels"));
            }
        }
        Ok(ShearSpec {
            specimen: SpecimenSpec {
                length_mm: length,
                height_mm: height,
                dmin_mm: dmin,
                dmax_mm: dmax,
                porosity: sp.porosity,
                material,
                profile,
                method,
                smooth_joint: SmoothJointProps {
                    spin: j.sj_spin,
                    ..SmoothJointProps::from_mpa_per_mm(kn, ks, j.sj_friction)
                },
                sj_orientation_window_mm: window,
                isotropic_stress_pa: iso * 1e6,
                seed: self.seed,
            },
            box_gap_mm: t.box_gap_mm,
            normal_stress_mpa: sn,
            loading,
            shear_velocity_m_s: v,
            max_shear_mm: max,
            record_every_mm: rec,
            damping: t.damping,
            energy: o.energy,
            consolidation_max_steps: t.consolidation_max_steps,
            timestep,
        })
    }
}

/// A TOML error as one line: `file:line:column: message`.
pub fn toml_error(e: &toml::de::Error, text: &str, file: &str) -> SceneError {
    let at = e.span().map(|s| {
        let before = &text[..s.start.min(text.len())];
        let line = before.matches('\n').count() + 1;
        let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
        let source = text.lines().nth(line - 1).unwrap_or("").trim();
        format!("line {line}, column {col} (`{source}`): ")
    });
    SceneError::Parse {
        file: file.to_string(),
        why: format!(
            "{}{}",
            at.unwrap_or_default(),
            e.message().trim().replace('\n', " ")
        ),
    }
}

/// An embedded profile by name, or a profile file (the shipped format or plain x_mm,y_mm).
pub fn resolve_profile(name_or_path: &str) -> Result<Profile, String> {
    if let Some(p) = joints::builtin(name_or_path) {
        return Ok(p);
    }
    let path = std::path::Path::new(name_or_path);
    if !path.exists() {
        return Err(format!(
            "not an embedded profile ({}) and no such file",
            joints::builtin_names().join(", ")
        ));
    }
    joints::load_profile(path).map_err(|e| e.to_string())
}
