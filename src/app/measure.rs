//! `shearbox measure`: the summary's curve numbers of any recorded direct shear history,
//! so a run made before a definition changed, or a history from another code, is measured
//! the same way as a new run.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::Args;
use shearbox::labs::direct_shear::{NormalLoading, ShearRecord, curve_points, normal_stress_hold};
use shearbox::measure::shear_curve;

#[derive(Args, Debug)]
pub struct MeasureArgs {
    /// history.csv files or run folders holding one (columns shear_disp_mm,
    /// shear_stress_mpa, normal_disp_mm, normal_stress_mpa; others are ignored)
    #[arg(required = true)]
    pub histories: Vec<PathBuf>,
    /// Width of the moving average the peak is read from, mm (the summary's: 0.3)
    #[arg(long, default_value_t = shear_curve::PEAK_FILTER_MM)]
    pub peak_filter_mm: f64,
    /// Width of the window centred on the peak for the peak dilation angle, mm (the summary's: 1)
    #[arg(long, default_value_t = shear_curve::DILATION_WINDOW_MM)]
    pub dilation_window_mm: f64,
    /// Final interval the residual strength is the mean over, mm (the summary's: 1)
    #[arg(long, default_value_t = shear_curve::RESIDUAL_INTERVAL_MM)]
    pub residual_interval_mm: f64,
    /// The set normal stress, MPa: adds how closely σn held it (`normal_stress_hold`, as in
    /// the summary), against σn0 + K·dn with --cns-stiffness
    #[arg(long)]
    pub normal_stress: Option<f64>,
    /// Constant normal stiffness K of the test, MPa/mm (with --normal-stress)
    #[arg(long, requires = "normal_stress")]
    pub cns_stiffness: Option<f64>,
}

#[derive(serde::Deserialize)]
struct Row {
    shear_disp_mm: f64,
    shear_stress_mpa: f64,
    normal_disp_mm: f64,
    normal_stress_mpa: f64,
}

fn read(path: &Path) -> Result<Vec<ShearRecord>> {
    let file = if path.is_dir() {
        path.join(shearbox::run_folder::HISTORY)
    } else {
        path.to_path_buf()
    };
    let mut rows = Vec::new();
    let mut reader =
        csv::Reader::from_path(&file).with_context(|| format!("cannot read {}", file.display()))?;
    for (k, row) in reader.deserialize::<Row>().enumerate() {
        let r = row.with_context(|| format!("{}: record {}", file.display(), k + 1))?;
        let values = [
            r.shear_disp_mm,
            r.shear_stress_mpa,
            r.normal_disp_mm,
            r.normal_stress_mpa,
        ];
        if values.iter().any(|v| !v.is_finite()) {
            bail!(
                "{}: record {} holds a value that is not a finite number",
                file.display(),
                k + 1
            );
        }
        rows.push(ShearRecord {
            shear_disp_mm: r.shear_disp_mm,
            shear_stress_mpa: r.shear_stress_mpa,
            normal_disp_mm: r.normal_disp_mm,
            normal_stress_mpa: r.normal_stress_mpa,
            ..ShearRecord::default()
        });
    }
    if rows.is_empty() {
        bail!("{}: no records", file.display());
    }
    if rows
        .windows(2)
        .any(|w| w[1].shear_disp_mm < w[0].shear_disp_mm)
    {
        bail!(
            "{}: shear_disp_mm must not decrease from one record to the next",
            file.display()
        );
    }
    Ok(rows)
}

pub fn run(args: MeasureArgs) -> Result<()> {
    for (flag, v) in [
        ("--peak-filter-mm", args.peak_filter_mm),
        ("--dilation-window-mm", args.dilation_window_mm),
        ("--residual-interval-mm", args.residual_interval_mm),
    ] {
        super::flags::num(
            flag,
            v,
            shearbox::labs::limits::Range::closed(0.0, 100.0, "mm"),
        )?;
    }
    if let Some(sn) = args.normal_stress {
        super::flags::num(
            "--normal-stress",
            sn,
            shearbox::labs::limits::NORMAL_STRESS_MPA,
        )?;
    }
    if let Some(k) = args.cns_stiffness {
        super::flags::num(
            "--cns-stiffness",
            k,
            shearbox::labs::limits::CNS_STIFFNESS_MPA_PER_MM,
        )?;
    }
    let windows = shear_curve::Windows {
        peak_filter_mm: args.peak_filter_mm,
        dilation_window_mm: args.dilation_window_mm,
        residual_interval_mm: args.residual_interval_mm,
    };
    // Read everything first: one bad file refuses the whole command before any output.
    let all: Vec<(String, Vec<ShearRecord>)> = args
        .histories
        .iter()
        .map(|p| Ok((p.display().to_string(), read(p)?)))
        .collect::<Result<_>>()?;
    for (name, h) in all {
        let m = shear_curve::measure_with(&curve_points(&h), &windows);
        let mut v = serde_json::to_value(m)?;
        v["history"] = serde_json::Value::String(name);
        if let Some(sn) = args.normal_stress {
            let loading = match args.cns_stiffness {
                Some(stiffness_mpa_per_mm) => NormalLoading::Cns {
                    stiffness_mpa_per_mm,
                },
                None => NormalLoading::Cnl,
            };
            let hold = normal_stress_hold(&h, loading, sn);
            v["normal_stress_hold"] = serde_json::to_value(hold)?;
        }
        outln!("{}", serde_json::to_string(&v)?);
    }
    Ok(())
}
