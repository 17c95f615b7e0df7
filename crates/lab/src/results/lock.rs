//! The writer's lock of a study, sweep or shard directory: an exclusive OS lock (`flock`) on
//! `DIR/.lock`, taken without waiting and released by the OS when the process ends (however
//! it ends), so two writers never append to one journal. The file holds the holder's PID, for
//! the refusal of a second writer.

use std::fs::{File, OpenOptions};
use std::io::{Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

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

    /// Takes the lock on `file` (the lock file of the directory `dir`, for messages) and
    /// writes this process's PID into it.
    pub fn acquire_file(dir: &Path, file: &Path) -> Result<DirLock, LockError> {
        let mut lock = Self::lock_file(dir, file, true)?;
        lock.write_pid(file)?;
        Ok(lock)
    }

    /// Opens (with `create`: or creates) `file` and locks it without waiting.
    fn lock_file(dir: &Path, file: &Path, create: bool) -> Result<DirLock, LockError> {
        let io = |source| WriteError::Io {
            path: file.display().to_string(),
            source,
        };
        // Opened without truncating: a refused writer leaves the holder's PID in place.
        let mut f = OpenOptions::new()
            .read(true)
            .write(true)
            .create(create)
            .truncate(false)
            .open(file)
            .map_err(io)?;
        match flock(&f, FlockOperation::NonBlockingLockExclusive) {
            Ok(()) => Ok(DirLock { _file: f }),
            Err(e) if e == rustix::io::Errno::WOULDBLOCK => {
                let mut text = String::new();
                let _ = f.read_to_string(&mut text);
                let pid = text.trim();
                Err(LockError::Held {
                    dir: dir.display().to_string(),
                    lock: file.display().to_string(),
                    pid: if pid.is_empty() { "unknown" } else { pid }.to_string(),
                })
            }
            Err(e) => Err(io(e.into()).into()),
        }
    }

    /// Writes this process's PID into the held lock file (`file`, for messages).
    fn write_pid(&mut self, file: &Path) -> Result<(), WriteError> {
        let f = &mut self._file;
        f.set_len(0)
            .and_then(|()| f.seek(SeekFrom::Start(0)))
            .and_then(|_| writeln!(f, "{}", std::process::id()))
            .and_then(|()| f.flush())
            .map_err(|source| WriteError::Io {
                path: file.display().to_string(),
                source,
            })
    }
}

/// The locks of a directory about to be replaced as a whole ([`lock_existing`]).
#[derive(Debug)]
pub struct ExistingLocks {
    locks: Vec<(PathBuf, DirLock)>,
}

impl ExistingLocks {
    /// How many lock files are held.
    pub fn len(&self) -> usize {
        self.locks.len()
    }

    /// Whether the directory had no lock file.
    pub fn is_empty(&self) -> bool {
        self.locks.is_empty()
    }

    /// Writes this process's PID into every held lock file (once the replacement is decided,
    /// so that a writer refused meanwhile names this process).
    pub fn claim(&mut self) -> Result<(), WriteError> {
        for (file, lock) in &mut self.locks {
            lock.write_pid(file)?;
        }
        Ok(())
    }
}

/// Takes the lock of every writer's lock file in `dir` and in its sub-directories
/// (`DIR/.lock`, `DIR/shard-I-of-N/.lock`) without creating or changing any, before `dir` is
/// replaced as a whole: a directory a live process is writing is refused with its PID (the
/// lock rule wins over `--force`). The locks are held until the returned guard is dropped.
pub fn lock_existing(dir: &Path) -> Result<ExistingLocks, LockError> {
    let mut dirs = vec![dir.to_path_buf()];
    if let Ok(entries) = std::fs::read_dir(dir) {
        let mut subs: Vec<_> = entries
            .flatten()
            .filter(|e| e.file_type().is_ok_and(|t| t.is_dir()))
            .map(|e| e.path())
            .collect();
        subs.sort();
        dirs.extend(subs);
    }
    let mut locks = Vec::new();
    for d in dirs {
        let file = d.join(LOCK);
        if std::fs::symlink_metadata(&file).is_ok_and(|m| m.is_file()) {
            let lock = DirLock::lock_file(&d, &file, false)?;
            locks.push((file, lock));
        }
    }
    Ok(ExistingLocks { locks })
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

    #[test]
    fn locks_of_a_directory_and_its_shards_are_taken_and_none_created() {
        let tmp = tempfile::tempdir().unwrap();
        let shard = tmp.path().join("shard-2-of-3");
        std::fs::create_dir(&shard).unwrap();
        std::fs::create_dir(tmp.path().join("figures")).unwrap();
        assert!(lock_existing(tmp.path()).unwrap().is_empty());
        assert!(!tmp.path().join(LOCK).exists() && !shard.join(LOCK).exists());
        std::fs::write(shard.join(LOCK), "4999997\n").unwrap();
        // Probing changes nothing; claiming writes this PID.
        let mut locks = lock_existing(tmp.path()).unwrap();
        assert_eq!(locks.len(), 1);
        assert_eq!(
            std::fs::read_to_string(shard.join(LOCK)).unwrap(),
            "4999997\n"
        );
        locks.claim().unwrap();
        assert_eq!(
            std::fs::read_to_string(shard.join(LOCK)).unwrap().trim(),
            std::process::id().to_string()
        );
        drop(locks);
        let held = DirLock::acquire(&shard).unwrap();
        match lock_existing(tmp.path()) {
            Err(LockError::Held { dir, .. }) => assert_eq!(dir, shard.display().to_string()),
            other => panic!("{other:?}"),
        }
        drop(held);
        assert_eq!(lock_existing(tmp.path()).unwrap().len(), 1);
    }
}
