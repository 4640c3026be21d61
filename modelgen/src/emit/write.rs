//! Writing output files atomically and only when their content changed, so
//! that dependants do not rebuild for nothing and an error or a kill never
//! leaves half a file.

use crate::error::{Error, Result};
use std::path::Path;

/// Writes `content` to `path` unless it already holds exactly that; returns
/// whether it wrote. The bytes go to a temporary file beside `path`, which is
/// then renamed over it.
pub fn write_if_changed(path: &Path, content: &[u8]) -> Result<bool> {
    if std::fs::read(path).is_ok_and(|old| old == content) {
        return Ok(false);
    }
    let shown = || path.display().to_string();
    let dir = path.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).map_err(|source| Error::Write { file: shown(), source })?;
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
    let result = std::fs::write(&tmp, content).and_then(|()| std::fs::rename(&tmp, path));
    if let Err(source) = result {
        let _ = std::fs::remove_file(&tmp);
        return Err(Error::Write { file: shown(), source });
    }
    Ok(true)
}
