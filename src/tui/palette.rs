//! The palette (`:`): every action of the keymap table by its name and help text, each with
//! its key, filtered as you type; Enter runs the chosen one. A newcomer who forgot a key
//! finds it by what it does ("pheromone", "save") without the help page. It lists what
//! acts where the palette was opened (normal or edit mode, and everywhere), straight from
//! the keymap in force, so a key changed in `keys.ron` shows as changed.

use super::command::Command;
use super::keymap::{Binding, Keymap, Scope};
pub use super::mode::Palette;
use super::mode::{Base, Mode};
use super::ui::Ui;

/// Every action the palette offers over `back`, in the table's order: the bindings that
/// act there and say what they do, but the palette's own.
pub fn actions(keymap: &Keymap, back: Base) -> Vec<&Binding> {
    let layers = Scope::of(&Mode::of(back)).layers();
    keymap
        .bindings()
        .iter()
        .filter(|b| layers.contains(&b.scope) && !b.help.is_empty())
        .filter(|b| b.command != Command::Palette)
        .collect()
}

/// True when every word of `query` is in the binding's name, help text or keys, ignoring
/// case: "save map" finds `screen.save_map` and `screen.save_map_as`.
pub fn matches(binding: &Binding, query: &str) -> bool {
    let keys: Vec<String> = binding.keys.iter().map(|k| k.label()).collect();
    let haystack = format!(
        "{} {} {}",
        binding.full_name(),
        binding.help,
        keys.join(" ")
    )
    .to_lowercase();
    query
        .to_lowercase()
        .split_whitespace()
        .all(|word| haystack.contains(word))
}

/// The actions over `back` that `query` matches.
pub fn shown<'k>(keymap: &'k Keymap, back: Base, query: &str) -> Vec<&'k Binding> {
    actions(keymap, back)
        .into_iter()
        .filter(|b| matches(b, query))
        .collect()
}

impl Ui {
    /// Opens the palette over the current mode, nothing typed.
    pub fn open_palette(&mut self) {
        self.mode = Mode::Palette {
            palette: Palette::default(),
            back: self.mode.base(),
        };
    }

    /// Changes what the palette's query says; the choice goes back to the first match.
    pub fn edit_query(&mut self, edit: impl FnOnce(&mut String)) {
        if let Mode::Palette { palette, .. } = &mut self.mode {
            edit(&mut palette.query);
            palette.selected = 0;
        }
    }

    /// Moves the choice by `delta` among `len` matches.
    pub fn move_palette(&mut self, delta: i32, len: usize) {
        if let Mode::Palette { palette, .. } = &mut self.mode {
            let last = len.saturating_sub(1) as i64;
            palette.selected = (palette.selected as i64 + delta as i64).clamp(0, last) as usize;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_word_must_match_name_help_or_key() {
        let keymap = Keymap::defaults();
        let names = |q: &str| -> Vec<String> {
            shown(&keymap, Base::Normal, q)
                .iter()
                .map(|b| b.full_name())
                .collect()
        };
        assert_eq!(names("pheromone"), ["screen.heat"]);
        assert_eq!(names("SAVE map"), ["screen.save_map", "screen.save_map_as"]);
        assert!(
            names("toggle an obstacle").is_empty(),
            "an edit action, from normal mode"
        );
        assert!(names("nothing like this").is_empty());
        let all = names("");
        assert!(all.contains(&"normal.run".to_string()));
        assert!(all.contains(&"global.force_quit".to_string()));
        assert!(
            !all.iter()
                .any(|n| n.starts_with("edit.") || n.starts_with("list."))
        );
    }

    #[test]
    fn from_edit_mode_it_offers_the_edit_actions() {
        let keymap = Keymap::defaults();
        let edit: Vec<String> = shown(&keymap, Base::Edit, "obstacle")
            .iter()
            .map(|b| b.full_name())
            .collect();
        assert!(
            edit.contains(&"edit.toggle_obstacle".to_string()),
            "{edit:?}"
        );
    }
}
