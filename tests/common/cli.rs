//! Running the built binary, shared by the command-line test files.

use std::process::{Command, Output};

/// `antlab ARGS…` from the project folder (where `maps/` and `../shared/` resolve), stdin
/// closed, its output captured.
pub fn antlab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_antlab"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the binary runs")
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}
