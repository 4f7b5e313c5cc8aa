//! Scenes: what a direct shear run needs, as a TOML file (or an embedded preset), and
//! nothing more. A scene resolves into the lab's `ShearSpec` plus the outputs it asks for;
//! every field is checked first, and an error names the file, the field, the value and
//! what is allowed.

pub mod joint_defaults;
pub mod presets;
pub mod schema;
pub mod set;

use serde::{Deserialize, Serialize};

use crate::joints::{self, Profile};
use crate::labs::direct_shear::{NormalLoading, ShearSpec};
use crate::labs::limits;
use crate::specimens::{JointMethod, SpecimenSpec};

use crate::laws::SmoothJointProps;
pub use schema::{Loading, Method};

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
    /// Every quality, coarsest first.
    pub const ALL: [Quality; 3] = [Quality::Draft, Quality::Standard, Quality::Paper];

    pub fn parse(s: &str) -> Option<Quality> {
        Quality::ALL.into_iter().find(|q| q.name() == s)
    }

    pub fn name(self) -> &'static str {
        match self {
            Quality::Draft => "draft",
            Quality::Standard => "standard",
            Quality::Paper => "paper",
        }
    }

    /// (Dmin, Dmax) in mm for a joint method.
    pub fn particle_size_mm(self, method: Method) -> (f64, f64) {
        match (self, method) {
            (Quality::Draft, _) => (0.8, 1.2),
            (Quality::Standard, _) => (0.28, 0.42),
            (Quality::Paper, Method::Genesis) => (0.14, 0.21),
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

    /// The platen servo's integral time (steps) unless a scene sets it. Draft's coarse
    /// teeth rise by more per step (0.5 m/s, a step 2.9× standard's: 7× the shear a step),
    /// and with 2 000 steps the platen lagged them: σn 2.6% rms off its target on a 15°
    /// saw-tooth while shearing, 0.63% with 100 (docs/measurements.md, "The normal
    /// stress's hold"). Standard and paper hold σn within 1% with 2 000.
    pub fn servo_integral_steps(self) -> f64 {
        match self {
            Quality::Draft => crate::labs::direct_shear::DRAFT_SERVO_INTEGRAL_STEPS,
            Quality::Standard | Quality::Paper => crate::labs::direct_shear::SERVO_INTEGRAL_STEPS,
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
    /// Graded resolution (docs/model.md, "Graded resolution"): the particles beyond the
    /// joint's fine band are this many times the fine ones (1: uniform). Left out of a
    /// file while 1, as are the two below while unset, so older scenes keep their run id.
    #[serde(skip_serializing_if = "crate::serde_util::is_one")]
    pub far_field_scale: f64,
    /// Half-thickness of the fine band from the joint trace (mm). Default: the profile's
    /// peak-to-valley height plus five fine Dmax.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fine_band_mm: Option<f64>,
    /// Width over which the size grades from fine to coarse (mm). Default: three coarse
    /// Dmax.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub grading_mm: Option<f64>,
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
            far_field_scale: 1.0,
            fine_band_mm: None,
            grading_mm: None,
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointSection {
    /// Embedded profile name (`shearbox profiles`) or a CSV file of x_mm,y_mm.
    pub profile: String,
    pub method: Method,
    /// Bond removal: unbonded band half-width (default Dmax) and its particles' friction.
    #[serde(default)]
    pub band_width_mm: Option<f64>,
    #[serde(default = "default_joint_friction")]
    pub joint_friction: f64,
    /// Smooth joint micro-properties. Left out, each takes the calibration against Table 3
    /// of the study made nearest the joint's particle size (`joint_defaults`); a run's
    /// folder keeps the values it ran with (`Scene::run_toml`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sj_normal_stiffness_mpa_per_mm: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sj_shear_stiffness_mpa_per_mm: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sj_friction: Option<f64>,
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
impl JointSection {
    /// k̄n, k̄s (MPa/mm) and μj: the scene's, or the calibration nearest `dmin_mm`.
    pub fn smooth_joint_values(&self, dmin_mm: f64) -> (f64, f64, f64) {
        let (kn, ks, mu) = joint_defaults::nearest(dmin_mm).values();
        (
            self.sj_normal_stiffness_mpa_per_mm.unwrap_or(kn),
            self.sj_shear_stiffness_mpa_per_mm.unwrap_or(ks),
            self.sj_friction.unwrap_or(mu),
        )
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TestSection {
    pub normal_stress_mpa: f64,
    pub loading: Loading,
    pub cns_stiffness_mpa_per_mm: f64,
    /// Default: from the quality.
    pub shear_velocity_m_s: Option<f64>,
    pub max_shear_mm: f64,
    pub record_every_mm: Option<f64>,
    pub box_gap_mm: f64,
    pub damping: f64,
    /// The shear over which the upper block's vertical damping frame averages the box's
    /// vertical velocity (mm; 0: from rest). docs/model.md, "Local damping".
    pub damping_frame_average_mm: f64,
    pub consolidation_max_steps: u64,
    /// Time step (s); by default `timestep_safety` × the critical step, re-estimated as the
    /// contacts change. A fixed step above the critical one is refused, with the critical
    /// value named, unless `reduce_timestep` lets it be reduced.
    pub timestep_s: Option<f64>,
    pub timestep_safety: f64,
    pub reduce_timestep: bool,
    /// Inertial masses times this factor for the test (1: none; the step grows by its
    /// square root). Left out of a file while 1, so older scenes keep their run id.
    #[serde(skip_serializing_if = "crate::serde_util::is_one")]
    pub density_scale: f64,
    /// σn within this share of the target ends the consolidation. Left out of a file at
    /// its default (1%).
    #[serde(skip_serializing_if = "is_default_consolidation_tolerance")]
    pub consolidation_tolerance: f64,
    /// The platen servo's integral time in steps (0: proportional only). Default: from
    /// the quality (`Quality::servo_integral_steps`). A run folder's scene.toml writes it
    /// out unless it is 2 000 at standard or paper, the value every build left out.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub servo_integral_steps: Option<f64>,
}

fn is_default_consolidation_tolerance(v: &f64) -> bool {
    *v == crate::labs::direct_shear::CONSOLIDATION_TOLERANCE
}

impl Default for TestSection {
    fn default() -> Self {
        TestSection {
            normal_stress_mpa: 1.0,
            loading: Loading::Cnl,
            cns_stiffness_mpa_per_mm: 0.0,
            shear_velocity_m_s: None,
            max_shear_mm: 5.0,
            record_every_mm: None,
            box_gap_mm: 1.2,
            damping: 0.7,
            damping_frame_average_mm: crate::labs::direct_shear::DAMPING_FRAME_AVERAGE_MM,
            consolidation_max_steps: 200_000,
            timestep_s: None,
            timestep_safety: 0.8,
            reduce_timestep: false,
            density_scale: 1.0,
            consolidation_tolerance: crate::labs::direct_shear::CONSOLIDATION_TOLERANCE,
            servo_integral_steps: None,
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
    /// A model frame every this many mm (0: none), and an animation of them; `animation`
    /// alone asks for one of 40 frames over the shear.
    pub frame_every_mm: f64,
    pub animation: bool,
    /// Track the energy ledger (kinetic, strain, friction, damping, boundary work).
    pub energy: bool,
    /// Write a checkpoint every this many mm of shear (0: never).
    pub checkpoint_every_mm: f64,
    /// VTK files for ParaView (`vtk/`, docs/run-folders.md) every this many mm of shear
    /// (0: none). Left out of the file when 0, so a scene without it keeps its run id.
    #[serde(skip_serializing_if = "crate::serde_util::is_zero")]
    pub vtk_every_mm: f64,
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
            vtk_every_mm: 0.0,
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
    pub animation: Option<bool>,
    pub checkpoint_every_mm: Option<f64>,
    pub vtk_every_mm: Option<f64>,
}

impl Scene {
    /// The smallest particle diameter at the joint (mm): the scene's, or its quality's.
    pub fn joint_dmin_mm(&self) -> f64 {
        self.specimen
            .dmin_mm
            .unwrap_or(self.quality.particle_size_mm(self.joint.method).0)
    }

    /// The platen servo's integral time (steps): the scene's, or its quality's.
    pub fn servo_integral_steps(&self) -> f64 {
        self.test
            .servo_integral_steps
            .unwrap_or(self.quality.servo_integral_steps())
    }

    /// The scene as its run runs it: the defaults that depend on the particle size (the
    /// smooth joint's) written out, so a run folder's scene.toml, and with it the run id,
    /// says which values the run used, whatever a later build defaults to.
    pub fn for_run(&self) -> Scene {
        let mut s = self.clone();
        let (kn, ks, mu) = s.joint.smooth_joint_values(s.joint_dmin_mm());
        s.joint.sj_normal_stiffness_mpa_per_mm = Some(kn);
        s.joint.sj_shear_stiffness_mpa_per_mm = Some(ks);
        s.joint.sj_friction = Some(mu);
        // Draft's shorter integral is written out, so its runs are told apart from the
        // draft runs before it, which ran with 2 000 steps and left the field out; 2 000
        // at standard and paper stays out, so their run ids are the ones they had.
        let servo = s.servo_integral_steps();
        let legacy = crate::labs::direct_shear::SERVO_INTEGRAL_STEPS;
        let left_out = servo == legacy && s.quality.servo_integral_steps() == legacy;
        s.test.servo_integral_steps = (!left_out).then_some(servo);
        s
    }

    /// `for_run` as TOML: what a run folder keeps as its scene.toml.
    pub fn run_toml(&self) -> Result<String, toml::ser::Error> {
        toml::to_string(&self.for_run())
    }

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
        let mut scene = Scene::parse(&text, name_or_path)?;
        // A profile file named relative to the scene is found beside the scene, wherever
        // the command runs from; the path kept is the one that was found, so the
        // scene.toml a run writes into its folder still points at it.
        let profile = std::path::Path::new(&scene.joint.profile);
        if crate::joints::builtin(&scene.joint.profile).is_none()
            && profile.is_relative()
            && let Some(dir) = std::path::Path::new(name_or_path).parent()
        {
            scene.joint.profile = dir.join(profile).to_string_lossy().into_owned();
        }
        Ok(scene)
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
        if let Some(a) = o.animation {
            self.output.animation = a;
        }
        // No figures means none: not the frames or the animation the file asks for either.
        if let Some(f) = o.figures {
            self.output.figures = f;
            if !f {
                self.output.frames_at_mm.clear();
                self.output.frame_every_mm = 0.0;
                self.output.animation = false;
            }
        }
        if let Some(c) = o.checkpoint_every_mm {
            self.output.checkpoint_every_mm = c;
        }
        if let Some(v) = o.vtk_every_mm {
            self.output.vtk_every_mm = v;
        }
    }

    /// Checks every field (against `schema::NUMBERS` and the bounds that depend on the
    /// specimen) and builds the lab's spec. The one validation of a scene: the CLI, the
    /// workbench and the studies all come through here.
    pub fn resolve(&self, file: &str) -> Result<ShearSpec, SceneError> {
        let ck = Check { file };
        let (dmin0, dmax0) = self.quality.particle_size_mm(self.joint.method);
        let sp = &self.specimen;
        let length = ck.num("specimen.length_mm", sp.length_mm)?;
        let height = ck.num("specimen.height_mm", sp.height_mm)?;
        let dmin = ck.num("specimen.dmin_mm", sp.dmin_mm.unwrap_or(dmin0))?;
        let dmax = ck.num("specimen.dmax_mm", sp.dmax_mm.unwrap_or(dmax0.max(dmin)))?;
        if !limits::DMAX_OVER_DMIN.contains(dmax / dmin) {
            return Err(ck.field(
                "specimen.dmax_mm",
                &dmax,
                &format!(
                    "Dmax/Dmin {} (dmin_mm = {dmin})",
                    limits::DMAX_OVER_DMIN.check(dmax / dmin).unwrap_err()
                ),
            ));
        }
        if height < 10.0 * dmax {
            return Err(ck.field(
                "specimen.dmax_mm",
                &dmax,
                &format!("the {height} mm specimen must be at least ten particles high"),
            ));
        }
        let porosity = ck.num("specimen.porosity", sp.porosity)?;
        let particles = crate::genesis::particle_count(
            length * height * 1e-6,
            porosity,
            dmin * 1e-3,
            dmax * 1e-3,
        );
        if particles > 3_000_000 {
            return Err(ck.field(
                "specimen.dmin_mm",
                &dmin,
                &format!("{particles} particles is more than the 3 million a run may have"),
            ));
        }
        let material = crate::assets::material(&sp.material)
            .map_err(|e| ck.field("specimen.material", &sp.material, &e.to_string()))?;
        let iso = ck.num("specimen.isotropic_stress_mpa", sp.isotropic_stress_mpa)?;
        let profile = resolve_profile(&self.joint.profile)
            .map_err(|e| ck.field("joint.profile", &self.joint.profile, &e))?;
        // The trace the specimen will be cut along, so a profile too tall for the
        // specimen is refused here, before any folder or genesis, naming the file.
        crate::specimens::trace(&profile, length, height).map_err(|e| {
            ck.field(
                "joint.profile",
                &self.joint.profile,
                &e.to_string()
                    .replace(&format!("profile = {} is invalid: ", profile.name), ""),
            )
        })?;
        let grading = self.resolve_grading(&ck, &profile, height, dmax)?;
        let (method, smooth_joint, window) = self.resolve_joint(&ck, length, height, dmax)?;
        self.check_output(&ck)?;
        let specimen = SpecimenSpec {
            length_mm: length,
            height_mm: height,
            dmin_mm: dmin,
            dmax_mm: dmax,
            porosity,
            material,
            profile,
            method,
            smooth_joint,
            sj_orientation_window_mm: window,
            isotropic_stress_pa: iso * 1e6,
            seed: self.seed,
            grading,
        };
        self.resolve_test(&ck, specimen)
    }

    /// The graded resolution's band and grading with their defaults, or none (uniform).
    fn resolve_grading(
        &self,
        ck: &Check,
        profile: &crate::joints::Profile,
        height: f64,
        dmax: f64,
    ) -> Result<Option<crate::specimens::Grading>, SceneError> {
        let sp = &self.specimen;
        let scale = ck.num("specimen.far_field_scale", sp.far_field_scale)?;
        if scale == 1.0 {
            return Ok(None);
        }
        if height < 10.0 * scale * dmax {
            return Err(ck.field(
                "specimen.far_field_scale",
                &scale,
                &format!(
                    "the far field's Dmax {:.3} mm leaves fewer than ten particles in the {height} mm specimen's height",
                    scale * dmax
                ),
            ));
        }
        // The asperities' whole height and five disks beyond it: the study's cracks stay
        // within a few particles of the surface they break from.
        let amplitude = (profile.max_height_mm() - profile.min_height_mm()).max(0.0);
        let band = sp.fine_band_mm.unwrap_or(amplitude + 5.0 * dmax);
        let band = ck.num_in(
            "specimen.fine_band_mm",
            band,
            limits::FINE_BAND_MM.up_to(0.5 * height),
        )?;
        let grading = ck.num(
            "specimen.grading_mm",
            sp.grading_mm.unwrap_or(3.0 * scale * dmax),
        )?;
        Ok(Some(crate::specimens::Grading {
            fine_band_mm: band,
            grading_mm: grading,
            far_field_scale: scale,
        }))
    }

    fn resolve_joint(
        &self,
        ck: &Check,
        length: f64,
        height: f64,
        dmax: f64,
    ) -> Result<(JointMethod, SmoothJointProps, f64), SceneError> {
        let j = &self.joint;
        let method = match j.method {
            Method::BondRemoval => {
                let band = j.band_width_mm.unwrap_or(dmax);
                ck.num_in(
                    "joint.band_width_mm",
                    band,
                    limits::BAND_WIDTH_MM.up_to(0.25 * height),
                )?;
                JointMethod::BondRemoval {
                    band_width_mm: band,
                    joint_friction: ck.num("joint.joint_friction", j.joint_friction)?,
                }
            }
            Method::SmoothJoint => JointMethod::SmoothJoint,
            Method::Genesis => JointMethod::Genesis,
        };
        let (kn, ks, mu) = j.smooth_joint_values(self.joint_dmin_mm());
        let kn = ck.num("joint.sj_normal_stiffness_mpa_per_mm", kn)?;
        let ks = ck.num("joint.sj_shear_stiffness_mpa_per_mm", ks)?;
        let mu = ck.num("joint.sj_friction", mu)?;
        let window = match j.sj_orientation_mm {
            Some(w) => ck.num_in(
                "joint.sj_orientation_mm",
                w,
                limits::SJ_ORIENTATION_MM.up_to(0.25 * length),
            )?,
            None => 0.0,
        };
        let props = SmoothJointProps {
            spin: j.sj_spin,
            ..SmoothJointProps::from_mpa_per_mm(kn, ks, mu)
        };
        Ok((method, props, window))
    }

    /// The test section around a checked specimen.
    fn resolve_test(&self, ck: &Check, specimen: SpecimenSpec) -> Result<ShearSpec, SceneError> {
        let (length, height) = (specimen.length_mm, specimen.height_mm);
        let t = &self.test;
        let loading = match t.loading {
            Loading::Cnl => NormalLoading::Cnl,
            Loading::Cns => NormalLoading::Cns {
                stiffness_mpa_per_mm: ck
                    .num("test.cns_stiffness_mpa_per_mm", t.cns_stiffness_mpa_per_mm)?,
            },
        };
        let sn = ck.num("test.normal_stress_mpa", t.normal_stress_mpa)?;
        let v = ck.num(
            "test.shear_velocity_m_s",
            t.shear_velocity_m_s
                .unwrap_or(self.quality.shear_velocity_m_s()),
        )?;
        let max = ck.num_in(
            "test.max_shear_mm",
            t.max_shear_mm,
            limits::MAX_SHEAR_MM.up_to(0.5 * length),
        )?;
        let rec = match t.record_every_mm {
            Some(r) => ck.num_in(
                "test.record_every_mm",
                r,
                limits::RECORD_EVERY_MM.up_to(max),
            )?,
            None => self.quality.record_every_mm().min(max),
        };
        let gap = ck.num_in(
            "test.box_gap_mm",
            t.box_gap_mm,
            limits::BOX_GAP_MM.up_to(0.25 * height),
        )?;
        let damping = ck.num("test.damping", t.damping)?;
        let damping_frame_average_mm =
            ck.num("test.damping_frame_average_mm", t.damping_frame_average_mm)?;
        let timestep = match t.timestep_s {
            None => crate::TimeStep::Auto {
                safety: ck.num("test.timestep_safety", t.timestep_safety)?,
            },
            Some(dt) => {
                let dt = ck.num("test.timestep_s", dt)?;
                if t.reduce_timestep {
                    crate::TimeStep::AtMost(dt)
                } else {
                    crate::TimeStep::Fixed(dt)
                }
            }
        };
        ck.num(
            "test.consolidation_max_steps",
            t.consolidation_max_steps as f64,
        )?;
        let density_scale = ck.num("test.density_scale", t.density_scale)?;
        let consolidation_tolerance =
            ck.num("test.consolidation_tolerance", t.consolidation_tolerance)?;
        let servo_integral_steps =
            ck.num("test.servo_integral_steps", self.servo_integral_steps())?;
        Ok(ShearSpec {
            specimen,
            box_gap_mm: gap,
            normal_stress_mpa: sn,
            loading,
            shear_velocity_m_s: v,
            max_shear_mm: max,
            record_every_mm: rec,
            damping,
            damping_frame_average_mm,
            energy: self.output.energy,
            consolidation_max_steps: t.consolidation_max_steps,
            timestep,
            density_scale,
            consolidation_tolerance,
            servo_integral_steps,
            input_warnings: self.input_warnings(),
        })
    }

    /// A smooth joint with the values of a calibration made at another size says so.
    fn input_warnings(&self) -> Vec<String> {
        let smooth = matches!(self.joint.method, Method::Genesis | Method::SmoothJoint);
        let dmin = self.joint_dmin_mm();
        smooth
            .then(|| joint_defaults::warning(dmin, self.joint.smooth_joint_values(dmin)))
            .flatten()
            .into_iter()
            .collect()
    }

    fn check_output(&self, ck: &Check) -> Result<(), SceneError> {
        let o = &self.output;
        ck.num("output.frame_every_mm", o.frame_every_mm)?;
        ck.num("output.checkpoint_every_mm", o.checkpoint_every_mm)?;
        ck.num("output.vtk_every_mm", o.vtk_every_mm)?;
        for &x in &o.frames_at_mm {
            ck.num_in("output.frames_at_mm", x, limits::FRAME_EVERY_MM)?;
        }
        ck.num("output.frame_width_px", o.frame_width_px as f64)?;
        ck.num("output.frame_height_px", o.frame_height_px as f64)?;
        Ok(())
    }
}

/// Field checks that name the scene file.
struct Check<'a> {
    file: &'a str,
}

impl Check<'_> {
    fn field(&self, f: &str, v: &dyn std::fmt::Display, why: &str) -> SceneError {
        SceneError::Field {
            file: self.file.to_string(),
            field: f.to_string(),
            value: limits::tidy(v.to_string()),
            why: why.to_string(),
        }
    }

    /// `v` against the schema's range of `path`.
    fn num(&self, path: &str, v: f64) -> Result<f64, SceneError> {
        let range = schema::number_field(path)
            .unwrap_or_else(|| panic!("{path} is not in schema::NUMBERS"))
            .range;
        self.num_in(path, v, range)
    }

    fn num_in(&self, path: &str, v: f64, range: limits::Range) -> Result<f64, SceneError> {
        range
            .check(v)
            .map_err(|why: String| self.field(path, &v, &why))
    }
}

/// A TOML error as one line: `file:line:column: message`.
pub fn toml_error(e: &toml::de::Error, text: &str, file: &str) -> SceneError {
    let at = e.span().map(|s| {
        let before = &text[..s.start.min(text.len())];
        let line = before.matches('\n').count() + 1;
        let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
        let source = text.lines().nth(line - 1).unwrap_or("").trim();
        match field_path(text, line) {
            Some(path) => format!("{path} (line {line}, column {col}, `{source}`): "),
            None => format!("line {line}, column {col} (`{source}`): "),
        }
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

/// The dotted path of the key set on `line` (1-based): its table header's name and the
/// key, `joint.method`; `None` where the line sets no key.
fn field_path(text: &str, line: usize) -> Option<String> {
    let lines: Vec<&str> = text.lines().collect();
    let (key, _) = lines.get(line - 1)?.split_once('=')?;
    let key = key.trim().trim_matches('"');
    let section = lines[..line - 1].iter().rev().find_map(|l| {
        let l = l.trim();
        l.strip_prefix('[')
            .and_then(|l| l.strip_suffix(']'))
            .map(|s| s.trim().to_string())
    });
    Some(match section {
        Some(s) => format!("{s}.{key}"),
        None => key.to_string(),
    })
}

/// An embedded profile by name, or a profile file (the shipped format or plain x_mm,y_mm).
pub fn resolve_profile(name_or_path: &str) -> Result<Profile, String> {
    if let Some(p) = joints::builtin(name_or_path) {
        return Ok(p);
    }
    let path = std::path::Path::new(name_or_path);
    if !path.exists() {
        let tried = std::env::current_dir()
            .map(|d| d.join(path))
            .unwrap_or_else(|_| path.to_path_buf());
        return Err(format!(
            "not an embedded profile ({}) and no such file: {}",
            joints::builtin_names().join(", "),
            tried.display()
        ));
    }
    joints::load_profile(path).map_err(|e| e.to_string())
}
