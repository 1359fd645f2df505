//! What every screen's `update` uses: the status line set, a selection moved.

use crate::text::Msg;
use crate::tui::app::{App, Notice};

/// Sets the status line.
pub fn tell(app: &mut App, text: impl Into<String>) {
    app.notice = Some(Notice {
        text: text.into(),
        warning: false,
    });
}

/// Sets the status line to `msg` in the student's language.
pub fn say(app: &mut App, msg: Msg) {
    let text = msg.get(app.lang());
    tell(app, text);
}

/// Sets the status line to a problem.
pub fn warn(app: &mut App, text: impl Into<String>) {
    app.notice = Some(Notice {
        text: text.into(),
        warning: true,
    });
}

/// `index + by`, kept in `0..len` (0 when empty).
pub fn moved(index: usize, by: i32, len: usize) -> usize {
    let target = index as i64 + i64::from(by);
    target.clamp(0, len.saturating_sub(1) as i64) as usize
}
