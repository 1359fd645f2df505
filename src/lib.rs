//! gimbal: a terminal tutor for 3D transformations and quaternions.
//!
//! Layers, each depending only on those before it in this list (the test in `layers`
//! holds it): `files` (reading a file safely) and `printable` (what a terminal may be
//! sent); `text` (the catalogues); `math` → `expr` → `check` → `lesson` (the format, its
//! checks, and the lesson runtime: `Course`, live values, models) → `progress`; `lab` (the
//! lab's live state, plain data); `class` (reports over progress files) and `session` (one
//! screen on any terminal: decoder, backends, capabilities, the host, the local terminal
//! and `replay`); `tui` (the screens: the tutor and the instructor's dashboard); `serve`
//! (the SSH lab server, a third adapter of the session host) and `cli` (wiring).
// `!(x > limit)` is deliberate throughout: it is also true for NaN (TOML can spell `nan`),
// so a NaN input is rejected as invalid instead of slipping through a comparison.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod check;
pub mod class;
pub mod cli;
pub mod expr;
pub mod files;
pub mod lab;
#[cfg(test)]
mod layers;
pub mod lesson;
pub mod math;
pub mod printable;
pub mod progress;
pub mod serve;
pub mod session;
pub mod text;
pub mod tui;
