//! Model frames: the draw list of one snapshot of a DEM sample (docs/model.md, "Study
//! findings and figures"; Figs. 5 and 10).
//!
//! Plain serde data in world millimetres with y up, built by the engine's snapshot layer.
//! Layers are drawn bottom to top: particles, parallel bonds, contact forces, smooth joints,
//! walls, cracks — cracks last because they are what a reader of the study looks for.

mod decor;
mod draw;
mod view;

pub use view::{FrameLayout, PixelRect, ViewWindow, WorldToPixel};

use serde::{Deserialize, Serialize};

use crate::color::Color;

/// A point in world millimetres, `[x, y]` with y up.
pub type PointMm = [f64; 2];

/// One snapshot of a model, ready to draw.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ModelFrame {
    /// Drawn above the model, e.g. "JRC 18–20, σn = 4 MPa, u = 1.2 mm".
    pub title: Option<String>,
    /// The world rectangle to show (zoom on the joint band); `None` fits everything drawn.
    pub view: Option<ViewWindow>,
    pub disks: Vec<Disk>,
    /// Legend names for particle groups (index = `DiskFill::Group` index), e.g.
    /// ["upper block", "lower block"]; empty gives a single "Particles" entry.
    pub group_names: Vec<String>,
    /// Fills for particle groups; empty uses `color::GROUP_PALETTE`.
    pub group_colors: Vec<Color>,
    /// Parallel bonds, drawn as thin lines between the bonded particles' centres.
    pub bonds: Vec<Segment>,
    /// Contact forces, drawn between the contacting particles' centres, width ∝ |force|.
    pub forces: Vec<ForceChain>,
    pub force_scale: ForceScale,
    pub cracks: Vec<Crack>,
    /// Smooth-joint contacts, each drawn as a short green segment (the joint plane locally).
    pub smooth_joints: Vec<Segment>,
    pub walls: Vec<Segment>,
    pub style: FrameStyle,
}

/// A particle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Disk {
    pub centre: PointMm,
    pub radius_mm: f64,
    pub fill: DiskFill,
}

/// How a particle is coloured.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DiskFill {
    /// Group (block, layer) index into the frame's group colours.
    Group(u32),
    /// Grey level, 0 black to 1 white (e.g. a scalar field the caller has normalised).
    Grey(f32),
    Color(Color),
}

/// A straight segment between two world points.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Segment {
    pub a: PointMm,
    pub b: PointMm,
}

/// A contact force between two particle centres; compression positive, tension negative
/// (PFC2D's sign convention for normal contact force).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ForceChain {
    pub a: PointMm,
    pub b: PointMm,
    pub force_n: f64,
}

/// Line width of force chains: |force| / `max_force_n` × `max_width_px`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ForceScale {
    /// Width of the largest force; `None` uses half the mean particle diameter on screen
    /// (clamped to 1–10 px), so chains look alike at any zoom.
    pub max_width_px: Option<f32>,
    /// The force drawn at full width; `None` uses the largest |force| of this frame. Fix it
    /// across the frames of an animation so widths compare.
    pub max_force_n: Option<f64>,
}

/// Bond breakage mode (Potyondy & Cundall 2004): drawn red (tensile) or blue (shear).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CrackKind {
    Tensile,
    Shear,
}

/// A broken bond, drawn as a short segment across the contact.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Crack {
    pub kind: CrackKind,
    pub shape: CrackShape,
}

/// Where a crack is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CrackShape {
    /// Centred at `centre`, along direction `angle_rad` (anticlockwise from +x; the crack
    /// itself, i.e. perpendicular to the contact normal), `length_mm` long (PFC uses the
    /// bond diameter).
    Across {
        centre: PointMm,
        angle_rad: f64,
        length_mm: f64,
    },
    /// From `a` to `b`.
    Between { a: PointMm, b: PointMm },
}

impl Crack {
    /// A crack at a contact point, perpendicular to the contact normal `normal` (any length).
    pub fn across_contact(
        kind: CrackKind,
        centre: PointMm,
        normal: [f64; 2],
        length_mm: f64,
    ) -> Crack {
        let angle_rad = normal[1].atan2(normal[0]) + std::f64::consts::FRAC_PI_2;
        Crack {
            kind,
            shape: CrackShape::Across {
                centre,
                angle_rad,
                length_mm,
            },
        }
    }

    /// The crack's end points in world millimetres.
    pub fn endpoints(&self) -> (PointMm, PointMm) {
        match self.shape {
            CrackShape::Between { a, b } => (a, b),
            CrackShape::Across {
                centre,
                angle_rad,
                length_mm,
            } => {
                let (s, c) = angle_rad.sin_cos();
                let h = 0.5 * length_mm;
                (
                    [centre[0] - h * c, centre[1] - h * s],
                    [centre[0] + h * c, centre[1] + h * s],
                )
            }
        }
    }
}

/// Line widths, colours and decorations. Widths in `pt` scale with the text: 1 pt is a tenth
/// of the font size in pixels, so a frame rendered larger keeps its proportions.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct FrameStyle {
    /// Font size (em) in pixels; `None` picks one from the image size.
    pub font_px: Option<f32>,
    pub background: Color,
    pub bond_color: Color,
    pub bond_width_pt: f32,
    pub compression_color: Color,
    pub tension_color: Color,
    pub tensile_crack_color: Color,
    pub shear_crack_color: Color,
    /// Crack line width, capped at a third of the mean particle diameter on screen and
    /// never thinner than 1.5 px.
    pub crack_width_pt: f32,
    /// Cracks shorter than this on screen are lengthened to it, so that they stay visible
    /// in a whole-sample view.
    pub crack_min_length_px: f32,
    pub smooth_joint_color: Color,
    pub smooth_joint_width_pt: f32,
    pub wall_color: Color,
    pub wall_width_pt: f32,
    /// Outline disks in a darker shade of their fill when they are at least this many pixels
    /// in radius (below that an outline would only darken the picture); `None` never.
    pub disk_outline_min_radius_px: Option<f32>,
    pub legend: bool,
    pub scale_bar: bool,
}

impl Default for FrameStyle {
    fn default() -> Self {
        FrameStyle {
            font_px: None,
            background: Color::WHITE,
            bond_color: Color::BOND,
            bond_width_pt: 0.25,
            compression_color: Color::COMPRESSION,
            tension_color: Color::TENSION,
            tensile_crack_color: Color::TENSILE_RED,
            shear_crack_color: Color::SHEAR_BLUE,
            crack_width_pt: 1.2,
            crack_min_length_px: 5.0,
            smooth_joint_color: Color::SMOOTH_JOINT_GREEN,
            smooth_joint_width_pt: 1.0,
            wall_color: Color::WALL,
            wall_width_pt: 1.2,
            disk_outline_min_radius_px: Some(4.0),
            legend: true,
            scale_bar: true,
        }
    }
}
