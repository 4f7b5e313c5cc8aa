//! What a run writes: history.csv, cracks.csv, summary.json, and the figures the scene
//! asks for (shear curves, also as SVG, a Fig. 22-like figure, model frames at the peak,
//! the end and any displacement asked, an animation), and VTK files for ParaView as it goes.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use shearbox::figures::{self, FigureOptions, Snapshot};
use shearbox::folder_run::FolderOutputs;
use shearbox::labs::direct_shear::{DirectShear, Phase, next_checkpoint_mm};
use shearbox::run_folder;
use shearbox::scene::Scene;
use shearbox::snapshot::{self, FrameOptions, FrameView};
use shearbox::vtk;
use shearbox_render::ModelFrame;

/// Half-height of the joint-band view of frames, mm (the study's Figs. 5 and 10 show a few
/// millimetres either side of the joint).
const BAND_HALF_HEIGHT_MM: f64 = 6.0;

/// What a run observes while it goes: the frames it will draw.
pub struct Outputs {
    figures: bool,
    scene: String,
    quality: &'static str,
    frames_at: Vec<f64>,
    frame_every: f64,
    next_series: f64,
    peak: Option<(f64, Snapshot)>,
    extra: Vec<Snapshot>,
    series: Vec<ModelFrame>,
    opts: FigureOptions,
    frame_opts: FrameOptions,
    dir: PathBuf,
    /// VTK frames every this many mm of shear (0: none), the displacement the next is
    /// due at, and the series they join.
    vtk_every: f64,
    next_vtk: f64,
    vtk: Option<vtk::Series>,
}

/// Frames an animation gets when the scene asks for one without an interval.
pub const ANIMATION_FRAMES: f64 = 40.0;

/// The shear between two frames of `animation.gif` (0: no animation): the scene's
/// `frame_every_mm`, or with `animation` alone a fortieth of the shear.
pub fn animation_interval_mm(scene: &Scene) -> f64 {
    let o = &scene.output;
    if o.frame_every_mm > 0.0 {
        o.frame_every_mm
    } else if o.animation {
        scene.test.max_shear_mm / ANIMATION_FRAMES
    } else {
        0.0
    }
}

impl Outputs {
    pub fn new(scene: &Scene, dir: &Path) -> Self {
        let o = &scene.output;
        let mut frames_at = o.frames_at_mm.clone();
        frames_at.sort_by(|a, b| b.total_cmp(a));
        let opts = FigureOptions {
            frame_width_px: o.frame_width_px,
            frame_height_px: o.frame_height_px,
            // From the scene's fields, not its free-text description: the caption states
            // the σn and the joint that ran, whatever a flag changed.
            title: Some(format!(
                "{} ({} quality, seed {})",
                shearbox::scene::presets::caption(scene),
                scene.quality.name(),
                scene.seed
            )),
            ..FigureOptions::default()
        };
        Outputs {
            figures: o.figures
                || !o.frames_at_mm.is_empty()
                || o.frame_every_mm > 0.0
                || o.animation,
            scene: scene.name.clone(),
            quality: scene.quality.name(),
            frames_at,
            frame_every: animation_interval_mm(scene),
            next_series: 0.0,
            peak: None,
            extra: Vec::new(),
            series: Vec::new(),
            opts,
            frame_opts: FrameOptions {
                view: FrameView::JointBand {
                    half_height_mm: BAND_HALF_HEIGHT_MM,
                },
                ..FrameOptions::default()
            },
            dir: dir.to_path_buf(),
            vtk_every: o.vtk_every_mm.max(0.0),
            next_vtk: 0.0,
            vtk: (o.vtk_every_mm > 0.0).then(|| vtk::Series::new(dir)),
        }
    }

    /// A run continued from a checkpoint taken in its shear: the VTK frames written up to
    /// there stay in the series, and the next is due at the next multiple of the interval.
    pub fn pick_up(&mut self, test: &DirectShear) -> Result<()> {
        if self.vtk.is_none() || test.phase == Phase::Consolidating {
            return Ok(());
        }
        let u = test.shear_disp_mm();
        self.vtk = Some(vtk::Series::resume(&self.dir, u)?);
        self.next_vtk = next_checkpoint_mm(u, self.vtk_every);
        Ok(())
    }

    /// A VTK frame once the shear passes the next multiple of the interval (one frame per
    /// call: an interval shorter than a block of steps writes at every block).
    fn write_vtk(&mut self, test: &DirectShear) -> Result<()> {
        let Some(series) = self.vtk.as_mut() else {
            return Ok(());
        };
        let u = test.shear_disp_mm();
        if test.phase == Phase::Consolidating || u < self.next_vtk {
            return Ok(());
        }
        series
            .write(&test.sim, u.max(0.0))
            .with_context(|| format!("the VTK frame at {u:.3} mm of shear"))?;
        self.next_vtk = next_checkpoint_mm(u, self.vtk_every);
        Ok(())
    }

    fn snap(&self, test: &DirectShear) -> Snapshot {
        Snapshot {
            shear_disp_mm: test.shear_disp_mm().max(0.0),
            frame: snapshot::shear_frame(test, &self.frame_opts),
        }
    }

    /// Called after every `advance`: captures the frames asked for as the test passes them.
    pub fn observe(&mut self, test: &DirectShear) -> Result<()> {
        self.write_vtk(test)?;
        if !self.figures || test.phase != Phase::Shearing {
            return Ok(());
        }
        let u = test.shear_disp_mm();
        // The peak frame follows the peak: a new one whenever the stress beats the last
        // captured peak by 1%, so a slowly rising curve is not drawn at every record.
        if let Some(r) = test.history.last() {
            let beat = self
                .peak
                .as_ref()
                .is_none_or(|(tau, _)| r.shear_stress_mpa > 1.01 * tau);
            if beat && r.shear_stress_mpa > 0.0 {
                self.peak = Some((r.shear_stress_mpa, self.snap(test)));
            }
        }
        while self.frames_at.last().is_some_and(|&x| u >= x) {
            self.frames_at.pop();
            let s = self.snap(test);
            self.extra.push(s);
        }
        if self.frame_every > 0.0 && u >= self.next_series {
            self.series.push(self.snap(test).frame);
            self.next_series += self.frame_every;
        }
        Ok(())
    }

    fn write_figures(&mut self, test: &DirectShear, dir: &Path) -> Result<Vec<PathBuf>> {
        let mut snaps: Vec<Snapshot> = Vec::new();
        if let Some((_, p)) = &self.peak {
            snaps.push(Snapshot {
                shear_disp_mm: p.shear_disp_mm,
                frame: p.frame.clone(),
            });
        }
        snaps.extend(self.extra.iter().map(|s| Snapshot {
            shear_disp_mm: s.shear_disp_mm,
            frame: s.frame.clone(),
        }));
        if test.history.len() > 1 {
            snaps.push(self.snap(test));
        }
        snaps.sort_by(|a, b| a.shear_disp_mm.total_cmp(&b.shear_disp_mm));
        snaps.dedup_by(|a, b| (a.shear_disp_mm - b.shear_disp_mm).abs() < 1e-9);
        let mut written =
            figures::write_run_figures(dir, &test.history, &snaps, &self.series, &self.opts)?;
        written.extend(figures::write_run_figures_svg(
            dir,
            &test.history,
            &self.opts,
        )?);
        let whole = snapshot::shear_frame(test, &FrameOptions::default());
        written.push(figures::write_frame(dir, "whole", &whole, &self.opts)?);
        Ok(written)
    }
}

impl FolderOutputs<DirectShear> for Outputs {
    fn observe(&mut self, test: &DirectShear) -> std::result::Result<(), String> {
        Outputs::observe(self, test).map_err(|e| format!("{e:#}"))
    }

    fn write_results(
        &mut self,
        test: &DirectShear,
        dir: &Path,
    ) -> std::result::Result<Vec<String>, String> {
        write_results(test, self, dir).map_err(|e| format!("{e:#}"))
    }
}

/// The results, then the figures the scene asks for; returns the figures' file names
/// (the caller says where they went: a batch run on stderr, the workbench in its status
/// line, never a print over its screen).
pub fn write_results(test: &DirectShear, outputs: &mut Outputs, dir: &Path) -> Result<Vec<String>> {
    run_folder::write_shear_results(dir, test, &outputs.scene, outputs.quality)?;
    if !outputs.figures || test.history.is_empty() {
        return Ok(Vec::new());
    }
    let files = outputs.write_figures(test, dir)?;
    Ok(files
        .iter()
        .map(|f| {
            f.file_name()
                .unwrap_or_default()
                .to_string_lossy()
                .into_owned()
        })
        .collect())
}
