//! Engine state → the ui's [`Telemetry`]: history as increments, a decimated picture of
//! the joint band, the energy ledger, pace and ETA. (The ui crate's `telemetry` module
//! holds the plain types; this one fills them.)
//!
//! Cracks are those of the shear phase, as the history counts them (bonds broken while the
//! specimen was made and consolidated are left out, as in `snapshot::shear_frame`), and are
//! drawn where their two particles are now, so a crack rides along with the upper block.

use std::time::{Duration, Instant};

use crate::app::progress::Pace;
use shearbox::labs::cost::{self, RunCost};
use shearbox::labs::direct_shear::{DirectShear, Phase, ShearRecord};
use shearbox::specimens::UPPER;
use shearbox::state::{Crack, CrackKind};
use shearbox::step::EnergyLedger;
use shearbox_ui::{
    EnergyBalance, HistoryPoint, ParticleClass, ParticlePicture, ParticlePoint, RunStatus,
    Telemetry,
};

/// About this many particle dots in a picture: a braille canvas of 60 × 25 cells shows
/// 120 × 100 dots, and the joint band covers a third of it.
pub const PICTURE_CELLS: usize = 4000;

/// The picture is rebuilt at most this often while the run goes (and at once on a pause,
/// a single step or the end).
pub const PICTURE_EVERY: Duration = Duration::from_secs(1);

/// The band shown around the joint, as a fraction of the specimen height either side of
/// the trace (14 mm for the study's 40 mm specimen): at a terminal's resolution a thinner
/// band would leave most of the canvas blank, as the picture keeps its aspect.
pub const BAND_FRACTION: f64 = 0.35;

const MM_PER_M: f64 = 1e3;

/// A shear record as the direct shear layout plots it: shear stress and normal
/// displacement against shear displacement, the normal stress as the panel's level.
pub fn history_point(r: &ShearRecord) -> HistoryPoint {
    HistoryPoint {
        x: r.shear_disp_mm,
        y1: r.shear_stress_mpa,
        y2: r.normal_disp_mm,
        level: r.normal_stress_mpa,
    }
}

/// How much of the history the interface already has.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct HistoryCursor {
    sent: usize,
}

impl HistoryCursor {
    /// The records since the last call, and the index of the first. A history shorter than
    /// what was sent (a reloaded checkpoint) is sent again whole.
    pub fn take(&mut self, history: &[ShearRecord]) -> (usize, Vec<HistoryPoint>) {
        if history.len() < self.sent {
            self.sent = 0;
        }
        let start = self.sent;
        self.sent = history.len();
        (start, history[start..].iter().map(history_point).collect())
    }
}

/// A world window, in metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Window {
    pub x: [f64; 2],
    pub y: [f64; 2],
}

impl Window {
    fn contains(&self, p: [f64; 2]) -> bool {
        p[0] >= self.x[0] && p[0] <= self.x[1] && p[1] >= self.y[0] && p[1] <= self.y[1]
    }
}

/// The joint band of a test: the trace's height range widened by `BAND_FRACTION` of the
/// specimen height, across the trace and as far right as the upper block has moved.
pub fn band_window(test: &DirectShear) -> Window {
    let h = BAND_FRACTION * test.spec.specimen.height_mm / MM_PER_M;
    let u = test.shear_disp_mm().max(0.0) / MM_PER_M;
    let (mut x, mut y) = (
        [f64::INFINITY, f64::NEG_INFINITY],
        [f64::INFINITY, f64::NEG_INFINITY],
    );
    for p in &test.trace {
        x = [x[0].min(p[0]), x[1].max(p[0])];
        y = [y[0].min(p[1]), y[1].max(p[1])];
    }
    if !(x[0].is_finite() && y[0].is_finite()) {
        let l = test.spec.specimen.length_mm / MM_PER_M;
        let mid = 0.5 * test.spec.specimen.height_mm / MM_PER_M;
        (x, y) = ([0.0, l], [mid, mid]);
    }
    Window {
        x: [x[0], x[1] + u],
        y: [y[0] - h, y[1] + h],
    }
}

/// What a picture is made of: particle centres with their block and stable id, and the
/// crack log.
pub struct PictureSource<'a> {
    pub pos: &'a [[f64; 2]],
    pub group: &'a [u16],
    pub id: &'a [u32],
    pub cracks: &'a [Crack],
    /// Only cracks formed at or after this step.
    pub cracks_from_step: u64,
}

impl<'a> PictureSource<'a> {
    /// The test's particles and its shear-phase cracks (none before shearing starts).
    pub fn of(test: &'a DirectShear) -> Self {
        let p = &test.sim.particles;
        PictureSource {
            pos: &p.pos,
            group: &p.group,
            id: &p.id,
            cracks: &test.sim.cracks.cracks,
            cracks_from_step: test.history.first().map_or(u64::MAX, |r| r.step),
        }
    }
}

/// The particles in `window` decimated to at most one dot per block in each cell of a grid
/// of about `cells` cells (so the blocks keep their outline and the joint both edges), and
/// every crack in the window, as the ui wants them (mm).
pub fn picture(src: &PictureSource, window: Window, cells: usize) -> ParticlePicture {
    let (w, h) = (window.x[1] - window.x[0], window.y[1] - window.y[0]);
    let mut points = Vec::new();
    if w > 0.0 && h > 0.0 && cells > 0 {
        let side = (w * h / cells as f64).sqrt();
        let nx = ((w / side).floor() as usize).max(1);
        let ny = ((h / side).floor() as usize).max(1);
        // One bit per block class in each cell.
        let mut taken = vec![0u8; nx * ny];
        for (q, g) in src.pos.iter().zip(src.group) {
            if !window.contains(*q) {
                continue;
            }
            let ix = (((q[0] - window.x[0]) / w * nx as f64) as usize).min(nx - 1);
            let iy = (((q[1] - window.y[0]) / h * ny as f64) as usize).min(ny - 1);
            let (bit, class) = if *g == UPPER {
                (1, ParticleClass::UpperBlock)
            } else {
                (2, ParticleClass::LowerBlock)
            };
            let cell = &mut taken[iy * nx + ix];
            if *cell & bit == 0 {
                *cell |= bit;
                points.push(point(*q, class));
            }
        }
    }
    points.extend(crack_points(src, window));
    ParticlePicture {
        x_range_mm: [window.x[0] * MM_PER_M, window.x[1] * MM_PER_M],
        y_range_mm: [window.y[0] * MM_PER_M, window.y[1] * MM_PER_M],
        points,
    }
}

fn point(q: [f64; 2], class: ParticleClass) -> ParticlePoint {
    ParticlePoint {
        x_mm: q[0] * MM_PER_M,
        y_mm: q[1] * MM_PER_M,
        class,
    }
}

fn crack_class(kind: CrackKind) -> ParticleClass {
    match kind {
        CrackKind::Tensile => ParticleClass::TensileCrack,
        CrackKind::Shear => ParticleClass::ShearCrack,
    }
}

/// Every crack in the window, at the midpoint of its two particles' present centres (where
/// it was recorded if a particle is gone).
fn crack_points(src: &PictureSource, window: Window) -> Vec<ParticlePoint> {
    let shown = || src.cracks.iter().filter(|c| c.step >= src.cracks_from_step);
    if shown().next().is_none() {
        return Vec::new();
    }
    let index_of = shearbox::state::particles::index_of_ids(src.id, 0);
    let at = |id: u32| {
        index_of
            .get(id as usize)
            .filter(|&&k| k != u32::MAX)
            .and_then(|&k| src.pos.get(k as usize))
    };
    shown()
        .filter_map(|c| {
            let q = match (at(c.particles[0]), at(c.particles[1])) {
                (Some(a), Some(b)) => [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])],
                _ => c.position,
            };
            window.contains(q).then(|| point(q, crack_class(c.kind)))
        })
        .collect()
}

/// The ledger as the ui shows it; none until the engine tracks energy.
pub fn energy_balance(e: &EnergyLedger) -> Option<EnergyBalance> {
    e.started.then(|| EnergyBalance {
        kinetic_j: e.kinetic,
        strain_j: e.strain,
        friction_j: e.friction,
        damping_j: e.damping,
        boundary_work_j: e.boundary,
        fracture_j: e.fracture,
        joint_formation_j: e.joint_formation,
        relative_error: e.relative_error(),
    })
}

/// Builds the messages of one live run.
#[derive(Debug, Clone)]
pub struct Reporter {
    pub cursor: HistoryCursor,
    pub pace: Pace,
    last_picture: Option<Instant>,
    /// The run's cost model on its built specimen: the ETA is each phase's remaining
    /// steps (`labs::cost::remaining_steps`) at the last measured step rate.
    cost: RunCost,
    last_rate: f64,
}

impl Reporter {
    pub fn new(test: &DirectShear) -> Self {
        Reporter {
            cursor: HistoryCursor::default(),
            pace: Pace::new(test.sim.steps),
            last_picture: None,
            cost: RunCost::with_timestep(&test.spec, test.sim.particles.len(), test.sim.dt),
            last_rate: 0.0,
        }
    }

    /// One message: the new history, counters and, when due or `picture_now`, a picture.
    pub fn report(
        &mut self,
        test: &DirectShear,
        status: RunStatus,
        picture_now: bool,
    ) -> Telemetry {
        let (history_start, history) = self.cursor.take(&test.history);
        let picture_due = picture_now
            || self
                .last_picture
                .is_none_or(|t| t.elapsed() >= PICTURE_EVERY);
        let particles = picture_due.then(|| {
            self.last_picture = Some(Instant::now());
            picture(&PictureSource::of(test), band_window(test), PICTURE_CELLS)
        });
        let last = test.history.last();
        let progress = test.progress();
        let running = status == RunStatus::Running;
        let rate = self.pace.rate(test.sim.steps, running);
        if rate > 0.0 {
            self.last_rate = rate;
        }
        Telemetry {
            history_start,
            history,
            tensile_cracks: last.map_or(0, |r| r.cracks_tensile),
            shear_cracks: last.map_or(0, |r| r.cracks_shear),
            steps_per_second: rate,
            sim_time_s: test.sim.time,
            step: test.sim.steps,
            progress,
            eta_s: if test.phase == Phase::Finished {
                Some(0.0)
            } else {
                (self.last_rate > 0.0)
                    .then(|| cost::remaining_steps(test, &self.cost) / self.last_rate)
            },
            energy: energy_balance(&test.sim.energy),
            particles,
            status,
            peak: shear_peak(&test.history),
            ..Default::default()
        }
    }
}

/// The panel's peak by the summary's definition (`measure::shear_curve`): (τ, u).
pub fn shear_peak(h: &[ShearRecord]) -> Option<(f64, f64)> {
    if h.is_empty() {
        return None;
    }
    let m = shearbox::labs::direct_shear::curve_metrics(h);
    Some((m.peak_shear_stress_mpa, m.shear_disp_at_peak_mm))
}

#[cfg(test)]
mod tests {
    use super::*;
    use shearbox::state::cracks::BondKind;

    fn record(u: f64) -> ShearRecord {
        ShearRecord {
            shear_disp_mm: u,
            shear_stress_mpa: 2.0 * u,
            normal_disp_mm: -0.1 * u,
            normal_stress_mpa: 1.0,
            ..Default::default()
        }
    }

    #[test]
    fn history_goes_out_once_in_order() {
        let mut history: Vec<ShearRecord> = (0..3).map(|i| record(i as f64)).collect();
        let mut cursor = HistoryCursor::default();
        let (start, points) = cursor.take(&history);
        assert_eq!((start, points.len()), (0, 3));
        assert_eq!(points[2].y1, 4.0);
        assert_eq!(points[2].y2, -0.2);
        assert_eq!(
            cursor.take(&history),
            (3, vec![]),
            "nothing new, nothing sent"
        );
        history.extend((3..5).map(|i| record(i as f64)));
        let (start, points) = cursor.take(&history);
        assert_eq!(start, 3);
        assert_eq!(points.iter().map(|p| p.x).collect::<Vec<_>>(), [3.0, 4.0]);
        // A reloaded checkpoint holds less than was sent: the whole history goes again.
        history.truncate(2);
        let (start, points) = cursor.take(&history);
        assert_eq!((start, points.len()), (0, 2));
        assert_eq!(cursor.take(&history), (2, vec![]));
    }

    #[test]
    fn increments_rebuild_the_whole_history_in_the_ui() {
        let mut view = shearbox_ui::RunView::new("t", super::super::scene_form::run_layout(5.0));
        let mut history = Vec::new();
        let mut cursor = HistoryCursor::default();
        for i in 0..50 {
            history.push(record(0.1 * i as f64));
            if i % 7 == 0 {
                let (history_start, history) = cursor.take(&history);
                view.apply(Telemetry {
                    history_start,
                    history,
                    ..Default::default()
                });
            }
        }
        let (history_start, rest) = cursor.take(&history);
        view.apply(Telemetry {
            history_start,
            history: rest,
            ..Default::default()
        });
        assert_eq!(view.history.len(), 50);
        assert_eq!(view.dropped_messages, 0);
        assert_eq!(view.history[49], history_point(&history[49]));
    }

    fn crack(kind: CrackKind, particles: [u32; 2], step: u64) -> Crack {
        Crack {
            kind,
            bond: BondKind::Parallel,
            position: [-1.0, -1.0],
            angle: 0.0,
            length: 1e-4,
            particles,
            step,
            time: 0.0,
            load: 0.0,
        }
    }

    /// A 100 × 40 mm block of 100 × 40 particles, the upper half group 1.
    fn grid() -> (Vec<[f64; 2]>, Vec<u16>, Vec<u32>) {
        let mut pos = Vec::new();
        let mut group = Vec::new();
        for j in 0..40 {
            for i in 0..100 {
                pos.push([(i as f64 + 0.5) * 1e-3, (j as f64 + 0.5) * 1e-3]);
                group.push(if j >= 20 { UPPER } else { 0 });
            }
        }
        // Stable ids in reverse, so a crack's ids are not its particles' indices.
        let id = (0..pos.len() as u32).rev().collect();
        (pos, group, id)
    }

    #[test]
    fn decimation_thins_particles_but_keeps_every_crack() {
        let (pos, group, id) = grid();
        let n = pos.len() as u32;
        // Index k has id n-1-k. Cracks between horizontal neighbours along the joint.
        let cracks: Vec<Crack> = (0..300)
            .map(|i| {
                let k = 19 * 100 + (i % 99);
                let kind = if i % 3 == 0 {
                    CrackKind::Shear
                } else {
                    CrackKind::Tensile
                };
                crack(kind, [n - 1 - k, n - 2 - k], 10 + i as u64)
            })
            .collect();
        let src = PictureSource {
            pos: &pos,
            group: &group,
            id: &id,
            cracks: &cracks,
            cracks_from_step: 0,
        };
        let window = Window {
            x: [0.0, 0.1],
            y: [0.01, 0.03],
        };
        let pic = picture(&src, window, 500);
        let count = |c: ParticleClass| pic.points.iter().filter(|p| p.class == c).count();
        let (upper, lower) = (
            count(ParticleClass::UpperBlock),
            count(ParticleClass::LowerBlock),
        );
        // 2 000 particles in the band, about 500 cells, one dot per block per cell.
        assert!(upper + lower <= 2 * 500, "{upper} + {lower}");
        assert!(upper >= 200 && lower >= 200, "{upper} / {lower}");
        assert_eq!(count(ParticleClass::TensileCrack), 200);
        assert_eq!(count(ParticleClass::ShearCrack), 100);
        // Placed between the two particles' present centres, in mm.
        let first = pic
            .points
            .iter()
            .find(|p| p.class == ParticleClass::ShearCrack)
            .unwrap();
        assert!((first.x_mm - 1.0).abs() < 1e-9 && (first.y_mm - 19.5).abs() < 1e-9);
        assert_eq!(pic.x_range_mm, [0.0, 100.0]);
        assert_eq!(pic.y_range_mm, [10.0, 30.0]);
        for p in &pic.points {
            assert!((10.0..=30.0).contains(&p.y_mm), "{p:?} outside the band");
        }
    }

    #[test]
    fn cracks_before_the_shear_phase_and_outside_the_band_are_left_out() {
        let (pos, group, id) = grid();
        let n = pos.len() as u32;
        let cracks = vec![
            crack(CrackKind::Tensile, [n - 1 - 1950, n - 1 - 1951], 5),
            crack(CrackKind::Tensile, [n - 1 - 1950, n - 1 - 1951], 50),
            // Near the bottom, outside the band.
            crack(CrackKind::Shear, [n - 1 - 10, n - 1 - 11], 60),
            // A particle that left the model: drawn where it was recorded, outside.
            crack(CrackKind::Shear, [n + 5, n - 1 - 1951], 70),
        ];
        let src = PictureSource {
            pos: &pos,
            group: &group,
            id: &id,
            cracks: &cracks,
            cracks_from_step: 20,
        };
        let window = Window {
            x: [0.0, 0.1],
            y: [0.01, 0.03],
        };
        let pic = picture(&src, window, 100);
        let cracks: Vec<_> = pic
            .points
            .iter()
            .filter(|p| {
                matches!(
                    p.class,
                    ParticleClass::TensileCrack | ParticleClass::ShearCrack
                )
            })
            .collect();
        assert_eq!(cracks.len(), 1, "{cracks:?}");
        assert_eq!(cracks[0].class, ParticleClass::TensileCrack);
    }

    #[test]
    fn an_empty_or_degenerate_window_has_no_particle_dots() {
        let (pos, group, id) = grid();
        let src = PictureSource {
            pos: &pos,
            group: &group,
            id: &id,
            cracks: &[],
            cracks_from_step: 0,
        };
        let flat = Window {
            x: [0.0, 0.1],
            y: [0.02, 0.02],
        };
        assert!(picture(&src, flat, 100).points.is_empty());
        let wide = Window {
            x: [0.0, 0.1],
            y: [0.0, 0.04],
        };
        assert!(picture(&src, wide, 0).points.is_empty());
        // One cell: one dot per block.
        assert_eq!(picture(&src, wide, 1).points.len(), 2);
    }

    #[test]
    fn energy_is_absent_until_tracked() {
        let mut e = EnergyLedger::default();
        assert_eq!(energy_balance(&e), None);
        e.started = true;
        e.boundary = 2.0;
        e.strain = 1.0;
        e.friction = 0.5;
        e.damping = 0.5;
        let b = energy_balance(&e).unwrap();
        assert_eq!(b.boundary_work_j, 2.0);
        assert!(b.relative_error.abs() < 1e-12);
    }
}
