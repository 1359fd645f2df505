//! The terminal UI: app state, actions, the pure `update`, views, the session (the app
//! on a terminal over any writer) and its adapters: the local terminal and the headless
//! replay. It computes no mathematics itself: it asks `expr`, `check`
//! and `lesson`, and shows what they computed.

pub mod action;
pub mod answer;
pub mod app;
pub mod ascii;
pub mod assemble;
pub mod caps;
pub mod course;
pub mod decode;
pub mod driver;
pub mod editor;
pub mod explorer;
pub mod formula;
pub mod gap_fill;
pub mod given_size;
pub mod history;
pub mod keys;
pub mod keysyntax;
pub mod live;
pub mod matrix_view;
pub mod memory;
pub mod open;
pub mod prereqs;
pub mod reach;
pub mod replay;
pub mod resume;
pub mod runtime;
pub mod session;
pub mod short_codes;
pub mod symbolic;
pub mod update;
pub mod view;
pub mod wireframe;
