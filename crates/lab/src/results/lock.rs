//! The writer's lock of a study, sweep or shard directory: an exclusive OS lock (`flock`) on
//! `DIR/.lock`, taken without waiting and released by the OS when the process ends (however
//! it ends), so two writers never append to one journal. The file holds the holder's PID, for
//! the refusal of a second writer.

use std::fs::{File, OpenOptions};
use std::io::{Read, Seek, SeekFrom, Write};
use std::path::Path;

use rustix::fs::{FlockOperation, flock};

use super::common::WriteError;
use super::study::LOCK;

/// Why a directory could not be locked.
#[derive(Debug, thiserror::Error)]
pub enum LockError {
    /// Another process holds the lock.
    #[error(
        "{dir} is being written by another entrobot process (PID {pid}, holding {lock}): wait for it to finish or stop it; nothing was touched"
    )]
    Held {
        /// The directory.
        dir: String,
        /// The lock file.
        lock: String,
        /// The holder's PID as its lock file says (`unknown` if it says nothing).
        pid: String,
    },
    /// The lock file cannot be opened or written.
    #[error(transparent)]
    Write(#[from] WriteError),
}

/// An exclusive lock on `DIR/.lock`, held until dropped (or the process ends).
#[derive(Debug)]
pub struct DirLock {
    _file: File,
}

impl DirLock {
    /// Takes the lock of the existing directory `dir`, or refuses at once if another process
    /// holds it (a lock left by a process that died is free: the OS released it).
    pub fn acquire(dir: &Path) -> Result<DirLock, LockError> {
        Self::acquire_file(dir, &dir.join(LOCK))
    }

    /// Takes the lock on `file` (the lock file of the directory `dir`, for messages).
    pub fn acquire_file(dir: &Path, file: &Path) -> Result<DirLock, LockError> {
        let io = |source| WriteError::Io {
            path: file.display().to_string(),
            source,
        };
        // Opened without truncating: a refused writer leaves the holder's PID in place.
        let mut f = OpenOptions::new()
            .read(true)
            .write(true)
            .create(true)
            .truncate(false)
            .open(file)
            .map_err(io)?;
        match flock(&f, FlockOperation::NonBlockingLockExclusive) {
            Ok(()) => {}
            Err(e) if e == rustix::io::Errno::WOULDBLOCK => {
                let mut text = String::new();
                let _ = f.read_to_string(&mut text);
                let pid = text.trim();
                return Err(LockError::Held {
                    dir: dir.display().to_string(),
                    lock: file.display().to_string(),
                    pid: if pid.is_empty() { "unknown" } else { pid }.to_string(),
                });
            }
            Err(e) => return Err(io(e.into()).into()),
        }
        f.set_len(0)
            .and_then(|()| f.seek(SeekFrom::Start(0)))
            .and_then(|_| writeln!(f, "{}", std::process::id()))
            .and_then(|()| f.flush())
            .map_err(io)?;
        Ok(DirLock { _file: f })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_second_lock_is_refused_with_the_holders_pid_until_the_first_is_dropped() {
        let tmp = tempfile::tempdir().unwrap();
        let first = DirLock::acquire(tmp.path()).unwrap();
        let pid = std::process::id().to_string();
        match DirLock::acquire(tmp.path()) {
            Err(LockError::Held { pid: p, .. }) => assert_eq!(p, pid),
            other => panic!("{other:?}"),
        }
        assert_eq!(
            std::fs::read_to_string(tmp.path().join(LOCK))
                .unwrap()
                .trim(),
            pid
        );
        drop(first);
        DirLock::acquire(tmp.path()).unwrap();
    }
}
