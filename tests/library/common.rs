//! What several files of this binary share.

use std::path::PathBuf;

/// A path under the system's temporary folder for this process, emptied (absent): the
/// runner under test makes it.
pub fn scratch_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("shearbox-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}
