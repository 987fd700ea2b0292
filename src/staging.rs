//! Output directories: written whole or not at all, replaced only when srocket wrote them.
//!
//! A run writes into a hidden sibling `.NAME.partial-PID` of its output directory `NAME`, which
//! replaces `NAME` as a whole on [`Staging::commit`]. The rules (issue 12):
//!
//! - **Only srocket's own directories are replaced.** Every directory srocket commits carries the
//!   marker file [`MARKER`] (srocket's version and the command that wrote it). An existing target
//!   that is a non-empty directory without the marker, a symbolic link or anything but a
//!   directory is refused ([`OutputDirError`], bad input) and left untouched; an empty
//!   directory may be used.
//! - **The swap is atomic.** On Linux (and macOS) the staged and the old directory are exchanged
//!   in one `renameat2(RENAME_EXCHANGE)` (`rename_swap`); where the file system cannot exchange,
//!   the old directory is renamed aside to `.NAME.old-PID` and the new one in, the old one put
//!   back if the second rename fails, and restored on the next start if the process died
//!   between the two.
//! - **One writer per directory.** An advisory lock (`flock` through std's `File::try_lock`) on
//!   `.NAME.lock` beside the directory is held from [`Staging::begin`] to the end; a second run
//!   into the same directory stops at once with [`OutputDirError::Busy`] (exit 2) rather than
//!   waiting behind a search of unknown length.
//! - **Leftovers of dead processes are cleaned.** Staging (`.NAME.partial-PID`) and set-aside
//!   (`.NAME.old-PID`) directories whose process no longer runs are removed on the next run into
//!   `NAME`, only when they carry the marker or are empty, never anything else.
//!
//! Every file inside is written through `output::atomic` (data forced to disk before its
//! rename); the staging directory and the parent are forced to disk around the commit.

use std::fs::File;
use std::path::{Path, PathBuf};

use anyhow::{Context as _, Result};

/// Name of the marker file in every directory srocket commits.
pub const MARKER: &str = ".srocket-output";

/// An output directory srocket will not write into.
#[derive(Debug, thiserror::Error)]
pub enum OutputDirError {
    /// A non-empty directory without srocket's marker.
    #[error(
        "output directory {0} exists and was not written by srocket; choose another --output or remove it"
    )]
    Foreign(PathBuf),
    /// Something other than a directory.
    #[error("output directory {0} exists and is not a directory; choose another path")]
    NotADirectory(PathBuf),
    /// A symbolic link (never followed, never replaced).
    #[error(
        "output directory {0} is a symbolic link; give the directory it points to, or another path"
    )]
    Symlink(PathBuf),
    /// A path without a final name (`/`, `..`).
    #[error("output directory {0} has no name; give a directory path such as out/run")]
    Unnamed(PathBuf),
    /// Another process holds the directory's lock.
    #[error(
        "another srocket is writing into {dir} (it holds the lock {lock}); wait for it to finish or choose another --output"
    )]
    Busy {
        /// The output directory.
        dir: PathBuf,
        /// The lock file.
        lock: PathBuf,
    },
}

/// An output directory that appears complete or not at all (module docs). Dropped without a
/// commit, the staging directory is removed and the old directory is untouched.
#[derive(Debug)]
pub struct Staging {
    final_dir: PathBuf,
    tmp_dir: PathBuf,
    committed: bool,
    _lock: DirLock,
}

impl Staging {
    /// Takes the lock of `final_dir`, cleans up after dead runs, checks that `final_dir` may be
    /// replaced (absent, empty, or written by srocket) and creates the staging directory with
    /// the marker naming `written_by` (e.g. `srocket run missions/x.toml`).
    pub fn begin(final_dir: &Path, written_by: &str) -> Result<Self> {
        let name = final_dir
            .file_name()
            .ok_or_else(|| OutputDirError::Unnamed(final_dir.to_path_buf()))?
            .to_string_lossy()
            .into_owned();
        let parent = output::atomic::parent_dir(final_dir);
        std::fs::create_dir_all(&parent)
            .with_context(|| format!("cannot create {}", parent.display()))?;
        let lock = DirLock::acquire(&parent, &name, final_dir)?;
        clean_leftovers(&parent, &name, final_dir)?;
        check_replaceable(final_dir)?;
        let tmp_dir = parent.join(format!(".{name}.partial-{}", std::process::id()));
        if std::fs::symlink_metadata(&tmp_dir).is_ok() {
            // our own PID's: a leftover of a process that had this PID before us
            remove_if_srockets(&tmp_dir)?;
        }
        std::fs::create_dir(&tmp_dir)
            .with_context(|| format!("cannot create {}", tmp_dir.display()))?;
        let staging = Self {
            final_dir: final_dir.to_path_buf(),
            tmp_dir,
            committed: false,
            _lock: lock,
        };
        let marker = format!(
            "srocket {}\nwritten by: {written_by}\n\
             srocket may replace this directory as a whole on a later run into it.\n",
            env!("CARGO_PKG_VERSION")
        );
        // Written in place, not through the atomic writer: the directory is private until the
        // commit, and a staging directory killed at any moment must hold either nothing or
        // the marker (a temporary file of its own would be neither, and would be left forever).
        let marker_path = staging.tmp_dir.join(MARKER);
        File::create_new(&marker_path)
            .and_then(|mut f| {
                std::io::Write::write_all(&mut f, marker.as_bytes())?;
                f.sync_all()
            })
            .with_context(|| format!("cannot write {}", marker_path.display()))?;
        Ok(staging)
    }

    /// Where to write.
    pub fn dir(&self) -> &Path {
        &self.tmp_dir
    }

    /// Replaces the final directory with the staged one, atomically where the file system
    /// can exchange two directories.
    pub fn commit(mut self) -> Result<PathBuf> {
        output::atomic::sync_dir(&self.tmp_dir)?;
        if let Err(e) = check_replaceable(&self.final_dir) {
            // something appeared in the target while we ran: keep the results where they are
            self.committed = true;
            return Err(anyhow::Error::new(e).context(format!(
                "the results are kept in {}",
                self.tmp_dir.display()
            )));
        }
        let parent = output::atomic::parent_dir(&self.final_dir);
        if std::fs::symlink_metadata(&self.final_dir).is_err() {
            std::fs::rename(&self.tmp_dir, &self.final_dir).with_context(|| {
                format!("cannot move results into {}", self.final_dir.display())
            })?;
            self.committed = true;
        } else if exchange(&self.tmp_dir, &self.final_dir)? {
            // the old results are now under the staging name
            self.committed = true;
            remove_previous(&self.tmp_dir);
        } else {
            self.commit_by_two_renames()?;
        }
        output::atomic::sync_dir(&parent)?;
        Ok(self.final_dir.clone())
    }

    /// The fallback: the old directory aside, the new one in (the old one back if that fails).
    fn commit_by_two_renames(&mut self) -> Result<()> {
        let old = aside_name(&self.final_dir, std::process::id());
        std::fs::rename(&self.final_dir, &old).with_context(|| {
            format!(
                "cannot move the previous {} aside",
                self.final_dir.display()
            )
        })?;
        if let Err(e) = std::fs::rename(&self.tmp_dir, &self.final_dir) {
            let restored = std::fs::rename(&old, &self.final_dir);
            return Err(anyhow::Error::new(e).context(match restored {
                Ok(()) => format!("cannot move results into {}", self.final_dir.display()),
                Err(_) => format!(
                    "cannot move results into {}; the previous results are in {}",
                    self.final_dir.display(),
                    old.display()
                ),
            }));
        }
        self.committed = true;
        remove_previous(&old);
        Ok(())
    }
}

impl Drop for Staging {
    fn drop(&mut self) {
        if !self.committed {
            std::fs::remove_dir_all(&self.tmp_dir).ok();
        }
    }
}

/// Removes the replaced results; a failure only warns (the new results are in place, and the
/// next run into the directory removes the leftover).
fn remove_previous(dir: &Path) {
    if let Err(e) = std::fs::remove_dir_all(dir) {
        eprintln!(
            "warning: cannot remove the previous results {}: {e}",
            dir.display()
        );
    }
}

/// `.NAME.old-PID` beside `final_dir`.
fn aside_name(final_dir: &Path, pid: u32) -> PathBuf {
    let name = final_dir.file_name().unwrap_or_default().to_string_lossy();
    final_dir.with_file_name(format!(".{name}.old-{pid}"))
}

/// Exchanges two directories in one step. `Ok(false)` where the system or the file system
/// cannot (the caller falls back to two renames).
fn exchange(a: &Path, b: &Path) -> Result<bool> {
    #[cfg(any(target_os = "linux", target_os = "macos"))]
    {
        use rustix::fs::{CWD, RenameFlags, renameat_with};
        use rustix::io::Errno;
        match renameat_with(CWD, a, CWD, b, RenameFlags::EXCHANGE) {
            Ok(()) => Ok(true),
            Err(Errno::INVAL | Errno::NOSYS | Errno::NOTSUP) => Ok(false),
            Err(e) => Err(std::io::Error::from(e))
                .with_context(|| format!("cannot move results into {}", b.display())),
        }
    }
    #[cfg(not(any(target_os = "linux", target_os = "macos")))]
    {
        let _ = (a, b);
        Ok(false)
    }
}

/// Whether `dir` is absent, an empty directory, or a directory carrying the marker.
fn check_replaceable(dir: &Path) -> Result<(), OutputDirError> {
    let meta = match std::fs::symlink_metadata(dir) {
        Ok(m) => m,
        Err(_) => return Ok(()),
    };
    if meta.file_type().is_symlink() {
        return Err(OutputDirError::Symlink(dir.to_path_buf()));
    }
    if !meta.is_dir() {
        return Err(OutputDirError::NotADirectory(dir.to_path_buf()));
    }
    if is_srockets(dir) {
        Ok(())
    } else {
        Err(OutputDirError::Foreign(dir.to_path_buf()))
    }
}

/// A real directory that is empty or holds the marker as a regular file.
fn is_srockets(dir: &Path) -> bool {
    let is_dir = std::fs::symlink_metadata(dir).is_ok_and(|m| m.is_dir());
    let marked = std::fs::symlink_metadata(dir.join(MARKER)).is_ok_and(|m| m.is_file());
    let empty = std::fs::read_dir(dir).is_ok_and(|mut entries| entries.next().is_none());
    is_dir && (marked || empty)
}

/// Removes `dir` if it is srocket's (marked or empty); anything else is left, with a warning.
fn remove_if_srockets(dir: &Path) -> Result<()> {
    if is_srockets(dir) {
        std::fs::remove_dir_all(dir).with_context(|| format!("cannot remove {}", dir.display()))
    } else {
        eprintln!(
            "warning: {} has srocket's staging name but not its marker; left as it is",
            dir.display()
        );
        Ok(())
    }
}

/// Whether process `pid` still runs (if in doubt: yes).
fn process_alive(pid: u32) -> bool {
    #[cfg(unix)]
    {
        let Some(pid) = i32::try_from(pid)
            .ok()
            .and_then(rustix::process::Pid::from_raw)
        else {
            return false;
        };
        !matches!(
            rustix::process::test_kill_process(pid),
            Err(rustix::io::Errno::SRCH)
        )
    }
    #[cfg(not(unix))]
    {
        let _ = pid;
        true
    }
}

/// Staging and set-aside directories of `name` in `parent` left by dead processes: a set-aside
/// old directory is restored when `final_dir` is missing (a kill between the two renames of
/// the fallback commit), every other one removed.
fn clean_leftovers(parent: &Path, name: &str, final_dir: &Path) -> Result<()> {
    let partial = format!(".{name}.partial-");
    let old = format!(".{name}.old-");
    let own = std::process::id();
    let mut stale: Vec<(bool, PathBuf)> = Vec::new();
    let entries =
        std::fs::read_dir(parent).with_context(|| format!("cannot list {}", parent.display()))?;
    for entry in entries.flatten() {
        let file_name = entry.file_name();
        let file_name = file_name.to_string_lossy();
        let (is_old, pid) = if let Some(pid) = file_name.strip_prefix(&old) {
            (true, pid)
        } else if let Some(pid) = file_name.strip_prefix(&partial) {
            (false, pid)
        } else {
            continue;
        };
        let Ok(pid) = pid.parse::<u32>() else {
            continue;
        };
        if pid != own && !process_alive(pid) {
            stale.push((is_old, entry.path()));
        }
    }
    // set-aside old results first: the newest complete results a dead run had
    stale.sort_by_key(|(is_old, _)| !is_old);
    for (is_old, path) in stale {
        if is_old && std::fs::symlink_metadata(final_dir).is_err() && is_srockets(&path) {
            std::fs::rename(&path, final_dir)
                .with_context(|| format!("cannot restore {}", path.display()))?;
            eprintln!(
                "note: restored the previous results of an interrupted run from {} to {}",
                path.display(),
                final_dir.display()
            );
        } else {
            remove_if_srockets(&path)?;
        }
    }
    Ok(())
}

/// The advisory lock of one output directory: `.NAME.lock` beside it, locked exclusively
/// (`flock`), removed when released.
#[derive(Debug)]
struct DirLock {
    path: PathBuf,
    _file: File,
}

impl DirLock {
    /// Takes the lock, or fails at once with [`OutputDirError::Busy`].
    fn acquire(parent: &Path, name: &str, final_dir: &Path) -> Result<Self> {
        let path = parent.join(format!(".{name}.lock"));
        loop {
            let file = open_lock_file(&path)
                .with_context(|| format!("cannot open the lock file {}", path.display()))?;
            match file.try_lock() {
                Ok(()) => {}
                Err(std::fs::TryLockError::WouldBlock) => {
                    return Err(OutputDirError::Busy {
                        dir: final_dir.to_path_buf(),
                        lock: path,
                    }
                    .into());
                }
                Err(std::fs::TryLockError::Error(e)) => {
                    return Err(e).with_context(|| format!("cannot lock {}", path.display()));
                }
            }
            // The previous holder removes the file before it unlocks: a lock taken on a file
            // that is no longer at `path` locks nothing, so open it again.
            if same_file(&file, &path) {
                return Ok(Self { path, _file: file });
            }
        }
    }
}

impl Drop for DirLock {
    fn drop(&mut self) {
        // removed while still locked; the lock goes with the file handle just after
        std::fs::remove_file(&self.path).ok();
    }
}

/// Opens (creating) the lock file without following a symbolic link.
fn open_lock_file(path: &Path) -> std::io::Result<File> {
    #[cfg(unix)]
    {
        use rustix::fs::{Mode, OFlags};
        let fd = rustix::fs::open(
            path,
            OFlags::RDWR | OFlags::CREATE | OFlags::NOFOLLOW | OFlags::CLOEXEC,
            Mode::from_raw_mode(0o644),
        )?;
        Ok(File::from(fd))
    }
    #[cfg(not(unix))]
    {
        std::fs::OpenOptions::new()
            .read(true)
            .write(true)
            .create(true)
            .truncate(false)
            .open(path)
    }
}

/// Whether the open `file` is still the file at `path`.
fn same_file(file: &File, path: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        match (file.metadata(), std::fs::symlink_metadata(path)) {
            (Ok(a), Ok(b)) => a.dev() == b.dev() && a.ino() == b.ino(),
            _ => false,
        }
    }
    #[cfg(not(unix))]
    {
        let _ = (file, path);
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn staged(final_dir: &Path, text: &str) -> Staging {
        let s = Staging::begin(final_dir, "staging unit test").unwrap();
        std::fs::write(s.dir().join("result.txt"), text).unwrap();
        s
    }

    #[test]
    fn the_fallback_commit_replaces_a_marked_directory() {
        let tmp = tempfile::tempdir().unwrap();
        let out = tmp.path().join("out");
        staged(&out, "first").commit().unwrap();
        let mut second = staged(&out, "second");
        second.commit_by_two_renames().unwrap();
        drop(second);
        assert_eq!(
            std::fs::read_to_string(out.join("result.txt")).unwrap(),
            "second"
        );
        assert!(out.join(MARKER).is_file());
        let left: Vec<_> = std::fs::read_dir(tmp.path())
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(left, ["out"], "leftovers beside the directory");
    }

    #[test]
    fn the_exchange_commit_replaces_a_marked_directory() {
        let tmp = tempfile::tempdir().unwrap();
        let out = tmp.path().join("out");
        staged(&out, "first").commit().unwrap();
        staged(&out, "second").commit().unwrap();
        assert_eq!(
            std::fs::read_to_string(out.join("result.txt")).unwrap(),
            "second"
        );
        assert_eq!(std::fs::read_dir(tmp.path()).unwrap().count(), 1);
    }

    #[test]
    fn a_foreign_directory_is_refused_before_anything_is_created() {
        let tmp = tempfile::tempdir().unwrap();
        let out = tmp.path().join("out");
        std::fs::create_dir(&out).unwrap();
        std::fs::write(out.join("mine.txt"), "mine").unwrap();
        let err = Staging::begin(&out, "test").unwrap_err();
        assert!(
            matches!(
                err.downcast_ref::<OutputDirError>(),
                Some(OutputDirError::Foreign(_))
            ),
            "{err:#}"
        );
        assert_eq!(std::fs::read_dir(tmp.path()).unwrap().count(), 1);
        assert_eq!(
            std::fs::read_to_string(out.join("mine.txt")).unwrap(),
            "mine"
        );
    }
}
