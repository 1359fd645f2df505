//! A lesson file's text, as the loader read it and the checks name it in messages.

/// A lesson file's text and the name messages use for it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Source {
    pub path: String,
    pub text: String,
}
