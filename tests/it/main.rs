//! The integration tests, in one binary (as helix keeps them): with a binary per file
//! (56 of them), most of a clean CI run was linking the same library into each. Each
//! folder is a module named by what it tests; `common` is the set-up they share.
//!
//! A new test goes into the folder of what it tests, as a file of its own
//! (`tests/it/GROUP/NAME.rs`, declared in that folder's `mod.rs`), never as a new
//! `tests/NAME.rs`: only a test that needs a process of its own (a panic hook,
//! process-global state, environment variables, signals to itself) gets its own binary,
//! and says why in its header (as `tests/serve_panic.rs`). Tests run on parallel threads
//! of this one process: a test takes its ports from the system (port 0), its files in a
//! temporary directory, and never changes the current directory or the environment
//! (children get theirs through `Command`).

mod common;

mod check;
mod cli;
mod expr;
mod lessons;
mod math;
mod progress;
mod screens;
mod serve;
mod tui;
