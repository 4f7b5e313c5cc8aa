//! The files of one direct-shear run folder, shared by `shearbox run --batch`, `resume`
//! and the study so that scripts read one layout: history.csv, cracks.csv and
//! summary.json (written last, so its presence marks the results complete), each written
//! atomically.

use std::path::Path;

use serde::Serialize;

use crate::genesis::GenesisReport;
use crate::labs::direct_shear::{DirectShear, ShearSummary};
use crate::output::{self, OutputError};
use crate::state::CrackKind;

pub const SCENE: &str = "scene.toml";
pub const HISTORY: &str = "history.csv";
pub const CRACKS: &str = "cracks.csv";
pub const SUMMARY: &str = "summary.json";
pub const CHECKPOINT: &str = "checkpoint.json";

#[derive(Serialize)]
struct SummaryFile<'a> {
    #[serde(flatten)]
    summary: ShearSummary,
    scene: &'a str,
    quality: &'a str,
    genesis: &'a [GenesisReport],
}

/// One broken bond, in the units of the rest of the outputs (mm, degrees).
#[derive(Serialize)]
struct CrackRow {
    kind: &'static str,
    x_mm: f64,
    y_mm: f64,
    angle_deg: f64,
    length_mm: f64,
    shear_disp_mm: f64,
    step: u64,
    time_s: f64,
}

/// history.csv, cracks.csv, then summary.json (naming the scene and its quality).
pub fn write_shear_results(
    dir: &Path,
    test: &DirectShear,
    scene: &str,
    quality: &str,
) -> Result<(), OutputError> {
    output::write_csv(&dir.join(HISTORY), &test.history)?;
    let cracks: Vec<CrackRow> = test
        .sim
        .cracks
        .cracks
        .iter()
        .map(|c| CrackRow {
            kind: match c.kind {
                CrackKind::Tensile => "tensile",
                CrackKind::Shear => "shear",
            },
            x_mm: c.position[0] * 1e3,
            y_mm: c.position[1] * 1e3,
            angle_deg: c.angle.to_degrees(),
            length_mm: c.length * 1e3,
            shear_disp_mm: c.load,
            step: c.step,
            time_s: c.time,
        })
        .collect();
    output::write_csv(&dir.join(CRACKS), &cracks)?;
    let summary = SummaryFile {
        summary: test.summary(),
        scene,
        quality,
        genesis: &test.genesis,
    };
    output::write_json(&dir.join(SUMMARY), &summary)
}
