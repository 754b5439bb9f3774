//! Snapshots of whole workbench frames (TestBackend, 120×40, seed 1), drawn by the same
//! function as the terminal and printed as text; colour is asserted separately where it
//! carries meaning (the heat map). Review a changed snapshot like code.

use crate::common::tui::{app, app_on_unsaved, frame, frame_at, press_n};
use antlab::colony::{Colony, Config};
use antlab::fsio::SourceError;
use antlab::grid::{Grid, Map, Pos};
use antlab::preset::Preset;
use antlab::tui::view::map::{HEAT_COLORS, HEAT_RAMP};
use antlab::tui::{Action, App, export};
use ratatui::crossterm::event::KeyCode;
use ratatui::style::Color;

const W: u16 = 120;
const H: u16 = 40;

#[test]
fn start_screen_default_map() {
    insta::assert_snapshot!(frame(&app(W, H)));
}

#[test]
fn after_10_iterations_with_pheromone_overlay() {
    let mut a = app(W, H);
    a.press(KeyCode::Char('p'));
    press_n(&mut a, KeyCode::Char('n'), 10);
    assert_eq!(a.colony().iterations_done(), 10);
    insta::assert_snapshot!(frame(&a));
}

#[test]
fn heat_cells_are_coloured_by_level() {
    let mut a = app(W, H);
    a.press(KeyCode::Char('p'));
    a.press(KeyCode::Char('b')); // hide the best path so its cells show their heat
    press_n(&mut a, KeyCode::Char('n'), 10);
    let buf = export::render_buffer(&a, W, H);
    let vp = a.viewport();
    let levels = antlab::tui::view::map::heat_levels(&a);
    let g = &a.map().grid;
    // The cell with the most pheromone (the largest τ entering a cell) is on the top level
    // and shows the hottest glyph in red (S and T show their letters, so among the others).
    let tau = a.map_colony().cell_pheromone();
    assert_eq!(levels.iter().max(), Some(&8), "the scale reaches its top");
    let shown = |i: usize| g.is_free_index(i) && g.pos(i) != a.start() && g.pos(i) != a.target();
    let hot = (0..g.len())
        .filter(|&i| shown(i))
        .max_by(|&i, &j| tau[i].total_cmp(&tau[j]))
        .expect("free cells");
    let top = (0..g.len()).filter(|&i| shown(i)).map(|i| levels[i]).max();
    assert_eq!(Some(levels[hot]), top);
    let (x, y) = vp.screen_of(g.pos(hot)).expect("on screen");
    assert_eq!(buf[(x, y)].fg, HEAT_COLORS[levels[hot] as usize - 1]);
    assert_eq!(
        buf[(x, y)].symbol(),
        HEAT_RAMP[levels[hot] as usize - 1].to_string()
    );
    // Every free cell's colour matches its level.
    let mut seen = std::collections::BTreeSet::new();
    for i in (0..g.len()).filter(|&i| g.is_free_index(i) && levels[i] > 0) {
        let p = g.pos(i);
        if p == a.start() || p == a.target() {
            continue;
        }
        let (x, y) = vp.screen_of(p).expect("whole map on screen");
        assert_eq!(
            buf[(x, y)].fg,
            HEAT_COLORS[levels[i] as usize - 1],
            "cell {p}"
        );
        assert_eq!(
            buf[(x, y)].symbol(),
            HEAT_RAMP[levels[i] as usize - 1].to_string(),
            "cell {p}"
        );
        seen.insert(levels[i]);
    }
    assert!(seen.len() >= 3, "a ramp of levels, got {seen:?}");
    // Obstacles keep their own colour.
    let wall = (0..g.len())
        .find(|&i| !g.is_free_index(i))
        .expect("the map has walls");
    let (x, y) = vp.screen_of(g.pos(wall)).expect("on screen");
    assert_eq!(buf[(x, y)].fg, Color::Gray);
}

#[test]
fn no_color_drops_colours_but_keeps_glyphs() {
    let mut a = app(W, H);
    a.ui.color = false;
    a.press(KeyCode::Char('p'));
    press_n(&mut a, KeyCode::Char('n'), 3);
    let buf = export::render_buffer(&a, W, H);
    assert!(
        buf.content()
            .iter()
            .all(|c| c.fg == Color::Reset && c.bg == Color::Reset)
    );
    let mut coloured = a;
    coloured.ui.color = true;
    assert_eq!(export::to_text(&buf), frame_at(&coloured, W, H));
}

#[test]
fn mid_iteration_with_ants_and_candidates() {
    let mut a = app(W, H);
    press_n(&mut a, KeyCode::Char('n'), 2);
    press_n(&mut a, KeyCode::Char('m'), 5);
    press_n(&mut a, KeyCode::Char('.'), 7);
    assert!(a.colony().in_iteration());
    let m = a.colony().next_move().expect("an ant is walking");
    assert_eq!(m.ant, 5);
    insta::assert_snapshot!(frame(&a));
}

fn full_run_k20(variant_key: char) -> String {
    let mut a = app(W, H);
    a.press(KeyCode::Char(variant_key));
    a.set_param("iterations", "20");
    a.finish_now();
    assert!(a.colony().is_finished());
    assert_eq!(a.colony().iterations_done(), 20);
    frame(&a)
}

#[test]
fn variant_aco_full_run_k20() {
    insta::assert_snapshot!(full_run_k20('1'));
}

#[test]
fn variant_aco1_full_run_k20() {
    insta::assert_snapshot!(full_run_k20('2'));
}

#[test]
fn variant_aco2_full_run_k20() {
    insta::assert_snapshot!(full_run_k20('3'));
}

#[test]
fn variant_aco3_full_run_k20() {
    insta::assert_snapshot!(full_run_k20('4'));
}

#[test]
fn variant_msaaco_full_run_k20() {
    insta::assert_snapshot!(full_run_k20('5'));
}

#[test]
fn edit_mode_with_cursor() {
    let mut a = app(W, H);
    a.press(KeyCode::Char('e'));
    press_n(&mut a, KeyCode::Char('j'), 12);
    press_n(&mut a, KeyCode::Char('l'), 4);
    assert_eq!(a.ui.editor.cursor, Pos::new(12, 4));
    let text = frame(&a);
    // SPEC 1: n = r·cols + c + 1, x = c + 0.5, y = rows − 1 − r + 0.5.
    assert!(text.contains("n=245 (4.5, 7.5)"), "{text}");
    insta::assert_snapshot!(text);
}

#[test]
fn help_overlay() {
    let mut a = app(W, H);
    a.press(KeyCode::Char('?'));
    insta::assert_snapshot!(frame(&a));
}

#[test]
fn too_small_terminal() {
    let mut a = app(W, H);
    a.dispatch(Action::Resize(60, 20));
    insta::assert_snapshot!(frame_at(&a, 60, 20));
}

#[test]
fn parameter_refused() {
    let mut a = app(W, H);
    press_n(&mut a, KeyCode::Down, 4); // rho
    a.press(KeyCode::Enter);
    press_n(&mut a, KeyCode::Backspace, 5);
    a.type_str("1.5");
    a.press(KeyCode::Enter);
    assert_eq!(
        a.colony().config().params.rho,
        0.2,
        "a refused value is never applied"
    );
    assert!(a.ui.message.error);
    insta::assert_snapshot!(frame(&a));
}

/// A 100×100 map of pillars with a few long walls, S and T in opposite corners.
fn map_100() -> Map {
    let mut g = Grid::new(100, 100);
    for r in 0..100 {
        for c in 0..100 {
            let pillar = r % 6 == 3 && c % 6 == 3;
            let wall = (r == 30 && c < 80) || (c == 60 && r > 40) || (r == 70 && c > 20 && c < 95);
            g.set_blocked(Pos::new(r, c), pillar || wall);
        }
    }
    g.set_blocked(Pos::new(99, 99), false);
    Map::new(g, Some(Pos::new(0, 0)), Some(Pos::new(99, 99)))
}

fn app_100() -> App {
    app_on_unsaved(map_100(), "pillars100", W, H)
}

#[test]
fn map_100x100_scrolled() {
    let mut a = app_100();
    a.press(KeyCode::Char('e'));
    press_n(&mut a, KeyCode::Char('J'), 6);
    press_n(&mut a, KeyCode::Char('L'), 5);
    assert_eq!(a.ui.editor.cursor, Pos::new(60, 50));
    let vp = a.viewport();
    assert!(vp.row > 0 && vp.col > 0, "scrolled: {vp:?}");
    assert!(vp.shows(Pos::new(60, 50)));
    insta::assert_snapshot!(frame(&a));
}

#[test]
fn map_100x100_zoomed_out() {
    let mut a = app_100();
    a.press(KeyCode::Char('z'));
    assert_eq!(a.viewport().cell_w, 1);
    insta::assert_snapshot!(frame(&a));
}

#[test]
fn preset_error_in_status_line() {
    let mut a = app(W, H);
    press_n(&mut a, KeyCode::Char('n'), 2);
    let err = Preset::parse("(params: (rho: 1.5))", "presets/mine.ron").unwrap_err();
    a.apply_preset(Err(err));
    assert_eq!(
        a.colony().config(),
        &Config::default(),
        "last good values keep running"
    );
    assert!(a.ui.message.error);
    assert!(
        a.ui.message.text.contains("presets/mine.ron:1:"),
        "{}",
        a.ui.message.text
    );
    insta::assert_snapshot!(frame(&a));
}

#[test]
fn preset_reloaded_live_changed_a_parameter() {
    let mut a = app(W, H);
    press_n(&mut a, KeyCode::Char('n'), 3);
    let text = "(name: \"msaaco\", params: (a: 2.5, beta: 6.0))";
    a.apply_preset(Preset::parse(text, "presets/mine.ron"));
    assert_eq!(a.colony().config().params.a, 2.5);
    assert_eq!(a.colony().config().params.beta, 6.0);
    assert_eq!(
        a.colony().iterations_done(),
        3,
        "numbers apply live, no restart"
    );
    insta::assert_snapshot!(frame(&a));
}

#[test]
fn preset_with_a_switch_change_restarts_same_seed() {
    let mut a = app(W, H);
    press_n(&mut a, KeyCode::Char('n'), 3);
    let text = "(strategies: (direction_guidance: false))";
    a.apply_preset(Preset::parse(text, "p.ron"));
    assert_eq!(a.colony().iterations_done(), 0);
    assert_eq!(a.colony().seed(), 1);
    assert!(
        a.ui.message.text.contains("restarted"),
        "{}",
        a.ui.message.text
    );
    let e: Result<Preset, SourceError> = Err(SourceError::File {
        file: "p.ron".into(),
        message: "gone".into(),
    });
    a.apply_preset(e);
    assert!(!a.colony().config().strategies.direction_guidance);
    // The colony is the same as one built directly with that config and seed.
    let mut direct = Colony::new(
        &a.map().grid,
        a.start(),
        a.target(),
        a.colony().config().clone(),
        1,
    )
    .expect("valid");
    direct.step(antlab::colony::Grain::Iteration);
    a.press(KeyCode::Char('n'));
    assert_eq!(
        a.colony().best().map(|b| b.length),
        direct.best().map(|b| b.length)
    );
}

/// The frame of `a` after a resize to `w`×`h`.
fn resized_frame(a: &mut App, w: u16, h: u16) -> String {
    a.dispatch(Action::Resize(w, h));
    frame_at(a, w, h)
}

#[test]
fn help_overlay_at_160x50_shows_every_key_at_once() {
    let mut a = App::bundled();
    a.press(KeyCode::Char('?'));
    let text = resized_frame(&mut a, 160, 50);
    // The first and the last line of the help, and no scrolling.
    assert!(text.contains("run / pause"), "{text}");
    assert!(text.contains("no, and close the question"), "{text}");
    assert!(!text.contains("rows 1–"), "{text}");
    insta::assert_snapshot!(text);
}

#[test]
fn start_screen_at_80x24() {
    insta::assert_snapshot!(resized_frame(&mut App::bundled(), 80, 24));
}

#[test]
fn start_screen_at_160x50() {
    insta::assert_snapshot!(resized_frame(&mut App::bundled(), 160, 50));
}

#[test]
fn help_at_80x24_starts_at_the_top_and_says_it_scrolls() {
    let mut a = App::bundled();
    a.press(KeyCode::Char('?'));
    let text = resized_frame(&mut a, 80, 24);
    assert!(text.contains("run / pause"), "{text}");
    assert!(text.contains("rows 1–"), "{text}");
    insta::assert_snapshot!(text);
}

/// The workbench after a broken save of a preset file with a long path.
fn preset_error_app() -> App {
    let mut a = App::bundled();
    press_n(&mut a, KeyCode::Char('n'), 2);
    let file = "/home/someone/experiments/2024-06/presets/my-long-preset-name.ron";
    let err = Preset::parse("(name: \"mine\",\n params: (rho: 1.5))", file).unwrap_err();
    a.apply_preset(Err(err));
    a
}

#[test]
fn preset_error_at_80x24_keeps_its_position() {
    let mut a = preset_error_app();
    let text = resized_frame(&mut a, 80, 24);
    assert!(text.contains("my-long-preset-name.ron:2:"), "{text}");
    insta::assert_snapshot!(text);
}

#[test]
fn preset_error_at_160x50() {
    let mut a = preset_error_app();
    let text = resized_frame(&mut a, 160, 50);
    assert!(text.contains("my-long-preset-name.ron:2:"), "{text}");
    insta::assert_snapshot!(text);
}

#[test]
fn help_overlay_scrolls_when_even_columns_do_not_fit() {
    let mut a = App::bundled();
    a.dispatch(Action::Resize(80, 24));
    a.press(KeyCode::Char('?'));
    let top = frame_at(&a, 80, 24);
    assert!(top.contains("run / pause"), "{top}");
    assert!(!top.contains("no, and close the question"), "{top}");
    press_n(&mut a, KeyCode::PageDown, 10);
    assert!(
        a.ui.mode.help_scroll().is_some(),
        "scrolling keeps the help open"
    );
    let bottom = frame_at(&a, 80, 24);
    assert!(bottom.contains("no, and close the question"), "{bottom}");
    assert!(!bottom.contains("run / pause"), "{bottom}");
    insta::assert_snapshot!(bottom);
    // Scrolling stops at the end; another key closes the help as before.
    let at_end = a.ui.mode.help_scroll().expect("open");
    a.press(KeyCode::Down);
    assert_eq!(a.ui.mode.help_scroll(), Some(at_end));
    a.press(KeyCode::Up);
    assert_eq!(a.ui.mode.help_scroll(), Some(at_end - 1));
    a.press(KeyCode::Char('x'));
    assert!(a.ui.mode.help_scroll().is_none());
}

#[test]
fn preset_picker_lists_shipped_presets_and_files() {
    let mut a = app(W, H);
    a.press(KeyCode::Char('O'));
    a.press(KeyCode::Down);
    insta::assert_snapshot!(frame(&a));
}
