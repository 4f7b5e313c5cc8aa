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
    let (lo, hi) = polygon::bounding_box(poly);
    let cell = dmax * HALF * 2.0;
    let nx = (((hi[0] - lo[0]) / cell).ceil() as usize).max(1);
    let ny = (((hi[1] - lo[1]) / cell).ceil() as usize).max(1);
    let mut grid: Vec<Vec<u32>> = vec![Vec::new(); nx * ny];
    let cell_of = |p: [f64; 2]| {
        let cx = (((p[0] - lo[0]) / cell) as usize).min(nx - 1);
        let cy = (((p[1] - lo[1]) / cell) as usize).min(ny - 1);
        (cx, cy)
    };
    let mut ps = ParticleSet::default();
    let m = ps.add_material(material);
    let mut pos: Vec<[f64; 2]> = Vec::with_capacity(n);
    let mut rad: Vec<f64> = Vec::with_capacity(n);
    for &r in &radii {
        let rh = r * HALF;
        let mut chosen = None;
        let mut fallback = None;
        for _ in 0..400 {
            let p = [rng.uniform_in(lo[0], hi[0]), rng.uniform_in(lo[1], hi[1])];
            if !polygon::contains(poly, p) || polygon::distance_to_boundary(poly, p) < rh {
                continue;
            }
            fallback.get_or_insert(p);
            let (cx, cy) = cell_of(p);
            let free = (cy.saturating_sub(1)..=(cy + 1).min(ny - 1)).all(|y| {
                (cx.saturating_sub(1)..=(cx + 1).min(nx - 1)).all(|x| {
                    grid[y * nx + x].iter().all(|&k| {
                        let q = pos[k as usize];
                        let d2 = (q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2);
                        d2 >= (rh + rad[k as usize]).powi(2)
                    })
                })
            });
            if free {
                chosen = Some(p);
                break;
            }
        }
        // A vessel too crowded for random addition still gets its disk, overlapping; the
        // relaxation that follows pushes it clear.
        let Some(p) = chosen.or(fallback) else {
            continue;
        };
        let (cx, cy) = cell_of(p);
        grid[cy * nx + cx].push(pos.len() as u32);
        pos.push(p);
        rad.push(rh);
        ps.add(p, rh, m, group);
    }
    ps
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
