//! The forces of the last step, as the files need them: the force on j of every touching
//! ball–ball contact, and each particle's stress. Read once per frame through
//! `Simulation::for_each_force`, the engine's one view of its forces.

use crate::Simulation;
use crate::state::{Law, THICKNESS_M};
use crate::step::ForceKind;

use super::VtkError;

pub struct LastForces {
    /// Force on j of each touching contact, in contact-list order (`law != Open`).
    pub contacts: Vec<[f64; 2]>,
    /// Index in the contact list of each entry of `contacts`.
    pub contact_index: Vec<usize>,
    /// Particle stress [σxx, σxy, σyx, σyy] (Pa, compression positive).
    pub stress: Vec<[f64; 4]>,
}

impl LastForces {
    /// Refuses a state whose last step's forces are not there (loaded from a checkpoint
    /// or changed since, so the step's scratch no longer matches its lists): writing zero
    /// forces would pass for a measurement.
    pub fn of(sim: &Simulation) -> Result<LastForces, VtkError> {
        let p = &sim.particles;
        let contact_index: Vec<usize> = (sim.contacts.contacts.iter().enumerate())
            .filter(|(_, c)| c.law != Law::Open)
            .map(|(k, _)| k)
            .collect();
        let mut contacts = Vec::with_capacity(contact_index.len());
        let mut bonds = 0;
        let mut sum = vec![[0.0; 4]; p.len()];
        // Σ_c (x_c − x_p) ⊗ F_c over each particle's contacts, as `measure::circles` sums
        // it over a circle.
        let mut add = |k: usize, point: [f64; 2], f: [f64; 2]| {
            let r = [point[0] - p.pos[k][0], point[1] - p.pos[k][1]];
            let s = &mut sum[k];
            s[0] += r[0] * f[0];
            s[1] += r[0] * f[1];
            s[2] += r[1] * f[0];
            s[3] += r[1] * f[1];
        };
        sim.for_each_force(|v| {
            match v.kind {
                ForceKind::Contact => contacts.push(v.force),
                ForceKind::ParallelBond => bonds += 1,
                ForceKind::Wall => {}
            }
            add(v.on as usize, v.point, v.force);
            if let Some(from) = v.from {
                add(from as usize, v.point, [-v.force[0], -v.force[1]]);
            }
        });
        if contacts.len() != contact_index.len() || bonds != sim.bonds.intact() {
            return Err(VtkError::NoForces {
                contacts: contact_index.len(),
                with_force: contacts.len(),
            });
        }
        // σ = −(1/V_p) Σ (x_c − x_p) ⊗ F_c: a disk squeezed from both sides has
        // (x_c − x_p)·F < 0, so the minus sign makes compression positive.
        let stress = sum
            .iter()
            .zip(&p.radius)
            .map(|(s, r)| {
                let volume = std::f64::consts::PI * r * r * THICKNESS_M;
                s.map(|x| -x / volume)
            })
            .collect();
        Ok(LastForces {
            contacts,
            contact_index,
            stress,
        })
    }
}
