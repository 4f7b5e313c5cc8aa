//! Floater elimination (Potyondy & Cundall 2004, §3.1 step 4): a disk away from the
//! boundary with fewer than three contacts is grown just enough to touch three neighbours,
//! then the packing settles; repeated until none is left or no progress is made.

use super::polygon;
use crate::state::Law;
use crate::{Simulation, StepError};

/// Touching ball–ball contacts per particle.
pub fn contact_counts(sim: &Simulation) -> Vec<usize> {
    let mut count = vec![0usize; sim.particles.len()];
    for c in &sim.contacts.contacts {
        if c.law != Law::Open {
            count[c.i as usize] += 1;
            count[c.j as usize] += 1;
        }
    }
    count
}

/// Interior disks with fewer than `min_contacts` contacts.
pub fn floaters(
    sim: &Simulation,
    poly: &[[f64; 2]],
    boundary: f64,
    min_contacts: usize,
) -> Vec<usize> {
    let count = contact_counts(sim);
    (0..sim.particles.len())
        .filter(|&k| count[k] < min_contacts)
        .filter(|&k| {
            let p = sim.particles.pos[k];
            polygon::distance_to_boundary(poly, p) > boundary + sim.particles.radius[k]
        })
        .collect()
}

/// Returns (floaters fixed, floaters left).
pub fn eliminate(
    sim: &mut Simulation,
    poly: &[[f64; 2]],
    boundary: f64,
    min_contacts: usize,
    dmax: f64,
) -> Result<(usize, usize), StepError> {
    let mut fixed = std::collections::BTreeSet::new();
    let mut left = floaters(sim, poly, boundary, min_contacts);
    for _ in 0..20 {
        if left.is_empty() {
            break;
        }
        let mut grid = crate::step::grid::CellGrid::default();
        grid.build(&sim.particles.pos, 3.0 * dmax);
        for &k in &left {
            let grow = needed_growth(sim, &grid, k, min_contacts, dmax);
            // Never beyond 1.5 × Dmax/2: a floater in a big pore stays a floater rather
            // than becoming a giant.
            let r = (sim.particles.radius[k] + grow).min(0.75 * dmax);
            sim.particles.set_radius(k, r);
            fixed.insert(sim.particles.id[k]);
        }
        sim.invalidate();
        super::relax::settle(sim, 1e-3, 3_000)?;
        let before = left.len();
        left = floaters(sim, poly, boundary, min_contacts);
        if left.len() >= before && before < 3 {
            break;
        }
    }
    let still: std::collections::BTreeSet<u32> =
        left.iter().map(|&k| sim.particles.id[k]).collect();
    Ok((fixed.difference(&still).count(), left.len()))
}

/// The radius increase that makes disk `k` touch its `m`-th nearest neighbour surface.
fn needed_growth(
    sim: &Simulation,
    grid: &crate::step::grid::CellGrid,
    k: usize,
    m: usize,
    dmax: f64,
) -> f64 {
    let p = &sim.particles;
    let (pk, rk) = (p.pos[k], p.radius[k]);
    let reach = 2.0 * dmax;
    let (cx, cy) = grid.coords(pk);
    let mut gaps: Vec<f64> = Vec::new();
    for y in cy.saturating_sub(1)..=(cy + 1).min(grid.ny - 1) {
        for x in cx.saturating_sub(1)..=(cx + 1).min(grid.nx - 1) {
            for &j in grid.cell(x, y) {
                let j = j as usize;
                if j == k {
                    continue;
                }
                let d = ((p.pos[j][0] - pk[0]).powi(2) + (p.pos[j][1] - pk[1]).powi(2)).sqrt();
                let gap = d - rk - p.radius[j];
                if gap < reach {
                    gaps.push(gap);
                }
            }
        }
    }
    gaps.sort_by(|a, b| a.total_cmp(b));
    gaps.get(m - 1)
        .map_or(0.0, |g| g.max(0.0) * 1.01 + 1e-3 * rk)
}
