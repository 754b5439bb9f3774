//! antlab: a terminal workbench for tuning ant-colony path planners (MsAACO) on grid maps.
//!
//! The module tree mirrors the architecture: `grid` is the world, `search` the classical
//! baselines, `colony` the MsAACO engine (pure, steppable, no I/O), `preset` the RON
//! presets and file watching, `experiment` many runs at once, `figure` the SVG figures, `tui` the workbench.
//! Arrows point one way: `colony` and `search` use only `grid`.

pub mod colony;
pub mod config_dir;
pub mod experiment;
pub mod figure;
pub mod fsio;
pub mod grid;
pub mod limits;
pub mod preset;
pub mod search;
pub mod snap;
pub mod tui;
pub mod tuning_log;
