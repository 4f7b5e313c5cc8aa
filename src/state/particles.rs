//! Disks as struct-of-arrays. Indices are positions in these arrays and change when the
//! pipeline re-sorts particles spatially; `id` is the stable name a particle keeps.

use serde::{Deserialize, Serialize};

use super::THICKNESS_M;

/// Per-ball contact properties (docs/model.md, "Linear contact"): ball normal stiffness
/// k_n = 2 t E_c, shear stiffness k_s = k_n / (k_n/k_s), friction coefficient, density,
/// and the rolling friction coefficient μ_r of the rolling resistance ("Rolling
/// resistance", a departure from the study; 0, the study's model, leaves it out).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BallMaterial {
    pub kn: f64,
    pub ks: f64,
    pub friction: f64,
    pub density: f64,
    #[serde(default)]
    pub rolling_friction: f64,
}

impl BallMaterial {
    /// PFC2D's linear ball from a contact modulus and a stiffness ratio.
    pub fn from_modulus(ec_pa: f64, kn_over_ks: f64, friction: f64, density: f64) -> Self {
        let kn = 2.0 * THICKNESS_M * ec_pa;
        BallMaterial {
            kn,
            ks: kn / kn_over_ks,
            friction,
            density,
            rolling_friction: 0.0,
        }
    }
}

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct ParticleSet {
    pub id: Vec<u32>,
    pub pos: Vec<[f64; 2]>,
    pub vel: Vec<[f64; 2]>,
    pub omega: Vec<f64>,
    pub radius: Vec<f64>,
    /// True mass, used for weight.
    pub mass: Vec<f64>,
    pub inertia: Vec<f64>,
    /// Inverse inertial mass and inertia: equal to 1/mass unless density scaling is on,
    /// zero for a particle held fixed.
    pub inv_mass: Vec<f64>,
    pub inv_inertia: Vec<f64>,
    pub force: Vec<[f64; 2]>,
    pub moment: Vec<f64>,
    /// Block or group tag (upper block, lower block, joint band ...).
    pub group: Vec<u16>,
    pub material: Vec<u16>,
    pub materials: Vec<BallMaterial>,
    next_id: u32,
}

impl ParticleSet {
    pub fn len(&self) -> usize {
        self.pos.len()
    }

    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }

    /// Registers a material and returns its index (identical materials are shared).
    pub fn add_material(&mut self, m: BallMaterial) -> u16 {
        if let Some(k) = self.materials.iter().position(|x| *x == m) {
            return k as u16;
        }
        self.materials.push(m);
        (self.materials.len() - 1) as u16
    }

    /// Adds a disk of the given material at rest; mass ρπR²t, inertia mR²/2.
    pub fn add(&mut self, pos: [f64; 2], radius: f64, material: u16, group: u16) -> usize {
        let rho = self.materials[material as usize].density;
        let mass = rho * std::f64::consts::PI * radius * radius * THICKNESS_M;
        let inertia = 0.5 * mass * radius * radius;
        self.id.push(self.next_id);
        self.next_id += 1;
        self.pos.push(pos);
        self.vel.push([0.0; 2]);
        self.omega.push(0.0);
        self.radius.push(radius);
        self.mass.push(mass);
        self.inertia.push(inertia);
        self.inv_mass.push(1.0 / mass);
        self.inv_inertia.push(1.0 / inertia);
        self.force.push([0.0; 2]);
        self.moment.push(0.0);
        self.group.push(group);
        self.material.push(material);
        self.len() - 1
    }

    /// Changes a radius and recomputes mass and inertia (radius expansion in genesis).
    pub fn set_radius(&mut self, k: usize, radius: f64) {
        let rho = self.materials[self.material[k] as usize].density;
        let mass = rho * std::f64::consts::PI * radius * radius * THICKNESS_M;
        let inertia = 0.5 * mass * radius * radius;
        let fixed = self.inv_mass[k] == 0.0;
        self.radius[k] = radius;
        self.mass[k] = mass;
        self.inertia[k] = inertia;
        if !fixed {
            self.inv_mass[k] = 1.0 / mass;
            self.inv_inertia[k] = 1.0 / inertia;
        }
    }

    /// Holds a particle in place (it still feels forces; they do not move it).
    pub fn fix(&mut self, k: usize) {
        self.inv_mass[k] = 0.0;
        self.inv_inertia[k] = 0.0;
        self.vel[k] = [0.0; 2];
        self.omega[k] = 0.0;
    }

    pub fn max_radius(&self) -> f64 {
        self.radius.iter().copied().fold(0.0, f64::max)
    }

    pub fn kinetic_energy(&self) -> f64 {
        (0..self.len())
            .map(|k| {
                let v = self.vel[k];
                0.5 * self.mass[k] * (v[0] * v[0] + v[1] * v[1])
                    + 0.5 * self.inertia[k] * self.omega[k] * self.omega[k]
            })
            .sum()
    }

    /// Index of each stable id (ids absent from the set map to u32::MAX).
    pub fn index_of_ids(&self) -> Vec<u32> {
        index_of_ids(&self.id, self.next_id as usize)
    }

    /// Appends every particle of `other` (new ids, materials shared where identical) and
    /// returns the index the first of them got.
    pub fn append(&mut self, other: &ParticleSet) -> usize {
        let offset = self.len();
        let map: Vec<u16> = other
            .materials
            .iter()
            .map(|m| self.add_material(*m))
            .collect();
        for k in 0..other.len() {
            self.id.push(self.next_id);
            self.next_id += 1;
            self.pos.push(other.pos[k]);
            self.vel.push(other.vel[k]);
            self.omega.push(other.omega[k]);
            self.radius.push(other.radius[k]);
            self.mass.push(other.mass[k]);
            self.inertia.push(other.inertia[k]);
            self.inv_mass.push(other.inv_mass[k]);
            self.inv_inertia.push(other.inv_inertia[k]);
            self.force.push(other.force[k]);
            self.moment.push(other.moment[k]);
            self.group.push(other.group[k]);
            self.material.push(map[other.material[k] as usize]);
        }
        offset
    }

    /// Removes the particles for which `remove` is true, keeping the order of the rest.
    /// Returns the old-index → new-index map (u32::MAX for removed ones). Callers remap
    /// or drop the contacts and bonds that referred to them.
    pub fn retain(&mut self, keep: impl Fn(usize) -> bool) -> Vec<u32> {
        let n = self.len();
        let mut map = vec![u32::MAX; n];
        let mut w = 0;
        for (k, slot) in map.iter_mut().enumerate() {
            if keep(k) {
                *slot = w as u32;
                self.move_entry(k, w);
                w += 1;
            }
        }
        self.truncate(w);
        map
    }

    fn move_entry(&mut self, from: usize, to: usize) {
        if from == to {
            return;
        }
        self.id[to] = self.id[from];
        self.pos[to] = self.pos[from];
        self.vel[to] = self.vel[from];
        self.omega[to] = self.omega[from];
        self.radius[to] = self.radius[from];
        self.mass[to] = self.mass[from];
        self.inertia[to] = self.inertia[from];
        self.inv_mass[to] = self.inv_mass[from];
        self.inv_inertia[to] = self.inv_inertia[from];
        self.force[to] = self.force[from];
        self.moment[to] = self.moment[from];
        self.group[to] = self.group[from];
        self.material[to] = self.material[from];
    }

    fn truncate(&mut self, n: usize) {
        self.id.truncate(n);
        self.pos.truncate(n);
        self.vel.truncate(n);
        self.omega.truncate(n);
        self.radius.truncate(n);
        self.mass.truncate(n);
        self.inertia.truncate(n);
        self.inv_mass.truncate(n);
        self.inv_inertia.truncate(n);
        self.force.truncate(n);
        self.moment.truncate(n);
        self.group.truncate(n);
        self.material.truncate(n);
    }

    /// Reorders every array so that new index k holds old index `order[k]`.
    pub fn permute(&mut self, order: &[u32]) {
        fn apply<T: Copy>(v: &mut Vec<T>, order: &[u32]) {
            let out: Vec<T> = order.iter().map(|&o| v[o as usize]).collect();
            *v = out;
        }
        apply(&mut self.id, order);
        apply(&mut self.pos, order);
        apply(&mut self.vel, order);
        apply(&mut self.omega, order);
        apply(&mut self.radius, order);
        apply(&mut self.mass, order);
        apply(&mut self.inertia, order);
        apply(&mut self.inv_mass, order);
        apply(&mut self.inv_inertia, order);
        apply(&mut self.force, order);
        apply(&mut self.moment, order);
        apply(&mut self.group, order);
        apply(&mut self.material, order);
    }
}

/// Index of each stable id in `ids`, in a table of at least `size` entries (ids are dense
/// from 0, so a table beats a map; absent ids map to u32::MAX).
pub fn index_of_ids(ids: &[u32], size: usize) -> Vec<u32> {
    let size = size.max(ids.iter().copied().max().map_or(0, |m| m as usize + 1));
    let mut map = vec![u32::MAX; size];
    for (k, &id) in ids.iter().enumerate() {
        map[id as usize] = k as u32;
    }
    map
}
