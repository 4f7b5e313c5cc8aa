//! The direct shear rig of the study (docs/model.md, "Direct shear rig"; Fig. 2): a fixed
//! lower box, an upper box pushed sideways at a set velocity, the top platen under servo
//! control holding the normal stress (constant normal load) or letting it rise with
//! dilation at a set stiffness (constant normal stiffness). A test is a resumable state
//! machine: `advance` steps it, and the whole struct is serde, so a run can be checkpointed
//! and resumed.

use std::time::Instant;

use serde::{Deserialize, Serialize};

use super::common::{LabError, invalid};
use super::limits;
use super::servo::Servo;
use crate::Simulation;
use crate::genesis::GenesisReport;
use crate::measure::shear_curve::{self, CurveMetrics, CurvePoint};
use crate::specimens::{self, SpecimenSpec};
use crate::state::Wall;
use crate::step::DampingFrame;

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum NormalLoading {
    /// Constant normal load.
    Cnl,
    /// Constant normal stiffness: σn = σn0 + K·(normal displacement), K in MPa/mm.
    Cns { stiffness_mpa_per_mm: f64 },
}

impl NormalLoading {
    /// The normal stress the servo holds at a normal displacement `normal_disp_mm` (MPa)
    /// of a test set to `sn0`: `sn0` under CNL, sn0 + K·displacement under CNS.
    pub fn target_mpa(&self, sn0: f64, normal_disp_mm: f64) -> f64 {
        match *self {
            NormalLoading::Cnl => sn0,
            NormalLoading::Cns {
                stiffness_mpa_per_mm,
            } => sn0 + stiffness_mpa_per_mm * normal_disp_mm,
        }
    }
}

/// How closely a history's σn followed the target of `loading` from `sn0`
/// (`measure::normal_hold`): what the summary reports and `shearbox measure` recomputes.
pub fn normal_stress_hold(
    h: &[ShearRecord],
    loading: NormalLoading,
    sn0: f64,
) -> Option<crate::measure::normal_hold::NormalStressHold> {
    let records: Vec<_> = h
        .iter()
        .map(|r| {
            let target = loading.target_mpa(sn0, r.normal_disp_mm);
            (r.shear_disp_mm, r.normal_stress_mpa, target)
        })
        .collect();
    crate::measure::normal_hold::hold(&records)
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ShearSpec {
    pub specimen: SpecimenSpec,
    pub box_gap_mm: f64,
    pub normal_stress_mpa: f64,
    pub loading: NormalLoading,
    pub shear_velocity_m_s: f64,
    pub max_shear_mm: f64,
    pub record_every_mm: f64,
    pub damping: f64,
    /// The shear over which the upper block's vertical damping frame averages the upper
    /// box's vertical velocity (mm; 0: vertical damping from rest). Specs of older builds
    /// lack it and had their block damped from rest.
    #[serde(default)]
    pub damping_frame_average_mm: f64,
    pub energy: bool,
    /// Steps allowed to bring the sample to the normal stress before shearing.
    pub consolidation_max_steps: u64,
    /// The time step of the test (genesis always uses the automatic one).
    #[serde(default = "auto_timestep")]
    pub timestep: crate::TimeStep,
    /// Density scaling: every particle's inertial mass and moment of inertia times this
    /// factor for the test (1: none), so the automatic step grows by its square root.
    /// Forces, stresses and strengths keep the true density's meaning only while the test
    /// stays quasi-static at the raised inertia, which the inertial number (computed with
    /// the scaled density) tells (docs/measurements.md, "Quasi-static check").
    #[serde(
        default = "crate::serde_util::one",
        skip_serializing_if = "crate::serde_util::is_one"
    )]
    pub density_scale: f64,
    /// The consolidation ends once σn is within this share of its target with the
    /// assembly in balance (PFC users take 1%; a looser one starts the shear sooner).
    #[serde(
        default = "default_consolidation_tolerance",
        skip_serializing_if = "is_default_consolidation_tolerance"
    )]
    pub consolidation_tolerance: f64,
    /// The platen servo's integral time constant, in steps (0: proportional only).
    #[serde(
        default = "default_servo_integral_steps",
        skip_serializing_if = "is_default_servo_integral_steps"
    )]
    pub servo_integral_steps: f64,
    /// What the scene itself makes doubtful, known before the run (a smooth joint's
    /// defaults calibrated at another particle size); the summary's warnings repeat it.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub input_warnings: Vec<String>,
}

fn auto_timestep() -> crate::TimeStep {
    crate::TimeStep::Auto { safety: 0.8 }
}

/// σn within 1% of its target ends the consolidation unless a scene says otherwise.
pub const CONSOLIDATION_TOLERANCE: f64 = 0.01;

fn default_consolidation_tolerance() -> f64 {
    CONSOLIDATION_TOLERANCE
}
fn is_default_consolidation_tolerance(v: &f64) -> bool {
    *v == CONSOLIDATION_TOLERANCE
}

/// The servo's integral time at standard and paper unless a scene says otherwise: it
/// removes the standing error of a proportional servo behind a dilating joint
/// (docs/model.md, "Servo walls"), and holds σn within 1% there while shearing.
pub const SERVO_INTEGRAL_STEPS: f64 = 2000.0;

/// Draft's: its coarse teeth outrun a 2 000-step integral (`Quality::servo_integral_steps`).
pub const DRAFT_SERVO_INTEGRAL_STEPS: f64 = 100.0;

fn default_servo_integral_steps() -> f64 {
    SERVO_INTEGRAL_STEPS
}
fn is_default_servo_integral_steps(v: &f64) -> bool {
    *v == SERVO_INTEGRAL_STEPS
}

impl ShearSpec {
    pub fn validate(&self) -> Result<(), LabError> {
        let check = |field: &'static str, v: f64, range: limits::Range| {
            range
                .check(v)
                .map(|_| ())
                .map_err(|why| invalid(field, v, &why))
        };
        check(
            "normal_stress_mpa",
            self.normal_stress_mpa,
            limits::NORMAL_STRESS_MPA,
        )?;
        check(
            "shear_velocity_m_s",
            self.shear_velocity_m_s,
            limits::SHEAR_VELOCITY_M_S,
        )?;
        let half = 0.5 * self.specimen.length_mm;
        check(
            "max_shear_mm",
            self.max_shear_mm,
            limits::MAX_SHEAR_MM.up_to(half),
        )?;
        check(
            "record_every_mm",
            self.record_every_mm,
            limits::RECORD_EVERY_MM.up_to(self.max_shear_mm),
        )?;
        let quarter = 0.25 * self.specimen.height_mm;
        check(
            "box_gap_mm",
            self.box_gap_mm,
            limits::BOX_GAP_MM.up_to(quarter),
        )?;
        check("damping", self.damping, limits::DAMPING)?;
        check(
            "damping_frame_average_mm",
            self.damping_frame_average_mm,
            limits::DAMPING_FRAME_AVERAGE_MM,
        )?;
        check("density_scale", self.density_scale, limits::DENSITY_SCALE)?;
        check(
            "consolidation_tolerance",
            self.consolidation_tolerance,
            limits::CONSOLIDATION_TOLERANCE,
        )?;
        check(
            "servo_integral_steps",
            self.servo_integral_steps,
            limits::SERVO_INTEGRAL_STEPS,
        )?;
        if let NormalLoading::Cns {
            stiffness_mpa_per_mm: k,
        } = self.loading
        {
            check(
                "cns_stiffness_mpa_per_mm",
                k,
                limits::CNS_STIFFNESS_MPA_PER_MM,
            )?;
        }
        Ok(())
    }
}

/// One row of `history.csv`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ShearRecord {
    pub shear_disp_mm: f64,
    pub shear_stress_mpa: f64,
    pub normal_disp_mm: f64,
    pub normal_stress_mpa: f64,
    pub cracks_tensile: u64,
    pub cracks_shear: u64,
    pub step: u64,
    pub time_s: f64,
    /// Only with the energy ledger on (`output.energy`); empty in the CSV otherwise, as
    /// a zero would read as a measured one.
    #[serde(default)]
    pub kinetic_energy_j: Option<f64>,
    #[serde(default)]
    pub boundary_work_j: Option<f64>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    Consolidating,
    Shearing,
    Finished,
}

#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
struct RigWalls {
    bottom: usize,
    lower_left: usize,
    lower_right: usize,
    upper_left: usize,
    upper_right: usize,
    top: usize,
}

#[derive(Serialize, Deserialize)]
pub struct DirectShear {
    pub spec: ShearSpec,
    pub sim: Simulation,
    pub phase: Phase,
    pub history: Vec<ShearRecord>,
    pub genesis: Vec<GenesisReport>,
    /// What the specimen's genesis took where it was built (s; `Specimen::genesis_seconds`).
    #[serde(default)]
    pub genesis_seconds: f64,
    /// The joint trace (m), for pictures.
    pub trace: Vec<[f64; 2]>,
    walls: RigWalls,
    servo: Servo,
    shear_start_x: f64,
    normal_start_y: f64,
    cracks_at_start: (u64, u64),
    next_record_mm: f64,
    consolidation_steps: u64,
    /// Simulated time at which shearing began (the start of the velocity ramp).
    #[serde(default)]
    shear_start_time: f64,
    /// Wall-clock seconds spent stepping, over every session of this run.
    pub wall_seconds: f64,
    /// How the consolidation ended (none before shearing; none in checkpoints of builds
    /// before it was kept).
    #[serde(default)]
    consolidation_end: Option<super::shear_warnings::ConsolidationEnd>,
}

/// The upper box reaches its shear velocity over this much simulated time, along a
/// smoothstep. Started at full speed, the box kicks the upper block (about 4 kg per metre
/// of thickness on the joint's shear stiffness: a period near 0.5 ms) and the measured
/// shear stress overshoots: a planar joint at 1 MPa peaked at 0.90 MPa at 0.5 m/s against
/// 0.76 at 0.1 m/s, its plateau 0.75 either way. Two periods of ramp remove the kick; the
/// box covers v·T/2 meanwhile (0.25 mm at the draft 0.5 m/s, 0.05 mm at the study's 0.1).
pub const SHEAR_RAMP_S: f64 = 1e-3;

/// The shear over which the rising block's vertical damping frame averages the upper box's
/// vertical velocity (mm), by default: short against the rise of a disk-scale asperity, so
/// the frame follows the dilation from its start, and long against a step. On a 25°
/// saw-tooth at 1 MPa (draft, 0.5 m/s) 0.005-0.1 mm all slide at 1.86-1.88 MPa against
/// 2.35 from rest (Patton 1.93); the longest lags the onset of dilation and peaks 8%
/// higher. 0.01 mm is checked at 0.28 of the critical step, where the servo once ran away
/// (docs/model.md, "Local damping").
pub const DAMPING_FRAME_AVERAGE_MM: f64 = 0.01;

/// Raised whenever a change to the model moves the numbers of an unchanged scene, so a
/// result is never taken for one of another model (docs/model.md, "Model revisions").
pub const MODEL_REVISION: u32 = 1;

/// The smallest fixed time step a test takes, as a share of its critical step: as the
/// smallest automatic safety factor (`limits::TIMESTEP_SAFETY`).
pub const MIN_FIXED_STEP_SHARE: f64 = 0.01;

/// The most steps a test's shear may take: about a day at 10 000 steps/s, a week at the
/// 1 500 steps/s of a standard specimen on two cores.
pub const MAX_SHEAR_STEPS: f64 = 1e9;

/// The ramp never takes more shear than this (m): above 0.5 m/s it is shortened, so a
/// fast test (already flagged by its inertial number) does not spend millimetres of its
/// shear getting up to speed.
pub const MAX_RAMP_SHEAR_M: f64 = 0.25e-3;

/// How long the velocity ramp to `v` lasts (s): `SHEAR_RAMP_S`, shortened so it never
/// takes more than `MAX_RAMP_SHEAR_M` of shear.
pub fn ramp_duration_s(v: f64) -> f64 {
    if 0.5 * v * SHEAR_RAMP_S > MAX_RAMP_SHEAR_M {
        2.0 * MAX_RAMP_SHEAR_M / v
    } else {
        SHEAR_RAMP_S
    }
}

/// The next checkpoint distance (mm) after `u` mm for checkpoints every `every` mm.
pub fn next_checkpoint_mm(u: f64, every: f64) -> f64 {
    if every > 0.0 {
        (u.max(0.0) / every).floor() * every + every
    } else {
        f64::INFINITY
    }
}

/// When a shear test's periodic checkpoints fall due: once each time the shear passes the
/// next multiple of `every_mm` while the box shears, however far a block of steps went
/// past it; never for 0. `folder_run::FolderRun` keeps one for every driver.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CheckpointSchedule {
    every_mm: f64,
    next_mm: f64,
}

impl CheckpointSchedule {
    /// From a shear displacement (or any distance a schedule follows) of `mark`: a resumed
    /// test's next checkpoint is after its shear so far.
    pub fn from_mark(mark: f64, every_mm: f64) -> Self {
        CheckpointSchedule {
            every_mm,
            next_mm: next_checkpoint_mm(mark, every_mm),
        }
    }

    /// True when a checkpoint is due for a test that is `shearing` at `u`; the next one is
    /// then the multiple after it.
    pub fn due_at(&mut self, shearing: bool, u: f64) -> bool {
        if !shearing || u < self.next_mm {
            return false;
        }
        self.next_mm = next_checkpoint_mm(u, self.every_mm);
        true
    }
}

/// The share of the shear velocity `v` reached `t` seconds into the shear.
fn ramp(t: f64, v: f64) -> f64 {
    let x = (t / ramp_duration_s(v)).clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

/// The four numbers of a run and what they rest on. The curve's numbers are defined in
/// `measure::shear_curve` (docs/measurements.md); keys read without a manual.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ShearSummary {
    /// Peak of the shear stress filtered over `shear_curve::PEAK_FILTER_MM`.
    pub peak_shear_stress_mpa: f64,
    /// The largest single recorded sample, ripple included.
    #[serde(default)]
    pub peak_shear_stress_raw_mpa: f64,
    pub shear_disp_at_peak_mm: f64,
    /// Slope of dilation over `shear_curve::DILATION_WINDOW_MM` centred on the peak.
    pub peak_dilation_deg: f64,
    /// Secant of dilation from the start of shear to the peak.
    #[serde(default)]
    pub mean_dilation_to_peak_deg: f64,
    /// Mean over the final `shear_curve::RESIDUAL_INTERVAL_MM` of shear.
    pub residual_shear_stress_mpa: f64,
    /// Secant to half the peak (ASTM D5607, ISRM).
    #[serde(default)]
    pub shear_stiffness_mpa_per_mm: f64,
    #[serde(default)]
    pub peak_friction_deg: f64,
    #[serde(default)]
    pub residual_friction_deg: f64,
    pub max_normal_disp_mm: f64,
    pub normal_stress_mpa: f64,
    pub cracks_tensile: u64,
    pub cracks_shear: u64,
    pub cracks_tensile_at_peak: u64,
    pub cracks_shear_at_peak: u64,
    pub particles: usize,
    pub bonds: usize,
    pub steps: u64,
    pub timestep_s: f64,
    /// This run's wall time (s): in `shearbox run` from the genesis on, in a study, whose
    /// runs share their specimens, from the mount on (consolidation and shear).
    pub wall_seconds: f64,
    /// What the specimen's genesis took on the machine that built it (s), summed over its
    /// blocks; a stored specimen mounted again keeps its builder's time.
    #[serde(default)]
    pub genesis_seconds: f64,
    /// The genesis's work, its blocks' particles × steps summed: what its seconds cost in
    /// a number no machine changes (none in summaries written before it was kept).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub genesis_particle_steps: Option<f64>,
    pub method: String,
    pub profile: String,
    pub finished: bool,
    /// Inertial number of the shear band, I = γ̇ d̄ √(ρ/σn) with γ̇ = v / h, d̄ the mean
    /// particle diameter and h the band's thickness (`ShearSpec::shear_band_mm`).
    pub inertial_number: f64,
    pub quasi_static: bool,
    /// What a reader of the numbers must know (a test too fast to be quasi-static, a run
    /// that stopped early, a peak at the end of the record).
    pub warnings: Vec<String>,
    /// The `MODEL_REVISION` of the build that ran the test (0: a build from before it was
    /// recorded). A study runs a finished run of another revision again.
    #[serde(default)]
    pub model_revision: u32,
    /// Steps the servo took to bring σn on before shearing (0: not consolidated yet, or a
    /// summary of a build before it was recorded).
    #[serde(default)]
    pub consolidation_steps: u64,
    /// The consolidation reached σn within 1% with the assembly in balance (false: its step
    /// budget ran out first, which the warnings say).
    #[serde(default)]
    pub consolidation_settled: bool,
    /// How closely σn followed the servo's target over the shear records
    /// (`measure::normal_hold`; absent without records, and in summaries of builds before
    /// it was recorded).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub normal_stress_hold: Option<crate::measure::normal_hold::NormalStressHold>,
}

/// Above this inertial number the peak strength of a direct shear test is no longer the
/// joint's alone. Measured on a planar genesis joint at draft, 1 MPa, 0.1–2 m/s (README,
/// "Speed against accuracy"): against 0.1 m/s the filtered peak is +0.6% at I = 4.3·10⁻³,
/// +1.1% at 1.1·10⁻² and +3.6% at 2.1·10⁻², so the flag, from 10⁻², sits on the safe side of
/// the 2% crossing.
pub const DYNAMIC_INERTIAL_NUMBER: f64 = 1e-2;

/// The inertial number I = γ̇ d̄ √(ρ/σn) of shearing at `v` (m/s) across a band `band_m`
/// thick, of particles of mean diameter `d_m`, rock density `rho`, under `sigma_n` (Pa).
/// (GDR MiDi 2004: below about 10⁻³ a granular shear is quasi-static.)
pub fn inertial_number(v: f64, band_m: f64, d_m: f64, sigma_n: f64, rho: f64) -> f64 {
    v / band_m * d_m * (rho / sigma_n).sqrt()
}

impl ShearSpec {
    /// Thickness of the band that the shear displacement is spread over (mm): the gap
    /// between the boxes, where the rig lets the joint shear, plus the joint's
    /// peak-to-valley height, which the blocks ride over, plus one mean particle diameter
    /// (the layer of particles on each face: a planar joint with no gap still shears a
    /// layer of particles).
    pub fn shear_band_mm(&self) -> f64 {
        let p = &self.specimen.profile;
        let amplitude = p.max_height_mm() - p.min_height_mm();
        self.box_gap_mm + amplitude.max(0.0) + self.specimen.mean_diameter_mm()
    }

    /// The normal stress the servo holds at a normal displacement `normal_disp_mm` (MPa):
    /// the set σn under CNL, σn0 + K·displacement under CNS.
    pub fn normal_stress_target_mpa(&self, normal_disp_mm: f64) -> f64 {
        self.loading
            .target_mpa(self.normal_stress_mpa, normal_disp_mm)
    }

    pub fn inertial_number(&self) -> f64 {
        inertial_number(
            self.shear_velocity_m_s,
            self.shear_band_mm() * 1e-3,
            self.specimen.mean_diameter_mm() * 1e-3,
            self.normal_stress_mpa * 1e6,
            self.specimen.material.density_kg_m3 * self.density_scale,
        )
    }
}

impl DirectShear {
    /// Builds the specimen by its joint method and mounts it in the rig.
    pub fn prepare(spec: ShearSpec) -> Result<Self, LabError> {
        spec.validate()?;
        let t0 = Instant::now();
        let specimen = specimens::build(&spec.specimen)
            .map_err(|e| invalid("specimen", "", &e.to_string()))?;
        let mut test = Self::mount(spec, specimen)?;
        test.wall_seconds = t0.elapsed().as_secs_f64();
        Ok(test)
    }

    /// Mounts an already built specimen in the rig: one genesis can serve tests at several
    /// normal stresses or with other smooth-joint properties (the spec's win over the
    /// specimen's own).
    pub fn mount(spec: ShearSpec, specimen: specimens::Specimen) -> Result<Self, LabError> {
        spec.validate()?;
        let t0 = Instant::now();
        let specimens::Specimen {
            sim,
            trace,
            genesis,
            genesis_seconds,
        } = specimen;
        let (mut sim, kn, ks) = super::common::loaded_specimen(sim, &spec.specimen);
        let (l, h) = (
            spec.specimen.length_mm * 1e-3,
            spec.specimen.height_mm * 1e-3,
        );
        let tr = &trace;
        let gap = spec.box_gap_mm * 1e-3;
        let edge = [tr[0][1], tr.last().unwrap()[1]];
        let lower_top = edge[0].min(edge[1]) - 0.5 * gap;
        let upper_bottom = edge[0].max(edge[1]) + 0.5 * gap;
        let margin = 2.0 * spec.specimen.dmax_mm * 1e-3;
        let above = h + 0.25 * h;
        // Each wall is listed so its left normal points into the specimen.
        let mut walls = crate::state::WallSet::default();
        let mk = |name: &str, a: [f64; 2], b: [f64; 2]| Wall::new(name, vec![a, b], kn, ks, 0.0);
        let bottom = walls.add(mk("bottom", [-margin, 0.0], [l + margin, 0.0]));
        let lower_left = walls.add(mk("lower-left", [0.0, lower_top], [0.0, -margin]));
        let lower_right = walls.add(mk("lower-right", [l, -margin], [l, lower_top]));
        let upper_left = walls.add(mk("upper-left", [0.0, above], [0.0, upper_bottom]));
        let upper_right = walls.add(mk("upper-right", [l, upper_bottom], [l, above]));
        let top = walls.add(mk("top", [l + margin, h], [-margin, h]));
        sim.walls = walls;
        sim.wall_contacts.clear();
        sim.config.damping = spec.damping;
        sim.config.energy = spec.energy;
        sim.config.timestep = spec.timestep;
        sim.config.rotation = true;
        // Uniform density scaling: the inertia of every disk, never its weight (there is
        // none in the rig) or its true mass (which the energy ledger keeps).
        if spec.density_scale != 1.0 {
            let p = &mut sim.particles;
            for k in 0..p.len() {
                p.inv_mass[k] /= spec.density_scale;
                p.inv_inertia[k] /= spec.density_scale;
            }
        }
        sim.invalidate();
        let servo = Servo {
            wall: top,
            into_material: [0.0, -1.0],
            area_m2: l,
            target_pa: spec.normal_stress_mpa * 1e6,
            alpha: 0.5,
            max_speed: (10.0 * spec.shear_velocity_m_s).max(0.05),
            carry: [0.0, 0.0],
            integral_steps: spec.servo_integral_steps,
            integral_pa_s: 0.0,
        };
        let mut ds = DirectShear {
            phase: Phase::Consolidating,
            history: Vec::new(),
            genesis,
            genesis_seconds,
            trace,
            walls: RigWalls {
                bottom,
                lower_left,
                lower_right,
                upper_left,
                upper_right,
                top,
            },
            servo,
            shear_start_x: 0.0,
            normal_start_y: 0.0,
            cracks_at_start: (0, 0),
            next_record_mm: 0.0,
            consolidation_steps: 0,
            shear_start_time: 0.0,
            wall_seconds: t0.elapsed().as_secs_f64(),
            consolidation_end: None,
            spec,
            sim,
        };
        ds.use_block_damping_frames();
        ds.sim.step()?;
        // A fixed step far below the critical one cannot make the test more accurate
        // (the automatic step is already 0.8 of it) but makes it endless: refused once
        // the specimen's critical step is known, its first step.
        if let crate::TimeStep::Fixed(dt) = ds.spec.timestep
            && dt < MIN_FIXED_STEP_SHARE * ds.sim.dt_critical
        {
            return Err(invalid(
                "timestep_s",
                dt,
                &format!(
                    "is below {MIN_FIXED_STEP_SHARE} of this specimen's critical step ({:.3e} s): the test would take {:.0}× the steps it needs; use the automatic step or at least {:.3e} s",
                    ds.sim.dt_critical,
                    0.8 * ds.sim.dt_critical / dt,
                    MIN_FIXED_STEP_SHARE * ds.sim.dt_critical
                ),
            ));
        }
        // A test that needs more steps than any machine finishes (e.g. 5 mm at 1 µm/s) is
        // refused now, with its cost, rather than started with a hopeful ETA.
        let steps = ds.spec.max_shear_mm * 1e-3 / (ds.spec.shear_velocity_m_s * ds.sim.dt);
        if steps > MAX_SHEAR_STEPS {
            return Err(invalid(
                "shear_velocity_m_s",
                ds.spec.shear_velocity_m_s,
                &format!(
                    "{} mm of shear at this velocity takes {steps:.1e} steps of {:.3e} s, more than the {MAX_SHEAR_STEPS:.0e} a run may take (days at any speed): shear faster or less far",
                    ds.spec.max_shear_mm, ds.sim.dt
                ),
            ));
        }
        Ok(ds)
    }

    pub fn shear_disp_mm(&self) -> f64 {
        (self.sim.walls.walls[self.walls.upper_left].displacement[0] - self.shear_start_x) * 1e3
    }

    pub fn normal_disp_mm(&self) -> f64 {
        (self.sim.walls.walls[self.walls.top].displacement[1] - self.normal_start_y) * 1e3
    }

    /// Horizontal force the joint passes to the lower box, over the joint length.
    pub fn shear_stress_mpa(&self) -> f64 {
        let w = &self.sim.walls.walls;
        let fx = w[self.walls.lower_left].force[0]
            + w[self.walls.lower_right].force[0]
            + w[self.walls.bottom].force[0];
        fx / (self.spec.specimen.length_mm * 1e-3) / 1e6
    }

    pub fn normal_stress_mpa(&self) -> f64 {
        self.servo.measured_pa(&self.sim) / 1e6
    }

    /// Steps the shear still needs at full velocity, for an ETA from a measured rate
    /// (none before shearing: how long a consolidation takes is not known in advance).
    pub fn shear_steps_left(&self) -> Option<f64> {
        (self.phase == Phase::Shearing).then(|| {
            ((self.spec.max_shear_mm - self.shear_disp_mm()).max(0.0) * 1e-3)
                / (self.spec.shear_velocity_m_s * self.sim.dt)
        })
    }

    /// Steps the servo has spent consolidating so far.
    pub fn consolidation_steps(&self) -> u64 {
        self.consolidation_steps
    }

    /// Fraction of the test done (consolidation counts as the first 5%).
    pub fn progress(&self) -> f64 {
        match self.phase {
            Phase::Consolidating => {
                0.05 * (self.consolidation_steps as f64 / self.spec.consolidation_max_steps as f64)
                    .min(1.0)
            }
            Phase::Shearing => {
                0.05 + 0.95 * (self.shear_disp_mm() / self.spec.max_shear_mm).clamp(0.0, 1.0)
            }
            Phase::Finished => 1.0,
        }
    }

    /// Steps the test by at most `max_steps`; returns the phase it is in afterwards.
    pub fn advance(&mut self, max_steps: u64) -> Result<Phase, LabError> {
        let t0 = Instant::now();
        let result = self.advance_inner(max_steps);
        self.wall_seconds += t0.elapsed().as_secs_f64();
        result
    }

    fn advance_inner(&mut self, max_steps: u64) -> Result<Phase, LabError> {
        self.use_block_damping_frames();
        for _ in 0..max_steps {
            match self.phase {
                Phase::Finished => break,
                Phase::Consolidating => self.consolidate_step()?,
                Phase::Shearing => self.shear_step()?,
            }
        }
        Ok(self.phase)
    }

    /// The rig's control for the coming step, in one place: the shear velocity along its
    /// ramp (`SHEAR_RAMP_S`), the CNS target, the servo's normal speed, and each moving
    /// wall's velocity written once.
    ///
    /// While shearing, the upper box is one rigid frame, as in a laboratory shear box: its
    /// side walls rise and settle with the servo-controlled platen, from the box gap set
    /// under the consolidated normal load. Side walls that only moved sideways would stay
    /// at their starting height while the upper block dilates, and a rising asperity of
    /// the lower block would meet the upper-left wall's lower end after (gap/2)/tan i of
    /// shear (2.2 mm for a 15° saw-tooth): the rig, not the joint, would carry the shear
    /// from there.
    fn drive(&mut self) {
        let shearing = self.phase == Phase::Shearing;
        let v0 = self.spec.shear_velocity_m_s;
        let v = if shearing {
            v0 * ramp(self.sim.time - self.shear_start_time, v0)
        } else {
            0.0
        };
        if shearing && matches!(self.spec.loading, NormalLoading::Cns { .. }) {
            self.servo.target_pa = self.spec.normal_stress_target_mpa(self.normal_disp_mm()) * 1e6;
        }
        let vn = self.servo.normal_speed(&self.sim);
        let n = self.servo.into_material;
        let top = [v + vn * n[0], vn * n[1]];
        let side = if shearing { [v, top[1]] } else { [0.0; 2] };
        let w = &mut self.sim.walls.walls;
        w[self.walls.top].velocity = top;
        w[self.walls.upper_left].velocity = side;
        w[self.walls.upper_right].velocity = side;
    }

    /// Local damping measured from each block's imposed motion (see `StepConfig`): the
    /// upper block's horizontal damping from the upper box's shear, everything else from
    /// rest. Not from the platen's normal motion: the platen's velocity is the servo's
    /// output, and damping measured from it pushes the upper block along with whatever the
    /// servo does, an actuator instead of a loss. At 0.28 of the critical step (the step of
    /// standard quality) that loop grew into a σn swing of 0.50-4.3 MPa for 1 MPa that
    /// never settled; measured from rest the same specimen settles to 1.0000 MPa in 15 000
    /// steps (docs/model.md, "Local damping"; `tests/library/direct_shear.rs`, `the_platen_servo_settles_at_a_small_time_step`).
    ///
    /// Always written, so a run resumed from a checkpoint of an older build continues with
    /// these frames.
    fn use_block_damping_frames(&mut self) {
        let frames = &mut self.sim.config.damping_frame_walls;
        frames.clear();
        frames.resize(2, DampingFrame::default());
        let mm = self.spec.damping_frame_average_mm;
        frames[specimens::UPPER as usize] = DampingFrame {
            x_from_wall: Some(self.walls.upper_left),
            y_from_wall: (mm > 0.0).then_some(self.walls.upper_left),
            y_averaged_over_s: mm * 1e-3 / self.spec.shear_velocity_m_s,
        };
    }

    fn consolidate_step(&mut self) -> Result<(), LabError> {
        self.drive();
        self.sim.step()?;
        self.consolidation_steps += 1;
        if self.consolidation_steps.is_multiple_of(100) {
            let err = (self.normal_stress_mpa() / self.spec.normal_stress_mpa - 1.0).abs();
            let settled = err < self.spec.consolidation_tolerance
                && crate::genesis::relax::unbalanced_ratio(&self.sim) < 1e-3;
            if settled || self.consolidation_steps >= self.spec.consolidation_max_steps {
                self.consolidation_end = Some(super::shear_warnings::ConsolidationEnd {
                    steps: self.consolidation_steps,
                    normal_stress_mpa: self.normal_stress_mpa(),
                    settled,
                    bonds_broken: self.sim.cracks.tensile + self.sim.cracks.shear,
                    bonds: self.sim.bonds.bonds.len() as u64,
                });
                self.start_shearing();
            }
        }
        Ok(())
    }

    fn start_shearing(&mut self) {
        self.shear_start_time = self.sim.time;
        let w = &mut self.sim.walls.walls;
        self.shear_start_x = w[self.walls.upper_left].displacement[0];
        self.normal_start_y = w[self.walls.top].displacement[1];
        self.cracks_at_start = (self.sim.cracks.tensile, self.sim.cracks.shear);
        self.phase = Phase::Shearing;
        self.next_record_mm = 0.0;
        self.record();
        self.next_record_mm = self.spec.record_every_mm;
    }

    fn shear_step(&mut self) -> Result<(), LabError> {
        self.drive();
        self.sim.step()?;
        let s = self.shear_disp_mm();
        self.sim.load_state = s;
        if s >= self.next_record_mm - 1e-12 {
            self.record();
            while self.next_record_mm <= s + 1e-12 {
                self.next_record_mm += self.spec.record_every_mm;
            }
        }
        if s >= self.spec.max_shear_mm {
            let w = &mut self.sim.walls.walls;
            w[self.walls.upper_left].velocity = [0.0; 2];
            w[self.walls.upper_right].velocity = [0.0; 2];
            w[self.walls.top].velocity = [0.0; 2];
            self.phase = Phase::Finished;
        }
        Ok(())
    }

    fn record(&mut self) {
        let rec = ShearRecord {
            shear_disp_mm: self.shear_disp_mm(),
            shear_stress_mpa: self.shear_stress_mpa(),
            normal_disp_mm: self.normal_disp_mm(),
            normal_stress_mpa: self.normal_stress_mpa(),
            cracks_tensile: self.sim.cracks.tensile - self.cracks_at_start.0,
            cracks_shear: self.sim.cracks.shear - self.cracks_at_start.1,
            step: self.sim.steps,
            time_s: self.sim.time,
            kinetic_energy_j: self.spec.energy.then_some(self.sim.energy.kinetic),
            boundary_work_j: self.spec.energy.then_some(self.sim.energy.boundary),
        };
        self.history.push(rec);
    }

    pub fn summary(&self) -> ShearSummary {
        let mut s = summarise(
            &self.history,
            &self.spec,
            &self.sim,
            self.wall_seconds,
            self.phase == Phase::Finished,
        );
        s.warnings.extend(super::shear_warnings::warnings(
            &self.history,
            &self.spec,
            self.consolidation_end.as_ref(),
        ));
        if let Some(c) = &self.consolidation_end {
            (s.consolidation_steps, s.consolidation_settled) = (c.steps, c.settled);
        }
        s.genesis_seconds = self.genesis_seconds;
        s.genesis_particle_steps =
            (!self.genesis.is_empty()).then(|| crate::genesis::particle_steps(&self.genesis));
        s
    }

    /// A test read from disk, checked before it is stepped: its spec against the limits,
    /// its model by `Simulation::validate`, the rig's walls present, its records finite.
    pub fn check_loaded(&self) -> Result<(), String> {
        self.spec.validate().map_err(|e| format!("spec: {e}"))?;
        self.sim.validate()?;
        let w = &self.walls;
        let walls = self.sim.walls.walls.len();
        for i in [
            w.bottom,
            w.lower_left,
            w.lower_right,
            w.upper_left,
            w.upper_right,
            w.top,
            self.servo.wall,
        ] {
            if i >= walls {
                return Err(format!("the rig refers to wall {i}, but there are {walls}"));
            }
        }
        let servo = [
            self.servo.area_m2,
            self.servo.target_pa,
            self.servo.alpha,
            self.servo.max_speed,
        ];
        if servo.iter().any(|v| !(v.is_finite() && *v > 0.0)) {
            return Err(format!(
                "the servo's area, target, gain and speed {servo:?} must be finite and positive"
            ));
        }
        if (self.servo.target_pa / 1e6 - self.spec.normal_stress_mpa).abs()
            > 1e-9 * self.spec.normal_stress_mpa
            && self.spec.loading == NormalLoading::Cnl
        {
            return Err(format!(
                "the servo holds {} MPa but the spec says {} MPa",
                self.servo.target_pa / 1e6,
                self.spec.normal_stress_mpa
            ));
        }
        for (k, r) in self.history.iter().enumerate() {
            let v = [
                r.shear_disp_mm,
                r.shear_stress_mpa,
                r.normal_disp_mm,
                r.normal_stress_mpa,
                r.time_s,
            ];
            if v.iter().any(|x| !x.is_finite()) {
                return Err(format!("history[{k}] = {v:?}: must be finite"));
            }
            if r.step > self.sim.steps {
                return Err(format!(
                    "history[{k}] is at step {}, after the state's step {}",
                    r.step, self.sim.steps
                ));
            }
        }
        for v in [
            self.shear_start_x,
            self.normal_start_y,
            self.next_record_mm,
            self.wall_seconds,
        ] {
            if !v.is_finite() {
                return Err(format!("the rig's bookkeeping holds {v}"));
            }
        }
        Ok(())
    }
}

/// The curve's numbers of a history by the summary's definitions (`measure::shear_curve`):
/// what the summary, the figures, the workbench and the calibration all read.
pub fn curve_metrics(h: &[ShearRecord]) -> CurveMetrics {
    shear_curve::measure(&curve_points(h))
}

/// The points of a history as the curve measurements take them.
pub fn curve_points(h: &[ShearRecord]) -> Vec<CurvePoint> {
    h.iter()
        .map(|r| CurvePoint {
            shear_mm: r.shear_disp_mm,
            tau_mpa: r.shear_stress_mpa,
            normal_mm: r.normal_disp_mm,
            sigma_mpa: r.normal_stress_mpa,
        })
        .collect()
}

/// The summary of a run from its history, spec and model: the curve's numbers by the
/// definitions of `measure::shear_curve`, the crack counts at the peak and the end, and
/// the warnings a reader needs.
pub fn summarise(
    h: &[ShearRecord],
    spec: &ShearSpec,
    sim: &Simulation,
    wall_seconds: f64,
    finished: bool,
) -> ShearSummary {
    let mut s = ShearSummary {
        particles: sim.particles.len(),
        bonds: sim.intact_bonds(),
        steps: sim.steps,
        timestep_s: sim.dt,
        wall_seconds,
        method: spec.specimen.method.name().to_string(),
        profile: spec.specimen.profile.name.clone(),
        normal_stress_mpa: spec.normal_stress_mpa,
        finished,
        model_revision: MODEL_REVISION,
        ..ShearSummary::default()
    };
    s.inertial_number = spec.inertial_number();
    s.quasi_static = s.inertial_number < DYNAMIC_INERTIAL_NUMBER;
    if !s.quasi_static {
        s.warnings.push(format!(
            "not quasi-static: inertial number {:.2e} ≥ {DYNAMIC_INERTIAL_NUMBER:.0e} (shear velocity {} m/s under {} MPa); the peak measures inertia, not the joint's strength — shear slower",
            s.inertial_number, spec.shear_velocity_m_s, spec.normal_stress_mpa
        ));
    }
    if !finished {
        s.warnings
            .push("the run stopped before the maximum shear displacement: partial results".into());
    }
    let Some(last) = h.last() else { return s };
    let m = curve_metrics(h);
    s.peak_shear_stress_mpa = m.peak_shear_stress_mpa;
    s.peak_shear_stress_raw_mpa = m.peak_shear_stress_raw_mpa;
    s.shear_disp_at_peak_mm = m.shear_disp_at_peak_mm;
    s.peak_dilation_deg = m.peak_dilation_deg;
    s.mean_dilation_to_peak_deg = m.mean_dilation_to_peak_deg;
    s.residual_shear_stress_mpa = m.residual_shear_stress_mpa;
    s.shear_stiffness_mpa_per_mm = m.shear_stiffness_mpa_per_mm;
    s.peak_friction_deg = m.peak_friction_deg;
    s.residual_friction_deg = m.residual_friction_deg;
    let at_peak = &h[m.peak_index];
    s.cracks_tensile_at_peak = at_peak.cracks_tensile;
    s.cracks_shear_at_peak = at_peak.cracks_shear;
    s.cracks_tensile = last.cracks_tensile;
    s.cracks_shear = last.cracks_shear;
    s.max_normal_disp_mm = h
        .iter()
        .map(|r| r.normal_disp_mm)
        .fold(f64::NEG_INFINITY, f64::max);
    s.normal_stress_hold = normal_stress_hold(h, spec.loading, spec.normal_stress_mpa);
    if m.peak_at_end && finished {
        s.warnings.push(format!(
            "the peak lies at the end of the record ({:.2} mm): the shear stress was still rising, so the strength was not reached — shear further",
            m.shear_disp_at_peak_mm
        ));
    }
    s
}

/// The direct shear test behind the interface every lab shares. Its own `advance` steps
/// at most a given count (the batch run and the workbench checkpoint between calls); this
/// one runs on to the next record as the interface says.
impl super::lab::Lab for DirectShear {
    type Result = ShearSummary;

    fn finished(&self) -> bool {
        self.phase == Phase::Finished
    }

    fn advance(&mut self, max_steps: u64) -> Result<bool, LabError> {
        // A record is 0.02 mm of shear: a few thousand steps at any quality.
        const CHUNK: u64 = 1_000;
        let (records, start) = (self.history.len(), self.sim.steps);
        loop {
            if DirectShear::advance(self, CHUNK)? == Phase::Finished {
                return Ok(true);
            }
            if self.history.len() > records && self.sim.steps - start >= max_steps {
                return Ok(false);
            }
        }
    }

    fn progress(&self) -> super::Progress {
        let (t0, s0) = self.cracks_at_start;
        super::Progress {
            fraction: DirectShear::progress(self),
            phase: match self.phase {
                Phase::Consolidating => format!(
                    "consolidating: σn {:.3} MPa of {}",
                    self.normal_stress_mpa(),
                    self.spec.normal_stress_mpa
                ),
                _ => format!(
                    "shearing: τ {:.3} MPa at {:.3} mm",
                    self.shear_stress_mpa(),
                    self.shear_disp_mm()
                ),
            },
            step: self.sim.steps,
            time_s: self.sim.time,
            cracks_tensile: self.sim.cracks.tensile.saturating_sub(t0),
            cracks_shear: self.sim.cracks.shear.saturating_sub(s0),
            curve: [self.shear_disp_mm(), self.shear_stress_mpa()],
        }
    }

    fn simulation(&self) -> &Simulation {
        &self.sim
    }

    fn result(&self) -> ShearSummary {
        self.summary()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_checkpoint_falls_due_once_per_multiple_however_far_a_block_went() {
        let mut c = CheckpointSchedule {
            every_mm: 0.5,
            next_mm: next_checkpoint_mm(0.0, 0.5),
        };
        // Not while consolidating, however far the (negative or zero) shear stands.
        assert!(!c.due_at(false, 0.7));
        assert!(!c.due_at(true, 0.49));
        assert!(c.due_at(true, 0.5));
        assert!(!c.due_at(true, 0.51));
        // A block of steps that crossed two multiples writes one checkpoint, not two.
        assert!(c.due_at(true, 1.6));
        assert!(!c.due_at(true, 1.7));
        assert!(c.due_at(true, 2.0));
        // Every 0 mm: never.
        let mut never = CheckpointSchedule {
            every_mm: 0.0,
            next_mm: next_checkpoint_mm(0.0, 0.0),
        };
        assert!(!never.due_at(true, 1e9));
    }

    /// Shear covered during the ramp: ∫ v·ramp dt, by the midpoint rule.
    fn ramp_shear(v: f64) -> f64 {
        let dt = 1e-7;
        (0..40_000)
            .map(|k| v * ramp((k as f64 + 0.5) * dt, v) * dt)
            .sum::<f64>()
    }

    #[test]
    fn the_ramp_reaches_full_speed_smoothly_and_within_a_quarter_millimetre() {
        for v in [0.1, 0.5, 2.0, 10.0] {
            assert_eq!(ramp(0.0, v), 0.0);
            assert_eq!(ramp(SHEAR_RAMP_S, v), 1.0);
            // Half-way in time, half the speed (the smoothstep is symmetric).
            let duration = SHEAR_RAMP_S.min(2.0 * MAX_RAMP_SHEAR_M / v);
            assert!((ramp(0.5 * duration, v) - 0.5).abs() < 1e-12);
        }
        // The shear lost to the ramp is v·T/2: 0.05 mm at 0.1 m/s, 0.25 mm at 0.5 m/s and
        // no more than 0.25 mm above it.
        for (v, lost_mm) in [(0.1, 0.05), (0.5, 0.25), (10.0, 0.25)] {
            let full = v * 40_000.0 * 1e-7;
            let lost = (full - ramp_shear(v)) * 1e3;
            assert!((lost - lost_mm).abs() < 1e-3, "v {v}: lost {lost} mm");
        }
    }
}
