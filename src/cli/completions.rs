//! `antlab completions SHELL`: a completion script (clap_complete) for bash, zsh, fish,
//! elvish or PowerShell. It completes the subcommands and flags, and the values antlab
//! knows: shipped preset names, parameter names for `--set`, `--param` and `--params` (from
//! the registry, so a new parameter completes without touching this file) and `--algo`'s
//! planners.

use super::{CliResult, emit};
use antlab::colony::Config;
use antlab::preset::builtin::BUILTIN;
use antlab::search::Algo;
use clap::builder::PossibleValuesParser;
use clap::{Arg, Args, Command};
use clap_complete::Shell;

#[derive(Args, Debug)]
#[command(after_help = "Install (then open a new shell):\n  \
bash:        antlab completions bash > ~/.local/share/bash-completion/completions/antlab\n  \
zsh:         antlab completions zsh > ~/.zfunc/_antlab   (with fpath+=(~/.zfunc) before compinit)\n  \
fish:        antlab completions fish > ~/.config/fish/completions/antlab.fish\n  \
elvish:      antlab completions elvish >> ~/.config/elvish/rc.elv\n  \
PowerShell:  antlab completions powershell >> $PROFILE")]
pub struct CompletionsArgs {
    /// The shell: bash, zsh, fish, elvish or powershell
    #[arg(value_name = "SHELL")]
    pub shell: Shell,
}

/// Prints the script for `cli` (the whole command line, from main).
pub fn run(args: CompletionsArgs, cli: Command) -> CliResult {
    let mut cmd = with_value_lists(cli);
    let mut script = Vec::new();
    clap_complete::generate(args.shell, &mut cmd, "antlab", &mut script);
    emit(&String::from_utf8_lossy(&script))
}

/// `cmd` with the values antlab knows listed on the arguments that take them. Only the
/// scripts see these lists: parsing still takes any file, `NAME=VALUE` or list.
pub fn with_value_lists(cmd: Command) -> Command {
    cmd.mut_args(listed).mut_subcommands(with_value_lists)
}

fn listed(arg: Arg) -> Arg {
    let value_name = arg
        .get_value_names()
        .and_then(|v| v.first())
        .map(|v| v.as_str().to_string());
    let values: Vec<String> = match (arg.get_long(), value_name.as_deref()) {
        (Some("set"), _) => Config::NAMES.iter().map(|n| format!("{n}=")).collect(),
        (Some("param" | "params"), _) => Config::NAMES.iter().map(|n| n.to_string()).collect(),
        (Some("presets"), _) | (_, Some("FILE|NAME")) => {
            BUILTIN.iter().map(|(n, _)| n.to_string()).collect()
        }
        (_, Some("ALGO")) => Algo::ALL
            .iter()
            .map(|a| a.name().to_string())
            .chain(["all".to_string(), "guided".to_string()])
            .collect(),
        _ => return arg,
    };
    arg.value_parser(PossibleValuesParser::new(values))
}
