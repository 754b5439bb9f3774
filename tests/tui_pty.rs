//! The real binary in a real pseudo-terminal: however the workbench ends — `q`,
//! Ctrl-C, SIGTERM, or a panic — it leaves the alternate screen, turns mouse capture off and
//! shows the cursor again, and a panic's message comes after that restore (not lost in the
//! alternate screen). Every wait has a deadline, so a broken build fails instead of hanging.
//! Skipped, loudly, only when no pseudo-terminal can be opened at all.
#![cfg(unix)]

use expectrl::Session;
use expectrl::process::unix::{Signal, WaitStatus};
use expectrl::session::{OsProcess, OsStream};
use std::process::Command;
use std::time::{Duration, Instant};

const WAIT: Duration = Duration::from_secs(10);
/// What crossterm 0.29 writes for LeaveAlternateScreen, DisableMouseCapture (all five
/// modes, reverse order of enabling) and cursor::Show.
const LEAVE_ALT: &str = "\x1b[?1049l";
const MOUSE_OFF: [&str; 5] = [
    "\x1b[?1006l",
    "\x1b[?1015l",
    "\x1b[?1003l",
    "\x1b[?1002l",
    "\x1b[?1000l",
];
const SHOW_CURSOR: &str = "\x1b[?25h";

struct Pty {
    session: Session<OsProcess, OsStream>,
    /// Everything the program wrote so far.
    out: Vec<u8>,
    eof: bool,
}

/// An empty configuration folder for the binary (no keys.ron), the same for every test.
fn config_dir() -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("antlab-pty-config-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary config folder");
    dir
}

/// `antlab tui --map maps/paper20.txt` in a 120×40 pty (set by `stty` before `exec`, so the
/// first frame already has that size); None when no pty can be opened at all.
fn spawn(test_panic: bool) -> Option<Pty> {
    spawn_with(test_panic, &config_dir())
}

/// [`spawn`] with `config` as `$XDG_CONFIG_HOME` (where `antlab/keys.ron` is read).
fn spawn_with(test_panic: bool, config: &std::path::Path) -> Option<Pty> {
    let mut cmd = Command::new("sh");
    cmd.arg("-c")
        .arg("stty cols 120 rows 40 && exec \"$0\" \"$@\"")
        .arg(env!("CARGO_BIN_EXE_antlab"))
        .args(["tui", "--map", "maps/paper20.txt"]);
    environment(&mut cmd, config);
    if test_panic {
        cmd.env("ANTLAB_TEST_PANIC", "1");
    }
    start(cmd)
}

/// The environment of every spawned workbench: its terminal type, colour, and never the
/// real user's keys.ron.
fn environment(cmd: &mut Command, config: &std::path::Path) {
    cmd.current_dir(env!("CARGO_MANIFEST_DIR"))
        .env("TERM", "xterm-256color")
        .env("XDG_CONFIG_HOME", config)
        .env_remove("ANTLAB_CONFIG_DIR")
        .env_remove("ANTLAB_TEST_PANIC")
        .env_remove("NO_COLOR");
}

fn start(cmd: Command) -> Option<Pty> {
    match Session::spawn(cmd) {
        Ok(session) => Some(Pty {
            session,
            out: Vec::new(),
            eof: false,
        }),
        Err(e) => {
            // Only a missing pty device is a reason to skip; anything else is a failure.
            if std::fs::OpenOptions::new()
                .read(true)
                .write(true)
                .open("/dev/ptmx")
                .is_err()
            {
                eprintln!("\n!!!!! SKIPPED: cannot open a pseudo-terminal here ({e}) !!!!!\n");
                return None;
            }
            panic!("spawning antlab in a pty failed: {e}");
        }
    }
}

impl Pty {
    /// Reads what is available (non-blocking); EIO means the child closed the pty.
    fn pump(&mut self) {
        let mut buf = [0u8; 8192];
        loop {
            match self.session.try_read(&mut buf) {
                Ok(0) => {
                    self.eof = true;
                    return;
                }
                Ok(n) => self.out.extend_from_slice(&buf[..n]),
                Err(e) if e.kind() == std::io::ErrorKind::WouldBlock => return,
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
                Err(_) => {
                    self.eof = true;
                    return;
                }
            }
        }
    }

    /// Waits until the output from `from` on contains `needle`.
    fn expect(&mut self, from: usize, needle: &str) {
        let deadline = Instant::now() + WAIT;
        while Instant::now() < deadline {
            self.pump();
            if find(&self.out[from.min(self.out.len())..], needle).is_some() {
                return;
            }
            if self.eof {
                break;
            }
            std::thread::sleep(Duration::from_millis(10));
        }
        panic!(
            "no {needle:?} within {WAIT:?}; output so far:\n{}",
            self.tail()
        );
    }

    /// The last part of the output, for failure messages.
    fn tail(&self) -> String {
        let from = self.out.len().saturating_sub(3000);
        String::from_utf8_lossy(&self.out[from..]).into_owned()
    }

    fn send(&mut self, bytes: &str) {
        use std::io::Write;
        self.session
            .write_all(bytes.as_bytes())
            .expect("write to the pty");
        self.session.flush().expect("flush the pty");
    }

    /// Reads until the program exits and returns its exit code.
    fn exit_code(&mut self) -> i32 {
        let deadline = Instant::now() + WAIT;
        while Instant::now() < deadline {
            self.pump();
            match self.session.get_process().status() {
                Ok(WaitStatus::Exited(_, code)) => {
                    // Whatever was still buffered in the pty.
                    std::thread::sleep(Duration::from_millis(50));
                    self.pump();
                    return code;
                }
                Ok(WaitStatus::Signaled(_, sig, _)) => {
                    panic!("killed by {sig:?}; output:\n{}", self.tail())
                }
                _ => std::thread::sleep(Duration::from_millis(10)),
            }
        }
        panic!(
            "antlab did not exit within {WAIT:?}; output:\n{}",
            self.tail()
        );
    }

    /// Waits for the first frame (the statistics panel's title) and returns where the
    /// output ends at that point.
    fn first_frame(&mut self) -> usize {
        self.expect(0, "statistics");
        self.out.len()
    }
}

fn find(hay: &[u8], needle: &str) -> Option<usize> {
    hay.windows(needle.len())
        .position(|w| w == needle.as_bytes())
}

/// The restore sequences all appear in `out[from..]`; returns where the last one ends.
fn assert_restored(out: &[u8], from: usize) -> usize {
    let tail = &out[from.min(out.len())..];
    let text = String::from_utf8_lossy(tail);
    let mut last = 0;
    for seq in [LEAVE_ALT, SHOW_CURSOR].into_iter().chain(MOUSE_OFF) {
        let at = find(tail, seq).unwrap_or_else(|| panic!("no {seq:?} after the end in {text:?}"));
        last = last.max(at + seq.len());
    }
    from + last
}

#[test]
fn a_panic_restores_the_terminal_before_its_message() {
    let Some(mut pty) = spawn(true) else { return };
    let mut mark = pty.first_frame();
    pty.send("n");
    pty.expect(mark, "one iteration");
    mark = pty.out.len();
    pty.send("!");
    let code = pty.exit_code();
    assert_ne!(code, 0, "a panic exits non-zero");
    assert_eq!(code, 101, "the standard panic exit code");
    let restored_at = assert_restored(&pty.out, mark);
    let message = find(&pty.out[mark..], "ANTLAB_TEST_PANIC test hook")
        .map(|i| mark + i)
        .unwrap_or_else(|| {
            panic!(
                "no panic message in {:?}",
                String::from_utf8_lossy(&pty.out[mark..])
            )
        });
    assert!(
        restored_at <= message,
        "the panic message comes after the whole restore (main screen, mouse off, cursor)"
    );
}

#[test]
fn without_the_variable_bang_does_nothing_and_q_quits_cleanly() {
    let Some(mut pty) = spawn(false) else { return };
    let mut mark = pty.first_frame();
    pty.send("!");
    pty.send("n");
    // The run advanced: `!` was no panic.
    pty.expect(mark, "one iteration");
    mark = pty.out.len();
    pty.send("q");
    assert_eq!(pty.exit_code(), 0);
    assert_restored(&pty.out, mark);
    assert!(find(&pty.out, "panicked").is_none());
}

#[test]
fn ctrl_c_quits_and_restores() {
    let Some(mut pty) = spawn(false) else { return };
    let mark = pty.first_frame();
    pty.send("\x03");
    assert_eq!(pty.exit_code(), 0);
    assert_restored(&pty.out, mark);
}

#[test]
fn sigterm_restores_and_exits_with_128_plus_15() {
    let Some(mut pty) = spawn(false) else { return };
    let mark = pty.first_frame();
    pty.session
        .get_process_mut()
        .signal(Signal::SIGTERM)
        .expect("send SIGTERM");
    assert_eq!(pty.exit_code(), 128 + 15);
    assert_restored(&pty.out, mark);
}

#[test]
fn sighup_restores_and_exits_with_128_plus_1() {
    let Some(mut pty) = spawn(false) else { return };
    let mark = pty.first_frame();
    pty.session
        .get_process_mut()
        .signal(Signal::SIGHUP)
        .expect("send SIGHUP");
    assert_eq!(pty.exit_code(), 128 + 1);
    assert_restored(&pty.out, mark);
}

#[test]
fn ctrl_l_redraws_the_whole_screen() {
    let Some(mut pty) = spawn(false) else { return };
    let mark = pty.first_frame();
    pty.send("\x0c");
    // ratatui's clear: erase the screen, then the frame again.
    pty.expect(mark, "\x1b[2J");
    let at = pty.out.len();
    pty.expect(mark, "statistics");
    assert!(at > mark);
    pty.send("q");
    assert_eq!(pty.exit_code(), 0);
}

#[test]
fn y_frees_the_mouse_for_copying_and_takes_it_back() {
    let Some(mut pty) = spawn(false) else { return };
    let mut mark = pty.first_frame();
    pty.send("Y");
    for seq in MOUSE_OFF {
        pty.expect(mark, seq);
    }
    mark = pty.out.len();
    pty.send("Y");
    pty.expect(mark, "\x1b[?1000h");
    pty.send("q");
    assert_eq!(pty.exit_code(), 0);
}

#[test]
fn a_colliding_keys_ron_is_reported_at_start_and_the_rest_applies() {
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::create_dir_all(dir.path().join("antlab")).expect("mkdir");
    std::fs::write(
        dir.path().join("antlab/keys.ron"),
        "{\"normal.run\": \"n\", \"screen.quit\": \"ctrl-q\"}",
    )
    .expect("write");
    let Some(mut pty) = spawn_with(false, dir.path()) else {
        return;
    };
    let mark = pty.first_frame();
    // (Words, not phrases: the frame's diff may move the cursor over an unchanged space.)
    pty.expect(0, "normal.step_iteration");
    pty.expect(0, "keeps");
    // The other override applies: q is no longer quit, ctrl-q is.
    pty.send("q");
    pty.send("n");
    pty.expect(mark, "one iteration");
    pty.send("\x11");
    assert_eq!(pty.exit_code(), 0);
}

#[test]
fn antlab_config_dir_names_the_folder_of_keys_ron_over_xdg() {
    // XDG_CONFIG_HOME's antlab/keys.ron unbinds nothing; ANTLAB_CONFIG_DIR's moves quit.
    let xdg = tempfile::tempdir().expect("temp dir");
    std::fs::create_dir_all(xdg.path().join("antlab")).expect("mkdir");
    std::fs::write(xdg.path().join("antlab/keys.ron"), "{}").expect("write");
    let mine = tempfile::tempdir().expect("temp dir");
    std::fs::write(
        mine.path().join("keys.ron"),
        "{\"screen.quit\": \"ctrl-q\"}",
    )
    .expect("write");
    let mut cmd = Command::new("sh");
    cmd.arg("-c")
        .arg("stty cols 120 rows 40 && exec \"$0\" \"$@\"")
        .arg(env!("CARGO_BIN_EXE_antlab"))
        .args(["tui", "--map", "maps/paper20.txt"]);
    environment(&mut cmd, xdg.path());
    cmd.env("ANTLAB_CONFIG_DIR", mine.path());
    let Some(mut pty) = start(cmd) else {
        return;
    };
    let mark = pty.first_frame();
    pty.send("q");
    pty.send("n");
    pty.expect(mark, "one iteration");
    pty.send("\x11");
    assert_eq!(pty.exit_code(), 0);
}

#[test]
fn ctrl_z_suspends_like_any_terminal_program_and_fg_resumes() {
    // A shell with job control in the pty, as a user has; antlab runs as its job.
    let mut cmd = Command::new("bash");
    cmd.args(["--norc", "--noprofile", "-i"]);
    environment(&mut cmd, &config_dir());
    cmd.env("PS1", "PROMPT> ");
    let Some(mut pty) = start(cmd) else { return };
    pty.expect(0, "PROMPT> ");
    pty.send(&format!(
        "stty cols 120 rows 40; {} tui --map maps/paper20.txt\n",
        env!("CARGO_BIN_EXE_antlab")
    ));
    let mut mark = pty.first_frame();
    pty.send("n");
    pty.expect(mark, "one iteration");
    mark = pty.out.len();
    pty.send("\x1a");
    // The terminal is given back (main screen, mouse off, cursor shown) and the shell
    // reports the job stopped.
    pty.expect(mark, "Stopped");
    assert_restored(&pty.out, mark);
    mark = pty.out.len();
    pty.send("fg\n");
    // Back on the alternate screen, redrawn whole, the run where it was.
    pty.expect(mark, "\x1b[?1049h");
    pty.expect(mark, "statistics");
    pty.expect(mark, "1/100");
    mark = pty.out.len();
    pty.send("q");
    pty.expect(mark, "PROMPT> ");
    assert_restored(&pty.out, mark);
    pty.send("exit\n");
    assert_eq!(pty.exit_code(), 0);
}

#[test]
fn typing_the_path_of_a_fifo_into_the_map_picker_never_freezes_the_workbench() {
    // A FIFO opened for reading waits for a writer: the workbench must neither open it
    // on its UI thread nor take it for a map.
    let dir = std::env::temp_dir().join(format!("antlab-pty-fifo-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    let fifo = dir.join("pipe.map");
    let _ = std::fs::remove_file(&fifo);
    let made = Command::new("mkfifo").arg(&fifo).status();
    if !made.is_ok_and(|s| s.success()) {
        eprintln!("\n!!!!! SKIPPED: mkfifo is not available here !!!!!\n");
        return;
    }
    let Some(mut pty) = spawn(false) else { return };
    let mut mark = pty.first_frame();
    // M, the first row ("type a path…"), Enter; only the status line is read back (a
    // frame writes only the cells that changed).
    let pause = || std::thread::sleep(Duration::from_millis(300));
    pty.send("M");
    pause();
    pty.send("\x1b[H");
    pause();
    pty.send("\r");
    pause();
    pty.send("\x15");
    pty.send(&fifo.display().to_string());
    pty.send("\r");
    pty.expect(mark, "FIFO");
    // Keys still act: a step, then q.
    mark = pty.out.len();
    pty.send("n");
    pty.expect(mark, "one iteration");
    pty.send("q");
    assert_eq!(pty.exit_code(), 0);
    let _ = std::fs::remove_dir_all(&dir);
}
