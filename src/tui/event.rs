//! The event loop: one channel of `Tick | Key | Mouse | Resize | File` events, one
//! `update` per event, one draw per batch. Input and file watching only send; the colony
//! runs inside `Tick` within a frame budget, so a burst of events never waits on it.

use super::app::App;
use super::view;
use crate::preset::watch::FileWatcher;
use ratatui::crossterm::event::{self as ct, KeyEvent, MouseEvent};
use ratatui::crossterm::{cursor, execute, terminal};
use ratatui::{Terminal, backend::CrosstermBackend};
use std::io::{self, Stdout};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError, Sender};
use std::time::{Duration, Instant};

pub use crate::preset::watch::WatchEvent;

/// Everything the loop reacts to.
#[derive(Debug)]
pub enum Event {
    Tick,
    Key(KeyEvent),
    Mouse(MouseEvent),
    Resize(u16, u16),
    File(WatchEvent),
    /// SIGTERM, SIGHUP or SIGINT arrived (its number): quit now, restoring the terminal.
    Signal(i32),
}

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

/// Raw mode, alternate screen, mouse capture, and a panic hook that restores all three
/// before the panic message is printed (otherwise it is lost in the alternate screen).
fn setup_terminal() -> io::Result<Term> {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let _ = restore_terminal();
        previous(info);
    }));
    terminal::enable_raw_mode()?;
    execute!(
        io::stdout(),
        terminal::EnterAlternateScreen,
        ct::EnableMouseCapture
    )?;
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
            app.ui
                .warn(format!("not watching the preset and map files: {e}"));
            None
        }
    }
}

/// Runs the workbench until the user quits or a signal ends it
/// ([`App::terminated_by`]). `watcher`, if any, sends into `tx`'s channel
/// (see [`watch`]) and follows the map when it is saved under a new name.
pub fn run(
    app: &mut App,
    tx: Sender<Event>,
    events: Receiver<Event>,
    mut watcher: Option<FileWatcher>,
) -> io::Result<()> {
    let mut term = setup_terminal()?;
    let _restore = Restore;
    let size = term.size()?;
    app.update(super::Action::Resize(size.width, size.height));
    let signals = spawn_signals(tx.clone())?;
    spawn_input(tx);
    let mut next_tick = Instant::now();
    let mut watched_map = app.map_path().map(|p| p.to_path_buf());
    let mut watched_preset = app.preset_path().map(|p| p.to_path_buf());
    loop {
        term.draw(|f| view::draw(app, f))?;
        if app.should_quit() {
            break;
        }
        // Wait for the next event or the next frame, whichever comes first; then take
        // everything already queued, so a burst (a mouse drag) costs one frame.
        let wait = next_tick.saturating_duration_since(Instant::now());
        let mut ticked = match events.recv_timeout(wait) {
            Ok(ev) => {
                app.handle(ev);
                false
            }
            Err(RecvTimeoutError::Timeout) => true,
            Err(RecvTimeoutError::Disconnected) => break,
        };
        while let Ok(ev) = events.try_recv() {
            app.handle(ev);
        }
        if Instant::now() >= next_tick {
            ticked = true;
        }
        if ticked {
            app.handle(Event::Tick);
            next_tick = Instant::now() + TICK;
        }
        if let Some(w) = watcher
            .as_mut()
            .filter(|_| watched_map.as_deref() != app.map_path())
        {
            watched_map = app.map_path().map(|p| p.to_path_buf());
            if let Err(e) = w.set_map(watched_map.as_deref()) {
                app.ui.warn(format!("not watching the map file: {e}"));
            }
        }
        // A preset saved with `P` or loaded with `O` is the one watched from now on.
        if let Some(w) = watcher
            .as_mut()
            .filter(|_| watched_preset.as_deref() != app.preset_path())
        {
            watched_preset = app.preset_path().map(|p| p.to_path_buf());
            if let Err(e) = w.set_preset(watched_preset.as_deref()) {
                app.ui.warn(format!("not watching the preset file: {e}"));
            }
        }
    }
    signals.close();
    drop(term);
    Ok(())
}

/// A channel for the loop: give the sender to the watcher, then pass both to [`run`].
pub fn channel() -> (Sender<Event>, Receiver<Event>) {
    mpsc::channel()
}
