//! The one command a client may run instead of the tutor: `ssh HOST progress` prints the
//! signed-in student's own `gimbal list` (read only: the file is not locked or changed).

use super::shared::Shared;
use crate::printable;
use crate::progress::{read, summarize, summary_lines};

/// The command's name.
pub const PROGRESS: &str = "progress";

/// What any other command gets.
pub const ONLY: &str = "gimbal: this server runs the tutor (ssh -t HOST) and one command, \
                        `progress` (your progress); nothing else.";

/// What `progress` says to a key that is not enrolled yet.
pub const NOT_ENROLLED: &str =
    "gimbal: this key is not enrolled yet: connect with ssh -t HOST and enrol first.";

/// The text of `progress` for student `id`. Blocking (it reads the file).
pub fn progress(shared: &Shared, id: &str) -> String {
    let path = shared.data.progress(id);
    let progress = match read(&path) {
        Ok(p) => p,
        Err(e) => return format!("gimbal: your progress cannot be read: {e}\n"),
    };
    let outlines: Vec<_> = shared.courses.iter().map(|c| c.outline("en")).collect();
    let summary = summarize(&progress, &outlines);
    let mut text = format!("progress of {id} on the lab server\n");
    for line in summary_lines(&summary) {
        text.push_str(&printable::line(&line));
        text.push('\n');
    }
    text
}
