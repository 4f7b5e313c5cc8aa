//! Uniaxial compression between two frictionless platens at a set rate (the study's
//! calibration test, §2.1): stress–strain curve, UCS, Young's modulus (secant at 50% of
//! the peak), Poisson's ratio (lateral over axial strain at the same point), cracks.

use std::time::Instant;

use serde::{Deserialize, Serialize};

use super::common::{self, LabError, LateralStrain, Observer, Progress, SampleSpec, invalid};
use super::lab::{self, Lab};
use crate::Simulation;
use crate::genesis::GenesisReport;
use crate::material::RockMaterial;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UniaxialSpec {
    pub sample: SampleSpec,
    pub material: RockMaterial,
    /// Speed of each platen towards the other (m/s).
    pub platen_velocity_m_s: f64,
    /// The test ends once the stress has fallen below this fraction of the peak.
    pub stop_fraction_of_peak: f64,
    pub max_axial_strain: f64,
    /// Isotropic stress of the genesis (Pa); the study uses 1% of the UCS.
    pub isotropic_stress_pa: f64,
}

impl UniaxialSpec {
    /// The study's specimen: 42 mm × 84 mm, Dmin 0.28 mm, Dmax 0.42 mm.
    pub fn study(material: RockMaterial, seed: u64) -> Self {
        UniaxialSpec {
            sample: SampleSpec {
                width_mm: 42.0,
                height_mm: 84.0,
                dmin_mm: 0.28,
                dmax_mm: 0.42,
                porosity: 0.16,
                seed,
            },
            material,
            platen_velocity_m_s: 0.05,
            stop_fraction_of_peak: 0.7,
            max_axial_strain: 0.03,
            isotropic_stress_pa: 0.01 * 27.4e6,
        }
    }

    pub fn validate(&self) -> Result<(), LabError> {
        self.sample.validate()?;
        super::fields::check("platen_velocity_m_s", self.platen_velocity_m_s)?;
        if !(self.stop_fraction_of_peak > 0.0 && self.stop_fraction_of_peak < 1.0) {
            return Err(invalid(
                "stop_fraction_of_peak",
                self.stop_fraction_of_peak,
                "must lie in (0, 1)",
            ));
        }
        if !(self.max_axial_strain > 0.0 && self.max_axial_strain <= 0.5) {
            return Err(invalid(
                "max_axial_strain",
                self.max_axial_strain,
                "must lie in (0, 0.5]",
            ));
        }
        self.material
            .validate()
            .map_err(|e| invalid("material", &self.material.name, &e))
    }
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct UniaxialRecord {
    pub axial_strain: f64,
    /// Positive in extension.
    pub lateral_strain: f64,
    pub axial_stress_mpa: f64,
    pub cracks_tensile: u64,
    pub cracks_shear: u64,
    pub step: u64,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct UniaxialResult {
    pub ucs_mpa: f64,
    pub youngs_modulus_gpa: f64,
    pub poisson_ratio: f64,
    pub axial_strain_at_peak: f64,
    pub cracks_tensile: u64,
    pub cracks_shear: u64,
    /// Cracks of each type formed before the peak.
    pub cracks_tensile_at_peak: u64,
    pub cracks_shear_at_peak: u64,
    pub particles: usize,
    pub steps: u64,
    pub wall_seconds: f64,
    /// Simulated time at the end of the test (s); 0 in files written before it was kept.
    #[serde(default)]
    pub sim_time_s: f64,
    pub genesis: GenesisReport,
    /// Empty in `summary.json`: the records are in `curve.csv`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub records: Vec<UniaxialRecord>,
}

/// Generates the sample and runs the test.
pub fn run(spec: &UniaxialSpec, obs: &mut dyn Observer) -> Result<UniaxialResult, LabError> {
    lab::drive(&mut UniaxialTest::prepare(spec)?, obs)
}

/// A uniaxial compression test under way (the `Lab` interface): the sample between its
/// platens, the records so far, the peak so far.
#[derive(Serialize, Deserialize)]
pub struct UniaxialTest {
    pub spec: UniaxialSpec,
    pub sim: Simulation,
    genesis: GenesisReport,
    bottom: usize,
    top: usize,
    w0: f64,
    h0: f64,
    lateral: LateralStrain,
    cracks_at_start: (u64, u64),
    /// Steps per record.
    every: u64,
    records: Vec<UniaxialRecord>,
    /// Peak stress (MPa) and its record.
    peak: (f64, usize),
    finished: bool,
    /// Wall-clock seconds spent on the test, over every session of it.
    wall_seconds: f64,
}

impl UniaxialTest {
    /// Generates the sample and sets it between the platens, ready to load.
    pub fn prepare(spec: &UniaxialSpec) -> Result<Self, LabError> {
        spec.validate()?;
        let t0 = Instant::now();
        let (mut sim, genesis) =
            common::rectangular_sample(&spec.sample, &spec.material, spec.isotropic_stress_pa)?;
        let w0 = spec.sample.width_mm * 1e-3;
        common::remove_walls(&mut sim, &["left", "right"]);
        widen_platens(&mut sim, w0);
        sim.config.damping = 0.7;
        crate::genesis::relax::settle(&mut sim, 1e-3, 5_000)?;
        let (bottom, top) = (
            sim.walls.by_name("bottom").unwrap(),
            sim.walls.by_name("top").unwrap(),
        );
        let v = spec.platen_velocity_m_s;
        sim.walls.walls[bottom].velocity = [0.0, v];
        sim.walls.walls[top].velocity = [0.0, -v];
        let y_bot = sim.walls.walls[bottom].vertices[0][1];
        let h0 = sim.walls.walls[top].vertices[0][1] - y_bot;
        let lateral = LateralStrain::new(&sim, y_bot + 0.25 * h0, y_bot + 0.75 * h0);
        // A record every 2·10⁻⁵ of axial strain: about 300 points up to a typical peak.
        let every = ((2e-5 * h0 / (2.0 * v * sim.dt)).round() as u64).max(1);
        Ok(UniaxialTest {
            spec: spec.clone(),
            cracks_at_start: (sim.cracks.tensile, sim.cracks.shear),
            sim,
            genesis,
            bottom,
            top,
            w0,
            h0,
            lateral,
            every,
            records: Vec::new(),
            peak: (0.0, 0),
            finished: false,
            wall_seconds: t0.elapsed().as_secs_f64(),
        })
    }

    fn record(&mut self) -> Result<(), LabError> {
        let sim = &mut self.sim;
        sim.run(self.every)?;
        let y = |s: &Simulation, k: usize| s.walls.walls[k].vertices[0][1];
        let (top, bot) = (self.top, self.bottom);
        let strain = (self.h0 - (y(sim, top) - y(sim, bot))) / self.h0;
        sim.load_state = strain;
        let stress =
            0.5 * (sim.walls.walls[top].force[1] - sim.walls.walls[bot].force[1]) / self.w0;
        let ids = sim.particles.index_of_ids();
        let rec = UniaxialRecord {
            axial_strain: strain,
            lateral_strain: self.lateral.strain(sim, &ids),
            axial_stress_mpa: stress / 1e6,
            cracks_tensile: sim.cracks.tensile - self.cracks_at_start.0,
            cracks_shear: sim.cracks.shear - self.cracks_at_start.1,
            step: sim.steps,
        };
        self.records.push(rec);
        if rec.axial_stress_mpa > self.peak.0 {
            self.peak = (rec.axial_stress_mpa, self.records.len() - 1);
        }
        let post_peak = self.records.len() > self.peak.1 + 1
            && rec.axial_stress_mpa < self.spec.stop_fraction_of_peak * self.peak.0;
        self.finished = (post_peak && self.peak.0 > 0.0) || strain >= self.spec.max_axial_strain;
        Ok(())
    }
}

impl Lab for UniaxialTest {
    type Result = UniaxialResult;

    fn advance(&mut self, max_steps: u64) -> Result<bool, LabError> {
        lab::advance_by_records!(self, max_steps)
    }

    fn finished(&self) -> bool {
        self.finished
    }

    fn progress(&self) -> Progress {
        let rec = self.records.last().copied().unwrap_or_default();
        Progress {
            fraction: (rec.axial_strain / self.spec.max_axial_strain).min(1.0),
            phase: format!(
                "uniaxial: {:.2} MPa at ε = {:.4}%",
                rec.axial_stress_mpa,
                100.0 * rec.axial_strain
            ),
            step: self.sim.steps,
            time_s: self.sim.time,
            cracks_tensile: rec.cracks_tensile,
            cracks_shear: rec.cracks_shear,
            curve: [rec.axial_strain, rec.axial_stress_mpa],
        }
    }

    fn simulation(&self) -> &Simulation {
        &self.sim
    }

    fn result(&self) -> UniaxialResult {
        let mut r = summarise(
            self.records.clone(),
            self.peak.1,
            self.sim.particles.len(),
            self.sim.steps,
        );
        r.genesis = self.genesis.clone();
        r.wall_seconds = self.wall_seconds;
        r.sim_time_s = self.sim.time;
        r
    }
}

/// Extends the platens to half a width beyond either side, so particles of a bulging
/// specimen never slip past their ends.
pub fn widen_platens(sim: &mut Simulation, w0: f64) {
    for (name, forward) in [("bottom", true), ("top", false)] {
        let w = common::wall_mut(sim, name);
        let y = w.vertices[0][1];
        let (a, b) = ([-0.5 * w0, y], [1.5 * w0, y]);
        w.vertices = if forward { vec![a, b] } else { vec![b, a] };
    }
    sim.invalidate();
}

fn summarise(
    records: Vec<UniaxialRecord>,
    peak: usize,
    particles: usize,
    steps: u64,
) -> UniaxialResult {
    let strains: Vec<f64> = records.iter().map(|r| r.axial_strain).collect();
    let stresses: Vec<f64> = records.iter().map(|r| r.axial_stress_mpa).collect();
    let lateral: Vec<f64> = records.iter().map(|r| r.lateral_strain).collect();
    let ucs = stresses.get(peak).copied().unwrap_or(0.0);
    let (e, nu) = match common::at_fraction_of_peak(&strains, &stresses, 0.5) {
        Some((k, eps)) if eps > 0.0 && k > 0 => {
            let t = (eps - strains[k - 1]) / (strains[k] - strains[k - 1]);
            let lat = lateral[k - 1] + t * (lateral[k] - lateral[k - 1]);
            (0.5 * ucs / eps / 1e3, lat / eps)
        }
        _ => (0.0, 0.0),
    };
    let last = records.last().copied().unwrap_or_default();
    let at_peak = records.get(peak).copied().unwrap_or_default();
    UniaxialResult {
        ucs_mpa: ucs,
        youngs_modulus_gpa: e,
        poisson_ratio: nu,
        axial_strain_at_peak: at_peak.axial_strain,
        cracks_tensile: last.cracks_tensile,
        cracks_shear: last.cracks_shear,
        cracks_tensile_at_peak: at_peak.cracks_tensile,
        cracks_shear_at_peak: at_peak.cracks_shear,
        particles,
        steps,
        wall_seconds: 0.0,
        sim_time_s: 0.0,
        genesis: GenesisReport::default(),
        records,
    }
}
