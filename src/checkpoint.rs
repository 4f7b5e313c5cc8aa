//! Saved states on disk (a run's checkpoint, a study's stored specimen) in one envelope:
//! what it is, its format version, the run it belongs to and a checksum of the state, so
//! a file that was damaged, truncated, written by another version or copied in from
//! another run is refused with a reason instead of resumed.
//!
//! The file is JSON: `{"format", "version", "run_id", "checksum", "state"}`, the checksum
//! being FNV-1a 64 over the exact text of `state`. It detects flipped digits and cut
//! files, not tampering. A file without the envelope is the format before version 2: it
//! is read (and then validated like any other) with `Loaded::checksum_verified` false, so
//! runs checkpointed by an older build still resume.

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use serde_json::value::RawValue;

use crate::rng::fnv1a64;

pub const FORMAT_VERSION: u32 = 2;

#[derive(Debug, thiserror::Error)]
pub enum CheckpointError {
    #[error("cannot be written: {0}")]
    Encode(String),
    #[error("is not a Shearbox {kind}: {why}")]
    NotOne { kind: &'static str, why: String },
    #[error(
        "is format version {found} of Shearbox {kind}s; this build reads versions up to {FORMAT_VERSION}"
    )]
    Version { kind: &'static str, found: u32 },
    #[error("is damaged: its checksum is {found}, its content gives {computed}")]
    Checksum { found: String, computed: String },
}

#[derive(Serialize)]
struct Out<'a> {
    format: &'a str,
    version: u32,
    run_id: &'a str,
    checksum: String,
    state: &'a RawValue,
}

#[derive(Deserialize)]
struct In {
    format: String,
    version: u32,
    run_id: String,
    checksum: String,
    state: Box<RawValue>,
}

/// A state read back: the run it says it belongs to ("" for the old format).
pub struct Loaded<T> {
    pub state: T,
    pub run_id: String,
    pub checksum_verified: bool,
}

fn checksum(text: &str) -> String {
    format!("fnv1a64:{:016x}", fnv1a64(text.as_bytes()))
}

/// `kind` names the format ("checkpoint", "stored specimen"); a file of another kind is
/// refused on reading.
pub fn encode<T: Serialize>(
    kind: &'static str,
    run_id: &str,
    state: &T,
) -> Result<String, CheckpointError> {
    let text = serde_json::to_string(state).map_err(|e| CheckpointError::Encode(e.to_string()))?;
    let raw = RawValue::from_string(text).map_err(|e| CheckpointError::Encode(e.to_string()))?;
    serde_json::to_string(&Out {
        format: &format!("shearbox {kind}"),
        version: FORMAT_VERSION,
        run_id,
        checksum: checksum(raw.get()),
        state: &raw,
    })
    .map_err(|e| CheckpointError::Encode(e.to_string()))
}

pub fn decode<T: DeserializeOwned>(
    kind: &'static str,
    text: &str,
) -> Result<Loaded<T>, CheckpointError> {
    let not_one = |why: String| CheckpointError::NotOne { kind, why };
    // The envelope's keys come first in every file this module writes.
    if !text.trim_start().starts_with("{\"format\"") {
        let state = serde_json::from_str(text).map_err(|e| not_one(e.to_string()))?;
        return Ok(Loaded {
            state,
            run_id: String::new(),
            checksum_verified: false,
        });
    }
    let env: In = serde_json::from_str(text).map_err(|e| not_one(e.to_string()))?;
    if env.format != format!("shearbox {kind}") {
        return Err(not_one(format!("it says it is a {:?}", env.format)));
    }
    if env.version > FORMAT_VERSION {
        return Err(CheckpointError::Version {
            kind,
            found: env.version,
        });
    }
    let computed = checksum(env.state.get());
    if computed != env.checksum {
        return Err(CheckpointError::Checksum {
            found: env.checksum,
            computed,
        });
    }
    let state = serde_json::from_str(env.state.get()).map_err(|e| not_one(e.to_string()))?;
    Ok(Loaded {
        state,
        run_id: env.run_id,
        checksum_verified: true,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_state_round_trips_and_a_flipped_digit_is_caught() {
        let v = vec![1.25_f64, 2.5, 1e-300];
        let text = encode("checkpoint", "abc", &v).unwrap();
        let back: Loaded<Vec<f64>> = decode("checkpoint", &text).unwrap();
        assert_eq!(back.state, v);
        assert_eq!(back.run_id, "abc");
        assert!(back.checksum_verified);

        let flipped = text.replacen("2.5", "2.6", 1);
        let e = decode::<Vec<f64>>("checkpoint", &flipped).err().unwrap();
        assert!(e.to_string().contains("damaged"), "{e}");

        let cut = &text[..text.len() - 5];
        assert!(decode::<Vec<f64>>("checkpoint", cut).is_err());

        let e = decode::<Vec<f64>>("stored specimen", &text).err().unwrap();
        assert!(e.to_string().contains("\"shearbox checkpoint\""), "{e}");
    }

    #[test]
    fn the_format_before_version_2_still_reads_without_a_verified_checksum() {
        let back: Loaded<Vec<f64>> = decode("checkpoint", "[1.0, 2.0]").unwrap();
        assert_eq!(back.state, vec![1.0, 2.0]);
        assert!(!back.checksum_verified && back.run_id.is_empty());
    }

    #[test]
    fn a_newer_version_is_refused_by_name() {
        let text =
            encode("checkpoint", "", &1.0)
                .unwrap()
                .replacen("\"version\":2", "\"version\":9", 1);
        let e = decode::<f64>("checkpoint", &text).err().unwrap();
        assert!(e.to_string().contains("version 9"), "{e}");
    }
}
