//! SVG output: a drawing surface that writes elements instead of pixels, so a plot or a
//! figure of plots becomes a vector file with real text for journals and LaTeX. One
//! element per line, attributes in a fixed order and coordinates with two decimals, so the
//! same input gives the same bytes.
//!
//! Text is placed with the shipped font's metrics (the anchor's height above the baseline)
//! and `text-anchor` for the horizontal alignment, so a viewer's own sans-serif lines up
//! too; the font is asked for by name first (DejaVu Sans, whose metrics the layout used,
//! then Verdana, its near twin in width).

use std::fmt::Write;

use crate::color::Color;
use crate::frame::PixelRect;
use crate::surface::{Cap, Join, PathOp, Shape, StrokeStyle, Surface, TextStyle};
use crate::text::{self, HAlign};

const FONT_FAMILY: &str = "'DejaVu Sans', 'Bitstream Vera Sans', Verdana, sans-serif";

/// What an open element is, so that it is closed in order.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Open {
    Group,
    Clip,
    /// A nested `<svg>` (a figure's panel) of this size.
    Viewport(u32, u32),
}

/// An SVG document being written.
pub(crate) struct SvgWriter {
    out: String,
    size: (u32, u32),
    open: Vec<Open>,
    clips: usize,
}

impl SvgWriter {
    /// A document `width` × `height` pixels on `background`.
    pub fn new(width: u32, height: u32, background: Color) -> SvgWriter {
        let mut out = String::new();
        out.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        let _ = writeln!(
            out,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{width}\" height=\"{height}\" viewBox=\"0 0 {width} {height}\" font-family=\"{FONT_FAMILY}\" xml:space=\"preserve\">"
        );
        let _ = writeln!(
            out,
            "<rect width=\"{width}\" height=\"{height}\"{}/>",
            paint_attrs("fill", background)
        );
        SvgWriter {
            out,
            size: (width, height),
            open: Vec::new(),
            clips: 0,
        }
    }

    /// Starts a panel: what follows is drawn in a `width` × `height` viewport at (x, y),
    /// clipped to it, as the raster draws a panel into its own image.
    pub fn push_viewport(&mut self, x: f32, y: f32, width: u32, height: u32) {
        let _ = writeln!(
            self.out,
            "<svg x=\"{}\" y=\"{}\" width=\"{width}\" height=\"{height}\" viewBox=\"0 0 {width} {height}\" overflow=\"hidden\">",
            num(x),
            num(y)
        );
        self.open.push(Open::Viewport(width, height));
    }

    /// Ends the innermost panel (and anything left open inside it).
    pub fn pop_viewport(&mut self) {
        while let Some(top) = self.open.pop() {
            self.close(top);
            if matches!(top, Open::Viewport(..)) {
                break;
            }
        }
    }

    /// The finished document.
    pub fn finish(mut self) -> String {
        while let Some(top) = self.open.pop() {
            self.close(top);
        }
        self.out.push_str("</svg>\n");
        self.out
    }

    fn close(&mut self, what: Open) {
        self.out.push_str(match what {
            Open::Group | Open::Clip => "</g>\n",
            Open::Viewport(..) => "</svg>\n",
        });
    }

    fn size(&self) -> (u32, u32) {
        self.open
            .iter()
            .rev()
            .find_map(|o| match o {
                Open::Viewport(w, h) => Some((*w, *h)),
                _ => None,
            })
            .unwrap_or(self.size)
    }
}

impl Surface for SvgWriter {
    fn width(&self) -> u32 {
        self.size().0
    }

    fn height(&self) -> u32 {
        self.size().1
    }

    fn fill(&mut self, shape: &Shape, color: Color) {
        if let Some(d) = path_data(shape) {
            let _ = writeln!(self.out, "<path d=\"{d}\"{}/>", paint_attrs("fill", color));
        }
    }

    fn stroke(&mut self, shape: &Shape, color: Color, style: &StrokeStyle) {
        let Some(d) = path_data(shape) else {
            return;
        };
        if !(style.width.is_finite() && style.width > 0.0) {
            return;
        }
        let mut attrs = format!(
            " fill=\"none\"{} stroke-width=\"{}\"",
            paint_attrs("stroke", color),
            num(style.width)
        );
        match style.cap {
            Cap::Butt => {}
            Cap::Round => attrs.push_str(" stroke-linecap=\"round\""),
            Cap::Square => attrs.push_str(" stroke-linecap=\"square\""),
        }
        if style.join == Join::Round {
            attrs.push_str(" stroke-linejoin=\"round\"");
        }
        if let (Some(dash), Some(_)) = (&style.dash, style.valid_dash()) {
            let lengths: Vec<String> = dash.iter().map(|&v| num3(v)).collect();
            let _ = write!(attrs, " stroke-dasharray=\"{}\"", lengths.join(" "));
        }
        let _ = writeln!(self.out, "<path d=\"{d}\"{attrs}/>");
    }

    fn text(&mut self, s: &str, (x, y): (f32, f32), style: TextStyle) {
        let em = style.em;
        if s.is_empty() || !(x.is_finite() && y.is_finite() && em.is_finite()) || em <= 0.0 {
            return;
        }
        let (_, below) = text::anchor_offsets(s, em, style.h, style.v);
        // The baseline's start in the text's own frame; a vertical string is turned a
        // quarter anticlockwise about it, so "below the baseline" points to the right.
        let (bx, by) = if style.vertical {
            (x - below, y)
        } else {
            (x, y - below)
        };
        let (bx, by) = (num(bx), num(by));
        let _ = write!(
            self.out,
            "<text x=\"{bx}\" y=\"{by}\" font-size=\"{}\"{}",
            num(em),
            paint_attrs("fill", style.color)
        );
        match style.h {
            HAlign::Left => {}
            HAlign::Center => self.out.push_str(" text-anchor=\"middle\""),
            HAlign::Right => self.out.push_str(" text-anchor=\"end\""),
        }
        if style.vertical {
            let _ = write!(self.out, " transform=\"rotate(-90 {bx} {by})\"");
        }
        self.out.push('>');
        let mut shift = 0.0f32;
        for span in text::spans(s, em) {
            let dy = span.shift - shift;
            shift = span.shift;
            let escaped = escape(&span.text);
            if span.scale == 1.0 && dy == 0.0 {
                self.out.push_str(&escaped);
                continue;
            }
            self.out.push_str("<tspan");
            if span.scale != 1.0 {
                let _ = write!(self.out, " font-size=\"{}\"", num(em * span.scale));
            }
            if dy != 0.0 {
                let _ = write!(self.out, " dy=\"{}\"", num(dy));
            }
            let _ = write!(self.out, ">{escaped}</tspan>");
        }
        self.out.push_str("</text>\n");
    }

    fn clip(&mut self, rect: Option<PixelRect>) {
        // A clip ends at the innermost panel's edge at the latest.
        if let Some(k) = self.open.iter().rposition(|o| *o == Open::Clip)
            && !self.open[k..]
                .iter()
                .any(|o| matches!(o, Open::Viewport(..)))
        {
            while let Some(top) = self.open.pop() {
                self.close(top);
                if top == Open::Clip {
                    break;
                }
            }
        }
        let Some(r) = rect.filter(finite_rect) else {
            return;
        };
        let id = format!("clip{}", self.clips);
        self.clips += 1;
        let _ = writeln!(
            self.out,
            "<clipPath id=\"{id}\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>",
            num(r.x),
            num(r.y),
            num(r.width),
            num(r.height)
        );
        let _ = writeln!(self.out, "<g clip-path=\"url(#{id})\">");
        self.open.push(Open::Clip);
    }

    fn begin_group(&mut self, class: &str, label: &str) {
        let _ = write!(self.out, "<g class=\"{}\"", escape(class));
        if !label.is_empty() {
            let _ = write!(self.out, " data-label=\"{}\"", escape(label));
        }
        self.out.push_str(">\n");
        self.open.push(Open::Group);
    }

    fn end_group(&mut self) {
        if self.open.last() == Some(&Open::Group) {
            self.open.pop();
            self.close(Open::Group);
        }
    }
}

fn finite_rect(r: &PixelRect) -> bool {
    [r.x, r.y, r.width, r.height].iter().all(|v| v.is_finite()) && r.width >= 0.0 && r.height >= 0.0
}

/// `fill="#rrggbb"` (or stroke), with an opacity when the colour is not opaque.
fn paint_attrs(what: &str, c: Color) -> String {
    let hex = Color::rgb(c.r, c.g, c.b).to_hex();
    if c.a == 255 {
        format!(" {what}=\"{hex}\"")
    } else {
        let alpha = num3(f32::from(c.a) / 255.0);
        format!(" {what}=\"{hex}\" {what}-opacity=\"{alpha}\"")
    }
}

/// The path's `d`, `None` when it draws nothing or has a non-finite coordinate (the
/// raster skips those too).
fn path_data(shape: &Shape) -> Option<String> {
    let mut d = String::new();
    let mut drawn = false;
    for op in &shape.ops {
        match *op {
            PathOp::MoveTo(x, y) => {
                finite(&[x, y])?;
                let _ = write!(d, "M{} {}", num(x), num(y));
            }
            PathOp::LineTo(x, y) => {
                finite(&[x, y])?;
                let _ = write!(d, "L{} {}", num(x), num(y));
                drawn = true;
            }
            PathOp::Close => d.push('Z'),
            PathOp::Circle(x, y, r) => {
                finite(&[x, y, r])?;
                if r > 0.0 {
                    let (l, rr, cy, rad) = (num(x - r), num(x + r), num(y), num(r));
                    let _ = write!(
                        d,
                        "M{rr} {cy}A{rad} {rad} 0 1 0 {l} {cy}A{rad} {rad} 0 1 0 {rr} {cy}Z"
                    );
                    drawn = true;
                }
            }
            PathOp::Rect(r) => {
                if !finite_rect(&r) {
                    return None;
                }
                let (x0, y0, x1, y1) = (num(r.x), num(r.y), num(r.right()), num(r.bottom()));
                let _ = write!(d, "M{x0} {y0}L{x1} {y0}L{x1} {y1}L{x0} {y1}Z");
                drawn = true;
            }
        }
    }
    drawn.then_some(d)
}

fn finite(values: &[f32]) -> Option<()> {
    values.iter().all(|v| v.is_finite()).then_some(())
}

/// A coordinate with at most two decimals and no trailing zeros: "12", "12.5", "-0.25".
fn num(v: f32) -> String {
    trimmed(format!("{v:.2}"))
}

/// As `num`, with three decimals (opacities, dash lengths of a fraction of a pixel).
fn num3(v: f32) -> String {
    trimmed(format!("{v:.3}"))
}

fn trimmed(s: String) -> String {
    let t = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        &s
    };
    if t == "-0" { "0".into() } else { t.into() }
}

/// Text and attribute values with XML's special characters escaped and the characters
/// XML 1.0 cannot hold (most control characters) left out.
fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\t' | '\n' | '\r' => out.push(c),
            c if c < ' ' || c == '\u{fffe}' || c == '\u{ffff}' => {}
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short_and_fixed() {
        assert_eq!(num(12.0), "12");
        assert_eq!(num(12.5), "12.5");
        assert_eq!(num(-0.001), "0");
        assert_eq!(num(1.23456), "1.23");
        assert_eq!(num3(235.0 / 255.0), "0.922");
        assert_eq!(num(100.0), "100");
    }

    #[test]
    fn escaping_keeps_text_and_drops_what_xml_cannot_hold() {
        assert_eq!(
            escape("a<b & \"c\" 'd'>"),
            "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;"
        );
        assert_eq!(escape("x\u{1}y\u{7f}σ"), "xy\u{7f}σ");
    }

    #[test]
    fn non_finite_or_empty_paths_are_left_out() {
        let mut s = Shape::new();
        s.move_to(0.0, 0.0);
        assert_eq!(path_data(&s), None);
        s.line_to(f32::NAN, 1.0);
        assert_eq!(path_data(&s), None);
        let mut s = Shape::new();
        s.move_to(0.0, 0.0);
        s.line_to(1.5, 2.0);
        assert_eq!(path_data(&s).as_deref(), Some("M0 0L1.5 2"));
    }

    #[test]
    fn clips_and_panels_close_in_order() {
        let mut w = SvgWriter::new(100, 50, Color::WHITE);
        w.push_viewport(10.0, 0.0, 40, 30);
        assert_eq!((w.width(), w.height()), (40, 30));
        w.clip(Some(PixelRect {
            x: 1.0,
            y: 1.0,
            width: 10.0,
            height: 10.0,
        }));
        w.begin_group("series", "a");
        w.pop_viewport();
        assert_eq!(w.width(), 100);
        w.clip(None);
        let doc = w.finish();
        let opened = doc.matches("<g").count() + doc.matches("<svg").count();
        let closed = doc.matches("</g>").count() + doc.matches("</svg>").count();
        assert_eq!(opened, closed, "{doc}");
    }
}
