//! What the panels draw of the reference A beside the live B: the statistics' A | B | B − A
//! rows, A's curve for the chart, the map's difference of the two best paths, the map
//! title's view name and the legend's entry. Each panel calls in here when a reference is
//! pinned and draws as before when none is.

use super::Scene;
use super::paint;
use crate::colony::Colony;
use crate::tui::command::Command;
use crate::tui::model::reference::MapView;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};

/// On A's best path only / on B's only / on both, in the difference view.
pub const A_ONLY: char = 'a';
pub const B_ONLY: char = 'b';
pub const BOTH: char = '●';
/// The colours of A's and B's best-so-far curves (A dimmer).
pub const A_COLOR: Color = Color::Gray;
pub const B_COLOR: Color = Color::Cyan;

/// Width of one value column of the A | B | B − A rows, at most and at least (a narrow
/// panel gives its values fewer decimals).
const COLUMN: usize = 8;
const COLUMN_MIN: usize = 5;
/// Width the B − A column keeps before A's and B's give way (`+0.5858`).
const DIFF_MIN: usize = 7;

/// A length in at most `width` characters (fewer decimals for long paths).
fn length(v: f64, width: usize) -> String {
    (0..=4)
        .rev()
        .map(|d| format!("{v:.d$}"))
        .find(|s| s.chars().count() <= width)
        .unwrap_or_else(|| format!("{v:.0}"))
}

/// `v` with its sign in at most `width` characters (fewer decimals when longer); a
/// difference that rounds to zero is `+0.0000`, never `-0.0000` (paths of equal length
/// summed in another order differ in the last bits).
pub(super) fn signed(v: f64, decimals: usize, width: usize) -> String {
    let mut s = format!("{v:+.decimals$}");
    if s.chars().all(|c| matches!(c, '-' | '+' | '0' | '.')) {
        s = format!("{:+.decimals$}", 0.0);
    }
    if s.chars().count() <= width || decimals == 0 {
        s
    } else {
        signed(v, decimals - 1, width)
    }
}

/// The widths of A's and B's columns (each followed by a space) and of B − A in a panel
/// `width` wide: B − A keeps a signed 4-decimal difference below 10 before A and B give way.
fn columns(width: usize) -> (usize, usize) {
    let room = width.saturating_sub(super::LABEL_W + 2);
    let col = (room.saturating_sub(DIFF_MIN) / 2).clamp(COLUMN_MIN, COLUMN);
    (col, room.saturating_sub(2 * col).max(COLUMN_MIN))
}

/// One row: the label, A's value, B's, and B − A, in columns of `col`.
fn row(scene: &Scene, label: &str, col: usize, [a, b, d]: [String; 3]) -> Line<'static> {
    super::stat_row(scene, label, format!("{a:<col$} {b:<col$} {d}"))
}

/// The statistics' rows comparing A and B (with their priorities, 0 kept longest), when a
/// reference is pinned: best length, turns, convergence iteration, ants at T, in a panel
/// `width` wide.
pub(super) fn stats_rows(scene: &Scene, width: usize) -> Option<Vec<(u8, Line<'static>)>> {
    let a = scene.reference()?;
    let (col, diff_w) = columns(width);
    let b = scene.colony();
    let dash = || "—".to_string();
    let gray = paint(scene, Style::new().fg(Color::Gray));
    let head = Line::from(vec![
        Span::styled(" ".repeat(super::LABEL_W), gray),
        Span::styled(
            format!("{:<col$} {:<col$} B − A", "A", "B"),
            gray.add_modifier(Modifier::UNDERLINED),
        ),
    ]);
    let (ab, bb) = (a.best(), b.best());
    let best = row(
        scene,
        "best",
        col,
        [
            ab.map_or_else(dash, |p| length(p.length, col)),
            bb.map_or_else(dash, |p| length(p.length, col)),
            match (ab, bb) {
                (Some(x), Some(y)) => signed(y.length - x.length, 4, diff_w),
                _ => dash(),
            },
        ],
    );
    let whole = |v: Option<usize>| v.map_or_else(dash, |v| v.to_string());
    let diff = |x: Option<usize>, y: Option<usize>| match (x, y) {
        (Some(x), Some(y)) => format!("{:+}", y as i64 - x as i64),
        _ => dash(),
    };
    let (at, bt) = (ab.map(|p| p.turns), bb.map(|p| p.turns));
    let turns = row(scene, "turns", col, [whole(at), whole(bt), diff(at, bt)]);
    let (ac, bc) = (a.convergence_iteration(), b.convergence_iteration());
    let converged = row(
        scene,
        "converged",
        col,
        [whole(ac), whole(bc), diff(ac, bc)],
    );
    // Success: the ants that reached T in each colony's last iteration.
    let last = |c: &Colony| {
        c.stats()
            .last()
            .map(|s| (s.succeeded, s.succeeded + s.dead))
    };
    let share = |v: Option<(usize, usize)>| v.map_or_else(dash, |(s, m)| format!("{s}/{m}"));
    let (al, bl) = (last(a), last(b));
    let at_t = row(
        scene,
        "at T",
        col,
        [share(al), share(bl), diff(al.map(|v| v.0), bl.map(|v| v.0))],
    );
    Some(vec![
        (0, head),
        (0, best),
        (1, turns),
        (1, converged),
        (2, at_t),
    ])
}

/// A's best-so-far per iteration (for the chart), when a reference is pinned.
pub(super) fn reference_curve(scene: &Scene) -> Option<Vec<(f64, f64)>> {
    let a = scene.reference()?;
    Some(
        a.stats()
            .iter()
            .filter_map(|s| Some((s.k as f64, s.best_so_far?)))
            .collect(),
    )
}

/// Per cell: 1 on A's best path only, 2 on B's only, 3 on both (0 elsewhere), when the
/// map shows the difference.
pub(super) fn diff_cells(scene: &Scene) -> Option<Vec<u8>> {
    if scene.map_view() != MapView::Diff {
        return None;
    }
    let a = scene.reference()?;
    let mut cells = vec![0u8; scene.map().grid.len()];
    for (c, bit) in [(a, 1u8), (scene.colony(), 2u8)] {
        for &i in c.best().map(|p| p.cells.as_slice()).unwrap_or(&[]) {
            if let Some(m) = cells.get_mut(i) {
                *m |= bit;
            }
        }
    }
    Some(cells)
}

/// The glyph and style of a cell of the difference view (`class` from [`diff_cells`]).
pub(super) fn diff_look(class: u8) -> Option<(char, Style)> {
    let bold = Style::new().add_modifier(Modifier::BOLD);
    match class {
        1 => Some((A_ONLY, bold.fg(Color::Magenta))),
        2 => Some((B_ONLY, bold.fg(Color::LightCyan))),
        3 => Some((BOTH, bold.fg(Color::Yellow))),
        _ => None,
    }
}

/// What the map title adds: which colony the map shows, when a reference is pinned.
pub(super) fn map_title(scene: &Scene) -> Option<String> {
    scene.reference()?;
    Some(format!(" · {}", scene.map_view().label()))
}

/// The legend's entry for the map views: its key, glyphs and what is shown now.
pub(super) fn legend_item(scene: &Scene) -> Option<(String, Vec<Span<'static>>, String)> {
    scene.reference()?;
    let key = if scene.interactive {
        scene.key(Command::CycleMapView)
    } else {
        String::new()
    };
    let glyphs = vec![
        Span::styled(A_ONLY.to_string(), paint(scene, diff_look(1)?.1)),
        Span::styled(B_ONLY.to_string(), paint(scene, diff_look(2)?.1)),
        Span::styled(BOTH.to_string(), paint(scene, diff_look(3)?.1)),
    ];
    let name = match scene.map_view() {
        MapView::Diff => "A only, B only, both".to_string(),
        v => format!("map shows {}", v.label()),
    };
    Some((key, glyphs, name))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_narrow_panel_narrows_a_and_b_before_the_difference() {
        // 80×24's statistics (36 inside), a wide map's (34), a wide panel, a tiny one.
        assert_eq!(columns(36), (8, 7));
        assert_eq!(columns(34), (7, 7));
        assert_eq!(columns(60), (8, 31));
        assert_eq!(columns(20), (5, 5));
        // From the narrowest that holds three of the narrowest columns.
        for w in super::super::LABEL_W + 2 + 3 * COLUMN_MIN..80 {
            let (col, diff) = columns(w);
            assert!(super::super::LABEL_W + 2 * (col + 1) + diff <= w, "{w}");
        }
    }

    #[test]
    fn values_fit_their_column() {
        assert_eq!(length(33.31370849898476, 8), "33.3137");
        assert_eq!(length(312.123456, 8), "312.1235");
        assert_eq!(length(4312.123456, 8), "4312.123");
        assert_eq!(length(174.0956, 7), "174.096");
        assert_eq!(signed(-0.62741699, 4, 8), "-0.6274");
        assert_eq!(signed(1234.5678, 4, 8), "+1234.57");
        assert_eq!(signed(-2.34321, 4, 5), "-2.34");
        assert!(length(123456789.0, 8).chars().count() <= 9);
        assert_eq!(signed(-3.5e-15, 4, 8), "+0.0000");
        assert_eq!(signed(-0.00004, 4, 8), "+0.0000");
        assert_eq!(signed(-0.00006, 4, 8), "-0.0001");
    }
}
