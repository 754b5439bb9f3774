//! The workbench driven as the terminal loop drives it: events through `App::handle`, and
//! frames drawn by the same function as the terminal, as text.

use antlab::grid::{Endpoints, Map, Problem, ProblemSpec};
use antlab::preset::Preset;
use antlab::tui::app::AppSetup;
use antlab::tui::{App, Event, export};
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers, MouseEvent, MouseEventKind};
use std::path::Path;

/// The workbench on the bundled map and preset, in colour (whatever `NO_COLOR` says), in a
/// `w × h` terminal.
pub fn app(w: u16, h: u16) -> App {
    sized(App::bundled(), w, h)
}

/// The workbench on the map file `map` (relative to the package root, as a user types it;
/// S and T placed) with the shipped msaaco preset and seed 1, in colour in a `w × h`
/// terminal.
pub fn app_on(map: &str, w: u16, h: u16) -> App {
    let preset = antlab::preset::builtin::builtin("msaaco").expect("shipped");
    app_on_with(map, preset, None, 1, w, h)
}

/// [`app_on`] with `preset` (read from `preset_path` when it has one) and `seed`.
pub fn app_on_with(
    map: &str,
    preset: Preset,
    preset_path: Option<&Path>,
    seed: u64,
    w: u16,
    h: u16,
) -> App {
    let problem = ProblemSpec {
        map: Some(map.into()),
        ..ProblemSpec::default()
    }
    .load(Endpoints::Place)
    .expect("the map loads");
    let setup = AppSetup {
        problem,
        config: preset.config(),
        seed,
        preset,
        preset_path: preset_path.map(Path::to_path_buf),
    };
    sized(App::new(setup).expect("valid"), w, h)
}

/// The workbench on `map` (not from a file, named `name`; S and T placed) with the shipped
/// msaaco preset, in colour in a `w × h` terminal.
pub fn app_on_unsaved(map: Map, name: &str, w: u16, h: u16) -> App {
    let preset = antlab::preset::builtin::builtin("msaaco").expect("shipped");
    let mut setup = AppSetup::bundled(preset);
    setup.problem = Problem::unsaved(map, name).expect("room for S and T");
    sized(App::new(setup).expect("valid"), w, h)
}

/// `a` in colour in a `w × h` terminal.
pub fn sized(mut a: App, w: u16, h: u16) -> App {
    a.ui.color = true;
    a.handle(Event::Resize(w, h));
    a
}

/// The frame at the app's terminal size, as text.
pub fn frame(a: &App) -> String {
    let (w, h) = a.ui.size;
    frame_at(a, w, h)
}

/// The frame drawn at `w × h`, as text.
pub fn frame_at(a: &App, w: u16, h: u16) -> String {
    export::to_text(&export::render_buffer(a, w, h))
}

/// Presses `code` `n` times.
pub fn press_n(a: &mut App, code: KeyCode, n: usize) {
    for _ in 0..n {
        a.press(code);
    }
}

/// Ctrl and the letter `c`.
pub fn ctrl(a: &mut App, c: char) {
    a.handle(Event::Key(KeyEvent::new(
        KeyCode::Char(c),
        KeyModifiers::CONTROL,
    )));
}

/// A mouse event at terminal cell (`x`, `y`), no modifier held.
pub fn mouse(kind: MouseEventKind, x: u16, y: u16) -> Event {
    Event::Mouse(MouseEvent {
        kind,
        column: x,
        row: y,
        modifiers: KeyModifiers::NONE,
    })
}

/// Chooses the parameter `name` in the panel with the arrow keys, as a user would.
pub fn select(a: &mut App, name: &str) {
    let names = antlab::colony::Config::NAMES;
    // Down wraps at the end of the panel, so a few rounds reach any row.
    for _ in 0..4 * names.len() {
        if names.get(a.ui.selected) == Some(&name) {
            return;
        }
        a.press(KeyCode::Down);
    }
    panic!("{name} is not in the panel");
}

/// Types `value` into the parameter `name` with the keys: select it, Enter, replace, Enter.
pub fn type_param(a: &mut App, name: &str, value: &str) {
    select(a, name);
    a.press(KeyCode::Enter);
    press_n(a, KeyCode::Backspace, 30);
    a.type_str(value);
    a.press(KeyCode::Enter);
}

/// Replaces a prompt's prefilled text with `s` (without Enter).
pub fn retype(a: &mut App, s: &str) {
    press_n(a, KeyCode::Backspace, 300);
    a.type_str(s);
}

/// `N`, then frames until the run ends: the interactive path, budget and all.
pub fn run_to_end(a: &mut App) {
    a.press(KeyCode::Char('N'));
    for _ in 0..100_000 {
        if a.colony().is_finished() {
            return;
        }
        a.handle(Event::Tick);
    }
    panic!("the run did not finish");
}

/// Runs `effects` the way the event loop does for jobs: each on its own thread, reporting
/// on `tx` (cancels set the job's flag); the other effects are dropped.
pub fn host_jobs(
    effects: Vec<antlab::tui::effect::Effect>,
    flags: &mut antlab::tui::jobs::Flags,
    tx: &std::sync::mpsc::Sender<Event>,
) {
    use antlab::tui::effect::Effect;
    for e in effects {
        match e {
            Effect::Spawn(job) => {
                let flag = flags.add(job.id);
                let tx = tx.clone();
                antlab::tui::jobs::spawn_thread(job, flag, move |ev| {
                    let _ = tx.send(Event::Job(ev));
                });
            }
            Effect::Cancel(id) => flags.cancel(id),
            _ => {}
        }
    }
}
