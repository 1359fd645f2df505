//! The interpolation explorer: LERP, SLERP and SQUAD animated side by side over a chain of
//! keys, with the path of a marked point for each, a plot of angular speed (and LERP's |q|)
//! against s, and the current method's formula with its values put in. The numbers all
//! come from the math layer (`interp_path`, `interp_sample`); these modules only show them.
//!
//! One screen in one folder, the free explorer opened from the map: its state (`free`, over
//! the explorer's own in `state`), its keys (`keys`), what its actions do (`update`) and how
//! it is drawn (`view`). The explorer's panel (`panel`: `scene` and `chart`) and its numbers
//! (`readout`) are drawn by a lesson step with an explorer too.

pub mod chart;
pub mod clock;
pub mod free;
pub mod from_step;
pub mod keys;
pub mod panel;
pub mod readout;
pub mod scene;
pub mod state;
pub mod style;
pub mod tracks;
pub mod update;
pub mod view;

pub use state::Explorer;
