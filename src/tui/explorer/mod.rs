//! The interpolation explorer: LERP, SLERP and SQUAD animated side by side over a chain of
//! keys, with the path of a marked point for each, a plot of angular speed (and LERP's |q|)
//! against s, and the current method's formula with its values put in. The numbers all
//! come from the math layer (`interp_path`, `interp_sample`); these modules only show them.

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
