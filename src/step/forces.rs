//! The force stage: every pair's law evaluated independently (in parallel) into its own
//! output slot, with per-chunk sums of the scalars (dissipation, strain energy, events).
//! Chunks have a fixed size, so the sums do not depend on the thread count.

use rayon::prelude::*;

use crate::laws::{self, Breakage, JointRule, PairForce, PairKinematics, SmoothJointProps};
use crate::state::{BondSet, ContactSet, LawState, ParticleSet, WallContact, WallSet};

pub const CHUNK: usize = 2048;

/// What a pair contributes to its two particles.
#[derive(Clone, Copy, Debug, Default)]
pub struct PairOut {
    pub f: [f64; 2],
    pub mi: f64,
    pub mj: f64,
}

#[derive(Clone, Copy, Debug, Default)]
pub struct ChunkSums {
    pub dissipated: f64,
    pub strain: f64,
    pub events: u32,
    pub touching: u32,
}

impl ChunkSums {
    fn add(mut self, o: ChunkSums) -> Self {
        self.dissipated += o.dissipated;
        self.strain += o.strain;
        self.events += o.events;
        self.touching += o.touching;
        self
    }
}

pub fn sum_in_order(parts: Vec<ChunkSums>) -> ChunkSums {
    parts.into_iter().fold(ChunkSums::default(), ChunkSums::add)
}

pub struct ContactInputs<'a> {
    pub p: &'a ParticleSet,
    pub dt: f64,
    pub joints: &'a [SmoothJointProps],
    pub rules: &'a [JointRule],
    pub energy: bool,
}

/// Ball–ball contacts. A pair that starts to touch gets its law from the joint rules
/// (first that applies) or the linear model; a pair that stops touching forgets its state.
pub fn contacts(
    cs: &mut ContactSet,
    out: &mut Vec<PairOut>,
    events: &mut Vec<Breakage>,
    inp: &ContactInputs,
) -> ChunkSums {
    out.resize(cs.len(), PairOut::default());
    events.resize(cs.len(), Breakage::None);
    let parts: Vec<ChunkSums> = cs
        .contacts
        .par_chunks_mut(CHUNK)
        .zip(out.par_chunks_mut(CHUNK))
        .zip(events.par_chunks_mut(CHUNK))
        .map(|((cc, oo), ee)| {
            let mut sums = ChunkSums::default();
            for ((c, o), e) in cc.iter_mut().zip(oo.iter_mut()).zip(ee.iter_mut()) {
                *e = Breakage::None;
                let (i, j) = (c.i as usize, c.j as usize);
                let p = inp.p;
                let (pi, pj) = (p.pos[i], p.pos[j]);
                let (ri, rj) = (p.radius[i], p.radius[j]);
                let (dx, dy) = (pj[0] - pi[0], pj[1] - pi[1]);
                let reach = ri + rj;
                let apart = dx * dx + dy * dy >= reach * reach;
                if apart && !c.law.is_persistent() {
                    c.law = LawState::Open;
                    *o = PairOut::default();
                    continue;
                }
                let k = PairKinematics::new(
                    pi, pj, ri, rj, p.vel[i], p.vel[j], p.omega[i], p.omega[j], inp.dt,
                );
                if matches!(c.law, LawState::Open) {
                    c.law = new_law(inp.rules, p, i, j, &k);
                }
                let r = match &mut c.law {
                    LawState::Linear { fs } => {
                        let r = laws::linear::force(c.kn, c.ks, c.friction, &k, fs);
                        if inp.energy {
                            sums.strain += laws::linear::strain_energy(c.kn, c.ks, k.overlap, *fs);
                        }
                        r
                    }
                    LawState::SmoothJoint(s) => {
                        let props = &inp.joints[s.joint as usize];
                        let r = laws::smooth_joint::force(props, ri, rj, &k, s);
                        if inp.energy {
                            sums.strain += laws::smooth_joint::strain_energy(props, ri, rj, s);
                        }
                        r
                    }
                    LawState::ContactBond(s) => {
                        let r = laws::contact_bond::force(c.kn, c.ks, &k, s);
                        if r.event != Breakage::None {
                            // The bond is gone; the contact carries on as a frictional one
                            // from the next step (or opens if the disks are apart).
                            c.law = if apart {
                                LawState::Open
                            } else {
                                LawState::Linear {
                                    fs: s.fs.clamp(
                                        -c.friction * c.kn * k.overlap,
                                        c.friction * c.kn * k.overlap,
                                    ),
                                }
                            };
                        } else if inp.energy {
                            sums.strain +=
                                0.5 * (c.kn * k.overlap).powi(2) / c.kn + 0.5 * s.fs * s.fs / c.ks;
                        }
                        r
                    }
                    LawState::Open => PairForce::default(),
                };
                sums.touching += 1;
                sums.dissipated += r.dissipated;
                if r.event != Breakage::None {
                    *e = r.event;
                    sums.events += 1;
                }
                *o = PairOut {
                    f: r.f,
                    mi: r.mi,
                    mj: r.mj,
                };
            }
            sums
        })
        .collect();
    sum_in_order(parts)
}

fn new_law(
    rules: &[JointRule],
    p: &ParticleSet,
    i: usize,
    j: usize,
    k: &PairKinematics,
) -> LawState {
    if !rules.is_empty() {
        let pi = p.pos[i];
        let c = [pi[0] + k.n[0] * k.arm_i, pi[1] + k.n[1] * k.arm_i];
        for rule in rules {
            if let Some(s) = rule.assign(pi, p.pos[j], p.group[i], p.group[j], c) {
                return LawState::SmoothJoint(s);
            }
        }
    }
    LawState::Linear { fs: 0.0 }
}

/// Parallel bonds.
pub fn bonds(
    bs: &mut BondSet,
    out: &mut Vec<PairOut>,
    events: &mut Vec<Breakage>,
    p: &ParticleSet,
    dt: f64,
    energy: bool,
) -> ChunkSums {
    out.resize(bs.len(), PairOut::default());
    events.resize(bs.len(), Breakage::None);
    let parts: Vec<ChunkSums> = bs
        .bonds
        .par_chunks_mut(CHUNK)
        .zip(out.par_chunks_mut(CHUNK))
        .zip(events.par_chunks_mut(CHUNK))
        .map(|((bb, oo), ee)| {
            let mut sums = ChunkSums::default();
            for ((b, o), e) in bb.iter_mut().zip(oo.iter_mut()).zip(ee.iter_mut()) {
                *e = Breakage::None;
                if b.broken {
                    *o = PairOut::default();
                    continue;
                }
                let (i, j) = (b.i as usize, b.j as usize);
                let k = PairKinematics::new(
                    p.pos[i],
                    p.pos[j],
                    p.radius[i],
                    p.radius[j],
                    p.vel[i],
                    p.vel[j],
                    p.omega[i],
                    p.omega[j],
                    dt,
                );
                let r = laws::parallel_bond::force(b, &k);
                if r.event != Breakage::None {
                    *e = r.event;
                    sums.events += 1;
                } else if energy {
                    sums.strain += laws::parallel_bond::strain_energy(b);
                }
                *o = PairOut {
                    f: r.f,
                    mi: r.mi,
                    mj: r.mj,
                };
            }
            sums
        })
        .collect();
    sum_in_order(parts)
}

/// Geometry of a ball against one wall segment, honouring one-sidedness and giving a
/// shared vertex of a polyline to exactly one of its two segments.
#[inline]
pub fn wall_geometry(
    wall: &crate::state::Wall,
    s: usize,
    c: [f64; 2],
    r: f64,
) -> Option<([f64; 2], f64)> {
    let a = wall.vertices[s];
    let b = wall.vertices[s + 1];
    let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
    let len2 = ex * ex + ey * ey;
    if len2 == 0.0 {
        return None;
    }
    let rel = [c[0] - a[0], c[1] - a[1]];
    if !wall.two_sided {
        // Left normal (−e_y, e_x): only balls whose centre is on that side are pushed.
        if -ey * rel[0] + ex * rel[1] < 0.0 {
            return None;
        }
    }
    let t = (rel[0] * ex + rel[1] * ey) / len2;
    let last = s + 2 == wall.vertices.len();
    if t >= 1.0 && !last {
        return None; // the next segment's start vertex owns this point
    }
    if t <= 0.0 && s > 0 {
        // The start vertex counts only when the ball is past the previous segment's end
        // too (it sits in the vertex's own region, outside both segments).
        let pa = wall.vertices[s - 1];
        let (px, py) = (a[0] - pa[0], a[1] - pa[1]);
        let tp = ((c[0] - pa[0]) * px + (c[1] - pa[1]) * py) / (px * px + py * py).max(1e-300);
        if tp < 1.0 {
            return None;
        }
    }
    let t = t.clamp(0.0, 1.0);
    let q = [a[0] + t * ex, a[1] + t * ey];
    let d = [c[0] - q[0], c[1] - q[1]];
    let dist = (d[0] * d[0] + d[1] * d[1]).sqrt();
    if dist >= r {
        return None;
    }
    let n = if dist > 0.0 {
        [d[0] / dist, d[1] / dist]
    } else {
        let l = len2.sqrt();
        [-ey / l, ex / l]
    };
    Some((n, r - dist))
}

/// Ball–wall contacts, in list order (they are few; a fixed order keeps sums exact).
/// Adds the forces to `ext_f`/`ext_m` and the reactions to the walls.
#[allow(clippy::too_many_arguments)]
pub fn walls(
    wcs: &mut [WallContact],
    walls: &mut WallSet,
    p: &ParticleSet,
    dt: f64,
    ext_f: &mut [[f64; 2]],
    ext_m: &mut [f64],
    energy: bool,
) -> ChunkSums {
    for w in &mut walls.walls {
        w.force = [0.0; 2];
        w.active_contacts = 0;
    }
    let mut sums = ChunkSums::default();
    for wc in wcs.iter_mut() {
        let b = wc.ball as usize;
        let wall = &walls.walls[wc.wall as usize];
        let r = p.radius[b];
        let Some((n, overlap)) = wall_geometry(wall, wc.segment as usize, p.pos[b], r) else {
            wc.touching = false;
            wc.fs = 0.0;
            continue;
        };
        let m = &p.materials[p.material[b] as usize];
        let kn = laws::linear::series(m.kn, wall.kn);
        let ks = laws::linear::series(m.ks, wall.ks);
        let mu = m.friction.min(wall.friction);
        let t = [-n[1], n[0]];
        let arm = r - 0.5 * overlap;
        let v = p.vel[b];
        let w = p.omega[b];
        // The wall is "particle i" (no rotation), the ball is j; the contact point sits
        // arm behind the ball's centre along n, so ω × (−arm n) = −ω arm t.
        let du = [
            (v[0] - w * arm * t[0] - wall.velocity[0]) * dt,
            (v[1] - w * arm * t[1] - wall.velocity[1]) * dt,
        ];
        let k = PairKinematics {
            n,
            t,
            dist: r - overlap,
            overlap,
            arm_i: 0.0,
            arm_j: arm,
            du,
            dtheta: 0.0,
        };
        let res = laws::linear::force(kn, ks, mu, &k, &mut wc.fs);
        wc.touching = true;
        ext_f[b][0] += res.f[0];
        ext_f[b][1] += res.f[1];
        ext_m[b] += res.mj;
        let wall = &mut walls.walls[wc.wall as usize];
        wall.force[0] -= res.f[0];
        wall.force[1] -= res.f[1];
        wall.active_contacts += 1;
        sums.dissipated += res.dissipated;
        sums.touching += 1;
        if energy {
            sums.strain += laws::linear::strain_energy(kn, ks, overlap, wc.fs);
        }
    }
    sums
}
