//! A private temporary folder for an unpacked archive, removed on drop.

use std::io::Read;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// The largest archive (`.fmu`, `.ssp`) the runner opens: 1 GiB on disk.
/// The project's largest, an SSP holding two FMUs, is about 2 MB.
pub const MAX_ARCHIVE_BYTES: u64 = 1 << 30;
/// The most entries an archive may have: 10 000.
pub const MAX_ENTRIES: usize = 10_000;
/// The most an archive may unpack to, by the sizes its entries declare:
/// 4 GiB (a zip bomb is refused before a byte is written).
pub const MAX_UNPACKED_BYTES: u64 = 4 << 30;

/// A temporary folder removed on drop.
pub(crate) struct TempDir(PathBuf);

impl TempDir {
    /// A new empty folder `<temp>/<prefix>-<pid>-<counter>-<nanos>`, unique
    /// per process, call and moment.
    pub(crate) fn new(prefix: &str) -> std::io::Result<TempDir> {
        static COUNTER: AtomicU64 = AtomicU64::new(0);
        let n = COUNTER.fetch_add(1, Ordering::Relaxed);
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.subsec_nanos())
            .unwrap_or(0);
        let dir = std::env::temp_dir().join(format!("{prefix}-{}-{n}-{nanos}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir)?;
        Ok(TempDir(dir))
    }

    /// The text of the file `name` of the folder, refused over `max_bytes`;
    /// errors name the file as `shown` (its archive).
    pub(crate) fn read_bounded(
        &self,
        name: &str,
        max_bytes: u64,
        shown: &str,
    ) -> Result<String, String> {
        model_description::bounded::read_to_string(&self.path().join(name), max_bytes)
            .map_err(|e| format!("{shown}: {e}"))
    }

    /// A new folder holding the unpacked zip archive at `archive`; errors
    /// name the archive as `archive.display()`. Refused, before anything
    /// is written: an archive over [`MAX_ARCHIVE_BYTES`] on disk, with more
    /// than [`MAX_ENTRIES`] entries or declaring more than
    /// [`MAX_UNPACKED_BYTES`] unpacked; an entry that inflates past the
    /// size it declares is cut there and refused.
    pub(crate) fn unpack(archive: &Path, prefix: &str) -> Result<TempDir, String> {
        let shown = archive.display();
        let file = std::fs::File::open(archive).map_err(|e| format!("{shown}: {e}"))?;
        let len = file.metadata().map_err(|e| format!("{shown}: {e}"))?.len();
        if len > MAX_ARCHIVE_BYTES {
            return Err(format!(
                "{shown}: archive of {len} bytes exceeds the bound of {MAX_ARCHIVE_BYTES} bytes"
            ));
        }
        let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("{shown}: {e}"))?;
        if zip.len() > MAX_ENTRIES {
            return Err(format!(
                "{shown}: {} entries exceed the bound of {MAX_ENTRIES} entries",
                zip.len()
            ));
        }
        let mut declared: u64 = 0;
        for i in 0..zip.len() {
            let entry = zip
                .by_index_raw(i)
                .map_err(|e| format!("{shown}: cannot unpack: {e}"))?;
            declared = declared.saturating_add(entry.size());
        }
        if declared > MAX_UNPACKED_BYTES {
            return Err(format!(
                "{shown}: {declared} bytes unpacked exceed the bound of {MAX_UNPACKED_BYTES} bytes"
            ));
        }
        let dir = TempDir::new(prefix).map_err(|e| format!("temporary folder: {e}"))?;
        for i in 0..zip.len() {
            let mut entry = zip
                .by_index(i)
                .map_err(|e| format!("{shown}: cannot unpack: {e}"))?;
            let name = entry.name().to_string();
            let Some(rel) = entry.enclosed_name() else {
                return Err(format!(
                    "{shown}: cannot unpack: {name:?} is not a path inside the archive"
                ));
            };
            let out = dir.path().join(rel);
            if entry.is_dir() {
                std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
                continue;
            }
            if let Some(parent) = out.parent() {
                std::fs::create_dir_all(parent)
                    .map_err(|e| format!("{}: {e}", parent.display()))?;
            }
            let size = entry.size();
            let mut f =
                std::fs::File::create(&out).map_err(|e| format!("{}: {e}", out.display()))?;
            let written = std::io::copy(&mut (&mut entry).take(size + 1), &mut f)
                .map_err(|e| format!("{shown}: cannot unpack {name}: {e}"))?;
            if written > size {
                return Err(format!(
                    "{shown}: cannot unpack {name}: it inflates past the {size} bytes it declares"
                ));
            }
        }
        Ok(dir)
    }

    pub(crate) fn path(&self) -> &Path {
        &self.0
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}
