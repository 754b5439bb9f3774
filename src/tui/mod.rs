//! The workbench (SPEC 8): app state, actions and `update`, the event loop, and one file
//! per panel under `view/`.
//!
//! The shape follows ratatui's demo2 and gitui. [`App`] holds the domain (map, colony,
//! baselines) and the UI state ([`ui::Ui`], whose modal state is one [`mode::Mode`]).
//! A key becomes a [`action::Command`] through the one keymap ([`keymap`]); every change
//! goes through [`App::update`] with an [`Action`], which does no I/O and returns
//! [`effect::Effect`]s — saves, loads, background jobs ([`jobs`]), terminal actions — for
//! the loop ([`event`]) to run. A frame is a pure function of the app (`impl Widget for
//! &App`, see [`view`]) drawn in the rectangles of [`layout`], the same ones the mouse is
//! hit-tested against; the snapshot tests and `antlab render` rely on that. Nothing in
//! `colony` knows this module exists.
//!
//! Adding a key: a row in [`keymap::table::TABLE`] (scope, name, keys, command, help,
//! hint); a new [`action::Command`] variant and its arm in `App::command` if it does
//! something new. Adding a mode: a [`mode::Mode`] variant, its [`keymap::Scope`] (and
//! `Scope::layers`), a section of bindings, and its drawing in `view`. Adding a background
//! job: a [`jobs::JobResult`] variant, `App::spawn_job` where it starts, and its arm in
//! `App::job_finished`.

pub mod ab;
pub mod action;
pub mod app;
mod background;
mod commands;
pub mod edits;
pub mod effect;
pub mod event;
pub mod export;
mod export_run;
pub mod files;
pub mod guided;
pub mod jobs;
pub mod keymap;
pub mod layout;
mod lists;
pub mod mode;
mod mouse;
pub mod presets;
mod reset;
mod stepping;
pub mod svg;
mod tuning;
mod tuning_log;
pub mod ui;
pub mod verdict;
pub mod view;
mod viewport;

pub use action::Event;
pub use action::{Action, Command, Overlay, Speed};
pub use app::{App, AppError};
pub use edits::{bresenham, parse_size};
pub use event::WatchEvent;
pub use layout::{MIN_HEIGHT, MIN_WIDTH};

/// The bundled default map, compiled in so `antlab` works from any directory.
pub const DEFAULT_MAP: &str = crate::grid::problem::BUNDLED_MAP;
/// How the bundled map is named in titles and messages.
pub const DEFAULT_MAP_NAME: &str = crate::grid::problem::BUNDLED_NAME;
