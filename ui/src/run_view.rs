//! The run screen's state, accumulated from telemetry.
//!
//! Applying a message does the per-point work once (series for the charts, extrema for the
//! axes, particles sorted by colour) so that drawing a frame only borrows slices.

use crate::telemetry::{
    EnergyBalance, HistoryPoint, ParticleClass, ParticlePicture, RunStatus, Telemetry,
};

/// Running minimum and maximum of one axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extent {
    pub min: f64,
    pub max: f64,
}

impl Extent {
    const EMPTY: Extent = Extent {
        min: f64::INFINITY,
        max: f64::NEG_INFINITY,
    };

    fn include(&mut self, v: f64) {
        if v.is_finite() {
            self.min = self.min.min(v);
            self.max = self.max.max(v);
        }
    }

    /// True once a finite value was seen.
    pub fn is_set(&self) -> bool {
        self.min <= self.max
    }
}

/// Particle centres grouped by colour class, in the order they are painted (cracks last, so
/// they stay visible on top of the blocks).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ParticleLayers {
    pub x_range_mm: [f64; 2],
    pub y_range_mm: [f64; 2],
    pub upper: Vec<(f64, f64)>,
    pub lower: Vec<(f64, f64)>,
    pub tensile: Vec<(f64, f64)>,
    pub shear: Vec<(f64, f64)>,
}

impl ParticleLayers {
    fn from_picture(picture: ParticlePicture) -> Self {
        let mut layers = ParticleLayers {
            x_range_mm: picture.x_range_mm,
            y_range_mm: picture.y_range_mm,
            ..Default::default()
        };
        for p in picture.points {
            let layer = match p.class {
                ParticleClass::UpperBlock => &mut layers.upper,
                ParticleClass::LowerBlock => &mut layers.lower,
                ParticleClass::TensileCrack => &mut layers.tensile,
                ParticleClass::ShearCrack => &mut layers.shear,
            };
            layer.push((p.x_mm, p.y_mm));
        }
        layers
    }
}

/// Everything the run screen shows.
#[derive(Debug, Clone, PartialEq)]
pub struct RunView {
    /// What is being run: preset name and normal stress, or the output folder of a past run.
    pub title: String,
    pub history: Vec<HistoryPoint>,
    /// (shear displacement mm, shear stress MPa), for the first chart.
    pub stress_series: Vec<(f64, f64)>,
    /// (shear displacement mm, normal displacement mm), for the second chart.
    pub dilation_series: Vec<(f64, f64)>,
    pub shear_disp: Extent,
    pub shear_stress: Extent,
    pub normal_disp: Extent,
    /// Peak shear stress so far and the shear displacement where it occurred.
    pub peak: Option<(f64, f64)>,
    /// The x axis of both charts reaches at least this far (the run's target).
    pub max_shear_disp_mm: f64,
    pub tensile_cracks: u64,
    pub shear_cracks: u64,
    pub steps_per_second: f64,
    pub sim_time_s: f64,
    pub step: u64,
    pub progress: f64,
    pub eta_s: Option<f64>,
    pub energy: Option<EnergyBalance>,
    pub particles: Option<ParticleLayers>,
    pub status: RunStatus,
    /// Messages that did not fit the history (a gap), kept for the status line.
    pub dropped_messages: u64,
}

impl RunView {
    pub fn new(title: impl Into<String>, max_shear_disp_mm: f64) -> Self {
        RunView {
            title: title.into(),
            history: Vec::new(),
            stress_series: Vec::new(),
            dilation_series: Vec::new(),
            shear_disp: Extent::EMPTY,
            shear_stress: Extent::EMPTY,
            normal_disp: Extent::EMPTY,
            peak: None,
            max_shear_disp_mm,
            tensile_cracks: 0,
            shear_cracks: 0,
            steps_per_second: 0.0,
            sim_time_s: 0.0,
            step: 0,
            progress: 0.0,
            eta_s: None,
            energy: None,
            particles: None,
            status: RunStatus::Running,
            dropped_messages: 0,
        }
    }

    /// Folds one telemetry message in (see [`Telemetry`] for the history rule).
    pub fn apply(&mut self, t: Telemetry) {
        let len = self.history.len();
        if t.history_start > len {
            self.dropped_messages += 1;
        } else {
            if t.history_start < len {
                self.truncate_history(t.history_start);
            }
            for p in &t.history {
                self.push_point(*p);
            }
        }
        self.tensile_cracks = t.tensile_cracks;
        self.shear_cracks = t.shear_cracks;
        self.steps_per_second = t.steps_per_second;
        self.sim_time_s = t.sim_time_s;
        self.step = t.step;
        self.progress = t.progress.clamp(0.0, 1.0);
        self.eta_s = t.eta_s;
        if t.energy.is_some() {
            self.energy = t.energy;
        }
        if let Some(picture) = t.particles {
            self.particles = Some(ParticleLayers::from_picture(picture));
        }
        self.status = t.status;
    }

    fn push_point(&mut self, p: HistoryPoint) {
        self.history.push(p);
        self.stress_series
            .push((p.shear_disp_mm, p.shear_stress_mpa));
        self.dilation_series
            .push((p.shear_disp_mm, p.normal_disp_mm));
        self.shear_disp.include(p.shear_disp_mm);
        self.shear_stress.include(p.shear_stress_mpa);
        self.normal_disp.include(p.normal_disp_mm);
        if p.shear_stress_mpa.is_finite()
            && self.peak.is_none_or(|(tau, _)| p.shear_stress_mpa > tau)
        {
            self.peak = Some((p.shear_stress_mpa, p.shear_disp_mm));
        }
    }

    /// Rare (a reloaded checkpoint), so the extrema are simply recomputed.
    fn truncate_history(&mut self, len: usize) {
        let kept: Vec<HistoryPoint> = self.history[..len].to_vec();
        self.history.clear();
        self.stress_series.clear();
        self.dilation_series.clear();
        self.shear_disp = Extent::EMPTY;
        self.shear_stress = Extent::EMPTY;
        self.normal_disp = Extent::EMPTY;
        self.peak = None;
        for p in kept {
            self.push_point(p);
        }
    }

    /// The last recorded normal stress, which moves under CNS.
    pub fn normal_stress_mpa(&self) -> Option<f64> {
        self.history.last().map(|p| p.normal_stress_mpa)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(x: f64, tau: f64) -> HistoryPoint {
        HistoryPoint {
            shear_disp_mm: x,
            shear_stress_mpa: tau,
            normal_disp_mm: x * 0.1,
            normal_stress_mpa: 1.0,
        }
    }

    fn message(start: usize, points: &[(f64, f64)]) -> Telemetry {
        Telemetry {
            history_start: start,
            history: points.iter().map(|&(x, t)| point(x, t)).collect(),
            ..Default::default()
        }
    }

    #[test]
    fn increments_append_and_track_the_peak() {
        let mut view = RunView::new("t", 5.0);
        view.apply(message(0, &[(0.0, 0.0), (0.5, 1.5)]));
        view.apply(message(2, &[(1.0, 2.5), (1.5, 2.0)]));
        assert_eq!(view.history.len(), 4);
        assert_eq!(view.peak, Some((2.5, 1.0)));
        assert_eq!(view.shear_stress.max, 2.5);
        assert_eq!(view.stress_series[3], (1.5, 2.0));
    }

    #[test]
    fn a_resent_history_replaces_the_old_one() {
        let mut view = RunView::new("t", 5.0);
        view.apply(message(0, &[(0.0, 0.0), (0.5, 3.0), (1.0, 2.0)]));
        view.apply(message(1, &[(0.4, 1.0)]));
        assert_eq!(view.history.len(), 2);
        assert_eq!(view.peak, Some((1.0, 0.4)));
        assert_eq!(view.shear_stress.max, 1.0);
    }

    #[test]
    fn a_gap_is_ignored_and_counted() {
        let mut view = RunView::new("t", 5.0);
        view.apply(message(0, &[(0.0, 0.0)]));
        view.apply(message(5, &[(2.0, 9.0)]));
        assert_eq!(view.history.len(), 1);
        assert_eq!(view.dropped_messages, 1);
    }

    #[test]
    fn pictures_and_energy_persist_when_a_message_omits_them() {
        let mut view = RunView::new("t", 5.0);
        let mut first = message(0, &[]);
        first.energy = Some(EnergyBalance {
            kinetic_j: 1.0,
            ..Default::default()
        });
        first.particles = Some(ParticlePicture {
            x_range_mm: [0.0, 10.0],
            y_range_mm: [0.0, 5.0],
            points: vec![crate::telemetry::ParticlePoint {
                x_mm: 1.0,
                y_mm: 2.0,
                class: ParticleClass::TensileCrack,
            }],
        });
        view.apply(first);
        view.apply(message(0, &[]));
        assert_eq!(view.energy.map(|e| e.kinetic_j), Some(1.0));
        assert_eq!(view.particles.as_ref().map(|p| p.tensile.len()), Some(1));
    }
}
