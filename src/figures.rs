//! The study's figures of a run (docs/model.md, "Study findings and figures"), written as
//! PNG (and one GIF) into an output folder: shear stress and normal displacement against
//! shear displacement (Figs. 14/18), Fig. 22's stress, dilation and cumulative cracks on
//! one shear-displacement axis with model snapshots, single frames, an animation; and for a
//! study of several runs, the curves per normal stress, the peak-strength envelope against
//! the criteria (Figs. 16/20) and the peak dilation against Barton–Choubey's (Fig. 21).
//! Figures made of plots alone are also written as SVG beside their PNG (`write_*_svg`),
//! for journals and LaTeX; anything showing the model stays PNG.
//!
//! Builders return `render` values (a `Plot` or a `Figure`), so the binary and the TUI can
//! show or compose them; the `write_*` functions render them and return the path written.
//! Every file is written atomically (`output::atomic_write`), so a reader never sees half
//! a file.

mod curves;
mod fig22;
mod frontier;
mod study;

use std::path::{Path, PathBuf};

use shearbox_render::{Figure, GifOptions, ModelFrame, Plot, RenderError};

use crate::labs::direct_shear::ShearRecord;
use crate::output;

pub use curves::{shear_curves, shear_curves_by_normal_stress};
pub use fig22::{Snapshot, fig22};
pub use frontier::{FrontierPoint, error_against_time};
pub use study::{peak_dilation, peak_envelope};

/// Why a figure could not be made.
#[derive(Debug, thiserror::Error)]
pub enum FigureError {
    /// Nothing to draw: a run that recorded no history yet, or a study with no points.
    #[error("no {what} to plot")]
    Empty { what: &'static str },
    /// A frame label or file name that is not a plain file name.
    #[error("figure file name {name:?} is not a plain file name (letters, digits, . _ - only)")]
    BadName { name: String },
    #[error("cannot create the output folder {path}: {source}")]
    Folder {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error(transparent)]
    Render(#[from] RenderError),
    #[error(transparent)]
    Output(#[from] crate::output::OutputError),
}

pub type Result<T> = std::result::Result<T, FigureError>;

/// Sizes and titles shared by the figures of one run or study.
#[derive(Clone, Debug, PartialEq)]
pub struct FigureOptions {
    /// Width of plots and composed figures, px.
    pub width_px: u32,
    /// Height of one plot, px.
    pub plot_height_px: u32,
    /// Width of frame images and animation frames, px.
    pub frame_width_px: u32,
    /// Largest height of a frame image, px: a wide joint band is given less.
    pub frame_height_px: u32,
    /// What the run is, set above every figure: "JRC 18–20, genesis, σ_{n} = 4 MPa".
    pub title: Option<String>,
    pub gif: GifOptions,
}

impl Default for FigureOptions {
    fn default() -> Self {
        FigureOptions {
            width_px: 1600,
            plot_height_px: 760,
            frame_width_px: 1600,
            frame_height_px: 900,
            title: None,
            gif: GifOptions::default(),
        }
    }
}

pub const SHEAR_CURVES_PNG: &str = crate::run_folder::SHEAR_CURVES_PNG;
/// The vector copy of `shear_curves.png`.
pub const SHEAR_CURVES_SVG: &str = crate::run_folder::SHEAR_CURVES_SVG;
pub const FIG22_PNG: &str = crate::run_folder::FIG22_PNG;
pub const ANIMATION_GIF: &str = crate::run_folder::ANIMATION_GIF;

/// `frame_<label>.png`, e.g. `frame_u0.50mm.png`.
pub fn frame_file_name(label: &str) -> Result<String> {
    if label.is_empty() {
        return Err(FigureError::BadName { name: label.into() });
    }
    let name = format!("frame_{label}.png");
    check_name(&name)?;
    Ok(name)
}

/// The name of the SVG beside a PNG: `curves_x.png` → `curves_x.svg` (any other name gets
/// `.svg` appended).
pub fn svg_name(png_name: &str) -> String {
    let stem = png_name.strip_suffix(".png").unwrap_or(png_name);
    format!("{stem}.svg")
}

/// The label of a frame taken at a shear displacement: `u0.50mm`.
pub fn shear_label(shear_disp_mm: f64) -> String {
    format!("u{:.2}mm", shear_disp_mm.max(0.0))
}

/// File names stay inside the output folder and portable.
fn check_name(name: &str) -> Result<()> {
    let plain = name
        .chars()
        .all(|c| c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-'));
    if name.is_empty() || !plain || name.starts_with('.') {
        return Err(FigureError::BadName {
            name: name.to_string(),
        });
    }
    Ok(())
}

fn target(dir: &Path, name: &str) -> Result<PathBuf> {
    check_name(name)?;
    std::fs::create_dir_all(dir).map_err(|source| FigureError::Folder {
        path: dir.to_path_buf(),
        source,
    })?;
    Ok(dir.join(name))
}

/// Renders a composed figure into `dir/name`.
pub fn write_figure(dir: &Path, name: &str, figure: &Figure) -> Result<PathBuf> {
    let path = target(dir, name)?;
    output::atomic_write(&path, &figure.render_png()?)?;
    Ok(path)
}

/// Renders a plot at the options' plot size into `dir/name`.
pub fn write_plot(dir: &Path, name: &str, plot: &Plot, opts: &FigureOptions) -> Result<PathBuf> {
    let path = target(dir, name)?;
    output::atomic_write(&path, &plot.render_png(opts.width_px, opts.plot_height_px)?)?;
    Ok(path)
}

/// Writes a composed figure of plots as SVG into `dir/name` (a figure with a model frame
/// or an image in it is an error: those stay PNG).
pub fn write_figure_svg(dir: &Path, name: &str, figure: &Figure) -> Result<PathBuf> {
    let path = target(dir, name)?;
    output::atomic_write(&path, figure.render_svg()?.as_bytes())?;
    Ok(path)
}

/// Writes a plot at the options' plot size as SVG into `dir/name`.
pub fn write_plot_svg(
    dir: &Path,
    name: &str,
    plot: &Plot,
    opts: &FigureOptions,
) -> Result<PathBuf> {
    let path = target(dir, name)?;
    let svg = plot.render_svg(opts.width_px, opts.plot_height_px)?;
    output::atomic_write(&path, svg.as_bytes())?;
    Ok(path)
}

/// `dir/name` as PNG and, beside it, as SVG (`svg_name`): both paths, the PNG first.
pub fn write_figure_png_svg(dir: &Path, name: &str, figure: &Figure) -> Result<[PathBuf; 2]> {
    Ok([
        write_figure(dir, name, figure)?,
        write_figure_svg(dir, &svg_name(name), figure)?,
    ])
}

/// `dir/name` as PNG and, beside it, as SVG (`svg_name`): both paths, the PNG first.
pub fn write_plot_png_svg(
    dir: &Path,
    name: &str,
    plot: &Plot,
    opts: &FigureOptions,
) -> Result<[PathBuf; 2]> {
    Ok([
        write_plot(dir, name, plot, opts)?,
        write_plot_svg(dir, &svg_name(name), plot, opts)?,
    ])
}

/// `shear_curves.png` of one run.
pub fn write_shear_curves(
    dir: &Path,
    history: &[ShearRecord],
    opts: &FigureOptions,
) -> Result<PathBuf> {
    write_figure(dir, SHEAR_CURVES_PNG, &shear_curves(history, opts)?)
}

/// The vector copies of a run's plots, written beside the PNGs of `write_run_figures`:
/// `shear_curves.svg` (Fig. 22 and the frames show the model and stay PNG). An empty
/// history is an error and writes nothing.
pub fn write_run_figures_svg(
    dir: &Path,
    history: &[ShearRecord],
    opts: &FigureOptions,
) -> Result<Vec<PathBuf>> {
    Ok(vec![write_figure_svg(
        dir,
        SHEAR_CURVES_SVG,
        &shear_curves(history, opts)?,
    )?])
}

/// The curves and Fig. 22 of an export made while a run goes (the workbench's `e`):
/// named by the shear displacement, `shear_curves_u0.42mm.png` (and `.svg`) and
/// `fig22_u0.42mm.png`, so an export is never taken for the run's final figures.
pub fn write_exported_curves(
    dir: &Path,
    history: &[ShearRecord],
    snapshots: &[Snapshot],
    shear_disp_mm: f64,
    opts: &FigureOptions,
) -> Result<Vec<PathBuf>> {
    let label = shear_label(shear_disp_mm);
    let curves = shear_curves(history, opts)?;
    let written = write_figure_png_svg(dir, &format!("shear_curves_{label}.png"), &curves)?;
    let fig22 = write_figure(
        dir,
        &format!("fig22_{label}.png"),
        &fig22(history, snapshots, opts)?,
    )?;
    Ok(written.into_iter().chain([fig22]).collect())
}

/// `fig22.png` of one run.
pub fn write_fig22(
    dir: &Path,
    history: &[ShearRecord],
    snapshots: &[Snapshot],
    opts: &FigureOptions,
) -> Result<PathBuf> {
    write_figure(dir, FIG22_PNG, &fig22(history, snapshots, opts)?)
}

/// The height at which a frame `width` pixels wide shows its model at full width with no
/// blank band above and below, at most `max_height`: the smallest height that keeps the
/// scale (found by bisection, as the footer's layout depends on the height).
pub fn fitted_height(frame: &ModelFrame, width: u32, max_height: u32) -> Result<u32> {
    let scale = |h: u32| -> Result<f64> { Ok(frame.layout(width, h)?.transform.px_per_mm) };
    let full = scale(max_height)?;
    let (mut lo, mut hi) = (1u32, max_height);
    while lo < hi {
        let mid = lo + (hi - lo) / 2;
        if scale(mid)? >= full * (1.0 - 1e-9) {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    Ok(hi)
}

/// `frame_<label>.png`: the frame at the options' frame width, as tall as it needs.
pub fn write_frame(
    dir: &Path,
    label: &str,
    frame: &ModelFrame,
    opts: &FigureOptions,
) -> Result<PathBuf> {
    let path = target(dir, &frame_file_name(label)?)?;
    let h = fitted_height(frame, opts.frame_width_px, opts.frame_height_px)?;
    output::atomic_write(&path, &frame.render_png(opts.frame_width_px, h)?)?;
    Ok(path)
}

/// `animation.gif` of a series of frames, all at one size (the tallest fitted height);
/// chain widths share one force scale across the frames.
pub fn write_animation(dir: &Path, frames: &[ModelFrame], opts: &FigureOptions) -> Result<PathBuf> {
    if frames.is_empty() {
        return Err(FigureError::Empty {
            what: "animation frames",
        });
    }
    let mut h = 1;
    for f in frames {
        h = h.max(fitted_height(f, opts.frame_width_px, opts.frame_height_px)?);
    }
    let path = target(dir, ANIMATION_GIF)?;
    let mut file = output::AtomicFile::create(&path)?;
    shearbox_render::write_gif(&mut file, frames, opts.frame_width_px, h, &opts.gif)?;
    file.commit()?;
    Ok(path)
}

/// Every figure of one run: `shear_curves.png`, `fig22.png`, one `frame_u<..>mm.png` per
/// snapshot and `animation.gif` when `animation` has frames (the SVG copies of the plots
/// come from `write_run_figures_svg`). An empty history is an error and writes nothing.
pub fn write_run_figures(
    dir: &Path,
    history: &[ShearRecord],
    snapshots: &[Snapshot],
    animation: &[ModelFrame],
    opts: &FigureOptions,
) -> Result<Vec<PathBuf>> {
    if history.is_empty() {
        return Err(FigureError::Empty {
            what: "shear history",
        });
    }
    let mut out = vec![
        write_shear_curves(dir, history, opts)?,
        write_fig22(dir, history, snapshots, opts)?,
    ];
    for s in snapshots {
        out.push(write_frame(
            dir,
            &shear_label(s.shear_disp_mm),
            &s.frame,
            opts,
        )?);
    }
    if !animation.is_empty() {
        out.push(write_animation(dir, animation, opts)?);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_stay_inside_the_folder() {
        assert_eq!(frame_file_name("u0.50mm").unwrap(), "frame_u0.50mm.png");
        for bad in ["../x", "a/b", "", "é", "a b"] {
            assert!(frame_file_name(bad).is_err(), "{bad}");
        }
        assert!(check_name(".hidden.png").is_err());
        assert!(check_name("a/b.png").is_err());
        assert_eq!(shear_label(0.5), "u0.50mm");
        assert_eq!(shear_label(-1e-9), "u0.00mm");
        assert_eq!(
            svg_name("curves_planar-genesis.png"),
            "curves_planar-genesis.svg"
        );
        assert_eq!(svg_name(SHEAR_CURVES_PNG), SHEAR_CURVES_SVG);
        assert_eq!(svg_name("plot"), "plot.svg");
    }

    #[test]
    fn empty_inputs_are_errors_and_write_nothing() {
        let dir = std::env::temp_dir().join(format!("shearbox-fig-empty-{}", std::process::id()));
        let opts = FigureOptions::default();
        let err = write_run_figures(&dir, &[], &[], &[], &opts).unwrap_err();
        assert!(err.to_string().contains("shear history"), "{err}");
        assert!(write_animation(&dir, &[], &opts).is_err());
        assert!(write_run_figures_svg(&dir, &[], &opts).is_err());
        assert!(!dir.exists());
    }
}
