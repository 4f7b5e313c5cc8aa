//! Starting a run: a scene's genesis on a preparation thread (its progress polled), a
//! restored test, or a laboratory test on its own thread.

use super::*;

/// A scene to run, with where its results go.
#[derive(Debug, Clone)]
pub struct Launch {
    pub scene: Scene,
    /// The scene's file or preset name, for error messages.
    pub file: String,
    pub dir: PathBuf,
}

impl Launch {
    /// A scene as the interface runs it: with the energy ledger on, since the run screen
    /// shows the balance.
    pub fn new(mut scene: Scene, file: impl Into<String>, dir: PathBuf) -> Self {
        scene.output.energy = true;
        Launch {
            scene,
            file: file.into(),
            dir,
        }
    }

    /// The run screen's title: `planar-genesis · draft · CNL 1 MPa`.
    pub fn title(&self) -> String {
        let t = &self.scene.test;
        format!(
            "{} · {} · {} {} MPa",
            self.scene.name,
            self.scene.quality.name(),
            t.loading.label(),
            t.normal_stress_mpa
        )
    }
}

/// A live run of a built or restored test.
pub(super) fn live(test: DirectShear, scene: Scene, dir: PathBuf) -> Live {
    let outputs = Outputs::new(&scene, &dir);
    Live {
        reporter: Reporter::new(&test),
        chunk: FIRST_CHUNK,
        failed: None,
        run: ShearRun::new(
            test,
            outputs,
            &dir,
            Checkpoints::by_shear(scene.output.checkpoint_every_mm, true),
        ),
        scene,
    }
}

impl Controller {
    /// Starts a laboratory test on its own thread; the first record ends its preparation.
    pub(super) fn launch_lab(&mut self, launch: LabLaunch) {
        self.paused = false;
        self.dirty = true;
        self.state = match LabRun::start(launch, self.pool.clone()) {
            Ok(run) => State::Lab(Box::new(run)),
            Err(why) => State::Failed(why),
        };
    }

    /// Takes in the lab thread's reports: the start of loading, frames to export, the end.
    pub(super) fn poll_lab(&mut self) {
        let news = match &mut self.state {
            State::Lab(l) => l.poll(),
            _ => return,
        };
        for item in news {
            self.dirty = true;
            let State::Lab(l) = &self.state else {
                return;
            };
            match item {
                LabNews::Loading {
                    resumed: Some(from),
                    ..
                } => self.notice = Some(from),
                LabNews::Loading {
                    particles, after_s, ..
                } => {
                    self.notice = Some(format!(
                        "specimen ready in {after_s:.0} s: {particles} particles; loading at {} m/s",
                        l.launch.spec.platen_velocity_m_s()
                    ));
                }
                LabNews::Notice(text) => self.notice = Some(text),
                LabNews::Frame(frame, label) => {
                    let kind = l.launch.spec.kind();
                    let dir = l.launch.dir.clone();
                    let points = l.history().to_vec();
                    let title = l.launch.title.clone();
                    self.spawn_export(move || {
                        write_lab_exports(&dir, kind, &points, &frame, &label, title)
                    });
                }
                // The lab thread wrote the folder as the test ended (`run_in_folder`); a
                // failure to write it ends the test in error instead.
                LabNews::Finished(Ok(outcome)) => {
                    let (t, s) = outcome.cracks();
                    self.notice = Some(format!(
                        "finished: {}; {t} T / {s} S cracks; results in {}",
                        outcome.headline(),
                        l.launch.dir.display()
                    ));
                }
                // The status carries why.
                LabNews::Finished(Err(_)) => {}
            }
        }
    }

    /// Checks the scene, records it in its folder and starts the genesis beside us.
    pub(super) fn launch(&mut self, launch: Launch) {
        self.paused = false;
        self.dirty = true;
        let spec = match launch.scene.resolve(&launch.file) {
            Ok(spec) => spec,
            Err(e) => {
                self.state = State::Failed(e.to_string());
                return;
            }
        };
        // The folder is the run's alone: one that holds another run's files gives way to
        // a numbered sibling, so a result is never written over or mixed with another.
        let claimed = launch
            .scene
            .run_toml()
            .map_err(|e| e.to_string())
            .and_then(|text| {
                shearbox::run_folder::claim_fresh(&launch.dir, &text).map_err(|e| e.to_string())
            });
        let mut launch = launch;
        // One header whichever way the run was started (the form's own title lacks the
        // quality): the engine's, from the resolved scene, on every message.
        self.last.title = Some(launch.title());
        match claimed {
            Ok(dir) => launch.dir = dir,
            Err(e) => {
                self.state = State::Failed(e);
                return;
            }
        }
        let particles = shearbox::labs::cost::particles(&spec.specimen);
        let (tx, result) = mpsc::channel();
        let pool = self.pool.clone();
        let started = thread::Builder::new()
            .name(format!("{THREAD_PREFIX}prepare"))
            .spawn(move || {
                let r = catch_unwind(AssertUnwindSafe(|| {
                    pool.install(|| DirectShear::prepare(spec))
                }));
                let _ = tx.send(match r {
                    Ok(Ok(test)) => Ok(test),
                    Ok(Err(e)) => Err(format!("cannot prepare the specimen: {e}")),
                    Err(p) => Err(format!(
                        "the specimen's genesis panicked: {}",
                        panic_message(p.as_ref())
                    )),
                });
            });
        self.state = match started {
            Ok(_) => State::Preparing(Box::new(Preparing {
                launch,
                result,
                since: Instant::now(),
                particles,
            })),
            Err(e) => State::Failed(format!("cannot start the preparation thread: {e}")),
        };
    }

    pub(super) fn poll_preparation(&mut self) {
        let State::Preparing(p) = &self.state else {
            return;
        };
        let prepared = match p.result.try_recv() {
            Ok(r) => r,
            Err(TryRecvError::Empty) => return,
            Err(TryRecvError::Disconnected) => Err("the preparation thread ended".to_string()),
        };
        let State::Preparing(p) = std::mem::replace(&mut self.state, State::Idle) else {
            unreachable!()
        };
        self.dirty = true;
        self.picture_now = true;
        self.state = match prepared {
            Ok(test) => {
                self.notice = Some(format!(
                    "specimen ready in {:.0} s: {} particles, Δt = {:.2e} s; consolidating to σn = {} MPa",
                    p.since.elapsed().as_secs_f64(),
                    test.sim.particles.len(),
                    test.sim.dt,
                    test.spec.normal_stress_mpa
                ));
                let Launch { scene, dir, .. } = p.launch;
                State::Live(Box::new(live(test, scene, dir)))
            }
            Err(why) => State::Failed(why),
        };
    }
}
