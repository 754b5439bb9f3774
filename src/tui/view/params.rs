//! The parameter panel: every SPEC 6 name with its value, the selected one highlighted,
//! switches as check boxes, values that differ from the loaded preset marked `*`. A list
//! taller than the panel scrolls with the selection. Under the list, the selected
//! parameter's details from the registry: symbol, equation, range, when a change applies,
//! the preset's (and the reference A's) value when the live one differs, and its meaning —
//! shortened at a word with `…` when the panel has no room for all of it.

use super::Scene;
use super::{fit_end, fit_start, paint};
use crate::colony::Variant;
use crate::colony::registry::{Effect, ParamSpec};
use crate::colony::registry::{PARAMS, Value};
use crate::tui::command::Command;
use crate::tui::layout::param_rows;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Widget};

/// The panel's title: the variant running and where the values came from (a file preset
/// by its path), shortened to fit.
fn title(scene: &Scene, area: Rect) -> String {
    let config = scene.colony().config();
    let variant = Variant::of(&config.strategies).map_or("custom switches", |v| v.name());
    let source = scene.preset_label();
    let room = (area.width as usize).saturating_sub(4);
    // While A is pinned the rows show A │ B: the title says which side is which (the
    // column heads have no row on a short panel).
    let room = if scene.reference_config().is_some() {
        room.saturating_sub(6)
    } else {
        room
    };
    let text = title_of(variant, &source, room);
    if scene.reference_config().is_some() {
        format!("{text} · A│B")
    } else {
        text
    }
}

/// [`title`]'s text for the variant and the preset's label in `room` characters.
fn title_of(variant: &str, source: &str, room: usize) -> String {
    if source == variant {
        return format!("parameters · {variant}");
    }
    let head = format!("parameters · {variant} · ");
    let head = if head.chars().count() + 8 > room {
        format!("{variant} · ")
    } else {
        head
    };
    let left = room.saturating_sub(head.chars().count());
    format!("{head}{}", fit_start(source, left))
}

pub fn render(scene: &Scene, area: Rect, buf: &mut Buffer) {
    let config = scene.colony().config();
    let block = Block::bordered().title(Line::styled(
        format!(" {} ", title(scene, area)),
        super::title_style(scene),
    ));
    let inner = block.inner(area);
    block.render(area, buf);
    if inner.height == 0 || inner.width < 10 {
        return;
    }
    let keys = format!(
        "{}–{}",
        scene.key(Command::Variant(Variant::Aco)),
        scene.key(Command::Variant(Variant::MsAaco))
    );
    let variant = match Variant::of(&config.strategies) {
        Some(v) if scene.interactive => format!("variant {} ({keys} switch)", v.name()),
        Some(v) => format!("variant {}", v.name()),
        None if scene.interactive => format!("variant: custom switches ({keys} presets)"),
        None => "variant: custom switches".into(),
    };
    let layout = param_rows(area, scene.ui.selected, PARAMS.len());
    let (first, rows) = (layout.first, layout.rows);
    let preset = scene.preset_config();
    let w = inner.width as usize;
    let reference = scene.reference_config();
    // B's value of each visible row, `* ` before one that differs from the loaded preset.
    let b_values: Vec<String> = PARAMS
        .iter()
        .enumerate()
        .skip(first)
        .take(rows)
        .map(|(k, spec)| {
            let shown = shown_value(spec, config, k == scene.ui.selected);
            if spec.differs(config, preset) {
                format!("{CHANGED} {shown}")
            } else {
                shown
            }
        })
        .collect();
    // While A is pinned, A | B side by side: each column as wide as its widest visible
    // value, together at most half the row (the names keep the rest). An option equal on
    // both sides is shown once across both columns (`no-corner-cut` twice would take the
    // names' room), so it does not widen them.
    let once = |spec: &ParamSpec, a: &crate::colony::Config| {
        !spec.is_number() && !spec.is_switch() && !spec.differs(config, a)
    };
    let half = (w.saturating_sub(2) / 2).max(8);
    let (a_w, b_w) = match reference {
        Some(a) => {
            let (mut a_w, mut b_w) = (1, 1);
            for (k, spec) in PARAMS.iter().enumerate().skip(first).take(rows) {
                if !once(spec, a) {
                    a_w = a_w.max(shown_value(spec, a, false).chars().count());
                    b_w = b_w.max(b_values[k - first].chars().count());
                }
            }
            let room = half.saturating_sub(3);
            // A keeps half when B needs more, else what B leaves.
            let a_w = a_w.min((room / 2).max(room.saturating_sub(b_w)));
            (a_w, b_w.min(room.saturating_sub(a_w)))
        }
        None => (0, 0),
    };
    if layout.header {
        let heads = match reference {
            Some(_) => format!("{:>a_w$}   {:>b_w$}", "A", "B"),
            None => String::new(),
        };
        let hw = heads.chars().count();
        let gray = paint(scene, Style::new().fg(Color::Gray));
        buf.set_stringn(
            inner.x,
            inner.y,
            fit_end(&variant, w.saturating_sub(hw + usize::from(hw > 0))),
            w,
            gray,
        );
        buf.set_stringn(
            inner.x + w.saturating_sub(hw) as u16,
            inner.y,
            heads,
            w,
            gray.add_modifier(Modifier::BOLD),
        );
    }
    for (k, spec) in PARAMS.iter().enumerate().skip(first).take(rows) {
        let name = spec.name;
        let y = inner.y + layout.list_top() + (k - first) as u16;
        let changed = spec.differs(config, preset);
        let selected = k == scene.ui.selected;
        let marker = if selected { "▶ " } else { "  " };
        let shown = b_values[k - first].clone();
        // While A is pinned: A's value, then B's; `≠` between them where they differ.
        let differs = reference.is_some_and(|a| spec.differs(config, a));
        let shown = match reference {
            Some(a) if once(spec, a) => shown,
            Some(a) => {
                let a_shown = fit_start(&shown_value(spec, a, false), a_w);
                let sep = if differs { DIFFERS } else { '│' };
                format!("{a_shown:>a_w$} {sep} {:>b_w$}", fit_start(&shown, b_w))
            }
            None => shown,
        };
        // The value never takes the name's room: at most half the row.
        let shown = fit_start(&shown, half);
        let vw = shown.chars().count();
        let name_w = w.saturating_sub(2 + vw + 1).min(24);
        let mut label: String = name.chars().take(name_w).collect();
        if name.chars().count() > name_w && name_w > 0 {
            label.pop();
            label.push('…');
        }
        let pad = w.saturating_sub(2 + label.chars().count() + vw);
        let style = if selected && scene.ui.color {
            Style::new()
                .fg(Color::Black)
                .bg(Color::Cyan)
                .add_modifier(Modifier::BOLD)
        } else if selected {
            Style::new().add_modifier(Modifier::REVERSED | Modifier::BOLD)
        } else if differs {
            paint(
                scene,
                Style::new().fg(DIFFERS_COLOR).add_modifier(Modifier::BOLD),
            )
        } else if changed {
            paint(scene, Style::new().fg(Color::Yellow))
        } else if spec.is_switch() {
            paint(scene, Style::new().fg(Color::LightBlue))
        } else {
            Style::new()
        };
        let line = Line::from(vec![
            Span::raw(marker),
            Span::raw(label),
            Span::raw(" ".repeat(pad)),
            Span::raw(shown),
        ])
        .style(style);
        buf.set_line(inner.x, y, &line, inner.width);
    }
    let detail_y = inner.y + layout.list_top() + rows as u16;
    let spec = &PARAMS[scene.ui.selected.min(PARAMS.len() - 1)];
    let lines = details(scene, spec, w, layout.detail as usize);
    for (i, line) in lines.into_iter().enumerate() {
        buf.set_line(inner.x, detail_y + i as u16, &line, inner.width);
    }
    let hint_y = detail_y + layout.detail;
    if layout.hint > 0 && scene.interactive {
        let k = |c| scene.key(c);
        let items = vec![
            (
                0,
                format!(
                    "{}{} choose",
                    k(Command::SelectParam(-1)),
                    k(Command::SelectParam(1))
                ),
            ),
            (
                0,
                format!(
                    "{}{} change",
                    k(Command::ChangeParam(-1)),
                    k(Command::ChangeParam(1))
                ),
            ),
            (2, format!("{} type", k(Command::TypeParam))),
            (
                1,
                format!(
                    "{}{} reset one/all",
                    k(Command::ResetParam),
                    k(Command::ResetParams)
                ),
            ),
        ];
        let gray = paint(scene, Style::new().fg(Color::DarkGray));
        for (i, text) in pack(items, w, layout.hint as usize).into_iter().enumerate() {
            let y = hint_y + i as u16;
            if y < inner.bottom() {
                buf.set_stringn(inner.x, y, text, w, gray);
            }
        }
    }
}

/// Marks a value that differs from the loaded preset.
pub const CHANGED: char = '*';
/// Stands between A's and B's values where they differ (`│` where they are equal), and
/// the colour of such a row.
pub const DIFFERS: char = '≠';
const DIFFERS_COLOR: Color = Color::LightMagenta;

/// `spec`'s value in `config` as a row shows it: a switch as a check box, an option
/// between ‹ › when `selected` (←→ cycle it), a number in [`super::value_text`] form.
fn shown_value(spec: &ParamSpec, config: &crate::colony::Config, selected: bool) -> String {
    let value = spec.get(config);
    if let Value::Bool(on) = value {
        if on { "[x]" } else { "[ ]" }.to_string()
    } else if !spec.is_number() && selected {
        format!("‹{value}›")
    } else {
        super::value_text(&value)
    }
}

/// When a change of `spec` applies, in a word.
fn applies(spec: &ParamSpec) -> &'static str {
    match spec.effect {
        Effect::Live => "live",
        Effect::NextIteration => "next iteration",
        Effect::Restart => "restarts",
    }
}

/// The selected parameter's details in `rows` lines of `width`: the facts first
/// (`ρ · Eq. 4 · [0, 1) · live · *preset 0.2`; on a narrow panel the least important give
/// way), then the meaning in the lines left, ending in `…` at a word when it does not fit.
fn details(scene: &Scene, spec: &ParamSpec, width: usize, rows: usize) -> Vec<Line<'static>> {
    if rows == 0 || width == 0 {
        return Vec::new();
    }
    let config = scene.colony().config();
    // (priority, text) in the order shown; 0 is kept longest.
    let mut facts: Vec<(u8, String)> = Vec::new();
    if !spec.symbol.is_empty() && spec.symbol != spec.name {
        facts.push((0, spec.symbol.to_string()));
    }
    facts.push((1, spec.equation.to_string()));
    facts.push((0, spec.range_text()));
    facts.push((3, applies(spec).to_string()));
    let preset = scene.preset_config();
    if spec.differs(config, preset) {
        facts.push((
            1,
            format!("{CHANGED}preset {}", super::value_text(&spec.get(preset))),
        ));
    }
    // A's value, when it is neither B's nor (already said) the preset's.
    if let Some(a) = scene.reference_config()
        && spec.differs(config, a)
        && spec.differs(preset, a)
    {
        facts.push((2, format!("A {}", super::value_text(&spec.get(a)))));
    }
    if !spec.is_active(config)
        && let Some(c) = spec.condition
    {
        facts.push((
            2,
            match c.equals {
                crate::colony::Value::Bool(true) => format!("unused: needs {}", c.param),
                v => format!("unused unless {} = {v}", c.param),
            },
        ));
    }
    let fact_rows = if rows >= 4 { 2 } else { 1 };
    let facts = pack(facts, width, fact_rows);
    let bold = paint(
        scene,
        Style::new().fg(Color::White).add_modifier(Modifier::BOLD),
    );
    let gray = paint(scene, Style::new().fg(Color::Gray));
    let mut out: Vec<Line> = facts
        .iter()
        .map(|l| Line::styled(l.clone(), bold))
        .collect();
    let left = rows.saturating_sub(out.len());
    out.extend(
        wrap_words(spec.meaning, width, left)
            .into_iter()
            .map(|l| Line::styled(l, gray)),
    );
    out
}

/// `items` joined by ` · ` into at most `rows` lines of `width`, whole items per line;
/// while they do not fit, the item of the largest priority number is left out.
fn pack(mut items: Vec<(u8, String)>, width: usize, rows: usize) -> Vec<String> {
    loop {
        let mut lines: Vec<String> = Vec::new();
        for (_, text) in &items {
            match lines.last_mut() {
                Some(l) if l.chars().count() + 3 + text.chars().count() <= width => {
                    l.push_str(" · ");
                    l.push_str(text);
                }
                _ => lines.push(text.clone()),
            }
        }
        let fits = lines.len() <= rows && lines.iter().all(|l| l.chars().count() <= width);
        if fits || items.len() <= 1 {
            lines.truncate(rows);
            return lines.iter().map(|l| fit_words(l, width)).collect();
        }
        let worst = (0..items.len())
            .max_by_key(|&i| (items[i].0, i))
            .unwrap_or(0);
        items.remove(worst);
    }
}

/// `text` in at most `width` characters, cut after a whole word with `…` when longer.
fn fit_words(text: &str, width: usize) -> String {
    wrap_words(text, width, 1).pop().unwrap_or_default()
}

/// `text` in at most `rows` lines of `width`, broken at spaces; when it needs more, the
/// last line ends in `…` after a whole word (a word longer than a line is cut).
pub(crate) fn wrap_words(text: &str, width: usize, rows: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        let n = line.chars().count();
        if n > 0 && n + 1 + word.chars().count() > width {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    if !line.is_empty() {
        lines.push(line);
    }
    let fits = lines.len() <= rows && lines.iter().all(|l| l.chars().count() <= width);
    if fits {
        return lines;
    }
    // Shortened on purpose: whole words of what fits, then `…`.
    lines.truncate(rows);
    if let Some(last) = lines.last_mut() {
        let mut words: Vec<&str> = last.split(' ').collect();
        loop {
            let joined = words.join(" ");
            if joined.chars().count() < width || words.len() <= 1 {
                let mut cut: String = joined.chars().take(width.saturating_sub(1)).collect();
                cut.push('…');
                *last = cut;
                break;
            }
            words.pop();
        }
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::wrap_words;

    #[test]
    fn facts_that_do_not_fit_give_way_by_priority() {
        let items = vec![
            (5, "guidance rule".to_string()),
            (4, "3.1, Alg. 1 l. 39".to_string()),
            (0, "both / either".to_string()),
            (2, "restarts".to_string()),
        ];
        assert_eq!(
            super::pack(items.clone(), 36, 1),
            ["both / either · restarts"]
        );
        assert_eq!(
            super::pack(items.clone(), 36, 2),
            [
                "guidance rule · 3.1, Alg. 1 l. 39",
                "both / either · restarts"
            ]
        );
        assert_eq!(
            super::pack(items, 80, 1),
            ["guidance rule · 3.1, Alg. 1 l. 39 · both / either · restarts"]
        );
    }

    #[test]
    fn a_long_meaning_is_shortened_after_a_whole_word() {
        let text = "turn penalty: weight of c (1 when the step changes direction) in η'";
        assert_eq!(
            wrap_words(text, 30, 3),
            [
                "turn penalty: weight of c (1",
                "when the step changes",
                "direction) in η'"
            ]
        );
        let short = wrap_words(text, 30, 2);
        assert_eq!(
            short,
            ["turn penalty: weight of c (1", "when the step changes…"]
        );
        assert!(short.iter().all(|l| l.chars().count() <= 30));
        assert_eq!(wrap_words(text, 12, 1), ["turn…"]);
        // A single word longer than the line is cut, still marked.
        assert_eq!(wrap_words("abcdefghij", 5, 1), ["abcd…"]);
        assert_eq!(wrap_words("fits", 5, 1), ["fits"]);
    }
}
