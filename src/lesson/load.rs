//! Reading lesson files: the ones embedded in the binary, or files and directories on disk.

use std::path::{Path, PathBuf};

use super::diagnostic::Diagnostic;
use super::invariants;
use super::schema::{FORMAT_VERSION, Lesson};
pub use super::source::Source;
use crate::expr::suggest::closest;
use crate::files::read_capped;

/// A parsed lesson with the source it came from.
#[derive(Debug, Clone)]
pub struct Loaded {
    pub source: Source,
    pub lesson: Lesson,
}

mod embedded_files {
    include!(concat!(env!("OUT_DIR"), "/embedded_lessons.rs"));
}

/// The lessons shipped in `lessons/`, compiled into the binary.
pub fn embedded() -> Vec<Source> {
    embedded_files::LESSONS
        .iter()
        .map(|(name, text)| Source {
            path: format!("lessons/{name}"),
            text: text.to_string(),
        })
        .collect()
}

/// The most bytes a lesson file may hold (the largest shipped lesson is about 21 KB). A
/// larger file is skipped with a message, so that a runaway file cannot fill memory.
pub const MAX_LESSON_BYTES: u64 = 1 << 20;

/// The `.toml` files named, and those inside the directories named and their subfolders
/// (`week2/`), in path order per directory; and a diagnostic for each that could not be read. One bad file
/// (not UTF-8, a symlink loop, a directory or a FIFO named `x.toml`, too large) is
/// reported and skipped: the others still load.
pub fn from_paths(paths: &[PathBuf]) -> (Vec<Source>, Vec<Diagnostic>) {
    let mut files: Vec<PathBuf> = Vec::new();
    let mut problems = Vec::new();
    for p in paths {
        if p.is_dir() {
            match crate::files::toml_files_under(p) {
                Ok(found) => files.extend(found),
                Err(e) => problems.push(Diagnostic::file(
                    &p.display().to_string(),
                    format!("cannot read the directory: {e}"),
                )),
            }
        } else {
            files.push(p.clone());
        }
    }
    let mut sources = Vec::new();
    for f in &files {
        match read(f) {
            Ok(s) => sources.push(s),
            Err(d) => problems.push(d),
        }
    }
    (sources, problems)
}

fn read(path: &Path) -> Result<Source, Diagnostic> {
    let name = path.display().to_string();
    let bytes = read_capped(path, MAX_LESSON_BYTES)
        .map_err(|e| Diagnostic::file(&name, format!("cannot read the file: {e}")))?;
    let text = String::from_utf8(bytes).map_err(|e| not_utf8(&name, &e))?;
    Ok(Source { path: name, text })
}

/// Where a file stops being UTF-8: the line and column after its valid text.
fn not_utf8(name: &str, e: &std::string::FromUtf8Error) -> Diagnostic {
    let valid = e.utf8_error().valid_up_to();
    let before = std::str::from_utf8(&e.as_bytes()[..valid]).unwrap_or_default();
    Diagnostic::at(
        name,
        before,
        valid,
        "the file is not UTF-8 text here (lessons are UTF-8)",
    )
}

/// Parse one lesson file, and refuse what the tutor could not rely on (see
/// [`invariants`]). TOML, schema and those errors carry the file, line and column.
pub fn parse(source: &Source) -> Result<Lesson, Diagnostic> {
    match toml::from_str::<Lesson>(&source.text) {
        Ok(lesson) if lesson.format_version > FORMAT_VERSION => Err(Diagnostic::file(
            &source.path,
            format!(
                "format_version {} is newer than this gimbal understands ({FORMAT_VERSION}); update gimbal",
                lesson.format_version
            ),
        )),
        Ok(lesson) => invariants::check(source, &lesson).map(|()| lesson),
        Err(e) => {
            let offset = e.span().map_or(0, |s| s.start);
            let mut message = explain(e.message());
            if message.starts_with("invalid ")
                && let Some(key) = key_before(&source.text, offset)
            {
                message = format!("`{key}`: {message}");
            }
            Err(Diagnostic::at(&source.path, &source.text, offset, message))
        }
    }
}

/// The key whose value starts at byte `offset`: the last `name =` before it on its line.
fn key_before(text: &str, offset: usize) -> Option<&str> {
    let line_start = text.get(..offset)?.rfind('\n').map_or(0, |i| i + 1);
    let before = text.get(line_start..offset)?.trim_end();
    let before = before.strip_suffix('=')?.trim_end();
    let start = before
        .char_indices()
        .rfind(|&(_, c)| !(c.is_ascii_alphanumeric() || c == '_' || c == '-'))
        .map_or(0, |(i, c)| i + c.len_utf8());
    let key = &before[start..];
    (!key.is_empty()).then_some(key)
}

/// serde's message, with "did you mean …?" added for an unknown key.
fn explain(message: &str) -> String {
    let message = message.trim_end();
    let Some(rest) = message.strip_prefix("unknown field `") else {
        return message.to_string();
    };
    let Some((key, expected)) = rest.split_once('`') else {
        return message.to_string();
    };
    let choices: Vec<&str> = expected.split('`').skip(1).step_by(2).collect();
    match closest(key, choices.iter().copied()) {
        Some(c) => format!(
            "unknown key `{key}` — did you mean `{c}`? (expected one of {})",
            choices.join(", ")
        ),
        None => format!(
            "unknown key `{key}` (expected one of {})",
            choices.join(", ")
        ),
    }
}

/// Parse every source; the lessons that parsed, and a diagnostic for each that did not.
pub fn parse_all(sources: Vec<Source>) -> (Vec<Loaded>, Vec<Diagnostic>) {
    let mut loaded = Vec::new();
    let mut errors = Vec::new();
    for source in sources {
        match parse(&source) {
            Ok(lesson) => loaded.push(Loaded { source, lesson }),
            Err(d) => errors.push(d),
        }
    }
    loaded.sort_by_key(|l| l.lesson.order);
    (loaded, errors)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn src(text: &str) -> Source {
        Source {
            path: "t.toml".into(),
            text: text.into(),
        }
    }

    #[test]
    fn unknown_keys_suggest_the_right_one() {
        let d = parse(&src(
            "format_version = 1\nid = \"x\"\ntitel = \"X\"\norder = 1\nsteps = []\n",
        ))
        .unwrap_err();
        assert_eq!((d.line, d.col), (3, 1));
        assert!(
            d.message
                .starts_with("unknown key `titel` — did you mean `title`?"),
            "{}",
            d.message
        );
    }

    #[test]
    fn type_errors_name_the_key() {
        let d = parse(&src(
            "format_version = 1\nid = \"x\"\ntitle = \"X\"\norder = \"one\"\nsteps = []\n",
        ))
        .unwrap_err();
        assert_eq!((d.line, d.col), (4, 9));
        assert!(
            d.message
                .starts_with("`order`: invalid type: string \"one\""),
            "{}",
            d.message
        );
        assert_eq!(key_before("a = { b = 1, cc = 2 }", 18), Some("cc"));
    }

    #[test]
    fn the_key_before_a_value_may_follow_non_ascii_text() {
        // A damaged lesson once put `=` right after "⁻¹": slicing inside the character panicked.
        assert_eq!(key_before("  \"(ABC)⁻¹ = 1", 16), None);
        assert_eq!(key_before("θ·key = 1", 10), Some("key"));
        let d = parse(&src(
            "format_version = 1\nid = \"x\"\ntitle = \"(AB)⁻¹\"\norder = \"⁻¹\"\n",
        ))
        .unwrap_err();
        assert!(
            d.message.starts_with("`order`: invalid type"),
            "{}",
            d.message
        );
    }

    #[test]
    fn bytes_that_are_not_utf8_are_placed_by_line_and_column() {
        let dir = tempfile::tempdir().expect("a temporary directory");
        let file = dir.path().join("latin1.toml");
        std::fs::write(&file, b"id = \"x\"\ntitle = \"caf\xe9\"\n").expect("written");
        let d = read(&file).unwrap_err();
        assert_eq!(
            d.to_string(),
            format!(
                "{}:2:13: the file is not UTF-8 text here (lessons are UTF-8)",
                file.display()
            )
        );
    }

    #[test]
    fn newer_formats_are_refused() {
        let d = parse(&src(
            "format_version = 99\nid = \"x\"\ntitle = \"X\"\norder = 1\nsteps = []\n",
        ))
        .unwrap_err();
        assert!(d.message.contains("newer than this gimbal understands"));
    }

    #[test]
    fn embedded_lessons_are_present() {
        assert!(!embedded().is_empty());
        assert!(
            embedded()
                .iter()
                .all(|s| s.path.starts_with("lessons/") && s.path.ends_with(".toml"))
        );
    }
}
