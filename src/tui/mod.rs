//! The workbench (SPEC 8): components that own its state, an app that routes actions to
//! them, the event loop, and one file per panel under `view/`.
//!
//! The shape follows ratatui's demo2 and gitui. The state belongs to components
//! ([`model`]: the map being edited, the baselines, the bench with the live colony, its
//! reference and the tuning log, the preset, the guided optimum), none of which knows the
//! [`App`]; the interface's own state is [`ui::Ui`], whose modal state is one
//! [`mode::Mode`]. A key becomes a [`command::Command`] through the one keymap
//! ([`keymap`]); every change goes through [`App::update`] with an [`Action`]: it routes
//! the action to one component (with a [`ctx::Ctx`] for its messages, pop-ups, effects and
//! jobs), does no I/O, and returns [`effect::Effect`]s — saves, loads, background jobs
//! ([`jobs`]), terminal actions, exports — for the loop ([`event`]) to run. A frame is a
//! pure function of a [`view::Scene`] (the components borrowed read-only) drawn in the
//! rectangles of [`layout`], the same ones the mouse is hit-tested against; the snapshot
//! tests and `antlab render` rely on that. Nothing in `colony` knows this module exists.
//!
//! Adding a key: a row in [`keymap::table::TABLE`] (scope, name, keys, command, help,
//! hint); a new [`command::Command`] variant and its arm in `App::command` (routing it to
//! the component that does it) if it does something new. Adding a mode: a [`mode::Mode`]
//! variant, its [`keymap::Scope`] (and `Scope::layers`), a section of bindings, and its
//! drawing in `view`. Adding a background job: a [`jobs::JobResult`] variant, a
//! `Ctx::spawn` in the component that starts it, and its arm in `App::job_finished`.
//! Adding a component: a file under `model/` that owns its state and takes a `Ctx`, a
//! field of [`App`] (and of [`view::Scene`] if panels draw it).

pub mod action;
pub mod app;
pub mod command;
pub mod ctx;
pub mod effect;
pub mod event;
pub mod export;
pub mod jobs;
pub mod keymap;
pub mod layout;
pub mod mode;
pub mod model;
mod mouse;
pub mod overlay;
pub mod svg;
pub mod theme;
pub mod ui;
pub mod view;
mod viewport;

/// The A/B state's types by their earlier name (`tui::ab::MapView`).
pub use model::reference as ab;

pub use action::Event;
pub use action::{Action, Command, Overlay, Speed};
pub use app::{App, AppError};
pub use event::WatchEvent;
pub use layout::{MIN_HEIGHT, MIN_WIDTH};
pub use model::workspace::{bresenham, parse_size};

/// The bundled default map, compiled in so `antlab` works from any directory.
pub const DEFAULT_MAP: &str = crate::grid::problem::BUNDLED_MAP;
/// How the bundled map is named in titles and messages.
pub const DEFAULT_MAP_NAME: &str = crate::grid::problem::BUNDLED_NAME;
