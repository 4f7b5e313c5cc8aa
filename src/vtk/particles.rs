//! Particles as vertices at their centres. ParaView draws them as disks with a Glyph
//! filter (sphere, scale by `radius_m`, factor 2: the glyph's size is a diameter).

use crate::state::Law;

use super::Frame;
use super::polydata::{Array, Cells, PolyData};

pub fn particles(f: &Frame) -> PolyData {
    let p = &f.sim.particles;
    let n = p.len();
    // Cement that holds each particle: intact parallel bonds and contact bonds alike.
    let mut bonds = vec![0i32; n];
    let mut touching = vec![0i32; n];
    let parallel = f.sim.bonds.bonds.iter().filter(|b| !b.broken);
    for (i, j) in parallel.map(|b| (b.i, b.j)) {
        bonds[i as usize] += 1;
        bonds[j as usize] += 1;
    }
    for c in f
        .sim
        .contacts
        .contacts
        .iter()
        .filter(|c| c.law != Law::Open)
    {
        touching[c.i as usize] += 1;
        touching[c.j as usize] += 1;
        if c.law == Law::ContactBond {
            bonds[c.i as usize] += 1;
            bonds[c.j as usize] += 1;
        }
    }
    let mut d = PolyData::new(Cells::Verts);
    d.points.clone_from(&p.pos);
    d.point_data = vec![
        Array::scalars("radius_m", p.radius.clone()),
        Array::vectors("velocity_m_s", &p.vel),
        Array::scalars("spin_rad_s", p.omega.clone()),
        Array::ints("block", p.group.iter().map(|&g| i32::from(g)).collect()),
        Array::longs("id", p.id.iter().map(|&i| i64::from(i)).collect()),
        Array::ints("bond_count", bonds),
        Array::ints("contact_count", touching),
        Array::vectors("force_n", &p.force),
        Array::tensors("stress_pa", &f.forces.stress),
    ];
    d.note = Some(format!(
        "Shearbox particles: block {} = lower, {} = upper; stress_pa is each disk's stress from the forces of the last step, compression positive",
        crate::specimens::LOWER,
        crate::specimens::UPPER
    ));
    d
}
