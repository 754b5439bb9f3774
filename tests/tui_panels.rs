//! What the panels and the status line say, checked against what is true: the q0 the next
//! move takes, the file a preset was reloaded from, the verdict's sides, the names an
//! export gives its files.

use crate::common::scratch;
use crate::common::tui::{app, app_on_with, frame};
use antlab::preset::Preset;
use ratatui::crossterm::event::KeyCode;

#[test]
fn between_iterations_the_statistics_show_the_q0_of_the_next_iteration() {
    let mut a = app(120, 40);
    a.press(KeyCode::Char('n'));
    a.press(KeyCode::Char('n'));
    let c = a.colony();
    assert!(!c.in_iteration());
    let (p, s) = (&c.config().params, &c.config().strategies);
    let at = |k: usize| {
        antlab::colony::walk::q0(s.q0_schedule, p.q0_initial, k, c.iterations_total(), p.n)
    };
    let (finished, next) = (at(2), at(3));
    assert_ne!(
        format!("{finished:.3}"),
        format!("{next:.3}"),
        "the schedule moves"
    );
    let row = |f: &str| {
        f.lines()
            .find_map(|l| {
                l.split("│q0")
                    .nth(1)
                    .map(|r| r.split('│').next().unwrap().trim().to_string())
            })
            .expect("a q0 row")
    };
    assert_eq!(row(&frame(&a)), format!("{next:.3}"), "{}", frame(&a));
    // One move into iteration 3: its own q0, the same number.
    a.press(KeyCode::Char('.'));
    assert_eq!(row(&frame(&a)), format!("{:.3}", a.colony().q0()));
    assert_eq!(format!("{:.3}", a.colony().q0()), format!("{next:.3}"));
}

#[test]
fn a_reloaded_preset_file_is_named_by_its_file() {
    let dir = scratch("tui_panels_reload");
    let path = dir.join("mine.ron");
    let mut p = antlab::preset::builtin::builtin("msaaco").expect("shipped");
    p.name = "msaaco".into();
    p.save(&path).expect("saved");
    let mut a = app_on_with(
        "maps/paper20.txt",
        Preset::load(&path).unwrap(),
        Some(&path),
        1,
        120,
        40,
    );
    p.params.beta = 6.0;
    a.apply_preset(Ok(p));
    let m = &a.ui.message.text;
    assert!(
        m.starts_with(&format!("preset {} reloaded: beta", path.display())),
        "{m}"
    );
}

#[test]
fn export_names_join_their_parts_with_one_dash() {
    // The bundled map is called `paper20 (bundled)`.
    let a = app(120, 40);
    assert_eq!(a.export_stem(), "paper20-bundled-msaaco-seed1-k0");
}

#[test]
fn the_verdict_names_each_side_as_an_equation() {
    let mut a = app(160, 50);
    a.set_param("ants", "5");
    a.set_param("iterations", "5");
    a.press(KeyCode::Char('A'));
    a.set_param("a", "3");
    a.press(KeyCode::Char('S'));
    crate::common::tui::retype(&mut a, "2");
    a.press(KeyCode::Enter);
    a.press(KeyCode::Char('V'));
    let f = frame(&a);
    let b = f
        .lines()
        .find(|l| l.contains("B = A with"))
        .unwrap_or_else(|| panic!("{f}"));
    assert!(b.contains("B = A with a 3"), "{b}");
    assert!(f.lines().any(|l| l.contains("│A = msaaco")), "{f}");
}
