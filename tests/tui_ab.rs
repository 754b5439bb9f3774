//! A/B in the workbench and the parameter panel's details and resets, driven by key presses
//! through the app as a user would: pinning a reference, tweaking B, lockstep stepping, the
//! map views, what restarts both, and frames of each at 160×50 and 80×24.

use crate::common::tui::{app, frame, select, type_param};
use antlab::colony::{Colony, Config, Grain};
use antlab::tui::ab::MapView;
use antlab::tui::{Action, App, Command, export};
use ratatui::crossterm::event::KeyCode;

fn best_length(c: &Colony) -> Option<f64> {
    c.best().map(|p| p.length)
}

/// The run a colony with `config` and `seed` makes on the bundled map, alone.
fn alone(config: &Config, seed: u64) -> Colony {
    let p = antlab::grid::Problem::bundled();
    let mut c = Colony::new(p.grid(), p.start, p.target, config.clone(), seed).unwrap();
    c.run();
    c
}

/// Pins, sets a = 3 on B, and runs `k` iterations with `n`.
fn pinned_a3(a: &mut App, k: usize) {
    a.press(KeyCode::Char('A'));
    type_param(a, "a", "3");
    for _ in 0..k {
        a.press(KeyCode::Char('n'));
    }
}

#[test]
fn pinning_runs_a_and_b_in_lockstep_and_tweaks_change_b_only() {
    let mut a = app(120, 40);
    a.press(KeyCode::Char('n'));
    assert!(a.reference().is_none());
    a.press(KeyCode::Char('A'));
    let reference = a.reference().expect("A is pinned");
    // Both start over together, with the same seed and (until a tweak) the same values.
    assert_eq!(reference.iterations_done(), 0);
    assert_eq!(a.colony().iterations_done(), 0);
    assert_eq!(reference.seed(), a.colony().seed());
    type_param(&mut a, "a", "3");
    assert_eq!(a.colony().config().params.a, 3.0);
    assert_eq!(a.reference_config().unwrap().params.a, 1.0, "A keeps a = 1");
    // Every grain of B moves A along: a move, an ant, iterations.
    a.press(KeyCode::Char('.'));
    a.press(KeyCode::Char('m'));
    a.press(KeyCode::Char('m'));
    let r = a.reference().unwrap();
    assert!(r.in_iteration(), "A walks its ants beside B's");
    assert_eq!(r.current_ant(), a.colony().current_ant());
    for _ in 0..5 {
        a.press(KeyCode::Char('n'));
        assert_eq!(
            a.reference().unwrap().iterations_done(),
            a.colony().iterations_done()
        );
    }
    // To the end: each colony's run is the run of its own settings alone, bit for bit
    // (A was stepped in other grains than a headless run).
    a.finish_now();
    let (ra, rb) = (a.reference().unwrap(), a.colony());
    assert!(ra.is_finished() && rb.is_finished());
    let seed = rb.seed();
    assert_eq!(best_length(ra), best_length(&alone(ra.config(), seed)), "A");
    assert_eq!(
        ra.best().map(|p| p.cells.clone()),
        alone(ra.config(), seed).best().map(|p| p.cells.clone())
    );
    assert_eq!(best_length(rb), best_length(&alone(rb.config(), seed)), "B");
    assert_eq!(rb.stats(), alone(rb.config(), seed).stats(), "B");
    // A and B differ in `a` alone, and that one value changed the run.
    let changed: Vec<&str> = antlab::colony::registry::differences(ra.config(), rb.config())
        .into_iter()
        .map(|(p, _, _)| p.name)
        .collect();
    assert_eq!(changed, ["a"]);
    assert_ne!(ra.stats(), rb.stats(), "a = 3 changes the iterations");
    assert_eq!(ra.stats(), alone(ra.config(), seed).stats(), "A");
}

#[test]
fn restarts_new_seeds_switches_and_map_edits_keep_a_and_b_together() {
    let mut a = app(120, 40);
    pinned_a3(&mut a, 3);
    let together = |a: &App| {
        let r = a.reference().unwrap();
        (r.seed(), r.iterations_done()) == (a.colony().seed(), a.colony().iterations_done())
    };
    // r: both restart, same seed.
    a.press(KeyCode::Char('r'));
    assert!(together(&a) && a.colony().iterations_done() == 0);
    // R: both take the new seed.
    a.press(KeyCode::Char('n'));
    let seed = a.colony().seed();
    a.press(KeyCode::Char('R'));
    assert_eq!(a.reference().unwrap().seed(), seed + 1);
    assert!(together(&a));
    // A variant key changes B's switches (a restart): A restarts with it, keeps its own.
    a.press(KeyCode::Char('n'));
    a.press(KeyCode::Char('3'));
    assert!(together(&a));
    assert!(!a.colony().config().strategies.deterministic_transition);
    assert!(
        a.reference_config()
            .unwrap()
            .strategies
            .deterministic_transition
    );
    // A map edit rebuilds both on the new map.
    a.press(KeyCode::Char('n'));
    a.press(KeyCode::Char('e'));
    a.press(KeyCode::Right);
    a.press(KeyCode::Char('x'));
    a.press(KeyCode::Enter);
    a.dispatch(Action::Tick);
    assert!(together(&a));
    assert_eq!(a.reference().unwrap().grid(), &a.map().grid);
    // Pinning again makes B the reference.
    let b = a.colony().config().clone();
    a.press(KeyCode::Char('A'));
    assert_eq!(a.reference_config(), Some(&b));
    // Dropping A: one colony again, the map back on B.
    a.press(KeyCode::Tab);
    a.press(KeyCode::Char('D'));
    assert!(a.reference().is_none());
    assert_eq!(a.map_view(), MapView::B);
}

#[test]
fn the_map_cycles_b_a_and_the_difference_of_the_best_paths() {
    let mut a = app(120, 40);
    a.press(KeyCode::Tab);
    assert!(
        a.ui.message.error,
        "no reference yet: {}",
        a.ui.message.text
    );
    assert!(
        a.ui.message.text.contains("A pins"),
        "{}",
        a.ui.message.text
    );
    pinned_a3(&mut a, 20);
    let best = |c: &Colony| c.best().expect("a path in 20 iterations").cells.clone();
    let (pa, pb) = (best(a.reference().unwrap()), best(a.colony()));
    assert_ne!(pa, pb, "a = 3 finds another path on this map and seed");
    let vp = a.viewport();
    let g = a.map().grid.clone();
    let glyph = |a: &App, cell: usize| {
        let buf = export::render_buffer(a, 120, 40);
        let (x, y) = vp.screen_of(g.pos(cell)).expect("whole map on screen");
        buf[(x, y)].symbol().to_string()
    };
    let inner = |p: &[usize]| p[1..p.len() - 1].to_vec();
    let only_a = inner(&pa).into_iter().find(|c| !pb.contains(c)).unwrap();
    let only_b = inner(&pb).into_iter().find(|c| !pa.contains(c)).unwrap();
    let both = inner(&pa).into_iter().find(|c| pb.contains(c)).unwrap();
    assert_eq!(a.map_view(), MapView::B);
    assert_eq!(glyph(&a, only_b), "●");
    assert_ne!(glyph(&a, only_a), "●");
    a.press(KeyCode::Tab);
    assert_eq!(a.map_view(), MapView::A);
    assert_eq!(glyph(&a, only_a), "●");
    assert_ne!(glyph(&a, only_b), "●");
    assert!(frame(&a).contains("A (ref)"));
    a.press(KeyCode::Tab);
    assert_eq!(a.map_view(), MapView::Diff);
    assert_eq!(glyph(&a, only_a), "a");
    assert_eq!(glyph(&a, only_b), "b");
    assert_eq!(glyph(&a, both), "●");
    a.press(KeyCode::Tab);
    assert_eq!(a.map_view(), MapView::B);
}

#[test]
fn statistics_and_chart_show_a_b_and_the_difference() {
    let mut a = app(160, 50);
    pinned_a3(&mut a, 12);
    let text = frame(&a);
    let (ra, rb) = (a.reference().unwrap(), a.colony());
    let (la, lb) = (best_length(ra).unwrap(), best_length(rb).unwrap());
    let row = text
        .lines()
        .find(|l| l.contains("│best "))
        .expect("a best row");
    assert!(row.contains(&format!("{la:.4}")), "{row}");
    assert!(row.contains(&format!("{lb:.4}")), "{row}");
    assert!(row.contains(&format!("{:+.4}", lb - la)), "{row}");
    assert!(
        text.contains("━ B best") && text.contains("━ A best"),
        "{text}"
    );
}

#[test]
fn a_frame_shares_its_budget_between_a_and_b_on_a_200x200_map() {
    // A 200×200 random map, both colonies running at full speed: the iterations are
    // spread over many frames (each frame's stepping within the budget plus about one ant
    // of each colony), A never ahead of B.
    let mut a = app(160, 50);
    a.press(KeyCode::Char('e'));
    a.press(KeyCode::Char('n'));
    a.dispatch(Action::Command(Command::PromptClear));
    a.type_str("200x200");
    a.press(KeyCode::Enter);
    a.press(KeyCode::Char('g'));
    a.dispatch(Action::Command(Command::PromptClear));
    a.type_str("0.05");
    a.press(KeyCode::Enter);
    a.press(KeyCode::Enter);
    a.dispatch(Action::Tick);
    assert_eq!(a.map().grid.rows(), 200);
    a.press(KeyCode::Char('A'));
    type_param(&mut a, "a", "3");
    a.press(KeyCode::Char('N'));
    let mut slowest = std::time::Duration::ZERO;
    let mut frames = 0;
    let t0 = std::time::Instant::now();
    while a.colony().iterations_done() < 20 && t0.elapsed().as_secs() < 120 {
        let t = std::time::Instant::now();
        a.dispatch(Action::Tick);
        slowest = slowest.max(t.elapsed());
        frames += 1;
        let (r, b) = (a.reference().unwrap(), a.colony());
        assert!(r.iterations_done() <= b.iterations_done());
    }
    let (r, b) = (a.reference().unwrap(), a.colony());
    assert!(b.iterations_done() >= 20, "20 iterations in two minutes");
    assert_eq!(r.iterations_done(), b.iterations_done(), "A keeps up");
    eprintln!(
        "200×200 A/B at full speed: {frames} frames for {} iterations in {:?}, slowest frame {slowest:?}",
        b.iterations_done(),
        t0.elapsed()
    );
    // The budget plus about one ant of each colony (a debug build's ant is slower): a
    // frame never waits for a whole iteration of both.
    assert!(
        slowest < std::time::Duration::from_millis(250),
        "{slowest:?}"
    );
}

#[test]
fn the_panel_shows_meaning_equation_and_range_and_marks_changes() {
    let mut a = app(160, 50);
    select(&mut a, "rho");
    a.press(KeyCode::Right);
    let text = frame(&a);
    let spec = antlab::colony::registry::find("rho").unwrap();
    assert!(text.contains(spec.equation), "{text}");
    assert!(text.contains(&spec.range_text()), "{text}");
    assert!(text.contains("*preset 0.2"), "{text}");
    let row = text.lines().find(|l| l.contains("▶ rho")).unwrap();
    assert!(row.contains("* 0.25"), "{row}");
    // u resets it, U every value.
    a.press(KeyCode::Char('u'));
    assert_eq!(a.colony().config().params.rho, 0.2);
    type_param(&mut a, "a", "3");
    type_param(&mut a, "beta", "5");
    a.press(KeyCode::Char('3'));
    a.press(KeyCode::Char('U'));
    assert_eq!(a.colony().config(), a.preset_config());
    assert!(!frame(&a).contains("* "), "nothing marked after U");
}

#[test]
fn snapshot_ab_screen_at_160x50() {
    let mut a = app(160, 50);
    pinned_a3(&mut a, 15);
    insta::assert_snapshot!(frame(&a));
}

#[test]
fn snapshot_ab_screen_at_80x24() {
    let mut a = app(80, 24);
    pinned_a3(&mut a, 15);
    insta::assert_snapshot!(frame(&a));
}

#[test]
fn snapshot_ab_difference_view_at_80x24() {
    let mut a = app(80, 24);
    pinned_a3(&mut a, 15);
    a.press(KeyCode::Tab);
    a.press(KeyCode::Tab);
    insta::assert_snapshot!(frame(&a));
}

#[test]
fn snapshot_parameter_panel_with_meaning_and_equation_at_160x50() {
    let mut a = app(160, 50);
    type_param(&mut a, "a", "3");
    select(&mut a, "a");
    insta::assert_snapshot!(frame(&a));
}

#[test]
fn snapshot_parameter_panel_with_meaning_and_equation_at_80x24() {
    let mut a = app(80, 24);
    type_param(&mut a, "q0_initial", "0.3");
    select(&mut a, "q0_initial");
    insta::assert_snapshot!(frame(&a));
}

#[test]
fn stepping_grains_match_between_app_and_a_second_pin() {
    // Pinning mid-run starts both over: the next iteration of each is iteration 1.
    let mut a = app(120, 40);
    for _ in 0..4 {
        a.press(KeyCode::Char('n'));
    }
    a.press(KeyCode::Char('A'));
    a.step_raw(Grain::Iteration);
    assert_eq!(a.colony().iterations_done(), 1);
    assert_eq!(a.reference().unwrap().iterations_done(), 1);
    assert_eq!(
        a.reference().unwrap().stats()[0],
        a.colony().stats()[0],
        "the same settings and seed: the same first iteration"
    );
}
