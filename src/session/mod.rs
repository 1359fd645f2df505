//! The session layer: one screen on a terminal over any writer, independent of any
//! terminal device. It holds the byte decoder (what a terminal sends, as key events), the
//! backends (the bytes ratatui's diff becomes), the terminal's capabilities, the host that
//! drives a [`Screen`], and the host's two local adapters: the process's own terminal
//! (`runtime`: raw mode, signals, the panic hook) and the headless `replay` of a key script.
//! The SSH server (`serve`) is a third adapter of the same host. It knows no screen: the
//! tutor and the instructor's dashboard (in `tui`) are screens it hosts.

pub mod backend;
pub mod caps;
pub mod decode;
pub mod host;
pub mod keysyntax;
pub mod replay;
pub mod runtime;

use std::path::PathBuf;
use std::time::Duration;

use ratatui::Frame;

use crate::text::Lang;
use keysyntax::Input;

/// What a [`host::Session`] hosts: a screen fed decoded input, drawn into a frame, woken by
/// its own clock, and saved when the session ends.
pub trait Screen {
    /// Whether the terminal should send a paste as one event (bracketed paste).
    const PASTE: bool;

    /// One input (a key, a paste, a resize, a tick, an opening by id); true when the
    /// screen should be drawn again, an error when an opening by id names nothing.
    fn input(&mut self, input: Input) -> Result<bool, String>;

    /// Draws the screen into `frame`.
    fn draw(&self, frame: &mut Frame);

    /// How long one frame of its clock lasts while the clock runs (the explorer playing);
    /// `None` while nothing moves by itself.
    fn clock(&self) -> Option<Duration>;

    /// Whether it has ended (the user quit).
    fn ended(&self) -> bool;

    /// Whether every cell should be written anew on a cleared terminal (Ctrl-L); asking
    /// takes the request.
    fn take_redraw(&mut self) -> bool;

    /// Shows `text` until the next key (a warning when `warning`): what an adapter has to
    /// say (an idle timeout coming).
    fn notify(&mut self, text: String, warning: bool);

    /// The language it speaks now.
    fn lang(&self) -> Lang;

    /// The last save, when the session ends: with the file locked, the journal the work
    /// went into.
    fn save(&mut self) -> Option<PathBuf>;

    /// Whether everything it holds is saved.
    fn is_saved(&self) -> bool;
}
