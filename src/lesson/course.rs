//! The lessons the tutor offers: each parsed lesson with its defs expanded once.

use std::path::Path;

use crate::lesson::context::Defs;
use crate::lesson::load::{embedded, from_paths, parse};
use crate::lesson::{Lesson, Loaded};

/// One lesson as the tutor uses it.
#[derive(Debug, Clone)]
pub struct Course {
    /// The lesson as loaded.
    pub lesson: Lesson,
    /// Its defs, expanded; the message when they cannot be (a cycle, a parse error).
    pub defs: Result<Defs, String>,
}

impl Course {
    /// A loaded lesson, its defs expanded.
    pub fn new(loaded: Loaded) -> Self {
        let mut lesson = loaded.lesson;
        let defs = Defs::new(&lesson.defs).map_err(|(name, msg)| format!("def '{name}': {msg}"));
        // What only `gimbal check` and `gimbal test` read — the steps' claims, the
        // exercises' scripted tests — is not kept: the tutor never shows it, and every tutor
        // would hold it (about a fifth of the parsed lessons).
        for step in &mut lesson.steps {
            step.claims = Vec::new();
            if let Some(ex) = &mut step.exercise {
                ex.tests = Vec::new();
            }
        }
        Course { lesson, defs }
    }

    /// How many steps have an exercise: the score's denominator.
    pub fn exercises(&self) -> u32 {
        let n = self
            .lesson
            .steps
            .iter()
            .filter(|s| s.exercise.is_some())
            .count();
        u32::try_from(n).unwrap_or(u32::MAX)
    }

    /// The lesson's title in `lang` (English when it has none in `lang`).
    pub fn title(&self, lang: &str) -> &str {
        self.lesson.title.get(lang)
    }
}

/// The lessons in `path` (a lesson file or a directory of them; the shipped lessons when
/// `None`), in their order, and a message for each file that could not be read or
/// parsed (one bad file does not keep the others from loading). Lessons without steps
/// are left out.
pub fn load(path: Option<&Path>) -> (Vec<Course>, Vec<String>) {
    let (sources, unreadable) = match path {
        Some(d) => from_paths(&[d.to_path_buf()]),
        None => (embedded(), Vec::new()),
    };
    let mut errors: Vec<String> = unreadable.iter().map(ToString::to_string).collect();
    // Each lesson becomes a course as soon as it is parsed (as `parse_all` would parse it,
    // in the same order), so that no more than one file's text and one lesson's claims and
    // tests are held at a time.
    let mut parsed = Vec::new();
    for source in sources {
        match parse(&source) {
            Ok(lesson) if lesson.steps.is_empty() => parsed.push((
                lesson.order,
                Err(format!("{}: the lesson has no steps", source.path)),
            )),
            Ok(lesson) => parsed.push((lesson.order, Ok(Course::new(Loaded { source, lesson })))),
            Err(d) => errors.push(d.to_string()),
        }
    }
    parsed.sort_by_key(|(order, _)| *order);
    let mut courses = Vec::new();
    for (_, course) in parsed {
        match course {
            Ok(c) => courses.push(c),
            Err(e) => errors.push(e),
        }
    }
    (courses, errors)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_lessons_load() {
        let (courses, errors) = load(None);
        assert!(errors.is_empty(), "{errors:?}");
        assert_eq!(courses.len(), 18);
        assert!(courses.iter().all(|c| c.defs.is_ok()));
        let z = courses
            .iter()
            .find(|c| c.lesson.id == "axis-rotations")
            .expect("axis-rotations ships");
        assert_eq!(z.exercises(), 6);
        assert_eq!(z.title("ko"), "x, y, z축 회전");
    }

    #[test]
    fn a_missing_directory_is_a_message() {
        let (courses, errors) = load(Some(Path::new("/nonexistent/gimbal-lessons")));
        assert!(courses.is_empty());
        assert_eq!(errors.len(), 1);
    }
}
