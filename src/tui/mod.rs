//! The screens the session layer hosts: the tutor (app state, actions, the pure `update`,
//! views, widgets; a [`crate::session::Screen`] in `driver`) and the instructor's
//! dashboard (`desk`). It computes no mathematics itself: it asks `expr`, `check` and
//! `lesson`, and shows what they computed.
//!
//! Each sheet and window of the tutor is a component in one folder — its state, its key
//! tables (`keys`), what its actions do (`update`) and how it is drawn (`view`): `map`,
//! `lesson`, `explorer`, `help`, `scratch`. `app`, `update`, `view` and `keys` put them
//! together; `view/` and `update/common` are what they share.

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
