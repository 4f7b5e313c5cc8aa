//! PNG exports, drawn on an export thread so the run goes on: the frame now, the curves
//! so far and Fig. 22, named by the shear displacement they show.

use super::*;

/// Exported frames show the joint and this fraction of the specimen height either side
/// (10 mm for the study's 40 mm specimen), as the study's close-ups do.
const EXPORT_BAND_FRACTION: f64 = 0.25;

/// Figure titles: `planar, genesis, σ_{n} = 1 MPa` (render's markup).
pub(super) fn figure_title(scene: &Scene) -> String {
    format!(
        "{}, {}, σ_{{n}} = {} MPa ({})",
        scene.joint.profile,
        scene.joint.method.name(),
        scene.test.normal_stress_mpa,
        scene.test.loading.label()
    )
}

impl Controller {
    pub(super) fn poll_exports(&mut self) {
        while let Ok(result) = self.exports_rx.try_recv() {
            self.notice = Some(match result {
                Ok(done) => done,
                Err(why) => format!("export failed: {why}"),
            });
        }
    }

    /// The frame now and the plots of the history so far, drawn on an export thread.
    pub(super) fn export(&mut self) {
        let (dir, history, frame, title) = match &self.state {
            State::Live(l) => (
                l.run.dir().to_path_buf(),
                l.run.test.history.clone(),
                Some(frame_of(&l.run.test)),
                figure_title(&l.scene),
            ),
            State::Past(p) => (
                p.dir.clone(),
                p.history.clone(),
                p.test.as_ref().map(frame_of),
                p.test.as_ref().map_or_else(
                    || p.dir.display().to_string(),
                    |t| format!("{}, {}", t.spec.specimen.profile.name, p.dir.display()),
                ),
            ),
            State::Preparing(_) => {
                self.notice = Some("the specimen is still being prepared: nothing to draw".into());
                return;
            }
            State::Lab(l) if l.preparing() => {
                self.notice = Some("the specimen is still being prepared: nothing to draw".into());
                return;
            }
            State::Lab(l) if l.finished() => {
                self.notice = Some(
                    "the test is over and its model gone: export while it runs (or paused)".into(),
                );
                return;
            }
            State::Lab(l) => {
                // The lab thread takes the frame at its next record (at once if paused);
                // it comes back through `poll_lab`.
                l.want_frame();
                return;
            }
            State::Idle | State::Failed(_) | State::PastLab => {
                self.notice = Some("no run to export".into());
                return;
            }
        };
        self.spawn_export(move || write_exports(&dir, &history, frame, title));
    }

    /// Draws PNGs on an export thread; the result comes back as a notice.
    pub(super) fn spawn_export(
        &mut self,
        job: impl FnOnce() -> Result<String, String> + Send + 'static,
    ) {
        let tx = self.exports_tx.clone();
        let started = thread::Builder::new()
            .name(format!("{THREAD_PREFIX}export"))
            .spawn(move || {
                let result = catch_unwind(AssertUnwindSafe(job))
                    .unwrap_or_else(|p| Err(format!("panicked: {}", panic_message(p.as_ref()))));
                let _ = tx.send(result);
            });
        if let Err(e) = started {
            self.notice = Some(format!("cannot start the export thread: {e}"));
        }
    }
}

pub(super) fn frame_of(test: &DirectShear) -> (f64, ModelFrame) {
    let opts = FrameOptions {
        view: FrameView::JointBand {
            half_height_mm: EXPORT_BAND_FRACTION * test.spec.specimen.height_mm,
        },
        ..FrameOptions::default()
    };
    (test.shear_disp_mm().max(0.0), shear_frame(test, &opts))
}

/// The PNGs of a laboratory test's export: the model now and its curve so far.
pub(super) fn write_lab_exports(
    dir: &Path,
    kind: LabKind,
    points: &[shearbox_ui::HistoryPoint],
    frame: &ModelFrame,
    label: &str,
    title: String,
) -> Result<String, String> {
    let opts = FigureOptions {
        title: Some(title.clone()),
        ..FigureOptions::default()
    };
    let e = |e: shearbox::figures::FigureError| e.to_string();
    let mut written = vec![write_frame(dir, label, frame, &opts).map_err(e)?];
    if !points.is_empty() {
        let plot = lab::curve_plot(kind, points, &title);
        written.extend(
            shearbox::figures::write_plot_png_svg(dir, "curve.png", &plot, &opts).map_err(e)?,
        );
    }
    Ok(exported(dir, &written))
}

/// The status line of an export: the folder and the files written.
pub(super) fn exported(dir: &Path, written: &[PathBuf]) -> String {
    let names: Vec<String> = written
        .iter()
        .filter_map(|p| p.file_name().map(|n| n.to_string_lossy().into_owned()))
        .collect();
    format!("exported to {}: {}", dir.display(), names.join(" "))
}

/// The PNGs of an export: the frame, the curves and Fig. 22 with the frame below it.
pub(super) fn write_exports(
    dir: &Path,
    history: &[ShearRecord],
    frame: Option<(f64, ModelFrame)>,
    title: String,
) -> Result<String, String> {
    let opts = FigureOptions {
        title: Some(title),
        ..FigureOptions::default()
    };
    let mut written = Vec::new();
    if let Some((u, f)) = &frame {
        written.push(write_frame(dir, &shear_label(*u), f, &opts).map_err(|e| e.to_string())?);
    }
    if !history.is_empty() {
        // One label for the export's files: the frame's shear, else the last record's.
        let u = frame
            .as_ref()
            .map(|f| f.0)
            .or_else(|| history.last().map(|r| r.shear_disp_mm))
            .unwrap_or(0.0);
        let snapshots: Vec<Snapshot> = frame
            .into_iter()
            .map(|(shear_disp_mm, frame)| Snapshot {
                shear_disp_mm,
                frame,
            })
            .collect();
        written.extend(
            shearbox::figures::write_exported_curves(dir, history, &snapshots, u, &opts)
                .map_err(|e| e.to_string())?,
        );
    }
    if written.is_empty() {
        return Err("nothing to draw yet".into());
    }
    Ok(exported(dir, &written))
}
