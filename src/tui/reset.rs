//! Going back to the loaded preset from the parameter panel: the selected parameter, or
//! every one. Both go through [`App::apply_config`] like any other live change (numbers
//! live, a switch by a restart with the same seed), so they are applied, reported and
//! recorded the same way.

use super::app::App;
use crate::colony::registry;

impl App {
    /// The selected parameter back to the preset's value.
    pub(crate) fn reset_param(&mut self) {
        let spec = self.selected_spec();
        let want = spec.get(&self.preset_config);
        if spec.get(self.colony.config()) == want {
            self.ui.say(format!(
                "{} = {want} already (the preset's value)",
                spec.name
            ));
            return;
        }
        self.set_param_value(spec.name, want);
    }

    /// Every parameter back to the preset's values.
    pub(crate) fn reset_params(&mut self) {
        let next = self.preset_config.clone();
        let changes: Vec<String> = registry::differences(self.colony.config(), &next)
            .into_iter()
            .map(|(p, now, back)| format!("{} {now} → {back}", p.name))
            .collect();
        if changes.is_empty() {
            self.ui.say(format!(
                "every value is the preset's already ({})",
                self.preset_label()
            ));
            return;
        }
        let what = format!("reset to the preset: {}", changes.join(", "));
        self.apply_config(next, &what);
    }
}
