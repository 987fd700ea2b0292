//! The one atomic file writer: every file srocket writes goes through this module.
//!
//! A file is written under a temporary name in its target's directory (the same file system,
//! so the final rename is atomic), its data forced to disk (`fsync`), renamed over the target,
//! and the directory forced to disk after the rename. After a crash or a full disk the path
//! holds either its old content or the complete new file, never a part.
//!
//! Only a regular file or a new path is ever replaced. A symbolic link, directory, FIFO, socket
//! or device node at the path is refused with [`OutputError::UnsafeTarget`] and left untouched
//! (checked with `symlink_metadata`, so a link is never followed; checked again just before the
//! rename). New files get mode 0644, less the process umask, whatever the file they replace
//! had.
//!
//! ```no_run
//! # fn demo() -> Result<(), output::OutputError> {
//! use std::io::Write as _;
//! output::atomic::write_file("table.csv", |w| -> Result<(), output::OutputError> {
//!     writeln!(w, "mach,cd").map_err(|e| output::OutputError::io("table.csv", e))
//! })?;
//! # Ok(()) }
//! ```

use std::fs::File;
use std::io::{BufWriter, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

use tempfile::NamedTempFile;

use crate::OutputError;

/// The mode of every file srocket creates (the umask still applies).
pub const FILE_MODE: u32 = 0o644;

/// The directory a file will be created in (`.` for a bare file name).
pub fn parent_dir(path: &Path) -> PathBuf {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// What a non-regular file is, in words.
fn kind_of(file_type: &std::fs::FileType) -> &'static str {
    if file_type.is_symlink() {
        return "a symbolic link";
    }
    if file_type.is_dir() {
        return "a directory";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if file_type.is_fifo() {
            return "a FIFO";
        }
        if file_type.is_socket() {
            return "a socket";
        }
        if file_type.is_char_device() {
            return "a character device";
        }
        if file_type.is_block_device() {
            return "a block device";
        }
    }
    "not a regular file"
}

/// Checks that `path` is a regular file or does not exist (a symbolic link is refused, not
/// followed). Anything else is [`OutputError::UnsafeTarget`].
pub fn check_target(path: &Path) -> Result<(), OutputError> {
    match std::fs::symlink_metadata(path) {
        Ok(meta) if meta.file_type().is_file() => Ok(()),
        Ok(meta) => Err(OutputError::UnsafeTarget {
            path: path.to_path_buf(),
            found: kind_of(&meta.file_type()),
        }),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(OutputError::io(path, e)),
    }
}

/// Forces a directory's entries (a rename into it) to disk. A no-op where directories cannot
/// be opened (not Unix).
pub fn sync_dir(dir: &Path) -> Result<(), OutputError> {
    #[cfg(unix)]
    {
        File::open(dir)
            .and_then(|d| d.sync_all())
            .map_err(|e| OutputError::io(dir, e))?;
    }
    #[cfg(not(unix))]
    let _ = dir;
    Ok(())
}

/// A file being written: a temporary file beside its target, which [`AtomicFile::commit`]
/// renames into place. Dropped without a commit, the temporary file is removed and the target
/// is untouched.
#[derive(Debug)]
pub struct AtomicFile {
    temp: NamedTempFile,
    path: PathBuf,
}

impl AtomicFile {
    /// Starts writing `path`: refuses a target that is not a regular file, then creates the
    /// temporary file `.NAME.XXXXXX.partial` in the same directory, mode 0644.
    pub fn create(path: impl Into<PathBuf>) -> Result<Self, OutputError> {
        let path = path.into();
        check_target(&path)?;
        let dir = parent_dir(&path);
        let prefix = format!(
            ".{}.",
            path.file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_else(|| "srocket".to_string())
        );
        let mut builder = tempfile::Builder::new();
        builder.prefix(&prefix).suffix(".partial");
        // a finished output file is an ordinary file (tempfile's default is owner-only 0600)
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            builder.permissions(std::fs::Permissions::from_mode(FILE_MODE));
        }
        let temp = builder
            .tempfile_in(&dir)
            .map_err(|e| OutputError::io(dir, e))?;
        Ok(Self { temp, path })
    }

    /// The final path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Forces the data to disk, renames the file over its target (checked once more to be a
    /// regular file or absent) and forces the directory to disk.
    pub fn commit(self) -> Result<PathBuf, OutputError> {
        let Self { temp, path } = self;
        temp.as_file()
            .sync_all()
            .map_err(|e| OutputError::io(temp.path(), e))?;
        check_target(&path)?;
        temp.persist(&path)
            .map_err(|e| OutputError::io(&path, e.error))?;
        sync_dir(&parent_dir(&path))?;
        Ok(path)
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.temp.write(buf)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.temp.flush()
    }
}

impl Seek for AtomicFile {
    fn seek(&mut self, pos: SeekFrom) -> std::io::Result<u64> {
        self.temp.seek(pos)
    }
}

/// Writes `path` atomically with `f`, which gets a buffered writer. Any error type that an
/// [`OutputError`] converts into will do (`OutputError` itself, `anyhow::Error`).
pub fn write_file<E: From<OutputError>>(
    path: impl AsRef<Path>,
    f: impl FnOnce(&mut dyn Write) -> Result<(), E>,
) -> Result<(), E> {
    let path = path.as_ref();
    let mut w = BufWriter::new(AtomicFile::create(path)?);
    f(&mut w)?;
    let file = w
        .into_inner()
        .map_err(|e| OutputError::io(path, e.into_error()))?;
    file.commit()?;
    Ok(())
}

/// Writes `bytes` to `path` atomically.
pub fn write_bytes(path: impl AsRef<Path>, bytes: &[u8]) -> Result<(), OutputError> {
    let path = path.as_ref();
    write_file(path, |w| {
        w.write_all(bytes).map_err(|e| OutputError::io(path, e))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn write_bytes_creates_only_the_final_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.txt");
        write_bytes(&path, b"hello").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"hello");
        let names: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
        assert_eq!(names.len(), 1, "expected only a.txt, found {names:?}");
    }

    #[test]
    fn missing_directory_is_an_io_error_naming_it() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("no/such/dir/a.txt");
        let err = write_bytes(&path, b"x").unwrap_err();
        match err {
            OutputError::Io { path: p, .. } => assert!(p.ends_with("no/such/dir"), "{p:?}"),
            other => panic!("expected Io, got {other:?}"),
        }
    }

    #[test]
    fn a_regular_file_is_replaced_and_a_failed_write_leaves_it() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.txt");
        std::fs::write(&path, "old").unwrap();
        let failed: Result<(), OutputError> = write_file(&path, |w| {
            w.write_all(b"half")
                .map_err(|e| OutputError::io("a.txt", e))?;
            Err(OutputError::InvalidInput {
                what: "test",
                detail: "a fault in the middle".into(),
            })
        });
        assert!(failed.is_err());
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "old");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
        write_bytes(&path, b"new").unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "new");
    }

    #[cfg(unix)]
    #[test]
    fn a_symlink_or_a_directory_is_refused_and_untouched() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("real.txt");
        std::fs::write(&target, "keep").unwrap();
        let link = dir.path().join("link.txt");
        std::os::unix::fs::symlink(&target, &link).unwrap();
        let sub = dir.path().join("sub");
        std::fs::create_dir(&sub).unwrap();
        for (path, found) in [(&link, "a symbolic link"), (&sub, "a directory")] {
            match write_bytes(path, b"x") {
                Err(OutputError::UnsafeTarget { path: p, found: f }) => {
                    assert_eq!((&p, f), (path, found));
                }
                other => panic!("{}: expected UnsafeTarget, got {other:?}", path.display()),
            }
        }
        assert!(
            std::fs::symlink_metadata(&link)
                .unwrap()
                .file_type()
                .is_symlink()
        );
        assert_eq!(std::fs::read_to_string(&target).unwrap(), "keep");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 3);
    }

    #[cfg(unix)]
    #[test]
    fn files_are_created_0644_less_the_umask() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.txt");
        std::fs::write(&path, "old").unwrap();
        std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o600)).unwrap();
        write_bytes(&path, b"new").unwrap();
        let mode = std::fs::metadata(&path).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode & !FILE_MODE, 0, "mode {mode:o} is wider than 0644");
        assert_eq!(
            mode & 0o600,
            0o600,
            "mode {mode:o}: the owner cannot read and write"
        );
    }
}
