//! The tutor's screens: status bar, panels, windows and notices.

crate::text::catalogue! {
    /// The status bar's mode where letters are commands (n next step, t hint).
    MODE_COMMANDS = "COMMANDS" / "명령";
    /// The status bar's mode where letters are typed into the answer.
    MODE_TYPING = "TYPING" / "입력";
}
