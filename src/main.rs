//! The `antlab` command line: parse, dispatch, print. Each subcommand lives in `cli/`.

mod cli;

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "antlab",
    version,
    about = "A terminal workbench for tuning ant-colony (MsAACO) path planners on grid maps",
    long_about = "antlab runs the multi-strategy adaptable ant colony (MsAACO) of Cui et al. and its \
Table 1 variants on grid maps, next to the classical planners it is compared with (A*, Dijkstra, \
BFS, best-first, JPS, Trace, fewest-turns).\n\nWith no subcommand it opens the workbench (on the \
bundled default map with the msaaco preset unless --map and --preset say otherwise). The other subcommands are headless and print a \
readable table, or one JSON object with --json.\n\nPositions are ROW,COL with row 0 at the top. \
Exit code 2 means bad input; the one-line message names the file, line and column or the flag."
)]
#[command(args_conflicts_with_subcommands = true)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    /// With no subcommand: the workbench's flags (`antlab --map F --preset P` is
    /// `antlab tui --map F --preset P`).
    #[command(flatten)]
    tui: cli::tui::TuiArgs,
    /// When to colour: auto (a terminal, unless NO_COLOR is set or TERM=dumb), always or
    /// never; `--color` alone is always
    #[arg(
        long,
        global = true,
        value_name = "WHEN",
        value_enum,
        default_value_t = cli::color::ColorWhen::Auto,
        num_args = 0..=1,
        default_missing_value = "always"
    )]
    color: cli::color::ColorWhen,
}

#[derive(Subcommand)]
enum Command {
    /// Open the workbench (the default when no subcommand is given)
    Tui(cli::tui::TuiArgs),
    /// Plan one path with a classical planner (A*, JPS, fewest-turns, ...)
    Path(cli::path::PathArgs),
    /// Run the ant colony once and print its best path and per-iteration statistics
    Run(cli::run::RunArgs),
    /// Run the colony N times (seeds seed, seed+1, ...) and summarise: a row of Tables 4-9
    Trials(cli::trials::TrialsArgs),
    /// Sensitivity study of one parameter (section 3.6): one row per value
    Sweep(cli::sweep::SweepArgs),
    /// Baselines and colony variants on one map in one table (Tables 2 and 4)
    Compare(cli::compare::CompareArgs),
    /// Tune parameters, switches and options by iterated racing (irace) over maps and seeds
    Tune(cli::tune::TuneArgs),
    /// Walk from one preset to another one change at a time: what each change contributes
    Ablate(cli::ablate::AblateArgs),
    /// Print the frame the workbench would show after K iterations (and optionally an SVG)
    Render(cli::render::RenderArgs),
    /// The paper's experiment section for some maps: tables, figures and data in a folder
    Report(cli::report::ReportArgs),
    /// What a race file of `tune` says: parameter importance, the races, figures
    Race(cli::race::RaceArgs),
    /// Combine the partial results of `--shard I/N` runs into the single-machine output
    Merge(cli::merge::MergeArgs),
    /// Snapshot suites: record text frames of cases, check them again in your own CI
    Snap(cli::snap::SnapArgs),
    /// Print a shell completion script (bash, zsh, fish, elvish, powershell)
    Completions(cli::completions::CompletionsArgs),
    /// Print the manual page, or write one per subcommand with --out DIR
    Man(cli::man::ManArgs),
}

impl Cli {
    /// Parses `args` (the program's name first) as the command line: the derived one, with
    /// a value that is a negative number (`--runs -5`, `--seed -1`, `--from -2`) taken as
    /// the value of its flag, which then names what is wrong with it, instead of as an
    /// unknown flag `-5` (no flag of antlab is a digit).
    fn parse_from_args<I, T>(args: I, color: clap::ColorChoice) -> Result<Cli, clap::Error>
    where
        I: IntoIterator<Item = T>,
        T: Into<std::ffi::OsString> + Clone,
    {
        let mut command = negative_values(Cli::command()).color(color);
        let mut matches = command.try_get_matches_from_mut(args)?;
        Cli::from_arg_matches_mut(&mut matches).map_err(|e| e.format(&mut command))
    }
}

/// `command` with every flag that takes a value, in every subcommand, taking negative
/// numbers as values.
fn negative_values(command: clap::Command) -> clap::Command {
    command
        .mut_args(|a| {
            if a.get_action().takes_values() && !a.is_positional() {
                a.allow_negative_numbers(true)
            } else {
                a
            }
        })
        .mut_subcommands(negative_values)
}

/// Running out of memory is one line and exit code 2, not an abort (see `antlab::limits`).
#[global_allocator]
static ALLOCATOR: antlab::limits::Guarded = antlab::limits::Guarded;

fn main() -> ExitCode {
    // clap's help follows --color too, so it is read before clap parses.
    let when = cli::color::ColorWhen::scan(std::env::args_os());
    let cli = match Cli::parse_from_args(std::env::args_os(), when.clap()) {
        Ok(cli) => cli,
        Err(e) => return cli::clap_exit(e),
    };
    let color = cli.color;
    match antlab::limits::start() {
        Ok(note) => {
            if let Some(line) = note {
                let _ = cli::emit_err(&format!("antlab: {line}\n"));
            }
        }
        Err(e) => return cli::exit_code(Err(cli::bad(e))),
    }
    let result = match cli.command {
        None => cli::tui::run(cli.tui, color),
        Some(Command::Tui(a)) => cli::tui::run(a, color),
        Some(Command::Path(a)) => cli::path::run(a),
        Some(Command::Run(a)) => cli::run::run(a),
        Some(Command::Trials(a)) => cli::trials::run(a),
        Some(Command::Sweep(a)) => cli::sweep::run(a),
        Some(Command::Compare(a)) => cli::compare::run(a),
        Some(Command::Tune(a)) => cli::tune::run(a),
        Some(Command::Ablate(a)) => cli::ablate::run(a),
        Some(Command::Render(a)) => cli::render::run(a, color),
        Some(Command::Report(a)) => cli::report::run(a),
        Some(Command::Race(a)) => cli::race::run(a),
        Some(Command::Merge(a)) => cli::merge::run(a),
        Some(Command::Snap(a)) => cli::snap::run(a),
        Some(Command::Completions(a)) => cli::completions::run(a, Cli::command()),
        Some(Command::Man(a)) => cli::man::run(a, Cli::command()),
    };
    cli::exit_code(result)
}
