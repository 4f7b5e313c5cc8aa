//! Writes one picture of each kind to render/tests/output/ for a look by eye: a zoomed
//! model frame with every layer, Fig. 14-, 16- and 22-like plots, a composed figure and a
//! short GIF. The data are synthetic curves of the right shape, not model results.
//!
//! cargo run --release -p shearbox-render --example gallery

use std::path::PathBuf;

use shearbox_render::{
    Axis, Color, Crack, CrackKind, Dash, Figure, FigureRow, GifOptions, LegendPlacement,
    MarkerShape, ModelFrame, Panel, Plot, Segment, Series, ViewWindow, synthetic_frame, write_gif,
};

/// A shear stress curve with a peak at `u_peak` and a residual plateau (MPa against mm).
fn shear_curve(peak: f64, residual: f64, u_peak: f64) -> Vec<[f64; 2]> {
    (0..=200)
        .map(|k| {
            let u = 10.0 * f64::from(k) / 200.0;
            let rise = residual * (1.0 - (-u / (0.4 * u_peak)).exp());
            let hump = (peak - residual) * (u / u_peak) * (1.0 - u / u_peak).exp();
            [u, rise + hump]
        })
        .collect()
}

fn dilation_curve(max_mm: f64, u_half: f64) -> Vec<[f64; 2]> {
    (0..=200)
        .map(|k| {
            let u = 10.0 * f64::from(k) / 200.0;
            [
                u,
                max_mm * (u / u_half).tanh() - 0.02 * (-u / 0.2).exp() + 0.02,
            ]
        })
        .collect()
}

fn fig14() -> Plot {
    let mut plot = Plot::new("Shear displacement (mm)", "Shear stress (MPa)")
        .title("Saw-tooth 25°: shear stress against shear displacement");
    for (k, sn) in [0.5, 1.0, 2.0, 3.0, 4.0, 5.0].into_iter().enumerate() {
        let peak = sn * (30f64 + 25.0 * (1.0 - sn / 8.0)).to_radians().tan();
        let curve = shear_curve(peak, 0.62 * peak, 0.8 + 0.25 * k as f64);
        plot = plot.with_series(Series::line(format!("σ_{{n}} = {sn} MPa"), curve));
    }
    plot
}

fn fig16() -> Plot {
    let sn: Vec<f64> = (0..=60).map(|k| 0.1 * f64::from(k)).collect();
    let barton: Vec<[f64; 2]> = sn
        .iter()
        .skip(1)
        .map(|&s| {
            [
                s,
                s * (31f64 + 19.0 * (27.4f64 / s).log10()).to_radians().tan(),
            ]
        })
        .collect();
    let patton: Vec<[f64; 2]> = sn
        .iter()
        .map(|&s| [s, s * (31f64 + 15.0).to_radians().tan()])
        .collect();
    let model: Vec<[f64; 2]> = [0.5, 1.0, 2.0, 3.0, 4.0, 5.0]
        .into_iter()
        .map(|s| {
            [
                s,
                1.05 * s * (31f64 + 19.0 * (27.4f64 / s).log10()).to_radians().tan(),
            ]
        })
        .collect();
    Plot::new("Normal stress (MPa)", "Peak shear strength (MPa)")
        .title("JRC 18–20: peak strength against the criteria")
        .with_series(Series::markers("PFC2D model", model, MarkerShape::Circle).color(Color::BLACK))
        .with_series(Series::line("Barton–Choubey", barton).color(Color::rgb(214, 39, 40)))
        .with_series(
            Series::line("Patton", patton)
                .color(Color::rgb(31, 119, 180))
                .dash(Dash::Dashed),
        )
}

fn fig22() -> Plot {
    let stress = shear_curve(6.1, 3.4, 1.6);
    let dil = dilation_curve(1.1, 2.5);
    let cracks: Vec<[f64; 2]> = stress
        .iter()
        .map(|p| [p[0], 1800.0 / (1.0 + (-(p[0] - 2.0) / 0.6).exp())])
        .collect();
    Plot::new("Shear displacement (mm)", "Shear stress (MPa)")
        .title("JRC 18–20 at σ_{n} = 4 MPa")
        .add_y_axis(Axis::new("Normal displacement (mm)").color(Color::rgb(31, 119, 180)))
        .add_y_axis(Axis::new("Cumulative cracks").color(Color::rgb(214, 39, 40)))
        .with_series(Series::line("Shear stress", stress).color(Color::INK))
        .with_series(
            Series::line("Normal displacement", dil)
                .color(Color::rgb(31, 119, 180))
                .on_axis(1)
                .dash(Dash::Dashed),
        )
        .with_series(
            Series::line("Cracks", cracks)
                .color(Color::rgb(214, 39, 40))
                .on_axis(2)
                .dash(Dash::DashDot),
        )
        .legend(LegendPlacement::BottomRight)
}

/// A small sample zoomed on the joint, with bonds, forces, cracks, smooth joints and walls.
fn zoomed_frame() -> ModelFrame {
    let mut frame = synthetic_frame(4000, 7);
    frame.title = Some("Joint band, u = 1.2 mm".into());
    frame.view = Some(ViewWindow::new(30.0, 14.0, 55.0, 26.0));
    frame.bonds = frame
        .forces
        .iter()
        .step_by(3)
        .map(|f| Segment { a: f.a, b: f.b })
        .collect();
    frame.cracks.push(Crack::across_contact(
        CrackKind::Shear,
        [40.0, 20.0],
        [1.0, 1.0],
        1.0,
    ));
    frame
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/output");
    std::fs::create_dir_all(&out)?;
    std::fs::write(
        out.join("gallery_frame_zoom.png"),
        zoomed_frame().render_png(1600, 900)?,
    )?;
    std::fs::write(
        out.join("gallery_frame_whole.png"),
        synthetic_frame(20_000, 1).render_png(1600, 700)?,
    )?;
    std::fs::write(
        out.join("gallery_fig14.png"),
        fig14().render_png(1200, 800)?,
    )?;
    std::fs::write(
        out.join("gallery_fig16.png"),
        fig16().render_png(1000, 750)?,
    )?;
    std::fs::write(
        out.join("gallery_fig22.png"),
        fig22().render_png(1400, 800)?,
    )?;

    let snapshots = [0.5, 1.6, 4.0].map(|u| {
        let mut f = zoomed_frame();
        f.title = Some(format!("u = {u} mm"));
        Panel::frame(f)
    });
    let figure = Figure::new(1800)
        .row(FigureRow::new(900, vec![Panel::plot(fig22())]))
        .row(FigureRow::new(420, snapshots.into()))
        .caption("Fig. 22. Shear stress, normal displacement and cumulative cracks of the JRC 18–20 profile at σ_{n} = 4 MPa, with snapshots of the joint band at three shear displacements (red: tensile cracks, blue: shear cracks, green: smooth joints).");
    std::fs::write(out.join("gallery_figure.png"), figure.render_png()?)?;

    let frames: Vec<ModelFrame> = (0..6)
        .map(|k| {
            let mut f = zoomed_frame();
            f.cracks.truncate(20 * k);
            f.title = Some(format!("step {k}"));
            f
        })
        .collect();
    write_gif(
        std::fs::File::create(out.join("gallery_anim.gif"))?,
        &frames,
        640,
        360,
        &GifOptions::default(),
    )?;
    println!("wrote gallery images to {}", out.display());
    Ok(())
}
