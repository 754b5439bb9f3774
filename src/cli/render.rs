//! `antlab render`: the frame the workbench would show after K iterations, as plain text
//! (ANSI colour with `--color`), drawn by the same render function as the terminal; and
//! optionally a figure as SVG in the style of the paper's Figs. 14–32.

use super::tui::TuiArgs;
use super::{CliResult, bad};
use antlab::colony::Grain;
use antlab::search::Algo;
use antlab::tui::action::{AtOnce, Setting};
use antlab::tui::svg::Figure;
use antlab::tui::ui::Overlays;
use antlab::tui::{Action, Overlay, export};
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug, Default)]
#[command(
    after_help = "Examples:\n  antlab render --map maps/paper20.txt --iterations 10 --overlays heat,best\n  antlab render --map maps/paper30.txt --overlays best,astar,fewest-turns --svg fig.svg\n  antlab render --iterations 3 --moves 20 --overlays ants,candidates --size 120x40 --color always --theme light"
)]
pub struct RenderArgs {
    #[command(flatten)]
    pub setup: TuiArgs,
    /// Iterations to run before drawing (default: the whole run)
    #[arg(long, short = 'k', value_name = "K")]
    pub iterations: Option<usize>,
    /// Ant moves to make after the iterations (shows ants and candidates mid-iteration)
    #[arg(long, value_name = "N", default_value_t = 0)]
    pub moves: usize,
    /// Overlays, comma-separated: heat (or pheromone), best, iteration, ants, candidates,
    /// and baselines by name (astar, dijkstra, bfs, best-first, jps, trace, fewest-turns);
    /// the frame shows the last baseline, the SVG all of them
    #[arg(
        long,
        value_name = "LIST",
        default_value = "best",
        value_delimiter = ','
    )]
    pub overlays: Vec<String>,
    /// Frame size as COLSxROWS (at least the workbench's 80x24)
    #[arg(
        long,
        value_name = "WxH",
        default_value = "160x50",
        allow_hyphen_values = true
    )]
    pub size: String,
    /// Also write the figure as SVG to this file
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
}

pub fn run(args: RenderArgs, color: super::color::ColorWhen) -> CliResult {
    use std::io::IsTerminal;
    let color = color.on(std::io::stdout().is_terminal());
    let (w, h) = antlab::tui::parse_size(&args.size).ok_or_else(|| {
        let (min, max) = (antlab::snap::MIN_SIZE, antlab::snap::MAX_SIZE);
        bad(format!(
            "--size {}: expected COLSxROWS such as 160x50, from {}x{} to {}x{}",
            args.size, min.0, min.1, max.0, max.1
        ))
    })?;
    let (min_w, min_h) = (
        antlab::tui::MIN_WIDTH as usize,
        antlab::tui::MIN_HEIGHT as usize,
    );
    if w < min_w || h < min_h {
        return Err(bad(format!(
            "--size {}: the workbench's frame needs at least {min_w}x{min_h}",
            args.size
        )));
    }
    if let Some(svg) = &args.svg {
        super::common::check_output_file("--svg", svg)?;
    }
    let mut app = args.setup.app()?;
    app.dispatch(Action::Set(Setting::Color(color)));
    // A printed frame: no key hints (nobody can press them).
    app.dispatch(Action::Set(Setting::Interactive(false)));
    app.dispatch(Action::Resize(w as u16, h as u16));
    // Every overlay off, then the ones asked for.
    let mut overlays = Overlays::none();
    let mut figure = Figure::default();
    for name in args
        .overlays
        .iter()
        .map(|s| s.trim())
        .filter(|s| !s.is_empty())
    {
        let overlay = match name {
            "heat" | "pheromone" => Some(Overlay::Heat),
            "best" => Some(Overlay::Best),
            "iteration" | "iteration-best" => Some(Overlay::IterationBest),
            "ants" => Some(Overlay::Ants),
            "candidates" => Some(Overlay::Candidates),
            _ => None,
        };
        match overlay {
            Some(ov) => {
                if !overlays.is_on(ov) {
                    overlays.toggle(ov);
                }
                match ov {
                    Overlay::Heat => figure.heat = true,
                    Overlay::Best => figure.best = true,
                    Overlay::IterationBest => figure.iteration_best = true,
                    _ => {}
                }
            }
            None => {
                let algo: Algo = name.parse().map_err(|e: String| {
                    bad(format!(
                        "--overlays {name}: {e} (or one of heat, best, iteration, ants, candidates)"
                    ))
                })?;
                overlays.baseline = Some(algo);
                figure.baselines.push(algo);
            }
        }
    }
    app.dispatch(Action::Set(Setting::Overlays(overlays)));
    app.dispatch(Action::AtOnce(match args.iterations {
        Some(k) => AtOnce::Steps(Grain::Iteration, k),
        None => AtOnce::ToEnd,
    }));
    app.dispatch(Action::AtOnce(AtOnce::Steps(Grain::Move, args.moves)));
    let buf = export::printed(&app, w as u16, h as u16);
    let text = if color {
        export::to_ansi(&buf)
    } else {
        export::to_text(&buf)
    };
    if let Some(path) = &args.svg {
        let svg = antlab::tui::svg::figure(&app, &figure);
        antlab::fsio::write_atomic(path, svg.as_bytes())
            .map_err(|e| bad(format!("--svg {}: {e}", path.display())))?;
    }
    super::emit(&text)
}
