//! A tiny real direct shear run shared by the figure tests: a 30 mm × 12 mm saw-tooth 35°
//! joint by shear box genesis at draft quality, sheared 0.4 mm under 3 MPa, which breaks a
//! dozen bonds of both kinds at the asperities (a few seconds in release).

#![allow(dead_code)]

use std::path::PathBuf;

use shearbox::labs::direct_shear::{DirectShear, Phase};
use shearbox::scene::{Quality, presets::preset};

pub const MAX_SHEAR_MM: f64 = 0.4;

/// Prepares the run (consolidated, not sheared yet).
pub fn prepared() -> DirectShear {
    let mut scene = preset("sawtooth35-genesis").expect("embedded preset");
    scene.quality = Quality::Draft;
    scene.specimen.length_mm = 30.0;
    scene.specimen.height_mm = 12.0;
    scene.test.normal_stress_mpa = 3.0;
    scene.test.max_shear_mm = MAX_SHEAR_MM;
    let spec = scene.resolve("test").expect("scene resolves");
    DirectShear::prepare(spec).expect("specimen builds")
}

/// Runs the test to its end.
pub fn finished() -> DirectShear {
    let mut test = prepared();
    while test.advance(u64::MAX).expect("run steps") != Phase::Finished {}
    test
}

/// A fresh folder under the system's temporary directory for one test's output.
pub fn out_dir(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("shearbox-{test}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// Width and height of a PNG from its IHDR chunk, `None` if it is not a PNG.
pub fn png_size(bytes: &[u8]) -> Option<(u32, u32)> {
    if !bytes.starts_with(b"\x89PNG\r\n\x1a\n") || bytes.get(12..16) != Some(b"IHDR") {
        return None;
    }
    let be = |k: usize| u32::from_be_bytes(bytes[k..k + 4].try_into().unwrap());
    Some((be(16), be(20)))
}
