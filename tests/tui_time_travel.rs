//! Time travel in the workbench, driven with keys and mouse clicks as the terminal loop
//! drives them: `,` one move back, `<` one iteration back, `G` to a typed iteration, a
//! click on the chart to the iteration under it. Going back is a replay from the run's
//! start, so the frame it reaches is, cell for cell, the frame a fresh start stepped to the
//! same point shows; A travels with B; going on after a jump back makes the later changes
//! again; a change in the past replaces them, and `antlab run --replay` of the log then
//! gives the workbench's result.

use crate::common::cli::replay_json;
use crate::common::tui::{app, app_on, frame_at, mouse, press_n, retype, type_param};
use antlab::tui::app::App;
use antlab::tuning_log::Change;
use ratatui::crossterm::event::{KeyCode, MouseButton, MouseEventKind};

const MAP: &str = "maps/paper20.txt";

/// The frame's panels, without the status line (which says how the point was reached), the
/// map scrolled to its top-left corner (where the view was scrolled to depends on how the
/// point was reached: it follows the ant moved by single moves).
fn panels(a: &mut App, w: u16, h: u16) -> String {
    let rows = a.map().grid.rows().max(a.map().grid.cols());
    press_n(a, KeyCode::Char('K'), rows / 5 + 1);
    press_n(a, KeyCode::Char('H'), rows / 5 + 1);
    let text = frame_at(a, w, h);
    let rows: Vec<&str> = text.lines().collect();
    rows[..rows.len() - 2].join("\n")
}

/// `G`, the iteration typed, Enter.
fn go_to(a: &mut App, k: usize) {
    a.press(KeyCode::Char('G'));
    retype(a, &k.to_string());
    a.press(KeyCode::Enter);
}

/// A fresh workbench stepped with `n` `iterations` times, then `.` `moves` times.
fn fresh(w: u16, h: u16, iterations: usize, moves: usize) -> App {
    let mut a = app_on(MAP, w, h);
    press_n(&mut a, KeyCode::Char('n'), iterations);
    press_n(&mut a, KeyCode::Char('.'), moves);
    a
}

#[test]
fn going_back_reaches_the_frame_of_a_fresh_start_stepped_there() {
    for (w, h) in [(80, 24), (160, 50)] {
        let mut a = app_on(MAP, w, h);
        for o in ['a', 'c', 'p'] {
            // Ants, candidates and heat: the frame shows the moving ant and the pheromone.
            a.press(KeyCode::Char(o));
        }
        press_n(&mut a, KeyCode::Char('n'), 30);
        press_n(&mut a, KeyCode::Char('.'), 25);
        let at_30 = (a.colony().iterations_done(), a.colony().moves());

        // G 12: the end of iteration 12.
        go_to(&mut a, 12);
        let mut b = fresh(w, h, 12, 0);
        for o in ['a', 'c', 'p'] {
            b.press(KeyCode::Char(o));
        }
        assert_eq!(a.colony().iterations_done(), 12, "{}", a.ui.message.text);
        assert_eq!(panels(&mut a, w, h), panels(&mut b, w, h), "{w}×{h}: G 12");
        assert_eq!(a.colony().result(), b.colony().result());
        assert_eq!(a.deaths(), b.deaths());

        // Six moves on, then `,` three times: the frame of three moves on.
        press_n(&mut a, KeyCode::Char('.'), 6);
        press_n(&mut a, KeyCode::Char(','), 3);
        press_n(&mut b, KeyCode::Char('.'), 3);
        assert_eq!(a.colony().moves(), b.colony().moves());
        assert_eq!(panels(&mut a, w, h), panels(&mut b, w, h), "{w}×{h}: , ×3");
        assert!(
            a.ui.message
                .text
                .contains(&format!("move {}", b.colony().moves())),
            "{}",
            a.ui.message.text
        );

        // `<` in an iteration: back to its start (the end of the one before), then again.
        a.press(KeyCode::Char('<'));
        assert_eq!(
            panels(&mut a, w, h),
            panels(&mut fresh(w, h, 12, 0).tap(&['a', 'c', 'p']), w, h)
        );
        a.press(KeyCode::Char('<'));
        assert_eq!(a.colony().iterations_done(), 11);
        assert_eq!(
            panels(&mut a, w, h),
            panels(&mut fresh(w, h, 11, 0).tap(&['a', 'c', 'p']), w, h)
        );

        // Forward again to where it was: the same state as before the jumps.
        go_to(&mut a, 30);
        press_n(&mut a, KeyCode::Char('.'), 25);
        assert_eq!((a.colony().iterations_done(), a.colony().moves()), at_30);
    }
}

/// Presses each overlay key of `keys` (a builder for the comparisons above).
trait Tap {
    fn tap(self, keys: &[char]) -> Self;
}

impl Tap for App {
    fn tap(mut self, keys: &[char]) -> App {
        for &k in keys {
            self.press(KeyCode::Char(k));
        }
        self
    }
}

#[test]
fn the_first_move_back_from_an_iteration_boundary_lands_on_the_last_move_before_it() {
    let mut a = app_on(MAP, 120, 40);
    press_n(&mut a, KeyCode::Char('n'), 3);
    let end = a.colony().moves();
    a.press(KeyCode::Char(','));
    assert_eq!(a.colony().moves(), end - 1);
    assert_eq!(
        a.colony().iterations_done(),
        2,
        "the last move of iteration 3 undone"
    );
    assert!(a.colony().in_iteration());
    // Forward by one move: the iteration ends as it did.
    a.press(KeyCode::Char('.'));
    assert_eq!(
        panels(&mut a, 120, 40),
        panels(&mut fresh(120, 40, 3, 0), 120, 40)
    );
    // At the start there is nothing to go back to, and it says so.
    let mut s = app_on(MAP, 120, 40);
    s.press(KeyCode::Char(','));
    assert!(
        s.ui.message.text.contains("start of the run"),
        "{}",
        s.ui.message.text
    );
    s.press(KeyCode::Char('<'));
    assert!(
        s.ui.message.text.contains("start of the run"),
        "{}",
        s.ui.message.text
    );
}

#[test]
fn a_and_b_travel_together() {
    let mut a = app_on(MAP, 160, 50);
    a.press(KeyCode::Char('A'));
    type_param(&mut a, "beta", "3");
    press_n(&mut a, KeyCode::Char('n'), 20);
    press_n(&mut a, KeyCode::Char('m'), 4);
    go_to(&mut a, 7);

    let mut b = app_on(MAP, 160, 50);
    b.press(KeyCode::Char('A'));
    type_param(&mut b, "beta", "3");
    press_n(&mut b, KeyCode::Char('n'), 7);
    let (ra, rb) = (a.reference().expect("A"), b.reference().expect("A"));
    assert_eq!(ra.iterations_done(), 7);
    assert_eq!(ra.result(), rb.result());
    assert_eq!(a.colony().result(), b.colony().result());
    assert_eq!(panels(&mut a, 160, 50), panels(&mut b, 160, 50));
    // The map view of A shows A's state there too.
    a.press(KeyCode::Tab);
    b.press(KeyCode::Tab);
    assert_eq!(panels(&mut a, 160, 50), panels(&mut b, 160, 50));
}

#[test]
fn going_on_after_a_jump_back_makes_the_later_changes_again() {
    let mut a = app_on(MAP, 120, 40);
    press_n(&mut a, KeyCode::Char('n'), 5);
    press_n(&mut a, KeyCode::Char('.'), 9);
    type_param(&mut a, "a", "2.5");
    press_n(&mut a, KeyCode::Char('n'), 4);
    type_param(&mut a, "rho", "0.3");
    press_n(&mut a, KeyCode::Char('n'), 6);
    let present = (a.colony().result(), a.tuning_log_now().changes);
    assert_eq!(present.1.len(), 2);

    // Back before both changes: the log holds what a replay to here needs, nothing after.
    go_to(&mut a, 3);
    assert!(a.tuning_log_now().changes.is_empty());
    assert!(
        a.ui.message.text.contains("2 later changes kept"),
        "{}",
        a.ui.message.text
    );
    assert_eq!(a.colony().config().params.a, 1.0);
    // Stepping on (by iterations, then ants: the change lies inside iteration 6) makes them
    // again where they were made, and the run comes back to the same present.
    press_n(&mut a, KeyCode::Char('n'), 2);
    press_n(&mut a, KeyCode::Char('m'), 200);
    assert_eq!(a.colony().config().params.a, 2.5);
    assert_eq!(a.colony().iterations_done(), 9);
    press_n(&mut a, KeyCode::Char('n'), 6);
    let log = a.tuning_log_now();
    assert_eq!(log.changes, present.1);
    assert_eq!(
        a.colony().result().iterations.len(),
        present.0.iterations.len()
    );
    assert_eq!(a.colony().result(), present.0);
}

#[test]
fn a_change_after_going_back_replaces_the_later_history_and_the_log_replays() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut a = app_on(MAP, 120, 40);
    press_n(&mut a, KeyCode::Char('n'), 8);
    type_param(&mut a, "a", "2.5");
    press_n(&mut a, KeyCode::Char('n'), 8);
    type_param(&mut a, "rho", "0.3");
    press_n(&mut a, KeyCode::Char('n'), 8);

    // Back to 4 plus 17 moves, and a change there: both later changes are gone.
    go_to(&mut a, 4);
    press_n(&mut a, KeyCode::Char('.'), 17);
    type_param(&mut a, "beta", "4");
    assert!(
        a.ui.message.text.contains("replaces the 2 later changes"),
        "{}",
        a.ui.message.text
    );
    let log = a.tuning_log_now();
    assert_eq!(log.changes.len(), 1, "{:?}", log.changes);
    assert!(
        matches!(&log.changes[0].change, Change::Set { params, .. } if params[0].param == "beta")
    );
    assert_eq!(log.changes[0].at.iteration, 5);
    // Run on; the replay of the log gives the workbench's result, byte for byte.
    press_n(&mut a, KeyCode::Char('n'), 10);
    let path = dir.path().join("after-going-back.log.ron");
    a.tuning_log_now().save(&path).expect("save the log");
    assert_eq!(replay_json(&path), a.result_json());
    // And that is not the run the first history would have given.
    assert_ne!(a.colony().config().params.a, 2.5);
}

#[test]
fn a_click_on_the_chart_goes_to_the_iteration_under_it() {
    for (w, h) in [(80, 24), (160, 50)] {
        let mut a = app_on(MAP, w, h);
        // 50 iterations: the x axis runs from 0 to 50.
        press_n(&mut a, KeyCode::Char('n'), 50);
        let chart = a.areas().chart;
        let row = chart.y + chart.height / 2;
        // The y axis as drawn: the first `│` inside the border on that row.
        let text = frame_at(&a, w, h);
        let line: Vec<char> = text.lines().nth(row as usize).unwrap().chars().collect();
        let axis = (chart.x + 1..chart.right() - 1)
            .find(|&x| line[x as usize] == '│')
            .unwrap_or_else(|| panic!("{w}×{h}: no y axis on row {row}:\n{text}"));
        let last = chart.right() - 2;
        let clicked = |x: u16| {
            let mut b = app_on(MAP, w, h);
            press_n(&mut b, KeyCode::Char('n'), 50);
            b.handle(mouse(MouseEventKind::Down(MouseButton::Left), x, row));
            let k = b.colony().iterations_done();
            assert!(
                b.ui.message.text.contains(&format!("iteration {k}")),
                "{}",
                b.ui.message.text
            );
            k
        };
        // The first column of the plot is the axis's start (0: iteration 1 at the least),
        // the last its end, the middle one the middle.
        assert_eq!(clicked(axis + 1), 1, "{w}×{h}");
        assert_eq!(clicked(last), 50, "{w}×{h}");
        let mid = clicked((axis + 1 + last) / 2);
        assert!(mid.abs_diff(25) <= 1, "{w}×{h}: the middle went to {mid}");
        // On the axis itself, or on the labels, a click goes nowhere.
        let mut b = app_on(MAP, w, h);
        press_n(&mut b, KeyCode::Char('n'), 50);
        b.handle(mouse(MouseEventKind::Down(MouseButton::Left), axis, row));
        assert_eq!(b.colony().iterations_done(), 50);
    }
}

#[test]
fn the_bundled_map_goes_back_too() {
    let mut a = app(120, 40);
    press_n(&mut a, KeyCode::Char('n'), 10);
    a.press(KeyCode::Char('<'));
    a.press(KeyCode::Char('<'));
    let mut b = app(120, 40);
    press_n(&mut b, KeyCode::Char('n'), 8);
    assert_eq!(panels(&mut a, 120, 40), panels(&mut b, 120, 40));
}
