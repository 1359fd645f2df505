//! The commands a client may run instead of the tutor, both read only (no file is locked
//! or changed): `ssh HOST progress` prints the signed-in student's own `gimbal list`, and
//! `ssh HOST class`, for a roster entry marked `instructor = true`, prints the class
//! report of `gimbal class` over every student's progress, as CSV.

use super::shared::Shared;
use crate::class::list::summary_lines;
use crate::class::{add_absent, csv, gather, report};
use crate::printable;
use crate::progress::{LessonOutline, read, summarize};

/// The student's own progress.
pub const PROGRESS: &str = "progress";

/// The instructor's class report.
pub const CLASS: &str = "class";

/// What any other command gets (and `class` from a student).
pub const ONLY: &str = "gimbal: this server runs the tutor (ssh -t HOST) and `progress` \
                        (your progress); `class` is for instructors; nothing else.";

/// The text of `progress` for student `id`. Blocking (it reads the file).
pub fn progress(shared: &Shared, id: &str) -> String {
    let path = shared.data.progress(id);
    let progress = match read(&path) {
        Ok(p) => p,
        Err(e) => return format!("gimbal: your progress cannot be read: {e}\n"),
    };
    let outlines: Vec<_> = shared
        .courses
        .iter()
        .map(|c| LessonOutline::of(&c.lesson, "en"))
        .collect();
    let summary = summarize(&progress, &outlines);
    let mut text = format!("progress of {id} on the lab server\n");
    for line in summary_lines(&summary) {
        text.push_str(&printable::line(&line));
        text.push('\n');
    }
    text
}

/// The text of `class`: the class report as CSV, one row per student of the roster (or
/// with a progress file) and lesson, a roster's student without one `never_connected`;
/// escaped as the local `gimbal class` prints it. Blocking.
pub fn class(shared: &Shared) -> String {
    let outlines: Vec<_> = shared
        .courses
        .iter()
        .map(|c| LessonOutline::of(&c.lesson, "en"))
        .collect();
    // Before any student has saved, the folder does not exist: no files, not a phantom
    // student named after it.
    let dir = shared.data.progress_dir();
    let files = if dir.is_dir() {
        gather(&[dir])
    } else {
        Vec::new()
    };
    let mut r = report(&files, &outlines, None);
    let lessons: Vec<&str> = outlines.iter().map(|o| o.id).collect();
    add_absent(&mut r, &shared.roster().class_list(), &lessons);
    match csv(&r) {
        Ok(text) => printable::lines(&text).into_owned(),
        Err(e) => format!("gimbal: the class report cannot be written: {e}\n"),
    }
}
