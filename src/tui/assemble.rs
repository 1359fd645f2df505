//! Putting an app together: the lessons, the progress file, the drawing settings.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::app::{App, Config};
use super::formula::Glyphs;
use super::wireframe::Mode;
use crate::lesson::course::{Course, load};
use crate::lesson::exercise::SCRIPT_STUDENT;
use crate::progress::{Store, now};
use crate::session::caps::Caps;
use crate::session::host::clamp_fps;

/// The configuration for drawing with `caps`, stamping events with the system clock,
/// animating at `fps` frames per second.
pub fn config(caps: &Caps, fps: u32) -> Config {
    Config {
        glyphs: glyphs(caps),
        wireframe: if caps.unicode {
            Mode::Braille
        } else {
            Mode::Ascii
        },
        colors: caps.colors,
        lang: caps.lang.clone(),
        clock: now,
        fps: clamp_fps(fps),
        background: caps.background,
        student: SCRIPT_STUDENT.to_string(),
        secret: Vec::new(),
        require_prereqs: false,
    }
}

/// The glyphs for text with `caps`: Unicode, or ASCII only.
pub fn glyphs(caps: &Caps) -> Glyphs {
    if caps.unicode {
        Glyphs::Unicode
    } else {
        Glyphs::Ascii
    }
}

/// The app over the lessons in `lessons` (the shipped ones when `None`) and the
/// progress kept at `progress`, for `student` (the one asked for, else `config.student`).
/// A file names its student once; after that its id wins, and asking for another one is
/// refused. Fails when the progress file cannot be used.
pub fn open(
    lessons: Option<&Path>,
    progress: PathBuf,
    config: Config,
    student: Option<&str>,
) -> Result<App, String> {
    let (courses, errors) = load(lessons);
    open_with(courses.into(), errors, progress, config, student)
}

/// As [`open`], over lessons already loaded (a server loads them once for every session)
/// and the messages of the files that could not be.
pub fn open_with(
    courses: Arc<[Course]>,
    errors: Vec<String>,
    progress: PathBuf,
    mut config: Config,
    student: Option<&str>,
) -> Result<App, String> {
    let (mut store, warning) = Store::open(progress).map_err(|e| e.to_string())?;
    match (store.progress().student.clone(), student) {
        (Some(owner), Some(asked)) if owner != asked => {
            let path = store.path().display().to_string();
            let lang = crate::text::Lang::of(&config.lang);
            return Err(crate::text::notice::OTHER_STUDENT.fill(
                lang,
                &[("path", &path), ("owner", &owner), ("asked", &asked)],
            ));
        }
        (Some(owner), _) => config.student = owner,
        (None, asked) => {
            if let Some(asked) = asked {
                config.student = asked.to_string();
            }
            store.set_student(&config.student);
        }
    }
    Ok(App::new(courses, errors, store, warning, config))
}
