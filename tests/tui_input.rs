//! What keys and the mouse do, as a user meets them: on a terminal too small for the
//! workbench only quitting acts, and the hints name the key that works where they are
//! shown.

use crate::common::tui::{app, frame, mouse, sized};
use antlab::tui::App;
use antlab::tui::mode::Mode;
use ratatui::crossterm::event::{KeyCode, MouseButton, MouseEventKind};

#[test]
fn below_the_minimum_size_no_key_but_quit_acts() {
    let mut a = app(70, 20);
    assert!(frame(&a).contains("too small"), "{}", frame(&a));
    for key in ['n', 'N', ' ', '.', 'e', 'p', 'A', '1', 'X', 'M', '?'] {
        a.press(KeyCode::Char(key));
    }
    a.press(KeyCode::Enter);
    a.press(KeyCode::Right);
    assert_eq!(a.colony().iterations_done(), 0, "n stepped the run");
    assert_eq!(a.colony().moves(), 0);
    assert_eq!(a.ui.mode, Mode::Normal, "a key opened something unseen");
    assert!(!a.ui.running());
    assert!(!a.ui.overlays.heat);
    assert!(a.reference().is_none());
    assert!(a.ui.jobs.iter().all(|j| !j.what.contains("verdict")));
    a.press(KeyCode::Char('q'));
    assert!(a.should_quit(), "q quits");
}

#[test]
fn below_the_minimum_size_the_quit_question_is_shown_and_answered() {
    // Edit at full size, shrink the terminal, quit: the notice asks, y answers.
    let mut a = app(120, 40);
    a.press(KeyCode::Char('e'));
    a.press(KeyCode::Char('l'));
    a.press(KeyCode::Char('x'));
    a.press(KeyCode::Enter);
    let mut a = sized(a, 70, 20);
    a.press(KeyCode::Char('q'));
    assert!(!a.should_quit(), "unsaved edits: it asks first");
    let f = frame(&a);
    assert!(
        f.contains("too small") && f.contains("unsaved map edits"),
        "{f}"
    );
    a.press(KeyCode::Char('n'));
    assert_eq!(a.ui.mode, Mode::Normal, "n answers: not quitting");
    assert_eq!(a.colony().iterations_done(), 0);
    a.press(KeyCode::Char('q'));
    a.press(KeyCode::Char('y'));
    assert!(a.should_quit());
}

/// A click on a map cell in normal mode at (`x`, `y`) of a 120×40 frame.
fn click_map(a: &mut App) {
    let (x, y) = a.viewport().screen_of(a.start()).expect("S is on screen");
    a.handle(mouse(MouseEventKind::Down(MouseButton::Left), x + 2, y));
    a.handle(mouse(MouseEventKind::Up(MouseButton::Left), x + 2, y));
}

#[test]
fn a_click_on_the_map_names_the_key_that_enters_edit_mode() {
    let mut a = app(120, 40);
    click_map(&mut a);
    let m = a.ui.message.text.clone();
    assert!(m.contains("press e to edit the map"), "{m}");
    // The key it names does it.
    a.press(KeyCode::Char('e'));
    assert_eq!(a.ui.mode, Mode::Edit);
    // With edit mode on another key (keys.ron), the hint follows.
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::write(
        dir.path().join(antlab::tui::keymap::config::FILE),
        "{\"screen.edit\": \"ctrl-e\"}",
    )
    .expect("write");
    let loaded =
        antlab::tui::keymap::config::load(dir.path(), &antlab::tui::keymap::Keymap::defaults())
            .expect("parses")
            .expect("a file");
    let mut b = app(120, 40);
    b.set_keymap(loaded.keymap);
    click_map(&mut b);
    let m = b.ui.message.text.clone();
    assert!(m.contains("press ctrl-e to edit the map"), "{m}");
}

#[test]
fn a_bad_value_is_reported_at_its_own_column() {
    // In keys.ron: at the key that does not parse, not at the binding's name.
    let keys = "{\n  \"normal.run\": \"ctrl-qq\",\n}\n";
    let err = antlab::tui::keymap::config::parse(
        keys,
        "keys.ron",
        &antlab::tui::keymap::Keymap::defaults(),
    )
    .expect_err("ctrl-qq is no key");
    assert_eq!(err.position(), Some((2, 17)), "{err}");
    assert_eq!(&keys.lines().nth(1).unwrap()[16..17], "\"");
    // In a preset: at the `x` of `beta: x7.0`, not the blank before it.
    let preset = "(\n  params: (beta: x7.0),\n)\n";
    let err = antlab::preset::Preset::parse(preset, "p.ron").expect_err("x7.0 is no number");
    assert_eq!(err.position(), Some((2, 18)), "{err}");
    assert_eq!(&preset.lines().nth(1).unwrap()[17..18], "x");
}
