//! Telemetry from the controller's state: the status, the message of the moment (history
//! since the last one, pictures at their own pace), sent at the tick.

use super::*;

impl Controller {
    pub(super) fn status(&self) -> RunStatus {
        let paused_or_running = if self.paused {
            RunStatus::Paused
        } else {
            RunStatus::Running
        };
        match &self.state {
            State::Idle => RunStatus::Running,
            State::Preparing(_) => RunStatus::Preparing {
                paused: self.paused,
            },
            State::Lab(l) => l.status(self.paused),
            State::PastLab => RunStatus::Finished,
            State::Live(l) => match (&l.failed, l.run.test.phase) {
                (Some(why), _) => RunStatus::Failed(why.clone()),
                (None, Phase::Finished) => RunStatus::Finished,
                _ => paused_or_running,
            },
            State::Past(_) => RunStatus::Finished,
            State::Failed(why) => RunStatus::Failed(why.clone()),
        }
    }

    /// The message for the present state, if there is anything to say.
    pub(super) fn message(&mut self) -> Option<Telemetry> {
        let status = self.status();
        let picture_now = std::mem::take(&mut self.picture_now);
        let mut t = match &mut self.state {
            State::Idle => {
                self.notice = None;
                return None;
            }
            State::Preparing(p) => Telemetry {
                status,
                notice: Some(format!(
                    "preparing the specimen: genesis of about {} particles, {:.0} s so far{}",
                    p.particles,
                    p.since.elapsed().as_secs_f64(),
                    if self.paused {
                        " (paused: it waits once ready)"
                    } else {
                        ""
                    }
                )),
                ..Default::default()
            },
            State::Live(l) => l.reporter.report(&l.run.test, status, picture_now),
            State::Lab(l) => {
                let mut t = l.report(status);
                if l.preparing() {
                    t.notice = Some(format!(
                        "preparing the specimen: genesis of about {} particles, {:.0} s so far{}",
                        l.launch.spec.particle_estimate(),
                        l.since.elapsed().as_secs_f64(),
                        if self.paused {
                            " (paused: it waits once ready)"
                        } else {
                            ""
                        }
                    ));
                }
                t
            }
            State::Past(_) | State::PastLab | State::Failed(_) => Telemetry {
                status,
                history_start: self.last.history_start,
                ..self.last.clone()
            },
        };
        if let Some(n) = self.notice.take() {
            t.notice = Some(n);
        }
        Some(t)
    }

    pub(super) fn send(&mut self) -> Result<(), ()> {
        self.dirty = false;
        match self.message() {
            Some(t) => self.transmit(t),
            None => Ok(()),
        }
    }

    /// Sends one message and keeps its numbers for later notices.
    pub(super) fn transmit(&mut self, t: Telemetry) -> Result<(), ()> {
        self.last = Telemetry {
            history_start: t.history_start + t.history.len(),
            history: Vec::new(),
            particles: None,
            notice: None,
            recent_runs: None,
            estimate: None,
            ..t.clone()
        };
        self.last_sent = Instant::now();
        self.tx.send(t).map_err(|_| ())
    }
}
