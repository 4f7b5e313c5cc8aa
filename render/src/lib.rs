//! Turns plain draw lists (disks, segments, plot series, text) into PNG images and GIF
//! animations, and plots (alone or composed into a [`Figure`]) also into SVG documents. It
//! knows nothing of the DEM engine: the engine's snapshot layer builds a [`ModelFrame`] or
//! a [`Plot`], this crate draws it (docs/model.md, "Study findings and figures", lists the
//! figures).
//!
//! Everything is deterministic (same input, same bytes), non-finite primitives are skipped
//! rather than fatal, and sizes are checked with errors that name the field.
//!
//! All text (titles, axis and series labels, captions) accepts `_{...}` for a subscript and
//! `^{...}` for a superscript: `"σ_{n} (MPa)"`, `"k_{n} (N/m^{3})"`.
//!
//! ```
//! use shearbox_render::{Crack, CrackKind, Disk, DiskFill, ModelFrame, Plot, Series};
//!
//! let frame = ModelFrame {
//!     title: Some("u = 1.2 mm".into()),
//!     disks: vec![Disk { centre: [0.0, 0.0], radius_mm: 0.5, fill: DiskFill::Group(0) }],
//!     cracks: vec![Crack::across_contact(CrackKind::Tensile, [0.5, 0.0], [1.0, 0.0], 0.8)],
//!     ..Default::default()
//! };
//! let png: Vec<u8> = frame.render_png(800, 400)?;
//! assert!(png.starts_with(b"\x89PNG"));
//!
//! let plot = Plot::new("Shear displacement (mm)", "Shear stress (MPa)")
//!     .with_series(Series::line("σ_{n} = 2 MPa", vec![[0.0, 0.0], [1.0, 2.1], [4.0, 1.4]]));
//! let image = plot.render(1200, 800)?;
//! assert_eq!((image.width, image.height), (1200, 800));
//! let svg: String = plot.render_svg(1200, 800)?;
//! assert!(svg.contains("<text") && svg.ends_with("</svg>\n"));
//! # Ok::<(), shearbox_render::RenderError>(())
//! ```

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
mod surface;
mod svg;
mod text;

pub use anim::{GifOptions, encode_gif, write_gif};
pub use bench::{BenchReport, bench_frame, synthetic_frame};
pub use color::{Color, GROUP_PALETTE, SERIES_PALETTE, group_color, series_color};
pub use compose::{Figure, FigureRow, Panel, PanelContent};
pub use error::{MAX_FONT_PX, MAX_PIXELS, MAX_SIDE_PX, RenderError, Result};
pub use frame::{
    Crack, CrackKind, CrackShape, Disk, DiskFill, ForceChain, ForceScale, FrameLayout, FrameStyle,
    ModelFrame, PixelRect, PointMm, Segment, ViewWindow, WorldToPixel,
};
pub use image::Image;
pub use plot::{
    Axis, AxisMap, Dash, LegendPlacement, LineStyle, Marker, MarkerShape, Plot, PlotLayout, Series,
};
