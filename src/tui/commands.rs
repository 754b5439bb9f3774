//! What each key's command does, and the small commands themselves: pop-ups opened and
//! closed, overlays, the baseline shown, the mouse, the message list, quitting and the
//! answers to questions. The bigger jobs live with their subject (stepping, tuning,
//! edits, files, presets, lists).

use super::action::{Answer, Command, Overlay};
use super::app::App;
use super::effect::{Effect, TerminalEffect};
use super::mode::{Mode, Question};
use crate::search::Algo;

impl App {
    /// What a key's command does.
    pub(crate) fn command(&mut self, c: Command) {
        match c {
            Command::ForceQuit => self.ui.quit = true,
            Command::Suspend => self.effect(Effect::Terminal(TerminalEffect::Suspend {
                mouse: self.ui.mouse,
            })),
            Command::Redraw => self.effect(Effect::Terminal(TerminalEffect::Redraw)),
            Command::Help => {
                self.ui.mode = Mode::Help {
                    scroll: 0,
                    back: self.ui.mode.base(),
                }
            }
            Command::CloseHelp => self.close_popup(),
            Command::HelpScroll(d) => self.scroll_help(d),
            Command::Quit => self.quit(),
            Command::ToggleEdit => self.toggle_edit(),
            Command::SaveMap => self.save(),
            Command::SaveMapAs => self.ask_save_as(),
            Command::SavePreset => self.ask_preset_path(),
            Command::OpenPresets => self.open_presets(),
            Command::OpenMaps => self.open_maps(),
            Command::Zoom => self.zoom(),
            Command::Toggle(o) => self.toggle_overlay(o),
            Command::CycleBaseline => self.cycle_baseline(),
            Command::Scroll(dr, dc) => self.scroll(dr, dc),
            Command::Cancel => self.cancel(),
            Command::MouseCapture => self.toggle_mouse(),
            Command::Messages => self.open_messages(),
            Command::TuningLog => self.open_tuning_log(),
            Command::Export => self.export(),
            Command::TestPanic => {
                if self.test_panic {
                    panic!("ANTLAB_TEST_PANIC test hook: `!` pressed");
                }
            }
            Command::ToggleRun => self.toggle_run(),
            Command::Step(g) => self.step_now(g),
            Command::RunToEnd => self.run_to_end(),
            Command::Restart => self.restart(self.colony.seed(), "restarted"),
            Command::RestartNewSeed => {
                let seed = self.colony.seed().wrapping_add(1);
                self.restart(seed, "restarted with a new seed");
            }
            Command::Faster => self.change_speed(1),
            Command::Slower => self.change_speed(-1),
            Command::Variant(v) => self.set_variant(v),
            Command::SelectParam(d) => self.select_param(d),
            Command::ChangeParam(d) => self.change_param(d),
            Command::TypeParam => self.type_param(),
            Command::ResetParam => self.reset_param(),
            Command::ResetParams => self.reset_params(),
            Command::PinReference => self.pin_reference(),
            Command::DropReference => self.drop_reference(),
            Command::CycleMapView => self.cycle_map_view(),
            Command::Verdict => self.verdict(),
            Command::VerdictSeeds => self.ask_verdict_seeds(),
            Command::CloseVerdict => self.close_popup(),
            Command::MoveCursor(dr, dc) => self.move_cursor(dr, dc),
            Command::ToggleObstacle => self.toggle_obstacle(),
            Command::PutStart => self.put_endpoint(true),
            Command::PutTarget => self.put_endpoint(false),
            Command::Undo => self.undo_edit(),
            Command::ClearMap => self.clear_map(),
            Command::ToggleEraser => self.toggle_eraser(),
            Command::NewMap => self.open_prompt(super::mode::PromptKind::NewMap, "40x40"),
            Command::RandomMap => self.ask_random_map(),
            Command::PickerMove(d) => self.move_picker(d),
            Command::PickerChoose => self.choose(),
            Command::PromptSubmit => self.submit_prompt(),
            Command::PromptBackspace => {
                if let Mode::Prompt { prompt, .. } = &mut self.ui.mode {
                    prompt.text.pop();
                }
            }
            Command::PromptClear => {
                if let Mode::Prompt { prompt, .. } = &mut self.ui.mode {
                    prompt.text.clear();
                }
            }
            Command::Answer(a) => self.answer(a),
        }
    }

    /// Back to normal or edit mode, whichever is under the pop-up.
    pub(crate) fn close_popup(&mut self) {
        self.ui.mode = Mode::of(self.ui.mode.base());
    }

    /// Opens a question over the current mode (replacing any other pop-up).
    pub(crate) fn ask(&mut self, question: Question) {
        self.ui.mode = Mode::Question {
            question,
            back: self.ui.mode.base(),
        };
    }

    fn toggle_overlay(&mut self, o: Overlay) {
        let on = self.ui.overlays.toggle(o);
        let name = match o {
            Overlay::Heat => "pheromone heat",
            Overlay::Best => "best path",
            Overlay::IterationBest => "iteration's best path",
            Overlay::Ants => "ants",
            Overlay::Candidates => "candidates",
        };
        self.ui
            .say(format!("{name} {}", if on { "shown" } else { "hidden" }));
    }

    fn cycle_baseline(&mut self) {
        let next = match self.ui.overlays.baseline {
            None => Some(Algo::ALL[0]),
            Some(a) => {
                let i = Algo::ALL.iter().position(|&b| b == a).unwrap_or(0);
                Algo::ALL.get(i + 1).copied()
            }
        };
        self.ui.overlays.baseline = next;
        match next.and_then(|a| self.baseline(a)) {
            Some(r) if r.found => self.ui.say(format!(
                "baseline {}: length {:.4}, {} turns",
                r.algo.name(),
                r.length,
                r.turns
            )),
            Some(r) => self
                .ui
                .say(format!("baseline {}: T is unreachable", r.algo.name())),
            None => self.ui.say("baseline path hidden"),
        }
    }

    /// Scrolls the help, as far as the current terminal size leaves rows hidden.
    fn scroll_help(&mut self, delta: i32) {
        let (w, h) = self.ui.size;
        let sections = self.keymap.help_rows();
        let max = super::layout::help_layout(ratatui::layout::Rect::new(0, 0, w, h), &sections)
            .max_scroll();
        if let Mode::Help { scroll, .. } = &mut self.ui.mode {
            *scroll = (*scroll as i32 + delta).clamp(0, max as i32) as u16;
        }
    }

    fn cancel(&mut self) {
        match &self.ui.mode {
            Mode::Picker { .. } => {
                self.close_popup();
                self.ui.say("closed, nothing chosen");
            }
            Mode::Prompt { .. } | Mode::Question { .. } => {
                self.close_popup();
                self.ui.say("cancelled");
            }
            Mode::Help { .. } | Mode::Verdict { .. } => self.close_popup(),
            Mode::Edit => self.toggle_edit(),
            Mode::Normal => {
                if let Some(j) = self.ui.jobs.iter().rev().find(|j| !j.cancelling) {
                    let (id, what) = (j.id, j.what);
                    self.cancel_job(id);
                    self.ui.say(format!("cancelling: {what}"));
                }
            }
        }
    }

    fn toggle_mouse(&mut self) {
        self.ui.mouse = !self.ui.mouse;
        self.effect(Effect::Terminal(TerminalEffect::MouseCapture(
            self.ui.mouse,
        )));
        let key = self.key(Command::MouseCapture);
        if self.ui.mouse {
            self.ui.say(format!(
                "mouse captured again: clicks and drags paint the map ({key} frees it)"
            ));
        } else {
            self.ui.say(format!(
                "mouse freed: select and copy text with it ({key} takes it back)"
            ));
        }
    }

    fn open_messages(&mut self) {
        let mut all = vec![self.ui.message.text.clone()];
        all.extend(self.ui.history.iter().map(|m| m.text.clone()));
        all.retain(|m| !m.is_empty());
        self.ui.mode = Mode::Picker {
            picker: super::mode::Picker {
                kind: super::mode::PickerKind::Messages(all),
                selected: 0,
            },
            back: self.ui.mode.base(),
        };
    }

    fn quit(&mut self) {
        if self.is_dirty() {
            self.ask(Question::Quit);
        } else {
            self.ui.quit = true;
        }
    }

    fn answer(&mut self, a: Answer) {
        let Mode::Question { question, .. } = &self.ui.mode else {
            return;
        };
        let question = question.clone();
        match (question, a) {
            (Question::Quit, Answer::Yes) => self.ui.quit = true,
            (Question::Quit, Answer::SaveFirst) => {
                self.close_popup();
                self.save_then(true);
            }
            (Question::Quit, Answer::No) => {
                self.close_popup();
                self.ui.say("not quitting");
            }
            (Question::ReloadMap(map), Answer::Yes) => {
                self.close_popup();
                self.replace_map(*map, "reloaded the map file");
            }
            (Question::ReloadMap(_), Answer::No) => {
                self.close_popup();
                self.ui
                    .say("kept the edited map (the file on disk differs)");
            }
            (Question::ReplaceMapFile(path), Answer::Yes) => {
                self.close_popup();
                self.save_map_to(path, true, false);
            }
            (Question::ReplacePresetFile(path), Answer::Yes) => {
                self.close_popup();
                self.save_preset_to_path(path, true);
            }
            (Question::ReplaceMapFile(p) | Question::ReplacePresetFile(p), Answer::No) => {
                self.close_popup();
                self.ui
                    .say(format!("not saved: {} kept as it was", p.display()));
            }
            (Question::DiscardEdits(new), Answer::Yes) => {
                self.close_popup();
                self.open_new_map(*new);
            }
            (Question::DiscardEdits(_), Answer::No) => {
                self.close_popup();
                self.ui.say("kept the edited map");
            }
            // An answer this question does not take: keep asking.
            (_, Answer::SaveFirst) => {}
        }
    }
}
