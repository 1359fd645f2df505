//! A lesson open at one step, one screen in one folder: the step's text, values, parameters,
//! wireframe and exercise with its answer box; what its actions do (`update`) and how it is
//! drawn (`view`).

pub mod update;
pub mod view;
