//! The step pipeline: neighbours → contact laws → bonds → walls → gather and integrate →
//! walls move → records. `Simulation` owns the plain-data state (serde, for checkpoints)
//! and a scratch `Pipeline` that is rebuilt from it.

pub mod config;
pub mod energy;
pub mod forces;
pub mod grid;
pub mod integrate;
pub mod neighbours;
pub mod pair_index;
pub mod parallel;
pub mod simd;
pub mod timestep;
mod validate;

use std::time::{Duration, Instant};

use serde::{Deserialize, Serialize};
use thiserror::Error;

pub use config::{DampingFrame, StepConfig, TimeStep};
pub use energy::EnergyLedger;

use crate::laws::Breakage;
use crate::state::cracks::BondKind;
use crate::state::{BondSet, ContactSet, Crack, CrackLog, ParticleSet, WallContact, WallSet};
use forces::PairOut;
use grid::CellGrid;
use pair_index::PairIndex;

#[derive(Debug, Error, Clone, PartialEq)]
pub enum StepError {
    #[error(
        "time step {dt:.4e} s is above the critical step {critical:.4e} s of the current contacts (particle id {particle}); use a smaller timestep or timestep = auto"
    )]
    TimestepAboveCritical {
        dt: f64,
        critical: f64,
        particle: u32,
    },
    #[error(
        "non-finite {what} at step {step}: particle id {particle} at ({x:.6e}, {y:.6e}) m, velocity ({vx:.3e}, {vy:.3e}) m/s, force ({fx:.3e}, {fy:.3e}) N; the run stopped before writing it"
    )]
    NonFinite {
        what: &'static str,
        step: u64,
        particle: u32,
        x: f64,
        y: f64,
        vx: f64,
        vy: f64,
        fx: f64,
        fy: f64,
    },
    #[error("invalid step configuration: {0}")]
    Config(String),
    #[error("interrupted (the process was asked to stop)")]
    Interrupted,
}

/// One force of the last step as a lab or a picture sees it: who pushes whom, where,
/// and how hard. `from` is None for a wall.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForceView {
    pub from: Option<u32>,
    pub on: u32,
    pub point: [f64; 2],
    /// Force on particle `on` (the other side feels its negative), N.
    pub force: [f64; 2],
    /// Its component along the line from `from` to `on`: positive in compression.
    pub normal: f64,
    pub kind: ForceKind,
    /// The contact law of a ball–ball contact (`None` for bonds and walls).
    pub law: Option<crate::state::Law>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ForceKind {
    Contact,
    ParallelBond,
    Wall,
}

/// Wall-clock time spent in each stage since the simulation was made.
#[derive(Clone, Copy, Debug, Default)]
pub struct StageTimes {
    pub neighbours: Duration,
    pub contacts: Duration,
    pub bonds: Duration,
    pub walls: Duration,
    pub integrate: Duration,
    pub records: Duration,
    pub rebuilds: u64,
}

impl StageTimes {
    pub fn total(&self) -> Duration {
        self.neighbours + self.contacts + self.bonds + self.walls + self.integrate + self.records
    }
}

/// Scratch derived from the state; never serialised.
#[derive(Default)]
struct Pipeline {
    grid: CellGrid,
    contact_index: PairIndex,
    bond_index: PairIndex,
    contact_out: Vec<PairOut>,
    bond_out: Vec<PairOut>,
    ext_f: Vec<[f64; 2]>,
    ext_m: Vec<f64>,
    wall_out: Vec<[f64; 2]>,
    /// This step's damping frame velocities, from `StepConfig::damping_frame_walls`.
    frames: Vec<[f64; 2]>,
    indexed: bool,
    /// The Verlet skin as `Simulation::skin` computes it for the radii of the last
    /// indexing, in their order: the Verlet test of every step reads it (a pass over all
    /// radii, a serial chain of additions, cost 1–3% of a step). Radii change only where
    /// `invalidate` follows, so before a rebuild, which indexes anew.
    skin: Option<f64>,
    times: StageTimes,
}

#[derive(Serialize, Deserialize)]
pub struct Simulation {
    pub particles: ParticleSet,
    pub walls: WallSet,
    pub contacts: ContactSet,
    pub wall_contacts: Vec<WallContact>,
    pub bonds: BondSet,
    pub config: StepConfig,
    pub cracks: CrackLog,
    pub energy: EnergyLedger,
    pub time: f64,
    pub steps: u64,
    /// The current time step (s).
    pub dt: f64,
    /// The critical step estimated at the last rebuild (s).
    pub dt_critical: f64,
    /// Stored in cracks as the load at breakage; the lab that drives the run sets it.
    pub load_state: f64,
    /// Positions and wall displacement at the last neighbour rebuild (Verlet criterion).
    pos_ref: Vec<[f64; 2]>,
    wall_ref: Vec<[f64; 2]>,
    needs_rebuild: bool,
    rebuilds_since_resort: u32,
    /// The running averages of the damping frames' vertical velocities
    /// (`DampingFrame::y_averaged_over_s`), one per frame; state, so a resumed run
    /// continues them.
    #[serde(default)]
    damping_frame_y_mean: Vec<f64>,
    #[serde(skip)]
    pipe: Pipeline,
}

/// A copy of the state; the copy rebuilds its scratch indices at its first step (which
/// changes none of its numbers: they derive from the copied lists).
impl Clone for Simulation {
    fn clone(&self) -> Self {
        Simulation {
            particles: self.particles.clone(),
            walls: self.walls.clone(),
            contacts: self.contacts.clone(),
            wall_contacts: self.wall_contacts.clone(),
            bonds: self.bonds.clone(),
            config: self.config.clone(),
            cracks: self.cracks.clone(),
            energy: self.energy,
            time: self.time,
            steps: self.steps,
            dt: self.dt,
            dt_critical: self.dt_critical,
            load_state: self.load_state,
            pos_ref: self.pos_ref.clone(),
            wall_ref: self.wall_ref.clone(),
            needs_rebuild: self.needs_rebuild,
            rebuilds_since_resort: self.rebuilds_since_resort,
            damping_frame_y_mean: self.damping_frame_y_mean.clone(),
            pipe: Pipeline::default(),
        }
    }
}

impl Simulation {
    pub fn new(particles: ParticleSet, walls: WallSet, config: StepConfig) -> Self {
        Simulation {
            particles,
            walls,
            contacts: ContactSet::default(),
            wall_contacts: Vec::new(),
            bonds: BondSet::default(),
            config,
            cracks: CrackLog::default(),
            energy: EnergyLedger::default(),
            time: 0.0,
            steps: 0,
            dt: 0.0,
            dt_critical: f64::INFINITY,
            load_state: 0.0,
            pos_ref: Vec::new(),
            wall_ref: Vec::new(),
            needs_rebuild: true,
            rebuilds_since_resort: u32::MAX,
            damping_frame_y_mean: Vec::new(),
            pipe: Pipeline::default(),
        }
    }

    /// Call after changing particles, radii, bonds or walls from outside the step.
    pub fn invalidate(&mut self) {
        self.needs_rebuild = true;
    }

    pub fn stage_times(&self) -> StageTimes {
        self.pipe.times
    }

    /// A skin no smaller than a fifth of the mean radius unless the scene set one.
    fn skin(&self) -> f64 {
        if self.config.skin > 0.0 {
            return self.config.skin;
        }
        let n = self.particles.len().max(1);
        0.2 * self.particles.radius.iter().sum::<f64>() / n as f64
    }

    fn must_rebuild(&self) -> bool {
        if self.needs_rebuild || self.pos_ref.len() != self.particles.len() {
            return true;
        }
        false
    }

    /// Rebuilds the Verlet lists (and re-sorts particles when due), re-estimates the
    /// critical step and checks the configured one against it.
    pub fn rebuild(&mut self) -> Result<(), StepError> {
        let t0 = Instant::now();
        let skin = self.skin();
        let min_cell = 2.0 * self.particles.max_radius() + skin;
        self.pipe.grid.build(&self.particles.pos, min_cell);
        let resort =
            self.config.resort_every > 0 && self.rebuilds_since_resort >= self.config.resort_every;
        if resort {
            let order = neighbours::spatial_order(&self.pipe.grid);
            self.permute(&order);
            self.pipe.grid.build(&self.particles.pos, min_cell);
            self.rebuilds_since_resort = 0;
        } else {
            self.rebuilds_since_resort = self.rebuilds_since_resort.saturating_add(1);
        }
        let pairs = neighbours::ball_pairs(&self.pipe.grid, &self.particles, skin);
        self.contacts = neighbours::merge_contacts(&self.contacts, &pairs, &self.particles);
        self.wall_contacts = neighbours::wall_pairs(
            &self.pipe.grid,
            &self.particles,
            &self.walls,
            skin,
            &self.wall_contacts,
        );
        self.bonds.bonds.retain(|b| !b.broken);
        self.reindex();
        self.pos_ref.clone_from(&self.particles.pos);
        self.wall_ref = self.walls.walls.iter().map(|w| w.displacement).collect();
        // A refused step leaves the lists marked stale, so no later step can run on an
        // unchecked time step.
        self.update_timestep()?;
        self.needs_rebuild = false;
        self.pipe.times.neighbours += t0.elapsed();
        self.pipe.times.rebuilds += 1;
        Ok(())
    }

    fn reindex(&mut self) {
        let n = self.particles.len();
        let contacts = || PairIndex::build(n, self.contacts.contacts.iter().map(|c| (c.i, c.j)));
        let bonds = || PairIndex::build(n, self.bonds.bonds.iter().map(|b| (b.i, b.j)));
        // Two counting sorts of the same size in a bonded specimen: one a thread.
        (self.pipe.contact_index, self.pipe.bond_index) =
            if parallel::serial(self.contacts.len().min(self.bonds.bonds.len())) {
                (contacts(), bonds())
            } else {
                rayon::join(contacts, bonds)
            };
        // After a rebuild's resort: the radii in the order the steps would sum them.
        self.pipe.skin = Some(self.skin());
        self.pipe.indexed = true;
    }

    fn update_timestep(&mut self) -> Result<(), StepError> {
        let s = timestep::stiffness_sums(
            &self.particles,
            &self.contacts,
            &self.bonds,
            &self.wall_contacts,
            &self.walls,
            if self.config.joint_rules.is_empty() {
                &[]
            } else {
                &self.config.joints
            },
            &self.pipe.contact_index,
            &self.pipe.bond_index,
        );
        let safety = match self.config.timestep {
            TimeStep::Auto { safety } => safety,
            TimeStep::Fixed(_) | TimeStep::AtMost(_) => 1.0,
        };
        if let Some(target) = self.config.density_scaling {
            timestep::scale_densities(
                &mut self.particles,
                &s,
                target / safety,
                self.config.rotation,
            );
        }
        let crit = timestep::critical(&self.particles, &s, self.config.rotation);
        self.dt_critical = crit.map_or(f64::INFINITY, |c| c.0);
        match self.config.timestep {
            TimeStep::Auto { safety } => {
                if !(safety > 0.0 && safety < 1.0) {
                    return Err(StepError::Config(format!(
                        "timestep safety factor {safety} is outside (0, 1)"
                    )));
                }
                self.dt = if self.dt_critical.is_finite() {
                    safety * self.dt_critical
                } else {
                    self.dt.max(1e-6)
                };
            }
            TimeStep::Fixed(dt) => {
                if !(dt > 0.0 && dt.is_finite()) {
                    return Err(StepError::Config(format!(
                        "timestep {dt} s must be positive"
                    )));
                }
                if let Some((c, k)) = crit
                    && dt > c
                {
                    return Err(StepError::TimestepAboveCritical {
                        dt,
                        critical: c,
                        particle: self.particles.id[k],
                    });
                }
                self.dt = dt;
            }
            TimeStep::AtMost(dt) => {
                if !(dt > 0.0 && dt.is_finite()) {
                    return Err(StepError::Config(format!(
                        "timestep {dt} s must be positive"
                    )));
                }
                self.dt = dt.min(0.8 * self.dt_critical);
            }
        }
        Ok(())
    }

    /// Applies a spatial order to the particles and renames every pair accordingly.
    fn permute(&mut self, order: &[u32]) {
        let n = order.len();
        let mut new_of_old = vec![0u32; n];
        for (new, &old) in order.iter().enumerate() {
            new_of_old[old as usize] = new as u32;
        }
        self.particles.permute(order);
        if self.pos_ref.len() == n {
            self.pos_ref = order.iter().map(|&o| self.pos_ref[o as usize]).collect();
        }
        neighbours::remap_contacts(&mut self.contacts, &new_of_old);
        for b in &mut self.bonds.bonds {
            b.i = new_of_old[b.i as usize];
            b.j = new_of_old[b.j as usize];
        }
        self.bonds.sort();
        for wc in &mut self.wall_contacts {
            wc.ball = new_of_old[wc.ball as usize];
        }
        self.wall_contacts.sort_unstable_by_key(|w| w.key());
    }

    fn verlet_expired(&self, max_disp2: f64) -> bool {
        // Every step indexes first (a rebuild or a checkpoint's reindex), which sets it.
        let half = 0.5 * self.pipe.skin.unwrap_or_else(|| self.skin());
        let wall_disp = self
            .walls
            .walls
            .iter()
            .zip(&self.wall_ref)
            .map(|(w, r)| {
                ((w.displacement[0] - r[0]).powi(2) + (w.displacement[1] - r[1]).powi(2)).sqrt()
            })
            .fold(0.0, f64::max);
        // A ball–ball pair closes by at most twice the largest move, a ball–wall pair by
        // the largest ball move plus the largest wall move.
        let d = max_disp2.sqrt();
        2.0 * d > 2.0 * half || d + wall_disp > 2.0 * half * 0.999
    }

    /// Advances the run by one time step.
    pub fn step(&mut self) -> Result<(), StepError> {
        if self.must_rebuild() {
            self.rebuild()?;
        } else if !self.pipe.indexed {
            // Fresh from a checkpoint: the lists are valid, only the derived indices are
            // missing. Rebuilding here would make a resumed run differ from one that never
            // stopped.
            self.reindex();
        }
        let dt = self.dt;
        let energy = self.config.energy;
        let n = self.particles.len();

        let t = Instant::now();
        let inputs = forces::ContactInputs {
            p: &self.particles,
            dt,
            joints: &self.config.joints,
            rules: &self.config.joint_rules,
            energy,
        };
        let mut csum = forces::contacts(&mut self.contacts, &mut self.pipe.contact_out, &inputs);
        let new_joints = std::mem::take(&mut csum.new_joints);
        let new_rolling = std::mem::take(&mut csum.new_rolling);
        let side = forces::side_laws(
            &mut self.contacts,
            &mut self.pipe.contact_out,
            &new_joints,
            &new_rolling,
            &inputs,
        );
        csum.dissipated += side.dissipated;
        csum.strain += side.strain;
        csum.joint_formation += side.joint_formation;
        csum.touching += side.touching;
        let contact_events = side.events;
        self.pipe.times.contacts += t.elapsed();

        let t = Instant::now();
        let mut bsum = forces::bonds(
            &mut self.bonds,
            &mut self.pipe.bond_out,
            &self.particles,
            dt,
            energy,
        );
        self.pipe.times.bonds += t.elapsed();

        let t = Instant::now();
        // The external-force arrays stay zero except where the wall stage writes, and are
        // cleaned there after use: clearing them whole would cost a pass over memory.
        if self.pipe.ext_f.len() != n {
            self.pipe.ext_f.clear();
            self.pipe.ext_f.resize(n, [0.0; 2]);
            self.pipe.ext_m.clear();
            self.pipe.ext_m.resize(n, 0.0);
        }
        let wsum = forces::walls(
            &mut self.wall_contacts,
            &mut self.walls,
            &self.particles,
            dt,
            &mut self.pipe.ext_f,
            &mut self.pipe.ext_m,
            &mut self.pipe.wall_out,
            energy,
        );
        self.pipe.times.walls += t.elapsed();

        let walls = &self.walls.walls;
        let from = |w: Option<usize>, c: usize| {
            w.and_then(|w| walls.get(w)).map_or(0.0, |w| w.velocity[c])
        };
        let frames = &self.config.damping_frame_walls;
        let means = &mut self.damping_frame_y_mean;
        means.resize(frames.len(), 0.0);
        self.pipe.frames.clear();
        self.pipe
            .frames
            .extend(frames.iter().zip(means.iter_mut()).map(|(f, mean)| {
                let y = from(f.y_from_wall, 1);
                let y = if f.y_averaged_over_s > 0.0 {
                    *mean += (y - *mean) * (dt / f.y_averaged_over_s).min(1.0);
                    *mean
                } else {
                    y
                };
                [from(f.x_from_wall, 0), y]
            }));
        let t = Instant::now();
        let isum = integrate::run(
            &mut self.particles,
            &integrate::IntegrateInputs {
                contacts: &self.pipe.contact_index,
                contact_out: &self.pipe.contact_out,
                bonds: &self.pipe.bond_index,
                bond_out: &self.pipe.bond_out,
                ext_f: &self.pipe.ext_f,
                ext_m: &self.pipe.ext_m,
                pos_ref: &self.pos_ref,
                dt,
                damping: self.config.damping,
                gravity: self.config.gravity,
                rotation: self.config.rotation,
                energy,
                damping_frames: &self.pipe.frames,
            },
        );
        for wc in &self.wall_contacts {
            self.pipe.ext_f[wc.ball as usize] = [0.0; 2];
            self.pipe.ext_m[wc.ball as usize] = 0.0;
        }
        self.pipe.times.integrate += t.elapsed();
        if let Some(q) = isum.non_finite {
            let p = &self.particles;
            return Err(StepError::NonFinite {
                what: "position or velocity",
                step: self.steps,
                particle: p.id[q],
                x: p.pos[q][0],
                y: p.pos[q][1],
                vx: p.vel[q][0],
                vy: p.vel[q][1],
                fx: p.force[q][0],
                fy: p.force[q][1],
            });
        }

        let t = Instant::now();
        let mut boundary_work = 0.0;
        for w in &mut self.walls.walls {
            let d = [w.velocity[0] * dt, w.velocity[1] * dt];
            let work = -(w.force[0] * d[0] + w.force[1] * d[1]);
            w.work += work;
            boundary_work += work;
            if d != [0.0, 0.0] {
                w.translate(d);
            }
        }
        if !contact_events.is_empty() || !bsum.events.is_empty() {
            let bond_events = std::mem::take(&mut bsum.events);
            self.record_cracks(&contact_events, &bond_events);
        }
        if energy {
            let e = &mut self.energy;
            e.kinetic = isum.kinetic;
            e.strain = csum.strain + bsum.strain + wsum.strain;
            if !e.started {
                e.initial = e.kinetic + e.strain;
                e.started = true;
            } else {
                e.friction += csum.dissipated + wsum.dissipated;
                e.damping -= isum.damping_work;
                e.fracture += bsum.dissipated;
                e.joint_formation += csum.joint_formation;
                e.boundary += isum.frame_work;
                e.boundary += boundary_work;
                e.gravity += isum.gravity_work;
            }
        }
        self.time += dt;
        self.steps += 1;
        if self.verlet_expired(isum.max_disp2) {
            self.needs_rebuild = true;
        }
        self.pipe.times.records += t.elapsed();
        Ok(())
    }

    /// Steps `n` times, stopping at the first error.
    /// `n` steps, unless the process was asked to stop (`crate::stop`).
    pub fn run(&mut self, n: u64) -> Result<(), StepError> {
        if crate::stop::requested() {
            return Err(StepError::Interrupted);
        }
        for _ in 0..n {
            self.step()?;
        }
        Ok(())
    }

    fn record_cracks(
        &mut self,
        contact_events: &[(u32, Breakage)],
        bond_events: &[(u32, Breakage)],
    ) {
        let p = &self.particles;
        for &(c, e) in contact_events {
            if let Some(kind) = Crack::kind_of(e) {
                let ct = &self.contacts.contacts[c as usize];
                let (i, j) = (ct.i as usize, ct.j as usize);
                let r = p.radius[i].min(p.radius[j]);
                self.cracks.push(crack_at(
                    p,
                    i,
                    j,
                    r,
                    kind,
                    BondKind::Contact,
                    self.steps,
                    self.time,
                    self.load_state,
                ));
            }
        }
        for &(b, e) in bond_events {
            if let Some(kind) = Crack::kind_of(e) {
                let bd = &self.bonds.bonds[b as usize];
                let (i, j) = (bd.i as usize, bd.j as usize);
                self.cracks.push(crack_at(
                    p,
                    i,
                    j,
                    bd.radius,
                    kind,
                    BondKind::Parallel,
                    self.steps,
                    self.time,
                    self.load_state,
                ));
            }
        }
    }

    /// Visits every force of the last step: touching ball–ball contacts, intact parallel
    /// bonds and ball–wall contacts, in list order.
    pub fn for_each_force(&self, mut f: impl FnMut(ForceView)) {
        let p = &self.particles;
        let point = |i: usize, j: usize| {
            let (pi, pj) = (p.pos[i], p.pos[j]);
            let d = [pj[0] - pi[0], pj[1] - pi[1]];
            let dist = (d[0] * d[0] + d[1] * d[1]).sqrt().max(1e-300);
            let n = [d[0] / dist, d[1] / dist];
            let arm = p.radius[i] - 0.5 * (p.radius[i] + p.radius[j] - dist);
            ([pi[0] + n[0] * arm, pi[1] + n[1] * arm], n)
        };
        let pairs = self
            .contacts
            .contacts
            .iter()
            .zip(&self.pipe.contact_out)
            .filter(|(c, _)| c.law != crate::state::Law::Open)
            .map(|(c, o)| (c.i, c.j, o, ForceKind::Contact, Some(c.law)));
        let bonds = self
            .bonds
            .bonds
            .iter()
            .zip(&self.pipe.bond_out)
            .filter(|(b, _)| !b.broken)
            .map(|(b, o)| (b.i, b.j, o, ForceKind::ParallelBond, None));
        for (i, j, o, kind, law) in pairs.chain(bonds) {
            let (c, n) = point(i as usize, j as usize);
            f(ForceView {
                from: Some(i),
                on: j,
                point: c,
                force: o.f,
                normal: o.f[0] * n[0] + o.f[1] * n[1],
                kind,
                law,
            });
        }
        for (wc, fo) in self.wall_contacts.iter().zip(&self.pipe.wall_out) {
            if !wc.touching {
                continue;
            }
            let b = wc.ball as usize;
            let mag = (fo[0] * fo[0] + fo[1] * fo[1]).sqrt().max(1e-300);
            let n = [fo[0] / mag, fo[1] / mag];
            let r = p.radius[b];
            f(ForceView {
                from: None,
                on: wc.ball,
                point: [p.pos[b][0] - n[0] * r, p.pos[b][1] - n[1] * r],
                force: *fo,
                normal: mag,
                kind: ForceKind::Wall,
                law: None,
            });
        }
    }

    /// Number of intact parallel bonds.
    pub fn intact_bonds(&self) -> usize {
        self.bonds.intact()
    }

    /// Mean number of touching contacts per particle (ball–ball counted for both).
    pub fn coordination_number(&self) -> f64 {
        if self.particles.is_empty() {
            return 0.0;
        }
        2.0 * self.contacts.touching() as f64 / self.particles.len() as f64
    }

    /// Total weight-free check helper: the sum of all particle unbalanced forces.
    pub fn max_unbalanced_force(&self) -> f64 {
        self.particles
            .force
            .iter()
            .map(|f| (f[0] * f[0] + f[1] * f[1]).sqrt())
            .fold(0.0, f64::max)
    }

    /// Replaces the ball–ball contact state wholesale (genesis installs bonds this way).
    pub fn contacts_mut(&mut self) -> &mut ContactSet {
        self.needs_rebuild = true;
        &mut self.contacts
    }

    pub fn bonds_mut(&mut self) -> &mut BondSet {
        self.needs_rebuild = true;
        &mut self.bonds
    }
}

#[allow(clippy::too_many_arguments)]
fn crack_at(
    p: &ParticleSet,
    i: usize,
    j: usize,
    half_width: f64,
    kind: crate::state::CrackKind,
    bond: BondKind,
    step: u64,
    time: f64,
    load: f64,
) -> Crack {
    let (pi, pj) = (p.pos[i], p.pos[j]);
    let d = [pj[0] - pi[0], pj[1] - pi[1]];
    let dist = (d[0] * d[0] + d[1] * d[1]).sqrt().max(1e-300);
    let n = [d[0] / dist, d[1] / dist];
    let overlap = p.radius[i] + p.radius[j] - dist;
    let arm = p.radius[i] - 0.5 * overlap;
    Crack {
        kind,
        bond,
        position: [pi[0] + n[0] * arm, pi[1] + n[1] * arm],
        angle: n[0].atan2(-n[1]),
        length: 2.0 * half_width,
        particles: [p.id[i], p.id[j]],
        step,
        time,
        load,
    }
}
