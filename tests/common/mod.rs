//! Helpers shared by the test modules: the binary from outside (`cli`), the workbench
//! driven by keys (`tui`), and the folders a test reads and writes.

pub mod cli;
pub mod shared;
pub mod tui;

use std::path::{Path, PathBuf};

/// The package root: where `maps/` and `presets/` are, and where cargo runs the tests.
pub fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// `$CARGO_TARGET_TMPDIR/DIR`, created if need be: a folder for a test's files, kept after
/// the run for a look at what it wrote.
pub fn scratch(dir: &str) -> PathBuf {
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(dir);
    std::fs::create_dir_all(&path).expect("a scratch folder");
    path
}

/// [`scratch`], emptied first: for a test that must not find an earlier run's files. `DIR`
/// must be the test's own, since a test sharing it would lose its files.
pub fn empty_scratch(dir: &str) -> PathBuf {
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(dir);
    let _ = std::fs::remove_dir_all(&path);
    scratch(dir)
}

/// The entries of `dir`, sorted.
pub fn files_in(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.expect("a folder entry").path())
        .collect();
    v.sort();
    v
}
