//! Advancing the live shear test: chunks sized to the measured cost of a step, single
//! or counted steps while paused, periodic and asked-for checkpoints, saving on quit.

use super::*;

/// How long quitting waits for a laboratory test to reach its next record and write its
/// checkpoint: a record of the largest samples takes seconds.
const LAB_STOP_PATIENCE: std::time::Duration = std::time::Duration::from_secs(60);

impl Controller {
    /// On quit, a shear test still under way is saved (checkpoint and results so far), so
    /// quitting never loses it: the home screen continues it.
    pub(super) fn save_on_quit(&mut self) {
        match &mut self.state {
            State::Live(l) if l.failed.is_none() && l.run.test.phase != Phase::Finished => {
                let _ = l.run.save_unfinished();
            }
            // A laboratory test leaves its checkpoint at its next record (at once when
            // paused); its sample, still being made, has nothing to save yet.
            State::Lab(l) if !l.preparing() && !l.finished() => {
                l.stop_and_wait(LAB_STOP_PATIENCE);
            }
            _ => {}
        }
    }

    /// One chunk of steps, the chunk resized so the next takes about `CHUNK_TARGET`.
    pub(super) fn advance_chunk(&mut self) {
        let State::Live(live) = &mut self.state else {
            return;
        };
        // Towards a record, small chunks: it stops just past the record, not a chunk later;
        // towards a step count, exactly the steps left.
        let chunk = match self.until {
            Some(StepTarget::Record(_)) => live.chunk.min(200),
            Some(StepTarget::Step(n)) => live.chunk.min(n.saturating_sub(live.run.test.sim.steps)),
            None => live.chunk,
        };
        let steps = self.step_live(chunk);
        let State::Live(live) = &mut self.state else {
            return;
        };
        let reached = match self.until {
            Some(StepTarget::Record(n)) => live.run.test.history.len() >= n,
            Some(StepTarget::Step(n)) => live.run.test.sim.steps >= n,
            None => false,
        };
        if self.until.is_some()
            && (reached || live.failed.is_some() || live.run.test.phase == Phase::Finished)
        {
            self.until = None;
            self.picture_now = true;
            self.dirty = true;
        }
        if let Some((done, spent)) = steps
            && done > 0
        {
            let per_step = spent.as_secs_f64() / done as f64;
            let want = (CHUNK_TARGET.as_secs_f64() / per_step.max(1e-9)) as u64;
            // Grow gently (the first steps pay for the neighbour grid), shrink at once.
            live.chunk = want.min(live.chunk.saturating_mul(4)).clamp(1, MAX_CHUNK);
        }
    }

    /// Advances the live test by at most `max_steps` (`ShearRun::advance`: its outputs,
    /// checkpoints and results as a batch run writes them), saying what happened; returns
    /// the steps done and the time they took.
    pub(super) fn step_live(&mut self, max_steps: u64) -> Option<(u64, Duration)> {
        let State::Live(live) = &mut self.state else {
            return None;
        };
        let before = live.run.test.sim.steps;
        let t0 = Instant::now();
        let run = &mut live.run;
        let result = self.pool.install(|| run.advance(max_steps));
        let spent = t0.elapsed();
        let test = &live.run.test;
        let dir = live.run.dir();
        match result {
            Advance::Going {
                saved: Some(Err(e)),
                ..
            } => {
                // A periodic checkpoint failed: the run goes on, the user is told.
                self.notice = Some(format!("checkpoint failed: {e}"));
            }
            Advance::Failed { why, written } => {
                self.notice = Some(match written {
                    Ok(_) => format!("partial results written to {}", dir.display()),
                    Err(e) => format!("the partial results could not be written: {e}"),
                });
                live.failed = Some(why);
                self.dirty = true;
                self.picture_now = true;
            }
            Advance::Going {
                phase: Phase::Shearing,
                entered: true,
                ..
            } => {
                let s = &test.spec;
                self.notice = Some(format!(
                    "consolidated at σn = {:.3} MPa (step {}); shearing at {} m/s to {} mm",
                    test.normal_stress_mpa(),
                    test.sim.steps,
                    s.shear_velocity_m_s,
                    s.max_shear_mm
                ));
                self.picture_now = true;
            }
            Advance::Finished(written) => {
                let s = test.summary();
                // A warning leads: it says what the numbers cannot be trusted for.
                let warned = match s.warnings.as_slice() {
                    [] => String::new(),
                    [w] => format!("warning: {w}; "),
                    [w, rest @ ..] => {
                        format!("warning: {w} (+{} more in summary.json); ", rest.len())
                    }
                };
                self.notice = Some(match written {
                    Ok(_) => format!(
                        "{warned}finished: peak τ {:.3} MPa at {:.3} mm, {} T / {} S cracks; results in {}",
                        s.peak_shear_stress_mpa,
                        s.shear_disp_at_peak_mm,
                        s.cracks_tensile,
                        s.cracks_shear,
                        dir.display()
                    ),
                    Err(e) => format!("finished, but the results could not be written: {e}"),
                });
                self.dirty = true;
                self.picture_now = true;
            }
            Advance::Going { .. } => {}
        }
        Some((live.run.test.sim.steps - before, spent))
    }

    /// `n` steps of a paused shear test: one at once, more in chunks like a running test
    /// (commands and telemetry keep flowing), then paused again.
    pub(super) fn step_paused(&mut self, n: u64) {
        match &self.state {
            State::Live(l) if l.failed.is_none() && l.run.test.phase != Phase::Finished => {
                if !self.paused {
                    self.notice = Some("single step works when paused (space)".into());
                } else {
                    // The loop steps to the target and refreshes the picture there.
                    self.until = Some(StepTarget::Step(l.run.test.sim.steps + n.max(1)));
                }
            }
            State::Preparing(_) => {
                self.notice = Some("the specimen is still being prepared: nothing to step".into())
            }
            State::Lab(_) => {
                self.notice =
                    Some("a laboratory test reports once per record: no single steps".into())
            }
            _ => self.notice = Some("no run in progress to step".into()),
        }
    }

    pub(super) fn checkpoint(&mut self) {
        self.notice = Some(match &mut self.state {
            State::Live(l) => match l.run.checkpoint() {
                Ok(path) => format!(
                    "checkpoint written: {} (continue with `shearbox resume {}`)",
                    path.display(),
                    l.run.dir().display()
                ),
                Err(e) => format!("checkpoint failed: {e:#}"),
            },
            State::Preparing(_) => {
                "the specimen is still being prepared: no state to save yet".into()
            }
            State::Lab(l) if l.preparing() => {
                "the sample is still being made: no state to save yet".into()
            }
            State::Lab(l) if l.finished() => "the test has finished: nothing to save".into(),
            State::Lab(l) => {
                l.want_checkpoint();
                "checkpoint requested: written at the next record".into()
            }
            _ => "no run in progress to save".into(),
        });
    }
}
