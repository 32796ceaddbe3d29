//! The interactive editor (`hullfit [FILE]` on a terminal): keyboard-driven offset entry
//! with live fits, for engineers over SSH.
//!
//! The code follows the model/update/view split of the ratatui examples: [`app`] holds the
//! state and the pure [`app::update`], [`view`] draws it, [`keymap`] maps keys to actions.

pub mod app;
pub mod files;
pub mod keymap;
pub mod plot;
pub mod theme;
pub mod view;

pub use app::{App, Effect, Msg, update};
pub use keymap::{Action, Key, Keymap, KeymapError};
pub use theme::{Look, PlotMarker};
pub use view::view;
