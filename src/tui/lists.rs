//! The list pop-ups: the preset and map pickers, a `.scen` file's problems, and the
//! messages. Moving the choice and choosing; what a choice does lives with its kind
//! (presets in `presets`, maps in `files`).

use super::app::App;
use super::mode::{Listing, Mode, Picker, PickerKind};

impl App {
    /// Opens a picker over the current mode.
    pub(crate) fn open_picker(&mut self, kind: PickerKind, selected: usize) {
        let picker = Picker { kind, selected };
        let selected = selected.min(picker.len().saturating_sub(1));
        self.ui.mode = Mode::Picker {
            picker: Picker { selected, ..picker },
            back: self.ui.mode.base(),
        };
    }

    /// A folder listing came back: open the picker it was for.
    pub(crate) fn listed(&mut self, listing: Listing) {
        match listing {
            Listing::Presets { entries, current } => {
                self.open_picker(PickerKind::Presets(entries), current.unwrap_or(0))
            }
            Listing::Maps { entries, current } => {
                // The first file (after "type a path") unless the loaded map is listed.
                let first = current.unwrap_or(usize::from(entries.len() > 1));
                self.open_picker(PickerKind::Maps(entries), first)
            }
        }
    }

    pub(crate) fn move_picker(&mut self, delta: i32) {
        if let Mode::Picker { picker, .. } = &mut self.ui.mode {
            let last = picker.len().saturating_sub(1) as i64;
            picker.selected = (picker.selected as i64 + delta as i64).clamp(0, last) as usize;
        }
    }

    /// Enter in a list: does what the chosen row offers, and closes the list.
    pub(crate) fn choose(&mut self) {
        let Mode::Picker { picker, .. } = &self.ui.mode else {
            return;
        };
        let Picker { kind, selected } = picker.clone();
        self.close_popup();
        match kind {
            PickerKind::Presets(entries) => {
                if let Some(e) = entries.into_iter().nth(selected) {
                    self.choose_preset(e);
                }
            }
            PickerKind::Maps(entries) => {
                if let Some(e) = entries.into_iter().nth(selected) {
                    self.choose_map(e);
                }
            }
            PickerKind::Problems {
                map,
                path,
                problems,
            } => {
                if let Some(s) = problems.get(selected) {
                    self.offer_map(*map, path, Some(s.start), Some(s.goal));
                }
            }
            PickerKind::Messages(_) | PickerKind::TuningLog(_) => {}
        }
    }
}
