//! Shared test helpers: a sample configuration, rendering to `TestBackend`, and snapshot
//! files under `tests/snapshots/` (regenerate with `SHEARBOX_UPDATE_SNAPSHOTS=1`).
#![allow(dead_code)]

pub mod shear_form;
pub mod synthetic;

use std::path::PathBuf;

use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;
use shearbox_ui::{
    App, AppConfig, ChartLabels, Command, FieldSpec, FormSpec, ParamValue, ParamValues, Preset,
    PresetGroup, RecentRun, RunLayout, draw,
};

pub fn presets() -> Vec<Preset> {
    vec![
        Preset {
            name: "planar-genesis".into(),
            description: "Planar joint, shear box genesis, CNL 1 MPa (paper Fig. 13)".into(),
            values: ParamValues::new()
                .with("profile", ParamValue::Choice("planar".into()))
                .with("joint_method", ParamValue::Choice("genesis".into())),
            ..Default::default()
        },
        Preset {
            name: "sawtooth-15-removal".into(),
            description: "Saw-tooth 15°, bond removal: shows fake cohesion (Fig. 6)".into(),
            values: ParamValues::new()
                .with("profile", ParamValue::Choice("sawtooth15".into()))
                .with("joint_method", ParamValue::Choice("bond-removal".into()))
                .with("normal_stress_mpa", ParamValue::Float(2.0)),
            ..Default::default()
        },
        Preset {
            name: "jrc-18-20-4mpa".into(),
            description: "JRC 18–20 at 4 MPa: cracks from peak to residual (Fig. 22)".into(),
            values: ParamValues::new()
                .with("profile", ParamValue::Choice("jrc18-20".into()))
                .with("normal_stress_mpa", ParamValue::Float(4.0)),
            ..Default::default()
        },
    ]
}

/// A test of another kind, as a binary would describe it: its own form and run screen
/// (one chart, no energy, no single step, checkpoint or export).
pub fn compression_form() -> FormSpec {
    FormSpec {
        fields: vec![
            FieldSpec::float("width_mm", "width", "mm", 5.0, 200.0, 20.0),
            FieldSpec::float("height_mm", "height", "mm", 5.0, 400.0, 40.0),
        ],
        order_rules: Vec::new(),
        extent_key: None,
    }
}

pub fn compression_layout() -> RunLayout {
    RunLayout {
        chart: ChartLabels::new("axial stress (MPa)", "axial strain (%)"),
        second_chart: None,
        x_min_span: 0.0,
        x_unit: "%".into(),
        y_unit: "MPa".into(),
        peak_label: "peak σ".into(),
        level: None,
        energy: false,
        single_step: false,
        checkpoints: false,
        export: false,
    }
}

pub fn lab_presets() -> Vec<Preset> {
    vec![
        Preset {
            name: "uniaxial compression".into(),
            description: "UCS, E and ν of a 20 × 40 mm sample".into(),
            form: Some(compression_form()),
            layout: Some(compression_layout()),
            ..Default::default()
        },
        Preset {
            name: "Brazilian disc".into(),
            description: "tensile strength σt of a 20 mm disc".into(),
            form: Some(compression_form()),
            layout: Some(compression_layout()),
            ..Default::default()
        },
    ]
}

pub fn preset_groups() -> Vec<PresetGroup> {
    vec![
        PresetGroup::new(
            "Direct shear presets: enter edits the parameters",
            presets(),
        ),
        PresetGroup::new("Laboratory tests: enter sets the sample up", lab_presets()),
    ]
}

pub fn recent_runs() -> Vec<RecentRun> {
    vec![
        RecentRun {
            out_dir: PathBuf::from("out/planar-genesis-1mpa"),
            date: "2026-03-02 14:21".into(),
            result: Some("peak τ 2.31 MPa".into()),
        },
        RecentRun {
            out_dir: PathBuf::from("out/jrc-18-20-4mpa"),
            date: "2026-03-01 09:05".into(),
            result: None,
        },
    ]
}

pub fn sample_app() -> App {
    App::new(AppConfig {
        presets: preset_groups(),
        recent_runs: recent_runs(),
        form: shear_form::default_form_spec(),
        layout: shear_layout(),
    })
}

/// The direct shear run screen of the synthetic stream.
pub fn shear_layout() -> RunLayout {
    shear_layout_over(synthetic::MAX_SHEAR_DISP_MM)
}

pub use shear_form::run_layout as shear_layout_over;

pub fn key(code: KeyCode) -> KeyEvent {
    KeyEvent::new(code, KeyModifiers::NONE)
}

pub fn ctrl_c() -> KeyEvent {
    KeyEvent::new(KeyCode::Char('c'), KeyModifiers::CONTROL)
}

/// Presses keys in order and returns every command produced.
pub fn press(app: &mut App, codes: &[KeyCode]) -> Vec<Command> {
    codes
        .iter()
        .filter_map(|&c| shearbox_ui::handle_key(app, key(c)))
        .collect()
}

/// Types a string, one key per character.
pub fn type_text(app: &mut App, text: &str) {
    for c in text.chars() {
        shearbox_ui::handle_key(app, key(KeyCode::Char(c)));
    }
}

/// Feeds messages `0..count` of a synthetic run of `total` points, 20 per message.
pub fn feed(app: &mut App, count: usize, total: usize) {
    for m in 0..count {
        app.apply_telemetry(synthetic::message(m, total, 20));
    }
}

/// Feeds messages `0..count` of a synthetic compression test of `total` points.
pub fn feed_compression(app: &mut App, count: usize, total: usize) {
    for m in 0..count {
        app.apply_telemetry(synthetic::compression_message(m, total, 20));
    }
}

pub fn render(app: &App, width: u16, height: u16) -> Buffer {
    let mut terminal = Terminal::new(TestBackend::new(width, height)).unwrap();
    terminal.draw(|frame| draw(app, frame)).unwrap();
    terminal.backend().buffer().clone()
}

/// The buffer's symbols, one line per row, trailing spaces trimmed.
pub fn text(buffer: &Buffer) -> String {
    let area = buffer.area;
    let mut out = String::new();
    for y in area.top()..area.bottom() {
        let mut line = String::new();
        for x in area.left()..area.right() {
            line.push_str(buffer[(x, y)].symbol());
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}

fn snapshot_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/snapshots")
        .join(format!("{name}.txt"))
}

/// Compares `actual` with the stored snapshot; with `SHEARBOX_UPDATE_SNAPSHOTS=1` it
/// writes the snapshot instead. A mismatch panics with the differing lines.
#[track_caller]
pub fn assert_snapshot(name: &str, actual: &str) {
    let path = snapshot_path(name);
    if std::env::var("SHEARBOX_UPDATE_SNAPSHOTS").as_deref() == Ok("1") {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, actual).unwrap();
        return;
    }
    let expected = match std::fs::read_to_string(&path) {
        Ok(s) => s,
        Err(_) => panic!(
            "snapshot {} is missing; run with SHEARBOX_UPDATE_SNAPSHOTS=1 to create it.\n\
             actual:\n{actual}",
            path.display()
        ),
    };
    if expected == actual {
        return;
    }
    let (exp, act): (Vec<&str>, Vec<&str>) = (expected.lines().collect(), actual.lines().collect());
    let mut diff = String::new();
    for i in 0..exp.len().max(act.len()) {
        let (e, a) = (exp.get(i).copied(), act.get(i).copied());
        if e != a {
            diff.push_str(&format!(
                "line {:>3}\n  - {}\n  + {}\n",
                i + 1,
                e.unwrap_or("<none>"),
                a.unwrap_or("<none>")
            ));
        }
    }
    panic!(
        "snapshot {} differs (SHEARBOX_UPDATE_SNAPSHOTS=1 accepts the new one):\n{diff}\n\
         full actual:\n{actual}",
        path.display()
    );
}
