//! Result files, written atomically: the bytes go to a temporary file in the same folder
//! that is renamed over the target, so a killed run leaves either the old file or the new
//! one, never a truncated one.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use serde::Serialize;

#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    #[error("cannot write {path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("cannot encode {path}: {why}")]
    Encode { path: PathBuf, why: String },
}

/// Writes `bytes` to `path` atomically, creating its folder.
pub fn atomic_write(path: &Path, bytes: &[u8]) -> Result<(), OutputError> {
    let mut f = AtomicFile::create(path)?;
    f.write_all(bytes).map_err(|source| OutputError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    f.commit()
}

/// A file being written under a temporary name beside its target (creating the folder);
/// `commit` flushes it to disk and renames it into place, dropping it uncommitted removes
/// it. The one atomic writer of the program: results, checkpoints, figures and the
/// streamed animation all go through it.
pub struct AtomicFile {
    target: PathBuf,
    temp: PathBuf,
    file: Option<std::fs::File>,
}

/// Distinguishes the temporary names of writers within one process (the study's runs
/// write on several threads).
static TEMP_COUNTER: AtomicU64 = AtomicU64::new(0);

impl AtomicFile {
    pub fn create(target: &Path) -> Result<AtomicFile, OutputError> {
        let io = |path: &Path| {
            let path = path.to_path_buf();
            move |source| OutputError::Io { path, source }
        };
        if let Some(dir) = target.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(io(dir))?;
        }
        let name = target.file_name().ok_or_else(|| OutputError::Io {
            path: target.to_path_buf(),
            source: std::io::Error::new(std::io::ErrorKind::InvalidInput, "no file name"),
        })?;
        let n = TEMP_COUNTER.fetch_add(1, Ordering::Relaxed);
        let temp = target.with_file_name(format!(
            ".{}.{}.{n}.tmp",
            name.to_string_lossy(),
            std::process::id()
        ));
        let file = std::fs::File::create(&temp).map_err(io(&temp))?;
        Ok(AtomicFile {
            target: target.to_path_buf(),
            temp,
            file: Some(file),
        })
    }

    pub fn commit(mut self) -> Result<(), OutputError> {
        if let Some(file) = self.file.take() {
            file.sync_all().map_err(|source| OutputError::Io {
                path: self.temp.clone(),
                source,
            })?;
        }
        std::fs::rename(&self.temp, &self.target).map_err(|source| OutputError::Io {
            path: self.target.clone(),
            source,
        })
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        match self.file.as_mut() {
            Some(f) => f.write(buf),
            None => Err(std::io::Error::other("file already committed")),
        }
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.file.as_mut().map_or(Ok(()), |f| f.flush())
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        // Still open: `commit` never ran, so leave no temporary file behind (a rename that
        // failed leaves it too, and it is removed here as well).
        self.file.take();
        let _ = std::fs::remove_file(&self.temp);
    }
}

pub fn write_json<T: Serialize>(path: &Path, value: &T) -> Result<(), OutputError> {
    let text = serde_json::to_string_pretty(value).map_err(|e| OutputError::Encode {
        path: path.to_path_buf(),
        why: e.to_string(),
    })?;
    atomic_write(path, format!("{text}\n").as_bytes())
}

/// Rows of a serde struct as CSV with a header named after the fields.
/// Rows under their header; with no rows, the header alone (taken from a default row),
/// so a script reading `cracks.csv` of a run without cracks finds its columns.
pub fn write_csv<T: Serialize + Default>(path: &Path, rows: &[T]) -> Result<(), OutputError> {
    let enc = |e: csv::Error| OutputError::Encode {
        path: path.to_path_buf(),
        why: e.to_string(),
    };
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in rows {
        w.serialize(r).map_err(enc)?;
    }
    if rows.is_empty() {
        w.serialize(T::default()).map_err(enc)?;
    }
    let mut bytes = w.into_inner().map_err(|e| OutputError::Encode {
        path: path.to_path_buf(),
        why: e.to_string(),
    })?;
    if rows.is_empty() {
        let header = bytes.iter().position(|&b| b == b'\n').map_or(0, |i| i + 1);
        bytes.truncate(header);
    }
    atomic_write(path, &bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_dropped_before_commit_leaves_nothing_and_the_old_file_stands() {
        let dir = std::env::temp_dir().join(format!("shearbox-out-drop-{}", std::process::id()));
        let p = dir.join("a.gif");
        atomic_write(&p, b"old").unwrap();
        let mut f = AtomicFile::create(&p).unwrap();
        f.write_all(b"half of a new one").unwrap();
        drop(f);
        assert_eq!(std::fs::read(&p).unwrap(), b"old");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn atomic_write_replaces_and_leaves_no_temporary() {
        let dir = std::env::temp_dir().join(format!("shearbox-out-{}", std::process::id()));
        let p = dir.join("a.json");
        atomic_write(&p, b"one").unwrap();
        atomic_write(&p, b"two").unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"two");
        let leftovers = std::fs::read_dir(&dir).unwrap().filter(|e| {
            e.as_ref()
                .unwrap()
                .file_name()
                .to_string_lossy()
                .ends_with(".tmp")
        });
        assert_eq!(leftovers.count(), 0);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
