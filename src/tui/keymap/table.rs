//! The default key bindings: the one table that key handling, the help, the status-line
//! hints and the key table of docs/workbench.md are derived from (see [`super::Keymap`]).
//! To add a key, add a row here (and a [`Command`] if it does something new).

use crate::colony::{Grain, Variant};
use crate::tui::command::{Answer, Command};
use crate::tui::overlay::Overlay;

use super::Scope;

/// A binding's place on the status line: `priority` 0 is kept longest when the line is
/// short; rows of one mode with the same `label` share one hint (`.mnN step`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Hint {
    pub priority: u8,
    pub label: &'static str,
}

/// One command and the keys that run it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Row {
    /// The name `keys.ron` uses, after the scope: `normal.run`.
    pub name: &'static str,
    /// Default keys, in [`super::Key::parse`]'s spelling.
    pub keys: &'static [&'static str],
    pub command: Command,
    /// What the help says; adjacent rows with the same text share a help line. Empty:
    /// not listed (the pty tests' panic key).
    pub help: &'static str,
    pub hint: Option<Hint>,
}

/// Rows shown together in the help under `title`, all acting in `scope`.
#[derive(Clone, Copy, Debug)]
pub struct Section {
    pub title: &'static str,
    pub scope: Scope,
    pub rows: &'static [Row],
    /// Lines of the help that are not keys (the mouse): (what, what it does).
    pub notes: &'static [(&'static str, &'static str)],
}

const fn row(
    name: &'static str,
    keys: &'static [&'static str],
    command: Command,
    help: &'static str,
) -> Row {
    Row {
        name,
        keys,
        command,
        help,
        hint: None,
    }
}

impl Row {
    const fn hint(self, priority: u8, label: &'static str) -> Row {
        Row {
            hint: Some(Hint { priority, label }),
            ..self
        }
    }
}

const VARIANTS: &str = "variants aco aco1 aco2 aco3 msaaco";

#[rustfmt::skip]
pub const TABLE: &[Section] = &[
    Section {
        title: "Running",
        scope: Scope::Normal,
        rows: &[
            row("run", &["space"], Command::ToggleRun, "run / pause").hint(1, "run"),
            row("step_move", &["."], Command::Step(Grain::Move), "one move of the current ant").hint(2, "step"),
            row("step_ant", &["m"], Command::Step(Grain::Ant), "one ant (walks to T or dies)").hint(2, "step"),
            row("step_iteration", &["n"], Command::Step(Grain::Iteration), "one iteration").hint(2, "step"),
            row("run_to_end", &["N"], Command::RunToEnd, "run to the end (stays responsive)").hint(2, "step"),
            row("back_move", &[","], Command::StepBack(Grain::Move), "one move / iteration back; go to k").hint(4, "back"),
            row("back_iteration", &["<"], Command::StepBack(Grain::Iteration), "one move / iteration back; go to k").hint(4, "back"),
            row("go_to_iteration", &["G"], Command::GoToIteration, "one move / iteration back; go to k").hint(4, "back"),
            row("restart", &["r"], Command::Restart, "restart: same seed / a new seed").hint(3, "restart"),
            row("restart_new_seed", &["R"], Command::RestartNewSeed, "restart: same seed / a new seed").hint(3, "restart"),
            row("faster", &["+", "="], Command::Faster, "faster / slower").hint(5, "speed"),
            row("slower", &["-"], Command::Slower, "faster / slower").hint(5, "speed"),
            row("variant_aco", &["1"], Command::Variant(Variant::Aco), VARIANTS).hint(4, "variant"),
            row("variant_aco1", &["2"], Command::Variant(Variant::Aco1), VARIANTS).hint(4, "variant"),
            row("variant_aco2", &["3"], Command::Variant(Variant::Aco2), VARIANTS).hint(4, "variant"),
            row("variant_aco3", &["4"], Command::Variant(Variant::Aco3), VARIANTS).hint(4, "variant"),
            row("variant_msaaco", &["5"], Command::Variant(Variant::MsAaco), VARIANTS).hint(4, "variant"),
        ],
        notes: &[],
    },
    Section {
        title: "Tuning",
        scope: Scope::Normal,
        rows: &[
            row("param_previous", &["up"], Command::SelectParam(-1), "choose a parameter").hint(2, "tune"),
            row("param_next", &["down"], Command::SelectParam(1), "choose a parameter").hint(2, "tune"),
            row("value_down", &["left"], Command::ChangeParam(-1), "change it (a switch restarts the run)").hint(2, "tune"),
            row("value_up", &["right"], Command::ChangeParam(1), "change it (a switch restarts the run)").hint(2, "tune"),
            row("type_value", &["enter"], Command::TypeParam, "type a value").hint(2, "tune"),
            row("reset_value", &["u"], Command::ResetParam, "reset it / every value to the preset").hint(2, "tune"),
            row("reset_all", &["U"], Command::ResetParams, "reset it / every value to the preset").hint(2, "tune"),
        ],
        notes: &[],
    },
    Section {
        title: "Reference A and live B",
        scope: Scope::Normal,
        rows: &[
            row("pin_reference", &["A"], Command::PinReference, "pin reference A (again: B→A) / drop A").hint(5, "pin A"),
            row("drop_reference", &["D"], Command::DropReference, "pin reference A (again: B→A) / drop A"),
            row("map_view", &["tab"], Command::CycleMapView, "map: B, A, or their best paths' diff").hint(6, "view"),
            row("verdict", &["V"], Command::Verdict, "verdict of A vs B / set N / landscape").hint(5, "verdict"),
            row("verdict_seeds", &["S"], Command::VerdictSeeds, "verdict of A vs B / set N / landscape"),
            row("landscape", &["F"], Command::Landscape, "verdict of A vs B / set N / landscape").hint(8, "landscape"),
        ],
        notes: &[],
    },
    Section {
        title: "In the landscape",
        scope: Scope::Landscape,
        rows: &[
            row("left", &["left"], Command::LandscapeMove(-1, 0), "move the cursor / next metric / close").hint(1, "move"),
            row("right", &["right"], Command::LandscapeMove(1, 0), "move the cursor / next metric / close").hint(1, "move"),
            row("up", &["up"], Command::LandscapeMove(0, 1), "move the cursor / next metric / close").hint(1, "move"),
            row("down", &["down"], Command::LandscapeMove(0, -1), "move the cursor / next metric / close").hint(1, "move"),
            row("metric", &["m", "tab"], Command::LandscapeMetric, "move the cursor / next metric / close").hint(2, "metric"),
            row("close", &["esc"], Command::Cancel, "move the cursor / next metric / close").hint(0, "close"),
            row("apply", &["enter"], Command::LandscapeApply, "set B / another 2nd param / N seeds").hint(0, "set B"),
            row("second", &["F"], Command::Landscape, "set B / another 2nd param / N seeds").hint(3, "other"),
            row("seeds", &["S"], Command::LandscapeSeeds, "set B / another 2nd param / N seeds").hint(4, "seeds"),
        ],
        notes: &[],
    },
    Section {
        title: "Scrolling the map",
        scope: Scope::Normal,
        rows: &[
            row("scroll_left", &["H"], Command::Scroll(0, -5), "scroll the map (also the wheel)"),
            row("scroll_down", &["J"], Command::Scroll(5, 0), "scroll the map (also the wheel)"),
            row("scroll_up", &["K"], Command::Scroll(-5, 0), "scroll the map (also the wheel)"),
            row("scroll_right", &["L"], Command::Scroll(0, 5), "scroll the map (also the wheel)"),
        ],
        notes: &[],
    },
    Section {
        title: "Editing (edit mode)",
        scope: Scope::Edit,
        rows: &[
            row("cursor_up", &["up", "k"], Command::MoveCursor(-1, 0), "move the cursor").hint(1, "move"),
            row("cursor_down", &["down", "j"], Command::MoveCursor(1, 0), "move the cursor").hint(1, "move"),
            row("cursor_left", &["left", "h"], Command::MoveCursor(0, -1), "move the cursor").hint(1, "move"),
            row("cursor_right", &["right", "l"], Command::MoveCursor(0, 1), "move the cursor").hint(1, "move"),
            row("cursor_up_10", &["K"], Command::MoveCursor(-10, 0), "move the cursor 10 cells"),
            row("cursor_down_10", &["J"], Command::MoveCursor(10, 0), "move the cursor 10 cells"),
            row("cursor_left_10", &["H"], Command::MoveCursor(0, -10), "move the cursor 10 cells"),
            row("cursor_right_10", &["L"], Command::MoveCursor(0, 10), "move the cursor 10 cells"),
            row("toggle_obstacle", &["x", "space"], Command::ToggleObstacle, "toggle an obstacle").hint(2, "wall"),
            row("put_start", &["s"], Command::PutStart, "put S / T on the cursor").hint(3, "put S/T"),
            row("put_target", &["t"], Command::PutTarget, "put S / T on the cursor").hint(3, "put S/T"),
            row("undo", &["u"], Command::Undo, "undo / clear every obstacle").hint(3, "undo"),
            row("clear", &["C"], Command::ClearMap, "undo / clear every obstacle").hint(6, "clear"),
            row("eraser", &["E"], Command::ToggleEraser, "mouse tool: paint or erase"),
            row("new_map", &["n"], Command::NewMap, "new empty map (asks ROWSxCOLS)").hint(5, "new"),
            row("random_map", &["g"], Command::RandomMap, "random obstacles (asks the density)").hint(5, "random"),
            row("done", &["enter"], Command::ToggleEdit, "leave edit mode").hint(1, "done"),
        ],
        notes: &[("mouse", "drag paints; right button, shift erase")],
    },
    Section {
        title: "Overlays and view",
        scope: Scope::Screen,
        rows: &[
            row("heat", &["p"], Command::Toggle(Overlay::Heat), "pheromone heat").hint(6, "layers"),
            row("best", &["b"], Command::Toggle(Overlay::Best), "best path so far").hint(6, "layers"),
            row("iteration_best", &["i"], Command::Toggle(Overlay::IterationBest), "the last iteration's best path").hint(6, "layers"),
            row("ants", &["a"], Command::Toggle(Overlay::Ants), "ants: walking, dead, the moving one").hint(6, "layers"),
            row("candidates", &["c"], Command::Toggle(Overlay::Candidates), "the moving ant's candidates, chance %").hint(6, "layers"),
            row("baseline", &["o"], Command::CycleBaseline, "cycle a baseline path (A*, JPS, …)").hint(6, "layers"),
            row("inspect", &["I"], Command::Inspect, "inspect the moving ant's cell / close").hint(8, "inspect"),
            row("zoom", &["z"], Command::Zoom, "zoom: 2 or 1 characters per cell"),
            row("go_to_start", &["["], Command::CentreOn(true), "centre the map on S / on T"),
            row("go_to_target", &["]"], Command::CentreOn(false), "centre the map on S / on T"),
            row("page_up", &["pgup"], Command::Scroll(-10, 0), "scroll the map by a page"),
            row("page_down", &["pgdn"], Command::Scroll(10, 0), "scroll the map by a page"),
        ],
        notes: &[],
    },
    Section {
        title: "Files",
        scope: Scope::Screen,
        rows: &[
            row("save_map", &["w"], Command::SaveMap, "save the map (atomic)").hint(7, "save"),
            row("save_map_as", &["W"], Command::SaveMapAs, "save as (asks before replacing a file)"),
            row("open_map", &["M"], Command::OpenMaps, "open a map: maps/, its folder, .scen").hint(8, "map"),
            row("save_preset", &["P"], Command::SavePreset, "save parameters, seed and tuning log"),
            row("open_preset", &["O"], Command::OpenPresets, "load a preset: shipped, presets/*.ron").hint(8, "preset"),
            row("export", &["X"], Command::Export, "export frame, SVG, CSV, JSON, log").hint(8, "export"),
        ],
        notes: &[],
    },
    Section {
        title: "Always",
        scope: Scope::Screen,
        rows: &[
            row("edit", &["e"], Command::ToggleEdit, "enter / leave edit mode").hint(1, "edit"),
            row("live_edits", &["d"], Command::ToggleLiveEdits, "live map edits (keep τ, no restart)").hint(8, "live"),
            row("help", &["?", "f1"], Command::Help, "this help").hint(0, "help"),
            row("palette", &[":"], Command::Palette, "find an action by name, Enter runs it"),
            row("messages", &["v"], Command::Messages, "every message so far, in full").hint(9, "messages"),
            row("tuning_log", &["T"], Command::TuningLog, "tuning log: each change, where applied").hint(9, "log"),
            row("mouse", &["Y"], Command::MouseCapture, "free the mouse to select and copy text").hint(9, "mouse"),
            row("cancel", &["esc"], Command::Cancel, "leave edit mode; cancel a running job"),
            row("quit", &["q"], Command::Quit, "quit (asks if there are unsaved edits)").hint(0, "quit"),
            row("test_panic", &["!"], Command::TestPanic, ""),
        ],
        notes: &[],
    },
    Section {
        title: "Anywhere",
        scope: Scope::Global,
        rows: &[
            row("force_quit", &["ctrl-c"], Command::ForceQuit, "quit now, unsaved edits or not"),
            row("suspend", &["ctrl-z"], Command::Suspend, "suspend (the shell's fg resumes)"),
            row("redraw", &["ctrl-l"], Command::Redraw, "redraw the screen"),
        ],
        notes: &[],
    },
    Section {
        title: "In this help",
        scope: Scope::Help,
        rows: &[
            row("up", &["up", "k"], Command::HelpScroll(-1), "scroll when it does not fit").hint(1, "scroll"),
            row("down", &["down", "j"], Command::HelpScroll(1), "scroll when it does not fit").hint(1, "scroll"),
            row("page_up", &["pgup"], Command::HelpScroll(-10), "scroll when it does not fit").hint(1, "scroll"),
            row("page_down", &["pgdn"], Command::HelpScroll(10), "scroll when it does not fit").hint(1, "scroll"),
            row("close", &["esc", "?", "enter"], Command::CloseHelp, "close (so does any other key)").hint(0, "close"),
            row("quit", &["q"], Command::Quit, "quit").hint(0, "quit"),
        ],
        notes: &[],
    },
    Section {
        title: "In a list (presets, maps, messages)",
        scope: Scope::Picker,
        rows: &[
            row("up", &["up"], Command::PickerMove(-1), "choose a row").hint(1, "choose"),
            row("down", &["down"], Command::PickerMove(1), "choose a row").hint(1, "choose"),
            row("page_up", &["pgup"], Command::PickerPage(-1), "by a page, to the first or the last"),
            row("page_down", &["pgdn"], Command::PickerPage(1), "by a page, to the first or the last"),
            row("first", &["home"], Command::PickerMove(i32::MIN), "by a page, to the first or the last"),
            row("last", &["end"], Command::PickerMove(i32::MAX), "by a page, to the first or the last"),
            row("choose", &["enter"], Command::PickerChoose, "open the chosen row").hint(0, "open"),
            row("close", &["esc"], Command::Cancel, "close, choosing nothing").hint(0, "close"),
            row("filter_delete", &["backspace"], Command::PickerBackspace, "typing filters (>N <N: by length)"),
            row("export", &["X"], Command::Export, "close it and export (the log too)").hint(2, "export"),
        ],
        notes: &[],
    },
    Section {
        title: "Typing a value or a path",
        scope: Scope::Prompt,
        rows: &[
            row("apply", &["enter"], Command::PromptSubmit, "apply").hint(0, "apply"),
            row("cancel", &["esc"], Command::Cancel, "cancel").hint(0, "cancel"),
            row("backspace", &["backspace"], Command::PromptBackspace, "delete a character / clear the line").hint(1, "delete"),
            row("clear", &["ctrl-u"], Command::PromptClear, "delete a character / clear the line").hint(2, "clear"),
        ],
        notes: &[],
    },
    // The palette's own keys are not in the help (which must fit 160×50 at once): the
    // screen's `:` line names them, and the palette's status line shows them.
    Section {
        title: "The palette (:)",
        scope: Scope::Palette,
        rows: &[
            row("up", &["up"], Command::PaletteMove(-1), "").hint(1, "choose"),
            row("down", &["down"], Command::PaletteMove(1), "").hint(1, "choose"),
            row("page_up", &["pgup"], Command::PaletteMove(-10), ""),
            row("page_down", &["pgdn"], Command::PaletteMove(10), ""),
            row("run", &["enter"], Command::PaletteRun, "").hint(0, "run"),
            row("backspace", &["backspace"], Command::PaletteBackspace, "").hint(2, "delete"),
            row("close", &["esc"], Command::Cancel, "").hint(0, "close"),
        ],
        notes: &[],
    },
    Section {
        title: "In the verdict",
        scope: Scope::Verdict,
        rows: &[
            row("close", &["esc", "enter", "V"], Command::CloseVerdict, "close (so does any other key)").hint(0, "close"),
            row("seeds", &["S"], Command::VerdictSeeds, "set N, the seeds of the next verdict").hint(1, "seeds"),
        ],
        notes: &[],
    },
    Section {
        title: "Answering a question",
        scope: Scope::Question,
        rows: &[
            row("yes", &["y"], Command::Answer(Answer::Yes), "yes"),
            row("no", &["n"], Command::Answer(Answer::No), "no"),
            row("save_first", &["w"], Command::Answer(Answer::SaveFirst), "save the map first, then quit"),
            row("native_text", &["t"], Command::Answer(Answer::NativeText), "save as native text (keeps S and T)"),
            row("scen_line", &["s"], Command::Answer(Answer::ScenLine), "save the .map, S and T in its .scen"),
            row("cancel", &["esc"], Command::Cancel, "no, and close the question").hint(0, "cancel"),
        ],
        notes: &[],
    },
];
