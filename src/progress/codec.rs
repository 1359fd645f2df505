//! The text of the progress file: TOML with a header comment, `format_version` first
//! and a fixed last line.
//!
//! The last line is how a file cut short is told from a complete one: half of a TOML
//! file is often valid TOML itself (`attempts = 12` cut to `attempts = 1`), so parsing
//! alone cannot tell. gimbal itself never leaves a torn file (it writes atomically),
//! but a copy, a sync tool or an editor might.

use std::collections::BTreeMap;

use serde::Deserialize;

use super::error::Error;
use super::model::{FORMAT_VERSION, LessonRecord, Progress};

const HEADER: &str = "\
# gimbal progress: where you are and how you did in each lesson.
# gimbal rewrites this file after every change; times are UNIX seconds (UTC).
# Keep the last line: without it the file is taken as cut short and kept aside.
";

/// The required last line.
const END_LINE: &str = "# end of gimbal progress";

/// The whole file as typed data: [`Progress`] plus `format_version`. Read from the
/// text itself (not from a parsed table) so that a type error knows its line. The
/// round-trip tests fail if this drifts from [`Progress`].
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Document {
    #[serde(rename = "format_version")]
    _format_version: i64,
    #[serde(default)]
    student: Option<String>,
    #[serde(default)]
    name: Option<String>,
    #[serde(default)]
    last_lesson: Option<String>,
    #[serde(default)]
    lang: Option<String>,
    #[serde(default)]
    lessons: BTreeMap<String, LessonRecord>,
}

impl From<Document> for Progress {
    fn from(d: Document) -> Self {
        Progress {
            student: d.student,
            name: d.name,
            last_lesson: d.last_lesson,
            lang: d.lang,
            lessons: d.lessons,
        }
    }
}

/// What a file's bytes turned out to be.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Decoded {
    /// A complete file of a version this build reads.
    Progress(Progress),
    /// Not usable, with the reason in words a student can read.
    Unreadable(String),
    /// A complete TOML file whose `format_version` is newer than [`FORMAT_VERSION`].
    Newer(i64),
}

/// The file text for `progress`.
pub(super) fn encode(progress: &Progress) -> Result<String, Error> {
    let mut body = toml::to_string(progress).map_err(|e| Error::Encode(e.to_string()))?;
    if !body.is_empty() && !body.ends_with('\n') {
        body.push('\n');
    }
    Ok(format!(
        "{HEADER}format_version = {FORMAT_VERSION}\n{body}{END_LINE}\n"
    ))
}

/// Reads file bytes. Any input gives a value: nothing here panics or errors.
/// The version is checked before the last line and the types, because a newer
/// format may differ in both.
pub(super) fn decode(bytes: &[u8]) -> Decoded {
    let Ok(text) = std::str::from_utf8(bytes) else {
        return Decoded::Unreadable("it is not UTF-8 text".into());
    };
    let mut table = match text.parse::<toml::Table>() {
        Ok(table) => table,
        Err(e) => {
            return Decoded::Unreadable(format!(
                "it is not valid TOML{} ({}); it may have been cut short",
                place(text, &e),
                e.message().trim()
            ));
        }
    };
    let version = match table.remove("format_version") {
        Some(toml::Value::Integer(version)) => version,
        Some(_) => return Decoded::Unreadable("its format_version is not a whole number".into()),
        None => return Decoded::Unreadable("it has no format_version".into()),
    };
    if version > i64::from(FORMAT_VERSION) {
        return Decoded::Newer(version);
    }
    if version < 1 {
        return Decoded::Unreadable(format!(
            "its format_version {version} was never written by gimbal"
        ));
    }
    if text.lines().rev().map(str::trim).find(|l| !l.is_empty()) != Some(END_LINE) {
        return Decoded::Unreadable(format!(
            "it is cut short (its last line \"{END_LINE}\" is missing)"
        ));
    }
    // The table already parsed is read as the document (parsing the text once: `gimbal
    // class` reads a whole class); only a file that does not match is parsed again, for
    // the line and column of what is wrong.
    table.insert("format_version".into(), toml::Value::Integer(version));
    if let Ok(document) = toml::Value::Table(table).try_into::<Document>() {
        return Decoded::Progress(document.into());
    }
    match toml::from_str::<Document>(text) {
        Ok(document) => Decoded::Progress(document.into()),
        Err(e) => Decoded::Unreadable(format!(
            "it does not match the format of gimbal progress{} ({})",
            place(text, &e),
            e.message().trim()
        )),
    }
}

/// " at line N" for an error that knows where it is, else nothing.
fn place(text: &str, error: &toml::de::Error) -> String {
    error.span().map_or(String::new(), |span| {
        format!(" at line {}", line_of(text, span.start))
    })
}

/// The 1-based line of byte offset `at`.
fn line_of(text: &str, at: usize) -> usize {
    1 + text.bytes().take(at).filter(|&b| b == b'\n').count()
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn sample() -> Progress {
        let mut p = Progress::default();
        p.set_position("quaternions", 3, 100);
        p.mark_step_done("quaternions", "intro", 100);
        p.record_attempt("quaternions", "q1", false, 110);
        p.record_attempt("quaternions", "q1", true, 120);
        p.record_hint("quaternions", "q1", 115);
        p.record_reveal("odd id.with \"quotes\"", "ex 1", 130);
        p.finish_lesson("quaternions", 200);
        p
    }

    fn encoded(p: &Progress) -> String {
        encode(p).unwrap_or_default()
    }

    #[test]
    fn round_trip() {
        let text = encoded(&sample());
        assert!(text.starts_with("# gimbal progress"));
        assert!(text.contains("\nformat_version = 2\n"));
        assert!(text.ends_with("# end of gimbal progress\n"));
        assert_eq!(decode(text.as_bytes()), Decoded::Progress(sample()));
    }

    #[test]
    fn empty_progress_round_trips() {
        let text = encoded(&Progress::default());
        assert_eq!(
            decode(text.as_bytes()),
            Decoded::Progress(Progress::default())
        );
    }

    #[test]
    fn newer_version_is_recognised_before_anything_else() {
        let text = "format_version = 7\n[whatever]\nnew = \"shape\"\n";
        assert_eq!(decode(text.as_bytes()), Decoded::Newer(7));
    }

    #[test]
    fn bad_files_are_unreadable_with_a_reason() {
        let cases = [
            (&b"\xff\xfe"[..], "UTF-8"),
            (b"format_version = \n", "not valid TOML at line 1"),
            (b"", "no format_version"),
            (b"format_version = \"1\"\n", "not a whole number"),
            (
                b"format_version = 0\n# end of gimbal progress\n",
                "never written",
            ),
            (b"format_version = 1\n", "cut short"),
            (
                b"format_version = 1\n[lessons.l]\nstep = -1\n# end of gimbal progress\n",
                "does not match the format of gimbal progress at line 3",
            ),
            (
                b"format_version = 1\nsurprise = 1\n# end of gimbal progress\n",
                "does not match the format of gimbal progress at line 2",
            ),
        ];
        for (bytes, expected) in cases {
            match decode(bytes) {
                Decoded::Unreadable(reason) => assert!(
                    reason.contains(expected),
                    "{:?}: {reason}",
                    String::from_utf8_lossy(bytes)
                ),
                other => panic!("{:?} decoded as {other:?}", String::from_utf8_lossy(bytes)),
            }
        }
    }

    #[test]
    fn every_cut_of_a_file_is_unreadable() {
        let text = encoded(&sample());
        // Only dropping the final newline leaves a complete file.
        for cut in 0..text.len() - 1 {
            let decoded = decode(&text.as_bytes()[..cut]);
            assert!(
                matches!(decoded, Decoded::Unreadable(_)),
                "cut at {cut}: {decoded:?}"
            );
        }
    }

    proptest! {
        #[test]
        fn any_bytes_decode_without_panicking(bytes in proptest::collection::vec(any::<u8>(), 0..200)) {
            let _ = decode(&bytes);
        }

        #[test]
        fn any_ids_round_trip(
            events in proptest::collection::vec(("\\PC{0,8}", "\\PC{0,8}", any::<bool>(), any::<i64>()), 0..8),
        ) {
            let mut p = Progress::default();
            for (lesson, exercise, correct, at) in &events {
                p.record_attempt(lesson, exercise, *correct, *at);
                p.set_position(lesson, 1, *at);
                p.mark_step_done(lesson, exercise, *at);
            }
            let text = encode(&p);
            prop_assert!(text.is_ok());
            let text = text.unwrap_or_default();
            prop_assert_eq!(decode(text.as_bytes()), Decoded::Progress(p));
        }
    }

    /// A file with graded attempts as gimbal wrote it before the verdict was typed (a
    /// string then): it reads as the verdicts it names, and is written back the same.
    #[test]
    fn a_log_written_before_reads_and_writes_the_same() {
        use crate::check::Status;
        let old = "\
# gimbal progress: where you are and how you did in each lesson.
# gimbal rewrites this file after every change; times are UNIX seconds (UTC).
# Keep the last line: without it the file is taken as cut short and kept aside.
format_version = 2
[lessons.rotation-z]
step = 0
started = 10

[lessons.rotation-z.exercises.angle]
attempts = 2
hints = 0
solved = true
revealed = false
first_attempt = 10
last_attempt = 20

[[lessons.rotation-z.exercises.angle.log]]
at = 10
typed = \"[1, 2]\"
verdict = \"incorrect\"
diagnosis = \"transpose\"
hints = 0
variant = 0

[[lessons.rotation-z.exercises.angle.log]]
at = 20
typed = \"[1, 2]\"
verdict = \"correct\"
hints = 0
variant = 0
# end of gimbal progress
";
        let Decoded::Progress(p) = decode(old.as_bytes()) else {
            panic!("the old file reads");
        };
        let log = &p.exercise("rotation-z", "angle").expect("the exercise").log;
        let verdicts: Vec<Status> = log.iter().map(|a| a.verdict).collect();
        assert_eq!(verdicts, [Status::Incorrect, Status::Correct]);
        assert_eq!(encode(&p).unwrap(), old);
        let unknown = old.replace("verdict = \"correct\"", "verdict = \"right\"");
        assert!(matches!(decode(unknown.as_bytes()), Decoded::Unreadable(_)));
    }
}
