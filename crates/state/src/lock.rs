//! One run per output directory: a stage takes the lock `DIR/.roadgrip.lock` before it writes
//! there, so two runs into one `--out` cannot mix their files. The lock file is created with
//! `O_CREAT | O_EXCL` (only one process can create it), holds the owner's process id and
//! program, and is removed when the [`OutputLock`] is dropped (or by the interrupt handler when
//! a second interrupt ends the process). A lock whose process no longer runs is stale: it is
//! taken over with a note on stderr. A directory the lock created and the run left empty (a
//! run refused on its inputs) is removed with the lock.

use crate::atomic::create_dir;
use crate::StateError;
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Name of the lock file inside the output directory.
pub const LOCK_FILE: &str = ".roadgrip.lock";

/// Lock files this process holds.
static HELD: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// The lock of one output directory, held until dropped.
#[derive(Debug)]
pub struct OutputLock {
    path: PathBuf,
    /// The directory, when the lock created it.
    created: Option<PathBuf>,
}

impl OutputLock {
    /// Lock `dir` (created if missing) for `program`. Refused, naming the process that holds it,
    /// when another run is writing there.
    pub fn acquire(dir: &Path, program: &str) -> Result<Self, StateError> {
        let created = (!dir.exists()).then(|| dir.to_path_buf());
        create_dir(dir)?;
        let path = dir.join(LOCK_FILE);
        for _ in 0..2 {
            match fs::OpenOptions::new()
                .write(true)
                .create_new(true)
                .open(&path)
            {
                Ok(mut f) => {
                    let held = OutputLock {
                        path: path.clone(),
                        created: created.clone(),
                    };
                    lock_registry().push(path.clone());
                    writeln!(f, "{} {program}", std::process::id()).map_err(|source| {
                        StateError::Io {
                            path: path.clone(),
                            action: "write",
                            source,
                        }
                    })?;
                    return Ok(held);
                }
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                    let text = fs::read_to_string(&path).unwrap_or_default();
                    let owner = text.split_whitespace().next().and_then(|p| p.parse().ok());
                    match owner {
                        Some(pid) if process_alive(pid) => {
                            return Err(StateError::Locked {
                                dir: dir.to_path_buf(),
                                holder: text.trim().to_string(),
                                lock: path,
                            })
                        }
                        _ => {
                            eprintln!(
                                "note: {} was left by a run that no longer runs ({}); taking it over",
                                path.display(),
                                if text.trim().is_empty() { "empty" } else { text.trim() }
                            );
                            let _ = fs::remove_file(&path);
                        }
                    }
                }
                Err(source) => {
                    return Err(StateError::Io {
                        path,
                        action: "create the lock file",
                        source,
                    })
                }
            }
        }
        Err(StateError::Locked {
            dir: dir.to_path_buf(),
            holder: "another run that took it over at the same moment".into(),
            lock: path,
        })
    }
}

impl Drop for OutputLock {
    fn drop(&mut self) {
        let _ = fs::remove_file(&self.path);
        lock_registry().retain(|p| p != &self.path);
        if let Some(dir) = &self.created {
            // Fails, as it should, when the run wrote anything there.
            let _ = fs::remove_dir(dir);
        }
    }
}

fn lock_registry() -> std::sync::MutexGuard<'static, Vec<PathBuf>> {
    HELD.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Remove every lock file this process holds (on the way out after a second interrupt).
pub(crate) fn release_all() {
    for p in lock_registry().drain(..) {
        let _ = fs::remove_file(p);
    }
}

/// Whether a process of that id runs on this machine (Linux: `/proc/PID` exists; elsewhere a
/// lock is never taken for stale).
fn process_alive(pid: u32) -> bool {
    if cfg!(target_os = "linux") {
        Path::new("/proc").join(pid.to_string()).exists()
    } else {
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("roadgrip-lock-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&d);
        d
    }

    #[test]
    fn test_second_run_into_a_locked_directory_is_refused_naming_the_holder() {
        let d = dir("busy");
        let first = OutputLock::acquire(&d, "pave-surface").unwrap();
        let text = fs::read_to_string(d.join(LOCK_FILE)).unwrap();
        assert_eq!(text.trim(), format!("{} pave-surface", std::process::id()));
        let e = OutputLock::acquire(&d, "tire-heat")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains(&std::process::id().to_string()) && e.contains("pave-surface"),
            "{e}"
        );
        drop(first);
        assert!(
            !d.join(LOCK_FILE).exists(),
            "the lock is removed at the end"
        );
        let again = OutputLock::acquire(&d, "tire-heat");
        assert!(again.is_ok());
        drop(again);
        assert!(!d.exists(), "the empty directory the lock made is removed");
    }

    #[test]
    fn test_stale_lock_of_a_dead_process_is_taken_over() {
        let d = dir("stale");
        fs::create_dir_all(&d).unwrap();
        // Process ids are below 2^22 on Linux: this one cannot run.
        fs::write(d.join(LOCK_FILE), "4999999 pave-surface\n").unwrap();
        let lock = OutputLock::acquire(&d, "tire-heat").unwrap();
        let text = fs::read_to_string(d.join(LOCK_FILE)).unwrap();
        assert!(text.contains("tire-heat"), "{text}");
        drop(lock);
        fs::remove_dir_all(d).unwrap();
    }
}
