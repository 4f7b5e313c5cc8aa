//! Verlet-list rebuild: candidate ball–ball pairs and ball–segment pairs within the skin,
//! merged with the previous lists so every surviving contact keeps its law state.

use rayon::prelude::*;

use super::grid::CellGrid;
use crate::laws::linear::series;
use crate::state::contacts::SideEntry;
use crate::state::{
    Contact, ContactSet, Law, PairProps, ParticleSet, WallContact, WallSet, pair_key,
};

const CHUNK: usize = 1024;

/// Pairs (i < j) closer than R_i + R_j + skin, sorted by key.
pub fn ball_pairs(grid: &CellGrid, p: &ParticleSet, skin: f64) -> Vec<(u32, u32)> {
    let n = p.len();
    let work = |c: usize| {
        let mut out = Vec::new();
        let mut local: Vec<u32> = Vec::new();
        for i in c * CHUNK..((c + 1) * CHUNK).min(n) {
            let pi = p.pos[i];
            let ri = p.radius[i];
            let (cx, cy) = grid.coords(pi);
            local.clear();
            for y in cy.saturating_sub(1)..=(cy + 1).min(grid.ny - 1) {
                for x in cx.saturating_sub(1)..=(cx + 1).min(grid.nx - 1) {
                    for &j in grid.cell(x, y) {
                        if j as usize <= i {
                            continue;
                        }
                        let pj = p.pos[j as usize];
                        let reach = ri + p.radius[j as usize] + skin;
                        let (dx, dy) = (pj[0] - pi[0], pj[1] - pi[1]);
                        if dx * dx + dy * dy < reach * reach {
                            local.push(j);
                        }
                    }
                }
            }
            local.sort_unstable();
            out.extend(local.iter().map(|&j| (i as u32, j)));
        }
        out
    };
    let chunks: Vec<Vec<(u32, u32)>> = if super::parallel::serial(n) {
        (0..n.div_ceil(CHUNK)).map(work).collect()
    } else {
        (0..n.div_ceil(CHUNK)).into_par_iter().map(work).collect()
    };
    chunks.concat()
}

/// The material-pair table: stiffnesses in series, the smaller friction (PFC2D rules).
pub fn pair_table(p: &ParticleSet) -> Vec<PairProps> {
    let nm = p.materials.len();
    let mut t = Vec::with_capacity(nm * nm);
    for a in &p.materials {
        for b in &p.materials {
            t.push(PairProps {
                rolling_friction: a.rolling_friction.min(b.rolling_friction),
                kn: series(a.kn, b.kn),
                ks: series(a.ks, b.ks),
                friction: a.friction.min(b.friction),
            });
        }
    }
    t
}

/// The contact list for the new candidate pairs: state carried over by key, persistent
/// contacts (bonded ones) kept even when they left the skin, side tables compacted.
pub fn merge_contacts(old: &ContactSet, pairs: &[(u32, u32)], p: &ParticleSet) -> ContactSet {
    let nm = p.materials.len();
    let class = |i: u32, j: u32| {
        (p.material[i as usize] as usize * nm + p.material[j as usize] as usize) as u16
    };
    let make = |i: u32, j: u32| Contact {
        i,
        j,
        fs: 0.0,
        law: Law::Open,
        class: class(i, j),
        slot: 0,
    };
    let mut out = Vec::with_capacity(pairs.len() + 16);
    let oc = &old.contacts;
    let mut k = 0;
    for &(i, j) in pairs {
        let key = pair_key(i, j);
        while k < oc.len() && oc[k].key() < key {
            if oc[k].is_persistent() {
                out.push(oc[k]);
            }
            k += 1;
        }
        if k < oc.len() && oc[k].key() == key {
            out.push(oc[k]);
            k += 1;
        } else {
            out.push(make(i, j));
        }
    }
    out.extend(oc[k..].iter().filter(|c| c.is_persistent()).copied());
    let mut cs = ContactSet {
        contacts: out,
        pair_props: pair_table(p),
        smooth_joints: Vec::new(),
        contact_bonds: Vec::new(),
        rolling: Vec::new(),
        rolling_sorted: 0,
    };
    for (idx, c) in cs.contacts.iter_mut().enumerate() {
        // Materials may have changed since the contact formed (a joint band's friction).
        c.class = class(c.i, c.j);
        match c.law {
            Law::SmoothJoint => relink(&old.smooth_joints, &mut cs.smooth_joints, c, idx),
            Law::ContactBond => relink(&old.contact_bonds, &mut cs.contact_bonds, c, idx),
            Law::Rolling => relink(&old.rolling, &mut cs.rolling, c, idx),
            Law::Open | Law::Linear => {}
        }
    }
    // Relinked in contact order.
    cs.rolling_sorted = cs.rolling.len() as u32;
    cs
}

/// Moves a live side-table entry to the new table (in contact order) and points the
/// contact at it; a contact whose entry died reverts to open.
fn relink<S: Copy>(old: &[SideEntry<S>], new: &mut Vec<SideEntry<S>>, c: &mut Contact, idx: usize) {
    let e = &old[c.slot as usize];
    if e.alive {
        new.push(SideEntry {
            key: c.key(),
            contact: idx as u32,
            alive: true,
            state: e.state,
        });
        c.slot = (new.len() - 1) as u32;
    } else {
        c.law = Law::Open;
        c.fs = 0.0;
    }
}

/// Ball–segment pairs within R + skin of a segment, merged with the old wall contacts.
pub fn wall_pairs(
    grid: &CellGrid,
    p: &ParticleSet,
    walls: &WallSet,
    skin: f64,
    old: &[WallContact],
) -> Vec<WallContact> {
    let rmax = p.max_radius();
    let mut found: Vec<(u32, u32, u32)> = Vec::new();
    if p.is_empty() {
        return Vec::new();
    }
    for (w, wall) in walls.walls.iter().enumerate() {
        for s in 0..wall.segments() {
            let a = wall.vertices[s];
            let b = wall.vertices[s + 1];
            let reach = rmax + skin;
            let lo = [a[0].min(b[0]) - reach, a[1].min(b[1]) - reach];
            let hi = [a[0].max(b[0]) + reach, a[1].max(b[1]) + reach];
            // A segment wholly outside the particles' box touches none of them.
            let gx1 = grid.origin[0] + grid.cell * grid.nx as f64;
            let gy1 = grid.origin[1] + grid.cell * grid.ny as f64;
            if hi[0] < grid.origin[0] || hi[1] < grid.origin[1] || lo[0] > gx1 || lo[1] > gy1 {
                continue;
            }
            let (xs, ys) = grid.cells_in_box(lo, hi);
            for y in ys {
                for x in xs.clone() {
                    for &k in grid.cell(x, y) {
                        let c = p.pos[k as usize];
                        let d2 = point_segment_dist2(c, a, b);
                        let r = p.radius[k as usize] + skin;
                        if d2 < r * r {
                            found.push((k, w as u32, s as u32));
                        }
                    }
                }
            }
        }
    }
    found.sort_unstable();
    let mut out = Vec::with_capacity(found.len());
    let mut k = 0;
    for key in found {
        while k < old.len() && old[k].key() < key {
            k += 1;
        }
        if k < old.len() && old[k].key() == key {
            out.push(old[k]);
        } else {
            out.push(WallContact {
                ball: key.0,
                wall: key.1,
                segment: key.2,
                fs: 0.0,
                touching: false,
            });
        }
    }
    out
}

#[inline]
pub fn point_segment_dist2(c: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
    let len2 = ex * ex + ey * ey;
    let t = if len2 > 0.0 {
        (((c[0] - a[0]) * ex + (c[1] - a[1]) * ey) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (qx, qy) = (a[0] + t * ex, a[1] + t * ey);
    (c[0] - qx) * (c[0] - qx) + (c[1] - qy) * (c[1] - qy)
}

/// A spatial order of the particles: by grid cell, ties by current index (stable), so
/// neighbours in space are neighbours in memory.
pub fn spatial_order(grid: &CellGrid) -> Vec<u32> {
    grid.items.clone()
}

/// Renames the particles of every pair after a permutation (`new_of_old`), keeping i < j
/// (a swapped smooth joint flips its oriented normal; the scalars along (n, t) are
/// symmetric because both axes flip) and the list sorted.
pub fn remap_contacts(c: &mut ContactSet, new_of_old: &[u32]) {
    for ct in &mut c.contacts {
        let (a, b) = (new_of_old[ct.i as usize], new_of_old[ct.j as usize]);
        if a < b {
            ct.i = a;
            ct.j = b;
        } else {
            ct.i = b;
            ct.j = a;
            if ct.law == Law::SmoothJoint {
                let s = &mut c.smooth_joints[ct.slot as usize].state;
                s.normal = [-s.normal[0], -s.normal[1]];
            }
            // The rolling moment is the one on j: the new j is the old i.
            if ct.law == Law::Rolling {
                let s = &mut c.rolling[ct.slot as usize].state;
                s.moment = -s.moment;
            }
        }
    }
    c.contacts.sort_unstable_by_key(|x| x.key());
    // The rolling entries keep their places while their contacts move.
    c.rolling_sorted = 0;
    for (idx, ct) in c.contacts.iter().enumerate() {
        let key = ct.key();
        match ct.law {
            Law::SmoothJoint => {
                let e = &mut c.smooth_joints[ct.slot as usize];
                e.contact = idx as u32;
                e.key = key;
            }
            Law::ContactBond => {
                let e = &mut c.contact_bonds[ct.slot as usize];
                e.contact = idx as u32;
                e.key = key;
            }
            Law::Rolling => {
                let e = &mut c.rolling[ct.slot as usize];
                e.contact = idx as u32;
                e.key = key;
            }
            Law::Open | Law::Linear => {}
        }
    }
}
