//! Property tests of the core math library (`gimbal::math`): identities of the lecture's
//! formulas, and agreement with glam and nalgebra as independent oracles.
//!
//! Every property runs at least 1000 cases and asks for agreement to 1e-12, scaled by the
//! magnitude of the values compared (see `support`). Where an input is filtered out, the
//! strategy or the property says what and why.

#[path = "math_properties/support.rs"]
mod support;

#[path = "math_properties/strategies.rs"]
mod strategies;

#[path = "math_properties/axis_rotations.rs"]
mod axis_rotations;

#[path = "math_properties/arbitrary_axis.rs"]
mod arbitrary_axis;

#[path = "math_properties/hamilton.rs"]
mod hamilton;

#[path = "math_properties/exp_log.rs"]
mod exp_log;

#[path = "math_properties/quat_matrix.rs"]
mod quat_matrix;

#[path = "math_properties/euler.rs"]
mod euler;

#[path = "math_properties/interpolation.rs"]
mod interpolation;

#[path = "math_properties/interp_path.rs"]
mod interp_path;

#[path = "math_properties/degenerate.rs"]
mod degenerate;
