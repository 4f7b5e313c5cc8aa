//! The joint normal deformability test (docs/model.md, "Normal deformability test" and
//! "Smooth-joint calibration"; Bandis et al.): a jointed block squeezed between two
//! frictionless platens at a set rate up to half the UCS. The system normal stiffness is
//! the secant slope of normal stress against normal displacement between 0.5 and 5 MPa
//! (the study: 28.77 MPa/mm in the laboratory).

use std::time::Instant;

use serde::{Deserialize, Serialize};

use super::common::{LabError, Progress, Silent, invalid};
use super::lab::{self, Lab};
use crate::Simulation;
use crate::specimens::{self, SpecimenSpec};
use crate::state::Wall;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NormalDeformabilitySpec {
    pub specimen: SpecimenSpec,
    /// Platen speed (m/s); the study loaded at 0.01 m/s.
    pub velocity_m_s: f64,
    /// The test stops at this normal stress (MPa); the study: half the UCS.
    pub max_stress_mpa: f64,
    /// Secant range (MPa).
    pub secant_from_mpa: f64,
    pub secant_to_mpa: f64,
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct NormalRecord {
    pub normal_disp_mm: f64,
    pub normal_stress_mpa: f64,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct NormalDeformabilityResult {
    pub system_normal_stiffness_mpa_per_mm: f64,
    pub particles: usize,
    pub steps: u64,
    pub wall_seconds: f64,
    /// Empty in `summary.json`: the records are in `curve.csv`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub records: Vec<NormalRecord>,
}

/// Displacement at which the record first reaches `stress`, interpolated.
fn disp_at(records: &[NormalRecord], stress: f64) -> Option<f64> {
    let k = records.iter().position(|r| r.normal_stress_mpa >= stress)?;
    if k == 0 {
        return Some(records[0].normal_disp_mm);
    }
    let (a, b) = (records[k - 1], records[k]);
    let t = (stress - a.normal_stress_mpa) / (b.normal_stress_mpa - a.normal_stress_mpa);
    Some(a.normal_disp_mm + t * (b.normal_disp_mm - a.normal_disp_mm))
}

pub fn secant(records: &[NormalRecord], from: f64, to: f64) -> Option<f64> {
    let (d0, d1) = (disp_at(records, from)?, disp_at(records, to)?);
    (d1 > d0).then(|| (to - from) / (d1 - d0))
}

pub fn run(spec: &NormalDeformabilitySpec) -> Result<NormalDeformabilityResult, LabError> {
    lab::drive(&mut NormalDeformabilityTest::prepare(spec)?, &mut Silent)
}

/// The test on an already built specimen (its smooth joints get the spec's properties).
pub fn run_on(
    spec: &NormalDeformabilitySpec,
    specimen: specimens::Specimen,
) -> Result<NormalDeformabilityResult, LabError> {
    lab::drive(
        &mut NormalDeformabilityTest::on_specimen(spec, specimen)?,
        &mut Silent,
    )
}

fn validate(spec: &NormalDeformabilitySpec) -> Result<(), LabError> {
    let v = spec.velocity_m_s;
    if !(v.is_finite() && v > 0.0 && v <= 10.0) {
        return Err(invalid("velocity_m_s", v, "must lie in (0, 10] m/s"));
    }
    if !(spec.secant_from_mpa > 0.0
        && spec.secant_to_mpa > spec.secant_from_mpa
        && spec.max_stress_mpa > spec.secant_to_mpa)
    {
        return Err(invalid(
            "secant range",
            format!(
                "{}–{} MPa, stop at {} MPa",
                spec.secant_from_mpa, spec.secant_to_mpa, spec.max_stress_mpa
            ),
            "need 0 < from < to < max stress",
        ));
    }
    Ok(())
}

/// A normal deformability test under way (the `Lab` interface).
#[derive(Serialize, Deserialize)]
pub struct NormalDeformabilityTest {
    pub spec: NormalDeformabilitySpec,
    pub sim: Simulation,
    bottom: usize,
    top: usize,
    /// Steps per record.
    every: u64,
    records: Vec<NormalRecord>,
    finished: bool,
    /// Wall-clock seconds spent on the test, over every session of it.
    wall_seconds: f64,
}

impl NormalDeformabilityTest {
    /// Builds the jointed block and sets it between the platens, ready to load.
    pub fn prepare(spec: &NormalDeformabilitySpec) -> Result<Self, LabError> {
        validate(spec)?;
        let specimen = specimens::build(&spec.specimen)
            .map_err(|e| invalid("specimen", "", &e.to_string()))?;
        Self::mount(spec, specimen)
    }

    /// Sets an already built specimen between the platens.
    pub fn on_specimen(
        spec: &NormalDeformabilitySpec,
        specimen: specimens::Specimen,
    ) -> Result<Self, LabError> {
        validate(spec)?;
        Self::mount(spec, specimen)
    }

    /// `on_specimen` for a spec already validated.
    fn mount(
        spec: &NormalDeformabilitySpec,
        specimen: specimens::Specimen,
    ) -> Result<Self, LabError> {
        let v = spec.velocity_m_s;
        let t0 = Instant::now();
        let (mut sim, kn, ks) = super::common::loaded_specimen(specimen.sim, &spec.specimen);
        let (l, h) = (
            spec.specimen.length_mm * 1e-3,
            spec.specimen.height_mm * 1e-3,
        );
        let margin = 0.5 * l;
        sim.walls = crate::state::WallSet::default();
        sim.wall_contacts.clear();
        let bottom = sim.walls.add(Wall::new(
            "bottom",
            vec![[-margin, 0.0], [l + margin, 0.0]],
            kn,
            ks,
            0.0,
        ));
        let mut top_wall = Wall::new("top", vec![[l + margin, h], [-margin, h]], kn, ks, 0.0);
        top_wall.velocity = [0.0, -v];
        let top = sim.walls.add(top_wall);
        sim.config.damping = 0.7;
        sim.config.rotation = true;
        sim.invalidate();
        // A record every 0.5 µm of platen travel.
        sim.step()?;
        let every = ((0.5e-6 / (v * sim.dt)).round() as u64).max(1);
        Ok(NormalDeformabilityTest {
            spec: spec.clone(),
            sim,
            bottom,
            top,
            every,
            records: Vec::new(),
            finished: false,
            wall_seconds: t0.elapsed().as_secs_f64(),
        })
    }

    fn record(&mut self) -> Result<(), LabError> {
        let sim = &mut self.sim;
        sim.run(self.every)?;
        let l = self.spec.specimen.length_mm * 1e-3;
        let (top, bottom) = (self.top, self.bottom);
        let stress =
            0.5 * (sim.walls.walls[top].force[1] - sim.walls.walls[bottom].force[1]) / l / 1e6;
        let disp = -sim.walls.walls[top].displacement[1] * 1e3;
        self.records.push(NormalRecord {
            normal_disp_mm: disp,
            normal_stress_mpa: stress,
        });
        self.finished =
            stress >= self.spec.max_stress_mpa || disp > 0.1 * self.spec.specimen.height_mm;
        Ok(())
    }
}

impl Lab for NormalDeformabilityTest {
    type Result = NormalDeformabilityResult;

    fn advance(&mut self, max_steps: u64) -> Result<bool, LabError> {
        lab::advance_by_records!(self, max_steps)
    }

    fn finished(&self) -> bool {
        self.finished
    }

    fn progress(&self) -> Progress {
        let rec = self.records.last().copied().unwrap_or_default();
        Progress {
            fraction: (rec.normal_stress_mpa / self.spec.max_stress_mpa).clamp(0.0, 1.0),
            phase: format!(
                "normal deformability: {:.2} MPa at {:.4} mm",
                rec.normal_stress_mpa, rec.normal_disp_mm
            ),
            step: self.sim.steps,
            time_s: self.sim.time,
            cracks_tensile: self.sim.cracks.tensile,
            cracks_shear: self.sim.cracks.shear,
            curve: [rec.normal_disp_mm, rec.normal_stress_mpa],
        }
    }

    fn simulation(&self) -> &Simulation {
        &self.sim
    }

    fn result(&self) -> NormalDeformabilityResult {
        let spec = &self.spec;
        let k = secant(&self.records, spec.secant_from_mpa, spec.secant_to_mpa).unwrap_or(0.0);
        NormalDeformabilityResult {
            system_normal_stiffness_mpa_per_mm: k,
            particles: self.sim.particles.len(),
            steps: self.sim.steps,
            wall_seconds: self.wall_seconds,
            records: self.records.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn secant_between_two_stresses() {
        // A straight line σ = 20 d: the secant is 20 MPa/mm whatever the range.
        let recs: Vec<NormalRecord> = (0..100)
            .map(|k| NormalRecord {
                normal_disp_mm: k as f64 * 0.01,
                normal_stress_mpa: 20.0 * k as f64 * 0.01,
            })
            .collect();
        assert!((secant(&recs, 0.5, 5.0).unwrap() - 20.0).abs() < 1e-9);
        assert!(secant(&recs, 0.5, 50.0).is_none());
    }
}
