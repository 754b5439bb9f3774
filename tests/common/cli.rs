//! Running the built binary, as the command-line tests do.

use serde_json::Value;
use std::process::{Command, Output, Stdio};

/// `antlab ARGS…` ready to run from the package root (where `maps/` and `../shared/`
/// resolve), stdin closed.
pub fn command(args: &[&str]) -> Command {
    let mut command = Command::new(env!("CARGO_BIN_EXE_antlab"));
    command
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdin(Stdio::null());
    command
}

/// `antlab ARGS…` run to its end, its output captured.
pub fn antlab(args: &[&str]) -> Output {
    antlab_with(args, &[])
}

/// [`antlab`] with extra environment variables.
pub fn antlab_with(args: &[&str], env: &[(&str, &str)]) -> Output {
    command(args)
        .envs(env.iter().copied())
        .output()
        .expect("the binary runs")
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The one JSON object a successful command printed.
pub fn json(o: &Output) -> Value {
    assert!(o.status.success(), "{}", stderr(o));
    serde_json::from_slice(&o.stdout).expect("one JSON object")
}

/// [`antlab`] with extra environment variables, killed after `secs` seconds: a hang is a
/// failure naming the command, not a stuck test.
pub fn antlab_within(args: &[&str], env: &[(&str, &str)], secs: u64) -> Output {
    use std::time::Duration;
    let child = command(args)
        .envs(env.iter().copied())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    let id = child.id();
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(child.wait_with_output());
    });
    match rx.recv_timeout(Duration::from_secs(secs)) {
        Ok(out) => out.expect("the binary runs"),
        Err(_) => {
            let _ = Command::new("kill").arg("-9").arg(id.to_string()).status();
            panic!("antlab {args:?} hung for {secs} s");
        }
    }
}

/// Checks that `out` is bad input: exit 2, one line on stderr containing each of `names`,
/// no panic, nothing on stdout; returns the line.
pub fn bad_input(args: &[&str], out: &Output, names: &[&str]) -> String {
    let err = stderr(out);
    assert_eq!(
        out.status.code(),
        Some(2),
        "{args:?}: {:?}: {err}",
        out.status
    );
    assert!(!err.contains("panicked"), "{args:?}: {err}");
    assert_eq!(
        err.trim_end().lines().count(),
        1,
        "{args:?}: not one line: {err}"
    );
    for name in names {
        assert!(
            err.contains(name),
            "{args:?}: does not name {name:?}: {err}"
        );
    }
    assert!(out.stdout.is_empty(), "{args:?}: printed to stdout");
    err.trim_end().to_string()
}

/// What `antlab run --replay LOG --json` prints (it must succeed).
pub fn replay_json(log: &std::path::Path) -> String {
    let out = antlab(&["run", "--replay", &log.display().to_string(), "--json"]);
    assert!(out.status.success(), "{}: {}", log.display(), stderr(&out));
    stdout(&out)
}
