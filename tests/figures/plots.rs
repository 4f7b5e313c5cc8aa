//! The figures of a real run: shear curves, Fig. 22 with snapshots, frames, the animation,
//! and the study plots, written as files of the asked size, with the data where the axes
//! say, and byte for byte the same when made twice.

use crate::common::{MAX_SHEAR_MM, out_dir, png_size, prepared};
use shearbox::criteria::BartonChoubey;
use shearbox::figures::{
    FigureError, FigureOptions, Snapshot, fig22, peak_dilation, peak_envelope, shear_curves,
    shear_curves_by_normal_stress, write_figure, write_plot, write_run_figures,
};
use shearbox::labs::direct_shear::{DirectShear, Phase, ShearRecord};
use shearbox::snapshot::{FrameOptions, FrameView, shear_frame};
use shearbox_render::{Color, PanelContent, Plot};

/// Runs the test, taking joint-band snapshots at these shear displacements (and at the
/// end) and an animation frame every 0.1 mm.
fn run_with_snapshots(
    at_mm: &[f64],
) -> (DirectShear, Vec<Snapshot>, Vec<shearbox_render::ModelFrame>) {
    let opts = FrameOptions {
        view: FrameView::JointBand {
            half_height_mm: 2.0,
        },
        ..FrameOptions::default()
    };
    let mut test = prepared();
    let (mut snaps, mut anim) = (Vec::new(), Vec::new());
    let mut next_anim = 0.0;
    loop {
        let phase = test.advance(500).expect("run steps");
        let u = test.shear_disp_mm();
        if phase == Phase::Consolidating {
            continue;
        }
        let done = phase == Phase::Finished;
        if at_mm.get(snaps.len()).is_some_and(|&a| u >= a)
            || (done && snaps.len() < at_mm.len() + 1)
        {
            snaps.push(Snapshot {
                shear_disp_mm: u,
                frame: shear_frame(&test, &opts),
            });
        }
        if u >= next_anim || done {
            anim.push(shear_frame(&test, &opts));
            next_anim += 0.1;
        }
        if done {
            return (test, snaps, anim);
        }
    }
}

fn is_red(c: Color) -> bool {
    c.r > 170 && c.g < 90 && c.b < 90
}

/// The plot of panel (a) of a figure's first row.
fn first_plot(fig: &shearbox_render::Figure) -> &Plot {
    match &fig.rows[0].panels[0].content {
        PanelContent::Plot(p) => p,
        other => panic!("panel (a) is not a plot: {other:?}"),
    }
}

fn check_run_figures(test: &DirectShear, snaps: &[Snapshot], anim: &[shearbox_render::ModelFrame]) {
    let h = &test.history;
    let dir = out_dir("figures-run");
    let opts = FigureOptions {
        title: Some("Saw-tooth 35°, genesis, σ_{n} = 3 MPa (draft)".into()),
        ..FigureOptions::default()
    };
    let written = write_run_figures(&dir, h, snaps, anim, &opts).unwrap();
    let names: Vec<String> = written
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    assert_eq!(&names[..2], ["shear_curves.png", "fig22.png"]);
    assert_eq!(names.last().unwrap(), "animation.gif");
    assert_eq!(names.len(), 2 + snaps.len() + 1, "{names:?}");
    assert!(
        names[2].starts_with("frame_u0.") && names[2].ends_with("mm.png"),
        "{names:?}"
    );
    for p in &written {
        assert!(p.starts_with(&dir));
        let bytes = std::fs::read(p).unwrap();
        if p.extension().unwrap() == "gif" {
            assert!(bytes.starts_with(b"GIF89a"));
            let le = |k: usize| u16::from_le_bytes([bytes[k], bytes[k + 1]]);
            assert_eq!(u32::from(le(6)), opts.frame_width_px);
            assert!(u32::from(le(8)) <= opts.frame_height_px);
        } else {
            let (w, _) = png_size(&bytes).unwrap_or_else(|| panic!("{} is no PNG", p.display()));
            let want = if names
                .iter()
                .any(|n| p.ends_with(n) && n.starts_with("frame_"))
            {
                opts.frame_width_px
            } else {
                opts.width_px
            };
            assert_eq!(w, want, "{}", p.display());
        }
    }
    // A joint-band frame is given only the height it needs.
    let (_, fh) = png_size(&std::fs::read(&written[2]).unwrap()).unwrap();
    assert!(fh < opts.frame_height_px, "frame height {fh}");
    // Nothing but the results is left in the folder (no temporary files).
    let listed = std::fs::read_dir(&dir).unwrap().count();
    assert_eq!(listed, written.len());
}

fn check_fig22(test: &DirectShear, snaps: &[Snapshot]) {
    let h = &test.history;
    let opts = FigureOptions::default();
    let fig = fig22(h, snaps, &opts).unwrap();
    let plot = first_plot(&fig);
    assert_eq!(plot.y_axes.len(), 3, "stress, normal displacement, cracks");
    let last = h.last().unwrap();
    for (label, count) in [
        ("Tensile cracks", last.cracks_tensile),
        ("Shear cracks", last.cracks_shear),
    ] {
        let s = plot.series.iter().find(|s| s.label == label).expect(label);
        assert_eq!(s.y_axis, 2);
        assert_eq!(s.points.len(), h.len());
        assert_eq!(s.points.last().unwrap()[1], count as f64);
    }
    assert!(last.cracks_tensile > 0, "the run breaks bonds");
    let marks = plot.series.iter().find(|s| s.label == "Snapshots").unwrap();
    assert_eq!(marks.points.len(), snaps.len());
    let frames = fig.rows[1..].iter().flat_map(|r| &r.panels);
    let frames = frames
        .filter(|p| matches!(p.content, PanelContent::Frame(_)))
        .count();
    assert_eq!(frames, snaps.len());

    // The tensile crack curve is drawn red where the axes put its last segment. The curve
    // is dashed (3.7 on, 1.6 off, in line widths), so its very end may fall in a gap:
    // look along the segment's last 20 px, more than a dash period.
    let (w, ph) = (1400, 700);
    let img = plot.render(w, ph).unwrap();
    let layout = plot.layout(w, ph).unwrap();
    let before = &h[h.len() - 2];
    let px = |r: &ShearRecord| {
        layout
            .data_to_px(2, r.shear_disp_mm, r.cracks_tensile as f64)
            .unwrap()
    };
    let ([x1, y1], [x0, y0]) = (px(last), px(before));
    let length = ((x1 - x0).powi(2) + (y1 - y0).powi(2)).sqrt().max(1e-9);
    let reach = 20.0_f64.min(length);
    let found = (0..=40).any(|k| {
        let t = reach * k as f64 / 40.0 / length;
        let (x, y) = (x1 + (x0 - x1) * t, y1 + (y0 - y1) * t);
        (-2i64..=2).any(|dy| {
            (-2i64..=2).any(|dx| {
                let (px, py) = ((x as i64 + dx) as u32, (y as i64 + dy) as u32);
                img.pixel(px, py).is_some_and(is_red)
            })
        })
    });
    assert!(
        found,
        "no red along the tensile crack curve's last segment, ending at ({x1:.0}, {y1:.0})"
    );

    let a = fig.render_png().unwrap();
    assert_eq!(
        a,
        fig22(h, snaps, &opts).unwrap().render_png().unwrap(),
        "same bytes"
    );
    assert!(fig22(&[], snaps, &opts).is_err());
    let alone = fig22(h, &[], &opts).unwrap();
    assert_eq!(alone.rows.len(), 1);
}

fn check_shear_curves(h: &[ShearRecord]) {
    let opts = FigureOptions::default();
    let fig = shear_curves(h, &opts).unwrap();
    assert_eq!(fig.rows[0].panels.len(), 2);
    let tau = first_plot(&fig);
    assert_eq!(tau.x_axis.label, "Shear displacement u (mm)");
    assert!(tau.y_axes[0].label.contains("(MPa)"));
    // The peak marker sits on the peak the summary reports (the filtered curve's maximum,
    // docs/measurements.md), drawn red.
    let m = shearbox::labs::direct_shear::curve_metrics(h);
    let peak = m.peak_shear_stress_mpa;
    assert_eq!(marker_x(tau), m.shear_disp_at_peak_mm);
    let marker = tau
        .series
        .iter()
        .find(|s| s.label.starts_with("Peak"))
        .unwrap();
    assert_eq!(marker.points[0][1], peak);
    let (w, ph) = (800, 600);
    let img = tau.render(w, ph).unwrap();
    let [x, y] = tau
        .layout(w, ph)
        .unwrap()
        .data_to_px(0, marker.points[0][0], peak)
        .unwrap();
    assert!(
        is_red(img.pixel(x as u32, y as u32).unwrap()),
        "peak marker"
    );
    // Neither panel cuts a curve: the axes span every record (a first stress a hair
    // below zero may sit on the axis).
    let PanelContent::Plot(v) = &fig.rows[0].panels[1].content else {
        panic!("panel (b) is not a plot")
    };
    let (tl, vl) = (tau.layout(w, ph).unwrap(), v.layout(w, ph).unwrap());
    assert_eq!((tl.x.min, tl.x.max), (vl.x.min, vl.x.max), "one shear axis");
    for r in h {
        assert!(r.shear_disp_mm <= tl.x.max);
        assert!(
            r.shear_stress_mpa <= tl.y[0].max && r.shear_stress_mpa >= tl.y[0].min - 0.02 * peak
        );
        assert!(r.normal_disp_mm <= vl.y[0].max && r.normal_disp_mm >= vl.y[0].min);
    }

    // Several runs: one curve per normal stress in each panel, empty runs left out.
    let lower: Vec<ShearRecord> = h
        .iter()
        .map(|r| ShearRecord {
            shear_stress_mpa: 0.5 * r.shear_stress_mpa,
            ..*r
        })
        .collect();
    let runs: [(f64, &[ShearRecord]); 3] = [(1.5, &lower), (2.0, &[]), (3.0, h)];
    let fig = shear_curves_by_normal_stress(&runs, &opts).unwrap();
    let dir = out_dir("figures-by-stress");
    let path = write_figure(&dir, "shear_curves_by_normal_stress.png", &fig).unwrap();
    let (w, _) = png_size(&std::fs::read(path).unwrap()).unwrap();
    assert_eq!(w, opts.width_px);
    for panel in &fig.rows[0].panels {
        let PanelContent::Plot(p) = &panel.content else {
            panic!("not a plot")
        };
        let labels: Vec<&str> = p.series.iter().map(|s| s.label.as_str()).collect();
        assert_eq!(labels, ["σ_{n} = 1.5 MPa", "σ_{n} = 3 MPa"]);
    }
    let empty: [(f64, &[ShearRecord]); 1] = [(1.0, &[])];
    assert!(matches!(
        shear_curves_by_normal_stress(&empty, &opts),
        Err(FigureError::Empty { .. })
    ));
    assert!(shear_curves(&[], &opts).is_err());
}

fn check_study_plots() {
    let dir = out_dir("figures-study");
    let opts = FigureOptions {
        width_px: 1000,
        plot_height_px: 700,
        ..FigureOptions::default()
    };
    let bc = BartonChoubey {
        jrc: 19.0,
        jcs_mpa: 27.4,
        phi_r_deg: 37.8,
    };
    let sigmas = [0.5, 1.0, 2.0, 3.0, 4.0, 5.0];
    let curve: Vec<[f64; 2]> = (1..=50)
        .map(|k| 0.1 * k as f64)
        .map(|s| [s, bc.shear_strength_mpa(s).unwrap()])
        .collect();
    let points: Vec<(f64, f64)> = sigmas
        .iter()
        .map(|&s| (s, 1.05 * bc.shear_strength_mpa(s).unwrap()))
        .collect();
    let envelope = peak_envelope(&points, &[("Barton–Choubey".into(), curve)], &opts).unwrap();
    assert_eq!(envelope.x_axis.range.unwrap()[0], 0.0, "from the origin");
    assert_eq!(envelope.series.len(), 2);
    let p = write_plot(&dir, "peak_envelope.png", &envelope, &opts).unwrap();
    assert_eq!(png_size(&std::fs::read(&p).unwrap()), Some((1000, 700)));

    let predicted: Vec<(f64, f64)> = sigmas
        .iter()
        .map(|&s| (s, bc.peak_dilation_deg(s).unwrap()))
        .collect();
    let measured: Vec<(f64, f64)> = predicted.iter().map(|&(s, d)| (s, 0.8 * d - 1.0)).collect();
    let dilation = peak_dilation(&measured, &predicted, &opts).unwrap();
    let p = write_plot(&dir, "peak_dilation.png", &dilation, &opts).unwrap();
    assert_eq!(png_size(&std::fs::read(&p).unwrap()), Some((1000, 700)));
    assert!(peak_envelope(&[], &[], &opts).is_err());
    assert!(peak_dilation(&[], &[], &opts).is_err());
    assert!(write_plot(&dir, "../escape.png", &dilation, &opts).is_err());
}

fn marker_x(p: &Plot) -> f64 {
    p.series
        .iter()
        .find(|s| s.label.starts_with("Peak"))
        .unwrap()
        .points[0][0]
}

#[test]
fn figures_of_a_real_run() {
    let (test, snaps, anim) = run_with_snapshots(&[0.1, 0.25]);
    assert_eq!(
        snaps.len(),
        3,
        "two snapshots on the way and one at the end"
    );
    assert!(test.history.last().unwrap().shear_disp_mm >= MAX_SHEAR_MM);
    assert!(anim.len() >= 4);
    check_run_figures(&test, &snaps, &anim);
    check_fig22(&test, &snaps);
    check_shear_curves(&test.history);
    check_study_plots();
}
