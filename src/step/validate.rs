//! A state read from disk (a checkpoint, a stored specimen) is checked before it is
//! stepped: every array as long as the particle count, every index in range, every
//! physical quantity finite and of its sign. The step itself indexes without checks (that
//! is where its speed comes from), so a damaged file must be refused here, with what is
//! wrong, instead of panicking in the force loop or running on nonsense.

use super::Simulation;
use crate::state::Law;

/// Why a state cannot be stepped: the array or quantity and what is wrong with it.
pub type Invalid = String;

fn positive(what: &str, k: usize, v: f64) -> Result<(), Invalid> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(format!("{what}[{k}] = {v}: must be finite and positive"))
    }
}

fn non_negative(what: &str, k: usize, v: f64) -> Result<(), Invalid> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(format!(
            "{what}[{k}] = {v}: must be finite and not negative"
        ))
    }
}

fn finite(what: &str, k: usize, v: &[f64]) -> Result<(), Invalid> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(format!("{what}[{k}] = {v:?}: must be finite"))
    }
}

fn index(what: &str, k: usize, i: u64, len: usize, of: &str) -> Result<(), Invalid> {
    if (i as usize) < len {
        Ok(())
    } else {
        Err(format!(
            "{what}[{k}] refers to {of} {i}, but there are {len}"
        ))
    }
}

impl Simulation {
    /// Every length, index and physical range the step relies on.
    pub fn validate(&self) -> Result<(), Invalid> {
        let p = &self.particles;
        let n = p.pos.len();
        for (name, len) in [
            ("id", p.id.len()),
            ("vel", p.vel.len()),
            ("omega", p.omega.len()),
            ("radius", p.radius.len()),
            ("mass", p.mass.len()),
            ("inertia", p.inertia.len()),
            ("inv_mass", p.inv_mass.len()),
            ("inv_inertia", p.inv_inertia.len()),
            ("force", p.force.len()),
            ("moment", p.moment.len()),
            ("group", p.group.len()),
            ("material", p.material.len()),
        ] {
            if len != n {
                return Err(format!(
                    "particles.{name} has {len} entries for {n} particles (particles.pos)"
                ));
            }
        }
        for (k, m) in p.materials.iter().enumerate() {
            for (what, v) in [("kn", m.kn), ("ks", m.ks), ("friction", m.friction)] {
                non_negative(&format!("materials.{what}"), k, v)?;
            }
            positive("materials.density", k, m.density)?;
        }
        for k in 0..n {
            positive("particles.radius", k, p.radius[k])?;
            positive("particles.mass", k, p.mass[k])?;
            positive("particles.inertia", k, p.inertia[k])?;
            non_negative("particles.inv_mass", k, p.inv_mass[k])?;
            non_negative("particles.inv_inertia", k, p.inv_inertia[k])?;
            finite("particles.pos", k, &p.pos[k])?;
            finite("particles.vel", k, &p.vel[k])?;
            finite("particles.omega", k, &[p.omega[k]])?;
            index(
                "particles.material",
                k,
                p.material[k] as u64,
                p.materials.len(),
                "material",
            )?;
        }
        self.validate_extent()?;
        let walls = &self.walls.walls;
        for (k, w) in walls.iter().enumerate() {
            if w.vertices.len() < 2 {
                return Err(format!("walls[{k}] has {} vertices", w.vertices.len()));
            }
            for v in &w.vertices {
                finite("walls.vertices", k, v)?;
            }
            finite("walls.velocity", k, &w.velocity)?;
            for (what, v) in [("kn", w.kn), ("ks", w.ks), ("friction", w.friction)] {
                non_negative(&format!("walls.{what}"), k, v)?;
            }
        }
        let c = &self.contacts;
        let classes = c.pair_props.len();
        for (k, pp) in c.pair_props.iter().enumerate() {
            for (what, v) in [("kn", pp.kn), ("ks", pp.ks), ("friction", pp.friction)] {
                non_negative(&format!("pair_props.{what}"), k, v)?;
            }
        }
        for (k, ct) in c.contacts.iter().enumerate() {
            index("contacts.i", k, ct.i as u64, n, "particle")?;
            index("contacts.j", k, ct.j as u64, n, "particle")?;
            if ct.i == ct.j {
                return Err(format!("contacts[{k}] joins particle {} to itself", ct.i));
            }
            // A state waiting for its rebuild (a merged specimen) gets its pair table and
            // the contacts' classes there; only a rebuilt one must already agree.
            if !self.needs_rebuild {
                index("contacts.class", k, ct.class as u64, classes, "pair class")?;
            }
            finite("contacts.fs", k, &[ct.fs])?;
            let side = match ct.law {
                Law::SmoothJoint => Some((c.smooth_joints.len(), "smooth joint")),
                Law::ContactBond => Some((c.contact_bonds.len(), "contact bond")),
                Law::Rolling => Some((c.rolling.len(), "rolling contact")),
                Law::Open | Law::Linear => None,
            };
            if let Some((len, what)) = side {
                index("contacts.slot", k, ct.slot as u64, len, what)?;
            }
        }
        let joints = self.config.joints.len();
        for (k, e) in c.smooth_joints.iter().enumerate() {
            index(
                "smooth_joints.contact",
                k,
                e.contact as u64,
                c.len(),
                "contact",
            )?;
            index(
                "smooth_joints.joint",
                k,
                e.state.joint as u64,
                joints,
                "joint",
            )?;
            let s = &e.state;
            finite(
                "smooth_joints.state",
                k,
                &[s.un, s.fs, s.normal[0], s.normal[1]],
            )?;
        }
        for (k, e) in c.contact_bonds.iter().enumerate() {
            index(
                "contact_bonds.contact",
                k,
                e.contact as u64,
                c.len(),
                "contact",
            )?;
            let s = &e.state;
            finite("contact_bonds.fs", k, &[s.fs])?;
            non_negative("contact_bonds.tensile_strength_n", k, s.tensile_strength_n)?;
            non_negative("contact_bonds.shear_strength_n", k, s.shear_strength_n)?;
        }
        for (k, e) in c.rolling.iter().enumerate() {
            index("rolling.contact", k, e.contact as u64, c.len(), "contact")?;
            finite("rolling.moment", k, &[e.state.moment])?;
            // A live entry and its contact name each other, so no two live entries share
            // a contact (the force stage writes each contact once).
            let ct = &c.contacts[e.contact as usize];
            if e.alive && (ct.law != Law::Rolling || ct.slot as usize != k) {
                return Err(format!(
                    "rolling[{k}] is live for contacts[{}], whose law is {:?} with slot {}",
                    e.contact, ct.law, ct.slot
                ));
            }
        }
        // The force stage splits the ordered entries among the chunks of contacts.
        let sorted = c.rolling_sorted as usize;
        if sorted > c.rolling.len() {
            return Err(format!(
                "rolling_sorted = {sorted}: there are {} rolling entries",
                c.rolling.len()
            ));
        }
        for k in 1..sorted {
            if c.rolling[k].contact <= c.rolling[k - 1].contact {
                return Err(format!(
                    "rolling[{k}] refers to contacts[{}] after rolling[{}] refers to contacts[{}]: the first rolling_sorted = {sorted} entries must be in increasing contact order",
                    c.rolling[k].contact,
                    k - 1,
                    c.rolling[k - 1].contact
                ));
            }
        }
        for (k, wc) in self.wall_contacts.iter().enumerate() {
            index("wall_contacts.ball", k, wc.ball as u64, n, "particle")?;
            index("wall_contacts.wall", k, wc.wall as u64, walls.len(), "wall")?;
            let segments = walls[wc.wall as usize].vertices.len() - 1;
            index(
                "wall_contacts.segment",
                k,
                wc.segment as u64,
                segments,
                "segment",
            )?;
            finite("wall_contacts.fs", k, &[wc.fs])?;
        }
        for (k, b) in self.bonds.bonds.iter().enumerate() {
            index("bonds.i", k, b.i as u64, n, "particle")?;
            index("bonds.j", k, b.j as u64, n, "particle")?;
            if b.i == b.j {
                return Err(format!("bonds[{k}] joins particle {} to itself", b.i));
            }
            for (what, v) in [
                ("kn", b.kn),
                ("ks", b.ks),
                ("radius", b.radius),
                ("tensile_strength", b.tensile_strength),
                ("shear_strength", b.shear_strength),
            ] {
                non_negative(&format!("bonds.{what}"), k, v)?;
            }
            finite("bonds.forces", k, &[b.fn_, b.fs, b.moment])?;
        }
        for (k, cr) in self.cracks.cracks.iter().enumerate() {
            for q in cr.particles {
                index("cracks.particles", k, q as u64, n, "particle")?;
            }
        }
        for (k, f) in self.config.damping_frame_walls.iter().enumerate() {
            non_negative(
                "config.damping_frame_walls.y_averaged_over_s",
                k,
                f.y_averaged_over_s,
            )?;
            for w in [f.x_from_wall, f.y_from_wall].into_iter().flatten() {
                index(
                    "config.damping_frame_walls",
                    k,
                    w as u64,
                    walls.len(),
                    "wall",
                )?;
            }
        }
        finite("damping_frame_y_mean", 0, &self.damping_frame_y_mean)?;
        if !(self.config.damping.is_finite() && (0.0..1.0).contains(&self.config.damping)) {
            return Err(format!(
                "config.damping = {}: must lie in [0, 1)",
                self.config.damping
            ));
        }
        // Zero only before the first step (the step sets it).
        if self.steps > 0 || self.dt != 0.0 {
            positive("dt", 0, self.dt)?;
        }
        non_negative("time", 0, self.time)?;
        for (name, len, want) in [
            ("pos_ref", self.pos_ref.len(), n),
            ("wall_ref", self.wall_ref.len(), walls.len()),
        ] {
            // The rebuild remakes both from the state.
            if !self.needs_rebuild && len != 0 && len != want {
                return Err(format!("{name} has {len} entries for {want}"));
            }
        }
        Ok(())
    }

    /// Every particle within the walls' bounding box widened by its own size on each
    /// side: a particle far outside was not moved there by the step (walls hold the
    /// assembly; one that escapes flies at most a few box sizes before a run ends), and
    /// would make the neighbour grid span the distance.
    fn validate_extent(&self) -> Result<(), Invalid> {
        let mut lo = [f64::INFINITY; 2];
        let mut hi = [f64::NEG_INFINITY; 2];
        for v in self.walls.walls.iter().flat_map(|w| &w.vertices) {
            for a in 0..2 {
                lo[a] = lo[a].min(v[a]);
                hi[a] = hi[a].max(v[a]);
            }
        }
        if !lo[0].is_finite() {
            return Ok(()); // no walls: nothing to measure against
        }
        let size = (hi[0] - lo[0]).max(hi[1] - lo[1]);
        for (k, q) in self.particles.pos.iter().enumerate() {
            if (0..2).any(|a| q[a] < lo[a] - size || q[a] > hi[a] + size) {
                return Err(format!(
                    "particles.pos[{k}] = {q:?} lies more than the walls' extent ({size} m) outside them"
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use crate::state::{BallMaterial, ParallelBond, ParticleSet, WallSet};
    use crate::step::{Simulation, StepConfig};

    fn pair() -> Simulation {
        let mut p = ParticleSet::default();
        let m = p.add_material(BallMaterial {
            kn: 1e9,
            ks: 1e9,
            friction: 0.5,
            density: 2650.0,
            rolling_friction: 0.0,
        });
        p.add([0.0, 0.0], 1e-3, m, 0);
        p.add([2e-3, 0.0], 1e-3, m, 0);
        Simulation::new(p, WallSet::default(), StepConfig::default())
    }

    #[test]
    fn a_sound_state_passes_and_each_damage_is_named() {
        let sim = pair();
        sim.validate().unwrap();

        let mut s = sim.clone();
        s.particles.radius.pop();
        assert!(s.validate().unwrap_err().contains("particles.radius has 1"));

        let mut s = sim.clone();
        s.particles.radius[1] = -1e-3;
        assert!(s.validate().unwrap_err().contains("particles.radius[1]"));

        let mut s = sim.clone();
        s.particles.mass[0] = 0.0;
        assert!(s.validate().unwrap_err().contains("particles.mass[0]"));

        let mut s = sim.clone();
        s.bonds.bonds.push(ParallelBond {
            i: 0,
            j: 7,
            kn: 1e12,
            ks: 1e12,
            radius: 1e-3,
            tensile_strength: 1e7,
            shear_strength: 1e7,
            fn_: 0.0,
            fs: 0.0,
            moment: 0.0,
            broken: false,
        });
        assert!(
            s.validate()
                .unwrap_err()
                .contains("bonds.j[0] refers to particle 7, but there are 2")
        );
    }

    #[test]
    fn a_rolling_table_the_force_stage_cannot_split_is_refused() {
        use crate::state::contacts::{RollingState, SideEntry};
        use crate::state::{Contact, Law};
        // Three touching pairs of four disks in a row, each a rolling contact.
        let mut sim = pair();
        let m = 0;
        sim.particles.add([4e-3, 0.0], 1e-3, m, 0);
        sim.particles.add([6e-3, 0.0], 1e-3, m, 0);
        let cs = &mut sim.contacts;
        for (k, (i, j)) in [(0u32, 1u32), (1, 2), (2, 3)].into_iter().enumerate() {
            let c = Contact {
                i,
                j,
                fs: 0.0,
                law: Law::Rolling,
                class: 0,
                slot: k as u32,
            };
            cs.rolling.push(SideEntry {
                key: c.key(),
                contact: k as u32,
                alive: true,
                state: RollingState { moment: 0.0 },
            });
            cs.contacts.push(c);
        }
        cs.rolling_sorted = 3;
        sim.validate().unwrap();

        let mut s = sim.clone();
        s.contacts.rolling_sorted = 4;
        assert!(s.validate().unwrap_err().contains("rolling_sorted = 4"));

        // Entries 1 and 2 swapped, their contacts pointed at them: a sound table, but
        // not in contact order, so it may not count as ordered.
        let mut s = sim.clone();
        s.contacts.rolling.swap(1, 2);
        s.contacts.contacts[1].slot = 2;
        s.contacts.contacts[2].slot = 1;
        let e = s.validate().unwrap_err();
        assert!(e.contains("increasing contact order"), "{e}");
        s.contacts.rolling_sorted = 1;
        s.validate().unwrap();

        // Two live entries for one contact.
        let mut s = sim.clone();
        s.contacts.rolling[2].contact = 1;
        let e = s.validate().unwrap_err();
        assert!(e.contains("rolling[2] is live for contacts[1]"), "{e}");
    }
}
