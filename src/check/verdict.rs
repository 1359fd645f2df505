//! The outcome of judging one answer.

use serde_json::json;

use super::diagnose::Diagnosis;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    Correct,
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
    /// What is right or wrong, for the student (for a parse error: the caret display).
    pub message: String,
    /// Extra remarks: more digits, "−q is the same rotation", …
    pub notes: Vec<String>,
    pub diagnosis: Option<Diagnosis>,
    /// Index of the lesson's feedback rule that matched, if one did.
    pub rule: Option<usize>,
    /// Wrong entries as (row, column), 0-based, row-major.
    pub wrong_entries: Vec<(usize, usize)>,
}

impl Verdict {
    pub fn new(status: Status, interpreted: Option<String>, message: impl Into<String>) -> Self {
        Verdict {
            status,
            interpreted,
            message: message.into(),
            notes: Vec::new(),
            diagnosis: None,
            rule: None,
            wrong_entries: Vec::new(),
        }
    }

    /// `{"status", "interpreted", "message", "notes", "diagnosis", "rule", "wrong_entries"}`.
    pub fn to_json(&self) -> serde_json::Value {
        json!({
            "status": self.status.name(),
            "interpreted": self.interpreted,
            "message": self.message,
            "notes": self.notes,
            "diagnosis": self.diagnosis.map(Diagnosis::code),
            "rule": self.rule,
            "wrong_entries": self.wrong_entries.iter().map(|(r, c)| [r, c]).collect::<Vec<_>>(),
        })
    }
}
