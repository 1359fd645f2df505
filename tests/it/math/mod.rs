//! Property tests of the core math library (`gimbal::math`): identities of the lecture's
//! formulas, and agreement with glam and nalgebra as independent oracles.
//!
//! Every property runs at least 1000 cases and asks for agreement to 1e-12, scaled by the
//! magnitude of the values compared (see `support`). Where an input is filtered out, the
//! strategy or the property says what and why.

mod support;

mod strategies;

mod axis_rotations;

mod arbitrary_axis;

mod hamilton;

mod exp_log;

mod quat_matrix;

mod euler;

mod interpolation;

mod interp_path;

mod degenerate;
