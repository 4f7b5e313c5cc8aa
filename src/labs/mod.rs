//! Laboratory tests on generated samples. Each lab is a spec (serde), a test state that
//! implements the one interface of `lab::Lab` (prepared whole, then advanced record by
//! record, serde for checkpoints) and a result summary; none of them knows about terminals
//! or pictures. `lab::drive` runs a test to its end, reporting each record to an observer
//! that may also stop it.

pub mod biaxial;
pub mod brazilian;
pub mod calibrate;
pub mod common;
pub mod cost;
pub mod direct_shear;
pub mod fields;
pub mod joint_calibration;
pub mod lab;
pub mod limits;
pub mod normal_deformability;
pub mod servo;
pub mod shear_warnings;
pub mod uniaxial;

pub use common::{LabError, Observer, Progress};
pub use lab::Lab;
