//! Where antlab's configuration files live (`keys.ron`, and what joins it): the folder
//! `$ANTLAB_CONFIG_DIR` names, else the platform's (the `directories` crate):
//! `$XDG_CONFIG_HOME/antlab` or `~/.config/antlab` on Linux and the BSDs,
//! `~/Library/Application Support/antlab` on macOS, `%APPDATA%\antlab\config` on Windows.

use std::ffi::OsString;
use std::path::PathBuf;

/// The variable that overrides the platform's folder.
pub const OVERRIDE: &str = "ANTLAB_CONFIG_DIR";

/// antlab's configuration folder; None when neither the variable nor a home folder says
/// where it is.
pub fn dir() -> Option<PathBuf> {
    choose(std::env::var_os(OVERRIDE), platform)
}

/// The platform's configuration folder for antlab.
fn platform() -> Option<PathBuf> {
    directories::ProjectDirs::from("", "", "antlab").map(|d| d.config_dir().to_path_buf())
}

/// `over` when it is set and not empty, else `platform()`.
fn choose(over: Option<OsString>, platform: impl FnOnce() -> Option<PathBuf>) -> Option<PathBuf> {
    match over {
        Some(dir) if !dir.is_empty() => Some(PathBuf::from(dir)),
        _ => platform(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_variable_wins_unless_it_is_empty() {
        let platform = || Some(PathBuf::from("/platform/antlab"));
        assert_eq!(
            choose(Some("/mine".into()), platform),
            Some(PathBuf::from("/mine"))
        );
        assert_eq!(choose(Some("".into()), platform), platform());
        assert_eq!(choose(None, platform), platform());
        assert_eq!(choose(None, || None), None);
    }

    /// The XDG rule on Linux: `$XDG_CONFIG_HOME` when it is an absolute path, else
    /// `~/.config` (checked against the environment this test runs in).
    #[cfg(target_os = "linux")]
    #[test]
    fn on_linux_the_platform_folder_follows_xdg() {
        let xdg = std::env::var_os("XDG_CONFIG_HOME")
            .map(PathBuf::from)
            .filter(|p| p.is_absolute());
        let home = std::env::var_os("HOME").map(PathBuf::from);
        let want = match (xdg, home) {
            (Some(x), _) => Some(x.join("antlab")),
            (None, Some(h)) if h.is_absolute() => Some(h.join(".config/antlab")),
            _ => None,
        };
        assert_eq!(platform(), want);
    }
}
