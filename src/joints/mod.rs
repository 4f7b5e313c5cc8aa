//! Joint profiles: the file format, the geometry the engine asks of a profile, roughness
//! (Z2 and JRC), generators, and the profiles shipped in `profiles/` (docs/model.md,
//! "Joint profiles").

pub mod builtin;
pub mod error;
pub mod format;
pub mod generate;
pub mod jrc;
pub mod profile;
pub mod roughness;

pub use builtin::{builtin, builtin_names};
pub use error::ProfileError;
pub use format::{
    load_profile, load_profile_for_specimen, parse_profile, parse_profile_bytes, to_csv,
};
pub use generate::{SawTooth, SelfAffine, planar};
pub use profile::{Datum, Profile};
pub use roughness::{
    RoughnessReport, jrc_jang, jrc_tse_cruden, roughness_report, z2, z2_from_jrc_jang,
    z2_from_jrc_tse_cruden,
};
