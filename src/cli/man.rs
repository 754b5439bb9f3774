//! `antlab man [--out DIR]`: the manual pages (clap_mangen), made from the same clap
//! definitions as `--help`: antlab.1 on stdout, or antlab.1 and a page per subcommand
//! (antlab-run.1, …) written into DIR; or, with `--markdown`, the command-line reference
//! `docs/cli.md` holds (a test keeps that page equal to it).

use super::{CliResult, bad, emit};
use antlab::fsio::write_atomic;
use clap::{Args, Command};
use clap_mangen::Man;
use std::path::PathBuf;

#[derive(Args, Debug)]
#[command(after_help = "Install:\n  \
antlab man --out ~/.local/share/man/man1   (then: man antlab, man antlab-tune)")]
pub struct ManArgs {
    /// Write antlab.1 and one page per subcommand (antlab-SUBCOMMAND.1) into DIR, created if
    /// need be, instead of printing antlab.1
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Print the whole command-line reference as Markdown instead: every subcommand's
    /// --help under its own heading (docs/cli.md is this)
    #[arg(long, conflicts_with = "out")]
    pub markdown: bool,
}

/// Prints or writes the pages of `cli` (the whole command line, from main).
pub fn run(args: ManArgs, cli: Command) -> CliResult {
    if args.markdown {
        return emit(&markdown(cli));
    }
    let Some(dir) = args.out else {
        return emit(&page(&Man::new(cli))?);
    };
    let mut cli = cli.disable_help_subcommand(true);
    cli.build();
    let mut pages = Vec::new();
    collect(cli, &mut pages);
    super::common::check_output_dir("--out", &dir)?;
    let fail = |e: std::io::Error| {
        bad(format!(
            "--out {}: {}",
            dir.display(),
            antlab::fsio::describe(&e)
        ))
    };
    std::fs::create_dir_all(&dir).map_err(fail)?;
    let mut names = Vec::new();
    for man in &pages {
        let name = man.get_filename();
        write_atomic(&dir.join(&name), page(man)?.as_bytes()).map_err(fail)?;
        names.push(name);
    }
    names.sort();
    emit(&format!(
        "wrote {} manual pages into {}: {}\n",
        names.len(),
        dir.display(),
        names.join(" ")
    ))
}

/// The page of `cmd` and of each visible subcommand under it, as clap_mangen names them.
fn collect(cmd: Command, pages: &mut Vec<Man>) {
    for sub in cmd.get_subcommands().filter(|s| !s.is_hide_set()) {
        collect(sub.clone(), pages);
    }
    pages.push(Man::new(cmd));
}

/// The roff text of `man`, its `.TH` title line first, as man pages begin. clap_mangen's
/// roff opens with the two lines that define the apostrophe string `\*(Aq`; moved below
/// the title they still come before any use of it.
fn page(man: &Man) -> anyhow::Result<String> {
    let mut roff = Vec::new();
    man.render(&mut roff)?;
    let text = String::from_utf8_lossy(&roff);
    let mut lines: Vec<&str> = text.lines().collect();
    if let Some(i) = lines.iter().position(|l| l.starts_with(".TH ")) {
        let title = lines.remove(i);
        lines.insert(0, title);
    }
    Ok(lines.join("\n") + "\n")
}

/// Every visible command's long help, `antlab` first and then its subcommands in the order
/// `--help` lists them, each under a `##` heading with the help as a text block.
pub fn markdown(cli: Command) -> String {
    let mut cli = cli.disable_help_subcommand(true);
    cli.build();
    let mut out = String::new();
    section(&mut cli, "antlab", &mut out);
    out
}

fn section(cmd: &mut Command, path: &str, out: &mut String) {
    let help = cmd.render_long_help().to_string();
    let help: Vec<&str> = help.lines().map(str::trim_end).collect();
    out.push_str(&format!(
        "## {path}\n\n```text\n{}\n```\n\n",
        help.join("\n").trim_end()
    ));
    for sub in cmd.get_subcommands_mut().filter(|s| !s.is_hide_set()) {
        let name = format!("{path} {}", sub.get_name());
        section(sub, &name, out);
    }
}
