//! The history of submitted lines, walked with ↑ and ↓ as in a shell: one for the
//! calculator, one per exercise for its answers (rebuilt from the progress file's attempt
//! log, so a restart keeps it).

use std::collections::HashMap;

use crate::progress::Attempt;

/// Entries kept at most.
const LIMIT: usize = 200;

/// Lines submitted this session, oldest first, and where ↑/↓ stand.
#[derive(Debug, Clone, Default)]
pub struct History {
    entries: Vec<String>,
    /// Index of the entry shown, `None` when editing a new line.
    pos: Option<usize>,
    /// The new line typed before walking into the history.
    draft: String,
}

impl History {
    /// Remembers a submitted line (not an empty one, not the same as the last one).
    pub fn push(&mut self, line: &str) {
        self.pos = None;
        let line = line.trim();
        if line.is_empty() || self.entries.last().is_some_and(|l| l == line) {
            return;
        }
        if self.entries.len() == LIMIT {
            self.entries.remove(0);
        }
        self.entries.push(line.to_string());
    }

    /// The entry before the one shown (`current` is the line being edited).
    pub fn older(&mut self, current: &str) -> Option<&str> {
        let pos = match self.pos {
            None if self.entries.is_empty() => return None,
            None => {
                self.draft = current.to_string();
                // The line already shows the newest entry (an exercise opened again shows
                // its last answer): ↑ goes straight to the one before.
                let last = self.entries.len() - 1;
                if self.entries[last] == current.trim() {
                    last.saturating_sub(1)
                } else {
                    last
                }
            }
            Some(p) => p.saturating_sub(1),
        };
        self.pos = Some(pos);
        self.entries.get(pos).map(String::as_str)
    }

    /// The entry after the one shown, or the draft past the newest.
    pub fn newer(&mut self) -> Option<&str> {
        let p = self.pos?;
        if p + 1 < self.entries.len() {
            self.pos = Some(p + 1);
            self.entries.get(p + 1).map(String::as_str)
        } else {
            self.pos = None;
            Some(&self.draft)
        }
    }
}

/// Each exercise's answers, keyed by lesson and exercise id.
#[derive(Debug, Clone, Default)]
pub struct Answers {
    by_exercise: HashMap<(String, String), History>,
}

impl Answers {
    /// Forgets the answers to `lesson`'s exercises (its progress was reset).
    pub fn forget(&mut self, lesson: &str) {
        self.by_exercise.retain(|(l, _), _| l != lesson);
    }

    /// The history of `exercise` of `lesson`. The first time it is asked for in a session
    /// it starts from the graded attempts `log` holds (oldest first); what is submitted
    /// after that, graded or not, is added as it happens.
    pub fn of(&mut self, lesson: &str, exercise: &str, log: &[Attempt]) -> &mut History {
        self.by_exercise
            .entry((lesson.to_string(), exercise.to_string()))
            .or_insert_with(|| {
                let mut h = History::default();
                for a in log {
                    h.push(&a.typed);
                }
                h
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_exercise_starts_from_its_log() {
        let log = |typed: &[&str]| -> Vec<Attempt> {
            typed
                .iter()
                .map(|t| Attempt {
                    typed: t.to_string(),
                    ..Attempt::default()
                })
                .collect()
        };
        let mut a = Answers::default();
        assert_eq!(a.of("l", "e", &log(&["1", "2"])).older(""), Some("2"));
        // Once made, the history is the session's: the log is not read again.
        a.of("l", "e", &[]).push("3");
        assert_eq!(a.of("l", "e", &log(&["x"])).older(""), Some("3"));
        assert_eq!(a.of("l", "other", &[]).older(""), None);
    }

    #[test]
    fn walks_back_and_forth_and_restores_the_draft() {
        let mut h = History::default();
        assert_eq!(h.older("x"), None);
        h.push("a");
        h.push("b");
        h.push("b");
        h.push("  ");
        assert_eq!(h.older("draft"), Some("b"));
        assert_eq!(h.older("ignored"), Some("a"));
        assert_eq!(h.older("ignored"), Some("a"));
        assert_eq!(h.newer(), Some("b"));
        assert_eq!(h.newer(), Some("draft"));
        assert_eq!(h.newer(), None);
    }
}
