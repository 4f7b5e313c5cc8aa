//! Runs on disk: the recent-runs list of the home screen (`out/*/summary.json`, direct
//! shear and laboratory tests alike) and a past direct shear run read back from its
//! folder (history.csv, summary.json, cracks.csv, and the state in checkpoint.json when
//! there is one) for the run screen. Laboratory tests are read back in `lab`.

use std::path::{Path, PathBuf};
use std::time::{SystemTime, UNIX_EPOCH};

use serde::Deserialize;
use shearbox::labs::direct_shear::{DirectShear, ShearRecord};
use shearbox::scene::Scene;
use shearbox_ui::{ParticleClass, ParticlePicture, ParticlePoint, RecentRun, RunStatus, Telemetry};

use super::engine_view::{self, BAND_FRACTION, PICTURE_CELLS, PictureSource, history_point};
use crate::app::run::read_checkpoint;

/// A checkpoint larger than this is not read just to draw a picture.
const MAX_CHECKPOINT_BYTES: u64 = 512 << 20;

/// The fields of summary.json the interface shows.
#[derive(Debug, Clone, Deserialize)]
struct SummaryFields {
    #[serde(default)]
    cracks_tensile: u64,
    #[serde(default)]
    cracks_shear: u64,
    #[serde(default)]
    steps: u64,
    #[serde(default)]
    finished: bool,
}

fn read_summary(path: &Path) -> Result<SummaryFields, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    serde_json::from_str(&text).map_err(|e| format!("{} is not a run summary: {e}", path.display()))
}

/// Days since 1970-01-01 → (year, month, day), proleptic Gregorian (Hinnant's
/// `civil_from_days`), so dates need no calendar crate.
fn civil_from_days(days: i64) -> (i64, u32, u32) {
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let m = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    let y = yoe + era * 400 + i64::from(m <= 2);
    (y, m, d)
}

/// `2025-06-01 14:05 UTC`.
pub fn utc_label(t: SystemTime) -> String {
    let secs = t
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| d.as_secs() as i64);
    let (y, m, d) = civil_from_days(secs.div_euclid(86_400));
    let s = secs.rem_euclid(86_400);
    format!(
        "{y:04}-{m:02}-{d:02} {:02}:{:02} UTC",
        s / 3600,
        (s % 3600) / 60
    )
}

/// The line the recent-runs list shows for a summary: the peak of a shear test, the
/// strength a laboratory test measured.
fn headline(summary: &serde_json::Value) -> Option<String> {
    let number = |k: &str| summary.get(k).and_then(|v| v.as_f64());
    if let Some(kind) = crate::app::lab_folder::kind_of_summary(summary) {
        use shearbox::labs::lab::LabKind;
        return Some(match kind {
            LabKind::Uniaxial => format!("UCS {:.2} MPa", number("ucs_mpa")?),
            LabKind::Brazilian => format!("σt {:.3} MPa", number("tensile_strength_mpa")?),
            LabKind::Biaxial => format!(
                "peak σ1 {:.2} MPa at σ3 {} MPa",
                number("peak_axial_stress_mpa")?,
                number("confining_stress_mpa")?
            ),
        });
    }
    number("peak_shear_stress_mpa").map(|tau| format!("peak τ {tau:.2} MPa"))
}

/// Every `root/*/summary.json`, newest first. Unreadable folders are skipped: the list is
/// a convenience, not a report.
pub fn recent_runs(root: &Path) -> Vec<RecentRun> {
    let Ok(entries) = std::fs::read_dir(root) else {
        return Vec::new();
    };
    let mut runs: Vec<(SystemTime, RecentRun)> = entries
        .filter_map(|e| {
            let dir = e.ok()?.path();
            let path = dir.join("summary.json");
            let modified = std::fs::metadata(&path).ok()?.modified().ok()?;
            let text = std::fs::read_to_string(&path).ok()?;
            let summary: serde_json::Value = serde_json::from_str(&text).ok()?;
            let mut date = utc_label(modified);
            // A laboratory test writes its summary once, at the end; a shear test says.
            let lab = crate::app::lab_folder::kind_of_summary(&summary).is_some();
            let finished = summary.get("finished").and_then(|f| f.as_bool());
            if !lab && finished != Some(true) {
                // Saved on quit or interrupted with a checkpoint: enter continues it.
                date.push_str(if dir.join(shearbox::run_folder::CHECKPOINT).exists() {
                    " (interrupted: enter continues)"
                } else {
                    " (partial)"
                });
            }
            Some((
                modified,
                RecentRun {
                    out_dir: dir,
                    date,
                    result: headline(&summary),
                },
            ))
        })
        .collect();
    runs.sort_by(|a, b| b.0.cmp(&a.0).then_with(|| a.1.out_dir.cmp(&b.1.out_dir)));
    runs.into_iter().map(|(_, r)| r).collect()
}

#[derive(Debug, Deserialize)]
struct CrackRow {
    kind: String,
    x_mm: f64,
    y_mm: f64,
}

/// A finished (or interrupted) run read back from its folder.
pub struct PastRun {
    pub dir: PathBuf,
    pub history: Vec<ShearRecord>,
    summary: Option<SummaryFields>,
    cracks: Vec<CrackRow>,
    scene: Option<Scene>,
    /// The state saved in checkpoint.json, when the folder has one.
    pub test: Option<DirectShear>,
    /// Why the checkpoint was not used, for the notice.
    checkpoint_note: Option<String>,
}

impl PastRun {
    /// Reads the folder; history.csv is required, everything else is optional.
    pub fn read(dir: &Path) -> Result<PastRun, String> {
        let history_path = dir.join("history.csv");
        let mut reader = csv::Reader::from_path(&history_path)
            .map_err(|e| format!("cannot read {}: {e}", history_path.display()))?;
        let history = reader
            .deserialize()
            .collect::<Result<Vec<ShearRecord>, _>>()
            .map_err(|e| format!("{} is not a shear history: {e}", history_path.display()))?;
        let summary = read_summary(&dir.join("summary.json")).ok();
        let cracks = csv::Reader::from_path(dir.join("cracks.csv"))
            .ok()
            .map(|mut r| r.deserialize().filter_map(|c| c.ok()).collect())
            .unwrap_or_default();
        let scene_path = dir.join("scene.toml");
        let scene = std::fs::read_to_string(&scene_path)
            .ok()
            .and_then(|t| Scene::parse(&t, &scene_path.display().to_string()).ok());
        let checkpoint = dir.join("checkpoint.json");
        let (test, checkpoint_note) = match std::fs::metadata(&checkpoint) {
            Err(_) => (None, None),
            Ok(m) if m.len() > MAX_CHECKPOINT_BYTES => (
                None,
                Some(format!("checkpoint.json is {} MB: not read", m.len() >> 20)),
            ),
            Ok(_) => match read_checkpoint(&checkpoint) {
                Ok(t) => (Some(t), None),
                Err(e) => (None, Some(format!("{e:#}"))),
            },
        };
        Ok(PastRun {
            dir: dir.to_path_buf(),
            history,
            summary,
            cracks,
            scene,
            test,
            checkpoint_note,
        })
    }

    /// One message holding the whole run (`history_start = 0`), status `Finished`.
    pub fn telemetry(&self) -> Telemetry {
        let last = self.history.last();
        let (tensile, shear, steps, finished) = match &self.summary {
            Some(s) => (s.cracks_tensile, s.cracks_shear, s.steps, s.finished),
            None => (
                last.map_or(0, |r| r.cracks_tensile),
                last.map_or(0, |r| r.cracks_shear),
                last.map_or(0, |r| r.step),
                false,
            ),
        };
        let max_shear = self.scene.as_ref().map(|s| s.test.max_shear_mm);
        let progress = match (finished, last, max_shear) {
            (true, _, _) => 1.0,
            (false, Some(r), Some(max)) if max > 0.0 => (r.shear_disp_mm / max).clamp(0.0, 1.0),
            _ => 0.0,
        };
        let (particles, energy) = match &self.test {
            Some(t) => (
                Some(engine_view::picture(
                    &PictureSource::of(t),
                    engine_view::band_window(t),
                    PICTURE_CELLS,
                )),
                engine_view::energy_balance(&t.sim.energy),
            ),
            None => (self.crack_picture(), None),
        };
        let mut notice = format!(
            "{}: {} records{}",
            self.dir.display(),
            self.history.len(),
            if finished { "" } else { ", unfinished" }
        );
        match (&self.test, &self.checkpoint_note) {
            (Some(t), _) => notice.push_str(&format!(
                "; picture from checkpoint.json at {:.2} mm",
                t.shear_disp_mm().max(0.0)
            )),
            (None, Some(why)) => notice.push_str(&format!("; {why}")),
            (None, None) => {
                notice.push_str("; no checkpoint.json, so the picture shows cracks only")
            }
        }
        Telemetry {
            history_start: 0,
            history: self.history.iter().map(history_point).collect(),
            tensile_cracks: tensile,
            shear_cracks: shear,
            steps_per_second: 0.0,
            sim_time_s: last.map_or(0.0, |r| r.time_s),
            step: steps,
            progress,
            eta_s: None,
            energy,
            particles,
            status: RunStatus::Finished,
            notice: Some(notice),
            peak: engine_view::shear_peak(&self.history),
            // Opened from the home list, the interface knows no layout until this one.
            layout: Some(super::scene_form::run_layout(max_shear.unwrap_or(0.0))),
            ..Default::default()
        }
    }

    /// Without the particles, the cracks of cracks.csv over the joint band of the scene's
    /// specimen (the study's 100 × 40 mm when the scene is unknown).
    fn crack_picture(&self) -> Option<ParticlePicture> {
        if self.cracks.is_empty() {
            return None;
        }
        let (l, h) = self.scene.as_ref().map_or((100.0, 40.0), |s| {
            (s.specimen.length_mm, s.specimen.height_mm)
        });
        let u = self
            .history
            .last()
            .map_or(0.0, |r| r.shear_disp_mm.max(0.0));
        let (mut y0, mut y1) = (0.5 * h, 0.5 * h);
        for c in &self.cracks {
            y0 = y0.min(c.y_mm);
            y1 = y1.max(c.y_mm);
        }
        let band = BAND_FRACTION * h;
        Some(ParticlePicture {
            x_range_mm: [0.0, l + u],
            y_range_mm: [(y0 - band).max(0.0), (y1 + band).min(h)],
            points: self
                .cracks
                .iter()
                .map(|c| ParticlePoint {
                    x_mm: c.x_mm,
                    y_mm: c.y_mm,
                    class: if c.kind == "shear" {
                        ParticleClass::ShearCrack
                    } else {
                        ParticleClass::TensileCrack
                    },
                })
                .collect(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn temp_dir(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("shearbox-tui-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn dates_are_utc_calendar_dates() {
        assert_eq!(civil_from_days(0), (1970, 1, 1));
        assert_eq!(civil_from_days(11_016), (2000, 2, 29));
        assert_eq!(civil_from_days(-1), (1969, 12, 31));
        let t = UNIX_EPOCH + std::time::Duration::from_secs(1_748_786_700);
        assert_eq!(utc_label(t), "2025-06-01 14:05 UTC");
    }

    #[test]
    fn recent_runs_are_the_folders_with_a_summary_newest_first() {
        let root = temp_dir("recent");
        let write = |name: &str, body: &str| {
            let d = root.join(name);
            std::fs::create_dir_all(&d).unwrap();
            std::fs::write(d.join("summary.json"), body).unwrap();
        };
        write("old", r#"{"peak_shear_stress_mpa": 1.5, "finished": true}"#);
        std::fs::create_dir_all(root.join("empty")).unwrap();
        write("broken", "not json");
        // File times can be coarse: make the second run clearly newer.
        let old = std::fs::File::options()
            .write(true)
            .open(root.join("old/summary.json"))
            .unwrap();
        old.set_modified(UNIX_EPOCH + std::time::Duration::from_secs(1_700_000_000))
            .unwrap();
        write(
            "new",
            r#"{"peak_shear_stress_mpa": 2.5, "finished": false}"#,
        );
        let runs = recent_runs(&root);
        let names: Vec<_> = runs
            .iter()
            .map(|r| {
                r.out_dir
                    .file_name()
                    .unwrap()
                    .to_string_lossy()
                    .into_owned()
            })
            .collect();
        assert_eq!(names, ["new", "old"]);
        assert_eq!(runs[0].result.as_deref(), Some("peak τ 2.50 MPa"));
        assert!(runs[0].date.ends_with("(partial)"), "{}", runs[0].date);
        assert_eq!(runs[1].date, "2023-11-14 22:13 UTC");
        assert!(recent_runs(&root.join("missing")).is_empty());
    }

    #[test]
    fn a_past_run_comes_back_whole() {
        let dir = temp_dir("past");
        let history: Vec<ShearRecord> = (0..20)
            .map(|i| ShearRecord {
                shear_disp_mm: 0.1 * i as f64,
                shear_stress_mpa: 0.2 * i as f64,
                cracks_tensile: i,
                time_s: 1e-3 * i as f64,
                ..Default::default()
            })
            .collect();
        shearbox::output::write_csv(&dir.join("history.csv"), &history).unwrap();
        std::fs::write(
            dir.join("summary.json"),
            r#"{"peak_shear_stress_mpa": 3.8, "cracks_tensile": 19, "cracks_shear": 4,
                "steps": 1234, "finished": true, "scene": "x"}"#,
        )
        .unwrap();
        std::fs::write(
            dir.join("cracks.csv"),
            "kind,x_mm,y_mm,angle_deg,length_mm,shear_disp_mm,step,time_s\n\
             tensile,10,20,0,0.3,0.1,5,0.0\nshear,30,21,0,0.3,0.2,6,0.0\n",
        )
        .unwrap();
        let past = PastRun::read(&dir).unwrap();
        let t = past.telemetry();
        assert_eq!(t.history_start, 0);
        assert_eq!(t.history.len(), 20);
        assert_eq!(t.history[19], history_point(&history[19]));
        assert_eq!((t.tensile_cracks, t.shear_cracks, t.step), (19, 4, 1234));
        assert_eq!(t.status, RunStatus::Finished);
        assert_eq!(t.progress, 1.0);
        let pic = t.particles.unwrap();
        assert_eq!(pic.points.len(), 2);
        assert_eq!(pic.points[1].class, ParticleClass::ShearCrack);
        assert!(pic.y_range_mm[0] <= 20.0 && pic.y_range_mm[1] >= 21.0);
        assert!(t.notice.unwrap().contains("cracks only"));
        // A folder without a history is refused with the file named.
        let err = PastRun::read(&dir.join("nothing")).err().unwrap();
        assert!(err.contains("history.csv"), "{err}");
    }
}
