//! Live tuning: choosing a parameter, stepping or typing its value, switching variants,
//! and presets reloaded from disk. The list, the steps and the choices are the parameter
//! registry's; every change is a typed value validated by `Config::set_value` and applied
//! with `Colony::reconfigure`: numbers from the next move, switches by a restart with the
//! same seed. A refused value is never applied.

use super::app::App;
use super::mode::{Mode, Prompt, PromptKind};
use crate::colony::registry::{self, Effect, PARAMS, ParamSpec, Value};
use crate::colony::{Config, Variant};
use crate::fsio::SourceError;
use crate::preset::Preset;

impl App {
    pub(crate) fn selected_spec(&self) -> &'static ParamSpec {
        &PARAMS[self.ui.selected.min(PARAMS.len() - 1)]
    }

    pub(crate) fn select_param(&mut self, delta: i32) {
        let n = PARAMS.len() as i32;
        self.ui.selected = (self.ui.selected as i32 + delta).rem_euclid(n) as usize;
    }

    /// `←`/`→`: one step down or up (numbers), the previous or next value (options), a
    /// toggle (switches).
    pub(crate) fn change_param(&mut self, dir: i32) {
        let spec = self.selected_spec();
        let value = spec.stepped(self.colony.config(), dir);
        self.set_param_value(spec.name, value);
    }

    /// `Enter`: type a value for the selected parameter (prefilled with the current one).
    pub(crate) fn type_param(&mut self) {
        let spec = self.selected_spec();
        let current = spec.get(self.colony.config()).to_string();
        self.open_prompt(PromptKind::Param(spec.name), &current);
    }

    pub(crate) fn open_prompt(&mut self, kind: PromptKind, text: &str) {
        self.ui.mode = Mode::Prompt {
            prompt: Prompt {
                kind,
                text: text.to_string(),
            },
            back: self.ui.mode.base(),
        };
    }

    pub(crate) fn submit_prompt(&mut self) {
        let Mode::Prompt { prompt, .. } = &self.ui.mode else {
            return;
        };
        let Prompt { kind, text } = prompt.clone();
        self.close_popup();
        match kind {
            PromptKind::Param(name) => self.set_param_now(name, &text),
            PromptKind::SaveAs => self.save_as(text.trim()),
            PromptKind::NewMap => self.new_map_from(&text),
            PromptKind::RandomMap => self.random_map_from(&text),
            PromptKind::SavePreset => self.save_preset_to(text.trim()),
            PromptKind::OpenMap => self.open_map_path(text.trim()),
            PromptKind::VerdictSeeds => self.set_verdict_seeds(text.trim()),
        }
    }

    /// Parses a typed `name = value` and applies it live, or refuses it with the reason.
    pub(crate) fn set_param_now(&mut self, name: &str, text: &str) {
        match registry::lookup(name).and_then(|spec| spec.parse(text)) {
            Ok(value) => self.set_param_value(name, value),
            Err(e) => self.refuse(name, e),
        }
    }

    /// Validates `name = value` and applies it live, or refuses it with the reason.
    pub fn set_param_value(&mut self, name: &str, value: Value) {
        let mut next = self.colony.config().clone();
        match next.set_value(name, value) {
            Ok(()) => {
                let shown = next.value(name).unwrap_or(value);
                self.apply_config(next, &format!("{name} = {shown}"));
            }
            Err(e) => self.refuse(name, e),
        }
    }

    fn refuse(&mut self, name: &str, e: impl std::fmt::Display) {
        let kept = self
            .colony
            .config()
            .value(name)
            .map_or(String::new(), |v| v.to_string());
        self.ui.warn(format!("refused: {e} (kept {name} = {kept})"));
    }

    /// `1`–`5`: the Table 1 variant's switches, keeping every number.
    pub(crate) fn set_variant(&mut self, v: Variant) {
        let mut next = self.colony.config().clone();
        next.strategies = v.strategies();
        self.apply_config(next, &format!("variant {}", v.name()));
    }

    /// Applies a validated configuration: live for numbers, a restart with the same seed
    /// for a switch, option or diagonal rule (the message says which).
    pub(crate) fn apply_config(&mut self, next: Config, what: &str) {
        self.sync();
        let diagonal_changed = next.params.diagonal != self.colony.config().params.diagonal;
        let seed = self.colony.seed();
        let before = (self.log_position(), self.colony.config().clone());
        match self.colony.reconfigure(next) {
            Ok(true) => {
                self.restart_reference(seed);
                self.run_reset();
                self.ui.say(format!(
                    "{what}: a switch changed, so the run restarted (same seed {seed})"
                ));
            }
            Ok(false) => self.ui.say(format!(
                "{what}: applied from the next move (no reset){}",
                if what
                    .split(' ')
                    .next()
                    .and_then(registry::find)
                    .is_some_and(|p| p.effect == Effect::NextIteration)
                {
                    "; M and K count from the next iteration"
                } else {
                    ""
                }
            )),
            Err(e) => {
                self.ui.warn(format!("refused: {e}"));
                return;
            }
        }
        self.log_config(before, what);
        if diagonal_changed {
            self.replan_baselines();
        }
    }

    /// A preset file changed on disk: apply it like key presses (numbers live, a restart
    /// only when a switch changed); a broken file shows its error and the last good values
    /// keep running.
    pub(crate) fn reload_preset(&mut self, preset: Result<Preset, SourceError>) {
        self.apply_preset_as(preset, "reloaded");
    }

    /// [`App::reload_preset`], saying `done` ("reloaded", "loaded") in the message; true
    /// when the preset was valid (applied, or equal to the running values).
    pub(crate) fn apply_preset_as(
        &mut self,
        preset: Result<Preset, SourceError>,
        done: &str,
    ) -> bool {
        let preset = match preset {
            Ok(p) => p,
            Err(e) => {
                // The position first: a long path must not push it off the line.
                self.ui.warn(format!(
                    "{e} — preset not applied, the last good values keep running"
                ));
                return false;
            }
        };
        let next = preset.config();
        if let Err(e) = next.validate() {
            self.ui.warn(format!(
                "preset {}: {e} — not applied, the last good values keep running",
                preset.name
            ));
            return false;
        }
        let old = self.colony.config().clone();
        let changes: Vec<String> = registry::differences(&old, &next)
            .into_iter()
            .map(|(p, a, b)| format!("{} {a} → {b}", p.name))
            .collect();
        self.preset_name = preset.name.clone();
        self.preset_config = preset.config();
        if changes.is_empty() {
            self.ui
                .say(format!("preset {} {done}: nothing changed", preset.name));
            return true;
        }
        let what = format!("preset {} {done}: {}", preset.name, changes.join(", "));
        self.apply_config(next, &what);
        true
    }
}
