//! Atomic file writes: write `NAME.tmp-PID` beside the target, flush it to disk and rename it
//! over the target. A run interrupted at any moment leaves either the old file or the new one,
//! never half of one; the temporary files of writes in progress are registered, so that a run
//! stopped at once by a second interrupt removes them ([`abandon_pending_writes`]). The
//! directories they go in are made by [`create_dir`].

use crate::StateError;
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard};

/// Temporary files being written now.
static PENDING: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn pending() -> MutexGuard<'static, Vec<PathBuf>> {
    PENDING
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Remove the temporary file of every write in progress and keep the registry locked, so no
/// new one starts; called on the way out of the process (it never returns the lock).
pub(crate) fn abandon_pending_writes() {
    let guard = pending();
    for tmp in guard.iter() {
        let _ = fs::remove_file(tmp);
    }
    std::mem::forget(guard);
}

/// Create the directory `dir` and its parents (nothing to do when it exists); the error
/// names the directory.
pub fn create_dir(dir: &Path) -> Result<(), StateError> {
    fs::create_dir_all(dir).map_err(|source| StateError::Io {
        path: dir.to_path_buf(),
        action: "create the directory",
        source,
    })
}

/// Write `bytes` to `path` atomically, creating the parent directory if it is missing.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), StateError> {
    let io = |action: &'static str, p: &Path| {
        let p = p.to_path_buf();
        move |source| StateError::Io {
            path: p,
            action,
            source,
        }
    };
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        create_dir(dir)?;
    }
    let tmp = temporary_name(path);
    let file = {
        // Registered and created under the lock: the exit path sees every file it must remove.
        let mut list = pending();
        list.push(tmp.clone());
        fs::File::create(&tmp).map_err(io("create", &tmp))
    };
    let result = file.and_then(|mut f| {
        f.write_all(bytes).map_err(io("write", &tmp))?;
        f.sync_all().map_err(io("flush", &tmp))?;
        fs::rename(&tmp, path).map_err(io("rename into place", path))
    });
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    pending().retain(|p| p != &tmp);
    result
}

fn temporary_name(path: &Path) -> PathBuf {
    let mut name = path.file_name().unwrap_or_default().to_os_string();
    name.push(format!(".tmp-{}", std::process::id()));
    path.with_file_name(name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_creates_directories_and_leaves_no_temporary() {
        let dir = std::env::temp_dir().join(format!("roadgrip-atomic-{}", std::process::id()));
        let target = dir.join("sub").join("x.txt");
        write_atomic(&target, b"one").unwrap();
        write_atomic(&target, b"two").unwrap();
        assert_eq!(fs::read(&target).unwrap(), b"two");
        let names: Vec<_> = fs::read_dir(target.parent().unwrap())
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names.len(), 1, "temporary file left behind: {names:?}");
        fs::remove_dir_all(dir).unwrap();
    }
}
