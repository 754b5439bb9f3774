//! The palette: `:` lists every action of the keymap by name and help text with its key,
//! filters as one types, and Enter runs the chosen action as its key would.

use crate::common::tui::{app, frame};
use antlab::tui::keymap::Key;
use antlab::tui::mode::{Base, Mode};
use antlab::tui::palette;
use ratatui::crossterm::event::KeyCode;

fn query(a: &antlab::tui::App) -> Option<String> {
    match &a.ui.mode {
        Mode::Palette { palette, .. } => Some(palette.query.clone()),
        _ => None,
    }
}

#[test]
fn typing_finds_an_action_by_what_it_does_and_enter_runs_it() {
    let mut a = app(80, 24);
    let heat = a.ui.overlays.heat;
    a.type_str(":");
    assert_eq!(query(&a).as_deref(), Some(""), "`:` opens the palette");
    a.type_str("pheromone");
    let text = frame(&a);
    assert!(text.contains("screen.heat"), "{text}");
    assert!(text.contains("pheromone heat"), "{text}");
    assert!(text.contains("1 of "), "one action matches: {text}");
    a.press(KeyCode::Enter);
    assert_eq!(a.ui.mode, Mode::Normal, "the palette closes");
    assert_ne!(a.ui.overlays.heat, heat, "Enter ran what `p` runs");
}

#[test]
fn letters_are_typed_not_run_and_esc_runs_nothing() {
    let mut a = app(80, 24);
    a.type_str(":quit");
    assert_eq!(query(&a).as_deref(), Some("quit"), "q is typed, not run");
    assert!(!a.ui.quit);
    a.press(KeyCode::Backspace);
    assert_eq!(query(&a).as_deref(), Some("qui"));
    a.press(KeyCode::Esc);
    assert_eq!(a.ui.mode, Mode::Normal);
    assert!(!a.ui.quit, "Esc closes the palette and runs nothing");
}

#[test]
fn the_arrows_choose_among_the_matches() {
    let mut a = app(80, 24);
    a.type_str(":save map");
    let shown: Vec<String> = palette::shown(a.keymap(), Base::Normal, "save map")
        .iter()
        .map(|b| b.full_name())
        .collect();
    assert_eq!(shown, ["screen.save_map", "screen.save_map_as"]);
    a.press(KeyCode::Down);
    a.press(KeyCode::Down);
    match &a.ui.mode {
        Mode::Palette { palette, .. } => assert_eq!(palette.selected, 1, "held at the last"),
        other => panic!("{other:?}"),
    }
    // Save as asks for a file name: the prompt the W key opens.
    a.press(KeyCode::Enter);
    assert!(matches!(a.ui.mode, Mode::Prompt { .. }), "{:?}", a.ui.mode);
}

#[test]
fn it_lists_every_action_of_the_mode_it_was_opened_in_with_the_keys_in_force() {
    let base = antlab::tui::keymap::Keymap::defaults();
    let (keymap, dropped) =
        base.with_overrides(&[("normal.run".into(), vec![Key::parse("ctrl-r").unwrap()])]);
    assert!(dropped.is_empty(), "{dropped:?}");
    let mut a = app(160, 50);
    a.set_keymap(keymap);
    let all = palette::actions(a.keymap(), Base::Normal);
    let named = |scope: &str| {
        a.keymap()
            .bindings()
            .iter()
            .filter(|b| b.scope.name() == scope && !b.help.is_empty())
            .count()
    };
    assert_eq!(
        all.len(),
        named("global") + named("normal") + named("screen") - 1,
        "every action of normal mode but the palette's own"
    );
    a.type_str(":run");
    let text = frame(&a);
    assert!(
        text.lines()
            .any(|l| l.contains("ctrl-r") && l.contains("normal.run")),
        "the key in force is shown: {text}"
    );
}

#[test]
fn palette_at_80x24() {
    let mut a = app(80, 24);
    a.type_str(":save");
    insta::assert_snapshot!(frame(&a));
}
