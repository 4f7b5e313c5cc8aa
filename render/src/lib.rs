//! Turns plain draw lists (disks, segments, plot series, text) into PNG images and GIF
//! animations. It knows nothing of the DEM engine: the engine's snapshot layer builds a
//! [`ModelFrame`] or a [`Plot`], this crate draws it (paper.md §9 lists the figures).
//!
//! Everything is deterministic (same input, same bytes), non-finite primitives are skipped
//! rather than fatal, and sizes are checked with errors that name the field.
//!
//! All text (titles, axis and series labels, captions) accepts `_{...}` for a subscript and
//! `^{...}` for a superscript: `"σ_{n} (MPa)"`, `"k_{n} (N/m^{3})"`.

mod anim;
mod bench;
mod color;
mod compose;
mod error;
mod frame;
mod image;
mod plot;
mod png;
mod raster;
mod text;

pub use anim::{GifOptions, encode_gif, write_gif, write_gif_images};
pub use bench::{BenchReport, bench_frame, synthetic_frame};
pub use color::{Color, GROUP_PALETTE, SERIES_PALETTE, group_color, series_color};
pub use compose::{Figure, FigureRow, Panel, PanelContent};
pub use error::{MAX_PIXELS, MAX_SIDE_PX, RenderError, Result};
pub use frame::{
    Crack, CrackKind, CrackShape, Disk, DiskFill, ForceChain, ForceScale, FrameLayout, FrameStyle,
    ModelFrame, PixelRect, PointMm, Segment, ViewWindow, WorldToPixel,
};
pub use image::Image;
pub use plot::{
    Axis, AxisMap, Dash, LegendPlacement, LineStyle, Marker, MarkerShape, Plot, PlotLayout, Series,
};
pub use png::write_atomic;
