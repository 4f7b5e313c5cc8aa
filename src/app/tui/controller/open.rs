//! Showing a past run from its output folder: a finished test's history and pictures, or
//! an interrupted one continued paused at its checkpoint.

use super::*;

impl Controller {
    pub(super) fn open(&mut self, dir: &Path) {
        self.paused = false;
        // A laboratory test's folder holds its curve, a shear test's its history.
        if dir.join("curve.csv").exists() && !dir.join("history.csv").exists() {
            match crate::app::lab_folder::read(dir) {
                Ok(outcome) => {
                    self.state = State::PastLab;
                    if self.transmit(lab::past_telemetry(dir, &outcome)).is_err() {
                        self.state = State::Idle;
                    }
                    self.dirty = false;
                }
                Err(why) => self.state = State::Failed(why),
            }
            return;
        }
        // A run saved on quit (or interrupted in batch) continues, paused at its checkpoint.
        if let Some((test, scene)) = saved::interrupted(dir) {
            let launch = Launch::new(scene, "the run folder", dir.to_path_buf());
            self.last.title = Some(launch.title());
            self.last.layout = Some(crate::app::tui::scene_form::run_layout(
                launch.scene.test.max_shear_mm,
            ));
            self.notice = Some(format!(
                "{}: continues from its checkpoint at {:.3} mm of shear (step {}); space runs it",
                dir.display(),
                test.shear_disp_mm().max(0.0),
                test.sim.steps
            ));
            self.paused = true;
            self.picture_now = true;
            let Launch { scene, dir, .. } = launch;
            self.state = State::Live(Box::new(live(test, scene, dir)));
            return;
        }
        match PastRun::read(dir) {
            Ok(past) => {
                let t = past.telemetry();
                self.state = State::Past(Box::new(past));
                // Sent whole now; later messages only carry notices.
                if self.transmit(t).is_err() {
                    self.state = State::Idle;
                }
                self.dirty = false;
            }
            Err(why) => self.state = State::Failed(why),
        }
    }
}
