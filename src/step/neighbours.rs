//! Verlet-list rebuild: candidate ball–ball pairs and ball–segment pairs within the skin,
//! merged with the previous lists so every surviving contact keeps its law state.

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
    super::parallel::map_chunks(n, n.div_ceil(CHUNK), work).concat()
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
///
/// The merge runs in parallel chunks of pairs, each with the old contacts whose keys fall
/// from its first pair's to the next chunk's first pair's (the first chunk from the start,
/// the last to the end): what a single pass in key order would have written there, so
/// the list is the same whatever the chunks.
pub fn merge_contacts(old: &ContactSet, pairs: &[(u32, u32)], p: &ParticleSet) -> ContactSet {
    const MERGE_CHUNK: usize = 4096;
    let nm = p.materials.len();
    // Materials may have changed since the contact formed (a joint band's friction).
    let class = |i: u32, j: u32| {
        (p.material[i as usize] as usize * nm + p.material[j as usize] as usize) as u16
    };
    let oc = &old.contacts;
    let key_of = |&(i, j): &(u32, u32)| pair_key(i, j);
    let merge = |c: usize| {
        let (a, b) = (c * MERGE_CHUNK, ((c + 1) * MERGE_CHUNK).min(pairs.len()));
        let first = if c == 0 {
            0
        } else {
            let from = key_of(&pairs[a]);
            oc.partition_point(|x| x.key() < from)
        };
        let end = match pairs.get(b) {
            Some(next) => {
                let to = key_of(next);
                oc.partition_point(|x| x.key() < to)
            }
            None => oc.len(),
        };
        let mut out = Vec::with_capacity(b - a + 16);
        let mut k = first;
        for pair in &pairs[a..b] {
            let key = key_of(pair);
            while k < end && oc[k].key() < key {
                if oc[k].is_persistent() {
                    out.push(oc[k]);
                }
                k += 1;
            }
            if k < end && oc[k].key() == key {
                out.push(oc[k]);
                k += 1;
            } else {
                out.push(Contact {
                    i: pair.0,
                    j: pair.1,
                    fs: 0.0,
                    law: Law::Open,
                    class: 0,
                    slot: 0,
                });
            }
        }
        out.extend(oc[k..end].iter().filter(|c| c.is_persistent()).copied());
        for c in &mut out {
            c.class = class(c.i, c.j);
        }
        out
    };
    let chunks = pairs.len().div_ceil(MERGE_CHUNK).max(1);
    let mut cs = ContactSet {
        contacts: super::parallel::map_chunks(pairs.len(), chunks, merge).concat(),
        pair_props: pair_table(p),
        smooth_joints: Vec::new(),
        contact_bonds: Vec::new(),
        rolling: Vec::new(),
        rolling_sorted: 0,
    };
    for (idx, c) in cs.contacts.iter_mut().enumerate() {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::contacts::ContactBondState;

    /// The merge in one pass in key order, as it was before it ran in chunks.
    fn merged_in_one_pass(old: &[Contact], pairs: &[(u32, u32)]) -> Vec<(u64, Law, u64)> {
        let mut out = Vec::new();
        let mut k = 0;
        for &(i, j) in pairs {
            let key = pair_key(i, j);
            while k < old.len() && old[k].key() < key {
                if old[k].is_persistent() {
                    out.push(old[k]);
                }
                k += 1;
            }
            if k < old.len() && old[k].key() == key {
                out.push(old[k]);
                k += 1;
            } else {
                out.push(Contact {
                    i,
                    j,
                    fs: 0.0,
                    law: Law::Open,
                    class: 0,
                    slot: 0,
                });
            }
        }
        out.extend(old[k..].iter().filter(|c| c.is_persistent()).copied());
        out.iter()
            .map(|c| (c.key(), c.law, c.fs.to_bits()))
            .collect()
    }

    /// Contacts carried over, new ones, and bonded ones that left the skin, across many
    /// chunks of the merge and at their edges: the same list as one pass writes, on two
    /// threads and on one.
    #[test]
    fn the_chunked_merge_writes_the_list_of_one_pass_in_key_order() {
        let sim = crate::bench::dense_packing(6000, 3);
        let mut p = sim.particles.clone();
        let mut grid = CellGrid::default();
        grid.build(&p.pos, 2.0 * p.max_radius() + 3e-4);
        let wide = ball_pairs(&grid, &p, 3e-4);
        // The old list: every pair of a wider skin (second neighbours too) but one in five, each fourth one in
        // contact with a shear force, each ninth bonded.
        let mut old = ContactSet::default();
        for (n, &(i, j)) in wide.iter().enumerate().filter(|(n, _)| n % 5 != 2) {
            let mut c = Contact {
                i,
                j,
                fs: 0.0,
                law: Law::Open,
                class: 0,
                slot: 0,
            };
            if n % 4 == 0 {
                c.law = Law::Linear;
                c.fs = n as f64 * 1e-3;
            }
            if n % 9 == 0 {
                c.law = Law::ContactBond;
                c.slot = old.contact_bonds.len() as u32;
                old.contact_bonds.push(SideEntry {
                    key: c.key(),
                    contact: old.contacts.len() as u32,
                    alive: true,
                    state: ContactBondState {
                        fs: 0.0,
                        tensile_strength_n: 1.0,
                        shear_strength_n: 1.0,
                    },
                });
            }
            old.contacts.push(c);
        }
        // The new pairs: a narrower skin after the disks moved.
        for (k, x) in p.pos.iter_mut().enumerate() {
            x[0] += 3e-6 * ((k % 7) as f64 - 3.0);
        }
        grid.build(&p.pos, 2.0 * p.max_radius() + 5e-6);
        let pairs = ball_pairs(&grid, &p, 5e-6);
        assert!(
            pairs.len() > 4 * 4096,
            "{} pairs: too few chunks",
            pairs.len()
        );
        let expected = merged_in_one_pass(&old.contacts, &pairs);
        let persistent_gone = expected.len() - pairs.len();
        assert!(persistent_gone > 0, "no bonded contact left the skin");
        for threads in [1, 2] {
            let merged = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| merge_contacts(&old, &pairs, &p));
            let got: Vec<_> = merged
                .contacts
                .iter()
                .map(|c| (c.key(), c.law, c.fs.to_bits()))
                .collect();
            assert_eq!(got, expected, "{threads} thread(s)");
            let bonded = expected.iter().filter(|c| c.1 == Law::ContactBond).count();
            assert_eq!(merged.contact_bonds.len(), bonded);
        }
    }
}
