//! `fmuResourceLocation` is a URI (FMI 2.0, 2.1.5): `file:///abs/path` or
//! `file:/abs/path`, percent-encoded. Masters differ; this accepts both
//! spellings and plain paths.

use std::path::{Path, PathBuf};

/// The largest resource file (`robot.toml`, `controller.toml`,
/// `sensors.toml`) fmi2Instantiate reads: 1 MiB. The project's are a few
/// kB (a robot file of 64 links about 10 kB); a longer file is refused
/// from its length, not read.
pub const MAX_RESOURCE_BYTES: u64 = 1 << 20;

/// The text of the file `name` in the resources folder, and its path (for
/// the messages of whoever parses it); the error names the file. A file
/// over [`MAX_RESOURCE_BYTES`] is refused.
pub fn read_resource(resources: &Path, name: &str) -> Result<(PathBuf, String), String> {
    let path = resources.join(name);
    let text = model_description::bounded::read_to_string(&path, MAX_RESOURCE_BYTES)?;
    Ok((path, text))
}

/// The text of a file that another resource names (`urdf = "arm.urdf"` in
/// `robot.toml`): read from the resources folder by the named path's file
/// name (an archive keeps its resources flat), refused over `limit` bytes.
pub fn read_named_resource(resources: &Path, named: &str, limit: u64) -> Result<String, String> {
    let name = Path::new(named)
        .file_name()
        .ok_or_else(|| format!("{named:?} names no file"))?;
    model_description::bounded::read_to_string(&resources.join(name), limit)
}

/// The largest number of joints an FMU's resource file may declare.
pub use flexjoint_error::MAX_JOINTS;

/// The file `name` of the resources folder read by `parse`, and its path; a
/// parse error is prefixed by the path.
pub fn parse_resource<T, E: std::fmt::Display>(
    resources: &Path,
    name: &str,
    parse: impl FnOnce(&str) -> Result<T, E>,
) -> Result<(PathBuf, T), String> {
    let (path, text) = read_resource(resources, name)?;
    let value = parse(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok((path, value))
}

/// Checks the number of joints `n` a resource file at `path` declares:
/// `1..=MAX_JOINTS`; the error names the file.
pub fn check_joint_count(path: &Path, n: usize) -> Result<(), String> {
    if (1..=MAX_JOINTS).contains(&n) {
        Ok(())
    } else {
        Err(format!(
            "{}: n = {n} must be in 1..={MAX_JOINTS}",
            path.display()
        ))
    }
}

/// The local folder named by a resource location.
pub fn resource_path(location: &str) -> Result<PathBuf, String> {
    let rest = if let Some(r) = location.strip_prefix("file://") {
        // file://host/path: only an empty host or localhost is local.
        if let Some(r) = r.strip_prefix("localhost") {
            r
        } else if r.starts_with('/') {
            r
        } else {
            return Err(format!(
                "resource location '{location}' names a remote host; only local file URIs are supported"
            ));
        }
    } else if let Some(r) = location.strip_prefix("file:") {
        r
    } else if location.contains("://") {
        return Err(format!("resource location '{location}' is not a file URI"));
    } else {
        location
    };
    let decoded = percent_decode(rest)
        .ok_or_else(|| format!("resource location '{location}' has an invalid percent escape"))?;
    if decoded.is_empty() {
        return Err("resource location is empty".to_string());
    }
    Ok(PathBuf::from(decoded))
}

fn percent_decode(s: &str) -> Option<String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = s.get(i + 1..i + 3)?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepts_the_spellings_masters_use() {
        assert_eq!(
            resource_path("file:///tmp/a%20b/resources").unwrap(),
            PathBuf::from("/tmp/a b/resources")
        );
        assert_eq!(
            resource_path("file:/tmp/x").unwrap(),
            PathBuf::from("/tmp/x")
        );
        assert_eq!(
            resource_path("file://localhost/tmp/x").unwrap(),
            PathBuf::from("/tmp/x")
        );
        assert_eq!(resource_path("/tmp/x").unwrap(), PathBuf::from("/tmp/x"));
    }

    #[test]
    fn rejects_what_is_not_local() {
        assert!(resource_path("file://server/share").is_err());
        assert!(resource_path("http://example.org/r").is_err());
        assert!(resource_path("file:///tmp/%zz").is_err());
        assert!(resource_path("").is_err());
    }
}
