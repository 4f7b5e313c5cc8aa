//! Figures composed of panels: rows of plots, model snapshots or finished images with
//! relative widths, panel letters and a wrapped caption, as the study's Fig. 22 puts a plot
//! above snapshots of the joint band. A figure of plots alone is also drawn as SVG.

use serde::{Deserialize, Serialize};

use crate::color::Color;
use crate::error::{RenderError, Result, check_font, check_size};
use crate::frame::ModelFrame;
use crate::image::Image;
use crate::plot::Plot;
use crate::raster::{Canvas, Raster};
use crate::surface::{Surface, TextStyle};
use crate::svg::SvgWriter;
use crate::text::{self, HAlign, VAlign};

/// A figure `width` pixels wide; its height follows from the rows and the caption.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Figure {
    pub width: u32,
    pub rows: Vec<FigureRow>,
    /// Set under the panels, e.g. "Fig. 22. ...".
    pub caption: Option<String>,
    /// Letter the panels "(a)", "(b)", ... in reading order.
    pub panel_labels: bool,
    /// Font size (em) in pixels for the caption, letters and panels that set none; `None`
    /// picks one from the width.
    pub font_px: Option<f32>,
}

impl Default for Figure {
    fn default() -> Self {
        Figure {
            width: 1600,
            rows: Vec::new(),
            caption: None,
            panel_labels: true,
            font_px: None,
        }
    }
}

/// A row of panels sharing one height.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FigureRow {
    pub height: u32,
    pub panels: Vec<Panel>,
}

/// One cell of a row; `weight` is its share of the row's width.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Panel {
    pub content: PanelContent,
    pub weight: f32,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PanelContent {
    /// Rendered at the cell's size.
    Frame(Box<ModelFrame>),
    /// Rendered at the cell's size.
    Plot(Box<Plot>),
    /// Centred in the cell, shrunk (never enlarged) to fit.
    Image(Image),
    /// A blank cell (keeps a grid aligned).
    Empty,
}

impl Panel {
    pub fn frame(frame: ModelFrame) -> Panel {
        Panel {
            content: PanelContent::Frame(Box::new(frame)),
            weight: 1.0,
        }
    }

    pub fn plot(plot: Plot) -> Panel {
        Panel {
            content: PanelContent::Plot(Box::new(plot)),
            weight: 1.0,
        }
    }

    pub fn image(image: Image) -> Panel {
        Panel {
            content: PanelContent::Image(image),
            weight: 1.0,
        }
    }

    pub fn weight(mut self, weight: f32) -> Panel {
        self.weight = weight;
        self
    }
}

impl FigureRow {
    pub fn new(height: u32, panels: Vec<Panel>) -> FigureRow {
        FigureRow { height, panels }
    }
}

impl Figure {
    pub fn new(width: u32) -> Figure {
        Figure {
            width,
            ..Figure::default()
        }
    }

    pub fn row(mut self, row: FigureRow) -> Figure {
        self.rows.push(row);
        self
    }

    pub fn caption(mut self, caption: impl Into<String>) -> Figure {
        self.caption = Some(caption.into());
        self
    }

    /// Panels in a grid of `columns` columns with cells of `cell_height` pixels.
    pub fn grid(width: u32, columns: usize, cell_height: u32, panels: Vec<Panel>) -> Figure {
        let columns = columns.max(1);
        let mut rows = Vec::new();
        let mut it = panels.into_iter().peekable();
        while it.peek().is_some() {
            let mut row: Vec<Panel> = it.by_ref().take(columns).collect();
            while row.len() < columns {
                row.push(Panel {
                    content: PanelContent::Empty,
                    weight: 1.0,
                });
            }
            rows.push(FigureRow::new(cell_height, row));
        }
        Figure {
            width,
            rows,
            ..Figure::default()
        }
    }

    fn font(&self) -> Result<f32> {
        match self.font_px {
            Some(f) => check_font("font_px", f),
            None => Ok((0.016 * self.width as f32).clamp(12.0, 64.0)),
        }
    }

    /// Where the panels, their letters and the caption lines go, and the figure's height.
    fn arrange(&self) -> Result<Arrangement<'_>> {
        check_size(self.width, 1)?;
        let em = self.font()?;
        let gap = (0.6 * em).round() as u32;
        let inner_w = self.width.saturating_sub(2 * gap).max(1);
        let caption_lines = match self.caption.as_deref() {
            Some(c) if !c.trim().is_empty() => text::wrap(c, em, inner_w as f32),
            _ => Vec::new(),
        };
        let line_h = (1.35 * em).round() as u32;
        let caption_h = if caption_lines.is_empty() {
            0
        } else {
            gap + line_h * caption_lines.len() as u32
        };
        let mut height = u64::from(gap);
        for (i, row) in self.rows.iter().enumerate() {
            if row.height == 0 {
                return Err(RenderError::InvalidParameter {
                    field: "rows[].height",
                    value: format!("0 (row {i})"),
                    reason: "must be at least 1 pixel",
                });
            }
            height += u64::from(row.height) + u64::from(gap);
        }
        height += u64::from(caption_h);
        let height = u32::try_from(height).unwrap_or(u32::MAX);
        check_size(self.width, height)?;
        let mut cells = Vec::new();
        let mut y = gap;
        let mut letter = 0usize;
        for row in &self.rows {
            let total: f32 = row.panels.iter().map(|p| weight_of(p.weight)).sum();
            let n = row.panels.len() as u32;
            let avail = inner_w.saturating_sub(gap * n.saturating_sub(1)) as f32;
            let mut x = gap as f32;
            for panel in &row.panels {
                let w = (avail * weight_of(panel.weight) / total).floor().max(1.0) as u32;
                let lettered = self.panel_labels && !matches!(panel.content, PanelContent::Empty);
                let label = lettered.then(|| {
                    letter += 1;
                    format!("({})", (b'a' + ((letter - 1) % 26) as u8) as char)
                });
                cells.push(Cell {
                    content: &panel.content,
                    x,
                    y,
                    width: w,
                    height: row.height,
                    label,
                });
                x += w as f32 + gap as f32;
            }
            y += row.height + gap;
        }
        let ascent = text::measure("A", em).ascent;
        let caption = caption_lines
            .into_iter()
            .enumerate()
            .map(|(k, line)| {
                let baseline = y as f32 + k as f32 * line_h as f32 + ascent;
                (line, (gap as f32, baseline))
            })
            .collect();
        Ok(Arrangement {
            em,
            height,
            cells,
            caption,
        })
    }

    /// Renders all panels and the caption.
    pub fn render(&self) -> Result<Image> {
        let plan = self.arrange()?;
        let mut canvas = Canvas::new(self.width, plan.height, Color::WHITE)?;
        for cell in &plan.cells {
            if let Some(img) = render_panel(cell.content, cell.width, cell.height, plan.em)? {
                let (x, y) = (cell.x as i32, cell.y as i32);
                blit_centred(&mut canvas, &img, x, y, cell.width, cell.height);
            }
            if let Some(label) = &cell.label {
                let mut surface = Raster::new(&mut canvas);
                surface.text(label, cell.label_at(plan.em), plan.letter_style());
            }
        }
        let mut surface = Raster::new(&mut canvas);
        for (line, at) in &plan.caption {
            surface.text(line, *at, plan.caption_style());
        }
        Ok(canvas.into_image())
    }

    pub fn render_png(&self) -> Result<Vec<u8>> {
        self.render()?.to_png()
    }

    /// Whether every panel is a plot or blank, so that [`Figure::render_svg`] can draw it.
    pub fn is_vector(&self) -> bool {
        self.rows
            .iter()
            .flat_map(|r| &r.panels)
            .all(|p| matches!(p.content, PanelContent::Plot(_) | PanelContent::Empty))
    }

    /// The figure as an SVG document, laid out as [`Figure::render`] lays it out, each plot
    /// in a viewport of its cell. Model frames and images have no vector form: a figure
    /// holding one is an error (render it as PNG).
    pub fn render_svg(&self) -> Result<String> {
        let plan = self.arrange()?;
        let mut svg = SvgWriter::new(self.width, plan.height, Color::WHITE);
        for (k, cell) in plan.cells.iter().enumerate() {
            match cell.content {
                PanelContent::Plot(p) => {
                    let plot = plot_for_panel(p, plan.em);
                    let layout = plot.layout(cell.width, cell.height)?;
                    svg.push_viewport(cell.x, cell.y as f32, cell.width, cell.height);
                    plot.draw_into(&layout, &mut svg);
                    svg.pop_viewport();
                }
                PanelContent::Empty => {}
                PanelContent::Frame(_) | PanelContent::Image(_) => {
                    return Err(RenderError::InvalidParameter {
                        field: "rows[].panels[].content",
                        value: format!("a model frame or image (panel {})", k + 1),
                        reason: "has no vector form: render the figure as PNG",
                    });
                }
            }
            if let Some(label) = &cell.label {
                svg.text(label, cell.label_at(plan.em), plan.letter_style());
            }
        }
        for (line, at) in &plan.caption {
            svg.text(line, *at, plan.caption_style());
        }
        Ok(svg.finish())
    }
}

/// A figure laid out: its font, its height, its cells in reading order and the caption's
/// lines with their baselines' starts.
struct Arrangement<'a> {
    em: f32,
    height: u32,
    cells: Vec<Cell<'a>>,
    caption: Vec<(String, (f32, f32))>,
}

impl Arrangement<'_> {
    fn letter_style(&self) -> TextStyle {
        TextStyle::new(self.em, Color::INK, HAlign::Left, VAlign::Top)
    }

    fn caption_style(&self) -> TextStyle {
        TextStyle::new(self.em, Color::INK, HAlign::Left, VAlign::Baseline)
    }
}

/// One panel's cell: top-left corner and size in pixels, and its letter.
struct Cell<'a> {
    content: &'a PanelContent,
    x: f32,
    y: u32,
    width: u32,
    height: u32,
    label: Option<String>,
}

impl Cell<'_> {
    fn label_at(&self, em: f32) -> (f32, f32) {
        (self.x + 0.4 * em, self.y as f32 + 0.4 * em)
    }
}

/// Non-finite or non-positive weights count as 1 rather than breaking the row.
fn weight_of(w: f32) -> f32 {
    if w.is_finite() && w > 0.0 { w } else { 1.0 }
}

/// Renders a panel at its cell size; plots and frames without a font of their own use the
/// figure's (frames a little smaller), so lettering matches across panels.
fn render_panel(content: &PanelContent, w: u32, h: u32, em: f32) -> Result<Option<Image>> {
    Ok(match content {
        PanelContent::Frame(f) if f.style.font_px.is_none() => {
            let mut f = f.as_ref().clone();
            f.style.font_px = Some(0.9 * em);
            Some(f.render(w, h)?)
        }
        PanelContent::Frame(f) => Some(f.render(w, h)?),
        PanelContent::Plot(p) => Some(plot_for_panel(p, em).render(w, h)?),
        PanelContent::Image(img) => Some(shrink_to_fit(img, w, h)),
        PanelContent::Empty => None,
    })
}

/// The plot of a panel, with the figure's font unless it sets its own.
fn plot_for_panel(p: &Plot, em: f32) -> std::borrow::Cow<'_, Plot> {
    if p.font_px.is_some() {
        return std::borrow::Cow::Borrowed(p);
    }
    let mut p = p.clone();
    p.font_px = Some(em);
    std::borrow::Cow::Owned(p)
}

/// Area-averaged downscale so that `img` fits in `w` × `h`; unchanged if it already fits.
fn shrink_to_fit(img: &Image, w: u32, h: u32) -> Image {
    let s = (f64::from(w) / f64::from(img.width.max(1)))
        .min(f64::from(h) / f64::from(img.height.max(1)));
    if s >= 1.0 || img.rgba.len() != 4 * img.width as usize * img.height as usize {
        return img.clone();
    }
    let nw = ((f64::from(img.width) * s).floor() as u32).max(1);
    let nh = ((f64::from(img.height) * s).floor() as u32).max(1);
    let mut rgba = Vec::with_capacity(4 * nw as usize * nh as usize);
    for y in 0..nh {
        let sy0 = (u64::from(y) * u64::from(img.height) / u64::from(nh)) as u32;
        let sy1 = ((u64::from(y + 1) * u64::from(img.height)).div_ceil(u64::from(nh)) as u32)
            .max(sy0 + 1);
        for x in 0..nw {
            let sx0 = (u64::from(x) * u64::from(img.width) / u64::from(nw)) as u32;
            let sx1 = ((u64::from(x + 1) * u64::from(img.width)).div_ceil(u64::from(nw)) as u32)
                .max(sx0 + 1);
            let mut acc = [0u64; 4];
            for sy in sy0..sy1.min(img.height) {
                for sx in sx0..sx1.min(img.width) {
                    let i = 4 * (sy as usize * img.width as usize + sx as usize);
                    for (a, &v) in acc.iter_mut().zip(&img.rgba[i..i + 4]) {
                        *a += u64::from(v);
                    }
                }
            }
            let n = u64::from(sy1.min(img.height) - sy0) * u64::from(sx1.min(img.width) - sx0);
            rgba.extend(acc.map(|v| ((v + n / 2) / n.max(1)) as u8));
        }
    }
    Image {
        width: nw,
        height: nh,
        rgba,
    }
}

/// Copies `img` centred into the cell at (x, y) of size w × h.
fn blit_centred(canvas: &mut Canvas, img: &Image, x: i32, y: i32, w: u32, h: u32) {
    let ox = x + (w as i32 - img.width as i32) / 2;
    let oy = y + (h as i32 - img.height as i32) / 2;
    for (k, px) in img.rgba.chunks_exact(4).enumerate() {
        let (ix, iy) = (
            (k % img.width as usize) as i32,
            (k / img.width as usize) as i32,
        );
        let c = Color::rgba(px[0], px[1], px[2], px[3]);
        canvas.blend_pixel(ox + ix, oy + iy, c.premultiplied(), 1.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shrink_averages_and_keeps_aspect() {
        let mut img = Image::filled(4, 2, Color::WHITE).unwrap();
        for p in img.rgba.chunks_exact_mut(4).step_by(2) {
            p[..3].copy_from_slice(&[0, 0, 0]);
        }
        let small = shrink_to_fit(&img, 2, 2);
        assert_eq!((small.width, small.height), (2, 1));
        assert_eq!(small.pixel(0, 0).unwrap().r, 128);
    }

    #[test]
    fn grid_pads_the_last_row_and_height_adds_up() {
        let panels = (0..3)
            .map(|_| Panel::image(Image::filled(10, 10, Color::BLACK).unwrap()))
            .collect();
        let fig = Figure {
            font_px: Some(10.0),
            ..Figure::grid(200, 2, 50, panels)
        };
        assert_eq!(fig.rows.len(), 2);
        assert!(matches!(fig.rows[1].panels[1].content, PanelContent::Empty));
        let img = fig.render().unwrap();
        assert_eq!(img.height, 6 + 50 + 6 + 50 + 6);
        let err = Figure { width: 0, ..fig }.render().unwrap_err().to_string();
        assert!(err.contains("width = 0"), "{err}");
    }
}
