//! Random draw lists — NaN, infinities, huge and negative values included — render without
//! panicking and at the requested size, or fail with an error for an invalid size.

use proptest::prelude::*;
use shearbox_render::{
    Crack, CrackKind, CrackShape, Disk, DiskFill, ForceChain, LegendPlacement, ModelFrame, Plot,
    Segment, Series, ViewWindow,
};

/// Mostly ordinary numbers, often special ones.
fn num() -> impl Strategy<Value = f64> {
    prop_oneof![
        6 => -50.0..50.0f64,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(1e300),
        1 => Just(0.0),
    ]
}

fn point() -> impl Strategy<Value = [f64; 2]> {
    [num(), num()]
}

fn frame() -> impl Strategy<Value = ModelFrame> {
    (
        proptest::collection::vec((point(), num(), 0u32..4), 0..30),
        proptest::collection::vec((point(), point(), num()), 0..30),
        proptest::collection::vec((point(), num(), num(), any::<bool>()), 0..10),
        proptest::collection::vec((point(), point()), 0..6),
        proptest::option::of((num(), num(), num(), num())),
    )
        .prop_map(|(disks, forces, cracks, segs, view)| ModelFrame {
            title: Some("random".into()),
            view: view.map(|(a, b, c, d)| ViewWindow::new(a, b, c, d)),
            disks: disks
                .into_iter()
                .map(|(centre, r, g)| Disk {
                    centre,
                    radius_mm: r,
                    fill: DiskFill::Group(g),
                })
                .collect(),
            forces: forces
                .into_iter()
                .map(|(a, b, force_n)| ForceChain { a, b, force_n })
                .collect(),
            cracks: cracks
                .into_iter()
                .map(|(centre, angle_rad, length_mm, tensile)| Crack {
                    kind: if tensile {
                        CrackKind::Tensile
                    } else {
                        CrackKind::Shear
                    },
                    shape: CrackShape::Across {
                        centre,
                        angle_rad,
                        length_mm,
                    },
                })
                .collect(),
            walls: segs.iter().map(|&(a, b)| Segment { a, b }).collect(),
            smooth_joints: segs.iter().map(|&(a, b)| Segment { a, b }).collect(),
            ..Default::default()
        })
}

fn plot() -> impl Strategy<Value = Plot> {
    (
        proptest::collection::vec(
            (
                proptest::collection::vec(point(), 0..20),
                0usize..3,
                any::<bool>(),
            ),
            0..5,
        ),
        proptest::option::of((num(), num())),
        0usize..7,
    )
        .prop_map(|(series, x_range, legend)| {
            let legend = [
                LegendPlacement::Auto,
                LegendPlacement::TopLeft,
                LegendPlacement::TopRight,
                LegendPlacement::BottomLeft,
                LegendPlacement::BottomRight,
                LegendPlacement::Below,
                LegendPlacement::Hidden,
            ][legend];
            let mut plot = Plot::new("x (mm)", "y (MPa)")
                .add_y_axis(shearbox_render::Axis::new("right"))
                .legend(legend);
            plot.x_axis.range = x_range.map(|(a, b)| [a, b]);
            for (k, (points, axis, markers)) in series.into_iter().enumerate() {
                let s = if markers {
                    Series::markers(
                        format!("s{k}"),
                        points,
                        shearbox_render::MarkerShape::TriangleUp,
                    )
                } else {
                    Series::line(format!("s{k}"), points)
                };
                plot = plot.with_series(s.on_axis(axis));
            }
            plot
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

    #[test]
    fn random_frames_render(frame in frame(), w in 1u32..260, h in 1u32..160) {
        let img = frame.render(w, h).unwrap();
        prop_assert_eq!((img.width, img.height), (w, h));
    }

    #[test]
    fn random_plots_render(plot in plot(), w in 1u32..400, h in 1u32..300) {
        let img = plot.render(w, h).unwrap();
        prop_assert_eq!((img.width, img.height), (w, h));
    }
}
