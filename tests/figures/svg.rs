//! Vector figures (issue 17): the plots a run and a study write come as SVG beside their
//! PNG, the SVG is XML with the axis labels as text, and the same history gives the same
//! bytes. Synthetic histories: the figures, not the physics, are under test.

use std::path::Path;

use crate::common::{out_dir, png_size};
use shearbox::figures::{
    FigureOptions, SHEAR_CURVES_SVG, peak_dilation, peak_envelope, shear_curves,
    shear_curves_by_normal_stress, write_exported_curves, write_figure_png_svg, write_figure_svg,
    write_plot_png_svg, write_run_figures_svg, write_shear_curves,
};
use shearbox::labs::direct_shear::ShearRecord;

/// A curve that rises to a peak near 1 mm and softens, dilating as it goes.
fn history(peak_mpa: f64) -> Vec<ShearRecord> {
    (0..=120u32)
        .map(|k| {
            let u = 0.025 * f64::from(k);
            ShearRecord {
                shear_disp_mm: u,
                shear_stress_mpa: peak_mpa * (u / 1.0) * (1.0 - u / 1.0).exp(),
                normal_disp_mm: 0.08 * (u - 0.3).max(-0.02),
                normal_stress_mpa: 2.0,
                cracks_tensile: u64::from(k / 10),
                cracks_shear: u64::from(k / 30),
                step: 100 * u64::from(k),
                ..ShearRecord::default()
            }
        })
        .collect()
}

/// The characters of every `<text>` in an SVG file, which must parse as XML.
fn svg_texts(path: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let doc = roxmltree::Document::parse(&text)
        .unwrap_or_else(|e| panic!("{} is not XML: {e}", path.display()));
    assert!(doc.root_element().has_tag_name("svg"));
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| {
            n.descendants()
                .filter(|t| t.is_text())
                .filter_map(|t| t.text())
                .collect()
        })
        .collect()
}

fn assert_has(texts: &[String], wanted: &[&str], what: &Path) {
    for w in wanted {
        assert!(
            texts.iter().any(|t| t == w),
            "{}: no text {w:?} in {texts:?}",
            what.display()
        );
    }
}

const CURVE_LABELS: [&str; 3] = [
    "Shear displacement u (mm)",
    "Shear stress τ (MPa)",
    "Normal displacement v (mm), dilation +",
];

#[test]
fn a_runs_shear_curves_are_written_as_png_and_svg() {
    let dir = out_dir("figures-svg-run");
    let h = history(2.4);
    let opts = FigureOptions {
        title: Some("Saw-tooth 25°, σ_{n} = 2 MPa & <draft>".into()),
        ..FigureOptions::default()
    };
    let png = write_shear_curves(&dir, &h, &opts).unwrap();
    let svgs = write_run_figures_svg(&dir, &h, &opts).unwrap();
    assert_eq!(svgs.len(), 1);
    assert_eq!(svgs[0], dir.join(SHEAR_CURVES_SVG));
    assert_eq!(png.with_extension("svg"), svgs[0], "beside the PNG");
    assert_eq!(
        png_size(&std::fs::read(&png).unwrap()).map(|s| s.0),
        Some(opts.width_px)
    );
    let texts = svg_texts(&svgs[0]);
    assert_has(&texts, &CURVE_LABELS, &svgs[0]);
    assert!(
        texts
            .iter()
            .any(|t| t.starts_with("Peak τ = ") && t.contains(" MPa at u = ")),
        "the peak's legend: {texts:?}"
    );
    // The caption, title included, escaped and read back whole (it may wrap).
    let caption: String = texts
        .iter()
        .skip_while(|t| !t.starts_with("Saw-tooth"))
        .cloned()
        .collect::<Vec<_>>()
        .join(" ");
    assert!(
        caption.starts_with("Saw-tooth 25°, σn = 2 MPa & <draft>: (a) shear stress"),
        "{caption}"
    );

    // Same history, same bytes; nothing else (no temporary file) left in the folder.
    let first = std::fs::read(&svgs[0]).unwrap();
    write_run_figures_svg(&dir, &h, &opts).unwrap();
    assert_eq!(first, std::fs::read(&svgs[0]).unwrap());
    let fig = shear_curves(&h, &opts).unwrap();
    assert_eq!(first, fig.render_svg().unwrap().into_bytes());
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 2);
    assert!(write_run_figures_svg(&dir, &[], &opts).is_err());
}

#[test]
fn an_export_writes_the_curves_as_svg_and_fig22_as_png_only() {
    let dir = out_dir("figures-svg-export");
    let h = history(1.5);
    let written = write_exported_curves(&dir, &h, &[], 3.0, &FigureOptions::default()).unwrap();
    let names: Vec<String> = written
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    assert_eq!(
        names,
        [
            "shear_curves_u3.00mm.png",
            "shear_curves_u3.00mm.svg",
            "fig22_u3.00mm.png"
        ]
    );
    assert_has(&svg_texts(&written[1]), &CURVE_LABELS, &written[1]);
}

#[test]
fn a_studys_plots_are_written_as_png_and_svg() {
    let dir = out_dir("figures-svg-study");
    let opts = FigureOptions {
        width_px: 1000,
        plot_height_px: 700,
        title: Some("sawtooth15-genesis".into()),
        ..FigureOptions::default()
    };
    let (low, high) = (history(1.0), history(2.0));
    let runs: [(f64, &[ShearRecord]); 2] = [(1.0, &low), (2.0, &high)];
    let curves = shear_curves_by_normal_stress(&runs, &opts).unwrap();
    let [png, svg] = write_figure_png_svg(&dir, "curves_sawtooth15-genesis.png", &curves).unwrap();
    assert_eq!(png.with_extension("svg"), svg);
    let texts = svg_texts(&svg);
    assert_has(&texts, &CURVE_LABELS, &svg);
    assert_has(&texts, &["σn = 1 MPa", "σn = 2 MPa", "(a)", "(b)"], &svg);

    let points = [(1.0, 1.1), (2.0, 1.9), (3.0, 2.6)];
    let patton = vec![[0.0, 0.0], [3.0, 3.0 * 0.96]];
    let envelope = peak_envelope(&points, &[("Patton".into(), patton)], &opts).unwrap();
    let [png, svg] =
        write_plot_png_svg(&dir, "envelope_sawtooth15-genesis.png", &envelope, &opts).unwrap();
    assert_eq!(
        png_size(&std::fs::read(&png).unwrap()),
        Some((1000, 700)),
        "{}",
        png.display()
    );
    let texts = svg_texts(&svg);
    assert_has(
        &texts,
        &[
            "Normal stress σn (MPa)",
            "Peak shear stress τp (MPa)",
            "sawtooth15-genesis",
            "Patton",
            "Model (peak)",
        ],
        &svg,
    );
    let dilation = peak_dilation(&[(1.0, 4.0), (2.0, -1.0)], &[(1.0, 5.0)], &opts).unwrap();
    let [_, svg] =
        write_plot_png_svg(&dir, "dilation_sawtooth15-genesis.png", &dilation, &opts).unwrap();
    assert_has(
        &svg_texts(&svg),
        &["Peak dilation angle dn (°)", "Barton–Choubey", "Model"],
        &svg,
    );
    let listed = std::fs::read_dir(&dir).unwrap().count();
    assert_eq!(listed, 6, "three PNGs and three SVGs, nothing else");
}

#[test]
fn a_figure_showing_the_model_is_not_written_as_svg() {
    let dir = out_dir("figures-svg-frame");
    let frame = shearbox_render::ModelFrame::default();
    let fig = shearbox_render::Figure::new(400).row(shearbox_render::FigureRow::new(
        200,
        vec![shearbox_render::Panel::frame(frame)],
    ));
    assert!(write_figure_svg(&dir, "fig22.svg", &fig).is_err());
    assert!(!dir.join("fig22.svg").exists());
}
