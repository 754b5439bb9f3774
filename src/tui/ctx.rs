//! What a component may touch besides its own state while it handles an action: the
//! keymap (to name keys in its messages), the status line and the pop-ups, and the outbox
//! of effects and background jobs. [`crate::tui::App::update`] hands a [`Ctx`] to the
//! component an action is routed to; no component sees the app, or another component's
//! state, through it.

use super::action::Command;
use super::effect::Effect;
use super::jobs::{Job, JobContext, JobId, JobResult, Running};
use super::keymap::Keymap;
use super::mode::{Mode, PickerKind, PromptKind, Question};
use super::ui::Ui;

/// The effects asked for while an action is handled, and the jobs' ids.
#[derive(Debug, Default)]
pub struct Outbox {
    effects: Vec<Effect>,
    next_job: u64,
}

impl Outbox {
    /// The effects asked for so far, in order; the outbox is empty after.
    pub fn take(&mut self) -> Vec<Effect> {
        std::mem::take(&mut self.effects)
    }
}

/// A component's handle on the world while it handles one action.
pub struct Ctx<'a> {
    keys: &'a Keymap,
    ui: &'a mut Ui,
    out: &'a mut Outbox,
}

impl<'a> Ctx<'a> {
    pub fn new(keys: &'a Keymap, ui: &'a mut Ui, out: &'a mut Outbox) -> Ctx<'a> {
        Ctx { keys, ui, out }
    }

    /// The key of a command as shown, for messages ("e edits the map"): the one that
    /// works on the screen under the message.
    pub fn key(&self, command: Command) -> String {
        self.keys.label_for(command, &self.ui.mode)
    }

    pub fn say(&mut self, text: impl Into<String>) {
        self.ui.say(text);
    }

    pub fn warn(&mut self, text: impl Into<String>) {
        self.ui.warn(text);
    }

    /// A frame for a person (key hints and all), not one printed by `antlab render`.
    pub fn interactive(&self) -> bool {
        self.ui.interactive
    }

    pub fn mode(&self) -> &Mode {
        &self.ui.mode
    }

    /// Asks for `effect` (run by whoever applies the action).
    pub fn effect(&mut self, effect: Effect) {
        self.out.effects.push(effect);
    }

    // ----- pop-ups --------------------------------------------------------------------

    pub fn open_prompt(&mut self, kind: PromptKind, text: &str) {
        self.ui.open_prompt(kind, text);
    }

    pub fn ask(&mut self, question: Question) {
        self.ui.ask(question);
    }

    pub fn open_picker(&mut self, kind: PickerKind, selected: usize) {
        self.ui.open_picker(kind, selected);
    }

    pub fn show_verdict(&mut self) {
        self.ui.show_verdict();
    }

    pub fn show_landscape(&mut self) {
        self.ui.show_landscape();
    }

    /// The run restarted (see [`Ui::run_restarted`]).
    pub fn run_restarted(&mut self) {
        self.ui.run_restarted();
    }

    // ----- background jobs ------------------------------------------------------------

    /// Starts a background job; its result comes back as an [`super::Action::Job`].
    pub fn spawn(
        &mut self,
        what: &'static str,
        work: impl FnOnce(&JobContext) -> JobResult + Send + 'static,
    ) -> JobId {
        self.out.next_job += 1;
        let id = JobId(self.out.next_job);
        self.ui.jobs.push(Running {
            id,
            what,
            done: 0,
            total: 0,
            cancelling: false,
            started: std::time::Instant::now(),
            left: None,
        });
        self.effect(Effect::Spawn(Job {
            id,
            what,
            work: Box::new(work),
        }));
        id
    }

    /// Cancels a running job (its result is dropped when it comes).
    pub fn cancel_job(&mut self, id: JobId) {
        if let Some(j) = self.ui.jobs.iter_mut().find(|j| j.id == id) {
            j.cancelling = true;
            self.out.effects.push(Effect::Cancel(id));
        }
    }

    /// Whether a job called `what` is running and not being cancelled.
    pub fn job_running(&self, what: &str) -> bool {
        job_running(self.ui, what)
    }

    /// Cancels every running job called `what` (before starting a newer one of its kind).
    pub fn cancel_jobs_named(&mut self, what: &str) {
        let old: Vec<JobId> = self
            .ui
            .jobs
            .iter()
            .filter(|j| j.what == what && !j.cancelling)
            .map(|j| j.id)
            .collect();
        for id in old {
            self.cancel_job(id);
        }
    }

    /// Cancels the newest job still running; what it was, if any.
    pub fn cancel_newest_job(&mut self) -> Option<&'static str> {
        let j = self
            .ui
            .jobs
            .iter()
            .rev()
            .find(|j| !j.cancelling && j.what != crate::tui::jobs::REBUILD_JOB)?;
        let (id, what) = (j.id, j.what);
        self.cancel_job(id);
        Some(what)
    }
}

/// Whether a job called `what` is running in `ui` and not being cancelled.
pub fn job_running(ui: &Ui, what: &str) -> bool {
    ui.jobs.iter().any(|j| j.what == what && !j.cancelling)
}
