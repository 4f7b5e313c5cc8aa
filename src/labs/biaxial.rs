//! Biaxial (confined) compression: the side walls hold a confining stress by servo while
//! the platens close at a set rate. Peak axial stress at several confinements gives the
//! intact strength envelope.

use std::time::Instant;

use serde::{Deserialize, Serialize};

use super::common::{self, LabError, Observer, Progress};
use super::lab::{self, Lab};
use super::servo::Servo;
use super::uniaxial::UniaxialSpec;
use crate::Simulation;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BiaxialSpec {
    pub base: UniaxialSpec,
    pub confining_stress_mpa: f64,
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BiaxialRecord {
    pub axial_strain: f64,
    pub axial_stress_mpa: f64,
    pub confining_stress_mpa: f64,
    pub cracks_tensile: u64,
    pub cracks_shear: u64,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BiaxialResult {
    pub peak_axial_stress_mpa: f64,
    pub confining_stress_mpa: f64,
    pub cracks_tensile: u64,
    pub cracks_shear: u64,
    pub particles: usize,
    pub steps: u64,
    pub wall_seconds: f64,
    /// Simulated time at the end of the test (s); 0 in files written before it was kept.
    #[serde(default)]
    pub sim_time_s: f64,
    /// Empty in `summary.json`: the records are in `curve.csv`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub records: Vec<BiaxialRecord>,
}

/// Generates the sample, confines it and runs the test.
pub fn run(spec: &BiaxialSpec, obs: &mut dyn Observer) -> Result<BiaxialResult, LabError> {
    lab::drive(&mut BiaxialTest::prepare(spec)?, obs)
}

/// A biaxial test under way (the `Lab` interface): the confined sample, its two side
/// servos, the records so far.
#[derive(Serialize, Deserialize)]
pub struct BiaxialTest {
    pub spec: BiaxialSpec,
    pub sim: Simulation,
    servos: Vec<Servo>,
    bottom: usize,
    top: usize,
    /// Gap between the platens when the loading began (m).
    gap0: f64,
    cracks_at_start: (u64, u64),
    /// Steps per record.
    every: u64,
    records: Vec<BiaxialRecord>,
    /// Peak axial stress (Pa).
    peak: f64,
    finished: bool,
    /// Wall-clock seconds spent on the test, over every session of it.
    wall_seconds: f64,
}

impl BiaxialSpec {
    pub fn validate(&self) -> Result<(), LabError> {
        self.base.validate()?;
        super::fields::check("confining_stress_mpa", self.confining_stress_mpa)
    }
}

impl BiaxialTest {
    /// Generates the sample and confines it at σ3, ready to load.
    pub fn prepare(spec: &BiaxialSpec) -> Result<Self, LabError> {
        spec.validate()?;
        let t0 = Instant::now();
        let b = &spec.base;
        let (mut sim, _) =
            common::rectangular_sample(&b.sample, &b.material, b.isotropic_stress_pa)?;
        let (w0, h0) = (b.sample.width_mm * 1e-3, b.sample.height_mm * 1e-3);
        // The side walls must outlast the shortening of the sample: extend them beyond the
        // platens, which close only a few per cent.
        for (name, x, dir) in [("left", 0.0, 1.0), ("right", w0, -1.0)] {
            let w = common::wall_mut(&mut sim, name);
            let (ya, yb) = if dir > 0.0 {
                (1.5 * h0, -0.5 * h0)
            } else {
                (-0.5 * h0, 1.5 * h0)
            };
            w.vertices = vec![[x, ya], [x, yb]];
        }
        super::uniaxial::widen_platens(&mut sim, w0);
        sim.config.damping = 0.7;
        sim.invalidate();
        let mut servos: Vec<Servo> = [("left", [1.0, 0.0]), ("right", [-1.0, 0.0])]
            .iter()
            .map(|(name, n)| Servo {
                wall: sim.walls.by_name(name).unwrap(),
                into_material: *n,
                area_m2: h0,
                target_pa: spec.confining_stress_mpa * 1e6,
                alpha: 0.5,
                max_speed: 0.5,
                carry: [0.0, 0.0],
                integral_steps: super::direct_shear::SERVO_INTEGRAL_STEPS,
                integral_pa_s: 0.0,
            })
            .collect();
        // Confine before loading.
        for _ in 0..4000 {
            for s in servos.iter_mut() {
                s.update(&mut sim);
            }
            sim.step()?;
        }
        let (bottom, top) = (
            sim.walls.by_name("bottom").unwrap(),
            sim.walls.by_name("top").unwrap(),
        );
        let v = b.platen_velocity_m_s;
        sim.walls.walls[bottom].velocity = [0.0, v];
        sim.walls.walls[top].velocity = [0.0, -v];
        let gap0 = sim.walls.walls[top].vertices[0][1] - sim.walls.walls[bottom].vertices[0][1];
        let every = ((2e-5 * h0 / (2.0 * v * sim.dt)).round() as u64).max(1);
        Ok(BiaxialTest {
            spec: spec.clone(),
            cracks_at_start: (sim.cracks.tensile, sim.cracks.shear),
            sim,
            servos,
            bottom,
            top,
            gap0,
            every,
            records: Vec::new(),
            peak: 0.0,
            finished: false,
            wall_seconds: t0.elapsed().as_secs_f64(),
        })
    }

    fn record(&mut self) -> Result<(), LabError> {
        let sim = &mut self.sim;
        for _ in 0..self.every {
            for s in self.servos.iter_mut() {
                s.update(sim);
            }
            sim.step()?;
        }
        let (top, bot) = (self.top, self.bottom);
        let gap = sim.walls.walls[top].vertices[0][1] - sim.walls.walls[bot].vertices[0][1];
        let strain = (self.gap0 - gap) / self.gap0;
        sim.load_state = strain;
        let width =
            common::wall(sim, "right").vertices[0][0] - common::wall(sim, "left").vertices[0][0];
        let stress = 0.5 * (sim.walls.walls[top].force[1] - sim.walls.walls[bot].force[1]) / width;
        let conf = 0.5 * (self.servos[0].measured_pa(sim) + self.servos[1].measured_pa(sim));
        self.peak = self.peak.max(stress);
        let rec = BiaxialRecord {
            axial_strain: strain,
            axial_stress_mpa: stress / 1e6,
            confining_stress_mpa: conf / 1e6,
            cracks_tensile: sim.cracks.tensile - self.cracks_at_start.0,
            cracks_shear: sim.cracks.shear - self.cracks_at_start.1,
        };
        self.records.push(rec);
        let b = &self.spec.base;
        self.finished = (self.peak > 0.0 && stress < b.stop_fraction_of_peak * self.peak)
            || strain >= b.max_axial_strain;
        Ok(())
    }
}

impl Lab for BiaxialTest {
    type Result = BiaxialResult;

    fn advance(&mut self, max_steps: u64) -> Result<bool, LabError> {
        lab::advance_by_records!(self, max_steps)
    }

    fn finished(&self) -> bool {
        self.finished
    }

    fn progress(&self) -> Progress {
        let rec = self.records.last().copied().unwrap_or_default();
        Progress {
            fraction: (rec.axial_strain / self.spec.base.max_axial_strain).min(1.0),
            phase: format!(
                "biaxial σ3 = {} MPa: {:.2} MPa",
                self.spec.confining_stress_mpa, rec.axial_stress_mpa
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

    fn result(&self) -> BiaxialResult {
        let last = self.records.last().copied().unwrap_or_default();
        BiaxialResult {
            peak_axial_stress_mpa: self.peak / 1e6,
            confining_stress_mpa: self.spec.confining_stress_mpa,
            cracks_tensile: last.cracks_tensile,
            cracks_shear: last.cracks_shear,
            particles: self.sim.particles.len(),
            steps: self.sim.steps,
            wall_seconds: self.wall_seconds,
            sim_time_s: self.sim.time,
            records: self.records.clone(),
        }
    }
}
