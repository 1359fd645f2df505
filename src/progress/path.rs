//! Where the progress file lives, and the names of the files beside it.

use std::ffi::OsString;
use std::path::{Path, PathBuf};

use super::error::Error;

/// The environment variable that overrides the default location.
pub const ENV_VAR: &str = "GIMBAL_PROGRESS";

/// `<platform data directory>/gimbal/progress.toml`: on Linux
/// `$XDG_DATA_HOME/gimbal/progress.toml` or `~/.local/share/gimbal/progress.toml`.
/// `None` when the platform has no such directory (no home directory, say).
pub fn default_path() -> Option<PathBuf> {
    dirs::data_dir().map(|dir| dir.join("gimbal").join("progress.toml"))
}

/// The file to use: the CLI's `--progress FILE` first, then the value of
/// `GIMBAL_PROGRESS`, then `default`. An empty path or value counts as not given.
/// Pure: the caller passes what it read.
pub fn resolve_path(
    cli: Option<&Path>,
    env: Option<OsString>,
    default: Option<PathBuf>,
) -> Result<PathBuf, Error> {
    cli.filter(|p| !p.as_os_str().is_empty())
        .map(Path::to_path_buf)
        .or_else(|| env.filter(|v| !v.is_empty()).map(PathBuf::from))
        .or(default)
        .ok_or(Error::NoLocation)
}

/// [`resolve_path`] with this process's `GIMBAL_PROGRESS` and [`default_path`].
pub fn locate(cli: Option<&Path>) -> Result<PathBuf, Error> {
    resolve_path(cli, std::env::var_os(ENV_VAR), default_path())
}

/// `path` with `suffix` appended to its last component: `progress.toml` and `.lock`
/// give `progress.toml.lock`, in the same directory.
pub(super) fn with_suffix(path: &Path, suffix: &str) -> PathBuf {
    let mut name = path.as_os_str().to_owned();
    name.push(suffix);
    PathBuf::from(name)
}

/// The directory holding `path`; `.` for a bare file name.
pub(super) fn parent_dir(path: &Path) -> &Path {
    match path.parent() {
        Some(dir) if !dir.as_os_str().is_empty() => dir,
        _ => Path::new("."),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn resolved(cli: Option<&str>, env: Option<&str>, default: Option<&str>) -> Option<PathBuf> {
        resolve_path(
            cli.map(Path::new),
            env.map(OsString::from),
            default.map(PathBuf::from),
        )
        .ok()
    }

    #[test]
    fn cli_beats_env_beats_default() {
        let all = resolved(Some("/c.toml"), Some("/e.toml"), Some("/d.toml"));
        assert_eq!(all, Some(PathBuf::from("/c.toml")));
        let no_cli = resolved(None, Some("/e.toml"), Some("/d.toml"));
        assert_eq!(no_cli, Some(PathBuf::from("/e.toml")));
        let only_default = resolved(None, None, Some("/d.toml"));
        assert_eq!(only_default, Some(PathBuf::from("/d.toml")));
    }

    #[test]
    fn empty_values_count_as_not_given() {
        let got = resolved(Some(""), Some(""), Some("/d.toml"));
        assert_eq!(got, Some(PathBuf::from("/d.toml")));
    }

    #[test]
    fn nothing_at_all_is_an_error() {
        assert!(matches!(
            resolve_path(None, None, None),
            Err(Error::NoLocation)
        ));
    }

    #[test]
    fn default_is_gimbal_progress_toml_when_there_is_one() {
        if let Some(path) = default_path() {
            assert!(path.ends_with("gimbal/progress.toml"));
        }
    }

    #[test]
    fn siblings_stay_in_the_same_directory() {
        let lock = with_suffix(Path::new("/a/b/progress.toml"), ".lock");
        assert_eq!(lock, PathBuf::from("/a/b/progress.toml.lock"));
        assert_eq!(parent_dir(Path::new("progress.toml")), Path::new("."));
        assert_eq!(parent_dir(Path::new("/a/p.toml")), Path::new("/a"));
    }
}
