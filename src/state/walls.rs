//! Walls: open polylines of straight segments that translate rigidly at a prescribed
//! velocity. A one-sided wall pushes only balls on its left (the side the normal of each
//! segment, the direction of travel turned by +90°, points to), as in PFC2D, so a closed
//! vessel listed anticlockwise pushes inwards.

use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Wall {
    pub name: String,
    pub vertices: Vec<[f64; 2]>,
    pub velocity: [f64; 2],
    pub two_sided: bool,
    pub kn: f64,
    pub ks: f64,
    pub friction: f64,
    /// Force the particles exerted on the wall during the last step (the reaction a lab
    /// test measures).
    pub force: [f64; 2],
    /// Number of ball contacts carrying force in the last step (the servo gain needs it).
    pub active_contacts: u32,
    /// Rigid displacement since the wall was made.
    pub displacement: [f64; 2],
    /// Work done by the wall on the particles since the start.
    pub work: f64,
}

impl Wall {
    pub fn new(name: &str, vertices: Vec<[f64; 2]>, kn: f64, ks: f64, friction: f64) -> Self {
        Wall {
            name: name.to_string(),
            vertices,
            velocity: [0.0; 2],
            two_sided: false,
            kn,
            ks,
            friction,
            force: [0.0; 2],
            active_contacts: 0,
            displacement: [0.0; 2],
            work: 0.0,
        }
    }

    pub fn two_sided(mut self) -> Self {
        self.two_sided = true;
        self
    }

    pub fn segments(&self) -> usize {
        self.vertices.len().saturating_sub(1)
    }

    pub fn translate(&mut self, d: [f64; 2]) {
        for v in &mut self.vertices {
            v[0] += d[0];
            v[1] += d[1];
        }
        self.displacement[0] += d[0];
        self.displacement[1] += d[1];
    }
}

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct WallSet {
    pub walls: Vec<Wall>,
}

impl WallSet {
    pub fn add(&mut self, w: Wall) -> usize {
        self.walls.push(w);
        self.walls.len() - 1
    }

    pub fn by_name(&self, name: &str) -> Option<usize> {
        self.walls.iter().position(|w| w.name == name)
    }

    pub fn len(&self) -> usize {
        self.walls.len()
    }

    pub fn is_empty(&self) -> bool {
        self.walls.is_empty()
    }

    /// Closed anticlockwise polygon as one one-sided wall per edge, named `prefix-k`.
    pub fn add_vessel(&mut self, prefix: &str, polygon: &[[f64; 2]], kn: f64, ks: f64) {
        let n = polygon.len();
        for k in 0..n {
            let a = polygon[k];
            let b = polygon[(k + 1) % n];
            self.add(Wall::new(&format!("{prefix}-{k}"), vec![a, b], kn, ks, 0.0));
        }
    }
}
