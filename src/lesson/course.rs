//! The lessons the tutor offers: each parsed lesson with its defs expanded once.

use std::path::Path;

use crate::lesson::context::Defs;
use crate::lesson::load::{embedded, from_paths, parse_all};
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
        let defs =
            Defs::new(&loaded.lesson.defs).map_err(|(name, msg)| format!("def '{name}': {msg}"));
        Course {
            lesson: loaded.lesson,
            defs,
        }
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
    let (loaded, problems) = parse_all(sources);
    let mut errors: Vec<String> = unreadable
        .iter()
        .chain(&problems)
        .map(ToString::to_string)
        .collect();
    let mut courses = Vec::new();
    for l in loaded {
        if l.lesson.steps.is_empty() {
            errors.push(format!("{}: the lesson has no steps", l.source.path));
        } else {
            courses.push(Course::new(l));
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
