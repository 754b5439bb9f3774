//! Live tuning: choosing a parameter, stepping or typing its value, switching variants,
//! and presets reloaded from disk. Every change is validated by `Config::set` and applied
//! with `Colony::reconfigure`: numbers from the next move, switches by a restart with the
//! same seed. A refused value is never applied.

use super::app::App;
use super::mode::{Mode, Prompt, PromptKind};
use crate::colony::{
    Config, DeadEnd, Deposit, GuidanceReference, GuidanceRule, Q0Schedule, StartDistance, Variant,
};
use crate::grid::Diagonal;
use crate::preset::{Preset, PresetError};

/// The step of `←`/`→` for a numeric parameter.
pub fn step_of(name: &str) -> Option<f64> {
    Some(match name {
        "ants" => 5.0,
        "iterations" => 10.0,
        "alpha" => 0.1,
        "beta" => 0.5,
        "rho" | "q0_initial" | "w_hmax" | "w_hmin" | "n" => 0.05,
        "q" | "a" => 0.5,
        "k" => 0.1,
        "z" => 50.0,
        _ => return None,
    })
}

/// The values of an option, in the order `←`/`→` cycles them.
pub fn choices_of(name: &str) -> Option<Vec<&'static str>> {
    fn names<T: Copy>(all: &[T], name: fn(T) -> &'static str) -> Vec<&'static str> {
        all.iter().map(|&v| name(v)).collect()
    }
    Some(match name {
        "diagonal" => names(&Diagonal::ALL, Diagonal::name),
        "guidance_rule" => names(GuidanceRule::ALL, GuidanceRule::name),
        "guidance_reference" => names(GuidanceReference::ALL, GuidanceReference::name),
        "start_distance" => names(StartDistance::ALL, StartDistance::name),
        "q0_schedule" => names(Q0Schedule::ALL, Q0Schedule::name),
        "deposit" => names(Deposit::ALL, Deposit::name),
        "dead_end" => names(DeadEnd::ALL, DeadEnd::name),
        "direction_guidance"
        | "adaptive_heuristic"
        | "deterministic_transition"
        | "nonuniform_pheromone"
        | "pheromone_bounds" => vec!["false", "true"],
        _ => return None,
    })
}

/// True for the on/off strategy switches.
pub fn is_switch(name: &str) -> bool {
    choices_of(name).is_some_and(|c| c == ["false", "true"])
}

/// A number as typed back into `Config::set`: rounded to kill float noise (0.1 + 0.2).
fn number(v: f64) -> String {
    let r = (v * 1e9).round() / 1e9;
    format!("{r}")
}

impl App {
    pub(crate) fn selected_name(&self) -> &'static str {
        Config::NAMES[self.ui.selected.min(Config::NAMES.len() - 1)]
    }

    pub(crate) fn select_param(&mut self, delta: i32) {
        let n = Config::NAMES.len() as i32;
        self.ui.selected = (self.ui.selected as i32 + delta).rem_euclid(n) as usize;
    }

    /// `←`/`→`: one step down or up (numbers), the previous or next value (options), a
    /// toggle (switches).
    pub(crate) fn change_param(&mut self, dir: i32) {
        let name = self.selected_name();
        let config = self.colony.config();
        let Some(current) = config.get(name) else {
            return;
        };
        let value = if let Some(step) = step_of(name) {
            let v: f64 = current.parse().unwrap_or(0.0);
            number(v + step * dir as f64)
        } else if let Some(choices) = choices_of(name) {
            let i = choices.iter().position(|&c| c == current).unwrap_or(0) as i32;
            let n = choices.len() as i32;
            choices[(i + dir).rem_euclid(n) as usize].to_string()
        } else {
            return;
        };
        self.set_param_now(name, &value);
    }

    /// `Enter`: type a value for the selected parameter (prefilled with the current one).
    pub(crate) fn type_param(&mut self) {
        let name = self.selected_name();
        let current = self.colony.config().get(name).unwrap_or_default();
        self.open_prompt(PromptKind::Param(name), &current);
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
        }
    }

    /// Validates `name = value` and applies it live, or refuses it with the reason.
    pub(crate) fn set_param_now(&mut self, name: &str, value: &str) {
        let mut next = self.colony.config().clone();
        match next.set(name, value) {
            Ok(()) => {
                let shown = next.get(name).unwrap_or_else(|| value.to_string());
                self.apply_config(next, &format!("{name} = {shown}"));
            }
            Err(e) => self.ui.warn(format!("refused: {e} (kept {name} = {})", {
                self.colony.config().get(name).unwrap_or_default()
            })),
        }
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
        match self.colony.reconfigure(next) {
            Ok(true) => {
                self.run_reset();
                self.ui.say(format!(
                    "{what}: a switch changed, so the run restarted (same seed {seed})"
                ));
            }
            Ok(false) => self.ui.say(format!(
                "{what}: applied from the next move (no reset){}",
                if matches!(what.split(' ').next(), Some("ants" | "iterations")) {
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
        if diagonal_changed {
            self.replan_baselines();
        }
    }

    /// A preset file changed on disk: apply it like key presses (numbers live, a restart
    /// only when a switch changed); a broken file shows its error and the last good values
    /// keep running.
    pub(crate) fn reload_preset(&mut self, preset: Result<Preset, PresetError>) {
        self.apply_preset_as(preset, "reloaded");
    }

    /// [`App::reload_preset`], saying `done` ("reloaded", "loaded") in the message; true
    /// when the preset was valid (applied, or equal to the running values).
    pub(crate) fn apply_preset_as(
        &mut self,
        preset: Result<Preset, PresetError>,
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
        let changes: Vec<String> = Config::NAMES
            .iter()
            .filter_map(|&n| {
                let (a, b) = (old.get(n)?, next.get(n)?);
                (a != b).then(|| format!("{n} {a} → {b}"))
            })
            .collect();
        self.preset_name = preset.name.clone();
        self.preset_strategies = preset.strategies.clone();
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
