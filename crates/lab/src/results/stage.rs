//! The directory transaction: every result is written into a hidden staging directory beside
//! its target (on the same filesystem), each file and directory fsynced, and renamed into place
//! as the last step, so a reader never sees a mix of old and new files, and a failure, a signal
//! or a full disk leaves the target as it was.
//!
//! Two shapes:
//! - [`Transaction::whole`]: the result *is* a directory (`reproduce --out DIR`, the derived
//!   files of `merge --out DIR`…). Staged in `PARENT/.NAME.entrobot-staging-PID-K`; committed
//!   by renaming it to `DIR`. When `DIR` holds an earlier result that may be replaced, it is
//!   first moved aside to `PARENT/.NAME.entrobot-old-PID-K` and deleted only once the new
//!   directory is in place.
//! - [`Transaction::into_dir`]: files added to an existing directory (`report DIR`,
//!   `replay DIR`, a study's derived files beside its journal). Staged in
//!   `DIR/.entrobot-staging-PID-K`; committed by renaming each file into `DIR` — every byte is
//!   written and synced before the first rename, and the renames are metadata operations of
//!   microseconds.
//!
//! A transaction dropped before [`Transaction::commit`] removes its staging directory. A
//! staging directory left by a process that was killed (its PID is no longer alive) is removed
//! by the next transaction on the same target; an earlier result that was moved aside and not
//! yet replaced is moved back. [`remove_active_staging`] removes every staging directory of the
//! process, for a signal handler that is about to exit.

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicU64, Ordering};

use serde::Serialize;

use super::common::WriteError;

/// Staging directories of this process not yet committed or removed: a signal handler removes
/// them ([`remove_active_staging`]); a commit holds the lock while it renames, so a signal
/// never interrupts a commit half-way.
static ACTIVE: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// Distinguishes the staging directories of one process.
static SERIAL: AtomicU64 = AtomicU64::new(0);

/// The marker of a staging directory's name.
const STAGING: &str = "entrobot-staging-";
/// The marker of an earlier result moved aside.
const OLD: &str = "entrobot-old-";

/// Removes every staging directory this process has not committed (for a handler of SIGINT
/// or SIGTERM, just before it exits). Waits for a commit in progress to finish.
pub fn remove_active_staging() {
    let mut active = ACTIVE.lock().unwrap_or_else(|e| e.into_inner());
    for dir in active.drain(..) {
        let _ = std::fs::remove_dir_all(&dir);
    }
    // Keep the lock until the process exits: no transaction may start a commit after this.
    std::mem::forget(active);
}

fn io(path: &Path) -> impl Fn(std::io::Error) -> WriteError + use<> {
    let path = path.display().to_string();
    move |source| WriteError::Io {
        path: path.clone(),
        source,
    }
}

/// Whether the process `pid` is alive (so its staging directory is in use).
fn alive(pid: u32) -> bool {
    if pid == std::process::id() {
        return true;
    }
    match i32::try_from(pid)
        .ok()
        .and_then(rustix::process::Pid::from_raw)
    {
        Some(p) => match rustix::process::test_kill_process(p) {
            Ok(()) => true,
            // EPERM: it exists but belongs to someone else.
            Err(e) => e == rustix::io::Errno::PERM,
        },
        None => false,
    }
}

/// The PID in a leftover's name `…PID-K`, if it is one of `prefix`.
fn leftover_pid(name: &str, prefix: &str) -> Option<u32> {
    let rest = name.strip_prefix(prefix)?;
    rest.split('-').next()?.parse().ok()
}

/// Syncs a directory's entries to disk.
fn sync_dir(dir: &Path) -> Result<(), WriteError> {
    File::open(dir).and_then(|f| f.sync_all()).map_err(io(dir))
}

/// Creates a fresh staging directory `parent/{prefix}{STAGING}PID-K` (following the umask).
fn create_staging(parent: &Path, prefix: &str) -> Result<PathBuf, WriteError> {
    let pid = std::process::id();
    loop {
        let k = SERIAL.fetch_add(1, Ordering::Relaxed);
        let dir = parent.join(format!("{prefix}{STAGING}{pid}-{k}"));
        match std::fs::create_dir(&dir) {
            Ok(()) => return Ok(dir),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
            Err(e) => return Err(io(&dir)(e)),
        }
    }
}

/// Removes the staging directories named `{prefix}{STAGING}…` in `parent` whose process is
/// dead; with `target`, moves a dead process's `{prefix}{OLD}…` back to `target` when the
/// target is missing (the old result was moved aside and never replaced), else removes it.
fn clean_leftovers(parent: &Path, prefix: &str, target: Option<&Path>) {
    let Ok(entries) = std::fs::read_dir(parent) else {
        return;
    };
    let staging = format!("{prefix}{STAGING}");
    let old = format!("{prefix}{OLD}");
    for e in entries.flatten() {
        let name = e.file_name();
        let Some(name) = name.to_str() else { continue };
        if let Some(pid) = leftover_pid(name, &staging) {
            if !alive(pid) {
                let _ = std::fs::remove_dir_all(e.path());
            }
        } else if let Some(pid) = leftover_pid(name, &old)
            && let Some(target) = target
            && !alive(pid)
        {
            if target.exists() {
                let _ = std::fs::remove_dir_all(e.path());
            } else {
                let _ = std::fs::rename(e.path(), target);
            }
        }
    }
}

/// The parent of `target` and the prefix `.NAME.` of its staging and moved-aside names.
fn beside(target: &Path) -> Result<(PathBuf, String), WriteError> {
    let name = target
        .file_name()
        .and_then(|n| n.to_str())
        .filter(|n| *n != "." && *n != "..")
        .map(|n| format!(".{n}."))
        .ok_or_else(|| WriteError::NotADirectory {
            path: target.display().to_string(),
        })?;
    let parent = match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    Ok((parent, name))
}

/// Cleans what dead processes left beside `target`: their staging directories are removed,
/// and an earlier result they moved aside is moved back when `target` is missing (else
/// removed). For a writer that creates `target` itself (a study's journal) instead of
/// through a [`Transaction`], which does this on its own.
pub fn clean_beside(target: &Path) {
    if let Ok((parent, name)) = beside(target) {
        clean_leftovers(&parent, &name, Some(target));
    }
}

/// Runs `f` with signals held off: [`remove_active_staging`] (a signal handler about to exit)
/// waits until `f` returns — for a short step that must not be cut half-way, such as creating
/// a study's directory, lock and first records line. `f` must not stage files (a
/// [`Transaction`] takes the same lock, and would wait for it forever).
pub fn uninterrupted<T>(f: impl FnOnce() -> T) -> T {
    let active = ACTIVE.lock().unwrap_or_else(|e| e.into_inner());
    let made = f();
    drop(active);
    made
}

/// Replaces the existing directory `target` (an earlier result the caller has checked, and
/// whose locks it holds) by the one `make` creates at the same path: `target` is first moved
/// aside (to `PARENT/.NAME.entrobot-old-PID-K`), then `make` runs; once it has succeeded the
/// old directory is deleted, and if it fails the old one is moved back, so a failure leaves
/// the old result intact. A signal ([`remove_active_staging`]) waits for the whole swap; a
/// process killed during it leaves the old directory aside, where the next writer of
/// `target` restores or removes it ([`clean_beside`]). `make` must not stage files through a
/// [`Transaction`], which takes the same lock.
pub fn replace_dir<T, E: From<WriteError>>(
    target: &Path,
    make: impl FnOnce() -> Result<T, E>,
) -> Result<T, E> {
    let (parent, name) = beside(target)?;
    let active = ACTIVE.lock().unwrap_or_else(|e| e.into_inner());
    let pid = std::process::id();
    let aside = loop {
        let k = SERIAL.fetch_add(1, Ordering::Relaxed);
        let aside = parent.join(format!("{name}{OLD}{pid}-{k}"));
        if !aside.exists() {
            break aside;
        }
    };
    std::fs::rename(target, &aside).map_err(io(target))?;
    match make() {
        Ok(made) => {
            sync_dir(&parent)?;
            std::fs::remove_dir_all(&aside).map_err(io(&aside))?;
            drop(active);
            Ok(made)
        }
        Err(e) => {
            if target.exists() {
                let _ = std::fs::remove_dir_all(target);
            }
            let _ = std::fs::rename(&aside, target);
            drop(active);
            Err(e)
        }
    }
}

enum Shape {
    /// The staging directory becomes the target; `replace` allows an existing target to be
    /// moved aside.
    Whole { replace: bool },
    /// Each staged file is renamed into the target directory.
    Into,
}

/// A set of files written together: staged, then renamed into place by
/// [`Transaction::commit`], or removed when dropped uncommitted.
pub struct Transaction {
    target: PathBuf,
    staging: PathBuf,
    shape: Shape,
    /// Staged files, relative to the staging directory, in staging order.
    files: Vec<PathBuf>,
    /// Sub-directories created in the staging directory.
    dirs: Vec<PathBuf>,
    committed: bool,
}

impl Transaction {
    /// A transaction whose result is the whole directory `target`. `replace`: whether an
    /// existing non-empty `target` (an earlier result the caller has checked) may be replaced;
    /// without it, committing over one fails and leaves it untouched. An empty `target` is
    /// always replaced.
    pub fn whole(target: &Path, replace: bool) -> Result<Transaction, WriteError> {
        if target.exists() && !target.is_dir() {
            return Err(WriteError::NotADirectory {
                path: target.display().to_string(),
            });
        }
        let (parent, name) = beside(target)?;
        std::fs::create_dir_all(&parent).map_err(io(&parent))?;
        clean_leftovers(&parent, &name, Some(target));
        Self::start(target, &parent, &name, Shape::Whole { replace })
    }

    /// A transaction adding files to the existing directory `target` (replacing same-named
    /// files there, as one set).
    pub fn into_dir(target: &Path) -> Result<Transaction, WriteError> {
        if !target.is_dir() {
            return Err(WriteError::NotADirectory {
                path: target.display().to_string(),
            });
        }
        clean_leftovers(target, ".", None);
        Self::start(target, target, ".", Shape::Into)
    }

    /// Creates the staging directory in `parent` and registers it for
    /// [`remove_active_staging`] under one hold of the lock, so that a signal never finds a
    /// staging directory created but not yet registered (and so never leaves one).
    fn start(
        target: &Path,
        parent: &Path,
        prefix: &str,
        shape: Shape,
    ) -> Result<Transaction, WriteError> {
        let mut active = ACTIVE.lock().unwrap_or_else(|e| e.into_inner());
        let staging = create_staging(parent, prefix)?;
        active.push(staging.clone());
        drop(active);
        Ok(Transaction {
            target: target.to_path_buf(),
            staging,
            shape,
            files: Vec::new(),
            dirs: Vec::new(),
            committed: false,
        })
    }

    /// The staging directory: what is staged so far can be read back from it (the report
    /// reads the CSVs staged by `reproduce`).
    pub fn path(&self) -> &Path {
        &self.staging
    }

    /// The directory the files go to.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// Creates `rel`'s file in the staging directory (and its parent directories), holding
    /// the lock: [`remove_active_staging`] never walks a staging directory while an entry is
    /// being created in it, and once it has run no entry is created (its lock is never
    /// released), so a signal leaves no staging directory behind.
    fn create(&mut self, rel: &Path) -> Result<File, WriteError> {
        let active = ACTIVE.lock().unwrap_or_else(|e| e.into_inner());
        let path = self.staging.join(rel);
        if let Some(parent) = rel.parent().filter(|p| !p.as_os_str().is_empty())
            && !self.dirs.iter().any(|d| d == parent)
        {
            let dir = self.staging.join(parent);
            std::fs::create_dir_all(&dir).map_err(io(&self.target.join(parent)))?;
            self.dirs.push(parent.to_path_buf());
        }
        let f = File::create(&path).map_err(io(&self.target.join(rel)))?;
        drop(active);
        self.files.push(rel.to_path_buf());
        Ok(f)
    }

    /// Stages `bytes` as `rel` (a path relative to the target, such as `figures/x.svg`).
    pub fn bytes(&mut self, rel: impl AsRef<Path>, bytes: &[u8]) -> Result<(), WriteError> {
        let rel = rel.as_ref();
        let mut f = self.create(rel)?;
        f.write_all(bytes).map_err(io(&self.target.join(rel)))
    }

    /// Stages `rel` as a file the caller writes in a stream (for files too large to build in
    /// memory). Flush any buffer over it before committing.
    pub fn stream(&mut self, rel: impl AsRef<Path>) -> Result<File, WriteError> {
        self.create(rel.as_ref())
    }

    /// Stages a CSV file built by `fill`.
    pub fn csv(
        &mut self,
        rel: impl AsRef<Path>,
        fill: impl FnOnce(&mut csv::Writer<&mut Vec<u8>>) -> csv::Result<()>,
    ) -> Result<(), WriteError> {
        let rel = rel.as_ref();
        let mut buf = Vec::new();
        let err = |source| WriteError::Csv {
            path: self.target.join(rel).display().to_string(),
            source,
        };
        {
            let mut w = csv::Writer::from_writer(&mut buf);
            fill(&mut w).map_err(err)?;
            w.flush().map_err(|e| err(e.into()))?;
        }
        self.bytes(rel, &buf)
    }

    /// Stages `value` as pretty JSON with a final newline.
    pub fn json(
        &mut self,
        rel: impl AsRef<Path>,
        value: &impl Serialize,
    ) -> Result<(), WriteError> {
        let mut s = serde_json::to_string_pretty(value).map_err(|e| WriteError::Json {
            path: self.target.join(rel.as_ref()).display().to_string(),
            message: e.to_string(),
        })?;
        s.push('\n');
        self.bytes(rel, s.as_bytes())
    }

    /// Syncs every staged file and directory, then renames the set into place.
    pub fn commit(mut self) -> Result<(), WriteError> {
        for rel in &self.files {
            File::open(self.staging.join(rel))
                .and_then(|f| f.sync_all())
                .map_err(io(&self.target.join(rel)))?;
        }
        for d in &self.dirs {
            sync_dir(&self.staging.join(d))?;
        }
        sync_dir(&self.staging)?;
        // From here on, a signal waits for the renames to finish.
        let mut active = ACTIVE.lock().unwrap_or_else(|e| e.into_inner());
        let result = self.rename_into_place();
        active.retain(|d| *d != self.staging);
        drop(active);
        if result.is_ok() {
            self.committed = true;
        }
        result
    }

    fn rename_into_place(&self) -> Result<(), WriteError> {
        match self.shape {
            Shape::Whole { replace } => {
                let parent = self.staging.parent().expect("staged beside the target");
                let aside = if is_nonempty_dir(&self.target) {
                    if !replace {
                        return Err(WriteError::NotEmpty {
                            path: self.target.display().to_string(),
                        });
                    }
                    let name = self
                        .staging
                        .file_name()
                        .and_then(|n| n.to_str())
                        .expect("a staging name")
                        .replace(STAGING, OLD);
                    let aside = parent.join(name);
                    std::fs::rename(&self.target, &aside).map_err(io(&self.target))?;
                    Some(aside)
                } else {
                    None
                };
                if let Err(e) = std::fs::rename(&self.staging, &self.target) {
                    if let Some(a) = &aside {
                        let _ = std::fs::rename(a, &self.target);
                    }
                    return Err(io(&self.target)(e));
                }
                sync_dir(parent)?;
                if let Some(a) = aside {
                    std::fs::remove_dir_all(&a).map_err(io(&a))?;
                }
                Ok(())
            }
            Shape::Into => {
                for d in &self.dirs {
                    let dir = self.target.join(d);
                    std::fs::create_dir_all(&dir).map_err(io(&dir))?;
                }
                for rel in &self.files {
                    let to = self.target.join(rel);
                    std::fs::rename(self.staging.join(rel), &to).map_err(io(&to))?;
                }
                for d in &self.dirs {
                    sync_dir(&self.target.join(d))?;
                }
                sync_dir(&self.target)?;
                // Only now-empty directories are left.
                std::fs::remove_dir_all(&self.staging).map_err(io(&self.staging))
            }
        }
    }
}

fn is_nonempty_dir(p: &Path) -> bool {
    std::fs::read_dir(p).is_ok_and(|mut d| d.next().is_some())
}

impl Drop for Transaction {
    fn drop(&mut self) {
        if self.committed {
            return;
        }
        let mut active = ACTIVE.lock().unwrap_or_else(|e| e.into_inner());
        let _ = std::fs::remove_dir_all(&self.staging);
        active.retain(|d| *d != self.staging);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn listing(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn a_whole_directory_appears_at_commit_and_not_before() {
        let tmp = tempfile::tempdir().unwrap();
        let out = tmp.path().join("out");
        let mut t = Transaction::whole(&out, false).unwrap();
        t.bytes("a.csv", b"x\n").unwrap();
        t.bytes("figures/f.svg", b"<svg/>").unwrap();
        assert!(!out.exists());
        t.commit().unwrap();
        assert_eq!(listing(&out), ["a.csv", "figures"]);
        assert_eq!(listing(tmp.path()), ["out"]);
        assert_eq!(std::fs::read(out.join("figures/f.svg")).unwrap(), b"<svg/>");
    }

    #[test]
    fn a_dropped_transaction_leaves_nothing() {
        let tmp = tempfile::tempdir().unwrap();
        let out = tmp.path().join("out");
        let mut t = Transaction::whole(&out, false).unwrap();
        t.bytes("a.csv", b"x\n").unwrap();
        drop(t);
        assert!(listing(tmp.path()).is_empty());
        std::fs::create_dir(&out).unwrap();
        std::fs::write(out.join("keep"), b"k").unwrap();
        let mut t = Transaction::into_dir(&out).unwrap();
        t.bytes("keep", b"new").unwrap();
        drop(t);
        assert_eq!(listing(&out), ["keep"]);
        assert_eq!(std::fs::read(out.join("keep")).unwrap(), b"k");
    }

    #[test]
    fn replacing_moves_the_old_result_aside_until_the_new_is_in_place() {
        let tmp = tempfile::tempdir().unwrap();
        let out = tmp.path().join("out");
        std::fs::create_dir(&out).unwrap();
        std::fs::write(out.join("old.csv"), b"old").unwrap();
        let mut t = Transaction::whole(&out, false).unwrap();
        t.bytes("new.csv", b"new").unwrap();
        assert!(matches!(t.commit(), Err(WriteError::NotEmpty { .. })));
        assert_eq!(listing(&out), ["old.csv"]);
        let mut t = Transaction::whole(&out, true).unwrap();
        t.bytes("new.csv", b"new").unwrap();
        t.commit().unwrap();
        assert_eq!(listing(&out), ["new.csv"]);
        assert_eq!(listing(tmp.path()), ["out"]);
    }

    #[test]
    fn leftovers_of_dead_processes_are_cleaned_and_an_old_result_restored() {
        let tmp = tempfile::tempdir().unwrap();
        // PIDs above the kernel's maximum (2^22) are never alive.
        let dead = 4_999_999;
        std::fs::create_dir(tmp.path().join(format!(".out.{STAGING}{dead}-0"))).unwrap();
        let old = tmp.path().join(format!(".out.{OLD}{dead}-0"));
        std::fs::create_dir(&old).unwrap();
        std::fs::write(old.join("old.csv"), b"old").unwrap();
        let out = tmp.path().join("out");
        let t = Transaction::whole(&out, false).unwrap();
        drop(t);
        assert_eq!(listing(tmp.path()), ["out"]);
        assert_eq!(listing(&out), ["old.csv"]);
        std::fs::create_dir(out.join(format!(".{STAGING}{dead}-3"))).unwrap();
        let mut t = Transaction::into_dir(&out).unwrap();
        t.bytes("r.html", b"r").unwrap();
        t.commit().unwrap();
        assert_eq!(listing(&out), ["old.csv", "r.html"]);
    }

    #[test]
    fn replace_dir_deletes_the_old_directory_only_once_the_new_one_is_made() {
        let tmp = tempfile::tempdir().unwrap();
        let out = tmp.path().join("out");
        std::fs::create_dir(&out).unwrap();
        std::fs::write(out.join("old.csv"), b"old").unwrap();
        // A failure half-way (the new directory begun): the old one is back, nothing else.
        let failed: Result<(), WriteError> = replace_dir(&out, || {
            assert!(!out.exists());
            std::fs::create_dir(&out).unwrap();
            std::fs::write(out.join("new.csv"), b"new").unwrap();
            Err(WriteError::NotEmpty {
                path: "made up".into(),
            })
        });
        assert!(failed.is_err());
        assert_eq!(listing(tmp.path()), ["out"]);
        assert_eq!(listing(&out), ["old.csv"]);
        replace_dir(&out, || {
            std::fs::create_dir(&out).unwrap();
            std::fs::write(out.join("new.csv"), b"new").map_err(io(&out))
        })
        .unwrap();
        assert_eq!(listing(tmp.path()), ["out"]);
        assert_eq!(listing(&out), ["new.csv"]);
        // Killed during a swap: the next writer restores the old directory.
        let dead = 4_999_998;
        std::fs::rename(&out, tmp.path().join(format!(".out.{OLD}{dead}-1"))).unwrap();
        clean_beside(&out);
        assert_eq!(listing(tmp.path()), ["out"]);
        assert_eq!(listing(&out), ["new.csv"]);
    }
}
