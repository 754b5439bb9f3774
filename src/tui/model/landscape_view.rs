//! The landscape view's state: the last grid ([`super::landscape`]), the grid being
//! computed, the metric shown, the cursor and the seeds per cell. It starts the grid's
//! background job and hands B the cursor's cell; the app applies it (one tuning-log entry).

use super::landscape::{
    DEFAULT_SEEDS, LANDSCAPE_JOB, LandscapeInputs, LandscapeResult, MAX_SEEDS, cell_words,
    run_alone, second_choices,
};
use crate::colony::Config;
use crate::colony::registry::ParamSpec;
use crate::experiment::Problem;
use crate::experiment::landscape::{Axis, Cell, Metric};
use crate::tui::command::Command;
use crate::tui::ctx::Ctx;
use crate::tui::jobs::JobResult;
use crate::tui::mode::{PickerKind, PromptKind};

/// The landscape view's state.
#[derive(Clone, Debug, PartialEq)]
pub struct LandscapeView {
    /// The second parameter chosen last (the list opens on it).
    second: Option<&'static str>,
    pub metric: Metric,
    /// The cursor: (value index on x, on y).
    cursor: (usize, usize),
    seeds: usize,
    /// The grid being computed, if any.
    pending: Option<LandscapeInputs>,
    last: Option<LandscapeResult>,
}

impl Default for LandscapeView {
    fn default() -> Self {
        LandscapeView {
            second: None,
            metric: Metric::Gap,
            cursor: (0, 0),
            seeds: DEFAULT_SEEDS,
            pending: None,
            last: None,
        }
    }
}

impl LandscapeView {
    pub fn seeds(&self) -> usize {
        self.seeds
    }

    pub fn cursor(&self) -> (usize, usize) {
        self.cursor
    }

    /// The grid being computed.
    pub fn pending(&self) -> Option<&LandscapeInputs> {
        self.pending.as_ref()
    }

    /// The last grid that finished.
    pub fn last(&self) -> Option<&LandscapeResult> {
        self.last.as_ref()
    }

    /// The axes on screen: the pending grid's, else the last one's.
    pub fn axes(&self) -> Option<(&Axis, &Axis)> {
        let i = self
            .pending
            .as_ref()
            .or(self.last.as_ref().map(|r| &r.inputs))?;
        Some((&i.x, &i.y))
    }

    /// Asks how many seeds each cell runs.
    pub fn ask_seeds(&self, cx: &mut Ctx) {
        cx.open_prompt(PromptKind::LandscapeSeeds, &self.seeds.to_string());
    }

    pub fn set_seeds(&mut self, text: &str, cx: &mut Ctx) {
        match text.parse::<usize>() {
            Ok(n) if (1..=MAX_SEEDS).contains(&n) => {
                self.seeds = n;
                cx.say(format!(
                    "each landscape cell runs {n} seeds ({} opens a landscape)",
                    cx.key(Command::Landscape)
                ));
            }
            _ => cx.warn(format!(
                "refused: landscape seeds must be a whole number from 1 to {MAX_SEEDS}, got {text:?} (kept {})",
                self.seeds
            )),
        }
    }

    /// The list of second parameters for a landscape of `first`.
    pub fn ask_second(&self, first: &'static ParamSpec, cx: &mut Ctx) {
        let choices = second_choices(first.name);
        let at = self
            .second
            .and_then(|s| choices.iter().position(|&c| c == s))
            .unwrap_or(0);
        cx.open_picker(
            PickerKind::LandscapeSecond {
                first: first.name,
                choices,
            },
            at,
        );
    }

    /// The grid of `inputs`: shown again when it is the last one, else run in the
    /// background on `problem` (a grid under way of another kind is cancelled).
    pub fn start(
        &mut self,
        inputs: LandscapeInputs,
        problem: impl FnOnce() -> Problem,
        cx: &mut Ctx,
    ) {
        self.second = Some(inputs.y.name());
        cx.show_landscape();
        if self.last.as_ref().is_some_and(|r| r.inputs == inputs) {
            return;
        }
        if self.pending.as_ref() == Some(&inputs) && cx.job_running(LANDSCAPE_JOB) {
            return;
        }
        cx.cancel_jobs_named(LANDSCAPE_JOB);
        self.cursor = (
            inputs.x.index_of(&inputs.base).unwrap_or(0),
            inputs.y.index_of(&inputs.base).unwrap_or(0),
        );
        let cells = inputs.x.values.len() * inputs.y.values.len();
        cx.say(format!(
            "landscape: {} × {}, {cells} cells × {} seeds ({}–{}) in the background; keys keep working, {} cancels",
            inputs.x.name(),
            inputs.y.name(),
            inputs.runs,
            inputs.seed,
            inputs.seed.wrapping_add(inputs.runs as u64 - 1),
            cx.key(Command::Cancel)
        ));
        self.pending = Some(inputs.clone());
        let problem = problem();
        cx.spawn(LANDSCAPE_JOB, move |ctx| {
            let progress = |done, total| ctx.progress(done, total);
            match run_alone(&problem, inputs, ctx.cancel_flag(), &progress) {
                Ok(Some(r)) if !ctx.cancelled() => JobResult::Landscape(Box::new(r)),
                Ok(_) => JobResult::Cancelled,
                Err(why) => JobResult::Failed(why),
            }
        });
    }

    /// The job's grid came: kept and shown (when it is the one asked for last).
    pub fn finished(&mut self, r: LandscapeResult, cx: &mut Ctx) {
        if self.pending.as_ref() != Some(&r.inputs) {
            return;
        }
        self.pending = None;
        let l = &r.landscape;
        let best = l
            .best(self.metric, None)
            .map(|i| cell_words(l, &l.cells[i]));
        cx.say(format!(
            "landscape in {:.1} s: best {} {}; arrows move, {} sets B to a cell",
            r.seconds,
            self.metric.name(),
            best.unwrap_or_else(|| "— (no cell found a path)".into()),
            cx.key(Command::LandscapeApply)
        ));
        self.last = Some(r);
    }

    /// The grid under way was cancelled (or failed): nothing pending any more.
    pub fn stopped(&mut self) {
        self.pending = None;
    }

    pub fn move_cursor(&mut self, dx: i32, dy: i32) {
        let Some((x, y)) = self.axes() else {
            return;
        };
        let (nx, ny) = (x.values.len() as i32, y.values.len() as i32);
        self.cursor = (
            (self.cursor.0 as i32 + dx).clamp(0, nx - 1) as usize,
            (self.cursor.1 as i32 + dy).clamp(0, ny - 1) as usize,
        );
    }

    /// The next metric of [`Metric::ALL`].
    pub fn cycle_metric(&mut self, cx: &mut Ctx) {
        let all = Metric::ALL;
        let i = all.iter().position(|&m| m == self.metric).unwrap_or(0);
        self.metric = all[(i + 1) % all.len()];
        cx.say(format!("landscape shows {}", self.metric.label()));
    }

    /// The finished cell under the cursor (none while its grid is computed).
    pub fn cursor_cell(&self) -> Option<&Cell> {
        if self.pending.is_some() {
            return None;
        }
        let l = &self.last.as_ref()?.landscape;
        l.cells
            .iter()
            .find(|c| c.at == [self.cursor.0, self.cursor.1])
    }

    /// B's settings with the cursor cell's two values, and the change in words; or why
    /// not.
    pub fn cursor_config(&self, live: &Config) -> Result<(Config, String), String> {
        let Some(r) = &self.last else {
            return Err("no landscape yet".into());
        };
        let Some(cell) = self.cursor_cell() else {
            return Err("the landscape is still running".into());
        };
        if let Some(why) = &cell.forbidden {
            return Err(format!("that cell cannot run ({why})"));
        }
        let mut next = live.clone();
        for (a, v) in [&r.inputs.x, &r.inputs.y].into_iter().zip(&cell.values) {
            a.param.put(&mut next, *v).map_err(|e| e.to_string())?;
        }
        next.validate().map_err(|e| e.to_string())?;
        if next == *live {
            return Err(format!(
                "B is that cell already ({})",
                cell_words(&r.landscape, cell)
            ));
        }
        Ok((
            next,
            format!("landscape cell {}", cell_words(&r.landscape, cell)),
        ))
    }
}
