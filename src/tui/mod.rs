//! The workbench (SPEC 8): app state, actions and `update`, the event loop, and one file
//! per panel under `view/`.
//!
//! The shape follows ratatui's demo2 and gitui: [`App`] holds the domain (map, colony,
//! baselines) and the UI state ([`ui::Ui`]); every change goes through
//! [`App::update`] with an [`Action`]; a frame is a pure function of the app
//! (`impl Widget for &App`, see [`view`]), which is what the snapshot tests and
//! `antlab render` rely on. Nothing in `colony` knows this module exists.

pub mod action;
pub mod app;
mod editing;
pub mod event;
pub mod export;
pub mod keys;
pub mod presets;
mod stepping;
pub mod svg;
mod tuning;
pub mod ui;
pub mod view;

pub use action::{Action, Overlay, Speed};
pub use app::{App, AppError};
pub use editing::{bresenham, parse_size};
pub use event::{Event, WatchEvent};

/// The bundled default map, compiled in so `antlab` works from any directory.
pub const DEFAULT_MAP: &str = crate::grid::problem::BUNDLED_MAP;
/// How the bundled map is named in titles and messages.
pub const DEFAULT_MAP_NAME: &str = crate::grid::problem::BUNDLED_NAME;
