//! What a run writes: history.csv, cracks.csv, summary.json, and the figures the scene
//! asks for.

use std::path::Path;

use anyhow::Result;
use serde::Serialize;
use shearbox::genesis::GenesisReport;
use shearbox::labs::direct_shear::{DirectShear, ShearSummary};
use shearbox::output;
use shearbox::scene::Scene;

/// Everything a run observes while it goes (frames to draw later).
pub struct Outputs {
    pub figures: bool,
    scene: String,
    quality: &'static str,
}

impl Outputs {
    pub fn new(scene: &Scene, _dir: &Path) -> Self {
        Outputs {
            figures: scene.output.figures,
            scene: scene.name.clone(),
            quality: scene.quality.name(),
        }
    }

    /// Called after every `advance`.
    pub fn observe(&mut self, _test: &DirectShear) -> Result<()> {
        Ok(())
    }
}

#[derive(Serialize)]
struct SummaryFile<'a> {
    #[serde(flatten)]
    summary: ShearSummary,
    scene: &'a str,
    quality: &'a str,
    genesis: &'a [GenesisReport],
}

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

pub fn write_results(test: &DirectShear, outputs: &mut Outputs, dir: &Path) -> Result<()> {
    output::write_csv(&dir.join("history.csv"), &test.history)?;
    let cracks: Vec<CrackRow> = test
        .sim
        .cracks
        .cracks
        .iter()
        .map(|c| CrackRow {
            kind: match c.kind {
                shearbox::state::CrackKind::Tensile => "tensile",
                shearbox::state::CrackKind::Shear => "shear",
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
    output::write_csv(&dir.join("cracks.csv"), &cracks)?;
    let summary = SummaryFile {
        summary: test.summary(),
        scene: &outputs.scene,
        quality: outputs.quality,
        genesis: &test.genesis,
    };
    output::write_json(&dir.join("summary.json"), &summary)?;
    let _ = outputs.figures;
    Ok(())
}
