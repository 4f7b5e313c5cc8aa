//! Cracks as vertices where and as they were recorded when their bond broke (`state::cracks`):
//! ParaView draws each as a line with a Glyph filter (line, oriented by `direction`, scaled
//! by `length_m`).

use crate::state::CrackKind;
use crate::state::cracks::BondKind;

use super::Frame;
use super::polydata::{Array, Cells, PolyData};

pub fn cracks(f: &Frame) -> PolyData {
    let log = &f.sim.cracks.cracks;
    let mut d = PolyData::new(Cells::Verts);
    d.points = log.iter().map(|c| c.position).collect();
    let direction: Vec<[f64; 2]> = log.iter().map(|c| [c.angle.cos(), c.angle.sin()]).collect();
    d.point_data = vec![
        Array::ints(
            "type",
            log.iter()
                .map(|c| match c.kind {
                    CrackKind::Tensile => 0,
                    CrackKind::Shear => 1,
                })
                .collect(),
        ),
        Array::ints(
            "bond_kind",
            log.iter()
                .map(|c| match c.bond {
                    BondKind::Parallel => 0,
                    BondKind::Contact => 1,
                })
                .collect(),
        ),
        Array::longs("step", log.iter().map(|c| c.step as i64).collect()),
        Array::scalars("time_s", log.iter().map(|c| c.time).collect()),
        Array::scalars("orientation_rad", log.iter().map(|c| c.angle).collect()),
        Array::vectors("direction", &direction),
        Array::scalars("length_m", log.iter().map(|c| c.length).collect()),
        Array::scalars("load_at_break", log.iter().map(|c| c.load).collect()),
        Array::longs(
            "id_i",
            log.iter().map(|c| i64::from(c.particles[0])).collect(),
        ),
        Array::longs(
            "id_j",
            log.iter().map(|c| i64::from(c.particles[1])).collect(),
        ),
    ];
    d.note = Some(
        "Shearbox cracks: type 0 = tensile, 1 = shear; bond_kind 0 = parallel, 1 = contact bond; orientation_rad is the crack line's angle from +x; load_at_break is the lab's load when it broke (mm of shear in a direct shear test)".into(),
    );
    d
}
