//! The event loop: one channel of `Tick | Key | Mouse | Resize | File | Job | Io | Signal`
//! events, one `update` per event, one draw per batch. Input, the file watcher and the
//! background jobs only send; the colony runs inside `Tick` within a frame budget, so a
//! burst of events never waits on it. The loop is the [`Host`] that runs the effects
//! `update` returns: file work and jobs on threads of their own (their reports come back
//! as events), the terminal's own actions (suspend, redraw, mouse capture) on the
//! terminal.

use super::app::App;
use super::effect::{Host, TerminalEffect};
use super::jobs::{Flags, Job, JobEvent, JobId};
use super::view;
use crate::preset::watch::FileWatcher;
use ratatui::crossterm::event as ct;
use ratatui::crossterm::{cursor, execute, terminal};
use ratatui::{Terminal, backend::CrosstermBackend};
use std::io::{self, Stdout};
use std::path::Path;
use std::sync::mpsc::{self, Receiver, RecvTimeoutError, Sender};
use std::time::{Duration, Instant};

pub use super::action::Event;
pub use crate::preset::watch::WatchEvent;

/// About 30 frames per second.
pub const TICK: Duration = Duration::from_millis(33);

type Term = Terminal<CrosstermBackend<Stdout>>;

/// Puts the terminal back: raw mode off, main screen, mouse capture off, cursor shown.
/// Safe to call twice.
pub fn restore_terminal() -> io::Result<()> {
    terminal::disable_raw_mode()?;
    execute!(
        io::stdout(),
        ct::DisableMouseCapture,
        terminal::LeaveAlternateScreen,
        cursor::Show
    )
}

/// Restores the terminal when dropped, so an early return or error leaves no raw mode.
struct Restore;

impl Drop for Restore {
    fn drop(&mut self) {
        let _ = restore_terminal();
    }
}

/// Raw mode, the alternate screen and (when `mouse`) mouse capture.
fn enter_terminal(mouse: bool) -> io::Result<()> {
    terminal::enable_raw_mode()?;
    execute!(io::stdout(), terminal::EnterAlternateScreen)?;
    if mouse {
        execute!(io::stdout(), ct::EnableMouseCapture)?;
    }
    Ok(())
}

/// [`enter_terminal`], and a panic hook that restores the terminal before the panic
/// message is printed (otherwise it is lost in the alternate screen).
fn setup_terminal() -> io::Result<Term> {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let _ = restore_terminal();
        previous(info);
    }));
    enter_terminal(true)?;
    Terminal::new(CrosstermBackend::new(io::stdout()))
}

/// Sends every terminal event into the loop's channel until the loop is gone.
fn spawn_input(tx: Sender<Event>) {
    std::thread::spawn(move || {
        loop {
            let ev = match ct::read() {
                Ok(ct::Event::Key(k)) => Event::Key(k),
                Ok(ct::Event::Mouse(m)) => Event::Mouse(m),
                Ok(ct::Event::Resize(w, h)) => Event::Resize(w, h),
                Ok(_) => continue,
                Err(_) => break,
            };
            if tx.send(ev).is_err() {
                break;
            }
        }
    });
}

/// Turns SIGTERM, SIGHUP and SIGINT into [`Event::Signal`] on the loop's channel, so the
/// loop ends normally and the terminal is restored (the default action would kill the
/// process in raw mode on the alternate screen). signal-hook rather than ctrlc: it tells
/// which signal came (the exit status is 128 + its number, as a shell expects), it can be
/// unregistered when the loop ends, and crossterm already depends on it.
fn spawn_signals(tx: Sender<Event>) -> io::Result<signal_hook::iterator::Handle> {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
    let mut signals = signal_hook::iterator::Signals::new([SIGTERM, SIGHUP, SIGINT])?;
    let handle = signals.handle();
    std::thread::spawn(move || {
        for sig in signals.forever() {
            if tx.send(Event::Signal(sig)).is_err() {
                break;
            }
        }
    });
    Ok(handle)
}

/// Starts watching the app's preset and map files; their changes arrive on `tx` as
/// [`Event::File`]. None (with the reason on the status line) when watching is impossible.
pub fn watch(app: &mut App, tx: &Sender<Event>) -> Option<FileWatcher> {
    let (wtx, wrx) = mpsc::channel::<WatchEvent>();
    let watcher = FileWatcher::new(app.preset_path(), app.map_path(), wtx);
    match watcher {
        Ok(w) => {
            let tx = tx.clone();
            // The watcher has its own channel type: forward into the loop's one channel.
            std::thread::spawn(move || {
                while let Ok(ev) = wrx.recv() {
                    if tx.send(Event::File(ev)).is_err() {
                        break;
                    }
                }
            });
            Some(w)
        }
        Err(e) => {
            app.dispatch(super::Action::Warn(format!(
                "not watching the preset and map files: {e}"
            )));
            None
        }
    }
}

/// The loop's side of the effects: the terminal, the watcher, the jobs' threads.
struct LoopHost {
    term: Term,
    tx: Sender<Event>,
    watcher: Option<FileWatcher>,
    flags: Flags,
    /// Warnings from effects, shown on the status line after the batch.
    warnings: Vec<String>,
    /// The file work under way: the loop waits for it (a while) before it ends, so a save
    /// just asked for is not cut short.
    io: Vec<std::thread::JoinHandle<()>>,
}

/// How long the end of the loop waits for file work still under way.
const IO_GRACE: Duration = Duration::from_secs(5);

impl LoopHost {
    /// Waits for the file work under way, at most [`IO_GRACE`] in all.
    fn finish_io(&mut self) {
        let deadline = Instant::now() + IO_GRACE;
        while self.io.iter().any(|t| !t.is_finished()) && Instant::now() < deadline {
            std::thread::sleep(Duration::from_millis(10));
        }
    }
}

impl Host for LoopHost {
    fn spawn(&mut self, job: Job) -> Option<super::action::Action> {
        let cancel = self.flags.add(job.id);
        let tx = self.tx.clone();
        super::jobs::spawn_thread(job, cancel, move |ev| {
            let _ = tx.send(Event::Job(ev));
        });
        None
    }

    fn cancel(&mut self, id: JobId) {
        self.flags.cancel(id);
    }

    /// File work on a thread of its own: a file that takes long to open never holds a
    /// frame (and a read that never ends holds only its thread).
    fn io(&mut self, work: super::effect::Io) -> Option<super::action::Action> {
        let tx = self.tx.clone();
        self.io.retain(|t| !t.is_finished());
        self.io.push(std::thread::spawn(move || {
            if let Some(report) = work() {
                let _ = tx.send(Event::Io(Box::new(report)));
            }
        }));
        None
    }

    fn terminal(&mut self, t: TerminalEffect) {
        let done = match t {
            TerminalEffect::Redraw => redraw(&mut self.term),
            TerminalEffect::MouseCapture(on) => {
                if on {
                    execute!(io::stdout(), ct::EnableMouseCapture)
                } else {
                    execute!(io::stdout(), ct::DisableMouseCapture)
                }
            }
            TerminalEffect::Suspend { mouse } => suspend(&mut self.term, mouse),
        };
        if let Err(e) = done {
            self.warnings.push(format!("terminal: {e}"));
        }
    }

    fn watch_map(&mut self, path: Option<&Path>) {
        if let Some(w) = self.watcher.as_mut()
            && let Err(e) = w.set_map(path)
        {
            self.warnings
                .push(format!("not watching the map file: {e}"));
        }
    }

    fn watch_preset(&mut self, path: Option<&Path>) {
        if let Some(w) = self.watcher.as_mut()
            && let Err(e) = w.set_preset(path)
        {
            self.warnings
                .push(format!("not watching the preset file: {e}"));
        }
    }
}

/// Ctrl-Z: the terminal back to the shell, stop like any terminal program (SIGTSTP, so
/// the shell's job control takes over), and on `fg` take the terminal again and redraw
/// everything, with mouse capture as it was.
fn suspend(term: &mut Term, mouse: bool) -> io::Result<()> {
    restore_terminal()?;
    // Stops here until SIGCONT. Without job control (an orphaned process group) the
    // kernel discards SIGTSTP and this returns at once: the screen simply comes back.
    signal_hook::low_level::raise(signal_hook::consts::SIGTSTP)?;
    enter_terminal(mouse)?;
    redraw(term)
}

/// Clears the screen and makes the next frame draw every cell. Not `Terminal::clear`: it
/// asks the terminal for the cursor position and waits for the answer, which the input
/// thread may read first (and a terminal that never answers stalls it for seconds).
fn redraw(term: &mut Term) -> io::Result<()> {
    execute!(io::stdout(), terminal::Clear(terminal::ClearType::All))?;
    // Both buffers blank, as the screen now is: the next draw writes everything drawn.
    term.swap_buffers();
    term.swap_buffers();
    Ok(())
}

/// Runs the workbench until the user quits or a signal ends it
/// ([`App::terminated_by`]). `watcher`, if any, sends into `tx`'s channel
/// (see [`watch`]); the app's effects retarget it when a file is saved under a new name.
pub fn run(
    app: &mut App,
    tx: Sender<Event>,
    events: Receiver<Event>,
    watcher: Option<FileWatcher>,
) -> io::Result<()> {
    let term = setup_terminal()?;
    let _restore = Restore;
    let mut host = LoopHost {
        term,
        tx: tx.clone(),
        watcher,
        flags: Flags::default(),
        warnings: Vec::new(),
        io: Vec::new(),
    };
    let size = host.term.size()?;
    app.apply(super::Action::Resize(size.width, size.height), &mut host);
    let signals = spawn_signals(tx.clone())?;
    spawn_input(tx);
    let mut next_tick = Instant::now();
    loop {
        host.term.draw(|f| view::draw(&*app, f))?;
        if app.should_quit() {
            break;
        }
        // Wait for the next event or the next frame, whichever comes first; then take
        // everything already queued, so a burst (a mouse drag) costs one frame.
        let wait = next_tick.saturating_duration_since(Instant::now());
        let mut batch = Vec::new();
        let mut ticked = match events.recv_timeout(wait) {
            Ok(ev) => {
                batch.push(ev);
                false
            }
            Err(RecvTimeoutError::Timeout) => true,
            Err(RecvTimeoutError::Disconnected) => break,
        };
        while let Ok(ev) = events.try_recv() {
            batch.push(ev);
        }
        if Instant::now() >= next_tick {
            ticked = true;
        }
        if ticked {
            batch.push(Event::Tick);
            next_tick = Instant::now() + TICK;
        }
        for ev in batch {
            if let Event::Job(JobEvent::Done { id, .. }) = &ev {
                host.flags.finished(*id);
            }
            if let Some(a) = app.action_of(ev) {
                app.apply(a, &mut host);
            }
        }
        let warnings: Vec<String> = host.warnings.drain(..).collect();
        for w in warnings {
            app.apply(super::Action::Warn(w), &mut host);
        }
    }
    signals.close();
    host.finish_io();
    drop(host);
    Ok(())
}

/// A channel for the loop: give the sender to the watcher, then pass both to [`run`].
pub fn channel() -> (Sender<Event>, Receiver<Event>) {
    mpsc::channel()
}
