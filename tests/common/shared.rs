//! The test data that lives outside the clone, where build.rs found it: `../shared/` beside
//! the clone, or `$ANTLAB_SHARED_DIR`. A test that reads it carries
//! `#[cfg_attr(not(shared_movingai), ignore = "…")]` (or `shared_public_maps`): without
//! the data it is ignored with one line saying what it needs and where that comes from,
//! and libtest counts it among the ignored.

use std::path::PathBuf;

/// The shared folder build.rs looked in.
pub fn dir() -> PathBuf {
    PathBuf::from(env!("ANTLAB_SHARED"))
}

/// Sturtevant's MovingAI maps and scenarios (https://movingai.com/benchmarks/).
pub fn movingai() -> PathBuf {
    dir().join("benchmarks/movingai")
}

/// The public 20×20–40×40 maps of other ACO projects, with their INDEX.md.
pub fn public_maps() -> PathBuf {
    dir().join("maps-found")
}

/// `public_maps()/NAME` as a command-line argument.
pub fn public_map(name: &str) -> String {
    public_maps().join(name).display().to_string()
}

/// `movingai()/NAME` as a command-line argument.
pub fn movingai_file(name: &str) -> String {
    movingai().join(name).display().to_string()
}
