//! One key with its modifiers, as the keymap names it (`q`, `Q`, `ctrl-z`, `space`, `up`,
//! `pgdn`, `f1`): parsed from `keys.ron` and the default table, matched against terminal
//! events, and shown in the help and hints. This file and the table are the only places
//! that know crossterm's key codes.

use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyModifiers};
use std::fmt;

/// A key and the modifiers that must be held with it (exactly: `ctrl-n` is not `n`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Key {
    code: KeyCode,
    mods: KeyModifiers,
}

/// The modifiers a binding can name. Shift is part of a character (`N` is shift-n), so it
/// is only named with keys that are not characters (`shift-tab`).
const MODIFIERS: [(&str, KeyModifiers); 3] = [
    ("ctrl", KeyModifiers::CONTROL),
    ("alt", KeyModifiers::ALT),
    ("shift", KeyModifiers::SHIFT),
];

/// Named keys: how they are written in `keys.ron` (first name; the others are accepted)
/// and how the help shows them.
const NAMED: &[(&[&str], KeyCode, &str)] = &[
    (&["space"], KeyCode::Char(' '), "space"),
    (&["enter", "return"], KeyCode::Enter, "Enter"),
    (&["esc", "escape"], KeyCode::Esc, "Esc"),
    (&["backspace"], KeyCode::Backspace, "Backspace"),
    (&["tab"], KeyCode::Tab, "Tab"),
    (&["backtab"], KeyCode::BackTab, "shift-Tab"),
    (&["up"], KeyCode::Up, "↑"),
    (&["down"], KeyCode::Down, "↓"),
    (&["left"], KeyCode::Left, "←"),
    (&["right"], KeyCode::Right, "→"),
    (&["pgup", "pageup"], KeyCode::PageUp, "PgUp"),
    (&["pgdn", "pagedown"], KeyCode::PageDown, "PgDn"),
    (&["home"], KeyCode::Home, "Home"),
    (&["end"], KeyCode::End, "End"),
    (&["delete", "del"], KeyCode::Delete, "Del"),
    (&["insert", "ins"], KeyCode::Insert, "Ins"),
];

impl Key {
    /// The key that types `c` (for scripts and tests that type text).
    pub fn typed(c: char) -> Key {
        Key {
            code: KeyCode::Char(c),
            mods: KeyModifiers::NONE,
        }
    }

    /// The key of a terminal event, or None for a release (a press and its repeats act).
    pub fn of_event(e: &KeyEvent) -> Option<Key> {
        if e.kind == KeyEventKind::Release {
            return None;
        }
        let mut mods =
            e.modifiers & (KeyModifiers::CONTROL | KeyModifiers::ALT | KeyModifiers::SHIFT);
        if matches!(e.code, KeyCode::Char(_)) {
            // The character already says whether shift was held (`N`, `?`).
            mods.remove(KeyModifiers::SHIFT);
        }
        let code = match e.code {
            // Some terminals send shift-tab as BackTab with shift held.
            KeyCode::BackTab => {
                mods.remove(KeyModifiers::SHIFT);
                KeyCode::BackTab
            }
            c => c,
        };
        Some(Key { code, mods })
    }

    /// Parses `q`, `Q`, `?`, `-`, `space`, `ctrl-z`, `alt-x`, `shift-tab`, `f5`, `pgdn`.
    pub fn parse(s: &str) -> Result<Key, String> {
        let mut rest = s.trim();
        if rest.is_empty() {
            return Err("an empty key".into());
        }
        let mut mods = KeyModifiers::NONE;
        'prefixes: loop {
            for (name, m) in MODIFIERS {
                if let Some(r) = strip_prefix_ci(rest, name).and_then(|r| r.strip_prefix('-'))
                    && !r.is_empty()
                {
                    mods |= m;
                    rest = r;
                    continue 'prefixes;
                }
            }
            break;
        }
        let lower = rest.to_ascii_lowercase();
        let code = if let Some(&(_, code, _)) = NAMED
            .iter()
            .find(|(names, ..)| names.contains(&lower.as_str()))
        {
            code
        } else if let Some(n) = lower.strip_prefix('f').and_then(|n| n.parse::<u8>().ok()) {
            if !(1..=12).contains(&n) {
                return Err(format!("{s:?}: function keys are f1 to f12"));
            }
            KeyCode::F(n)
        } else {
            let mut chars = rest.chars();
            match (chars.next(), chars.next()) {
                (Some(c), None) if !c.is_control() => KeyCode::Char(c),
                _ => {
                    return Err(format!(
                        "{s:?} is not a key (one character, or space, enter, esc, backspace, tab, up, down, left, right, pgup, pgdn, home, end, delete, insert, f1…f12, with ctrl-, alt- or shift- before it)"
                    ));
                }
            }
        };
        if mods.contains(KeyModifiers::SHIFT) && matches!(code, KeyCode::Char(_)) {
            return Err(format!(
                "{s:?}: write the shifted character itself (`N`, not `shift-n`)"
            ));
        }
        let code = match code {
            KeyCode::Tab if mods.contains(KeyModifiers::SHIFT) => {
                mods.remove(KeyModifiers::SHIFT);
                KeyCode::BackTab
            }
            c => c,
        };
        Ok(Key { code, mods })
    }

    /// How the help and the hints show the key: `space`, `↑`, `ctrl-z`, `PgDn`.
    pub fn label(&self) -> String {
        let mut out = String::new();
        for (name, m) in MODIFIERS {
            if self.mods.contains(m) {
                out.push_str(name);
                out.push('-');
            }
        }
        match NAMED.iter().find(|(_, code, _)| *code == self.code) {
            Some((_, _, shown)) => out.push_str(shown),
            None => match self.code {
                KeyCode::Char(c) => out.push(c),
                KeyCode::F(n) => out.push_str(&format!("F{n}")),
                other => out.push_str(&format!("{other:?}")),
            },
        }
        out
    }

    /// The shortest form, for the status-line hints: `⏎` for Enter, else [`Key::label`].
    pub fn short(&self) -> String {
        if self.code == KeyCode::Enter && self.mods.is_empty() {
            "⏎".into()
        } else {
            self.label()
        }
    }

    /// A printable character typed without ctrl or alt (what a prompt takes as text).
    pub fn typed_char(&self) -> Option<char> {
        match self.code {
            KeyCode::Char(c)
                if (self.mods & (KeyModifiers::CONTROL | KeyModifiers::ALT)).is_empty() =>
            {
                Some(c)
            }
            _ => None,
        }
    }

    /// True for a character without ctrl or alt: bound in a mode where one types, it
    /// would take the character away from the text.
    pub fn is_text(&self) -> bool {
        self.typed_char().is_some()
    }

    /// The crossterm event of this key (for tests and scripts that press keys by name).
    pub fn event(&self) -> KeyEvent {
        KeyEvent::new(self.code, self.mods)
    }
}

/// The `keys.ron` spelling: `ctrl-z`, `space`, `pgdn`, `F`.
impl fmt::Display for Key {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (name, m) in MODIFIERS {
            if self.mods.contains(m) {
                write!(f, "{name}-")?;
            }
        }
        match NAMED.iter().find(|(_, code, _)| *code == self.code) {
            Some((names, ..)) => write!(f, "{}", names[0]),
            None => match self.code {
                KeyCode::Char(c) => write!(f, "{c}"),
                KeyCode::F(n) => write!(f, "f{n}"),
                other => write!(f, "{other:?}"),
            },
        }
    }
}

fn strip_prefix_ci<'a>(s: &'a str, prefix: &str) -> Option<&'a str> {
    (s.len() >= prefix.len()
        && s.is_char_boundary(prefix.len())
        && s[..prefix.len()].eq_ignore_ascii_case(prefix))
    .then(|| &s[prefix.len()..])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ev(code: KeyCode, mods: KeyModifiers) -> Key {
        Key::of_event(&KeyEvent::new(code, mods)).expect("a press")
    }

    #[test]
    fn spellings_parse_and_print_back() {
        for s in [
            "q",
            "Q",
            "?",
            "-",
            "+",
            ".",
            "space",
            "ctrl-z",
            "alt-x",
            "ctrl-alt-d",
            "up",
            "pgdn",
            "f1",
            "f12",
            "enter",
            "esc",
            "backtab",
        ] {
            let k = Key::parse(s).unwrap_or_else(|e| panic!("{s}: {e}"));
            assert_eq!(k.to_string(), s, "{s}");
            assert_eq!(Key::parse(&k.to_string()), Ok(k));
        }
        assert_eq!(Key::parse("Ctrl-Z"), Key::parse("ctrl-Z"));
        assert_eq!(Key::parse("PageDown"), Key::parse("pgdn"));
        assert_eq!(Key::parse("shift-tab"), Key::parse("backtab"));
        for bad in ["", "ctrl-", "shift-n", "f13", "f0", "xy", "ctrl-xy"] {
            assert!(Key::parse(bad).is_err(), "{bad:?}");
        }
    }

    #[test]
    fn events_match_with_their_modifiers_and_shift_is_in_the_character() {
        let n = Key::parse("n").unwrap();
        assert_eq!(ev(KeyCode::Char('n'), KeyModifiers::NONE), n);
        assert_ne!(ev(KeyCode::Char('n'), KeyModifiers::CONTROL), n);
        assert_eq!(
            ev(KeyCode::Char('n'), KeyModifiers::CONTROL),
            Key::parse("ctrl-n").unwrap()
        );
        assert_eq!(
            ev(KeyCode::Char('N'), KeyModifiers::SHIFT),
            Key::parse("N").unwrap()
        );
        assert_eq!(
            ev(KeyCode::Char('?'), KeyModifiers::SHIFT),
            Key::parse("?").unwrap()
        );
        assert_eq!(
            ev(KeyCode::BackTab, KeyModifiers::SHIFT),
            Key::parse("shift-tab").unwrap()
        );
        let mut release = KeyEvent::new(KeyCode::Char('n'), KeyModifiers::NONE);
        release.kind = KeyEventKind::Release;
        assert_eq!(Key::of_event(&release), None);
    }

    #[test]
    fn typing_takes_plain_characters_only() {
        assert_eq!(Key::parse("x").unwrap().typed_char(), Some('x'));
        assert_eq!(Key::parse("space").unwrap().typed_char(), Some(' '));
        assert_eq!(Key::parse("ctrl-x").unwrap().typed_char(), None);
        assert_eq!(Key::parse("enter").unwrap().typed_char(), None);
    }
}
