//! Every registry entry through the workbench's panel: `→` on the selected row changes
//! exactly that name, by the registry's step (or to the next choice), the panel shows the
//! new value, and the value survives a preset file written by `P` and read back.

use crate::common::cli::{antlab, json};
use crate::common::tui::frame_at;
use antlab::colony::registry::PARAMS;
use antlab::tui::{Action, App};

#[test]
fn every_registry_entry_steps_from_the_panel_and_round_trips_a_preset() {
    for (i, spec) in PARAMS.iter().enumerate() {
        let mut app = App::bundled();
        app.dispatch(Action::Resize(160, 50));
        let before = app.colony().config().clone();
        app.ui.selected = i;
        let want = spec.stepped(&before, 1);
        app.dispatch(Action::Command(antlab::tui::Command::ChangeParam(1)));
        let after = app.colony().config().clone();
        assert_eq!(spec.get(&after), want, "{}", spec.name);
        let changed = antlab::colony::registry::differences(&before, &after);
        assert_eq!(changed.len(), 1, "{}: {changed:?}", spec.name);
        // The panel shows the row with its new value (switches as a box).
        let text = frame_at(&app, 160, 50);
        let row = text
            .lines()
            .find(|l| l.contains(&format!("▶ {}", spec.name)))
            .unwrap_or_else(|| panic!("{} is not on screen", spec.name));
        let shown = match want {
            antlab::colony::Value::Bool(true) => "[x]".to_string(),
            antlab::colony::Value::Bool(false) => "[ ]".to_string(),
            other => other.to_string(),
        };
        assert!(row.contains(&shown), "{}: {row}", spec.name);
        // A preset saved from these values reads back the same value.
        let preset = antlab::preset::Preset::from_config("p", &after, None);
        let back = antlab::preset::Preset::parse(&preset.to_ron(), "p.ron").unwrap();
        assert_eq!(spec.get(&back.config()), want, "{}", spec.name);
    }
}

/// `antlab run --json` with these arguments (a tiny colony: the values are what is read).
fn run_json(args: &[String]) -> serde_json::Value {
    let mut all = vec!["run", "--set", "ants=2", "--set", "iterations=1", "--json"];
    all.extend(args.iter().map(String::as_str));
    json(&antlab(&all))
}

#[test]
fn every_registry_entry_round_trips_through_set_and_a_preset_file_in_the_binary() {
    // The value the panel's → gives each name (never its default), as `--set name=value`
    // and inside a preset file the workbench would save: the run records exactly it.
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("registry_panel");
    std::fs::create_dir_all(&dir).unwrap();
    for spec in PARAMS {
        let mut app = App::bundled();
        app.ui.selected = PARAMS.iter().position(|p| p.name == spec.name).unwrap();
        app.dispatch(Action::Command(antlab::tui::Command::ChangeParam(1)));
        let want = spec.get(app.colony().config());
        assert_ne!(
            want,
            spec.default_value(),
            "{}: the step changed it",
            spec.name
        );
        let json = serde_json::to_value(want).unwrap();
        // ants and iterations are set small first; a later --set of the same name wins.
        let set = run_json(&["--set".into(), format!("{}={want}", spec.name)]);
        assert_eq!(set["preset"][spec.name], json, "--set {}", spec.name);
        let file = dir.join(format!("{}.ron", spec.name));
        antlab::preset::Preset::from_config("p", app.colony().config(), None)
            .save(&file)
            .unwrap();
        let from_file = run_json(&["--preset".into(), file.display().to_string()]);
        if !matches!(spec.name, "ants" | "iterations") {
            assert_eq!(from_file["preset"][spec.name], json, "preset {}", spec.name);
        }
    }
}
