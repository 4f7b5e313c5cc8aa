//! Laboratory tests on generated samples. Each lab is a spec (serde), a run that steps the
//! model and records its curve, and a result summary; none of them knows about terminals
//! or pictures. Progress goes to an observer that may also stop the run.

pub mod biaxial;
pub mod brazilian;
pub mod calibrate;
pub mod common;
pub mod cost;
pub mod direct_shear;
pub mod joint_calibration;
pub mod lab;
pub mod limits;
pub mod normal_deformability;
pub mod servo;
pub mod shear_warnings;
pub mod uniaxial;

pub use common::{LabError, Observer, Progress};
pub use lab::Lab;
