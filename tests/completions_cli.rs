//! `antlab completions` and `antlab man` from outside: the bash script, sourced into a real
//! bash and called as bash calls it on Tab, completes subcommands, flags and the values
//! antlab knows (the registry's parameter names, shipped presets, planners); every shell
//! gets a script; the manual page is roff starting with `.TH`, and `--out` writes one page
//! per subcommand.
#![cfg(unix)]

use crate::common::cli::{antlab, stderr, stdout};
use crate::common::{files_in, scratch};
use std::path::PathBuf;
use std::process::Command;
use std::sync::OnceLock;

/// What the bash completion offers for the command line `words` (the last word is the one
/// being completed), from the script `antlab completions bash` prints.
fn bash_completes(words: &[&str]) -> Vec<String> {
    // Written once, before any test sources it.
    static SCRIPT: OnceLock<PathBuf> = OnceLock::new();
    let script = SCRIPT.get_or_init(|| {
        let o = antlab(&["completions", "bash"]);
        assert!(o.status.success(), "{}", stderr(&o));
        let path = scratch("completions_cli").join("antlab.bash");
        std::fs::write(&path, &o.stdout).unwrap();
        path
    });
    let line = words.join(" ");
    let quoted: Vec<String> = words.iter().map(|w| format!("'{w}'")).collect();
    let cword = words.len() - 1;
    let prev = if cword > 0 { words[cword - 1] } else { "" };
    let program = format!(
        "source '{}'\n\
         COMP_WORDS=({})\nCOMP_CWORD={cword}\nCOMP_LINE='{line}'\nCOMP_POINT=${{#COMP_LINE}}\n\
         _antlab antlab '{}' '{prev}'\nprintf '%s\\n' \"${{COMPREPLY[@]}}\"",
        script.display(),
        quoted.join(" "),
        words[cword],
    );
    let out = Command::new("bash")
        .args(["--norc", "--noprofile", "-c", &program])
        .output()
        .expect("bash runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(str::to_owned)
        .filter(|l| !l.is_empty())
        .collect()
}

#[test]
fn bash_completes_subcommands_flags_and_known_values() {
    assert_eq!(bash_completes(&["antlab", "tu"]), ["tui", "tune"]);
    assert_eq!(bash_completes(&["antlab", "tui"]), ["tui"]);
    assert!(bash_completes(&["antlab", "run", "--se"]).contains(&"--set".to_string()));
    let set = bash_completes(&["antlab", "run", "--set", "al"]);
    assert_eq!(set, ["alpha="], "{set:?}");
    let presets = bash_completes(&["antlab", "--preset", "msa"]);
    assert_eq!(presets, ["msaaco", "msaaco-robust"], "{presets:?}");
    assert_eq!(bash_completes(&["antlab", "path", "--algo", "jp"]), ["jps"]);
    assert_eq!(
        bash_completes(&["antlab", "sweep", "--param", "rh"]),
        ["rho"]
    );
    assert!(bash_completes(&["antlab", "tune", "--params", "q0"]).contains(&"q0_initial".into()));
}

#[test]
fn every_registry_name_completes_after_set() {
    let offered = bash_completes(&["antlab", "trials", "--set", ""]);
    for name in antlab::colony::Config::NAMES {
        assert!(offered.contains(&format!("{name}=")), "{name}: {offered:?}");
    }
    assert_eq!(offered.len(), antlab::colony::Config::NAMES.len());
}

#[test]
fn every_shell_gets_a_script_naming_the_commands_and_parameters() {
    for shell in ["bash", "zsh", "fish", "elvish", "powershell"] {
        let o = antlab(&["completions", shell]);
        assert!(o.status.success(), "{shell}: {}", stderr(&o));
        let script = stdout(&o);
        for word in ["tune", "--preset", "alpha", "msaaco-robust", "fewest-turns"] {
            assert!(script.contains(word), "{shell}: no {word:?}");
        }
    }
    let o = antlab(&["completions", "tcsh"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}

#[test]
fn man_prints_a_roff_page_and_out_writes_one_per_subcommand() {
    let o = antlab(&["man"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let page = stdout(&o);
    assert!(
        page.starts_with(".TH antlab 1"),
        "{}",
        &page[..page.len().min(200)]
    );
    assert!(
        page.contains("completions"),
        "the page lists the subcommands"
    );
    let dir = crate::common::empty_scratch("completions_cli/man");
    let o = antlab(&["man", "--out", &dir.display().to_string()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let pages: Vec<String> = files_in(&dir)
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    for want in ["antlab.1", "antlab-tui.1", "antlab-tune.1", "antlab-man.1"] {
        assert!(pages.contains(&want.to_string()), "{want}: {pages:?}");
    }
    let tune = std::fs::read_to_string(dir.join("antlab-tune.1")).unwrap();
    assert!(tune.starts_with(".TH antlab-tune 1"), "{}", &tune[..200]);
    assert!(tune.contains("\\-\\-budget"), "the options are in the page");
    assert!(stdout(&o).contains(&format!("wrote {} manual pages", pages.len())));
}
