//! The parameter panel and what a change of a parameter leaves in the tuning log: A | B side
//! by side while a reference is pinned, a reload of the preset file that applies only what
//! the file change touched, arrow steps joined into one entry, values far from 1 readable.

use crate::common::tui::{app, frame, select};
use antlab::tuning_log::Change;
use ratatui::crossterm::event::KeyCode;

/// The parameter panel's row of `name` (inside its borders, from the name on).
fn param_row(a: &antlab::tui::App, name: &str) -> String {
    let f = frame(a);
    let p = a.areas().params;
    f.lines()
        .skip(p.y as usize)
        .take(p.height as usize)
        .find_map(|l| {
            let inside: String = l
                .chars()
                .skip(p.x as usize + 1)
                .take(p.width.saturating_sub(2) as usize)
                .collect();
            let t = inside.trim_start_matches(['▶', ' ']).trim_end().to_string();
            (t.split_whitespace().next() == Some(name)).then_some(t)
        })
        .unwrap_or_else(|| panic!("no row {name} in\n{f}"))
}

#[test]
fn with_a_pinned_the_panel_shows_a_and_b_side_by_side_and_marks_the_differences() {
    for (w, h) in [(80, 24), (160, 50)] {
        let mut a = app(w, h);
        a.press(KeyCode::Char('A'));
        a.set_param("a", "3");
        select(&mut a, "a");
        let f = frame(&a);
        let a_row = param_row(&a, "a");
        let (before, after) = a_row
            .split_once('≠')
            .unwrap_or_else(|| panic!("{a_row}\n{f}"));
        assert_eq!(
            before.split_whitespace().last(),
            Some("1"),
            "A's a: {a_row}"
        );
        assert!(after.contains('3'), "B's a: {a_row}");
        // An equal value stands in both columns, not marked.
        select(&mut a, "alpha");
        let alpha = param_row(&a, "alpha");
        assert!(!alpha.contains('≠'), "{alpha}");
        let values: Vec<&str> = alpha.split_whitespace().skip(1).collect();
        assert_eq!(values.len(), 3, "A │ B: {alpha}");
        assert_eq!(values[0], values[2], "{alpha}");
        assert_eq!(values[1], "│", "{alpha}");
        // Dropped: one column again.
        a.press(KeyCode::Char('D'));
        select(&mut a, "a");
        assert!(!param_row(&a, "a").contains('≠'), "{}", frame(&a));
    }
}

#[test]
fn a_reload_applies_only_the_fields_the_file_change_touched() {
    let (mut a, mut p, _) = crate::tui_panels::on_a_preset_file("tui_params_reload_touched");
    let file_a = a.colony().config().params.a;
    a.set_param("a", "3");
    assert_ne!(file_a, 3.0);
    p.params.beta += 1.0;
    let beta = p.params.beta;
    a.apply_preset(Ok(p.clone()));
    let params = &a.colony().config().params;
    assert_eq!(params.beta, beta, "the field the file change touched");
    assert_eq!(params.a, 3.0, "the live a stays: {}", a.ui.message.text);
    let m = &a.ui.message.text;
    assert!(m.contains("beta") && !m.contains(" a 3 → "), "{m}");
    // The file's a changed next: now a takes the file's value.
    p.params.a = 2.0;
    a.apply_preset(Ok(p));
    assert_eq!(a.colony().config().params.a, 2.0, "{}", a.ui.message.text);
    assert_eq!(a.colony().config().params.beta, beta);
}

/// The parameter changes of the log so far, as (param, old, new) texts.
fn logged(a: &antlab::tui::App) -> Vec<Vec<(String, String, String)>> {
    a.tuning_log()
        .entries()
        .iter()
        .filter_map(|e| match &e.change {
            Change::Set { params, .. } => Some(
                params
                    .iter()
                    .map(|p| {
                        (
                            p.param.clone(),
                            format!("{:?}", p.old),
                            format!("{:?}", p.new),
                        )
                    })
                    .collect(),
            ),
            _ => None,
        })
        .collect()
}

#[test]
fn arrow_steps_of_one_parameter_with_no_move_between_are_one_log_entry() {
    let mut a = app(120, 40);
    a.press(KeyCode::Char('.'));
    select(&mut a, "rho");
    let rho = a.colony().config().params.rho;
    for _ in 0..3 {
        a.press(KeyCode::Right);
    }
    let after = a.colony().config().params.rho;
    assert!(after > rho);
    let log = logged(&a);
    assert_eq!(log.len(), 1, "{log:?}");
    assert_eq!(log[0].len(), 1);
    assert_eq!(log[0][0].0, "rho");
    assert_eq!(
        log[0][0].1,
        format!("{:?}", antlab::tuning_log::LogValue::Float(rho))
    );
    assert_eq!(
        log[0][0].2,
        format!("{:?}", antlab::tuning_log::LogValue::Float(after))
    );
    // After a move, a step is an entry of its own.
    a.press(KeyCode::Char('.'));
    a.press(KeyCode::Right);
    assert_eq!(logged(&a).len(), 2);
    // Another parameter is another entry, and steps that come back leave none.
    select(&mut a, "beta");
    a.press(KeyCode::Right);
    a.press(KeyCode::Left);
    assert_eq!(logged(&a).len(), 2, "{:?}", logged(&a));
}

#[test]
fn values_far_from_one_are_in_scientific_notation_beside_their_name() {
    for (w, h) in [(80, 24), (160, 50)] {
        let mut a = app(w, h);
        for (value, shown) in [("1e-320", "1e-320"), ("1e300", "1e300")] {
            a.set_param("q", value);
            assert_eq!(a.colony().config().params.q, value.parse::<f64>().unwrap());
            select(&mut a, "q");
            let row = param_row(&a, "q");
            assert!(row.ends_with(shown), "{row:?}\n{}", frame(&a));
        }
    }
}

/// A pinned, then B's a and rho changed.
fn pinned_with_changes(w: u16, h: u16) -> antlab::tui::App {
    let mut a = app(w, h);
    a.press(KeyCode::Char('A'));
    a.set_param("a", "3");
    a.set_param("rho", "0.3");
    select(&mut a, "rho");
    a
}

#[test]
fn snapshot_a_and_b_parameters_side_by_side_at_80x24() {
    insta::assert_snapshot!(frame(&pinned_with_changes(80, 24)));
}

#[test]
fn snapshot_a_and_b_parameters_side_by_side_at_160x50() {
    insta::assert_snapshot!(frame(&pinned_with_changes(160, 50)));
}
