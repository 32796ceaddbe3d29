//! Writing meshes to files: the format from the extension, and atomic replacement (a
//! temporary file in the same directory, renamed over the target), so that a reader never
//! sees half a file and a failed write leaves the old file intact.

use std::fs::{self, File, OpenOptions};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

use super::Mesh;

/// A mesh file format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MeshFormat {
    /// Binary STL (the default for `.stl`).
    StlBinary,
    /// ASCII STL.
    StlAscii,
    /// Wavefront OBJ (`v`/`f`).
    Obj,
}

impl MeshFormat {
    /// The format for a file name: `.stl` (binary, or ASCII with `ascii`) or `.obj`, any
    /// case; `None` for anything else.
    pub fn from_path(path: &Path, ascii: bool) -> Option<MeshFormat> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "stl" if ascii => Some(MeshFormat::StlAscii),
            "stl" => Some(MeshFormat::StlBinary),
            "obj" => Some(MeshFormat::Obj),
            _ => None,
        }
    }
}

/// A mesh file could not be written.
#[derive(Debug, thiserror::Error)]
#[error("{}: {source}", path.display())]
pub struct WriteError {
    /// The file being written.
    pub path: PathBuf,
    /// The operating system's reason.
    pub source: io::Error,
}

/// Writes `mesh` to `path` in `format`, atomically. `name` (the hull's name) goes into the
/// file's header.
pub fn write_mesh(path: &Path, mesh: &Mesh, name: &str, format: MeshFormat) -> Result<(), WriteError> {
    atomic_write(path, |w| match format {
        MeshFormat::StlBinary => super::stl::write_binary(w, mesh, name),
        MeshFormat::StlAscii => super::stl::write_ascii(w, mesh, name),
        MeshFormat::Obj => super::obj::write(w, mesh, name),
    })
    .map_err(|source| WriteError {
        path: path.to_path_buf(),
        source,
    })
}

/// Writes a file through `body` into a temporary sibling, then renames it over `path`.
fn atomic_write(
    path: &Path,
    body: impl FnOnce(&mut BufWriter<File>) -> io::Result<()>,
) -> io::Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let file_name = path
        .file_name()
        .ok_or_else(|| io::Error::new(io::ErrorKind::InvalidInput, "not a file name"))?;
    let mut attempt = 0u32;
    let (tmp, file) = loop {
        let mut tmp_name = std::ffi::OsString::from(".");
        tmp_name.push(file_name);
        tmp_name.push(format!(".{}.{attempt}.tmp", std::process::id()));
        let tmp = dir.join(tmp_name);
        match OpenOptions::new().write(true).create_new(true).open(&tmp) {
            Ok(f) => break (tmp, f),
            Err(e) if e.kind() == io::ErrorKind::AlreadyExists && attempt < 100 => attempt += 1,
            Err(e) => return Err(e),
        }
    };
    let result = (|| {
        let mut w = BufWriter::new(file);
        body(&mut w)?;
        w.flush()?;
        let file = w.into_inner().map_err(|e| e.into_error())?;
        file.sync_all()?;
        drop(file);
        fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn format_follows_the_extension() {
        assert_eq!(MeshFormat::from_path(Path::new("a/b.STL"), false), Some(MeshFormat::StlBinary));
        assert_eq!(MeshFormat::from_path(Path::new("b.stl"), true), Some(MeshFormat::StlAscii));
        assert_eq!(MeshFormat::from_path(Path::new("b.obj"), true), Some(MeshFormat::Obj));
        assert_eq!(MeshFormat::from_path(Path::new("b.ply"), false), None);
        assert_eq!(MeshFormat::from_path(Path::new("b"), false), None);
    }

    #[test]
    fn failed_write_leaves_no_temporary_and_keeps_the_old_file() {
        let dir = std::env::temp_dir().join(format!("hullfit-write-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let target = dir.join("m.obj");
        fs::write(&target, "old").unwrap();
        let err = atomic_write(&target, |_| Err(io::Error::other("boom")));
        assert!(err.is_err());
        assert_eq!(fs::read_to_string(&target).unwrap(), "old");
        let leftovers: Vec<_> = fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(leftovers.len(), 1, "{leftovers:?}");
        atomic_write(&target, |w| w.write_all(b"new")).unwrap();
        assert_eq!(fs::read_to_string(&target).unwrap(), "new");
        fs::remove_dir_all(&dir).unwrap();
    }
}
