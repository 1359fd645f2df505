//! The outcome of judging one answer.

use serde::{Deserialize, Serialize};
use serde_json::json;

use super::diagnose::Diagnosis;
use crate::text::Said;

/// Whether an answer is right: what the tutor shows and the progress file logs (as
/// `"correct"`, `"incorrect"`, the words [`Status::name`] gives).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    Correct,
    #[default]
    Incorrect,
    /// Not gradable (cannot be parsed, wrong type, too few digits): never counted as an attempt.
    Invalid,
}

impl Status {
    pub fn name(self) -> &'static str {
        match self {
            Status::Correct => "correct",
            Status::Incorrect => "incorrect",
            Status::Invalid => "invalid",
        }
    }
}

/// A judged answer.
#[derive(Debug, Clone, PartialEq)]
pub struct Verdict {
    pub status: Status,
    /// The answer as it was understood, pretty-printed (None when it did not parse).
    pub interpreted: Option<String>,
    /// What is right or wrong, for the student, in every language (for a parse error:
    /// the caret display), written from the catalogue `text::check` and the lesson's
    /// own feedback in the same language.
    pub message: Said,
    /// Extra remarks: more digits, "−q is the same rotation", …
    pub notes: Vec<Said>,
    pub diagnosis: Option<Diagnosis>,
    /// Index of the lesson's feedback rule that matched, if one did.
    pub rule: Option<usize>,
    /// Wrong entries as (row, column), 0-based, row-major.
    pub wrong_entries: Vec<(usize, usize)>,
}

impl Verdict {
    pub fn new(status: Status, interpreted: Option<String>, message: Said) -> Self {
        Verdict {
            status,
            interpreted,
            message,
            notes: Vec::new(),
            diagnosis: None,
            rule: None,
            wrong_entries: Vec::new(),
        }
    }

    /// `{"status", "interpreted", "message", "notes", "diagnosis", "rule", "wrong_entries"}`.
    /// The message and notes are the English texts, so that scripts read the same words
    /// whatever the locale; the diagnosis code, rule and entries say the same in any
    /// language, and a program that wants the Korean sentence takes it from `message`.
    pub fn to_json(&self) -> serde_json::Value {
        json!({
            "status": self.status.name(),
            "interpreted": self.interpreted,
            "message": self.message.en(),
            "notes": self.notes.iter().map(Said::en).collect::<Vec<_>>(),
            "diagnosis": self.diagnosis.map(Diagnosis::code),
            "rule": self.rule,
            "wrong_entries": self.wrong_entries.iter().map(|(r, c)| [r, c]).collect::<Vec<_>>(),
        })
    }
}
