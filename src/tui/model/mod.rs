//! The workbench's components: each owns its state and the changes of it, and none knows
//! the [`crate::tui::App`] that holds them. [`crate::tui::App::update`] routes an action
//! to the component it concerns (handing it a [`crate::tui::ctx::Ctx`] for its messages,
//! pop-ups, effects and jobs) and carries what one component's change means for another
//! (an edited map rebuilds the colonies and plans the baselines again).
//!
//! - [`workspace`]: the map being edited, S and T, its file, undo.
//! - [`baselines`]: the baselines of the map, planned in the background, and the
//!   generation of the problem by which late results are told apart.
//! - [`bench`]: the live colony B, stepped within the frame budget, with what runs and is
//!   recorded beside it: the [`reference`] A (and the [`verdict`] of B against it) and the
//!   tuning [`log`].
//! - [`preset`]: the preset loaded, saved and picked.
//! - [`rebuild`]: the colonies made again on an edited map (anew, or a live edit), in
//!   the background on a large map.
//! - [`guided`]: the guided optimum of the map and setting in force.
//! - [`landscape_view`]: the selected parameter × a second one over N seeds per cell
//!   ([`landscape`]), in the background, and the cell Enter makes B.
//! - [`inspector`]: what the inspector shows of a cell or an iteration, read from the colony.
//! - [`travel`]: going back in the run under way (and forward again), a replay from its
//!   start ([`timeline`]) in the background.
//!
//! The interface's own state (the mode and its pop-ups, the overlays, the view, the
//! messages) is [`crate::tui::ui::Ui`]; drawing reads all of them through
//! [`crate::tui::view::Scene`].

pub mod alone;
pub mod baselines;
pub mod bench;
pub mod guided;
pub mod inspector;
pub mod landscape;
pub mod landscape_view;
pub mod log;
pub mod preset;
pub mod rebuild;
pub mod reference;
pub mod timeline;
pub mod travel;
pub mod verdict;
pub mod workspace;
