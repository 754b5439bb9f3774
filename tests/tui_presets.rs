//! Presets from the workbench, driven with keys through `App::handle`: `P` saves the
//! running parameters and seed, `O` picks another preset and applies it like a live reload;
//! the watcher's echo of our own save changes nothing; bad paths write nothing.

use crate::common::files_in;
use crate::common::tui::sized;
use antlab::preset::Preset;
use antlab::tui::app::AppSetup;
use antlab::tui::mode::{PickerKind, PresetEntry};
use antlab::tui::{App, Event, WatchEvent};
use ratatui::crossterm::event::KeyCode;
use std::path::{Path, PathBuf};

fn app_with(preset_path: Option<&Path>) -> App {
    let preset = match preset_path {
        Some(p) => Preset::load(p).expect("test preset loads"),
        None => antlab::preset::builtin::builtin("msaaco").expect("shipped"),
    };
    let mut setup = AppSetup::bundled(preset);
    setup.preset_path = preset_path.map(Path::to_path_buf);
    sized(App::new(setup).expect("valid"), 120, 40)
}

/// `P`, replace the prefilled path with `path`, Enter.
fn save_as(a: &mut App, path: &str) {
    a.press(KeyCode::Char('P'));
    for _ in 0..300 {
        a.press(KeyCode::Backspace);
    }
    a.type_str(path);
    a.press(KeyCode::Enter);
}

/// `O`, move to the entry `want`, Enter.
fn pick(a: &mut App, want: &PresetEntry) {
    a.press(KeyCode::Char('O'));
    let entries = presets(a);
    let i = entries
        .iter()
        .position(|e| e == want)
        .unwrap_or_else(|| panic!("{want:?} not in {entries:?}"));
    for _ in 0..entries.len() {
        a.press(KeyCode::Up);
    }
    for _ in 0..i {
        a.press(KeyCode::Down);
    }
    a.press(KeyCode::Enter);
}

/// The preset picker's rows (it must be open).
fn presets(a: &App) -> Vec<PresetEntry> {
    match a.ui.mode.picker().map(|p| &p.kind) {
        Some(PickerKind::Presets(e)) => e.clone(),
        other => panic!("the preset picker is not open: {other:?}"),
    }
}

#[test]
fn p_saves_the_running_values_and_seed_and_the_echo_changes_nothing() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut a = app_with(None);
    // A shipped preset: the path offered is presets/my-<name>.ron (never the shipped file).
    a.press(KeyCode::Char('P'));
    assert_eq!(
        a.ui.mode.prompt().map(|p| p.text.as_str()),
        Some("presets/my-msaaco.ron")
    );
    a.press(KeyCode::Esc);
    a.set_param("a", "2.5");
    a.press(KeyCode::Char('R')); // seed 2
    a.press(KeyCode::Char('n'));
    let path = dir.path().join("mine.ron");
    save_as(&mut a, &path.display().to_string());
    assert!(!a.ui.message.error, "{}", a.ui.message.text);
    assert!(
        a.ui.message.text.contains(&path.display().to_string()),
        "{}",
        a.ui.message.text
    );
    let saved = Preset::load(&path).expect("the saved preset loads");
    assert_eq!(saved.name, "mine");
    assert_eq!(saved.seed, Some(2));
    assert_eq!(&saved.config(), a.colony().config());
    assert_eq!(a.preset_path(), Some(path.as_path()));
    assert_eq!(a.preset_name(), "mine");
    // Now the loaded file is what `P` offers.
    a.press(KeyCode::Char('P'));
    assert_eq!(
        a.ui.mode.prompt().map(|p| p.text.clone()),
        Some(path.display().to_string())
    );
    a.press(KeyCode::Enter);
    let message = a.ui.message.clone();
    // The watcher brings our own save back: no reload, no message, no restart.
    let done = a.colony().iterations_done();
    a.handle(Event::File(WatchEvent::Preset(Ok(saved.clone()))));
    assert_eq!(a.ui.message, message);
    assert_eq!(a.colony().iterations_done(), done);
    // A real change afterwards still applies live.
    let mut edited = saved.clone();
    edited.params.a = 3.0;
    a.handle(Event::File(WatchEvent::Preset(Ok(edited))));
    assert_eq!(a.colony().config().params.a, 3.0);
    assert_eq!(a.colony().iterations_done(), done, "numbers apply live");
}

#[test]
fn p_refuses_a_directory_or_an_unwritable_path_and_writes_nothing() {
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::write(dir.path().join("plain.txt"), "x").expect("write");
    let before = files_in(dir.path());
    let mut a = app_with(None);
    for bad in [
        dir.path().to_path_buf(),
        dir.path().join("no-such-dir").join("p.ron"),
        dir.path().join("plain.txt").join("p.ron"),
    ] {
        save_as(&mut a, &bad.display().to_string());
        assert!(a.ui.message.error, "{bad:?}: {}", a.ui.message.text);
        assert!(
            a.ui.message.text.contains("preset not saved"),
            "{}",
            a.ui.message.text
        );
        assert_eq!(a.preset_path(), None);
    }
    assert_eq!(files_in(dir.path()), before, "nothing written");
}

#[test]
fn o_picks_shipped_presets_and_files_and_a_broken_file_keeps_the_values() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mine = dir.path().join("mine.ron");
    let other = dir.path().join("other.ron");
    let broken = dir.path().join("broken.ron");
    std::fs::write(&mine, "(name: \"mine\", params: (a: 2.5))\n").expect("write");
    std::fs::write(&other, "(name: \"other\", params: (a: 1.5, beta: 6.0))\n").expect("write");
    std::fs::write(&broken, "(name: \"broken\",\n params: (rho: 7.0))\n").expect("write");
    let mut a = app_with(Some(&mine));
    a.press(KeyCode::Char('O'));
    let entries = presets(&a);
    let selected = a.ui.mode.picker().expect("open").selected;
    for (name, _) in antlab::preset::builtin::BUILTIN {
        assert!(entries.contains(&PresetEntry::Shipped(name)), "{name}");
    }
    for f in [&broken, &mine, &other] {
        assert!(entries.contains(&PresetEntry::File(f.clone())), "{f:?}");
    }
    assert!(
        entries.contains(&PresetEntry::File(PathBuf::from("presets/aco.ron"))),
        "the presets/ directory beside the working directory"
    );
    assert_eq!(
        entries[selected],
        PresetEntry::File(mine.clone()),
        "the loaded preset is chosen"
    );
    // Esc cancels.
    a.press(KeyCode::Down);
    a.press(KeyCode::Esc);
    assert!(a.ui.mode.picker().is_none());
    assert_eq!(a.colony().config().params.a, 2.5);
    a.press(KeyCode::Char('n'));
    // A broken file: its error with file:line:col, the values kept.
    pick(&mut a, &PresetEntry::File(broken.clone()));
    assert!(a.ui.message.error);
    assert!(
        a.ui.message.text.contains("broken.ron:2:"),
        "{}",
        a.ui.message.text
    );
    assert_eq!(a.colony().config().params.rho, 0.2);
    assert_eq!(a.preset_path(), Some(mine.as_path()));
    // Numbers only: applied live, no restart; the file becomes the watched preset.
    pick(&mut a, &PresetEntry::File(other.clone()));
    assert!(!a.ui.message.error, "{}", a.ui.message.text);
    assert_eq!(a.colony().config().params.beta, 6.0);
    assert_eq!(a.colony().iterations_done(), 1, "no restart");
    assert_eq!(a.preset_path(), Some(other.as_path()));
    assert_eq!(a.preset_name(), "other");
    // A shipped preset with other switches: restart with the same seed.
    let seed = a.colony().seed();
    pick(&mut a, &PresetEntry::Shipped("aco3"));
    assert_eq!(
        a.colony().config(),
        &antlab::preset::builtin::builtin("aco3")
            .expect("shipped")
            .config()
    );
    assert_eq!(a.colony().iterations_done(), 0, "a switch restarts");
    assert_eq!(a.colony().seed(), seed);
    assert!(
        a.ui.message.text.contains("same seed"),
        "{}",
        a.ui.message.text
    );
    assert_eq!(
        a.preset_path(),
        None,
        "a shipped preset has no file to watch"
    );
}
