//! Pixel-level checks: what is drawn lands where the exposed mappings say, in the colour the
//! study's figures use, and bad input neither panics nor produces a wrong-sized image.

use shearbox_render::{
    Color, Crack, CrackKind, CrackShape, Dash, Disk, DiskFill, ForceChain, ForceScale, Image,
    LegendPlacement, ModelFrame, Plot, RenderError, Segment, Series, ViewWindow,
};

fn empty_frame() -> ModelFrame {
    ModelFrame {
        view: Some(ViewWindow::new(0.0, 0.0, 20.0, 10.0)),
        ..Default::default()
    }
}

/// The pixel containing world point `p` in `frame` rendered at w × h.
fn pixel_of(frame: &ModelFrame, w: u32, h: u32, p: [f64; 2]) -> (u32, u32) {
    let [x, y] = frame.layout(w, h).unwrap().transform.to_px(p);
    (x.floor() as u32, y.floor() as u32)
}

fn is_red(c: Color) -> bool {
    c.r > 180 && c.g < 80 && c.b < 80
}

fn is_blue(c: Color) -> bool {
    c.b > 180 && c.r < 80 && c.g < 120
}

#[test]
fn tensile_crack_is_red_and_shear_crack_blue_where_their_world_points_map() {
    let mut frame = empty_frame();
    frame.disks = vec![Disk {
        centre: [5.0, 5.0],
        radius_mm: 3.0,
        fill: DiskFill::Group(0),
    }];
    frame.cracks = vec![
        Crack {
            kind: CrackKind::Tensile,
            shape: CrackShape::Between {
                a: [4.0, 5.0],
                b: [6.0, 5.0],
            },
        },
        Crack::across_contact(CrackKind::Shear, [15.0, 4.0], [1.0, 0.0], 2.0),
    ];
    let img = frame.render(800, 500).unwrap();
    let (x, y) = pixel_of(&frame, 800, 500, [5.0, 5.0]);
    assert!(
        is_red(img.pixel(x, y).unwrap()),
        "tensile crack at ({x}, {y}): {:?}",
        img.pixel(x, y)
    );
    // The shear crack is perpendicular to its normal (+x), so it runs vertically.
    for p in [[15.0, 4.0], [15.0, 4.7], [15.0, 3.3]] {
        let (x, y) = pixel_of(&frame, 800, 500, p);
        assert!(
            is_blue(img.pixel(x, y).unwrap()),
            "shear crack at {p:?}: {:?}",
            img.pixel(x, y)
        );
    }
    let (x, y) = pixel_of(&frame, 800, 500, [16.0, 4.0]);
    assert!(
        !is_blue(img.pixel(x, y).unwrap()),
        "the shear crack is not horizontal"
    );
}

#[test]
fn smooth_joints_are_green_and_walls_dark() {
    let mut frame = empty_frame();
    frame.smooth_joints = vec![Segment {
        a: [2.0, 2.0],
        b: [8.0, 2.0],
    }];
    frame.walls = vec![Segment {
        a: [2.0, 8.0],
        b: [18.0, 8.0],
    }];
    let img = frame.render(800, 500).unwrap();
    // A line centred on a pixel boundary shares its ink between two rows: take the row of
    // the three around the mapped point where the line is strongest.
    let strongest = |p: [f64; 2]| {
        let (x, y) = pixel_of(&frame, 800, 500, p);
        (y - 1..=y + 1)
            .map(|y| img.pixel(x, y).unwrap())
            .min_by_key(|c| c.r)
            .unwrap()
    };
    let c = strongest([5.0, 2.0]);
    assert!(c.g > 120 && c.r < 60 && c.b < 90, "smooth joint {c:?}");
    let c = strongest([10.0, 8.0]);
    assert!(c.r < 80 && c.g < 80 && c.b < 80, "wall {c:?}");
}

/// Pixels of ink across the chain (it runs along y = 5): the sum of darkness down the image
/// column through world x = 10, i.e. the drawn width in pixels, anti-aliased fringes included.
fn chain_thickness(force_n: f64) -> f64 {
    let mut frame = empty_frame();
    frame.style.legend = false;
    frame.style.scale_bar = false;
    frame.forces = vec![ForceChain {
        a: [2.0, 5.0],
        b: [18.0, 5.0],
        force_n,
    }];
    frame.force_scale = ForceScale {
        max_width_px: Some(12.0),
        max_force_n: Some(100.0),
    };
    let img = frame.render(400, 200).unwrap();
    let (x, _) = pixel_of(&frame, 400, 200, [10.0, 5.0]);
    let ink = |y| f64::from(255 - img.pixel(x, y).unwrap().r) / f64::from(255 - 20);
    (0..img.height).map(ink).sum()
}

#[test]
fn force_chain_width_grows_with_the_force() {
    let forces = [10.0, 25.0, 50.0, 100.0];
    let widths: Vec<f64> = forces.into_iter().map(chain_thickness).collect();
    assert!(widths.windows(2).all(|w| w[0] < w[1]), "{widths:?}");
    // Width ∝ force: 100 N is the full 12 px.
    for (f, w) in forces.iter().zip(&widths) {
        let expected = 12.0 * f / 100.0;
        assert!(
            (w - expected).abs() < 0.35,
            "{f} N drawn {w:.2} px across, expected {expected}"
        );
    }
}

#[test]
fn tension_and_compression_chains_differ_in_colour() {
    let mut frame = empty_frame();
    frame.forces = vec![
        ForceChain {
            a: [2.0, 3.0],
            b: [18.0, 3.0],
            force_n: 5.0,
        },
        ForceChain {
            a: [2.0, 7.0],
            b: [18.0, 7.0],
            force_n: -5.0,
        },
    ];
    frame.force_scale.max_width_px = Some(8.0);
    let img = frame.render(400, 240).unwrap();
    let at = |p| {
        let (x, y) = pixel_of(&frame, 400, 240, p);
        img.pixel(x, y).unwrap()
    };
    let (comp, tens) = (at([10.0, 3.0]), at([10.0, 7.0]));
    assert!(comp.r < 60 && comp.g < 60, "compression {comp:?}");
    assert!(tens.r > 200 && tens.b < 80, "tension {tens:?}");
}

#[test]
fn background_is_white_where_nothing_is_drawn_and_size_is_as_asked() {
    let mut frame = empty_frame();
    frame.disks = vec![Disk {
        centre: [3.0, 3.0],
        radius_mm: 1.0,
        fill: DiskFill::Grey(0.2),
    }];
    let img = frame.render(321, 123).unwrap();
    assert_eq!((img.width, img.height), (321, 123));
    assert_eq!(img.rgba.len(), 4 * 321 * 123);
    let (x, y) = pixel_of(&frame, 321, 123, [15.0, 7.0]);
    assert_eq!(img.pixel(x, y), Some(Color::WHITE));
    assert_eq!(img.pixel(0, 0), Some(Color::WHITE));
    let (x, y) = pixel_of(&frame, 321, 123, [3.0, 3.0]);
    assert_eq!(img.pixel(x, y), Some(Color::grey(0.2)));

    let plot = Plot::new("x", "y").with_series(Series::line("a", vec![[0.0, 0.0], [1.0, 1.0]]));
    let img = plot.render(333, 222).unwrap();
    assert_eq!((img.width, img.height), (333, 222));
    assert_eq!(img.pixel(332, 221), Some(Color::WHITE));
}

#[test]
fn plot_series_passes_through_the_pixel_of_each_data_point() {
    let pts = vec![[0.0, 0.0], [1.0, 1.5], [2.0, 0.5], [3.0, 2.0]];
    let right = vec![[0.0, 100.0], [3.0, 400.0]];
    let plot = Plot::new("Shear displacement (mm)", "Shear stress (MPa)")
        .add_y_axis(shearbox_render::Axis::new("Cracks"))
        .with_series(Series::line("stress", pts.clone()).color(Color::rgb(230, 0, 0)))
        .with_series(
            Series::line("cracks", right.clone())
                .color(Color::rgb(0, 0, 230))
                .on_axis(1),
        )
        .legend(LegendPlacement::Hidden);
    let (w, h) = (900, 600);
    let layout = plot.layout(w, h).unwrap();
    let img = plot.render(w, h).unwrap();
    for p in &pts[1..3] {
        let [x, y] = layout.data_to_px(0, p[0], p[1]).unwrap();
        let c = img.pixel(x as u32, y as u32).unwrap();
        assert!(
            c.r > 150 && c.g < 100 && c.b < 100,
            "stress point {p:?} at ({x:.1}, {y:.1}): {c:?}"
        );
    }
    // The right-axis series maps through its own axis: its middle is at (1.5, 250).
    let [x, y] = layout.data_to_px(1, 1.5, 250.0).unwrap();
    let c = img.pixel(x as u32, y as u32).unwrap();
    assert!(
        c.b > 150 && c.r < 100,
        "right-axis series at ({x:.1}, {y:.1}): {c:?}"
    );
    // A pixel of the data area far from both lines is background (or a grid line).
    let [x, y] = layout.data_to_px(0, 0.2, 1.8).unwrap();
    let c = img.pixel(x as u32, y as u32).unwrap();
    assert!(c.r > 200 && c.g > 200 && c.b > 200, "{c:?}");
}

#[test]
fn same_input_gives_the_same_bytes() {
    let frame = shearbox_render::synthetic_frame(3000, 5);
    assert_eq!(
        frame.render_png(600, 300).unwrap(),
        frame.render_png(600, 300).unwrap()
    );
    let plot = Plot::new("x", "y").with_series(
        Series::line(
            "a",
            (0..50)
                .map(|i| [f64::from(i), f64::from(i).sin()])
                .collect(),
        )
        .dash(Dash::DashDot),
    );
    assert_eq!(
        plot.render_png(500, 400).unwrap(),
        plot.clone().render_png(500, 400).unwrap()
    );
}

#[test]
fn non_finite_input_does_not_panic_and_finite_parts_are_still_drawn() {
    let nan = f64::NAN;
    let inf = f64::INFINITY;
    let mut frame = ModelFrame {
        view: Some(ViewWindow::new(nan, 0.0, inf, -3.0)),
        disks: vec![
            Disk {
                centre: [nan, 1.0],
                radius_mm: 1.0,
                fill: DiskFill::Grey(f32::NAN),
            },
            Disk {
                centre: [1.0, 1.0],
                radius_mm: inf,
                fill: DiskFill::Group(u32::MAX),
            },
            Disk {
                centre: [1e300, -1e300],
                radius_mm: 1e300,
                fill: DiskFill::Group(1),
            },
            Disk {
                centre: [2.0, 2.0],
                radius_mm: -1.0,
                fill: DiskFill::Group(1),
            },
            Disk {
                centre: [5.0, 5.0],
                radius_mm: 1.0,
                fill: DiskFill::Color(Color::BLACK),
            },
        ],
        forces: vec![
            ForceChain {
                a: [0.0, 0.0],
                b: [nan, 1.0],
                force_n: 1.0,
            },
            ForceChain {
                a: [0.0, 0.0],
                b: [1.0, 1.0],
                force_n: nan,
            },
            ForceChain {
                a: [0.0, 0.0],
                b: [1.0, 1.0],
                force_n: inf,
            },
        ],
        cracks: vec![Crack::across_contact(
            CrackKind::Tensile,
            [1.0, 1.0],
            [nan, 0.0],
            inf,
        )],
        walls: vec![Segment {
            a: [inf, 0.0],
            b: [0.0, 0.0],
        }],
        ..Default::default()
    };
    frame.force_scale.max_force_n = Some(nan);
    frame.force_scale.max_width_px = Some(f32::INFINITY);
    frame.render(200, 200).unwrap();
    frame.view = Some(ViewWindow::new(0.0, 0.0, 10.0, 10.0));
    let img = frame.render(200, 200).unwrap();
    let (x, y) = pixel_of(&frame, 200, 200, [5.0, 5.0]);
    assert_eq!(
        img.pixel(x, y),
        Some(Color::BLACK),
        "the one good disk is drawn"
    );

    let plot = Plot::new("x", "y")
        .x_range(nan, 1.0)
        .with_series(Series::line(
            "a",
            vec![
                [nan, 1.0],
                [0.0, inf],
                [1.0, 1e308],
                [2.0, -1e308],
                [3.0, 2.0],
            ],
        ))
        .with_series(Series::markers(
            "b",
            vec![[inf, inf]],
            shearbox_render::MarkerShape::Diamond,
        ))
        .with_series(Series::line("c", vec![[1.0, 1.0]]).on_axis(7));
    plot.render(300, 200).unwrap();
    Plot::default().render(50, 40).unwrap();
}

#[test]
fn bad_sizes_are_errors_naming_the_field() {
    let frame = empty_frame();
    let err = frame.render(0, 100).unwrap_err();
    assert!(
        matches!(
            err,
            RenderError::InvalidSize {
                field: "width",
                value: 0,
                ..
            }
        ),
        "{err}"
    );
    let err = Plot::default().render(100, 0).unwrap_err().to_string();
    assert!(err.contains("height = 0"), "{err}");
    let err = frame.render(100_000, 10).unwrap_err().to_string();
    assert!(err.contains("width = 100000"), "{err}");
    let err = frame.render(16_000, 16_000).unwrap_err().to_string();
    assert!(err.contains("width x height"), "{err}");
    let p = Plot {
        font_px: Some(f32::NAN),
        ..Plot::default()
    };
    assert!(
        p.render(100, 100)
            .unwrap_err()
            .to_string()
            .contains("font_px")
    );
}

#[test]
fn tiny_images_render_without_decorations() {
    let frame = shearbox_render::synthetic_frame(500, 1);
    let img: Image = frame.render(1, 1).unwrap();
    assert_eq!((img.width, img.height), (1, 1));
    let l = frame.layout(120, 60).unwrap();
    assert!(l.title_area.is_none() && l.footer_area.is_none());
    Plot::new("a long x label", "a long y label")
        .render(8, 8)
        .unwrap();
}

#[test]
fn frames_round_trip_through_json() {
    let mut frame = shearbox_render::synthetic_frame(50, 3);
    frame.style.tensile_crack_color = Color::rgba(200, 0, 0, 128);
    let json = serde_json::to_string(&frame).unwrap();
    assert!(json.contains("\"#c8000080\""), "colours are hex strings");
    let back: ModelFrame = serde_json::from_str(&json).unwrap();
    assert_eq!(back, frame);
    // Missing fields take defaults, so a snapshot file lists only what it has.
    let minimal: ModelFrame = serde_json::from_str(
        r#"{"disks":[{"centre":[0,0],"radius_mm":1,"fill":{"group":0}}],
            "cracks":[{"kind":"shear","shape":{"between":{"a":[0,0],"b":[1,0]}}}]}"#,
    )
    .unwrap();
    assert_eq!(minimal.disks.len(), 1);
    assert!(minimal.style.legend);
    let plot: Plot =
        serde_json::from_str(r#"{"series":[{"points":[[0,1],[1,2]],"label":"a"}]}"#).unwrap();
    assert!(plot.series[0].line.is_some());
}

#[test]
fn absurd_style_values_do_not_panic() {
    use shearbox_render::{LineStyle, Marker};
    for v in [f32::NAN, f32::INFINITY, -1.0, 1e30, 0.0] {
        let mut frame = shearbox_render::synthetic_frame(200, 2);
        let st = &mut frame.style;
        (
            st.bond_width_pt,
            st.crack_width_pt,
            st.smooth_joint_width_pt,
            st.wall_width_pt,
        ) = (v, v, v, v);
        st.crack_min_length_px = v;
        st.disk_outline_min_radius_px = Some(v);
        frame.force_scale.max_width_px = Some(v);
        frame.render(300, 200).unwrap();

        let line = LineStyle {
            width_pt: v,
            dash: Dash::DashDot,
        };
        let marker = Marker {
            size_pt: v,
            ..Marker::default()
        };
        let mut s = Series::line("a", vec![[0.0, 0.0], [1.0, 1.0], [2.0, 0.5]]);
        s.line = Some(line);
        s.marker = Some(marker);
        Plot::new("x", "y").with_series(s).render(300, 200).unwrap();
    }
    for font in [0.01, 512.0] {
        let mut frame = shearbox_render::synthetic_frame(100, 2);
        frame.style.font_px = Some(font);
        frame.render(300, 200).unwrap();
        let plot = Plot {
            font_px: Some(font),
            ..Plot::new("x", "y").title("t")
        };
        plot.with_series(Series::line("a", vec![[0.0, 1.0], [1.0, 2.0]]))
            .render(300, 200)
            .unwrap();
    }
    for (lo, hi) in [(-1e308, 1e308), (0.0, 1e-300), (1.0, 1.0 + 1e-15)] {
        let data = vec![[lo, lo], [hi, hi]];
        Plot::new("x", "y")
            .with_series(Series::line("a", data.clone()))
            .render(300, 200)
            .unwrap();
        Plot::new("x", "y")
            .x_range(lo, hi)
            .y_range(0, lo, hi)
            .with_series(Series::line("a", data))
            .render(300, 200)
            .unwrap();
    }
}
