//! The form's cost line: what the run it describes will cost, before Start (`labs::cost`).

use rayon::ThreadPool;
use shearbox::labs::cost::{self, RunCost};
use shearbox_ui::RunRequest;

use super::scene_form::scene_from_request;

/// The machine's rate, measured once on the engine's own pool when the form first asks
/// (200 steps, about 0.3 s); while a run is stepping it is not measured (it would measure the run), and the
/// line leaves the wall time out until it can be.
pub struct Estimator {
    rate: Option<f64>,
}

impl Estimator {
    pub fn new() -> Self {
        Estimator { rate: None }
    }

    pub fn line(&mut self, request: &RunRequest, pool: &ThreadPool, busy: bool) -> String {
        let spec = match scene_from_request(request)
            .and_then(|s| s.resolve(&s.name).map_err(|e| e.to_string()))
        {
            Ok(spec) => spec,
            Err(why) => return format!("not estimated: {why}"),
        };
        if self.rate.is_none() && !busy {
            self.rate = pool.install(|| cost::packing_rate(200));
        }
        RunCost::estimate(&spec).describe(self.rate)
    }
}
