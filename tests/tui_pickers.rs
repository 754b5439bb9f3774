//! The lists at MovingAI scale: typing filters the rows, a typed number jumps to that row,
//! PgDn moves by the rows the pop-up shows, problems sort and filter by optimal length, and
//! `M` offers the problems of every `.scen` that names the map.

use crate::common::tui::{app, frame, press_n, retype};
use antlab::tui::App;
use antlab::tui::mode::PickerKind;
use ratatui::crossterm::event::KeyCode;

/// The labels of the rows the open list shows, in order.
fn shown(a: &App) -> Vec<String> {
    let p = a.ui.mode.picker().expect("a list is open");
    let labels = p.labels();
    p.rows().into_iter().map(|i| labels[i].clone()).collect()
}

/// A MovingAI file as a user in the package's folder types it (`../shared/…`), so the
/// messages that name it are the same on every checkout.
fn typed_path(name: &str) -> String {
    let full = crate::common::shared::movingai_file(name);
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/");
    full.strip_prefix(root).map_or(full.clone(), str::to_string)
}

/// Opens `map` through `M`'s typed-path row.
fn open_typed(a: &mut App, map: &str) {
    a.press(KeyCode::Char('M'));
    let labels = a.ui.mode.picker().expect("the map list").labels();
    let typed = labels
        .iter()
        .position(|l| l.contains("type a path"))
        .expect("a typed-path row");
    a.press(KeyCode::Home);
    for _ in 0..typed {
        a.press(KeyCode::Down);
    }
    a.press(KeyCode::Enter);
    retype(a, map);
    a.press(KeyCode::Enter);
}

/// The problems the open list holds.
fn problems(a: &App) -> Vec<antlab::grid::Scenario> {
    match a.ui.mode.picker().map(|p| &p.kind) {
        Some(PickerKind::Problems { problems, .. }) => problems.clone(),
        other => panic!("the problems list is open: {other:?}"),
    }
}

/// The problems of `scen` (read here, apart from the workbench) that name `map`.
fn problems_of(scen: &str, map: &str) -> Vec<antlab::grid::Scenario> {
    let text = std::fs::read_to_string(scen).unwrap_or_else(|e| panic!("{scen}: {e}"));
    let mut all = antlab::grid::parse_scen(&text, scen).expect("parses");
    all.retain(|s| s.map.ends_with(map));
    all
}

#[test]
fn typing_filters_a_list_and_backspace_widens_it_again() {
    let mut a = app(120, 40);
    a.press(KeyCode::Char('M'));
    let all = shown(&a);
    assert!(all.iter().any(|l| l.contains("paper")) && all.iter().any(|l| !l.contains("paper")));
    a.type_str("PAPer3");
    let rows = shown(&a);
    assert!(
        !rows.is_empty() && rows.iter().all(|l| l.contains("paper3")),
        "{rows:?}"
    );
    assert!(frame(&a).contains("“PAPer3”"), "{}", frame(&a));
    for _ in 0..6 {
        a.press(KeyCode::Backspace);
    }
    assert_eq!(shown(&a), all);
    // The chosen row is one shown: Enter opens it.
    a.type_str("paper30");
    a.press(KeyCode::Enter);
    assert_eq!(a.map().grid.rows(), 30, "{}", a.ui.message.text);
}

#[test]
#[cfg_attr(
    not(shared_movingai),
    ignore = "needs MovingAI's benchmarks: looked in ../shared/benchmarks/movingai (or $ANTLAB_SHARED_DIR/benchmarks/movingai); the maps and scenarios come from https://movingai.com/benchmarks/"
)]
fn m_offers_the_problems_of_every_scen_naming_the_map_and_a_number_jumps_to_one() {
    // MovingAI ships room-32-32-4-random-1.scen for room-32-32-4.map (no .map.scen).
    let map = crate::common::shared::movingai_file("room-32-32-4.map");
    let scen = crate::common::shared::movingai_file("room-32-32-4-random-1.scen");
    let truth = problems_of(&scen, "room-32-32-4.map");
    assert!(truth.len() > 100);
    let mut a = app(120, 40);
    open_typed(&mut a, &map);
    let listed = problems(&a);
    assert_eq!(listed.len(), truth.len());
    a.type_str("57");
    assert_eq!(a.ui.mode.picker().unwrap().selected, 57);
    a.press(KeyCode::Enter);
    assert_eq!((a.start(), a.target()), (truth[57].start, truth[57].goal));
}

#[test]
#[cfg_attr(
    not(shared_movingai),
    ignore = "needs MovingAI's benchmarks: looked in ../shared/benchmarks/movingai (or $ANTLAB_SHARED_DIR/benchmarks/movingai); the maps and scenarios come from https://movingai.com/benchmarks/"
)]
fn page_down_moves_by_the_rows_the_list_shows() {
    let map = crate::common::shared::movingai_file("arena.map");
    for (w, h) in [(80, 24), (160, 50)] {
        let mut a = app(w, h);
        open_typed(&mut a, &map);
        let f = frame(&a);
        // The rows between the pop-up's borders.
        let lines: Vec<Vec<char>> = f.lines().map(|l| l.chars().collect()).collect();
        let top = lines
            .iter()
            .position(|l| l.iter().collect::<String>().contains("┌ choose a problem"))
            .expect("the list");
        let t: String = lines[top].iter().collect();
        let left = t[..t.find("┌ choose").unwrap()].chars().count();
        // Down the pop-up's left border to its bottom corner.
        let visible = lines[top + 1..]
            .iter()
            .take_while(|l| l.get(left) != Some(&'└'))
            .count();
        assert!(visible > 3, "{f}");
        a.press(KeyCode::PageDown);
        assert_eq!(
            a.ui.mode.picker().unwrap().selected,
            visible,
            "{w}×{h}:\n{f}"
        );
        a.press(KeyCode::PageDown);
        assert_eq!(a.ui.mode.picker().unwrap().selected, 2 * visible);
        a.press(KeyCode::PageUp);
        assert_eq!(a.ui.mode.picker().unwrap().selected, visible);
    }
}

#[test]
#[cfg_attr(
    not(shared_movingai),
    ignore = "needs MovingAI's benchmarks: looked in ../shared/benchmarks/movingai (or $ANTLAB_SHARED_DIR/benchmarks/movingai); the maps and scenarios come from https://movingai.com/benchmarks/"
)]
fn problems_sort_and_filter_by_optimal_length() {
    let map = crate::common::shared::movingai_file("arena.map");
    let truth = problems_of(&format!("{map}.scen"), "arena.map");
    let mut a = app(120, 40);
    open_typed(&mut a, &map);
    let all = problems(&a);
    let p = a.ui.mode.picker().unwrap();
    let lengths = |rows: Vec<usize>| rows.into_iter().map(|i| all[i].optimal).collect::<Vec<_>>();
    assert_eq!(
        lengths(p.rows()),
        truth.iter().map(|s| s.optimal).collect::<Vec<_>>()
    );
    a.type_str(">0");
    let sorted = lengths(a.ui.mode.picker().unwrap().rows());
    assert!(sorted.windows(2).all(|w| w[0] <= w[1]), "{sorted:?}");
    assert_eq!(sorted.len(), truth.len());
    press_n(&mut a, KeyCode::Backspace, 1);
    a.type_str("40");
    let long = lengths(a.ui.mode.picker().unwrap().rows());
    assert_eq!(
        long.len(),
        truth.iter().filter(|s| s.optimal > 40.0).count()
    );
    assert!(long.iter().all(|&l| l > 40.0) && !long.is_empty());
    // The first shown is chosen: Enter opens the shortest problem above 40.
    a.press(KeyCode::Enter);
    let first = truth
        .iter()
        .filter(|s| s.optimal > 40.0)
        .min_by(|x, y| x.optimal.partial_cmp(&y.optimal).unwrap())
        .unwrap();
    assert_eq!(a.start(), first.start);
}

#[test]
#[cfg_attr(
    not(shared_movingai),
    ignore = "needs MovingAI's benchmarks: looked in ../shared/benchmarks/movingai (or $ANTLAB_SHARED_DIR/benchmarks/movingai); the maps and scenarios come from https://movingai.com/benchmarks/"
)]
fn snapshot_problems_filtered_by_optimal_length() {
    for (w, h) in [(80, 24), (160, 50)] {
        let mut a = app(w, h);
        open_typed(&mut a, &typed_path("arena.map"));
        a.type_str(">40");
        insta::assert_snapshot!(format!("problems_filtered_at_{w}x{h}"), frame(&a));
    }
}

#[test]
#[cfg_attr(
    not(shared_movingai),
    ignore = "needs MovingAI's benchmarks: looked in ../shared/benchmarks/movingai (or $ANTLAB_SHARED_DIR/benchmarks/movingai); the maps and scenarios come from https://movingai.com/benchmarks/"
)]
fn a_picked_problem_is_shown_centred_on_s_and_the_keys_go_to_s_and_t() {
    let map = crate::common::shared::movingai_file("random512-10-0.map");
    let mut a = app(80, 24);
    open_typed(&mut a, &map);
    // The longest problem: S and T far apart on the 512×512 map.
    a.type_str(">0");
    a.press(KeyCode::End);
    a.press(KeyCode::Enter);
    let (s, t) = (a.start(), a.target());
    assert!(
        s.row.abs_diff(t.row) + s.col.abs_diff(t.col) > 100,
        "{s} {t}"
    );
    let vp = a.viewport();
    assert!(vp.shows(s), "S {s} in view {vp:?}");
    // In the middle, give or take the map's edge.
    let mid = (vp.row + vp.rows / 2, vp.col + vp.cols / 2);
    assert!(
        s.row.abs_diff(mid.0) <= 1 || vp.row == 0 || vp.row + vp.rows == 512,
        "{vp:?}"
    );
    assert!(
        s.col.abs_diff(mid.1) <= 1 || vp.col == 0 || vp.col + vp.cols == 512,
        "{vp:?}"
    );
    a.press(KeyCode::Char(']'));
    assert!(a.viewport().shows(t), "T {t} in view {:?}", a.viewport());
    assert!(!a.viewport().shows(s));
    a.press(KeyCode::Char('['));
    assert!(a.viewport().shows(s));
    // Reopened, the same map offers its problems with the one running now chosen.
    let chosen = a.ui.mode.picker().map(|p| p.selected);
    assert_eq!(chosen, None);
    open_typed(&mut a, &map);
    let p = a.ui.mode.picker().expect("the problems");
    let running = &problems(&a)[p.selected];
    assert_eq!((running.start, running.goal), (s, t));
}
