//! The help window, one overlay in one folder: how it is drawn (`view`).

pub mod view;
