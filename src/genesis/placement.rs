//! Random placement of the initial assembly: disks of their final radii drawn uniform in
//! diameter, placed without overlap at half size (random sequential addition works well
//! at a quarter of the target solid fraction), then grown to full size while the packing
//! rearranges (Potyondy & Cundall 2004, §3.1).

use super::polygon;
use crate::rng::Rng;
use crate::state::{BallMaterial, ParticleSet};
use crate::{Simulation, StepError};

const HALF: f64 = 0.5;

/// `n` disks inside `poly` at half their drawn radius, largest first.
pub fn place(
    poly: &[[f64; 2]],
    n: usize,
    dmin: f64,
    dmax: f64,
    material: BallMaterial,
    group: u16,
    rng: &mut Rng,
) -> ParticleSet {
    let mut radii: Vec<f64> = (0..n).map(|_| 0.5 * rng.uniform_in(dmin, dmax)).collect();
    radii.sort_by(|a, b| b.total_cmp(a));
    let mut vessel = Vessel::new(poly, dmax, material);
    for &r in &radii {
        let rh = r * HALF;
        let mut chosen = None;
        let mut fallback = None;
        for _ in 0..400 {
            let p = vessel.random_point(rng);
            if !vessel.room(p, rh) {
                continue;
            }
            fallback.get_or_insert(p);
            if vessel.free(p, rh) {
                chosen = Some(p);
                break;
            }
        }
        // A vessel too crowded for random addition still gets its disk, overlapping; the
        // relaxation that follows pushes it clear.
        if let Some(p) = chosen.or(fallback) {
            vessel.add(p, rh, group);
        }
    }
    vessel.ps
}

/// `n` disks inside `poly` at half their drawn radius, each sized by the size field where
/// it lands: a position is drawn uniformly and kept with probability 1/scale² (the number
/// density of disks that size), then its diameter is uniform in [dmin, dmax] × scale.
#[allow(clippy::too_many_arguments)]
pub fn place_graded(
    poly: &[[f64; 2]],
    n: usize,
    dmin: f64,
    dmax: f64,
    field: &super::grading::SizeField,
    material: BallMaterial,
    group: u16,
    rng: &mut Rng,
) -> ParticleSet {
    let mut vessel = Vessel::new(poly, dmax * field.coarse_factor, material);
    for _ in 0..n {
        let mut chosen = None;
        let mut fallback = None;
        for _ in 0..400 {
            let p = vessel.random_point(rng);
            let s = field.scale(p);
            if rng.uniform() * s * s > 1.0 {
                continue;
            }
            let rh = 0.5 * rng.uniform_in(dmin, dmax) * s * HALF;
            if !vessel.room(p, rh) {
                continue;
            }
            fallback.get_or_insert((p, rh));
            if vessel.free(p, rh) {
                chosen = Some((p, rh));
                break;
            }
        }
        if let Some((p, rh)) = chosen.or(fallback) {
            vessel.add(p, rh, group);
        }
    }
    vessel.ps
}

/// The vessel being filled: its bounds, a grid of the disks placed for the overlap
/// checks, and the particle set.
struct Vessel<'a> {
    poly: &'a [[f64; 2]],
    lo: [f64; 2],
    hi: [f64; 2],
    cell: f64,
    nx: usize,
    ny: usize,
    grid: Vec<Vec<u32>>,
    pos: Vec<[f64; 2]>,
    rad: Vec<f64>,
    ps: ParticleSet,
    material: u16,
}

impl<'a> Vessel<'a> {
    /// Cells as wide as the largest disk at half size, so neighbours lie one cell away.
    fn new(poly: &'a [[f64; 2]], dmax: f64, material: BallMaterial) -> Self {
        let (lo, hi) = polygon::bounding_box(poly);
        let cell = dmax * HALF * 2.0;
        let nx = (((hi[0] - lo[0]) / cell).ceil() as usize).max(1);
        let ny = (((hi[1] - lo[1]) / cell).ceil() as usize).max(1);
        let mut ps = ParticleSet::default();
        let material = ps.add_material(material);
        Vessel {
            poly,
            lo,
            hi,
            cell,
            nx,
            ny,
            grid: vec![Vec::new(); nx * ny],
            pos: Vec::new(),
            rad: Vec::new(),
            ps,
            material,
        }
    }

    /// A point uniform in the vessel's bounding box (x drawn first).
    fn random_point(&self, rng: &mut Rng) -> [f64; 2] {
        [
            rng.uniform_in(self.lo[0], self.hi[0]),
            rng.uniform_in(self.lo[1], self.hi[1]),
        ]
    }

    fn cell_of(&self, p: [f64; 2]) -> (usize, usize) {
        let cx = (((p[0] - self.lo[0]) / self.cell) as usize).min(self.nx - 1);
        let cy = (((p[1] - self.lo[1]) / self.cell) as usize).min(self.ny - 1);
        (cx, cy)
    }

    /// Inside the vessel with its radius clear of the walls.
    fn room(&self, p: [f64; 2], r: f64) -> bool {
        polygon::contains(self.poly, p) && polygon::distance_to_boundary(self.poly, p) >= r
    }

    /// No placed disk overlaps a disk of radius `r` at `p`.
    fn free(&self, p: [f64; 2], r: f64) -> bool {
        let (cx, cy) = self.cell_of(p);
        let (nx, ny) = (self.nx, self.ny);
        (cy.saturating_sub(1)..=(cy + 1).min(ny - 1)).all(|y| {
            (cx.saturating_sub(1)..=(cx + 1).min(nx - 1)).all(|x| {
                self.grid[y * nx + x].iter().all(|&k| {
                    let q = self.pos[k as usize];
                    let d2 = (q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2);
                    d2 >= (r + self.rad[k as usize]).powi(2)
                })
            })
        })
    }

    fn add(&mut self, p: [f64; 2], r: f64, group: u16) {
        let (cx, cy) = self.cell_of(p);
        self.grid[cy * self.nx + cx].push(self.pos.len() as u32);
        self.pos.push(p);
        self.rad.push(r);
        self.ps.add(p, r, self.material, group);
    }
}

/// Grows every radius from half to full size in steps, cycling between them so the
/// overlaps stay small and no disk is squeezed through a wall.
pub fn expand_to_full_size(sim: &mut Simulation) -> Result<(), StepError> {
    let stages = 20;
    let factor = (1.0 / HALF).powf(1.0 / stages as f64);
    for _ in 0..stages {
        for k in 0..sim.particles.len() {
            let r = sim.particles.radius[k] * factor;
            sim.particles.set_radius(k, r);
        }
        sim.invalidate();
        sim.run(40)?;
    }
    Ok(())
}

/// Removes disks whose centre left the vessel; returns how many.
pub fn remove_escaped(sim: &mut Simulation, poly: &[[f64; 2]]) -> usize {
    let outside: Vec<bool> = sim
        .particles
        .pos
        .iter()
        .map(|&p| !polygon::contains(poly, p))
        .collect();
    let count = outside.iter().filter(|&&o| o).count();
    if count > 0 {
        crate::genesis::bonding::remove_particles(sim, |k| outside[k]);
    }
    count
}

/// Solid fraction of the vessel's area, turned into porosity.
pub fn porosity(sim: &Simulation, area: f64) -> f64 {
    let solid: f64 = sim
        .particles
        .radius
        .iter()
        .map(|r| std::f64::consts::PI * r * r)
        .sum();
    1.0 - solid / area
}
