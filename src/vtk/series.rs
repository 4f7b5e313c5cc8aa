//! The time series: one `.pvd` collection per kind (`vtk/particles.pvd` …) listing every
//! frame written so far, its time the shear displacement in mm. Rewritten after each frame,
//! so a run stopped half-way opens in ParaView as far as it got.

use std::fmt::Write;
use std::path::{Path, PathBuf};

use crate::Simulation;
use crate::output::{OutputError, atomic_write};

use super::{FOLDER, Kind, write_frame};

/// The frames of one run folder, by shear displacement (mm), in the order written.
pub struct Series {
    dir: PathBuf,
    frames: Vec<f64>,
}

impl Series {
    /// A new series in the run folder `dir` (its files go to `dir/vtk/`); an older run's
    /// collections there are replaced at the first frame.
    pub fn new(dir: &Path) -> Series {
        Series {
            dir: dir.to_path_buf(),
            frames: Vec::new(),
        }
    }

    /// The series of a run continued from a checkpoint at `shear_disp_mm`: the frames its
    /// `particles.pvd` lists up to there stay; those after it were written past the
    /// checkpoint and will be written again (runs are deterministic), so they are dropped.
    /// The collections are rewritten at once so all six agree.
    pub fn resume(dir: &Path, shear_disp_mm: f64) -> Result<Series, OutputError> {
        let mut s = Series::new(dir);
        let pvd = s.collection(Kind::Particles);
        let Ok(text) = std::fs::read_to_string(&pvd) else {
            return Ok(s);
        };
        s.frames = timesteps(&text)
            .into_iter()
            .filter(|&t| t <= shear_disp_mm + 1e-9)
            .collect();
        s.write_collections()?;
        Ok(s)
    }

    pub fn frames_mm(&self) -> &[f64] {
        &self.frames
    }

    /// Writes the frame's six files, then the six collections; returns every path written.
    pub fn write(
        &mut self,
        sim: &Simulation,
        shear_disp_mm: f64,
    ) -> Result<Vec<PathBuf>, OutputError> {
        let mut written = write_frame(&self.dir, sim, shear_disp_mm)?;
        // Frames closer than the names' micrometre share files: the later one replaces
        // the earlier in the list as it did on disk.
        let name = Kind::Particles.file_name(shear_disp_mm);
        self.frames
            .retain(|&t| Kind::Particles.file_name(t) != name);
        self.frames.push(shear_disp_mm);
        written.extend(self.write_collections()?);
        Ok(written)
    }

    fn collection(&self, kind: Kind) -> PathBuf {
        self.dir.join(FOLDER).join(format!("{}.pvd", kind.stem()))
    }

    fn write_collections(&self) -> Result<Vec<PathBuf>, OutputError> {
        let mut out = Vec::with_capacity(Kind::ALL.len());
        for kind in Kind::ALL {
            let path = self.collection(kind);
            atomic_write(&path, collection_text(kind, &self.frames).as_bytes())?;
            out.push(path);
        }
        Ok(out)
    }
}

/// A ParaView data collection, its file names relative to its own folder.
fn collection_text(kind: Kind, frames: &[f64]) -> String {
    let mut s = String::from(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n<Collection>\n",
    );
    for &t in frames {
        // Frames are finite: `write_frame` refused any other before it came here.
        let _ = writeln!(
            s,
            "<DataSet timestep=\"{t:e}\" group=\"\" part=\"0\" file=\"{}\"/>",
            kind.file_name(t)
        );
    }
    s.push_str("</Collection>\n</VTKFile>\n");
    s
}

/// The `timestep` of each DataSet of a collection this module wrote; anything it cannot
/// read is left out (the frame's files stay on disk either way).
fn timesteps(text: &str) -> Vec<f64> {
    text.lines()
        .filter(|l| l.trim_start().starts_with("<DataSet"))
        .filter_map(|l| {
            let rest = &l[l.find("timestep=\"")? + "timestep=\"".len()..];
            rest[..rest.find('"')?].parse::<f64>().ok()
        })
        .filter(|t| t.is_finite())
        .collect()
}
