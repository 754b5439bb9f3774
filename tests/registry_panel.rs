//! Every registry entry through the workbench's panel: `→` on the selected row changes
//! exactly that name, by the registry's step (or to the next choice), the panel shows the
//! new value, and the value survives a preset file written by `P` and read back.

use antlab::colony::registry::PARAMS;
use antlab::tui::{Action, App, export};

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
        let text = export::to_text(&export::render_buffer(&app, 160, 50));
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
