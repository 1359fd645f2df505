//! gimbal: a terminal tutor for 3D transformations and quaternions.
//!
//! Layers, each depending only on those above it in this list: `math` → `expr` → `check`
//! → `lesson` → `tui`, plus `progress`; `serve` (the SSH lab server) is an adapter of
//! `tui`'s session, as `cli` is of everything; under them all `files` (reading a file
//! safely) and `printable` (what a terminal may be sent).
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
