//! Golden images of small scenes, compared with a tolerance (resvg's harness style).
//!
//! Regenerate on purpose with `SHEARBOX_REGEN_GOLDEN=1 cargo test -p shearbox-render --release
//! --test golden`, then look at the PNGs before committing them. On a mismatch the actual
//! image and a diff (differing pixels red over a faded copy of the golden) are written to
//! render/tests/output/ and the failure message names them.

use std::path::PathBuf;

use shearbox_render::{
    Axis, Color, Crack, CrackKind, CrackShape, Dash, Disk, DiskFill, Figure, FigureRow, ForceChain,
    Image, LegendPlacement, MarkerShape, ModelFrame, Panel, Plot, Segment, Series, ViewWindow,
};

/// A pixel "differs" when a channel is off by more than this (of 255)...
const CHANNEL_TOLERANCE: u8 = 16;
/// ...and an image fails when more than this fraction of its pixels differ. Anti-aliased
/// edge pixels may move by a few levels between CPUs and compiler versions (tiny-skia picks
/// SIMD paths per target, glyph outlines go through f32 maths), which touches a few edge
/// pixels; a real regression (a moved line, a wrong colour, a lost layer or label) changes
/// hundreds of pixels by far more than the tolerance.
const MAX_DIFFERING_FRACTION: f64 = 0.002;

fn dir(sub: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join(sub)
}

fn check_golden(name: &str, actual: &Image) {
    let golden_path = dir("golden").join(format!("{name}.png"));
    if std::env::var("SHEARBOX_REGEN_GOLDEN").as_deref() == Ok("1") {
        std::fs::create_dir_all(dir("golden")).unwrap();
        std::fs::write(&golden_path, actual.to_png().unwrap()).unwrap();
        eprintln!("regenerated {}", golden_path.display());
        return;
    }
    let bytes = std::fs::read(&golden_path).unwrap_or_else(|e| {
        panic!(
            "cannot read {} ({e}); create it with SHEARBOX_REGEN_GOLDEN=1",
            golden_path.display()
        )
    });
    let golden = image::load_from_memory(&bytes).unwrap().to_rgba8();
    let out = dir("output");
    std::fs::create_dir_all(&out).unwrap();
    let actual_path = out.join(format!("{name}-actual.png"));
    if (golden.width(), golden.height()) != (actual.width, actual.height) {
        std::fs::write(&actual_path, actual.to_png().unwrap()).unwrap();
        panic!(
            "{name}: size {}x{} differs from the golden {}x{}; actual image at {}",
            actual.width,
            actual.height,
            golden.width(),
            golden.height(),
            actual_path.display()
        );
    }
    let mut diff = Image::filled(actual.width, actual.height, Color::WHITE).unwrap();
    let mut differing = 0usize;
    for (i, (g, a)) in golden
        .as_raw()
        .chunks_exact(4)
        .zip(actual.rgba.chunks_exact(4))
        .enumerate()
    {
        let off = g
            .iter()
            .zip(a)
            .map(|(x, y)| x.abs_diff(*y))
            .max()
            .unwrap_or(0);
        let px = &mut diff.rgba[4 * i..4 * i + 4];
        if off > CHANNEL_TOLERANCE {
            differing += 1;
            px.copy_from_slice(&[255, 0, 0, 255]);
        } else {
            // Faded golden, so the red pixels can be located in the picture.
            for k in 0..3 {
                px[k] = 255 - (255 - g[k]) / 4;
            }
        }
    }
    let fraction = differing as f64 / (actual.width as f64 * actual.height as f64);
    if fraction > MAX_DIFFERING_FRACTION {
        let diff_path = out.join(format!("{name}-diff.png"));
        std::fs::write(&actual_path, actual.to_png().unwrap()).unwrap();
        std::fs::write(&diff_path, diff.to_png().unwrap()).unwrap();
        panic!(
            "{name}: {differing} pixels ({:.3}%) differ from {} by more than {CHANNEL_TOLERANCE}; \
             actual image at {}, diff at {}",
            100.0 * fraction,
            golden_path.display(),
            actual_path.display(),
            diff_path.display()
        );
    }
}

/// Two blocks of a few particles across a joint, with every layer of a frame.
fn all_layers_frame() -> ModelFrame {
    let mut disks = Vec::new();
    for row in 0..4 {
        for col in 0..7 {
            let x = 1.0 + 2.0 * f64::from(col) + if row % 2 == 1 { 1.0 } else { 0.0 };
            let y = 1.0 + 1.8 * f64::from(row);
            let r = 0.85 + 0.1 * f64::from((row * 7 + col) % 3);
            disks.push(Disk {
                centre: [x, y],
                radius_mm: r,
                fill: DiskFill::Group(u32::from(row >= 2)),
            });
        }
    }
    let centre = |i: usize| disks[i].centre;
    let bonds = (0..27)
        .filter(|i| i % 7 != 6)
        .map(|i| Segment {
            a: centre(i),
            b: centre(i + 1),
        })
        .collect();
    let forces = (0..21)
        .map(|i| ForceChain {
            a: centre(i),
            b: centre(i + 7),
            force_n: if i % 5 == 0 {
                -30.0
            } else {
                10.0 + 9.0 * (i % 4) as f64
            },
        })
        .collect();
    ModelFrame {
        title: Some("All layers".into()),
        view: Some(ViewWindow::new(-0.5, -0.5, 15.5, 7.5)),
        group_names: vec!["lower block".into(), "upper block".into()],
        disks,
        bonds,
        forces,
        cracks: vec![
            Crack::across_contact(CrackKind::Tensile, [5.5, 5.5], [0.5, 1.0], 1.6),
            Crack {
                kind: CrackKind::Shear,
                shape: CrackShape::Between {
                    a: [9.5, 2.8],
                    b: [10.5, 4.2],
                },
            },
        ],
        smooth_joints: (0..7)
            .map(|k| {
                let x = 1.0 + 2.0 * f64::from(k);
                Segment {
                    a: [x - 0.6, 3.5],
                    b: [x + 0.6, 3.5],
                }
            })
            .collect(),
        walls: vec![
            Segment {
                a: [-0.2, -0.2],
                b: [15.2, -0.2],
            },
            Segment {
                a: [-0.2, -0.2],
                b: [-0.2, 7.2],
            },
        ],
        ..Default::default()
    }
}

fn two_axis_plot() -> Plot {
    let u: Vec<f64> = (0..=60).map(|k| 0.1 * f64::from(k)).collect();
    let stress = u
        .iter()
        .map(|&u| {
            [
                u,
                3.0 * (u / 1.5) * (1.0 - u / 1.5).exp() + 0.3 * u.min(1.0),
            ]
        })
        .collect();
    let dilation = u.iter().map(|&u| [u, 0.6 * (u / 2.0).tanh()]).collect();
    let peaks = vec![[1.0, 2.9], [2.0, 3.1], [4.0, 2.2]];
    Plot::new("Shear displacement (mm)", "Shear stress (MPa)")
        .title("Two y axes")
        .add_y_axis(Axis::new("Normal displacement (mm)").color(Color::rgb(31, 119, 180)))
        .with_series(Series::line("Shear stress", stress).color(Color::INK))
        .with_series(
            Series::line("Dilation", dilation)
                .on_axis(1)
                .color(Color::rgb(31, 119, 180))
                .dash(Dash::Dashed),
        )
        .with_series(
            Series::markers("Peaks", peaks, MarkerShape::Square).color(Color::rgb(214, 39, 40)),
        )
        .legend(LegendPlacement::Auto)
}

#[test]
fn golden_frame_with_all_layers() {
    check_golden(
        "frame_all_layers",
        &all_layers_frame().render(560, 340).unwrap(),
    );
}

#[test]
fn golden_plot_with_two_y_axes_and_legend() {
    check_golden("plot_two_axes", &two_axis_plot().render(640, 420).unwrap());
}

#[test]
fn golden_composed_figure() {
    let fig = Figure::new(800)
        .row(FigureRow::new(300, vec![Panel::plot(two_axis_plot()).weight(1.2), Panel::frame(all_layers_frame())]))
        .caption("Fig. 1. A plot and a model snapshot side by side, with a caption long enough to wrap onto a second line.");
    check_golden("figure_composed", &fig.render().unwrap());
}
