//! The guided optimum in the workbench: a background job computes it (the frame never
//! waits), the statistics panel shows it beside A* with the gap split of the current best,
//! a result for an older setting is dropped, Esc cancels it; and when every ant of an
//! iteration dies the status line says why.

use crate::common::tui::frame_at;
use antlab::grid::{Endpoints, Pos, ProblemSpec};
use antlab::preset::builtin::builtin;
use antlab::tui::App;
use antlab::tui::action::{Action, Command};
use antlab::tui::app::AppSetup;
use antlab::tui::effect::Effect;
use antlab::tui::jobs::{Job, JobContext, JobEvent};
use ratatui::crossterm::event::KeyCode;

/// The workbench on a public map (S 0,0, T 19,19) with msaaco, its effects not yet run.
fn open(map: &str) -> App {
    let problem = ProblemSpec {
        map: Some(crate::common::shared::public_maps().join(map)),
        scen: None,
        scen_index: 0,
        start: Some(Pos::new(0, 0)),
        target: Some(Pos::new(19, 19)),
        diagonal: Default::default(),
    }
    .load(Endpoints::Require)
    .unwrap();
    let preset = builtin("msaaco").unwrap();
    App::new(AppSetup {
        problem,
        config: preset.config(),
        seed: 1,
        preset,
        preset_path: None,
    })
    .unwrap()
}

/// The guided-optimum jobs among `effects`.
fn guided_jobs(effects: Vec<Effect>) -> Vec<Job> {
    effects
        .into_iter()
        .filter_map(|e| match e {
            Effect::Spawn(j) if j.what.contains("guided") => Some(j),
            _ => None,
        })
        .collect()
}

/// Runs `job` as its thread would, and hands the result to the app.
fn finish(a: &mut App, job: Job) {
    let (id, result) = (job.id, (job.work)(&JobContext::inline()));
    let _ = a.update(Action::Job(JobEvent::Done { id, result }));
}

#[test]
#[cfg_attr(
    not(shared_public_maps),
    ignore = "needs the public ACO maps: looked in ../shared/maps-found (or $ANTLAB_SHARED_DIR/maps-found); they come from public ACO repositories on GitHub, each named in that folder's INDEX.md"
)]
fn the_stats_show_the_split_once_the_background_job_finishes() {
    let mut a = open("classic_yiqun_20x20.txt");
    let jobs = guided_jobs(a.update(Action::Resize(160, 50)));
    assert_eq!(jobs.len(), 1, "one job for the setting in force");
    // Until it reports, the panel says so; nothing blocked.
    assert!(frame_at(&a, 160, 50).contains("guided     computing…"));
    assert!(a.guided_optimum().is_none());
    for _ in 0..10 {
        a.press(KeyCode::Char('n'));
    }
    // A frame passes: no second job for the same setting.
    assert!(guided_jobs(a.update(Action::Tick)).is_empty());
    finish(&mut a, jobs.into_iter().next().unwrap());
    let (o, astar) = a.guided_optimum().expect("the result is kept");
    let g = o.outcome.walk().unwrap().length;
    assert!((g - 39.313708).abs() < 1e-5, "{g}");
    assert!((astar.unwrap() - 37.899495).abs() < 1e-5);
    let text = frame_at(&a, 160, 50);
    assert!(text.contains("guided     39.3137 (exact)"), "{text}");
    let split = a.gap_split_now().unwrap().to_string();
    let best = a.colony().best().unwrap().length;
    if (best - g).abs() < 1e-9 {
        assert_eq!(
            split,
            "3.73 % above A*, all of it structural (guided optimum 39.3137)"
        );
        assert!(
            text.contains("gap        3.73 % above A*, all of it"),
            "{text}"
        );
    } else {
        assert!(split.contains("3.73 % structural"), "{split}");
    }
}

#[test]
#[cfg_attr(
    not(shared_public_maps),
    ignore = "needs the public ACO maps: looked in ../shared/maps-found (or $ANTLAB_SHARED_DIR/maps-found); they come from public ACO repositories on GitHub, each named in that folder's INDEX.md"
)]
fn a_guidance_change_starts_again_and_the_stale_result_is_dropped() {
    let mut a = open("rps_test2_20x20.txt");
    let old = guided_jobs(a.update(Action::Resize(120, 40)));
    assert_eq!(old.len(), 1);
    // A guidance setting changes before the job reports: a new job, the old one cancelled.
    let effects = a.update(Action::SetParam {
        name: "guidance_rule".into(),
        value: "either".into(),
    });
    let old_id = old[0].id;
    assert!(
        effects
            .iter()
            .any(|e| matches!(e, Effect::Cancel(id) if *id == old_id)),
        "{effects:?}"
    );
    let new = guided_jobs(effects);
    assert_eq!(new.len(), 1);
    // The old job's result comes late: dropped.
    finish(&mut a, old.into_iter().next().unwrap());
    assert!(a.guided_optimum().is_none());
    finish(&mut a, new.into_iter().next().unwrap());
    assert!(a.guided_optimum().is_some());
    // A setting the guided optimum does not depend on starts nothing.
    let effects = a.update(Action::SetParam {
        name: "rho".into(),
        value: "0.3".into(),
    });
    assert!(guided_jobs(effects).is_empty());
    assert!(a.guided_optimum().is_some());
    // Esc cancels a running one, as for other background jobs.
    let effects = a.update(Action::SetParam {
        name: "guidance_reference".into(),
        value: "current".into(),
    });
    let job = guided_jobs(effects).pop().expect("a new job");
    let effects = a.update(Action::Command(Command::Cancel));
    assert!(
        effects
            .iter()
            .any(|e| matches!(e, Effect::Cancel(id) if *id == job.id)),
        "{effects:?}"
    );
}

#[test]
#[cfg_attr(
    not(shared_public_maps),
    ignore = "needs the public ACO maps: looked in ../shared/maps-found (or $ANTLAB_SHARED_DIR/maps-found); they come from public ACO repositories on GitHub, each named in that folder's INDEX.md"
)]
fn when_every_ant_dies_the_status_line_says_why() {
    // Before the guided optimum is known: where most died, and that it is coming.
    let mut a = open("dvnam_image_data3_20x20.txt");
    let jobs = guided_jobs(a.update(Action::Resize(120, 40)));
    a.press(KeyCode::Char('n'));
    let m = &a.ui.message;
    assert!(m.error, "{}", m.text);
    assert!(
        m.text
            .starts_with("every ant died this iteration — most at "),
        "{}",
        m.text
    );
    assert!(m.text.contains("of 50 ants"), "{}", m.text);
    // Once known, the reason: no guided walk reaches T here.
    finish(&mut a, jobs.into_iter().next().unwrap());
    a.press(KeyCode::Char('n'));
    assert_eq!(
        a.ui.message.text,
        "every ant died this iteration — every guided walk dies here; try dead_end = backtrack"
    );
}

#[test]
#[cfg_attr(
    not(shared_public_maps),
    ignore = "needs the public ACO maps: looked in ../shared/maps-found (or $ANTLAB_SHARED_DIR/maps-found); they come from public ACO repositories on GitHub, each named in that folder's INDEX.md"
)]
fn stats_panel_with_the_gap_split_at_80x24() {
    let mut a = open("classic_yiqun_20x20.txt");
    a.dispatch(Action::Resize(80, 24)); // jobs run inline here
    for _ in 0..20 {
        a.press(KeyCode::Char('n'));
    }
    let text = frame_at(&a, 80, 24);
    // The statistics panel: right of the map, above the legend.
    let panel: Vec<String> = text
        .lines()
        .take_while(|l| !l.contains("legend"))
        .map(|l| l.chars().skip(41).collect())
        .collect();
    insta::assert_snapshot!(panel.join("\n"));
}
