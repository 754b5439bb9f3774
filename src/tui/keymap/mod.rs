//! The keymap: one table ([`table::TABLE`]) of (scope, key with modifiers, command, help
//! text, hint priority) from which key handling ([`Keymap::command`]), the help overlay
//! ([`Keymap::help`]), the status-line hints ([`Keymap::hints`]) and the key table of
//! docs/workbench.md ([`Keymap::markdown`]) are all derived; `keys.ron` ([`config`]) overrides single rows.
//!
//! A mode looks keys up in its own scope and the scopes under it ([`Scope::layers`]); two
//! bindings of one mode may not share a key ([`Keymap::collisions`], checked by a test for
//! the defaults and at start for a user's overrides).

pub mod config;
mod key;
pub mod table;

pub use key::Key;
pub use table::{Hint, TABLE};

use crate::tui::command::Command;
use crate::tui::mode::Mode;
use std::collections::HashMap;

/// Where a binding acts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Scope {
    /// In every mode, pop-ups included (so only keys that type nothing: `ctrl-c`).
    Global,
    /// The map screen: normal and edit mode.
    Screen,
    Normal,
    Edit,
    Help,
    /// A list pop-up: the preset and map pickers, the messages.
    Picker,
    Prompt,
    Question,
    /// The verdict table.
    Verdict,
    /// The palette: every action by name.
    Palette,
    /// The landscape view.
    Landscape,
}

impl Scope {
    /// The scope whose bindings act in `mode`.
    pub fn of(mode: &Mode) -> Scope {
        match mode {
            Mode::Normal => Scope::Normal,
            Mode::Edit => Scope::Edit,
            Mode::Help { .. } => Scope::Help,
            Mode::Prompt { .. } => Scope::Prompt,
            Mode::Question { .. } => Scope::Question,
            Mode::Picker { .. } => Scope::Picker,
            Mode::Verdict { .. } => Scope::Verdict,
            Mode::Palette { .. } => Scope::Palette,
            Mode::Landscape { .. } => Scope::Landscape,
        }
    }

    /// The scopes of the modes a user can be in.
    pub const MODES: [Scope; 9] = [
        Scope::Normal,
        Scope::Edit,
        Scope::Help,
        Scope::Picker,
        Scope::Prompt,
        Scope::Question,
        Scope::Verdict,
        Scope::Palette,
        Scope::Landscape,
    ];

    /// The scopes whose bindings act in this one's mode, in the order they are looked up.
    pub fn layers(self) -> &'static [Scope] {
        match self {
            Scope::Global => &[Scope::Global],
            Scope::Screen => &[Scope::Global, Scope::Screen],
            Scope::Normal => &[Scope::Global, Scope::Normal, Scope::Screen],
            Scope::Edit => &[Scope::Global, Scope::Edit, Scope::Screen],
            Scope::Help => &[Scope::Global, Scope::Help],
            Scope::Picker => &[Scope::Global, Scope::Picker],
            Scope::Prompt => &[Scope::Global, Scope::Prompt],
            Scope::Question => &[Scope::Global, Scope::Question],
            Scope::Verdict => &[Scope::Global, Scope::Verdict],
            Scope::Palette => &[Scope::Global, Scope::Palette],
            Scope::Landscape => &[Scope::Global, Scope::Landscape],
        }
    }

    /// The prefix of its bindings' names in `keys.ron`.
    pub fn name(self) -> &'static str {
        match self {
            Scope::Global => "global",
            Scope::Screen => "screen",
            Scope::Normal => "normal",
            Scope::Edit => "edit",
            Scope::Help => "help",
            Scope::Picker => "list",
            Scope::Prompt => "prompt",
            Scope::Question => "question",
            Scope::Verdict => "verdict",
            Scope::Palette => "palette",
            Scope::Landscape => "landscape",
        }
    }

    /// Where its keys act, in words (the key table's mode column).
    pub fn description(self) -> &'static str {
        match self {
            Scope::Global => "anywhere",
            Scope::Screen => "normal and edit",
            Scope::Normal => "normal",
            Scope::Edit => "edit",
            Scope::Help => "help",
            Scope::Picker => "a list",
            Scope::Prompt => "a prompt",
            Scope::Question => "a question",
            Scope::Verdict => "the verdict",
            Scope::Palette => "the palette",
            Scope::Landscape => "the landscape",
        }
    }

    /// A mode where characters are typed as text: a binding of a bare character there (or
    /// in [`Scope::Global`], which acts there too) would take that character away.
    fn takes_text(self) -> bool {
        matches!(self, Scope::Global | Scope::Prompt | Scope::Palette)
    }
}

/// One row of the table as it is in force (its keys maybe overridden by `keys.ron`).
#[derive(Clone, Debug, PartialEq)]
pub struct Binding {
    pub scope: Scope,
    pub name: &'static str,
    pub keys: Vec<Key>,
    pub command: Command,
    pub help: &'static str,
    pub hint: Option<Hint>,
    /// Index into [`TABLE`].
    pub section: usize,
}

impl Binding {
    /// `scope.name`, as `keys.ron` names it.
    pub fn full_name(&self) -> String {
        format!("{}.{}", self.scope.name(), self.name)
    }
}

/// Two bindings of one mode on the same key, or a binding that takes typed text away.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Collision {
    SameKey {
        mode: Scope,
        key: Key,
        first: String,
        second: String,
    },
    TakesText {
        key: Key,
        binding: String,
    },
}

impl std::fmt::Display for Collision {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Collision::SameKey {
                mode,
                key,
                first,
                second,
            } => write!(
                f,
                "{key} is both {first} and {second} in {} mode",
                mode.name()
            ),
            Collision::TakesText { key, binding } => write!(
                f,
                "{key} for {binding} would stop it being typed (use ctrl-, alt- or a named key)"
            ),
        }
    }
}

/// One line of the help: the keys (as shown) and what they do.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct HelpLine {
    pub keys: String,
    pub text: &'static str,
    /// The bindings on this line (`scope.name`), for the key table of docs/workbench.md.
    pub names: Vec<String>,
    /// The keys in `keys.ron` spelling, for the key table of docs/workbench.md.
    pub spelled: Vec<String>,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct HelpSection {
    pub title: &'static str,
    pub scope: Scope,
    pub lines: Vec<HelpLine>,
}

/// The bindings in force.
#[derive(Clone, Debug, PartialEq)]
pub struct Keymap {
    bindings: Vec<Binding>,
}

impl Default for Keymap {
    fn default() -> Self {
        Keymap::defaults()
    }
}

impl Keymap {
    /// The table's bindings. Every key in the table parses (a unit test presses them all).
    pub fn defaults() -> Keymap {
        let mut bindings = Vec::new();
        for (section, s) in TABLE.iter().enumerate() {
            for r in s.rows {
                bindings.push(Binding {
                    scope: s.scope,
                    name: r.name,
                    keys: r
                        .keys
                        .iter()
                        .map(|k| Key::parse(k).unwrap_or_else(|e| panic!("table key {k}: {e}")))
                        .collect(),
                    command: r.command,
                    help: r.help,
                    hint: r.hint,
                    section,
                });
            }
        }
        Keymap { bindings }
    }

    pub fn bindings(&self) -> &[Binding] {
        &self.bindings
    }

    /// The binding named `scope.name`.
    pub fn find(&self, full_name: &str) -> Option<&Binding> {
        self.bindings.iter().find(|b| b.full_name() == full_name)
    }

    /// The command `key` runs in the mode of `scope`, if any.
    pub fn command(&self, scope: Scope, key: Key) -> Option<Command> {
        scope.layers().iter().find_map(|&layer| {
            self.bindings
                .iter()
                .find(|b| b.scope == layer && b.keys.contains(&key))
                .map(|b| b.command)
        })
    }

    /// The keys of `command` as shown (`e`, `ctrl-z`, `+/=`), from its first binding; for
    /// messages that name a key ("e edits the map").
    pub fn label(&self, command: Command) -> String {
        self.bindings
            .iter()
            .find(|b| b.command == command && !b.keys.is_empty())
            .map(|b| b.keys[0].label())
            .unwrap_or_else(|| "(unbound)".into())
    }

    /// The key of `command` as shown where a user is: its first binding that acts in `mode`
    /// (the map screen's keys under a pop-up), else its first binding anywhere (a message
    /// names the key that works when it is read).
    pub fn label_for(&self, command: Command, mode: &Mode) -> String {
        let layers = Scope::of(&Mode::of(mode.base())).layers();
        self.bindings
            .iter()
            .find(|b| b.command == command && !b.keys.is_empty() && layers.contains(&b.scope))
            .map(|b| b.keys[0].label())
            .unwrap_or_else(|| self.label(command))
    }

    /// Replaces the keys of the bindings named in `overrides` (`scope.name` → keys). Every
    /// name must exist (the caller checks; unknown ones are ignored here). Overrides that
    /// collide are dropped again — those bindings keep their default keys — and the reasons
    /// are returned.
    pub fn with_overrides(&self, overrides: &[(String, Vec<Key>)]) -> (Keymap, Vec<String>) {
        let mut map = self.clone();
        let mut changed: Vec<usize> = Vec::new();
        for (name, keys) in overrides {
            if let Some(i) = map.bindings.iter().position(|b| &b.full_name() == name) {
                map.bindings[i].keys = keys.clone();
                changed.push(i);
            }
        }
        let mut dropped = Vec::new();
        // Each round drops at least one override, so this ends; the defaults never collide.
        loop {
            let collisions = map.collisions();
            let Some(c) = collisions.first() else { break };
            let involved: Vec<String> = match c {
                Collision::SameKey { first, second, .. } => vec![first.clone(), second.clone()],
                Collision::TakesText { binding, .. } => vec![binding.clone()],
            };
            let mut kept = Vec::new();
            for name in &involved {
                if let Some(&i) = changed
                    .iter()
                    .find(|&&i| &map.bindings[i].full_name() == name)
                {
                    map.bindings[i].keys = self.bindings[i].keys.clone();
                    changed.retain(|&j| j != i);
                    let keys: Vec<String> =
                        self.bindings[i].keys.iter().map(Key::to_string).collect();
                    kept.push(format!("{name} keeps {}", keys.join(" ")));
                }
            }
            if kept.is_empty() {
                // Cannot happen (only overrides can collide); stop rather than loop.
                break;
            }
            dropped.push(format!("{c}: {}", kept.join(", ")));
        }
        (map, dropped)
    }

    /// Every pair of bindings of one mode on one key, and every binding that takes text.
    pub fn collisions(&self) -> Vec<Collision> {
        let mut out = Vec::new();
        for mode in Scope::MODES {
            let mut seen: HashMap<Key, &Binding> = HashMap::new();
            for &layer in mode.layers() {
                for b in self.bindings.iter().filter(|b| b.scope == layer) {
                    for &k in &b.keys {
                        match seen.get(&k) {
                            Some(first) if first.full_name() != b.full_name() => {
                                let c = Collision::SameKey {
                                    mode,
                                    key: k,
                                    first: first.full_name(),
                                    second: b.full_name(),
                                };
                                if !out.contains(&c) {
                                    out.push(c);
                                }
                            }
                            Some(_) => {}
                            None => {
                                seen.insert(k, b);
                            }
                        }
                    }
                }
            }
        }
        for b in &self.bindings {
            if b.scope.takes_text() {
                for &k in b.keys.iter().filter(|k| k.is_text()) {
                    out.push(Collision::TakesText {
                        key: k,
                        binding: b.full_name(),
                    });
                }
            }
        }
        out
    }

    /// The help: every listed binding by section, adjacent bindings with the same text on
    /// one line.
    pub fn help(&self) -> Vec<HelpSection> {
        let mut out: Vec<HelpSection> = TABLE
            .iter()
            .map(|s| HelpSection {
                title: s.title,
                scope: s.scope,
                lines: Vec::new(),
            })
            .collect();
        for b in self.bindings.iter().filter(|b| !b.help.is_empty()) {
            let lines = &mut out[b.section].lines;
            let keys = b.keys.iter().map(Key::label).collect::<Vec<_>>().join("/");
            let spelled: Vec<String> = b.keys.iter().map(Key::to_string).collect();
            match lines.last_mut() {
                Some(l) if l.text == b.help => {
                    l.keys.push(' ');
                    l.keys.push_str(&keys);
                    l.names.push(b.full_name());
                    l.spelled.extend(spelled);
                }
                _ => lines.push(HelpLine {
                    keys,
                    text: b.help,
                    names: vec![b.full_name()],
                    spelled,
                }),
            }
        }
        for (s, section) in TABLE.iter().zip(out.iter_mut()) {
            for &(what, text) in s.notes {
                section.lines.push(HelpLine {
                    keys: what.into(),
                    text,
                    names: Vec::new(),
                    spelled: Vec::new(),
                });
            }
        }
        out.retain(|s| !s.lines.is_empty());
        out
    }

    /// Rows of each help section (its title and its lines), for the help's layout.
    pub fn help_rows(&self) -> Vec<usize> {
        self.help().iter().map(|s| s.lines.len() + 1).collect()
    }

    /// The status-line hints of a mode, in display order: (keys, label, priority). The
    /// rows sharing a label share a hint, showing each row's first key.
    pub fn hints(&self, mode: Scope) -> Vec<(String, &'static str, u8)> {
        let mut order: Vec<&'static str> = Vec::new();
        let mut groups: HashMap<&'static str, (Vec<String>, u8)> = HashMap::new();
        // The mode's own keys first, then the screen's, then the global ones.
        let mut layers: Vec<Scope> = mode.layers().to_vec();
        layers.rotate_left(1);
        for layer in layers {
            for b in self.bindings.iter().filter(|b| b.scope == layer) {
                let (Some(h), Some(k)) = (b.hint, b.keys.first()) else {
                    continue;
                };
                let g = groups.entry(h.label).or_insert_with(|| {
                    order.push(h.label);
                    (Vec::new(), h.priority)
                });
                g.0.push(k.short());
                g.1 = g.1.min(h.priority);
            }
        }
        order
            .into_iter()
            .map(|label| {
                let (keys, priority) = &groups[label];
                (join_hint_keys(keys), label, *priority)
            })
            .collect()
    }

    /// The label of the status-line hint that `command` shows under, if any.
    pub fn hint_label(&self, command: Command) -> Option<&'static str> {
        self.first_hint(command, |_| true)
    }

    /// [`Keymap::hint_label`] among the bindings that act in `mode` (a command can be bound
    /// in several scopes, under different labels).
    pub fn hint_label_in(&self, command: Command, mode: Scope) -> Option<&'static str> {
        self.first_hint(command, |scope| mode.layers().contains(&scope))
    }

    /// The hint label of the first binding of `command` in a scope `in_scope` accepts.
    fn first_hint(
        &self,
        command: Command,
        in_scope: impl Fn(Scope) -> bool,
    ) -> Option<&'static str> {
        self.bindings
            .iter()
            .find(|b| b.command == command && in_scope(b.scope))
            .and_then(|b| b.hint.map(|h| h.label))
    }

    /// The key table of docs/workbench.md (Markdown), one row per help line.
    pub fn markdown(&self) -> String {
        let mut out =
            String::from("| mode | keys | what they do | `keys.ron` names |\n|---|---|---|---|\n");
        for s in self.help() {
            for l in s.lines {
                let keys = if l.spelled.is_empty() {
                    l.keys.clone()
                } else {
                    l.spelled
                        .iter()
                        .map(|k| format!("`{}`", k.replace('|', "\\|")))
                        .collect::<Vec<_>>()
                        .join(" ")
                };
                let names = l
                    .names
                    .iter()
                    .map(|n| format!("`{n}`"))
                    .collect::<Vec<_>>()
                    .join(" ");
                out.push_str(&format!(
                    "| {} | {keys} | {} | {names} |\n",
                    s.scope.description(),
                    l.text.replace('|', "\\|")
                ));
            }
        }
        out
    }
}

/// `.`, `m`, `n`, `N` → `.mnN`; `1`…`5` → `1-5`; multi-character keys with a `/`.
fn join_hint_keys(keys: &[String]) -> String {
    let digits: Vec<u32> = keys.iter().filter_map(|k| k.parse().ok()).collect();
    if keys.len() >= 3 && digits.len() == keys.len() && digits.windows(2).all(|w| w[1] == w[0] + 1)
    {
        return format!("{}-{}", keys[0], keys[keys.len() - 1]);
    }
    let mut out = String::new();
    for (i, k) in keys.iter().enumerate() {
        let multi = k.chars().count() > 1;
        if i > 0 && (multi || keys[i - 1].chars().count() > 1) {
            out.push('/');
        }
        out.push_str(k);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_bindings_never_collide() {
        let c = Keymap::defaults().collisions();
        assert!(c.is_empty(), "{c:#?}");
    }

    #[test]
    fn names_are_snake_case() {
        for b in Keymap::defaults().bindings() {
            assert!(
                !b.name.is_empty()
                    && b.name
                        .chars()
                        .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_'),
                "{}",
                b.full_name()
            );
        }
    }

    #[test]
    fn names_are_unique() {
        let k = Keymap::defaults();
        let mut names: Vec<String> = k.bindings().iter().map(Binding::full_name).collect();
        let n = names.len();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), n);
    }

    #[test]
    fn a_collision_of_one_mode_is_found_and_other_modes_may_share_a_key() {
        let k = Keymap::defaults();
        let n = Key::parse("n").unwrap();
        let (moved, dropped) = k.with_overrides(&[("normal.run".into(), vec![n])]);
        assert_eq!(moved, k, "the colliding override is dropped");
        assert_eq!(dropped.len(), 1, "{dropped:?}");
        assert!(dropped[0].contains("normal.step_iteration"), "{dropped:?}");
        // `n` is a new map in edit mode and one iteration in normal mode: no collision.
        assert_eq!(
            k.command(Scope::Normal, n),
            Some(Command::Step(crate::colony::Grain::Iteration))
        );
        assert_eq!(k.command(Scope::Edit, n), Some(Command::NewMap));
        // A swap is fine.
        let space = Key::parse("space").unwrap();
        let (swapped, dropped) = k.with_overrides(&[
            ("normal.run".into(), vec![n]),
            ("normal.step_iteration".into(), vec![space]),
        ]);
        assert!(dropped.is_empty(), "{dropped:?}");
        assert_eq!(swapped.command(Scope::Normal, n), Some(Command::ToggleRun));
        // A bare character in every mode would stop it being typed.
        let (_, dropped) =
            k.with_overrides(&[("global.redraw".into(), vec![Key::parse("l").unwrap()])]);
        assert_eq!(dropped.len(), 1, "{dropped:?}");
    }

    #[test]
    fn hints_group_by_label_and_compress() {
        let h = Keymap::defaults().hints(Scope::Normal);
        let find = |label: &str| h.iter().find(|x| x.1 == label).map(|x| x.0.clone());
        assert_eq!(find("step").as_deref(), Some(".mnN"));
        assert_eq!(find("variant").as_deref(), Some("1-5"));
        assert_eq!(find("restart").as_deref(), Some("rR"));
        assert_eq!(find("tune").as_deref(), Some("↑↓←→⏎uU"));
        assert_eq!(
            h.first().map(|x| x.1),
            Some("run"),
            "the mode's own keys first"
        );
    }
}
