//! The model's state as VTK XML PolyData (`.vtp`) for ParaView, with one `.pvd` time series
//! per kind whose time is the shear displacement in mm (docs/run-folders.md, "vtk/").
//!
//! Six files a frame, each a plain function of the `Simulation`: particles (vertices with
//! radius, velocity, spin, block, bond count and stress), bonds and contacts (lines between
//! centres with their forces and state), smooth joints (lines along the joint plane),
//! cracks (vertices) and walls (polylines). Units are SI and named in every array
//! (`radius_m`, `normal_force_n`); plane vectors are written 3D with z = 0. A set that is
//! empty (no cracks yet) is still a valid file, of 0 points.

mod cracks;
mod forces;
mod links;
mod particles;
mod polydata;
mod series;
#[cfg(test)]
mod tests;
mod walls;

use std::path::{Path, PathBuf};

use crate::Simulation;
use crate::output::{OutputError, atomic_write};

pub use forces::LastForces;
pub use series::Series;

/// The folder of the files, inside a run folder.
pub const FOLDER: &str = "vtk";

#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum VtkError {
    #[error("{array} of item {tuple} is {value}; a VTK file is written only of finite numbers")]
    NonFinite {
        array: String,
        tuple: usize,
        value: f64,
    },
    #[error(
        "{with_force} of {contacts} touching contacts carry a force of the last step (the state was loaded or changed since it stepped): step it once before writing"
    )]
    NoForces { contacts: usize, with_force: usize },
    #[error("the frame's shear displacement {0} mm is not a finite number")]
    Label(f64),
}

/// What a file shows; its name is the stem of its files and its series.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Particles,
    Bonds,
    Contacts,
    Joints,
    Cracks,
    Walls,
}

impl Kind {
    pub const ALL: [Kind; 6] = [
        Kind::Particles,
        Kind::Bonds,
        Kind::Contacts,
        Kind::Joints,
        Kind::Cracks,
        Kind::Walls,
    ];

    pub fn stem(self) -> &'static str {
        match self {
            Kind::Particles => "particles",
            Kind::Bonds => "bonds",
            Kind::Contacts => "contacts",
            Kind::Joints => "joints",
            Kind::Cracks => "cracks",
            Kind::Walls => "walls",
        }
    }

    /// `particles_0.500mm.vtp`: the frame's shear displacement to the micrometre.
    pub fn file_name(self, shear_disp_mm: f64) -> String {
        format!("{}_{}.vtp", self.stem(), tag(shear_disp_mm))
    }
}

/// `0.500mm`; −0 and a displacement that rounds to it read as 0.
fn tag(shear_disp_mm: f64) -> String {
    let t = format!("{shear_disp_mm:.3}");
    if t == "-0.000" {
        "0.000mm".into()
    } else {
        format!("{t}mm")
    }
}

/// One state and the forces of its last step, ready to be written as any kind.
pub struct Frame<'a> {
    pub sim: &'a Simulation,
    pub forces: LastForces,
    pub shear_disp_mm: f64,
}

impl<'a> Frame<'a> {
    pub fn new(sim: &'a Simulation, shear_disp_mm: f64) -> Result<Frame<'a>, VtkError> {
        if !shear_disp_mm.is_finite() {
            return Err(VtkError::Label(shear_disp_mm));
        }
        Ok(Frame {
            sim,
            forces: LastForces::of(sim)?,
            shear_disp_mm,
        })
    }

    /// The text of one kind's file.
    pub fn file(&self, kind: Kind) -> Result<String, VtkError> {
        let mut data = match kind {
            Kind::Particles => particles::particles(self),
            Kind::Bonds => links::bonds(self),
            Kind::Contacts => links::contacts(self),
            Kind::Joints => links::joints(self),
            Kind::Cracks => cracks::cracks(self),
            Kind::Walls => walls::walls(self),
        };
        data.field_data = self.field_data();
        data.to_xml()
    }

    /// When the frame is, in every file: ParaView shows these beside the data.
    fn field_data(&self) -> Vec<polydata::Array> {
        use polydata::Array;
        vec![
            Array::scalars("shear_disp_mm", vec![self.shear_disp_mm]),
            Array::longs("step", vec![self.sim.steps as i64]),
            Array::scalars("time_s", vec![self.sim.time]),
        ]
    }
}

/// Writes the six files of one frame into `dir/vtk/` (atomically, each) and returns their
/// paths. `shear_disp_mm` names the files; `Series` also lists them in the time series.
pub fn write_frame(
    dir: &Path,
    sim: &Simulation,
    shear_disp_mm: f64,
) -> Result<Vec<PathBuf>, OutputError> {
    let folder = dir.join(FOLDER);
    let encode = |path: &Path, e: VtkError| OutputError::Encode {
        path: path.to_path_buf(),
        why: e.to_string(),
    };
    let frame = Frame::new(sim, shear_disp_mm).map_err(|e| encode(&folder, e))?;
    // Every file is made before any is written, so a refused frame leaves no half of itself.
    let mut texts = Vec::with_capacity(Kind::ALL.len());
    for kind in Kind::ALL {
        let path = folder.join(kind.file_name(shear_disp_mm));
        let text = frame.file(kind).map_err(|e| encode(&path, e))?;
        texts.push((path, text));
    }
    for (path, text) in &texts {
        atomic_write(path, text.as_bytes())?;
    }
    Ok(texts.into_iter().map(|(p, _)| p).collect())
}
