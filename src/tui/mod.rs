//! The screens the session layer hosts: the tutor (app state, actions, the pure `update`,
//! views, widgets; a [`crate::session::Screen`] in `driver`) and the instructor's
//! dashboard (`desk`). It computes no mathematics itself: it asks `expr`, `check` and
//! `lesson`, and shows what they computed.

pub mod action;
pub mod answer;
pub mod app;
pub mod ascii;
pub mod assemble;
pub mod binding;
pub mod context;
pub mod desk;
pub mod driver;
pub mod editor;
pub mod explorer;
pub mod formula;
pub mod help;
pub mod history;
pub mod keys;
pub mod lesson;
pub mod map;
pub mod matrix_view;
pub mod memory;
pub mod open;
pub mod prereqs;
pub mod reach;
pub mod resume;
pub mod scratch;
pub mod stage;
pub mod symbolic;
pub mod update;
pub mod view;
pub mod wireframe;
