//! Walls as polylines, one cell per wall, with the force the particles put on each.

use super::Frame;
use super::polydata::{Array, Cells, PolyData};

pub fn walls(f: &Frame) -> PolyData {
    let walls = &f.sim.walls.walls;
    let mut d = PolyData::new(Cells::Lines);
    for w in walls {
        let first = d.points.len();
        d.points.extend_from_slice(&w.vertices);
        d.lines.push((first..d.points.len()).collect());
    }
    let each = |v: fn(&crate::state::Wall) -> [f64; 2]| walls.iter().map(v).collect::<Vec<_>>();
    d.cell_data = vec![
        Array::ints("wall", (0..walls.len() as i32).collect()),
        Array::vectors("force_n", &each(|w| w.force)),
        Array::vectors("velocity_m_s", &each(|w| w.velocity)),
        Array::vectors("displacement_m", &each(|w| w.displacement)),
        Array::ints(
            "two_sided",
            walls.iter().map(|w| i32::from(w.two_sided)).collect(),
        ),
        Array::ints(
            "active_contacts",
            walls.iter().map(|w| w.active_contacts as i32).collect(),
        ),
    ];
    let names: Vec<String> = (walls.iter().enumerate())
        .map(|(k, w)| format!("{k} = {}", w.name))
        .collect();
    d.note = Some(format!(
        "Shearbox walls: force_n is the particles' force on the wall in the last step; wall {}",
        names.join(", ")
    ));
    d
}
