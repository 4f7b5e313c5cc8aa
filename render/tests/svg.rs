//! SVG output read back as XML: every series a path with its points, every label a text,
//! special characters escaped, the same bytes for the same input, and figures of plots
//! drawn panel by panel (figures holding a model frame refused).

use roxmltree::{Document, Node};
use shearbox_render::{
    Axis, Color, Dash, Figure, FigureRow, Image, LegendPlacement, MarkerShape, ModelFrame, Panel,
    Plot, Series,
};

fn parse(svg: &str) -> Document<'_> {
    Document::parse(svg).unwrap_or_else(|e| panic!("not XML: {e}\n{svg}"))
}

/// A `<text>`'s characters, its tspans' included.
fn text_of(node: Node) -> String {
    node.descendants()
        .filter(|n| n.is_text())
        .filter_map(|n| n.text())
        .collect()
}

fn texts(doc: &Document) -> Vec<String> {
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(text_of)
        .collect()
}

/// The paths of the series group labelled `label`.
fn series_paths<'a>(doc: &'a Document, label: &str) -> Vec<Node<'a, 'a>> {
    let group = doc
        .descendants()
        .find(|n| {
            n.has_tag_name("g")
                && n.attribute("class") == Some("series")
                && n.attribute("data-label") == Some(label)
        })
        .unwrap_or_else(|| panic!("no series group {label:?}"));
    group
        .descendants()
        .filter(|n| n.has_tag_name("path"))
        .collect()
}

/// (contours, points) of a path's `d`: each `M` starts a contour, each `M` or `L` is a point.
fn counts(d: &str) -> (usize, usize) {
    let moves = d.matches('M').count();
    (moves, moves + d.matches('L').count())
}

fn shear_plot() -> Plot {
    let tau: Vec<[f64; 2]> = (0..=40)
        .map(|k| {
            let u = 0.1 * f64::from(k);
            [u, 2.0 * (u / 1.2) * (1.0 - u / 1.2).exp()]
        })
        .collect();
    let v: Vec<[f64; 2]> = (0..=40)
        .map(|k| [0.1 * f64::from(k), 0.05 * f64::from(k).sqrt()])
        .collect();
    Plot::new("Shear displacement u (mm)", "Shear stress τ (MPa)")
        .title("σ_{n} = 2 MPa, k_{n} (N/m^{3})")
        .add_y_axis(Axis::new("Normal displacement v (mm)").color(Color::rgb(44, 140, 44)))
        .with_series(Series::line("Shear stress", tau).color(Color::INK))
        .with_series(
            Series::line("Dilation", v)
                .on_axis(1)
                .color(Color::rgb(44, 140, 44))
                .dash(Dash::Dashed),
        )
        .with_series(
            Series::markers("Peak", vec![[1.2, 2.0]], MarkerShape::Diamond)
                .color(Color::TENSILE_RED),
        )
        .legend(LegendPlacement::Auto)
}

#[test]
fn a_plot_is_valid_svg_of_the_asked_size_with_every_series_and_label() {
    let svg = shear_plot().render_svg(900, 560).unwrap();
    let doc = parse(&svg);
    let root = doc.root_element();
    assert!(root.has_tag_name(("http://www.w3.org/2000/svg", "svg")));
    assert_eq!(root.attribute("width"), Some("900"));
    assert_eq!(root.attribute("height"), Some("560"));
    assert!(
        root.attribute("font-family")
            .unwrap()
            .contains("sans-serif")
    );

    // 41 points each, inside the area: one contour of 41 points.
    for (label, colour) in [("Shear stress", "#1a1a1a"), ("Dilation", "#2c8c2c")] {
        let paths = series_paths(&doc, label);
        assert_eq!(paths.len(), 1, "{label}");
        assert_eq!(counts(paths[0].attribute("d").unwrap()), (1, 41), "{label}");
        assert_eq!(paths[0].attribute("stroke"), Some(colour), "{label}");
        assert_eq!(paths[0].attribute("fill"), Some("none"));
    }
    let dashed = &series_paths(&doc, "Dilation")[0];
    assert!(dashed.attribute("stroke-dasharray").is_some());
    assert!(
        series_paths(&doc, "Shear stress")[0]
            .attribute("stroke-dasharray")
            .is_none()
    );
    // The marker: filled, then outlined, one closed diamond.
    let peak = series_paths(&doc, "Peak");
    assert_eq!(peak.len(), 2);
    assert_eq!(peak[0].attribute("fill"), Some("#dc1414"));
    assert_eq!(counts(peak[0].attribute("d").unwrap()), (1, 4));

    let all = texts(&doc);
    for want in [
        "Shear displacement u (mm)",
        "Shear stress τ (MPa)",
        "Normal displacement v (mm)",
        "σn = 2 MPa, kn (N/m3)",
        "Shear stress",
        "Dilation",
        "Peak",
        "0",
    ] {
        assert!(all.iter().any(|t| t == want), "no text {want:?} in {all:?}");
    }
    // The y labels read upward; scripts are smaller and shifted.
    let turned = doc
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter(|n| {
            n.attribute("transform")
                .is_some_and(|t| t.starts_with("rotate(-90 "))
        })
        .count();
    assert_eq!(turned, 2, "both y axis labels");
    let title = doc
        .descendants()
        .find(|n| n.has_tag_name("text") && text_of(*n).starts_with("σn"))
        .unwrap();
    let spans: Vec<Node> = title
        .children()
        .filter(|n| n.has_tag_name("tspan"))
        .collect();
    assert!(spans.len() >= 3, "{spans:?}");
    assert!(
        spans[0].attribute("dy").unwrap().parse::<f32>().unwrap() > 0.0,
        "sub goes down"
    );
    assert!(spans[0].attribute("font-size").is_some());
}

#[test]
fn special_characters_are_escaped_and_read_back() {
    let label = r#"a < b & "c" > 'd'"#;
    let plot = Plot::new(label, "y & z")
        .title("<script>")
        .with_series(Series::line(label, vec![[0.0, 0.0], [1.0, 1.0]]));
    let svg = plot.render_svg(500, 400).unwrap();
    assert!(!svg.contains("<script>"));
    let doc = parse(&svg);
    let all = texts(&doc);
    for want in [label, "y & z", "<script>"] {
        assert!(all.iter().any(|t| t == want), "{want:?} in {all:?}");
    }
    assert_eq!(series_paths(&doc, label).len(), 1);
    // Characters XML cannot hold are left out rather than breaking the file.
    let odd = Plot::new("bell\u{7}", "y").with_series(Series::line("n", vec![[0.0, 0.0]]));
    let svg = odd.render_svg(300, 200).unwrap();
    assert!(texts(&parse(&svg)).iter().any(|t| t == "bell"));
}

#[test]
fn same_input_same_bytes() {
    let a = shear_plot().render_svg(800, 500).unwrap();
    assert_eq!(a, shear_plot().clone().render_svg(800, 500).unwrap());
    assert_ne!(a, shear_plot().render_svg(801, 500).unwrap());
}

#[test]
fn non_finite_points_break_lines_and_never_reach_the_file() {
    let plot = Plot::new("x", "y")
        .with_series(Series::line(
            "broken",
            vec![
                [0.0, 0.0],
                [1.0, 1.0],
                [2.0, f64::NAN],
                [3.0, 1.0],
                [4.0, 2.0],
                [f64::INFINITY, 0.0],
            ],
        ))
        .with_series(Series::markers(
            "m",
            vec![[f64::NAN, 1.0], [1.0, 1.0]],
            MarkerShape::Circle,
        ))
        .x_range(0.0, 4.0)
        .y_range(0, 0.0, 2.0);
    let svg = plot.render_svg(400, 300).unwrap();
    for bad in ["NaN", "inf"] {
        assert!(!svg.contains(bad), "{bad} in the file");
    }
    let doc = parse(&svg);
    let paths = series_paths(&doc, "broken");
    assert_eq!(counts(paths[0].attribute("d").unwrap()), (2, 4));
    // One circle marker: two arcs.
    let m = series_paths(&doc, "m");
    assert_eq!(m[0].attribute("d").unwrap().matches('A').count(), 2);
    // Series are clipped to the data area.
    let clipped = doc
        .descendants()
        .filter(|n| n.has_tag_name("g") && n.attribute("clip-path").is_some())
        .count();
    assert_eq!(clipped, 1);
    assert!(Plot::default().render_svg(0, 10).is_err());
    parse(&Plot::default().render_svg(40, 30).unwrap());
}

#[test]
fn a_figure_of_plots_has_one_viewport_per_panel_its_letters_and_caption() {
    let other = Plot::new("Normal stress σ_{n} (MPa)", "Peak τ_{p} (MPa)")
        .with_series(Series::line("Line fit", vec![[0.0, 0.5], [4.0, 3.2]]));
    let fig = Figure::new(1200)
        .row(FigureRow::new(
            500,
            vec![Panel::plot(shear_plot()), Panel::plot(other)],
        ))
        .caption("Fig. 1. (a) The curves & (b) the envelope, a caption long enough to wrap onto a second line of the figure.");
    assert!(fig.is_vector());
    let svg = fig.render_svg().unwrap();
    let doc = parse(&svg);
    let png = fig.render().unwrap();
    let root = doc.root_element();
    assert_eq!(root.attribute("width"), Some("1200"));
    assert_eq!(
        root.attribute("height"),
        Some(png.height.to_string().as_str()),
        "the PNG's height"
    );
    let panels: Vec<Node> = root.children().filter(|n| n.has_tag_name("svg")).collect();
    assert_eq!(panels.len(), 2);
    assert_eq!(panels[0].attribute("height"), Some("500"));
    let all = texts(&doc);
    for want in [
        "(a)",
        "(b)",
        "Fig. 1. (a) The curves & (b) the envelope, a",
        "Line fit",
    ] {
        assert!(
            all.iter().any(|t| t.starts_with(want)),
            "{want:?} in {all:?}"
        );
    }
    assert_eq!(series_paths(&doc, "Line fit").len(), 1);
    assert_eq!(svg, fig.render_svg().unwrap());
    // Clip ids are unique across panels.
    let ids: Vec<&str> = doc
        .descendants()
        .filter_map(|n| n.attribute("id"))
        .collect();
    let mut unique = ids.clone();
    unique.sort_unstable();
    unique.dedup();
    assert_eq!(ids.len(), unique.len(), "{ids:?}");

    let with_frame = Figure::new(600).row(FigureRow::new(
        300,
        vec![Panel::frame(ModelFrame::default())],
    ));
    assert!(!with_frame.is_vector());
    let err = with_frame.render_svg().unwrap_err().to_string();
    assert!(err.contains("no vector form"), "{err}");
    let with_image = Figure::new(600).row(FigureRow::new(
        300,
        vec![Panel::image(Image::filled(10, 10, Color::BLACK).unwrap())],
    ));
    assert!(with_image.render_svg().is_err());
}
