//! `--color auto|always|never`, on every command: whether antlab colours what it prints
//! (the workbench, `render`'s frame, clap's help). `auto` colours only a terminal, and
//! not when NO_COLOR is set to anything but the empty string (https://no-color.org) or
//! TERM is `dumb`; the flag, said outright, wins over both.

use clap::ValueEnum;
use std::ffi::OsString;

#[derive(ValueEnum, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ColorWhen {
    /// Colour a terminal, unless NO_COLOR is set or TERM=dumb
    #[default]
    Auto,
    /// Always colour, even into a file or a pipe
    Always,
    /// Never colour
    Never,
}

impl ColorWhen {
    /// Colour or not, for output that is a terminal or not, in this environment.
    pub fn on(self, terminal: bool) -> bool {
        let env = |name: &str| std::env::var_os(name);
        decide(self, terminal, env("NO_COLOR"), env("TERM"))
    }

    /// The same choice for clap's own help and errors.
    pub fn clap(self) -> clap::ColorChoice {
        match self {
            ColorWhen::Always => clap::ColorChoice::Always,
            ColorWhen::Never => clap::ColorChoice::Never,
            ColorWhen::Auto if !self.on(true) => clap::ColorChoice::Never,
            ColorWhen::Auto => clap::ColorChoice::Auto,
        }
    }

    /// What the command line asks for, read before clap parses it (so that clap's help
    /// and errors follow it too): the last `--color WHEN` or `--color=WHEN`, `--color`
    /// alone meaning always. A value clap would refuse is left for clap to refuse.
    pub fn scan(args: impl IntoIterator<Item = OsString>) -> ColorWhen {
        let args: Vec<String> = args
            .into_iter()
            .map(|a| a.to_string_lossy().into_owned())
            .take_while(|a| a != "--")
            .collect();
        let mut when = ColorWhen::Auto;
        for (i, arg) in args.iter().enumerate() {
            let value = match arg.strip_prefix("--color") {
                Some("") => args.get(i + 1).map_or("always", String::as_str),
                Some(rest) => match rest.strip_prefix('=') {
                    Some(v) => v,
                    None => continue,
                },
                None => continue,
            };
            when = ColorWhen::from_str(value, true).unwrap_or(match value.starts_with('-') {
                true => ColorWhen::Always,
                false => when,
            });
        }
        when
    }
}

fn decide(
    when: ColorWhen,
    terminal: bool,
    no_color: Option<OsString>,
    term: Option<OsString>,
) -> bool {
    match when {
        ColorWhen::Always => true,
        ColorWhen::Never => false,
        ColorWhen::Auto => {
            terminal && no_color.is_none_or(|v| v.is_empty()) && term.is_none_or(|t| t != "dumb")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn auto_colours_a_terminal_without_no_color_or_a_dumb_term() {
        let some = |s: &str| Some(OsString::from(s));
        let auto = ColorWhen::Auto;
        assert!(decide(auto, true, None, some("xterm-256color")));
        assert!(
            !decide(auto, false, None, some("xterm")),
            "a pipe or a file"
        );
        assert!(!decide(auto, true, some("1"), some("xterm")), "NO_COLOR");
        assert!(
            decide(auto, true, some(""), None),
            "an empty NO_COLOR is unset"
        );
        assert!(!decide(auto, true, None, some("dumb")), "TERM=dumb");
        assert!(decide(ColorWhen::Always, false, some("1"), some("dumb")));
        assert!(!decide(ColorWhen::Never, true, None, some("xterm")));
    }

    #[test]
    fn the_scan_reads_the_flag_as_clap_will() {
        let scan = |args: &[&str]| ColorWhen::scan(args.iter().map(OsString::from));
        assert_eq!(scan(&["antlab", "run"]), ColorWhen::Auto);
        assert_eq!(
            scan(&["antlab", "run", "--color", "never"]),
            ColorWhen::Never
        );
        assert_eq!(
            scan(&["antlab", "--color=always", "path"]),
            ColorWhen::Always
        );
        assert_eq!(scan(&["antlab", "render", "--color"]), ColorWhen::Always);
        assert_eq!(
            scan(&["antlab", "render", "--color", "--size", "80x24"]),
            ColorWhen::Always
        );
        assert_eq!(scan(&["antlab", "--", "--color=never"]), ColorWhen::Auto);
    }
}
