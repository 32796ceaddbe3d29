//! File writes that never leave a half-written file: a temporary file in the same folder,
//! fsync, then a rename over the target (and, for hull files, a `.bak` of the previous
//! version). Every file hullfit writes goes through [`write_atomic`].

use std::fs::{self, File, OpenOptions};
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// A failed atomic write: which file, what step, and the operating system's reason.
#[derive(Debug, thiserror::Error)]
#[error("{}: cannot {action}: {source}", path.display())]
pub struct WriteError {
    /// The file being written (or its temporary or backup file).
    pub path: PathBuf,
    /// The step that failed, e.g. "replace the file".
    pub action: &'static str,
    /// The operating system's reason.
    pub source: io::Error,
}

impl WriteError {
    fn new(path: &Path, action: &'static str, source: io::Error) -> WriteError {
        WriteError {
            path: path.to_path_buf(),
            action,
            source,
        }
    }
}

/// Writes `bytes` to `path` atomically (temporary file in the same folder, fsync, rename),
/// keeping the previous version as `path.bak` when `keep_backup`. A failure leaves `path`
/// untouched. A symbolic link is followed, so the file it points to is replaced.
pub fn write_atomic(path: &Path, bytes: &[u8], keep_backup: bool) -> Result<(), WriteError> {
    write_atomic_with(path, keep_backup, |w| w.write_all(bytes))
}

/// [`write_atomic`] for contents produced by `write` into a buffered writer on the temporary
/// file, so that a large file (a mesh) need not be held in memory whole.
pub fn write_atomic_with(
    path: &Path,
    keep_backup: bool,
    write: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> Result<(), WriteError> {
    let target = match fs::symlink_metadata(path) {
        Ok(meta) if meta.file_type().is_symlink() => {
            fs::canonicalize(path).map_err(|e| WriteError::new(path, "follow the link", e))?
        }
        _ => path.to_path_buf(),
    };
    let dir = match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let Some(file_name) = target.file_name() else {
        let e = io::Error::new(io::ErrorKind::InvalidInput, "not a file name");
        return Err(WriteError::new(path, "write the file", e));
    };
    let previous = fs::metadata(&target).ok().filter(|m| m.is_file());

    let (tmp, file) = create_temp(&dir, file_name)
        .map_err(|e| WriteError::new(path, "create a temporary file next to it", e))?;
    let mut buffered = io::BufWriter::with_capacity(1 << 16, file);
    let written = write(&mut buffered)
        .and_then(|()| {
            buffered
                .into_inner()
                .map_err(io::IntoInnerError::into_error)
        })
        .and_then(|file| file.sync_all())
        .map_err(|e| WriteError::new(&tmp, "write the temporary file", e));
    let result = written
        .and_then(|()| {
            let Some(meta) = &previous else { return Ok(()) };
            // Keep the old file's permissions; not being able to is no reason to fail.
            let _ = fs::set_permissions(&tmp, meta.permissions());
            if !keep_backup {
                return Ok(());
            }
            let mut bak = file_name.to_os_string();
            bak.push(".bak");
            backup(&target, &dir.join(bak), &dir)
        })
        .and_then(|()| {
            fs::rename(&tmp, &target).map_err(|e| WriteError::new(path, "replace the file", e))
        });
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
        return result;
    }
    sync_dir(&dir);
    Ok(())
}

/// Copies `from` to `bak` through a synced temporary file, so that `bak` is always whole.
fn backup(from: &Path, bak: &Path, dir: &Path) -> Result<(), WriteError> {
    let name = bak.file_name().unwrap_or(bak.as_os_str());
    let (tmp, mut file) =
        create_temp(dir, name).map_err(|e| WriteError::new(bak, "create the backup copy", e))?;
    let copied = File::open(from)
        .and_then(|mut src| io::copy(&mut src, &mut file))
        .and_then(|_| file.sync_all())
        .and_then(|()| {
            if let Ok(meta) = fs::metadata(from) {
                let _ = fs::set_permissions(&tmp, meta.permissions());
            }
            fs::rename(&tmp, bak)
        });
    if let Err(e) = copied {
        let _ = fs::remove_file(&tmp);
        return Err(WriteError::new(bak, "write the backup copy", e));
    }
    Ok(())
}

/// A new file `.NAME.PID.N.tmp` in `dir`.
fn create_temp(dir: &Path, name: &std::ffi::OsStr) -> io::Result<(PathBuf, File)> {
    let pid = std::process::id();
    let mut last = None;
    for n in 0..100 {
        let mut tmp_name = std::ffi::OsString::from(".");
        tmp_name.push(name);
        tmp_name.push(format!(".{pid}.{n}.tmp"));
        let tmp = dir.join(tmp_name);
        match OpenOptions::new().write(true).create_new(true).open(&tmp) {
            Ok(file) => return Ok((tmp, file)),
            Err(e) if e.kind() == io::ErrorKind::AlreadyExists => last = Some(e),
            Err(e) => return Err(e),
        }
    }
    Err(last.unwrap_or_else(|| io::Error::other("no free temporary file name")))
}

/// Makes the rename durable where the platform allows syncing a directory.
fn sync_dir(dir: &Path) {
    if let Ok(d) = File::open(dir) {
        let _ = d.sync_all();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_replaces_and_keeps_a_backup_on_request() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.txt");
        write_atomic(&path, b"one", true).unwrap();
        assert_eq!(fs::read(&path).unwrap(), b"one");
        assert!(
            !dir.path().join("out.txt.bak").exists(),
            "nothing to back up yet"
        );
        write_atomic(&path, b"two", true).unwrap();
        assert_eq!(fs::read(&path).unwrap(), b"two");
        assert_eq!(fs::read(dir.path().join("out.txt.bak")).unwrap(), b"one");
        write_atomic(&path, b"three", false).unwrap();
        assert_eq!(fs::read(dir.path().join("out.txt.bak")).unwrap(), b"one");
        // No temporary files are left behind.
        let names: Vec<_> = fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names.len(), 2, "{names:?}");
    }

    #[test]
    fn a_missing_folder_is_an_error_that_names_the_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("gone").join("out.txt");
        let e = write_atomic(&path, b"x", false).unwrap_err();
        assert!(e.to_string().contains("out.txt"), "{e}");
        assert!(!path.exists());
    }
}
