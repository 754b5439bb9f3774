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

/// The lines of the pop-up in `frame` whose top border contains `title`, inside its
/// borders, trailing blanks dropped.
fn popup_lines(frame: &str, title: &str) -> Vec<String> {
    let lines: Vec<Vec<char>> = frame.lines().map(|l| l.chars().collect()).collect();
    let top = lines
        .iter()
        .position(|l| l.iter().collect::<String>().contains(title))
        .unwrap_or_else(|| panic!("no {title:?} in\n{frame}"));
    let corner = |c: char| {
        lines[top]
            .iter()
            .position(|&x| x == c)
            .unwrap_or_else(|| panic!("no {c} in\n{frame}"))
    };
    let (left, right) = (corner('┌'), corner('┐'));
    lines[top + 1..]
        .iter()
        .take_while(|l| l.get(left) != Some(&'└'))
        .map(|l| {
            let inside: String = l[left + 1..right.min(l.len())].iter().collect();
            inside.trim_end().to_string()
        })
        .collect()
}

#[test]
fn the_message_list_breaks_lines_between_words() {
    let mut a = app(80, 24);
    // A message of many words, longer than the list is wide.
    a.press(KeyCode::Char('A'));
    let message = a.ui.message.text.clone();
    assert!(message.chars().count() > 80, "{message}");
    a.press(KeyCode::Char('v'));
    let rows = popup_lines(&frame(&a), "messages");
    let first: Vec<&str> = rows
        .iter()
        .map(|r| r.trim_start_matches("▶ ").trim())
        .take_while(|r| !r.is_empty())
        .collect();
    let words: Vec<&str> = message.split(' ').collect();
    let shown: Vec<&str> = first
        .iter()
        .flat_map(|r| r.split(' '))
        .take(words.len())
        .collect();
    assert_eq!(shown, words, "rows {first:#?}");
}

/// A host that keeps background jobs instead of running them (a verdict still running).
#[derive(Default)]
struct Held {
    jobs: Vec<antlab::tui::jobs::Job>,
}

impl antlab::tui::effect::Host for Held {
    fn spawn(&mut self, job: antlab::tui::jobs::Job) -> Option<antlab::tui::Action> {
        self.jobs.push(job);
        None
    }
    fn cancel(&mut self, _: antlab::tui::jobs::JobId) {}
    fn terminal(&mut self, _: antlab::tui::effect::TerminalEffect) {}
    fn watch_map(&mut self, _: Option<&std::path::Path>) {}
    fn watch_preset(&mut self, _: Option<&std::path::Path>) {}
}

#[test]
fn the_verdict_footnote_is_whole_at_80x24() {
    let mut a = app(80, 24);
    a.set_param("ants", "5");
    a.set_param("iterations", "5");
    a.press(KeyCode::Char('A'));
    a.set_param("a", "3");
    let mut held = Held::default();
    a.apply(
        antlab::tui::Action::Command(antlab::tui::Command::Verdict),
        &mut held,
    );
    // B changes while the verdict runs: its table says so in its footnote.
    a.set_param("rho", "0.3");
    let job = held
        .jobs
        .into_iter()
        .find(|j| j.what.contains("verdict"))
        .expect("the verdict's job");
    let result = (job.work)(&antlab::tui::jobs::JobContext::inline());
    a.dispatch(antlab::tui::Action::Job(
        antlab::tui::jobs::JobEvent::Done { id: job.id, result },
    ));
    let f = frame(&a);
    let rows = popup_lines(&f, "verdict:");
    let text = rows.join(" ");
    assert!(text.contains("runs a new verdict."), "{f}");
    assert!(!text.contains('…'), "{text}\n{f}");
}
