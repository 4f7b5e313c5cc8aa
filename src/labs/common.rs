//! What the labs share: errors, progress reports, platens, sample preparation.

use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::genesis::{self, GenesisError, GenesisReport, GenesisSpec};
use crate::material::RockMaterial;
use crate::state::Wall;
use crate::{Simulation, StepError};

#[derive(Debug, Error)]
pub enum LabError {
    #[error("{0}")]
    Genesis(#[from] GenesisError),
    #[error("{0}")]
    Step(#[from] StepError),
    #[error("{field} = {value} is invalid: {why}")]
    Invalid {
        field: &'static str,
        value: String,
        why: String,
    },
    #[error("stopped by the user at {at}")]
    Stopped { at: String },
}

pub fn invalid(field: &'static str, value: impl ToString, why: &str) -> LabError {
    LabError::Invalid {
        field,
        value: crate::labs::limits::tidy(value.to_string()),
        why: why.to_string(),
    }
}

/// A progress report: how far (0..1), what the lab measures now, the cracks so far.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Progress {
    pub fraction: f64,
    pub phase: String,
    pub step: u64,
    pub time_s: f64,
    pub cracks_tensile: u64,
    pub cracks_shear: u64,
    /// The record just taken, as a point of the lab's curve in its record's units: (axial
    /// strain, axial stress MPa) in uniaxial and biaxial compression, (platen displacement
    /// mm, load kN/m) in the Brazilian test; (0, 0) where a lab does not say.
    #[serde(default)]
    pub curve: [f64; 2],
}

/// Receives progress and the model; returning false stops the run.
pub trait Observer {
    fn progress(&mut self, sim: &Simulation, p: &Progress) -> bool;
}

/// An observer that only lets the run go on.
pub struct Silent;

impl Observer for Silent {
    fn progress(&mut self, _: &Simulation, _: &Progress) -> bool {
        true
    }
}

impl<F: FnMut(&Simulation, &Progress) -> bool> Observer for F {
    fn progress(&mut self, sim: &Simulation, p: &Progress) -> bool {
        self(sim, p)
    }
}

/// Sample size and particle size of a rectangular specimen.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SampleSpec {
    pub width_mm: f64,
    pub height_mm: f64,
    pub dmin_mm: f64,
    pub dmax_mm: f64,
    #[serde(default = "default_porosity")]
    pub porosity: f64,
    pub seed: u64,
}

fn default_porosity() -> f64 {
    0.16
}

impl SampleSpec {
    pub fn validate(&self) -> Result<(), LabError> {
        super::fields::check("width_mm", self.width_mm)?;
        super::fields::check("height_mm", self.height_mm)?;
        super::fields::check_particle_sizes(self.dmin_mm, self.dmax_mm)?;
        if self.width_mm.min(self.height_mm) < 5.0 * self.dmax_mm {
            return Err(invalid(
                "dmax_mm",
                self.dmax_mm,
                "a specimen must be at least five particles across",
            ));
        }
        Ok(())
    }
}

/// A rectangular bonded sample of `spec` in its vessel, walls named bottom, right, top,
/// left (the vessel's four sides, in that order).
pub fn rectangular_sample(
    spec: &SampleSpec,
    material: &RockMaterial,
    isotropic_stress_pa: f64,
) -> Result<(Simulation, GenesisReport), LabError> {
    spec.validate()?;
    let (w, h) = (spec.width_mm * 1e-3, spec.height_mm * 1e-3);
    let poly = genesis::polygon::rectangle(0.0, 0.0, w, h);
    let walls = (0..4).map(|k| vec![poly[k], poly[(k + 1) % 4]]).collect();
    let mut g = GenesisSpec::new(
        walls,
        spec.dmin_mm * 1e-3,
        spec.dmax_mm * 1e-3,
        material.clone(),
        spec.seed,
    );
    g.porosity = spec.porosity;
    g.isotropic_stress_pa = isotropic_stress_pa;
    let (mut sim, report) = genesis::generate(&g)?;
    for (k, name) in ["bottom", "right", "top", "left"].iter().enumerate() {
        sim.walls.walls[k].name = (*name).to_string();
    }
    Ok((sim, report))
}

/// Removes the walls with these names.
pub fn remove_walls(sim: &mut Simulation, names: &[&str]) {
    let keep: Vec<bool> = sim
        .walls
        .walls
        .iter()
        .map(|w| !names.contains(&w.name.as_str()))
        .collect();
    let mut map = vec![u32::MAX; keep.len()];
    let mut next = 0u32;
    for (k, &kp) in keep.iter().enumerate() {
        if kp {
            map[k] = next;
            next += 1;
        }
    }
    let mut k = 0;
    sim.walls.walls.retain(|_| {
        k += 1;
        keep[k - 1]
    });
    sim.wall_contacts.retain(|c| keep[c.wall as usize]);
    for c in &mut sim.wall_contacts {
        c.wall = map[c.wall as usize];
    }
    sim.invalidate();
}

pub fn wall<'a>(sim: &'a Simulation, name: &str) -> &'a Wall {
    &sim.walls.walls[sim.walls.by_name(name).expect("lab wall")]
}

pub fn wall_mut<'a>(sim: &'a mut Simulation, name: &str) -> &'a mut Wall {
    let k = sim.walls.by_name(name).expect("lab wall");
    &mut sim.walls.walls[k]
}

/// Lateral strain of a specimen from the horizontal displacements of every particle in the
/// middle half of its height: the least-squares slope of u_x against the starting x. Using
/// the whole section, not the two faces, keeps a disk spalling off a face from moving it
/// (measured on 21 × 42 mm samples, the faces' ν scattered by ±0.016 between seeds).
#[derive(Serialize, Deserialize)]
pub struct LateralStrain {
    ids: Vec<u32>,
    x0: Vec<f64>,
}

impl LateralStrain {
    pub fn new(sim: &Simulation, y_lo: f64, y_hi: f64) -> Self {
        let p = &sim.particles;
        let (mut ids, mut x0) = (Vec::new(), Vec::new());
        for k in 0..p.len() {
            let q = p.pos[k];
            if q[1] >= y_lo && q[1] <= y_hi {
                ids.push(p.id[k]);
                x0.push(q[0]);
            }
        }
        LateralStrain { ids, x0 }
    }

    /// Positive in extension.
    pub fn strain(&self, sim: &Simulation, index_of: &[u32]) -> f64 {
        let p = &sim.particles;
        let (mut n, mut sx, mut su, mut sxx, mut sxu) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for (&id, &x0) in self.ids.iter().zip(&self.x0) {
            let Some(&k) = index_of.get(id as usize) else {
                continue;
            };
            if k == u32::MAX {
                continue;
            }
            let u = p.pos[k as usize][0] - x0;
            n += 1.0;
            sx += x0;
            su += u;
            sxx += x0 * x0;
            sxu += x0 * u;
        }
        let den = n * sxx - sx * sx;
        if n < 3.0 || den <= 0.0 {
            0.0
        } else {
            (n * sxu - sx * su) / den
        }
    }
}

/// Secant value of y/x at the first point where y reaches `frac` of its peak, linearly
/// interpolated between records; also returns the interpolated x.
pub fn at_fraction_of_peak(xs: &[f64], ys: &[f64], frac: f64) -> Option<(usize, f64)> {
    let peak = ys.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let target = frac * peak;
    let k = ys.iter().position(|&y| y >= target)?;
    if k == 0 {
        return Some((0, 0.0));
    }
    let t = (target - ys[k - 1]) / (ys[k] - ys[k - 1]);
    Some((k, xs[k - 1] + t * (xs[k] - xs[k - 1])))
}

/// A specimen's simulation as a test loads it: its smooth joints (if it has any) take the
/// test's properties, so one specimen serves tests of other joint properties. Returns it
/// with the normal and shear stiffness of the test's platens: 10% above the stiffest
/// ball, so a platen is never the softest spring of the contact it makes.
pub fn loaded_specimen(
    mut sim: Simulation,
    spec: &crate::specimens::SpecimenSpec,
) -> (Simulation, f64, f64) {
    if !sim.config.joints.is_empty() {
        sim.config.joints = vec![spec.smooth_joint];
    }
    let kn = 1.1
        * sim
            .particles
            .materials
            .iter()
            .map(|m| m.kn)
            .fold(0.0, f64::max);
    (sim, kn, kn / spec.material.ball_kn_over_ks)
}
