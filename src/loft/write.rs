//! Writing meshes to files: the format from the extension, the bytes of each format, and
//! the atomic write of [`crate::fsutil::write_atomic`] (a reader never sees half a file; a
//! failed write leaves the old file intact).

use std::path::Path;

use super::Mesh;
use crate::fsutil::{WriteError, write_atomic_with};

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

/// The file contents of `mesh` in `format`; `name` (the hull's name) goes into the header.
pub fn encode(mesh: &Mesh, name: &str, format: MeshFormat) -> Vec<u8> {
    let mut out = Vec::new();
    write_to(&mut out, mesh, name, format).expect("writing to memory does not fail");
    out
}

/// Writes `mesh` in `format` to `w`.
fn write_to(
    w: &mut impl std::io::Write,
    mesh: &Mesh,
    name: &str,
    format: MeshFormat,
) -> std::io::Result<()> {
    match format {
        MeshFormat::StlBinary => super::stl::write_binary(w, mesh, name),
        MeshFormat::StlAscii => super::stl::write_ascii(w, mesh, name),
        MeshFormat::Obj => super::obj::write(w, mesh, name),
    }
}

/// Writes `mesh` to `path` in `format`, atomically, streaming (a large mesh is never held in
/// memory as a whole file).
pub fn write_mesh(
    path: &Path,
    mesh: &Mesh,
    name: &str,
    format: MeshFormat,
) -> Result<(), WriteError> {
    write_atomic_with(path, false, |mut w| write_to(&mut w, mesh, name, format))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn format_follows_the_extension() {
        assert_eq!(
            MeshFormat::from_path(Path::new("a/b.STL"), false),
            Some(MeshFormat::StlBinary)
        );
        assert_eq!(
            MeshFormat::from_path(Path::new("b.stl"), true),
            Some(MeshFormat::StlAscii)
        );
        assert_eq!(
            MeshFormat::from_path(Path::new("b.obj"), true),
            Some(MeshFormat::Obj)
        );
        assert_eq!(MeshFormat::from_path(Path::new("b.ply"), false), None);
        assert_eq!(MeshFormat::from_path(Path::new("b"), false), None);
    }
}
