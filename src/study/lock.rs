//! One study process per output folder. Two processes on one folder would both run every
//! pending run, write the same files and build the same specimens; the second is refused
//! instead, with the process that holds the folder. A lock left by a process that died
//! (kill -9, a power cut) names a process that no longer exists and is taken over.

use std::io::Write as _;
use std::path::{Path, PathBuf};

use super::{StudyError, io_error};

pub const LOCK: &str = "study.lock";

/// Held while the study runs; the file goes when it is dropped.
pub struct StudyLock {
    path: PathBuf,
    /// A stale lock of this pid was taken over.
    pub took_over: Option<u32>,
}

fn alive(pid: u32) -> bool {
    if cfg!(target_os = "linux") {
        Path::new(&format!("/proc/{pid}")).exists()
    } else {
        true // no cheap portable check: assume it runs, the message says how to clear it
    }
}

impl StudyLock {
    pub fn take(dir: &Path) -> Result<StudyLock, StudyError> {
        let path = dir.join(LOCK);
        let mut took_over = None;
        for _ in 0..2 {
            match std::fs::OpenOptions::new()
                .write(true)
                .create_new(true)
                .open(&path)
            {
                Ok(mut f) => {
                    writeln!(f, "{}", std::process::id()).map_err(|e| io_error(&path, e))?;
                    return Ok(StudyLock { path, took_over });
                }
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                    let text = std::fs::read_to_string(&path).unwrap_or_default();
                    let pid: Option<u32> = text.trim().parse().ok();
                    match pid {
                        Some(p) if p != std::process::id() && !alive(p) => {
                            std::fs::remove_file(&path).map_err(|e| io_error(&path, e))?;
                            took_over = Some(p);
                        }
                        _ => {
                            return Err(StudyError::Io {
                                path: dir.display().to_string(),
                                why: format!(
                                    "another shearbox study (process {}) is running in this folder; wait for it to end, or if no such process runs, delete {}",
                                    pid.map_or("?".into(), |p| p.to_string()),
                                    path.display()
                                ),
                            });
                        }
                    }
                }
                Err(e) => return Err(io_error(&path, e)),
            }
        }
        Err(io_error(
            &path,
            "the lock was taken again while clearing a stale one",
        ))
    }
}

impl Drop for StudyLock {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.path);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_second_holder_is_refused_and_a_dead_ones_lock_is_taken_over() {
        let dir = std::env::temp_dir().join(format!("shearbox-lock-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let first = StudyLock::take(&dir).unwrap();
        // Our own pid in the file: a live holder (this process), refused.
        let e = StudyLock::take(&dir).err().unwrap().to_string();
        assert!(e.contains("another shearbox study"), "{e}");
        drop(first);
        assert!(!dir.join(LOCK).exists());
        if cfg!(target_os = "linux") {
            // No process has pid u32::MAX - 1 on Linux (pid_max is at most 2^22).
            std::fs::write(dir.join(LOCK), format!("{}\n", u32::MAX - 1)).unwrap();
            let l = StudyLock::take(&dir).unwrap();
            assert_eq!(l.took_over, Some(u32::MAX - 1));
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}
