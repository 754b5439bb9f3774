//! `antlab snap record|check SUITE.ron`: snapshot suites of text frames for a user's own CI
//! (the suite format is in `antlab::snap`). Each case's frame is exactly what `antlab
//! render` prints for it — this command runs the binary's own `render` on the case's
//! arguments in the suite's folder, so a frame never depends on where the suite is checked.

use super::{BadInput, CliResult, bad, emit};
use antlab::snap::{self, Case, Suite};
use clap::{Args, Subcommand};
use std::path::{Path, PathBuf};
use std::process::Command;

#[derive(Args, Debug)]
#[command(after_help = "A suite is a RON file:\n\n  \
(cases: [\n    \
(name: \"msaaco-k10\", map: \"maps/paper20.txt\", preset: \"msaaco\", seed: 1,\n     \
iterations: 10, overlays: [\"best\", \"pheromone\"], size: (100, 32)),\n    \
(name: \"tuned\", map: \"maps/paper30.txt\", preset: \"tuned.ron\", set: [\"a=2\"], iterations: 20),\n  \
])\n\n\
Paths are relative to the suite's folder; frames go to SUITE.frames/NAME.txt beside it.\n\
Fields: name, map (default: bundled paper20), preset (msaaco), set ([]), seed (1),\n\
iterations (the whole run), moves (0), overlays ([\"best\"]), size ((160, 50); at least (80, 24)).\n\n\
Examples:\n  antlab snap record tests/frames.ron\n  antlab snap check tests/frames.ron     \
# exit 1 with a diff per changed frame\n  antlab snap check tests/frames.ron --update")]
pub struct SnapArgs {
    #[command(subcommand)]
    pub action: SnapAction,
}

#[derive(Subcommand, Debug)]
pub enum SnapAction {
    /// Render every case and write its frame beside the suite
    Record {
        /// The suite file
        suite: PathBuf,
    },
    /// Render every case again and compare it with its recorded frame (exit 1 on a change)
    Check {
        /// The suite file
        suite: PathBuf,
        /// Rewrite the frames that changed (and record the missing ones)
        #[arg(long)]
        update: bool,
    },
}

pub fn run(args: SnapArgs) -> CliResult {
    match args.action {
        SnapAction::Record { suite } => record(&suite),
        SnapAction::Check { suite, update } => check(&suite, update),
    }
}

fn load(path: &Path) -> anyhow::Result<Suite> {
    snap::load(path).map_err(bad)
}

fn folder(suite: &Path) -> &Path {
    match suite.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// The case's frame, rendered by this binary's `render` in the suite's folder.
fn render(suite: &Path, case: &Case) -> anyhow::Result<String> {
    let exe = std::env::current_exe()?;
    let out = Command::new(exe)
        .args(case.render_args())
        .current_dir(folder(suite))
        .env_remove("NO_COLOR")
        .output()?;
    if !out.status.success() {
        let err = String::from_utf8_lossy(&out.stderr);
        let err = err.trim().trim_start_matches("antlab: ");
        return Err(anyhow::Error::new(BadInput(format!(
            "{}: case {:?}: {err}",
            suite.display(),
            case.name
        ))));
    }
    Ok(String::from_utf8(out.stdout)?)
}

fn write_frame(suite: &Path, case: &Case, text: &str) -> CliResult {
    let path = case.frame_path(suite);
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir)
            .map_err(|e| bad(format!("{}: {}", dir.display(), antlab::fsio::describe(&e))))?;
    }
    antlab::fsio::write_atomic(&path, text.as_bytes())
        .map_err(|e| bad(format!("{}: {e}", path.display())))
}

fn record(suite: &Path) -> CliResult {
    let s = load(suite)?;
    super::common::check_output_dir("the frames of", &snap::frames_dir(suite))?;
    for case in &s.cases {
        let frame = render(suite, case)?;
        write_frame(suite, case, &frame)?;
    }
    emit(&format!(
        "recorded {} frames in {}\n",
        s.cases.len(),
        snap::frames_dir(suite).display()
    ))
}

fn check(suite: &Path, update: bool) -> CliResult {
    let s = load(suite)?;
    if update {
        super::common::check_output_dir("the frames of", &snap::frames_dir(suite))?;
    }
    let mut changed = Vec::new();
    let mut out = String::new();
    for case in &s.cases {
        let now = render(suite, case)?;
        let path = case.frame_path(suite);
        let kept = antlab::fsio::read_text_if_exists(&path, snap::FRAME_FILE).map_err(bad)?;
        if kept.as_deref() == Some(now.as_str()) {
            continue;
        }
        let old = kept.clone().unwrap_or_default();
        let recorded = match &kept {
            Some(_) => format!("{} (recorded)", path.display()),
            None => format!("{} (not recorded yet)", path.display()),
        };
        let diff = similar::TextDiff::from_lines(&old, &now);
        out += &format!("case {}: {}\n", case.name, case.render_args().join(" "));
        out += &diff
            .unified_diff()
            .context_radius(2)
            .header(&recorded, "now")
            .to_string();
        changed.push(case.name.clone());
        if update {
            write_frame(suite, case, &now)?;
        }
    }
    let total = s.cases.len();
    if changed.is_empty() {
        return emit(&format!("{total} of {total} frames match\n"));
    }
    emit(&out)?;
    let summary = format!(
        "{} of {total} frames changed: {}",
        changed.len(),
        changed.join(", ")
    );
    if update {
        emit(&format!("{summary} (updated)\n"))
    } else {
        emit(&format!("{summary}\n"))?;
        Err(anyhow::anyhow!(
            "{summary}; `antlab snap check {} --update` records them",
            suite.display()
        ))
    }
}
