//! The editor's file chores: what a file looked like on disk (to notice outside changes) and
//! where the autosave (recovery) file of a hull lives.

use std::hash::{DefaultHasher, Hash, Hasher};
use std::path::{Path, PathBuf};
use std::time::SystemTime;

/// A file's state on disk: size, modification time and a hash of its bytes. Two stamps differ
/// when the file was changed in between, even by a tool that restores the mtime.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DiskStamp {
    /// Size in bytes.
    pub len: u64,
    /// Modification time, where the file system keeps one.
    pub modified: Option<SystemTime>,
    /// Hash of the content (to tell real changes from a touch, and changes within one mtime
    /// tick).
    pub hash: u64,
}

impl DiskStamp {
    /// The stamp of `bytes` as read from a file with this metadata.
    pub fn of(bytes: &[u8], modified: Option<SystemTime>) -> DiskStamp {
        let mut h = DefaultHasher::new();
        bytes.hash(&mut h);
        DiskStamp {
            len: bytes.len() as u64,
            modified,
            hash: h.finish(),
        }
    }

    /// The stamp of the file at `path` now; None when it cannot be read (e.g. deleted).
    pub fn read(path: &Path) -> Option<DiskStamp> {
        let bytes = std::fs::read(path).ok()?;
        let modified = std::fs::metadata(path).and_then(|m| m.modified()).ok();
        Some(DiskStamp::of(&bytes, modified))
    }

    /// True when the file's content differs from what this stamp saw. A new mtime with the
    /// same bytes is no change: nothing would be lost by overwriting.
    pub fn content_differs(&self, other: &DiskStamp) -> bool {
        self.len != other.len || self.hash != other.hash
    }
}

/// The autosave file of `hull_file`: `.NAME.hullfit-recover` beside it
/// (`ships/wigley.toml` → `ships/.wigley.toml.hullfit-recover`).
pub fn recovery_path(hull_file: &Path) -> PathBuf {
    let name = hull_file
        .file_name()
        .map_or_else(|| "hull.toml".into(), |n| n.to_string_lossy().into_owned());
    hull_file.with_file_name(format!(".{name}.hullfit-recover"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recovery_file_sits_beside_the_hull() {
        assert_eq!(
            recovery_path(Path::new("ships/wigley.toml")),
            PathBuf::from("ships/.wigley.toml.hullfit-recover")
        );
        assert_eq!(
            recovery_path(Path::new("a.toml")),
            PathBuf::from(".a.toml.hullfit-recover")
        );
    }

    #[test]
    fn stamps_see_content_changes() {
        let a = DiskStamp::of(b"x = 1", None);
        let b = DiskStamp::of(b"x = 2", None);
        let c = DiskStamp::of(b"x = 1", Some(SystemTime::UNIX_EPOCH));
        assert!(a.content_differs(&b));
        assert!(!a.content_differs(&c));
    }
}
