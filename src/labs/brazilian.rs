//! The Brazilian disc test: a bonded disc squeezed between two flat platens;
//! σ_t = 2 F_peak / (π D t). Its ratio σc/σt is the n the Ladanyi–Archambault criterion
//! needs (docs/model.md, "Shear strength criteria").

use std::time::Instant;

use serde::{Deserialize, Serialize};

use super::common::{LabError, Observer, Progress, invalid};
use super::lab::{self, Lab};
use crate::Simulation;
use crate::genesis::{self, GenesisReport, GenesisSpec, polygon};
use crate::material::RockMaterial;
use crate::state::{THICKNESS_M, Wall};

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BrazilianSpec {
    pub diameter_mm: f64,
    pub dmin_mm: f64,
    pub dmax_mm: f64,
    pub material: RockMaterial,
    pub platen_velocity_m_s: f64,
    pub stop_fraction_of_peak: f64,
    pub isotropic_stress_pa: f64,
    pub seed: u64,
}

impl BrazilianSpec {
    pub fn standard(material: RockMaterial, seed: u64) -> Self {
        BrazilianSpec {
            diameter_mm: 42.0,
            dmin_mm: 0.28,
            dmax_mm: 0.42,
            material,
            platen_velocity_m_s: 0.02,
            stop_fraction_of_peak: 0.6,
            isotropic_stress_pa: 0.01 * 27.4e6,
            seed,
        }
    }
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BrazilianRecord {
    pub platen_displacement_mm: f64,
    pub load_kn_per_m: f64,
    pub cracks_tensile: u64,
    pub cracks_shear: u64,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BrazilianResult {
    pub tensile_strength_mpa: f64,
    pub peak_load_kn_per_m: f64,
    pub cracks_tensile: u64,
    pub cracks_shear: u64,
    pub particles: usize,
    pub steps: u64,
    pub wall_seconds: f64,
    /// Simulated time at the end of the test (s); 0 in files written before it was kept.
    #[serde(default)]
    pub sim_time_s: f64,
    pub genesis: GenesisReport,
    /// Empty in `summary.json`: the records are in `curve.csv`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub records: Vec<BrazilianRecord>,
}

/// Generates the disc and runs the test.
pub fn run(spec: &BrazilianSpec, obs: &mut dyn Observer) -> Result<BrazilianResult, LabError> {
    lab::drive(&mut BrazilianTest::prepare(spec)?, obs)
}

/// A Brazilian test under way (the `Lab` interface).
#[derive(Serialize, Deserialize)]
pub struct BrazilianTest {
    pub spec: BrazilianSpec,
    pub sim: Simulation,
    genesis: GenesisReport,
    top: usize,
    bottom: usize,
    /// Gap between the platens when they touched the disc (m).
    gap0: f64,
    cracks_at_start: (u64, u64),
    /// Steps per record.
    every: u64,
    records: Vec<BrazilianRecord>,
    /// Peak load (N/m).
    peak: f64,
    finished: bool,
    /// Wall-clock seconds spent on the test, over every session of it.
    wall_seconds: f64,
}

impl BrazilianSpec {
    /// Every field in its range (`labs::fields`), a disc at least ten particles across.
    pub fn validate(&self) -> Result<(), LabError> {
        super::fields::check("diameter_mm", self.diameter_mm)?;
        super::fields::check_particle_sizes(self.dmin_mm, self.dmax_mm)?;
        super::fields::check("platen_velocity_m_s", self.platen_velocity_m_s)?;
        if self.diameter_mm < 10.0 * self.dmax_mm {
            return Err(invalid(
                "diameter_mm",
                self.diameter_mm,
                "must be at least ten particle diameters",
            ));
        }
        self.material
            .validate()
            .map_err(|e| invalid("material", &self.material.name, &e))
    }
}

impl BrazilianTest {
    /// Generates the disc and sets the platens on it, ready to load.
    pub fn prepare(spec: &BrazilianSpec) -> Result<Self, LabError> {
        spec.validate()?;
        let t0 = Instant::now();
        let d = spec.diameter_mm * 1e-3;
        let mut ring = polygon::circle([0.0, 0.0], 0.5 * d, 96);
        ring.push(ring[0]);
        let mut g = GenesisSpec::new(
            vec![ring],
            spec.dmin_mm * 1e-3,
            spec.dmax_mm * 1e-3,
            spec.material.clone(),
            spec.seed,
        );
        g.isotropic_stress_pa = spec.isotropic_stress_pa;
        let (mut sim, genesis) = genesis::generate(&g)?;
        super::common::remove_walls(&mut sim, &["vessel-0"]);
        let p = &sim.particles;
        let top_y = (0..p.len())
            .map(|k| p.pos[k][1] + p.radius[k])
            .fold(f64::NEG_INFINITY, f64::max);
        let bot_y = (0..p.len())
            .map(|k| p.pos[k][1] - p.radius[k])
            .fold(f64::INFINITY, f64::min);
        let kw = 1.1 * spec.material.ball().kn;
        let half = d;
        let mut top = Wall::new("top", vec![[half, top_y], [-half, top_y]], kw, kw, 0.0);
        let mut bot = Wall::new("bottom", vec![[-half, bot_y], [half, bot_y]], kw, kw, 0.0);
        let v = spec.platen_velocity_m_s;
        top.velocity = [0.0, -v];
        bot.velocity = [0.0, v];
        let (top, bottom) = (sim.walls.add(top), sim.walls.add(bot));
        sim.invalidate();
        let every = ((1e-6 / (2.0 * v * sim.dt.max(1e-12))).round() as u64).max(1);
        Ok(BrazilianTest {
            spec: spec.clone(),
            cracks_at_start: (sim.cracks.tensile, sim.cracks.shear),
            sim,
            genesis,
            top,
            bottom,
            gap0: top_y - bot_y,
            every,
            records: Vec::new(),
            peak: 0.0,
            finished: false,
            wall_seconds: t0.elapsed().as_secs_f64(),
        })
    }

    fn diameter_m(&self) -> f64 {
        self.spec.diameter_mm * 1e-3
    }

    fn record(&mut self) -> Result<(), LabError> {
        let sim = &mut self.sim;
        sim.run(self.every)?;
        let (ti, bi) = (self.top, self.bottom);
        let gap = sim.walls.walls[ti].vertices[0][1] - sim.walls.walls[bi].vertices[0][1];
        let disp = self.gap0 - gap;
        sim.load_state = disp;
        let load = 0.5 * (sim.walls.walls[ti].force[1] - sim.walls.walls[bi].force[1]);
        self.peak = self.peak.max(load);
        let rec = BrazilianRecord {
            platen_displacement_mm: disp * 1e3,
            load_kn_per_m: load / 1e3,
            cracks_tensile: sim.cracks.tensile - self.cracks_at_start.0,
            cracks_shear: sim.cracks.shear - self.cracks_at_start.1,
        };
        self.records.push(rec);
        // A load that falls before any bond has broken is the platens seating on the
        // disc's relaxing rim, not the split (it stopped seed 3 of the calibrated
        // material at 0.02 MPa): the post-peak rule waits for the first crack.
        let cracked = rec.cracks_tensile + rec.cracks_shear > 0;
        let d = self.diameter_m();
        self.finished =
            (cracked && self.peak > 0.0 && load < self.spec.stop_fraction_of_peak * self.peak)
                || disp > 0.05 * d;
        Ok(())
    }
}

impl Lab for BrazilianTest {
    type Result = BrazilianResult;

    fn advance(&mut self, max_steps: u64) -> Result<bool, LabError> {
        lab::advance_by_records!(self, max_steps)
    }

    fn finished(&self) -> bool {
        self.finished
    }

    fn progress(&self) -> Progress {
        let rec = self.records.last().copied().unwrap_or_default();
        Progress {
            fraction: (rec.platen_displacement_mm * 1e-3 / (0.05 * self.diameter_m())).min(1.0),
            phase: format!("brazilian: {:.2} kN/m", rec.load_kn_per_m),
            step: self.sim.steps,
            time_s: self.sim.time,
            cracks_tensile: rec.cracks_tensile,
            cracks_shear: rec.cracks_shear,
            curve: [rec.platen_displacement_mm, rec.load_kn_per_m],
        }
    }

    fn simulation(&self) -> &Simulation {
        &self.sim
    }

    fn result(&self) -> BrazilianResult {
        let last = self.records.last().copied().unwrap_or_default();
        let d = self.diameter_m();
        BrazilianResult {
            tensile_strength_mpa: 2.0 * self.peak / (std::f64::consts::PI * d * THICKNESS_M) / 1e6,
            peak_load_kn_per_m: self.peak / 1e3,
            cracks_tensile: last.cracks_tensile,
            cracks_shear: last.cracks_shear,
            particles: self.sim.particles.len(),
            steps: self.sim.steps,
            wall_seconds: self.wall_seconds,
            sim_time_s: self.sim.time,
            genesis: self.genesis.clone(),
            records: self.records.clone(),
        }
    }
}
