//! The force stage: every pair's law evaluated independently (in parallel) into its own
//! output slot, with per-chunk sums of the scalars (dissipation, strain energy, events).
//! Chunks have a fixed size, so the sums do not depend on the thread count.

use crate::laws::{self, Breakage, JointRule, PairKinematics, SmoothJointProps};
use crate::state::contacts::{RollingState, SideEntry};
use crate::state::{
    BondSet, Contact, ContactSet, Law, PairProps, ParallelBond, ParticleSet, WallContact, WallSet,
};

/// What a pair contributes to its two particles.
#[derive(Clone, Copy, Debug, Default)]
pub struct PairOut {
    pub f: [f64; 2],
    pub mi: f64,
    pub mj: f64,
}

#[derive(Clone, Debug, Default)]
pub struct ChunkSums {
    pub dissipated: f64,
    pub strain: f64,
    /// Smooth joints' formation fade: energy let in, less what contacts ended at their
    /// hold gap took with them (`EnergyLedger::joint_formation`).
    pub joint_formation: f64,
    pub touching: u32,
    /// Pairs (by index in their list) that broke in this step.
    pub events: Vec<(u32, Breakage)>,
    /// Open contacts that started to touch and that a joint rule makes smooth joints.
    pub new_joints: Vec<u32>,
    /// Touching contacts whose materials have a rolling friction, to be made rolling ones.
    pub new_rolling: Vec<u32>,
}

impl ChunkSums {
    fn add(mut self, mut o: ChunkSums) -> Self {
        self.dissipated += o.dissipated;
        self.strain += o.strain;
        self.joint_formation += o.joint_formation;
        self.touching += o.touching;
        self.events.append(&mut o.events);
        self.new_joints.append(&mut o.new_joints);
        self.new_rolling.append(&mut o.new_rolling);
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

/// The four arrays a pair's kinematics reads, cut to one length: a pair's two indices are
/// checked once against it, and the compiler drops the eight checks of the loads that
/// follow (a fifth of the contact loop's instructions, by callgrind).
#[derive(Clone, Copy)]
struct Motion<'a> {
    pos: &'a [[f64; 2]],
    vel: &'a [[f64; 2]],
    omega: &'a [f64],
    radius: &'a [f64],
}

impl<'a> Motion<'a> {
    #[inline(always)]
    fn of(p: &'a ParticleSet) -> Self {
        let n = p.pos.len();
        Motion {
            pos: &p.pos[..n],
            vel: &p.vel[..n],
            omega: &p.omega[..n],
            radius: &p.radius[..n],
        }
    }

    /// `i` and `j` checked against the common length, once.
    #[inline(always)]
    fn check(&self, i: usize, j: usize) {
        let n = self.pos.len();
        assert!(
            i < n && j < n,
            "pair ({i}, {j}) names a particle past the {n} there are"
        );
    }

    /// The checked pair's squared centre distance and the sum of its radii.
    #[inline(always)]
    fn distance2_and_reach(&self, i: usize, j: usize) -> (f64, f64) {
        let (pi, pj) = (self.pos[i], self.pos[j]);
        let (dx, dy) = (pj[0] - pi[0], pj[1] - pi[1]);
        (dx * dx + dy * dy, self.radius[i] + self.radius[j])
    }

    /// Whether the checked pair's circles are apart by at least `gap`.
    #[inline(always)]
    fn apart_by(&self, i: usize, j: usize, gap: f64) -> bool {
        let (d2, reach) = self.distance2_and_reach(i, j);
        let reach = reach + gap;
        d2 >= reach * reach
    }

    /// `apart_by` with no gap, for the hot loop: adding a zero gap would change the reach
    /// only from −0 to +0, which squares the same, and costs the loop 3% of its
    /// instructions (callgrind).
    #[inline(always)]
    fn apart(&self, i: usize, j: usize) -> bool {
        let (d2, reach) = self.distance2_and_reach(i, j);
        d2 >= reach * reach
    }

    /// The checked pair's geometry and relative motion over a step `dt`.
    #[inline(always)]
    fn kinematics(&self, i: usize, j: usize, dt: f64) -> PairKinematics {
        PairKinematics::new(
            self.pos[i],
            self.pos[j],
            self.radius[i],
            self.radius[j],
            self.vel[i],
            self.vel[j],
            self.omega[i],
            self.omega[j],
            dt,
        )
    }
}

/// Ball–ball contacts under the linear law, the hot loop. Smooth joints and contact
/// bonds are left to `side_laws`; pairs that start to touch and that a joint rule claims
/// are handed to it too.
pub fn contacts(cs: &mut ContactSet, out: &mut Vec<PairOut>, inp: &ContactInputs) -> ChunkSums {
    out.resize(cs.len(), PairOut::default());
    let ContactSet {
        contacts,
        pair_props,
        rolling: table,
        rolling_sorted,
        ..
    } = cs;
    let props = &*pair_props;
    let chunk = super::parallel::chunk();
    let chunks = contacts.len().div_ceil(chunk);
    // With rolling resistance, the ordered rolling entries cut where the chunks of contacts
    // are cut: each chunk evaluates its own rolling contacts and owns their entries.
    let mut runs: Vec<Option<Rolling>> = Vec::with_capacity(chunks);
    if props.iter().any(|pp| pp.rolling_friction > 0.0) {
        let sorted = (*rolling_sorted as usize).min(table.len());
        let mut rest = &mut table[..sorted];
        let mut base = 0;
        for ci in 0..chunks {
            let end = ((ci + 1) * chunk) as u32;
            let n = rest.partition_point(|e| e.contact < end);
            let (run, tail) = std::mem::take(&mut rest).split_at_mut(n);
            runs.push(Some(Rolling {
                entries: run,
                base,
                sorted,
            }));
            base += n;
            rest = tail;
        }
    } else {
        runs.resize_with(chunks, || None);
    }
    // The closure's argument is spelled out so its slices' lifetimes stay its own.
    #[allow(clippy::type_complexity)]
    let work =
        |(ci, ((cc, oo), rr)): (usize, ((&mut [Contact], &mut [PairOut]), Option<Rolling>))| {
            contact_chunk(ci, cc, oo, props, rr, inp)
        };
    sum_in_order(super::parallel::map_pair_chunks_with(
        contacts, out, runs, work,
    ))
}

/// A chunk's rolling entries: `entries` is the table's `base..base + entries.len()`, the
/// ordered entries (`ContactSet::rolling_sorted`) whose contacts lie in the chunk. A
/// contact whose slot is `sorted` or more is left to the sequential pass (`side_laws`).
pub struct Rolling<'a> {
    entries: &'a mut [SideEntry<RollingState>],
    base: usize,
    sorted: usize,
}

impl Rolling<'_> {
    /// For the loop of a model without rolling resistance, which never looks.
    fn none() -> Self {
        Rolling {
            entries: &mut [],
            base: 0,
            sorted: 0,
        }
    }
}

super::simd::hot_loop! {
/// Chunk `ci` of the contact list and its output slots; with `rolling` (some materials
/// have a rolling friction: the chunk's run of rolling entries) its rolling contacts are
/// evaluated here and pairs that start to touch are made rolling ones (`side_laws`).
/// Chosen once a chunk: the loop of a model without rolling resistance, every model of
/// the study, does not test each pair for it.
fn contact_chunk(
    ci: usize,
    cc: &mut [Contact],
    oo: &mut [PairOut],
    props: &[PairProps],
    rolling: Option<Rolling>,
    inp: &ContactInputs,
) -> ChunkSums {
    match rolling {
        Some(r) => contact_loop::<true>(ci, cc, oo, props, r, inp),
        None => contact_loop::<false>(ci, cc, oo, props, Rolling::none(), inp),
    }
}
}

/// The contact loop, with the test for rolling pairs compiled in or out.
#[inline(always)]
fn contact_loop<const ROLLING: bool>(
    ci: usize,
    cc: &mut [Contact],
    oo: &mut [PairOut],
    props: &[PairProps],
    rolling: Rolling,
    inp: &ContactInputs,
) -> ChunkSums {
    let p = inp.p;
    let motion = Motion::of(p);
    let chunk = super::parallel::chunk();
    let mut sums = ChunkSums::default();
    // The chunk's scalar sums in registers: as fields of `sums` (which holds vectors, so
    // lives in memory) every pair's additions went through a store and a reload, one
    // dependent chain through the whole loop.
    let (mut dissipated, mut strain, mut touching) = (0.0, 0.0, 0u32);
    for (k, (c, o)) in cc.iter_mut().zip(oo.iter_mut()).enumerate() {
        *o = PairOut::default();
        let (i, j) = (c.i as usize, c.j as usize);
        motion.check(i, j);
        match c.law {
            Law::SmoothJoint | Law::ContactBond => continue,
            Law::Rolling => {
                let slot = c.slot as usize;
                if !ROLLING || slot >= rolling.sorted {
                    continue;
                }
                // An ordered entry is in this chunk's run: an index outside it, or an
                // entry naming another contact, is a table out of order, and stops the
                // run here rather than move the wrong moment.
                let e = &mut rolling.entries[slot.wrapping_sub(rolling.base)];
                assert_eq!(
                    e.contact as usize,
                    ci * chunk + k,
                    "rolling table out of contact order"
                );
                let Some(r) = rolling_contact(c, &mut e.alive, &mut e.state, props, inp, &motion)
                else {
                    continue;
                };
                strain += r.strain;
                touching += 1;
                dissipated += r.dissipated;
                *o = r.out;
                continue;
            }
            Law::Open | Law::Linear => {}
        }
        if motion.apart(i, j) {
            if c.law != Law::Open {
                c.law = Law::Open;
                c.fs = 0.0;
            }
            continue;
        }
        let kin = motion.kinematics(i, j, inp.dt);
        if c.law == Law::Open {
            if !inp.rules.is_empty() && claims(inp.rules, p, i, j, &kin).is_some() {
                sums.new_joints.push((ci * chunk + k) as u32);
                continue;
            }
            c.law = Law::Linear;
            c.fs = 0.0;
        }
        let pp = &props[c.class as usize];
        if ROLLING && pp.rolling_friction > 0.0 {
            // Its shear force stays in `c.fs` (`side_laws`).
            sums.new_rolling.push((ci * chunk + k) as u32);
            continue;
        }
        let r = laws::linear::force(pp.kn, pp.ks, pp.friction, &kin, &mut c.fs);
        if inp.energy {
            strain += laws::linear::strain_energy(pp.kn, pp.ks, kin.overlap, c.fs);
        }
        touching += 1;
        dissipated += r.dissipated;
        *o = PairOut {
            f: r.f,
            mi: r.mi,
            mj: r.mj,
        };
    }
    sums.dissipated = dissipated;
    sums.strain = strain;
    sums.touching = touching;
    sums
}

/// What a touching rolling contact gives in a step.
struct RollingOut {
    out: PairOut,
    /// Its springs' energy (0 unless the ledger is kept).
    strain: f64,
    dissipated: f64,
}

/// One rolling contact's step, wherever its entry is: `None` when the disks have parted
/// (the entry then dies and the contact opens), else its force, with the shear force and
/// the moment updated in place.
#[inline(always)]
fn rolling_contact(
    c: &mut Contact,
    alive: &mut bool,
    state: &mut RollingState,
    props: &[PairProps],
    inp: &ContactInputs,
    motion: &Motion,
) -> Option<RollingOut> {
    let p = inp.p;
    let (i, j) = (c.i as usize, c.j as usize);
    motion.check(i, j);
    if motion.apart(i, j) {
        *alive = false;
        c.law = Law::Open;
        c.fs = 0.0;
        return None;
    }
    let kin = motion.kinematics(i, j, inp.dt);
    let pp = &props[c.class as usize];
    let (ri, rj) = (p.radius[i], p.radius[j]);
    let r = laws::rolling::force(
        pp.kn,
        pp.ks,
        pp.friction,
        pp.rolling_friction,
        ri,
        rj,
        &kin,
        &mut c.fs,
        &mut state.moment,
    );
    let strain = if inp.energy {
        laws::rolling::strain_energy(pp.kn, pp.ks, ri, rj, kin.overlap, c.fs, state.moment)
    } else {
        0.0
    };
    Some(RollingOut {
        out: PairOut {
            f: r.f,
            mi: r.mi,
            mj: r.mj,
        },
        strain,
        dissipated: r.dissipated,
    })
}

/// The smooth-joint state the first applicable rule gives a pair that starts to touch.
fn claims(
    rules: &[JointRule],
    p: &ParticleSet,
    i: usize,
    j: usize,
    k: &PairKinematics,
) -> Option<crate::state::contacts::SmoothJointState> {
    let pi = p.pos[i];
    let c = [pi[0] + k.n[0] * k.arm_i, pi[1] + k.n[1] * k.arm_i];
    rules
        .iter()
        .find_map(|r| r.assign(pi, p.pos[j], p.group[i], p.group[j], c))
}

/// Smooth joints, contact bonds and the rolling contacts formed since the last rebuild,
/// from their side tables, in table order. The first are few (the contacts across one
/// joint), contact-bonded samples are a model chosen for what it shows, not for speed, and
/// new rolling contacts are few between two rebuilds: a sequential pass keeps these simple
/// and exact. The other rolling contacts ran inside the contact loop.
pub fn side_laws(
    cs: &mut ContactSet,
    out: &mut [PairOut],
    new_joints: &[u32],
    new_rolling: &[u32],
    inp: &ContactInputs,
) -> ChunkSums {
    let p = inp.p;
    let motion = Motion::of(p);
    let mut sums = ChunkSums::default();
    for &c in new_rolling {
        let ct = &mut cs.contacts[c as usize];
        cs.rolling.push(SideEntry {
            key: ct.key(),
            contact: c,
            alive: true,
            state: crate::state::contacts::RollingState { moment: 0.0 },
        });
        ct.law = Law::Rolling;
        ct.slot = (cs.rolling.len() - 1) as u32;
    }
    // The ordered entries ran in the contact loop; these began to touch since the last
    // rebuild (this step's too).
    let sorted = (cs.rolling_sorted as usize).min(cs.rolling.len());
    for e in cs.rolling[sorted..].iter_mut().filter(|e| e.alive) {
        let ct = &mut cs.contacts[e.contact as usize];
        let Some(r) = rolling_contact(ct, &mut e.alive, &mut e.state, &cs.pair_props, inp, &motion)
        else {
            continue;
        };
        sums.strain += r.strain;
        sums.touching += 1;
        sums.dissipated += r.dissipated;
        out[e.contact as usize] = r.out;
    }
    for &c in new_joints {
        let ct = &mut cs.contacts[c as usize];
        let (i, j) = (ct.i as usize, ct.j as usize);
        motion.check(i, j);
        let kin = motion.kinematics(i, j, inp.dt);
        if let Some(state) = claims(inp.rules, p, i, j, &kin) {
            cs.smooth_joints.push(SideEntry {
                key: ct.key(),
                contact: c,
                alive: true,
                state,
            });
            ct.law = Law::SmoothJoint;
            ct.fs = 0.0;
            ct.slot = (cs.smooth_joints.len() - 1) as u32;
        }
    }
    for e in cs.smooth_joints.iter_mut().filter(|e| e.alive) {
        let ct = &mut cs.contacts[e.contact as usize];
        let (i, j) = (ct.i as usize, ct.j as usize);
        motion.check(i, j);
        let hold = if e.state.geometric {
            laws::smooth_joint::HOLD_GAP * p.radius[i].min(p.radius[j])
        } else {
            0.0
        };
        if motion.apart_by(i, j, hold) {
            if inp.energy {
                // Shaped faces part at the hold gap still interpenetrating (U_n > 0): the
                // springs' energy leaves with the contact: their energy where the disks are
                // now, plus half a step of the power their force would have had now (a
                // living contact's pair holds that in the ledger's kinetic energy,
                // ½m·v₋·v₊, and this one's does not: without it the booking is off by
                // O(dt)); the slip of the step that brought them here is friction as ever.
                let props = &inp.joints[e.state.joint as usize];
                let (ri, rj) = (p.radius[i], p.radius[j]);
                let kin = motion.kinematics(i, j, inp.dt);
                let mut now = e.state;
                let r = laws::smooth_joint::force(props, ri, rj, &kin, &mut now);
                let power = r.f[0] * (p.vel[j][0] - p.vel[i][0])
                    + r.f[1] * (p.vel[j][1] - p.vel[i][1])
                    + r.mi * p.omega[i]
                    + r.mj * p.omega[j];
                sums.dissipated += r.dissipated;
                sums.joint_formation -=
                    laws::smooth_joint::strain_energy(props, ri, rj, &now) + 0.5 * inp.dt * power;
            }
            e.alive = false;
            ct.law = Law::Open;
            ct.fs = 0.0;
            continue;
        }
        let props = &inp.joints[e.state.joint as usize];
        let kin = if props.spin {
            motion.kinematics(i, j, inp.dt)
        } else {
            PairKinematics::new(
                p.pos[i],
                p.pos[j],
                p.radius[i],
                p.radius[j],
                p.vel[i],
                p.vel[j],
                0.0,
                0.0,
                inp.dt,
            )
        };
        let (ri, rj) = (p.radius[i], p.radius[j]);
        // The state before the step, for the ledger's booking of a fade still under way.
        let before = (inp.energy && e.state.formation < 1.0).then_some(e.state);
        laws::smooth_joint::advance_formation(
            props,
            ri,
            rj,
            p.mass[i],
            p.mass[j],
            inp.dt,
            &mut e.state,
        );
        let mut r = laws::smooth_joint::force(props, ri, rj, &kin, &mut e.state);
        if !props.spin {
            r.mi = 0.0;
            r.mj = 0.0;
        }
        if inp.energy {
            sums.strain += laws::smooth_joint::strain_energy(props, ri, rj, &e.state);
        }
        if let Some(before) = before {
            let k = props.kn_per_area * props.area(ri, rj);
            sums.joint_formation += laws::smooth_joint::formation_energy(k, &before, &e.state);
        }
        sums.touching += 1;
        sums.dissipated += r.dissipated;
        out[e.contact as usize] = PairOut {
            f: r.f,
            mi: r.mi,
            mj: r.mj,
        };
    }
    for e in cs.contact_bonds.iter_mut().filter(|e| e.alive) {
        let ct = &mut cs.contacts[e.contact as usize];
        let (i, j) = (ct.i as usize, ct.j as usize);
        motion.check(i, j);
        let kin = motion.kinematics(i, j, inp.dt);
        let pp = cs.pair_props[ct.class as usize];
        let r = laws::contact_bond::force(pp.kn, pp.ks, &kin, &mut e.state);
        if r.event != Breakage::None {
            // The bond is gone; the contact carries on as a frictional one from the next
            // step, or opens if the disks are apart.
            e.alive = false;
            sums.events.push((e.contact, r.event));
            if kin.overlap > 0.0 {
                let limit = pp.friction * pp.kn * kin.overlap;
                ct.law = Law::Linear;
                ct.fs = e.state.fs.clamp(-limit, limit);
            } else {
                ct.law = Law::Open;
                ct.fs = 0.0;
            }
            continue;
        }
        if inp.energy {
            sums.strain +=
                0.5 * (pp.kn * kin.overlap).powi(2) / pp.kn + 0.5 * e.state.fs.powi(2) / pp.ks;
        }
        sums.touching += 1;
        out[e.contact as usize] = PairOut {
            f: r.f,
            mi: r.mi,
            mj: r.mj,
        };
    }
    sums
}

/// Parallel bonds.
pub fn bonds(
    bs: &mut BondSet,
    out: &mut Vec<PairOut>,
    p: &ParticleSet,
    dt: f64,
    energy: bool,
) -> ChunkSums {
    out.resize(bs.len(), PairOut::default());
    let work = |(c, (bb, oo)): (usize, (&mut [ParallelBond], &mut [PairOut]))| {
        bond_chunk(c, bb, oo, p, dt, energy)
    };
    let parts = super::parallel::map_pair_chunks(&mut bs.bonds, out, work);
    sum_in_order(parts)
}

super::simd::hot_loop! {
/// Chunk `c` of the bond list and its output slots.
fn bond_chunk(
    c: usize,
    bb: &mut [ParallelBond],
    oo: &mut [PairOut],
    p: &ParticleSet,
    dt: f64,
    energy: bool,
) -> ChunkSums {
    let chunk = super::parallel::chunk();
    let motion = Motion::of(p);
    let mut sums = ChunkSums::default();
    let mut strain = 0.0;
    for (k, (b, o)) in bb.iter_mut().zip(oo.iter_mut()).enumerate() {
        *o = PairOut::default();
        if b.broken {
            continue;
        }
        let (i, j) = (b.i as usize, b.j as usize);
        motion.check(i, j);
        let kin = motion.kinematics(i, j, dt);
        let r = laws::parallel_bond::force(b, &kin);
        if r.event != Breakage::None {
            sums.dissipated += r.dissipated;
            sums.events.push(((c * chunk + k) as u32, r.event));
        } else if energy {
            strain += laws::parallel_bond::strain_energy(b);
        }
        *o = PairOut {
            f: r.f,
            mi: r.mi,
            mj: r.mj,
        };
    }
    sums.strain = strain;
    sums
}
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
    wall_out: &mut Vec<[f64; 2]>,
    energy: bool,
) -> ChunkSums {
    wall_out.clear();
    wall_out.resize(wcs.len(), [0.0; 2]);
    for w in &mut walls.walls {
        w.force = [0.0; 2];
        w.active_contacts = 0;
    }
    let mut sums = ChunkSums::default();
    for (wc, fo) in wcs.iter_mut().zip(wall_out.iter_mut()) {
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
        *fo = res.f;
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
