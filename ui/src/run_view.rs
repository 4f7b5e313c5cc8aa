//! The run screen's state, accumulated from telemetry.
//!
//! Applying a message does the per-point work once (series for the charts, extrema for the
//! axes, particles sorted by colour) so that drawing a frame only borrows slices.

use crate::layout::RunLayout;
use crate::telemetry::{
    EnergyBalance, HistoryPoint, ParticleClass, ParticlePicture, Readout, RunStatus, Telemetry,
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
    /// Chart titles, readout names, panels and keys of this kind of run.
    pub layout: RunLayout,
    pub history: Vec<HistoryPoint>,
    /// (x, y1), for the first chart.
    pub first_series: Vec<(f64, f64)>,
    /// (x, y2), for the second chart.
    pub second_series: Vec<(f64, f64)>,
    pub x: Extent,
    pub y1: Extent,
    pub y2: Extent,
    /// Peak of `y1` so far and the `x` where it occurred: the binary's own when its
    /// telemetry carries one (`Telemetry::peak`), else the running maximum of the points.
    pub peak: Option<(f64, f64)>,
    /// Whether `peak` came from the binary (and is no longer tracked point by point).
    reported_peak: bool,
    pub tensile_cracks: u64,
    pub shear_cracks: u64,
    pub steps_per_second: f64,
    pub sim_time_s: f64,
    pub step: u64,
    pub progress: f64,
    pub eta_s: Option<f64>,
    pub energy: Option<EnergyBalance>,
    pub particles: Option<ParticleLayers>,
    pub result: Option<Vec<Readout>>,
    pub status: RunStatus,
    /// Messages that did not fit the history (a gap), kept for the status line.
    pub dropped_messages: u64,
    /// Digits typed while paused: the next `s` takes this many steps.
    pub step_count: Option<u64>,
}

impl RunView {
    pub fn new(title: impl Into<String>, layout: RunLayout) -> Self {
        RunView {
            title: title.into(),
            layout,
            history: Vec::new(),
            first_series: Vec::new(),
            second_series: Vec::new(),
            x: Extent::EMPTY,
            y1: Extent::EMPTY,
            y2: Extent::EMPTY,
            peak: None,
            reported_peak: false,
            tensile_cracks: 0,
            shear_cracks: 0,
            steps_per_second: 0.0,
            sim_time_s: 0.0,
            step: 0,
            progress: 0.0,
            eta_s: None,
            energy: None,
            particles: None,
            result: None,
            status: RunStatus::Running,
            dropped_messages: 0,
            step_count: None,
        }
    }

    /// Folds one telemetry message in (see [`Telemetry`] for the history rule).
    pub fn apply(&mut self, t: Telemetry) {
        if let Some(title) = t.title {
            self.title = title;
        }
        if let Some(layout) = t.layout {
            self.layout = layout;
        }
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
        if let Some(peak) = t.peak {
            self.peak = Some(peak);
            self.reported_peak = true;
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
        if t.result.is_some() {
            self.result = t.result;
        }
        self.status = t.status;
    }

    fn push_point(&mut self, p: HistoryPoint) {
        self.history.push(p);
        self.first_series.push((p.x, p.y1));
        self.second_series.push((p.x, p.y2));
        self.x.include(p.x);
        self.y1.include(p.y1);
        self.y2.include(p.y2);
        if !self.reported_peak && p.y1.is_finite() && self.peak.is_none_or(|(y, _)| p.y1 > y) {
            self.peak = Some((p.y1, p.x));
        }
    }

    /// Rare (a reloaded checkpoint), so the extrema are simply recomputed.
    fn truncate_history(&mut self, len: usize) {
        let kept: Vec<HistoryPoint> = self.history[..len].to_vec();
        self.history.clear();
        self.first_series.clear();
        self.second_series.clear();
        self.x = Extent::EMPTY;
        self.y1 = Extent::EMPTY;
        self.y2 = Extent::EMPTY;
        self.peak = None;
        self.reported_peak = false;
        for p in kept {
            self.push_point(p);
        }
    }

    /// The last recorded `level` (the normal stress of a shear test, which moves under CNS).
    pub fn level(&self) -> Option<f64> {
        self.history.last().map(|p| p.level)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::form::shear_form::run_layout as shear_layout;

    fn point(x: f64, tau: f64) -> HistoryPoint {
        HistoryPoint {
            x,
            y1: tau,
            y2: x * 0.1,
            level: 1.0,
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
        let mut view = RunView::new("t", shear_layout(5.0));
        view.apply(message(0, &[(0.0, 0.0), (0.5, 1.5)]));
        view.apply(message(2, &[(1.0, 2.5), (1.5, 2.0)]));
        assert_eq!(view.history.len(), 4);
        assert_eq!(view.peak, Some((2.5, 1.0)));
        assert_eq!(view.y1.max, 2.5);
        assert_eq!(view.first_series[3], (1.5, 2.0));
    }

    #[test]
    fn a_resent_history_replaces_the_old_one() {
        let mut view = RunView::new("t", shear_layout(5.0));
        view.apply(message(0, &[(0.0, 0.0), (0.5, 3.0), (1.0, 2.0)]));
        view.apply(message(1, &[(0.4, 1.0)]));
        assert_eq!(view.history.len(), 2);
        assert_eq!(view.peak, Some((1.0, 0.4)));
        assert_eq!(view.y1.max, 1.0);
    }

    #[test]
    fn a_gap_is_ignored_and_counted() {
        let mut view = RunView::new("t", shear_layout(5.0));
        view.apply(message(0, &[(0.0, 0.0)]));
        view.apply(message(5, &[(2.0, 9.0)]));
        assert_eq!(view.history.len(), 1);
        assert_eq!(view.dropped_messages, 1);
    }

    #[test]
    fn title_layout_and_result_replace_the_old_ones_and_persist() {
        let mut view = RunView::new("out/x", RunLayout::default());
        let lab = RunLayout {
            second_chart: None,
            energy: false,
            ..shear_layout(0.0)
        };
        view.apply(Telemetry {
            title: Some("uniaxial compression".into()),
            layout: Some(lab.clone()),
            result: Some(vec![Readout::new("UCS", "27.4 MPa")]),
            ..message(0, &[(0.0, 0.0)])
        });
        view.apply(message(1, &[(0.1, 1.0)]));
        assert_eq!(view.title, "uniaxial compression");
        assert_eq!(view.layout, lab);
        assert_eq!(
            view.result.as_ref().map(|r| r[0].value.as_str()),
            Some("27.4 MPa")
        );
        assert_eq!(view.history.len(), 2, "a layout does not reset the history");
    }

    #[test]
    fn pictures_and_energy_persist_when_a_message_omits_them() {
        let mut view = RunView::new("t", shear_layout(5.0));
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

    #[test]
    fn a_peak_from_the_binary_replaces_the_running_maximum() {
        // A shear test's summary reads its peak from the filtered curve; the panel must
        // show that number, not the largest single sample of the points.
        let mut view = RunView::new("t", shear_layout(5.0));
        let point = |x: f64, y1: f64| HistoryPoint {
            x,
            y1,
            ..HistoryPoint::default()
        };
        view.apply(Telemetry {
            history: vec![point(0.1, 1.0), point(0.2, 1.3), point(0.3, 1.1)],
            peak: Some((1.15, 0.22)),
            ..Default::default()
        });
        assert_eq!(view.peak, Some((1.15, 0.22)));
        view.apply(Telemetry {
            history_start: 3,
            history: vec![point(0.4, 1.4)],
            ..Default::default()
        });
        assert_eq!(
            view.peak,
            Some((1.15, 0.22)),
            "a later raw sample does not override it"
        );
    }
}
