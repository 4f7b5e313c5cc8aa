//! A study that must end by a given time: a cluster job's wall-time limit, or a session
//! whose machine goes away (docs/studies/cluster.md, "Time limits").
//!
//! At the limit every run in flight writes its checkpoint and stops, as on Ctrl-C; where
//! checkpoints outlive the job (a shared file system) the next call continues them. Where
//! they do not (node-local scratch, a machine that is discarded), a run cut at the limit
//! is work lost, so `only_what_fits` also keeps the runner from starting a run, from
//! scratch, that the cost model (`labs::cost`) says cannot finish in the time left: it
//! takes the next one in plan order that can, so a study listed cheapest first fills the
//! end of the job with the runs that fit.
//!
//! The prediction is the cost model's wall time at the packing rate measured on the run's
//! own thread pool when its worker starts (the workers measure at once, so each sees the
//! others' load), times a factor: `FIRST_MARGIN` until a run started in this call has
//! finished, then what the finished runs took over what they were predicted to take.

use std::time::{Duration, Instant};

use crate::labs::cost::RunCost;
use crate::labs::direct_shear::ShearSpec;

/// The factor on the cost model before any run of this call has finished. The model's
/// phases were measured within 10% (particles, Δt, shear steps) and 1.3× (the servo's
/// consolidation, a few per cent of a run; docs/cost.md), and the rate it is scaled by is
/// a moment's (a second of a benchmark packing) on a host whose rate swings by 20–40%;
/// so the first runs start only if they fit with a quarter to spare. It guards only those:
/// from the first finished run on, what runs took replaces it. Too large a margin costs
/// little (a cheaper run goes first), too small the run cut at the limit.
pub const FIRST_MARGIN: f64 = 1.25;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeLimit {
    /// When the runs in flight are stopped (each writes its checkpoint).
    pub until: Instant,
    /// Start a run from scratch only if it is predicted to finish by `until`.
    pub only_what_fits: bool,
}

impl TimeLimit {
    pub fn after(limit: Duration, only_what_fits: bool) -> TimeLimit {
        TimeLimit {
            until: Instant::now() + limit,
            only_what_fits,
        }
    }

    pub fn left_s(&self) -> f64 {
        self.until
            .saturating_duration_since(Instant::now())
            .as_secs_f64()
    }

    pub fn reached(&self) -> bool {
        Instant::now() >= self.until
    }
}

/// The cost model's wall time of one run (s) at `packing_rate` (particle-steps/s of the
/// benchmark packing), without its genesis when its specimen is ready (stored or built
/// by another run of the study).
pub fn model_seconds(spec: &ShearSpec, packing_rate: f64, specimen_ready: bool) -> f64 {
    let mut cost = RunCost::estimate(spec);
    if specimen_ready {
        cost.genesis = Default::default();
    }
    cost.wall_seconds(packing_rate)
}

/// What this call has learnt of the model's accuracy: the runs it started from scratch
/// and finished, the model's wall time of each and the one measured.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Calibration {
    predicted_s: f64,
    measured_s: f64,
}

impl Calibration {
    pub fn record(&mut self, predicted_s: f64, measured_s: f64) {
        if predicted_s.is_finite() && predicted_s > 0.0 && measured_s.is_finite() {
            self.predicted_s += predicted_s;
            self.measured_s += measured_s;
        }
    }

    /// The factor on the model: measured over modelled once a run has finished.
    pub fn factor(&self) -> f64 {
        if self.predicted_s > 0.0 {
            (self.measured_s / self.predicted_s).max(1e-3)
        } else {
            FIRST_MARGIN
        }
    }

    /// The predicted wall time of a run the model gives `model_s` (s).
    pub fn predict(&self, model_s: f64) -> f64 {
        model_s * self.factor()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Quality, presets};

    fn spec(quality: Quality) -> ShearSpec {
        let mut s = presets::preset("default").unwrap();
        s.quality = quality;
        s.resolve("default").unwrap()
    }

    #[test]
    fn the_factor_is_the_margin_until_runs_finish_then_their_measured_ratio() {
        let mut c = Calibration::default();
        assert_eq!(c.predict(100.0), 100.0 * FIRST_MARGIN);
        c.record(100.0, 130.0);
        c.record(300.0, 270.0);
        // Σ measured / Σ predicted = 400 / 400.
        assert_eq!(c.factor(), 1.0);
        c.record(100.0, 300.0);
        assert!((c.predict(50.0) - 50.0 * 700.0 / 500.0).abs() < 1e-12);
        // A run without a prediction teaches nothing.
        c.record(0.0, 1e6);
        c.record(f64::NAN, 1.0);
        assert!((c.factor() - 1.4).abs() < 1e-12);
    }

    #[test]
    fn a_ready_specimen_takes_the_genesis_out_of_the_prediction() {
        let s = spec(Quality::Draft);
        let rate = 3.0e6;
        let whole = model_seconds(&s, rate, false);
        let mounted = model_seconds(&s, rate, true);
        let mut cost = RunCost::estimate(&s);
        assert!((whole - cost.wall_seconds(rate)).abs() < 1e-9 * whole);
        cost.genesis = Default::default();
        assert!((mounted - cost.wall_seconds(rate)).abs() < 1e-9 * mounted);
        assert!(mounted < whole && mounted > 0.0);
        // At standard size a run costs more (8× the disks at a third of the step).
        assert!(model_seconds(&spec(Quality::Standard), rate, true) > 10.0 * mounted);
    }

    #[test]
    fn a_limit_in_the_past_is_reached_and_leaves_nothing() {
        let t = TimeLimit::after(Duration::ZERO, true);
        assert!(t.reached());
        assert_eq!(t.left_s(), 0.0);
        let later = TimeLimit::after(Duration::from_secs(3600), false);
        assert!(!later.reached() && later.left_s() > 3500.0);
    }
}
