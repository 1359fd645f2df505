//! What the session remembers of the screens a student leaves, so that coming back finds
//! them as they were: each explorer step's explorer (s, playing, method, shortest path,
//! camera), each lesson's parameter values (an explorer's keys come from them), and the
//! free explorer. Kept in memory only: a new session starts afresh.

use std::collections::{BTreeSet, HashMap};

use super::explorer::Explorer;
use super::explorer::free::FreeView;
use crate::lesson::course::Course;
use crate::lesson::schema::Step;

/// The screens left this session.
#[derive(Debug, Clone, Default)]
pub struct Memory {
    /// By lesson id and step id.
    explorers: HashMap<(String, String), Explorer>,
    /// By lesson id: every param's value as shown.
    values: HashMap<String, Vec<f64>>,
    /// The free explorer, as left.
    pub free: Option<Box<FreeView>>,
    /// The exercises (lesson id, exercise id) whose step was opened this session: open
    /// for the student's tools until solved, wherever the student goes (`tui::open`).
    opened: BTreeSet<(String, String)>,
}

impl Memory {
    /// Remembers a lesson view of `course` as it is now: its step, its explorer, its
    /// params' values.
    pub fn keep(
        &mut self,
        course: &Course,
        step: Option<&Step>,
        explorer: Option<&Explorer>,
        values: &[f64],
    ) {
        let lesson = course.lesson.id.clone();
        if let (Some(x), Some(step)) = (explorer, step) {
            self.explorers
                .insert((lesson.clone(), step.id.clone()), x.clone());
        }
        self.values.insert(lesson, values.to_vec());
    }

    /// Forgets lesson `lesson` (its progress was reset): it opens as new.
    pub fn forget(&mut self, lesson: &str) {
        self.explorers.retain(|(l, _), _| l != lesson);
        self.values.remove(lesson);
        self.opened.retain(|(l, _)| l != lesson);
    }

    /// The student opened the step of exercise `exercise` of `lesson`.
    pub fn opened_exercise(&mut self, lesson: &str, exercise: &str) {
        if !self.was_opened(lesson, exercise) {
            self.opened
                .insert((lesson.to_string(), exercise.to_string()));
        }
    }

    /// Whether the step of exercise `exercise` of `lesson` was opened this session.
    pub fn was_opened(&self, lesson: &str, exercise: &str) -> bool {
        self.opened
            .contains(&(lesson.to_string(), exercise.to_string()))
    }

    /// The explorer of step `step` of `course` as it was left, if it was.
    pub fn explorer(&self, course: &Course, step: usize) -> Option<&Explorer> {
        let step = course.lesson.steps.get(step)?;
        self.explorers
            .get(&(course.lesson.id.clone(), step.id.clone()))
    }

    /// The parameter values `course` was left with, if it was (and they still fit it).
    pub fn values(&self, course: &Course) -> Option<&[f64]> {
        self.values
            .get(&course.lesson.id)
            .filter(|v| v.len() == course.lesson.params.len())
            .map(Vec::as_slice)
    }
}
