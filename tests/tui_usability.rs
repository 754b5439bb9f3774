//! The workbench's small things a user meets at once: the panel, errors and titles that fit
//! at 80×24, prompts before a file is replaced, legends and labels that say what is drawn,
//! Ctrl keys apart from bare letters. Each test drives the workbench as a user does — keys
//! and mouse events through `App::handle`, the frame drawn by the same function as the
//! terminal — and checks what the user sees.

use crate::common::tui::{app, app_on_unsaved, ctrl, frame_at, mouse, press_n, retype, sized};
use antlab::grid::{Map, MapFormat, Pos};
use antlab::preset::Preset;
use antlab::tui::app::AppSetup;
use antlab::tui::{App, export};
use ratatui::buffer::Buffer;
use ratatui::crossterm::event::{KeyCode, MouseButton, MouseEventKind};
use ratatui::style::Color;

/// The workbench on the native map `text` (unsaved, named `name`) in a `w × h` terminal.
fn app_on_text(text: &str, name: &str, w: u16, h: u16) -> App {
    let map = Map::parse(text, name, MapFormat::Native).expect("test map parses");
    app_on_unsaved(map, name, w, h)
}

/// Replaces the prompt's prefilled text with `s` and presses Enter.
fn answer_prompt(a: &mut App, s: &str) {
    retype(a, s);
    a.press(KeyCode::Enter);
}

/// The rows of the buffer whose cells have foreground `fg`, within columns `cols`.
fn rows_with(buf: &Buffer, fg: Color, cols: std::ops::Range<u16>) -> Vec<u16> {
    let mut rows = Vec::new();
    for y in 0..buf.area.height {
        if cols
            .clone()
            .any(|x| buf[(x, y)].fg == fg && buf[(x, y)].symbol() != " ")
        {
            rows.push(y);
        }
    }
    rows
}

/// The columns of the buffer whose cells have foreground `fg`, within rows `rows`.
fn cols_with(buf: &Buffer, fg: Color, rows: std::ops::Range<u16>) -> Vec<u16> {
    let mut cols = Vec::new();
    for x in 0..buf.area.width {
        if rows
            .clone()
            .any(|y| buf[(x, y)].fg == fg && buf[(x, y)].symbol() != " ")
        {
            cols.push(x);
        }
    }
    cols
}

// ----- 1 -------------------------------------------------------------------------------

#[test]
fn parameter_panel_is_visible_at_80x24_with_the_selection_and_its_neighbours() {
    let mut a = app(80, 24);
    let t = frame_at(&a, 80, 24);
    assert!(t.contains("▶ ants"), "{t}");
    assert!(t.contains("iterations"), "{t}");
    // Down to `a` (after q0_initial): it and both neighbours are on screen.
    let i = antlab::colony::Config::NAMES
        .iter()
        .position(|&n| n == "a")
        .expect("a");
    press_n(&mut a, KeyCode::Down, i);
    let t = frame_at(&a, 80, 24);
    assert!(t.lines().any(|l| l.contains("▶ a ")), "{t}");
    assert!(t.contains("q0_initial"), "{t}");
    assert!(t.contains("w_hmax"), "{t}");
    // The change the arrow makes is visible too.
    a.press(KeyCode::Right);
    let t = frame_at(&a, 80, 24);
    assert!(
        t.lines().any(|l| l.contains("▶ a ") && l.contains("1.5")),
        "{t}"
    );
}

#[test]
fn a_long_preset_error_keeps_its_line_and_column_at_80x24() {
    let mut a = app(80, 24);
    let file = "/home/someone/experiments/2024-06/presets/my-long-preset-name.ron";
    let err = Preset::parse("(params: (rho: 1.5))", file).unwrap_err();
    a.apply_preset(Err(err));
    let t = frame_at(&a, 80, 24);
    assert!(t.contains("my-long-preset-name.ron:1:"), "{t}");
}

// ----- 2 -------------------------------------------------------------------------------

#[test]
fn save_as_asks_before_replacing_another_file() {
    let dir = tempfile::tempdir().expect("temp dir");
    let maze = dir.path().join("maze.txt");
    let original = std::fs::read_to_string("maps/maze.txt").expect("maps/maze.txt");
    std::fs::write(&maze, &original).expect("write");
    let mut a = app(120, 40);
    a.press(KeyCode::Char('e'));
    a.press(KeyCode::Char('l'));
    a.press(KeyCode::Char('x'));
    a.press(KeyCode::Char('W'));
    answer_prompt(&mut a, &maze.display().to_string());
    assert_eq!(
        std::fs::read_to_string(&maze).expect("read"),
        original,
        "the maze is still there"
    );
    let t = frame_at(&a, 120, 40);
    assert!(t.contains("replace"), "a question on screen: {t}");
    // n keeps the file; asked again, y replaces it.
    a.press(KeyCode::Char('n'));
    assert_eq!(std::fs::read_to_string(&maze).expect("read"), original);
    assert!(a.is_dirty());
    a.press(KeyCode::Char('W'));
    answer_prompt(&mut a, &maze.display().to_string());
    a.press(KeyCode::Char('y'));
    let saved = Map::load(&maze).expect("saved map loads");
    assert_eq!(saved.grid, a.map().grid);
    assert!(!a.is_dirty());
    // Saving again to the file now loaded does not ask.
    a.press(KeyCode::Char('x'));
    a.press(KeyCode::Char('w'));
    assert!(!a.is_dirty(), "{}", a.ui.message.text);
}

// ----- 3 -------------------------------------------------------------------------------

#[test]
fn the_chart_legend_hides_no_data() {
    let mut a = app(160, 50);
    press_n(&mut a, KeyCode::Char('n'), 5);
    let t = frame_at(&a, 160, 50);
    let chart_top = t
        .lines()
        .position(|l| l.contains("convergence"))
        .expect("the chart");
    for (i, l) in t.lines().enumerate() {
        if l.contains("best so far") {
            assert_eq!(i, chart_top, "the legend is in the title row only:\n{t}");
        }
    }
}

// ----- 4 -------------------------------------------------------------------------------

#[test]
fn a_best_so_far_equal_to_the_optimum_is_drawn_on_its_row() {
    let mut a = app(160, 50);
    a.finish_now();
    let opt = a
        .baseline(antlab::search::Algo::AStar)
        .expect("planned")
        .length;
    let best = a.colony().best().expect("a path").length;
    assert!((best - opt).abs() < 1e-9, "this run reaches the optimum");
    let buf = export::render_buffer(&a, 160, 50);
    let chart = a.areas().chart;
    // The rightmost columns of the plot: the best-so-far there equals the optimum.
    let right = chart.right() - 4..chart.right() - 1;
    let left_plot = chart.x + 8..chart.x + 12;
    let best_rows = rows_with(&buf, Color::Cyan, right);
    let opt_rows = rows_with(&buf, Color::Green, left_plot);
    let lowest_best = best_rows
        .iter()
        .max()
        .expect("best so far drawn on the right");
    let opt_row = opt_rows
        .iter()
        .max()
        .expect("the optimum line drawn on the left");
    assert_eq!(
        lowest_best, opt_row,
        "best {best_rows:?}, optimum {opt_rows:?}"
    );
}

#[test]
fn a_best_above_the_optimum_never_shares_its_row_and_the_optimum_line_stays_whole() {
    // At 80×24 the plot is a few rows high: a best a few per cent above the optimum fell
    // on the optimum's row and hid its line where it ran.
    let mut a = app(80, 24);
    let mut tried = 0;
    loop {
        a.press(KeyCode::Char('n'));
        tried += 1;
        let opt = a
            .baseline(antlab::search::Algo::AStar)
            .expect("planned")
            .length;
        let best = a.colony().best().map(|b| b.length);
        if best.is_some_and(|b| b > opt + 1e-9) && tried >= 3 {
            break;
        }
        assert!(tried < 50, "no iteration ends above the optimum");
    }
    let buf = export::render_buffer(&a, 80, 24);
    let chart = a.areas().chart;
    let plot = chart.x + 1..chart.right() - 1;
    let opt_row = rows_with(&buf, Color::Green, plot.clone())
        .into_iter()
        .filter(|&y| y > chart.y && y + 1 < chart.bottom())
        .max_by_key(|&y| {
            plot.clone()
                .filter(|&x| buf[(x, y)].fg == Color::Green)
                .count()
        })
        .expect("the optimum line");
    let cyan = rows_with(&buf, Color::Cyan, plot.clone());
    assert!(
        cyan.iter().all(|&y| y < opt_row),
        "best so far on rows {cyan:?}, the optimum on {opt_row}:\n{}",
        frame_at(&a, 80, 24)
    );
    // The optimum's line runs from the y axis to the border, unbroken.
    let green: Vec<u16> = plot
        .clone()
        .filter(|&x| buf[(x, opt_row)].fg == Color::Green && buf[(x, opt_row)].symbol() != " ")
        .collect();
    let first = *green.first().expect("green cells");
    assert_eq!(
        green.len(),
        (chart.right() - 1 - first) as usize,
        "{}",
        frame_at(&a, 80, 24)
    );
}

// ----- 5 -------------------------------------------------------------------------------

#[test]
fn ctrl_letters_are_not_the_bare_letters() {
    let mut a = app(120, 40);
    ctrl(&mut a, 'n');
    assert_eq!(a.colony().iterations_done(), 0, "Ctrl-N does not step");
    a.press(KeyCode::Char('n'));
    ctrl(&mut a, 'r');
    assert_eq!(a.colony().iterations_done(), 1, "Ctrl-R does not restart");
    ctrl(&mut a, 'z');
    assert_eq!(a.viewport().cell_w, 2, "Ctrl-Z does not zoom");
    ctrl(&mut a, 'p');
    assert!(!a.ui.overlays.heat, "Ctrl-P does not toggle the heat");
    a.press(KeyCode::Char('e'));
    a.press(KeyCode::Char('l'));
    ctrl(&mut a, 'x');
    assert!(!a.is_dirty(), "Ctrl-X does not toggle an obstacle");
    a.press(KeyCode::Char('x'));
    ctrl(&mut a, 'w');
    assert!(
        !frame_at(&a, 120, 40).contains("save the map as"),
        "Ctrl-W does not save"
    );
    ctrl(&mut a, 'q');
    assert!(!a.should_quit(), "Ctrl-Q does not quit");
}

// ----- 6 -------------------------------------------------------------------------------

#[test]
fn a_file_preset_is_labelled_by_its_path_and_the_title_follows_the_variant_key() {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("my.ron");
    // A file whose internal name is a shipped preset's.
    std::fs::write(&path, "(name: \"msaaco\", params: (a: 2.0))\n").expect("write");
    let preset = Preset::load(&path).expect("loads");
    let mut setup = AppSetup::bundled(preset);
    setup.preset_path = Some(path.clone());
    let mut a = sized(App::new(setup).expect("valid"), 120, 40);
    let t = frame_at(&a, 120, 40);
    let title = t
        .lines()
        .find(|l| l.contains("parameters"))
        .expect("the parameter panel");
    assert!(title.contains("my.ron"), "{title}");
    assert!(!title.contains("preset msaaco"), "{title}");
    a.press(KeyCode::Char('1'));
    let t = frame_at(&a, 120, 40);
    let title = t
        .lines()
        .find(|l| l.contains("parameters"))
        .expect("the parameter panel");
    assert!(
        title.contains("aco ") && !title.contains("msaaco"),
        "{title}"
    );
}

// ----- 8 -------------------------------------------------------------------------------

#[test]
fn fewest_turns_is_labelled_among_shortest_paths_and_never_a_negative_gap() {
    let mut a = app(120, 40);
    press_n(&mut a, KeyCode::Char('n'), 3);
    let t = frame_at(&a, 120, 40);
    assert!(t.contains("shortest"), "{t}");
    assert!(!t.contains("gap -") && !t.contains("gap −"), "{t}");
    let ft = a
        .baseline(antlab::search::Algo::FewestTurns)
        .expect("planned")
        .turns;
    let row = t
        .lines()
        .find(|l| l.contains("shortest"))
        .expect("the fewest-turns row");
    assert!(row.contains(&format!("{ft} turns")), "{row}");
}

// ----- 9 -------------------------------------------------------------------------------

#[test]
fn the_status_line_and_the_statistics_agree_on_the_iteration() {
    let mut a = app(120, 40);
    a.press(KeyCode::Char('n'));
    assert_eq!(a.colony().iterations_done(), 1);
    assert!(a.ui.message.text.contains("1/100"), "{}", a.ui.message.text);
    let t = frame_at(&a, 120, 40);
    assert!(t.contains("iteration  1/100"), "{t}");
    assert!(!t.contains("2/100"), "{t}");
}

// ----- 10 ------------------------------------------------------------------------------

#[test]
fn the_q0_row_shows_the_q0_in_force() {
    let mut a = app(120, 40);
    press_n(&mut a, KeyCode::Char('n'), 2);
    a.set_param("q0_initial", "0.9");
    let q0 = a.colony().q0();
    let t = frame_at(&a, 120, 40);
    let row = t.lines().find(|l| l.contains("│q0 ")).expect("the q0 row");
    assert!(row.contains(&format!("{q0:.3}")), "{q0}: {row}");
}

// ----- 11 ------------------------------------------------------------------------------

#[test]
fn modified_means_differs_from_the_file() {
    let mut a = app(120, 40);
    a.press(KeyCode::Char('e'));
    a.press(KeyCode::Char('l'));
    a.press(KeyCode::Char('x'));
    assert!(a.is_dirty());
    a.press(KeyCode::Char('x'));
    assert!(!a.is_dirty(), "toggled twice: as in the file");
    a.press(KeyCode::Char('x'));
    a.press(KeyCode::Char('j'));
    a.press(KeyCode::Char('x'));
    a.press(KeyCode::Char('u'));
    a.press(KeyCode::Char('u'));
    assert!(!a.is_dirty(), "every edit undone");
    a.press(KeyCode::Char('q'));
    assert!(a.should_quit(), "q does not ask");
}

// ----- 12 ------------------------------------------------------------------------------

#[test]
fn render_refuses_sizes_below_the_minimum_and_prints_no_interactive_hints() {
    let bin = env!("CARGO_BIN_EXE_antlab");
    let out = std::process::Command::new(bin)
        .args(["render", "--size", "60x20"])
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("80") && err.contains("24"), "{err}");
    assert!(out.stdout.is_empty());
    let out = std::process::Command::new(bin)
        .args(["render", "--size", "80x24", "--iterations", "3"])
        .output()
        .expect("runs");
    assert!(out.status.success());
    let t = String::from_utf8_lossy(&out.stdout);
    for hint in [
        "space run",
        "? help",
        "press",
        "r restarts",
        "(n runs one)",
        "Enter type",
    ] {
        assert!(!t.contains(hint), "{hint:?} in\n{t}");
    }
}

// ----- 14 ------------------------------------------------------------------------------

#[test]
fn a_sure_move_is_not_99_and_one_candidate_is_singular() {
    // A corridor: after the first move the ant has exactly one way on.
    let mut a = app_on_text("S....T\n", "corridor.txt", 120, 40);
    a.press(KeyCode::Char('.'));
    let m = a.colony().next_move().expect("walking");
    assert_eq!(m.candidates.len(), 1);
    let t = frame_at(&a, 120, 40);
    let row = t.lines().find(|l| l.contains('@')).expect("the map row");
    assert!(!row.contains("99"), "{row}");
    assert!(
        t.contains("1 candidate,") || t.contains("1 candidate "),
        "{t}"
    );
    assert!(!t.contains("1 candidates"), "{t}");
}

#[test]
fn with_q0_the_greedy_candidate_and_q0_are_shown() {
    let mut a = app(120, 40);
    a.press(KeyCode::Char('n'));
    a.press(KeyCode::Char('.'));
    let m = a.colony().next_move().expect("walking");
    assert!(m.q0 > 0.0);
    let t = frame_at(&a, 120, 40);
    assert!(t.contains("greedy"), "{t}");
    assert!(t.contains(&format!("q0 {:.3}", m.q0)), "{t}");
    // On the map the greedy (argmax) candidate stands out; its chance includes q0.
    let kept: Vec<_> = m
        .candidates
        .iter()
        .filter(|c| c.guided || m.fallback)
        .collect();
    let best = kept
        .iter()
        .map(|c| c.weight)
        .fold(f64::NEG_INFINITY, f64::max);
    let greedy = kept.iter().find(|c| c.weight == best).expect("a candidate");
    let buf = export::render_buffer(&a, 120, 40);
    let (x, y) = a.viewport().screen_of(greedy.cell).expect("on screen");
    assert_eq!(buf[(x, y)].bg, Color::Yellow, "the greedy candidate's cell");
    let others = kept.iter().filter(|c| c.weight != best);
    for c in others {
        let (x, y) = a.viewport().screen_of(c.cell).expect("on screen");
        assert_eq!(buf[(x, y)].bg, Color::LightGreen, "{}", c.cell);
    }
    let chance = (1.0 - m.q0) * greedy.probability + m.q0;
    let shown = format!("{:02}", (chance * 100.0).round() as u32);
    assert_eq!(
        format!("{}{}", buf[(x, y)].symbol(), buf[(x + 1, y)].symbol()),
        shown
    );
}

// ----- 15 ------------------------------------------------------------------------------

#[test]
fn the_heat_legend_shows_all_eight_levels_and_its_scale() {
    let mut a = app(120, 40);
    a.press(KeyCode::Char('p'));
    press_n(&mut a, KeyCode::Char('n'), 3);
    let t = frame_at(&a, 120, 40);
    assert!(t.contains("·:-=+*#%"), "{t}");
    let tau = a.colony().cell_pheromone();
    let max = tau.iter().copied().fold(0.0, f64::max);
    let min = tau
        .iter()
        .copied()
        .filter(|&x| x > 0.0)
        .fold(f64::INFINITY, f64::min);
    // The levels are logarithmic when τ spans more than a factor of 4, else linear.
    let scale = if max / min > 4.0 { "log" } else { "linear" };
    assert!(
        t.contains(&format!("τ {scale} {min:.3}…{max:.3}")),
        "{scale} {min}…{max}: {t}"
    );
}

// ----- 16 ------------------------------------------------------------------------------

#[test]
fn a_drag_shows_the_cell_under_the_cursor() {
    let mut a = app(120, 40);
    a.press(KeyCode::Char('e'));
    let vp = a.viewport();
    let (x0, y0) = vp.screen_of(Pos::new(16, 2)).expect("on screen");
    let (x1, y1) = vp.screen_of(Pos::new(16, 8)).expect("on screen");
    a.handle(mouse(MouseEventKind::Down(MouseButton::Left), x0, y0));
    a.handle(mouse(MouseEventKind::Drag(MouseButton::Left), x1, y1));
    assert!(a.ui.message.text.contains("16,8"), "{}", a.ui.message.text);
}

// ----- 17 ------------------------------------------------------------------------------

#[test]
fn a_random_map_that_walls_t_off_says_so_and_g_draws_another() {
    let mut a = app(120, 40);
    a.press(KeyCode::Char('e'));
    a.press(KeyCode::Char('g'));
    answer_prompt(&mut a, "0.8");
    assert!(a.ui.message.error, "{}", a.ui.message.text);
    assert!(
        a.ui.message.text.contains("unreachable"),
        "{}",
        a.ui.message.text
    );
    let first = a.map().grid.clone();
    a.press(KeyCode::Char('g'));
    answer_prompt(&mut a, "0.8");
    assert_ne!(a.map().grid, first, "g draws another map");
}

// ----- 18 ------------------------------------------------------------------------------

#[test]
fn dead_ants_have_their_own_glyph_and_the_stats_say_where_they_died() {
    let trap = std::fs::read_to_string("maps/u-trap.txt").expect("maps/u-trap.txt");
    let mut a = app_on_text(&trap, "u-trap.txt", 160, 50);
    // Walk ants of the first iteration one by one until some have died.
    let mut dead = 0;
    for _ in 0..50 {
        a.press(KeyCode::Char('m'));
        dead = a
            .colony()
            .ants()
            .iter()
            .filter(|x| x.status() == antlab::colony::AntStatus::Dead)
            .count();
        if dead >= 2 && a.colony().in_iteration() {
            break;
        }
    }
    assert!(dead >= 2, "ants die in the trap");
    let t = frame_at(&a, 160, 50);
    assert!(t.contains('†'), "{t}");
    let died = t.lines().find(|l| l.contains("died")).expect("a death row");
    let g = &a.map().grid;
    let cell = a
        .colony()
        .ants()
        .iter()
        .find(|x| x.status() == antlab::colony::AntStatus::Dead)
        .map(|x| g.pos(x.position()))
        .expect("a dead ant");
    assert!(t.contains(&cell.to_string()), "{cell} named: {died}");
}

// ----- 20 ------------------------------------------------------------------------------

/// The text right before each top-right and bottom-right corner: a clipped title ends in a
/// letter there instead of the border or a space.
fn clipped_titles(t: &str) -> Vec<String> {
    let mut bad = Vec::new();
    for line in t.lines() {
        let chars: Vec<char> = line.chars().collect();
        for (i, &c) in chars.iter().enumerate() {
            if (c == '┐' || c == '┘') && i > 0 && !matches!(chars[i - 1], '─' | ' ' | '┌' | '└')
            {
                let from = i.saturating_sub(20);
                bad.push(chars[from..=i].iter().collect());
            }
        }
    }
    bad
}

#[test]
fn no_panel_title_is_clipped_at_any_size() {
    for (w, h) in [
        (80, 24),
        (90, 28),
        (100, 30),
        (110, 24),
        (120, 40),
        (140, 45),
        (160, 50),
        (200, 60),
    ] {
        let mut a = app(w, h);
        press_n(&mut a, KeyCode::Char('n'), 2);
        a.press(KeyCode::Char('p'));
        a.press(KeyCode::Char('o'));
        let t = frame_at(&a, w, h);
        let bad = clipped_titles(&t);
        assert!(bad.is_empty(), "{w}×{h}: {bad:?}\n{t}");
        a.press(KeyCode::Char('e'));
        let t = frame_at(&a, w, h);
        let bad = clipped_titles(&t);
        assert!(bad.is_empty(), "{w}×{h} editing: {bad:?}\n{t}");
    }
}

// ----- 21 ------------------------------------------------------------------------------

#[test]
fn a_map_picker_opens_maps_from_the_workbench() {
    let mut a = app(120, 40);
    a.press(KeyCode::Char('M'));
    let t = frame_at(&a, 120, 40);
    assert!(t.contains("maze.txt"), "the picker lists maps/: {t}");
    assert!(t.contains("u-trap.txt"), "{t}");
}

// ----- 22 ------------------------------------------------------------------------------

#[test]
fn the_chart_x_axis_grows_with_the_iterations_so_far() {
    let mut a = app(160, 50);
    press_n(&mut a, KeyCode::Char('n'), 6);
    let chart = a.areas().chart;
    let t = frame_at(&a, 160, 50);
    let rows: Vec<String> = t
        .lines()
        .map(|l| {
            l.chars()
                .skip(chart.x as usize)
                .take(chart.width as usize)
                .collect()
        })
        .collect();
    // The x axis's labels: the last row inside the chart's border.
    let labels = &rows[chart.bottom() as usize - 2];
    let numbers: Vec<f64> = labels
        .split(|c: char| !c.is_ascii_digit() && c != '.')
        .filter_map(|w| w.parse().ok())
        .collect();
    let last = numbers.iter().copied().fold(0.0, f64::max);
    assert!(
        (6.0..=20.0).contains(&last),
        "the axis ends near the 6 iterations so far, not at K: {labels:?}"
    );
    let inside = rows[chart.y as usize..chart.bottom() as usize].join("\n");
    assert!(
        inside.contains("K=100") || inside.contains("K 100"),
        "K marked: {inside}"
    );
    // The data spans most of the plot.
    let buf = export::render_buffer(&a, 160, 50);
    let cols = cols_with(&buf, Color::Yellow, chart.y + 1..chart.bottom() - 3);
    let (lo, hi) = (
        *cols.first().expect("the mean line"),
        *cols.last().expect("the mean line"),
    );
    assert!(
        (hi - lo) as f64 > 0.4 * chart.width as f64,
        "6 iterations span {lo}..{hi} of a {}-column chart",
        chart.width
    );
}
