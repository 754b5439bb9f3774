//! The status line: the message (or the prompt, or a question) and the key hints of the
//! current mode, from the keymap; a message longer than the line goes on into the hints'
//! row instead of losing its end. And the notice shown instead of everything on a
//! too-small terminal.

use super::Scene;
use super::paint;
use crate::tui::command::{Answer, Command};
use crate::tui::keymap::Scope;
use crate::tui::layout::{MIN_HEIGHT, MIN_WIDTH};
use crate::tui::mode::{Mode, PromptKind, Question};
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget, Wrap};

/// The question's text with the keys that answer it.
fn question_text(scene: &Scene, q: &Question) -> String {
    let yes = scene.key(Command::Answer(Answer::Yes));
    let no = scene.key(Command::Answer(Answer::No));
    match q {
        Question::Quit => format!(
            "unsaved map edits: {yes} quit without saving · {} save and quit · {no} stay",
            scene.key(Command::Answer(Answer::SaveFirst))
        ),
        Question::ReloadMap(_) => format!(
            "the map file changed on disk but the map has unsaved edits: {yes} reload it (edits lost) · {no} keep the edits"
        ),
        Question::ReplaceMapFile(p) => format!(
            "{} is already there: {yes} replace it with this map · {no} keep it",
            p.display()
        ),
        Question::ReplacePresetFile(p) => format!(
            "{} is already there: {yes} replace it with the preset · {no} keep it",
            p.display()
        ),
        Question::ReplaceTuningLog { log, .. } => format!(
            "{} (the preset's tuning log) is already there: {yes} replace it with this session's · {no} keep it (nothing saved)",
            log.display()
        ),
        Question::EndpointsFormat { path, .. } => format!(
            "{} is a MovingAI map, which cannot hold S and T: {} save as native text {} · {} save it and S, T as a line of its .scen · {no} cancel",
            path.display(),
            scene.key(Command::Answer(Answer::NativeText)),
            path.with_extension("txt").display(),
            scene.key(Command::Answer(Answer::ScenLine)),
        ),
        Question::DiscardEdits(new) => format!(
            "open {}? the map's unsaved edits would be lost: {yes} open it · {no} keep editing",
            new.path.display()
        ),
    }
}

fn prompt_label(kind: &PromptKind) -> String {
    match kind {
        PromptKind::Param(name) => format!("{name} = "),
        PromptKind::SaveAs => "save the map as: ".into(),
        PromptKind::NewMap => "new map size (ROWSxCOLS): ".into(),
        PromptKind::RandomMap => "random obstacles, density 0–0.9: ".into(),
        PromptKind::SavePreset => "save the parameters as a preset: ".into(),
        PromptKind::OpenMap => "open the map file (or a .scen): ".into(),
        PromptKind::OpenPreset => "load the preset file: ".into(),
        PromptKind::VerdictSeeds => "verdict seeds (runs of A and of B each): ".into(),
        PromptKind::LandscapeSeeds => "landscape seeds per cell: ".into(),
        PromptKind::GoToIteration => "go to the end of iteration (0: the start): ".into(),
    }
}

/// The hints of the mode that fit `width`: the least important dropped first.
fn hints(scene: &Scene, width: usize) -> String {
    let mut all = scene.keymap().hints(Scope::of(&scene.ui.mode));
    // A list that is only read has nothing to open.
    if let Mode::Picker { picker, .. } = &scene.ui.mode
        && !picker.chooses()
    {
        let open = scene.keymap().hint_label(Command::PickerChoose);
        all.retain(|(_, label, _)| Some(*label) != open);
    }
    // With a reference A pinned, tuning B and comparing it with A is what comes next: the
    // comparison's keys go before the others of the screen and editing the map (which
    // rebuilds both) after them, so that at 80 columns the row shows run, step, tune, the
    // map view and the verdict.
    if scene.reference().is_some() && matches!(scene.ui.mode, Mode::Normal) {
        let label = |c| scene.keymap().hint_label_in(c, Scope::Normal);
        let (ab, edit) = (
            [label(Command::CycleMapView), label(Command::Verdict)],
            label(Command::ToggleEdit),
        );
        for (_, l, priority) in &mut all {
            if ab.contains(&Some(*l)) {
                *priority = 1;
            } else if edit == Some(*l) {
                *priority = 3;
            }
        }
    }
    let texts: Vec<String> = all.iter().map(|(k, l, _)| format!("{k} {l}")).collect();
    let mut by_priority: Vec<usize> = (0..all.len()).collect();
    by_priority.sort_by_key(|&i| (all[i].2, i));
    let mut keep = vec![false; all.len()];
    // Each hint but the first costs its separator, " · ", too.
    let mut used = 0;
    for i in by_priority {
        let w = texts[i].chars().count() + 3;
        if used + w <= width + 3 {
            keep[i] = true;
            used += w;
        }
    }
    texts
        .into_iter()
        .zip(keep)
        .filter_map(|(t, k)| k.then_some(t))
        .collect::<Vec<_>>()
        .join(" · ")
}

/// The background jobs, for the hint row: what runs, how far, and how to cancel it.
fn jobs(scene: &Scene) -> Option<String> {
    let j = scene.ui.jobs.last()?;
    let progress = match (j.total > 0, j.left) {
        (true, Some(left)) if j.done < j.total => {
            format!(" {}/{} · {}", j.done, j.total, left_text(left))
        }
        (true, _) => format!(" {}/{}", j.done, j.total),
        _ => String::new(),
    };
    let cancel = if j.cancelling {
        String::new()
    } else {
        format!(" · {} cancels", scene.key(Command::Cancel))
    };
    Some(format!("[{}{progress}…{cancel}]", j.what))
}

/// A job's time left, rounded as a person would say it: `<1 s left`, `40 s left`,
/// `2 min 5 s left`.
fn left_text(left: std::time::Duration) -> String {
    let s = left.as_secs_f64().round() as u64;
    match s {
        0 => "<1 s left".into(),
        1..60 => format!("{s} s left"),
        _ => format!("{} min {} s left", s / 60, s % 60),
    }
}

/// `text` cut into lines of at most `width` characters, at spaces where possible.
fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest: Vec<char> = text.chars().collect();
    while rest.len() > width && width > 0 {
        let cut = rest[..width]
            .iter()
            .rposition(|&c| c == ' ')
            .filter(|&i| i > width / 2)
            .unwrap_or(width);
        out.push(rest[..cut].iter().collect());
        rest = rest[cut..].to_vec();
        while rest.first() == Some(&' ') {
            rest.remove(0);
        }
    }
    out.push(rest.into_iter().collect());
    out
}

/// The hint row's mark while live edits are on.
const LIVE: &str = " LIVE EDITS";

pub fn render(scene: &Scene, area: Rect, buf: &mut Buffer) {
    let (text, style) = match &scene.ui.mode {
        Mode::Question { question, .. } => (
            question_text(scene, question),
            Style::new()
                .fg(Color::Black)
                .bg(Color::Yellow)
                .add_modifier(Modifier::BOLD),
        ),
        Mode::Prompt { prompt, .. } => (
            format!("{}{}▏", prompt_label(&prompt.kind), prompt.text),
            Style::new().fg(Color::White).bg(Color::Blue),
        ),
        _ if scene.message.error => (
            scene.message.text.clone(),
            Style::new()
                .fg(Color::LightRed)
                .add_modifier(Modifier::BOLD),
        ),
        _ => (scene.message.text.clone(), Style::new().fg(Color::White)),
    };
    let style = paint(scene, style);
    let width = area.width as usize;
    let mut lines = wrap(&format!(" {text}"), width);
    let hint_row = area.height > 1;
    let gray = paint(scene, Style::new().fg(Color::DarkGray));
    // A message of two lines takes the hints' row; a longer one ends in an ellipsis and
    // the messages list shows it whole. While a job runs, its progress keeps that row.
    // (A question or a prompt is never cut: the user answers or types it.)
    let asking = matches!(scene.ui.mode, Mode::Question { .. } | Mode::Prompt { .. });
    let job = jobs(scene).filter(|_| scene.interactive && !asking);
    let keep_lines = if job.is_some() { 1 } else { 2 };
    if lines.len() > keep_lines {
        let more = format!("… ({} shows it all)", scene.key(Command::Messages));
        let keep = width.saturating_sub(more.chars().count());
        let last = keep_lines - 1;
        lines[last] = lines[last].chars().take(keep).collect::<String>() + &more;
        lines.truncate(keep_lines);
    }
    for (i, l) in lines.iter().enumerate().take(area.height as usize) {
        let row = Rect {
            y: area.y + i as u16,
            height: 1,
            ..area
        };
        buf.set_style(row, style);
        buf.set_stringn(area.x, row.y, l, width, style);
    }
    if hint_row && lines.len() == 1 && scene.interactive {
        let mut spans = Vec::new();
        let mut room = width.saturating_sub(1);
        if scene.bench.live_edits() {
            room = room.saturating_sub(LIVE.chars().count());
            spans.push(Span::styled(
                LIVE,
                paint(
                    scene,
                    Style::new().fg(Color::Green).add_modifier(Modifier::BOLD),
                ),
            ));
        }
        if let Some(j) = job {
            room = room.saturating_sub(j.chars().count() + 1);
            spans.push(Span::styled(
                format!(" {j}"),
                paint(scene, Style::new().fg(Color::Yellow)),
            ));
        }
        spans.push(Span::styled(format!(" {}", hints(scene, room)), gray));
        buf.set_line(area.x, area.y + 1, &Line::from(spans), area.width);
    }
}

/// Drawn instead of the panels when the terminal is below the minimum (with the question
/// of quitting, when one is asked: only quitting acts there).
pub fn too_small(scene: &Scene, area: Rect, buf: &mut Buffer) {
    let mut text = format!(
        "The terminal is too small: {}×{}. antlab needs at least {MIN_WIDTH}×{MIN_HEIGHT}. Enlarge the window (or press {} to quit).",
        area.width,
        area.height,
        scene.key(Command::Quit)
    );
    if let Some(q) = scene.ui.mode.question() {
        text = format!("{text}\n\n{}", question_text(scene, q));
    }
    Paragraph::new(text)
        .wrap(Wrap { trim: true })
        .render(area, buf);
}
