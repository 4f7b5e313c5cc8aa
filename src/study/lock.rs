//! One process per output folder, and one per run. Two processes on one study folder
//! would both run every pending run, write the same files and build the same specimens;
//! the second is refused instead, with the process that holds the folder. The parts of a
//! study on a cluster (`--shard`, docs/studies/cluster.md) share a folder, so each run is
//! held on its own too (`runs/<run>/run.lock`) by whoever runs it.
//!
//! A lock names its process and host. A lock of a process of this host that no longer
//! exists (kill -9, a power cut) is taken over; one of another host (a node of the
//! cluster sharing the folder) cannot be checked from here and holds until it is deleted.

use std::io::Write as _;
use std::path::{Path, PathBuf};

use super::{StudyError, io_error};

pub const LOCK: &str = "study.lock";
/// In a run's folder while a process runs it.
pub const RUN_LOCK: &str = "run.lock";

/// Held while the study (or the run) runs; the file goes when it is dropped.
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

/// This machine's name, to tell a lock of this host from one of another node; empty
/// when unknown (then every lock is judged as this host's, as before hosts were written).
fn host() -> String {
    std::fs::read_to_string("/proc/sys/kernel/hostname")
        .ok()
        .or_else(|| std::env::var("HOSTNAME").ok())
        .or_else(|| std::env::var("COMPUTERNAME").ok())
        .map(|h| h.trim().to_string())
        .unwrap_or_default()
}

/// The holder in a lock file: `pid host`, or `pid` alone as written before hosts were.
fn holder(text: &str) -> (Option<u32>, String) {
    let mut words = text.split_whitespace();
    let pid = words.next().and_then(|p| p.parse().ok());
    (pid, words.next().unwrap_or_default().to_string())
}

impl StudyLock {
    /// The study folder `dir`, for the whole study, its report or a merge into it.
    pub fn take(dir: &Path) -> Result<StudyLock, StudyError> {
        take(&dir.join(LOCK), dir, "is running in this folder")
    }

    /// One run's folder, for the time its run runs (created if missing).
    pub fn take_run(run_dir: &Path) -> Result<StudyLock, StudyError> {
        std::fs::create_dir_all(run_dir).map_err(|e| io_error(run_dir, e))?;
        take(&run_dir.join(RUN_LOCK), run_dir, "is running this run")
    }
}

fn take(path: &Path, dir: &Path, doing: &str) -> Result<StudyLock, StudyError> {
    let (me, here) = (std::process::id(), host());
    let mut took_over = None;
    for _ in 0..2 {
        match std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(path)
        {
            Ok(mut f) => {
                writeln!(f, "{me} {here}").map_err(|e| io_error(path, e))?;
                return Ok(StudyLock {
                    path: path.to_path_buf(),
                    took_over,
                });
            }
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                let text = std::fs::read_to_string(path).unwrap_or_default();
                let (pid, theirs) = holder(&text);
                let this_host = theirs.is_empty() || here.is_empty() || theirs == here;
                match pid {
                    Some(p) if this_host && p != me && !alive(p) => {
                        std::fs::remove_file(path).map_err(|e| io_error(path, e))?;
                        took_over = Some(p);
                    }
                    _ => {
                        let on = if theirs.is_empty() {
                            String::new()
                        } else {
                            format!(" on {theirs}")
                        };
                        return Err(StudyError::Io {
                            path: dir.display().to_string(),
                            why: format!(
                                "another shearbox study (process {}{on}) {doing}; wait for it to end, or if no such process runs, delete {}",
                                pid.map_or("?".into(), |p| p.to_string()),
                                path.display()
                            ),
                        });
                    }
                }
            }
            Err(e) => return Err(io_error(path, e)),
        }
    }
    Err(io_error(
        path,
        "the lock was taken again while clearing a stale one",
    ))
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
            // No process has pid u32::MAX - 1 on Linux (pid_max is at most 2^22); a lock
            // without a host is one written before hosts were, judged as this host's.
            std::fs::write(dir.join(LOCK), format!("{}\n", u32::MAX - 1)).unwrap();
            let l = StudyLock::take(&dir).unwrap();
            assert_eq!(l.took_over, Some(u32::MAX - 1));
        }
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_run_lock_of_another_host_holds_and_names_the_host() {
        let dir = std::env::temp_dir().join(format!("shearbox-runlock-{}", std::process::id()));
        let run = dir.join("runs/r");
        let held = StudyLock::take_run(&run).unwrap();
        assert!(StudyLock::take_run(&run).is_err());
        drop(held);
        if !host().is_empty() {
            // A dead pid, but of a node whose processes cannot be seen from here.
            let other = format!("{} not-{}\n", u32::MAX - 1, host());
            std::fs::write(run.join(RUN_LOCK), other).unwrap();
            let e = StudyLock::take_run(&run).err().unwrap().to_string();
            assert!(e.contains(&format!("on not-{}", host())), "{e}");
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}
