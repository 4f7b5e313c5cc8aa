//! Bonds, contacts and smooth joints as lines, one cell each, with two points of their
//! own so every file stands alone. Forces are those on particle j (the pair's second) from
//! the last step: normal components positive in compression, shear components along the
//! normal turned by +90° (the laws' convention, `laws::PairKinematics`).

use crate::laws::PairKinematics;
use crate::state::contacts::SmoothJointState;
use crate::state::{Contact, Law, ParticleSet};

use super::Frame;
use super::polydata::{Array, Cells, PolyData};

/// `state` of a contact or smooth joint.
const STICKING: i32 = 0;
const SLIDING: i32 = 1;
const BONDED: i32 = 2;
const UNLOADED: i32 = 3;

/// Relative slack on the Coulomb limit: a sliding contact's shear force is set to μF_n
/// exactly, up to rounding.
const AT_LIMIT: f64 = 1e-9;

/// Sliding, sticking or carrying nothing, from the normal force and its Coulomb limit.
fn slip_state(normal: f64, shear: f64, friction: f64) -> i32 {
    if normal <= 0.0 && shear == 0.0 {
        UNLOADED
    } else if shear.abs() >= friction * normal * (1.0 - AT_LIMIT) {
        SLIDING
    } else {
        STICKING
    }
}

/// The pair's geometry (normal from i to j, overlap, contact point), as the laws take it.
fn geometry(p: &ParticleSet, i: usize, j: usize) -> PairKinematics {
    PairKinematics::at_rest(p.pos[i], p.pos[j], p.radius[i], p.radius[j])
}

/// Normal and shear components of `f` on the frame of unit normal `n`.
fn split(f: [f64; 2], n: [f64; 2]) -> (f64, f64) {
    (f[0] * n[0] + f[1] * n[1], -f[0] * n[1] + f[1] * n[0])
}

/// Lines from centre i to centre j, and the pair's stable ids after the other arrays.
fn centre_lines(d: &mut PolyData, p: &ParticleSet, pairs: &[(usize, usize)]) {
    for &(i, j) in pairs {
        let k = d.points.len();
        d.points.push(p.pos[i]);
        d.points.push(p.pos[j]);
        d.lines.push(vec![k, k + 1]);
    }
    let ids =
        |end: fn(&(usize, usize)) -> usize| pairs.iter().map(|e| i64::from(p.id[end(e)])).collect();
    d.cell_data.push(Array::longs("id_i", ids(|e| e.0)));
    d.cell_data.push(Array::longs("id_j", ids(|e| e.1)));
}

/// The touching contacts with their force on j, in list order.
fn touching<'a>(f: &'a Frame) -> impl Iterator<Item = (&'a Contact, [f64; 2])> + 'a {
    let cs = &f.sim.contacts.contacts;
    f.forces
        .contact_index
        .iter()
        .zip(&f.forces.contacts)
        .map(move |(&k, &force)| (&cs[k], force))
}

/// Parallel bonds (kind 0), intact or broken in the last step and not yet removed, and
/// intact contact bonds (kind 1).
pub fn bonds(f: &Frame) -> PolyData {
    let p = &f.sim.particles;
    let mut pairs = Vec::new();
    let (mut kind, mut state) = (Vec::new(), Vec::new());
    let (mut normal, mut shear, mut moment, mut radius) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for b in &f.sim.bonds.bonds {
        pairs.push((b.i as usize, b.j as usize));
        kind.push(0);
        state.push(i32::from(b.broken));
        normal.push(b.fn_);
        shear.push(b.fs);
        moment.push(b.moment);
        radius.push(b.radius);
    }
    for (c, force) in touching(f).filter(|(c, _)| c.law == Law::ContactBond) {
        let (i, j) = (c.i as usize, c.j as usize);
        let (fn_, fs) = split(force, geometry(p, i, j).n);
        pairs.push((i, j));
        kind.push(1);
        state.push(0);
        normal.push(fn_);
        shear.push(fs);
        moment.push(0.0);
        radius.push(0.0);
    }
    let mut d = PolyData::new(Cells::Lines);
    // The normal force first: ParaView colours by the first scalar array.
    d.cell_data = vec![
        Array::scalars("normal_force_n", normal),
        Array::scalars("shear_force_n", shear),
        Array::scalars("moment_n_m", moment),
        Array::ints("kind", kind),
        Array::ints("state", state),
        Array::scalars("radius_m", radius),
    ];
    centre_lines(&mut d, p, &pairs);
    d.note = Some(
        "Shearbox bonds: kind 0 = parallel bond, 1 = contact bond; state 0 = intact, 1 = broken in the last step; forces on particle j, normal positive in compression".into(),
    );
    d
}

/// Every touching ball–ball contact, whatever its law, on its centre line.
pub fn contacts(f: &Frame) -> PolyData {
    let p = &f.sim.particles;
    let cs = &f.sim.contacts;
    let mut pairs = Vec::new();
    let (mut law, mut state) = (Vec::new(), Vec::new());
    let (mut normal, mut shear, mut overlap, mut vector) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for (c, force) in touching(f) {
        let (i, j) = (c.i as usize, c.j as usize);
        let k = geometry(p, i, j);
        let (fn_, fs) = split(force, k.n);
        pairs.push((i, j));
        law.push(c.law as i32);
        state.push(match (c.law, cs.smooth_joint(c)) {
            (Law::ContactBond, _) => BONDED,
            (Law::SmoothJoint, Some(s)) => joint_state(f, s, force),
            (Law::SmoothJoint, None) => UNLOADED,
            _ => slip_state(fn_, fs, cs.props(c).friction),
        });
        normal.push(fn_);
        shear.push(fs);
        overlap.push(k.overlap);
        vector.push(force);
    }
    let mut d = PolyData::new(Cells::Lines);
    d.cell_data = vec![
        Array::scalars("normal_force_n", normal),
        Array::scalars("shear_force_n", shear),
        Array::vectors("force_n", &vector),
        Array::ints("law", law),
        Array::ints("state", state),
        Array::scalars("overlap_m", overlap),
    ];
    centre_lines(&mut d, p, &pairs);
    d.note = Some(format!(
        "Shearbox contacts: law {} = linear, {} = smooth joint, {} = contact bond, {} = linear with rolling resistance; state {STICKING} = sticking, {SLIDING} = sliding, {BONDED} = bonded, {UNLOADED} = no force; forces on particle j along the centre line (compression positive) and across it",
        Law::Linear as i32,
        Law::SmoothJoint as i32,
        Law::ContactBond as i32,
        Law::Rolling as i32
    ));
    d
}

/// A smooth joint's slip state, on its own plane and friction.
fn joint_state(f: &Frame, s: &SmoothJointState, force: [f64; 2]) -> i32 {
    let friction = f
        .sim
        .config
        .joints
        .get(usize::from(s.joint))
        .map_or(0.0, |j| j.friction);
    let (fn_, fs) = split(force, s.normal);
    slip_state(fn_, fs, friction)
}

/// Smooth-joint contacts, each a segment along its joint plane through the contact point,
/// as wide as the joint's cross-section 2R̄ (docs/model.md, "Smooth joint"), as the
/// model frames draw them.
pub fn joints(f: &Frame) -> PolyData {
    let p = &f.sim.particles;
    let mut d = PolyData::new(Cells::Lines);
    let (mut joint, mut state, mut ids_i, mut ids_j) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let (mut normal, mut shear, mut un, mut formation, mut plane_normal) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for (c, force) in touching(f).filter(|(c, _)| c.law == Law::SmoothJoint) {
        let Some(s) = f.sim.contacts.smooth_joint(c) else {
            continue;
        };
        let (i, j) = (c.i as usize, c.j as usize);
        let centre = geometry(p, i, j).contact_point(p.pos[i]);
        let lambda =
            (f.sim.config.joints.get(usize::from(s.joint))).map_or(1.0, |j| j.radius_multiplier);
        let ends = crate::laws::smooth_joint::plane_segment(
            centre,
            p.radius[i],
            p.radius[j],
            s.normal,
            lambda,
        );
        let k = d.points.len();
        d.points.extend(ends);
        d.lines.push(vec![k, k + 1]);
        let (fn_, fs) = split(force, s.normal);
        joint.push(i32::from(s.joint));
        state.push(joint_state(f, s, force));
        normal.push(fn_);
        shear.push(fs);
        un.push(s.un);
        formation.push(s.formation);
        plane_normal.push(s.normal);
        ids_i.push(i64::from(p.id[i]));
        ids_j.push(i64::from(p.id[j]));
    }
    d.cell_data = vec![
        Array::scalars("normal_force_n", normal),
        Array::scalars("shear_force_n", shear),
        Array::vectors("joint_normal", &plane_normal),
        Array::ints("state", state),
        Array::ints("joint", joint),
        Array::scalars("normal_overlap_m", un),
        Array::scalars("formation", formation),
        Array::longs("id_i", ids_i),
        Array::longs("id_j", ids_j),
    ];
    d.note = Some(format!(
        "Shearbox smooth joints: forces on particle j along joint_normal (compression positive) and along the joint plane; state {STICKING} = sticking, {SLIDING} = sliding, {UNLOADED} = no force; formation 0 to 1 is the start-up fade of the normal stiffness"
    ));
    d
}
