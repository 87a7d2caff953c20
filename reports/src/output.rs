//! Writing the report's files so that a failed run leaves no partial output: everything is
//! written into a temporary sibling directory first and moved into place at the end.

use std::fs;
use std::path::{Path, PathBuf};

use crate::error::ReportError;

/// A file of the report: name (no directories) and contents.
pub type OutputFile = (String, Vec<u8>);

/// The temporary sibling of `dir` used while writing.
fn staging_dir(dir: &Path) -> PathBuf {
    let name = dir
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    dir.with_file_name(format!(".{name}.partial-{}", std::process::id()))
}

/// Writes `files` into `dir`. A new `dir` appears whole (one rename); into an existing
/// directory each file is moved over its old version, other files there are left alone.
pub fn write_files(dir: &Path, files: &[OutputFile]) -> Result<(), ReportError> {
    if dir.exists() && !dir.is_dir() {
        return Err(ReportError::Io {
            path: dir.display().to_string(),
            message: "exists and is not a directory".into(),
        });
    }
    if let Some(name) = files
        .iter()
        .map(|(n, _)| n)
        .find(|n| n.is_empty() || n.contains(['/', '\\']) || n.starts_with('.'))
    {
        return Err(ReportError::Render(format!(
            "bad output file name \"{name}\""
        )));
    }
    if let Some(parent) = dir.parent().filter(|p| !p.as_os_str().is_empty()) {
        fs::create_dir_all(parent).map_err(|e| ReportError::io(parent, e))?;
    }
    let staging = staging_dir(dir);
    let result = stage_and_move(dir, &staging, files);
    if staging.exists() {
        // Best effort: the staging directory is ours and only holds what we wrote.
        let _ = fs::remove_dir_all(&staging);
    }
    result
}

fn stage_and_move(dir: &Path, staging: &Path, files: &[OutputFile]) -> Result<(), ReportError> {
    if staging.exists() {
        fs::remove_dir_all(staging).map_err(|e| ReportError::io(staging, e))?;
    }
    fs::create_dir(staging).map_err(|e| ReportError::io(staging, e))?;
    for (name, bytes) in files {
        let path = staging.join(name);
        fs::write(&path, bytes).map_err(|e| ReportError::io(&path, e))?;
    }
    if !dir.exists() {
        return fs::rename(staging, dir).map_err(|e| ReportError::io(dir, e));
    }
    for (name, _) in files {
        let target = dir.join(name);
        fs::rename(staging.join(name), &target).map_err(|e| ReportError::io(&target, e))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_new_and_existing_directories() {
        let base = std::env::temp_dir().join(format!("truckride-output-{}", std::process::id()));
        let _ = fs::remove_dir_all(&base);
        let dir = base.join("out");
        let files = vec![("a.txt".to_string(), b"1".to_vec())];
        write_files(&dir, &files).unwrap();
        assert_eq!(fs::read(dir.join("a.txt")).unwrap(), b"1");
        fs::write(dir.join("keep.txt"), b"k").unwrap();
        let files = vec![("a.txt".to_string(), b"2".to_vec())];
        write_files(&dir, &files).unwrap();
        assert_eq!(fs::read(dir.join("a.txt")).unwrap(), b"2");
        assert_eq!(fs::read(dir.join("keep.txt")).unwrap(), b"k");
        assert!(!staging_dir(&dir).exists());
        assert!(write_files(&dir.join("a.txt"), &files).is_err());
        fs::remove_dir_all(&base).unwrap();
    }
}
