//! The verdict table, a pop-up: what was compared (A, B, seeds, map), then per metric A's
//! and B's mean ± std, the mean paired difference B − A, the two-sided Wilcoxon p (for
//! success McNemar's exact p) and B's wins/losses/ties over the seeds, then the plain
//! sentence — every number from the [`crate::tui::model::verdict::VerdictResult`] that
//! `paired::verdict` made.

use super::Scene;
use super::params::wrap_words;
use super::{fit_end, paint};
use crate::experiment::paired::{Metric, mcnemar_p, p_text};
use crate::experiment::stats::{Spread, TrialStats};
use crate::tui::command::Command;
use crate::tui::layout::{STATUS_HEIGHT, centered};
use crate::tui::model::verdict::VerdictResult;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph, Widget};

/// The table's width inside the border, and its columns.
const WIDTH: u16 = 76;
const LABEL: usize = 12;
const SIDE: usize = 17;
const DIFF: usize = 9;
const P: usize = 8;

/// "mean ± std" of `n` values with `decimals`, fewer when that would not leave a space
/// before the next column (a 118.5839 ± 4.2197 fills it); one value has no spread to show.
fn mean_std(s: Option<Spread>, n: usize, decimals: usize) -> String {
    s.map_or("—".into(), |s| {
        let text = |d: usize| {
            if n == 1 {
                format!("{:.d$}", s.mean)
            } else {
                format!("{:.d$} ± {:.d$}", s.mean, s.std)
            }
        };
        (1..=decimals)
            .rev()
            .map(text)
            .find(|t| t.chars().count() < SIDE)
            .unwrap_or_else(|| text(0))
    })
}

fn turns(t: &TrialStats) -> String {
    match (t.turns_mean, t.turns_std) {
        (Some(m), Some(_)) if t.succeeded == 1 => format!("{m:.2}"),
        (Some(m), Some(s)) => format!("{m:.2} ± {s:.2}"),
        _ => "—".into(),
    }
}

/// A p-value as the table's column shows it: "0.03", "< 0.001".
fn p_value(p: f64) -> String {
    p_text(p)
        .trim_start_matches("p ")
        .trim_start_matches("= ")
        .to_string()
}

fn wlt(wins: usize, losses: usize, ties: usize) -> String {
    format!("{wins}/{losses}/{ties}")
}

fn cells(label: &str, a: String, b: String, d: String, p: String, w: String) -> String {
    format!("{label:<LABEL$}{a:<SIDE$}{b:<SIDE$}{d:<DIFF$}{p:<P$}{w}")
}

/// Every line of the pop-up, for a result, the inside width and the most lines the
/// inside holds (the sentence and the footnote take what the table leaves, whole when it
/// is enough; shortened with `…`, never cut off by the border, when it is not).
fn lines(scene: &Scene, v: &VerdictResult, width: usize, max_rows: usize) -> Vec<Line<'static>> {
    let i = &v.inputs;
    let gray = paint(scene, Style::new().fg(Color::Gray));
    let bold = Style::new().add_modifier(Modifier::BOLD);
    let side = |who: &str, what: String, c: Color| {
        Line::from(vec![
            Span::styled(format!("{who} = "), paint(scene, bold.fg(c))),
            Span::raw(fit_end(&what, width.saturating_sub(4))),
        ])
    };
    let a_what = if i.pinned {
        format!("{} (the pinned reference)", i.a_label)
    } else {
        format!("{} (no reference pinned)", i.a_label)
    };
    let b_what = if i.b_changes.is_empty() {
        "the same as A".to_string()
    } else {
        format!("A with {}", i.b_changes)
    };
    let mut out = vec![
        side("A", a_what, super::ab::A_COLOR),
        side("B", b_what, super::ab::B_COLOR),
        Line::raw(""),
        Line::styled(
            cells(
                "",
                "A".into(),
                "B".into(),
                "B − A".into(),
                "p".into(),
                "win/loss/tie".into(),
            ),
            gray.add_modifier(Modifier::UNDERLINED),
        ),
    ];
    let p = &v.verdict.paired;
    let (only_b, only_a) = v.only_found();
    let n = p.seeds;
    out.push(Line::raw(cells(
        "success",
        format!("{}/{}", v.a.succeeded, v.a.runs),
        format!("{}/{}", v.b.succeeded, v.b.runs),
        format!("{:+}", v.b.succeeded as i64 - v.a.succeeded as i64),
        p_value(mcnemar_p(only_b, only_a)),
        wlt(only_b, only_a, n - only_a - only_b),
    )));
    let diff = |m: Metric, d: usize| {
        v.mean_difference(m)
            .map_or("—".into(), |x| super::ab::signed(x, d, DIFF - 1))
    };
    let metric_row = |label: &str, a: String, b: String, m: Metric, d: usize| {
        let t = p.get(m);
        Line::raw(cells(
            label,
            a,
            b,
            diff(m, d),
            p_value(t.p()),
            wlt(t.wins, t.losses, t.ties),
        ))
    };
    out.push(metric_row(
        "best length",
        mean_std(v.a.length, v.a.succeeded, 4),
        mean_std(v.b.length, v.b.succeeded, 4),
        Metric::Length,
        4,
    ));
    out.push(metric_row(
        "turns",
        turns(&v.a),
        turns(&v.b),
        Metric::Turns,
        2,
    ));
    out.push(metric_row(
        "convergence",
        mean_std(v.a.convergence, v.a.succeeded, 2),
        mean_std(v.b.convergence, v.b.succeeded, 2),
        Metric::Convergence,
        2,
    ));
    out.push(Line::raw(""));
    let runs = v.a_runs.len() + v.b_runs.len();
    // A stale table says so first: of the footnote, that matters most.
    let mut foot = String::new();
    if scene.verdict_inputs() != v.inputs {
        foot.push_str(&format!(
            "The map or the settings changed since: {} runs a new verdict. ",
            scene.key(Command::Verdict)
        ));
    }
    foot.push_str(&format!(
        "{runs} runs in {:.1} s. p: two-sided Wilcoxon signed-rank, paired by seed (success: McNemar's exact test); win/loss/tie: seeds where B is better/worse/the same, a failed run worse than any success; B − A: mean over seeds both solved.",
        v.seconds
    ));
    // The sentence first, then the footnote, each in what is left (a blank line after
    // the sentence); when the whole does not fit, the blank line above the table goes
    // before any text is shortened.
    let whole = |t: &str| wrap_words(t, width, usize::MAX).len();
    if out.len() + whole(&v.verdict.sentence) + 1 + whole(&foot) > max_rows {
        out.remove(2);
    }
    let left = max_rows.saturating_sub(out.len() + 1);
    let sentence = wrap_words(&v.verdict.sentence, width, left.max(1));
    let left = left.saturating_sub(sentence.len());
    for l in sentence {
        out.push(Line::styled(l, bold));
    }
    out.push(Line::raw(""));
    for l in wrap_words(&foot, width, left.max(1)) {
        out.push(Line::styled(l, gray));
    }
    out
}

pub fn render(scene: &Scene, area: Rect, buf: &mut Buffer) {
    let Some(v) = scene.last_verdict() else {
        return;
    };
    let room = Rect {
        height: area.height.saturating_sub(STATUS_HEIGHT),
        ..area
    };
    let w = (WIDTH + 2).min(room.width);
    let inner_w = w.saturating_sub(2) as usize;
    let body = lines(scene, v, inner_w, room.height.saturating_sub(2) as usize);
    let h = (body.len() as u16 + 2).min(room.height);
    let popup = centered(room, w, h);
    let i = &v.inputs;
    let last = i.seed.wrapping_add(i.runs as u64).wrapping_sub(1);
    let title = format!(
        " verdict: B against A, {} seeds ({}–{last}) on {} ",
        i.runs, i.seed, i.map
    );
    Clear.render(popup, buf);
    let block = Block::bordered().title(Line::styled(
        fit_end(&title, inner_w),
        super::title_style(scene),
    ));
    Paragraph::new(body).block(block).render(popup, buf);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_and_std_leave_a_space_before_the_next_column() {
        let spread = |mean, std| {
            Some(Spread {
                best: mean,
                mean,
                std,
            })
        };
        assert_eq!(mean_std(spread(28.6274, 0.5), 2, 4), "28.6274 ± 0.5000");
        // Four decimals would fill the 17 columns: three.
        assert_eq!(
            mean_std(spread(118.58394, 4.21972), 2, 4),
            "118.584 ± 4.220"
        );
        assert_eq!(mean_std(spread(88.3, 10.51), 2, 2), "88.30 ± 10.51");
        assert_eq!(mean_std(None, 0, 4), "—");
        assert_eq!(
            mean_std(spread(722.215, 0.0), 1, 3),
            "722.215",
            "one run has no spread"
        );
        for (mean, std) in [(1234.5678, 123.4567), (99999.9, 9999.9), (7.0, 0.0)] {
            let text = mean_std(spread(mean, std), 2, 4);
            assert!(text.chars().count() < SIDE, "{text}");
        }
    }
}
