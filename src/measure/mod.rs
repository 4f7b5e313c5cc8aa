//! Measurements on a running model: measurement circles (stress, strain rate, porosity,
//! coordination number), as PFC's measurement circles and Potyondy & Cundall's genesis
//! use them.

pub mod circles;
pub mod joint_load;
pub mod normal_hold;
pub mod shear_curve;

pub use circles::{CircleReading, MeasurementCircle};
