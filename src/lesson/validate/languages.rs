//! `gimbal check --require-lang ko`: every text a student sees has a text in the language,
//! and that text is in the language — for Korean, it has Hangul and no English words
//! outside its `$…$` formulas, `code` spans and `{templates}` (so a copy of the English
//! does not pass).
//!
//! A word is a run of three or more ASCII letters with a lowercase one among them. These
//! are not English words: the expression language's function names (`cross`, `cot θ`),
//! the lesson's own names (params, defs, vars, given data), a name written as a call
//! (`diag(2, 1, 1)`), products of the quaternion units (`ijk`), units and key names
//! ([`KEPT`]), abbreviations in capitals (`LERP`, `ABC`), a name glossed in parentheses
//! right after a word (`쇼메이크(Shoemake)`, `SQUAD(lec)`) and a quotation (`"Rotation
//! Vectors"`, the lecture's slide names). A text whose English has no words at all (a
//! label such as `Rz(θ)` or `det S`) reads the same in every language and needs none.

use std::collections::BTreeSet;

use super::{Text, at_text, formula_spans};
use crate::expr::functions::all_names;
use crate::lesson::diagnostic::Diagnostic;
use crate::lesson::load::Loaded;
use crate::lesson::schema::Lesson;
use crate::text::Lang;

/// English words a translated text may keep: units, key names and the program's name.
const KEPT: &[&str] = &[
    "deg", "rad", "gimbal", "Enter", "Esc", "Tab", "Shift", "Ctrl", "Alt", "Space",
];

/// What is wrong with the lesson's texts in `lang`: each student-facing text (titles,
/// summary, prose, labels, prompts, hints, solutions, feedback) without a text in `lang`,
/// or whose text is not in `lang`.
pub fn require_language(loaded: &Loaded, lang: Lang) -> Vec<Diagnostic> {
    let names = lesson_names(&loaded.lesson);
    let mut out = Vec::new();
    for (what, text) in student_texts(&loaded.lesson) {
        if let Some(problem) = problem(text, lang, &names) {
            let line = text.en().lines().next().unwrap_or_default().trim();
            // The text as a whole string where it is one (a label), else its first line.
            let quoted = format!("\"{line}\"");
            let needle = if loaded.source.text.contains(&quoted) {
                quoted.as_str()
            } else {
                line
            };
            out.push(at_text(loaded, needle, format!("{what}: {problem}")));
        }
    }
    out
}

/// Every text of the lesson a student can see, with where it is.
pub fn student_texts(l: &Lesson) -> Vec<(String, &Text)> {
    let mut out: Vec<(String, &Text)> = vec![("title".into(), &l.title)];
    if !l.summary.en().is_empty() {
        out.push(("summary".into(), &l.summary));
    }
    for p in &l.params {
        if let Some(label) = &p.label {
            out.push((format!("param '{}' label", p.name), label));
        }
    }
    for s in &l.steps {
        let at = |what: &str| format!("step '{}' {what}", s.id);
        out.push((at("title"), &s.title));
        out.push((at("text"), &s.text));
        for v in &s.show {
            out.push((at("show label"), &v.label));
        }
        let Some(ex) = &s.exercise else { continue };
        let at = |what: String| format!("exercise '{}' {what}", ex.id);
        out.push((at("prompt".into()), &ex.prompt));
        for (i, h) in ex.hints.iter().enumerate() {
            out.push((at(format!("hint {}", i + 1)), h));
        }
        if let Some(sol) = &ex.solution {
            out.push((at("solution".into()), sol));
        }
        for (i, r) in ex.feedback.iter().enumerate() {
            out.push((at(format!("feedback {}", i + 1)), &r.message));
        }
    }
    out
}

/// The names a text may write as formulas: the lesson's params, vars, defs and given data.
pub fn lesson_names(l: &Lesson) -> BTreeSet<String> {
    let mut out: BTreeSet<String> = l.params.iter().map(|p| p.name.clone()).collect();
    out.extend(l.vars.keys().cloned());
    out.extend(l.defs.keys().cloned());
    for ex in l.steps.iter().filter_map(|s| s.exercise.as_ref()) {
        out.extend(ex.given.keys().cloned());
    }
    out
}

/// Why `text` has no right text in `lang`, if it has none.
fn problem(text: &Text, lang: Lang, names: &BTreeSet<String>) -> Option<String> {
    let en = text.en();
    if lang == Lang::En || english_words(en, names).is_empty() {
        return None;
    }
    let Some(own) = own_text(text, lang) else {
        return Some(format!(
            "no {} text (write {{ en = \"…\", {} = \"…\" }})",
            name(lang),
            lang.code()
        ));
    };
    if !own.chars().any(is_hangul) {
        return Some(format!("the {} text has no Hangul: {own:?}", name(lang)));
    }
    let words = english_words(own, names);
    if !words.is_empty() {
        return Some(format!(
            "the {} text has English words outside formulas and `code`: {}",
            name(lang),
            words.join(", ")
        ));
    }
    None
}

/// The text written for `lang` itself (not the English fallback).
fn own_text(text: &Text, lang: Lang) -> Option<&str> {
    match text {
        Text::Plain(_) => None,
        Text::ByLanguage(by) => by.get(lang.code()).map(String::as_str),
    }
}

fn name(lang: Lang) -> &'static str {
    match lang {
        Lang::En => "English",
        Lang::Ko => "Korean",
    }
}

fn is_hangul(c: char) -> bool {
    ('\u{AC00}'..='\u{D7A3}').contains(&c)
}

/// The English words of `text` (see the module's note), in order.
pub fn english_words(text: &str, names: &BTreeSet<String>) -> Vec<String> {
    let plain = prose(text);
    let chars: Vec<char> = plain.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        if !is_word_char(chars[i]) {
            i += 1;
            continue;
        }
        let start = i;
        while i < chars.len() && is_word_char(chars[i]) {
            i += 1;
        }
        let token: String = chars[start..i].iter().collect();
        let glossed = start >= 2
            && chars[start - 1] == '('
            && !chars[start - 2].is_whitespace()
            && chars.get(i) == Some(&')');
        let called = chars.get(i) == Some(&'(');
        if is_word(&token) && !glossed && !called && !names.contains(&token) && !is_function(&token)
        {
            out.push(token);
        }
    }
    out
}

fn is_word_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// A run of three or more letters with a lowercase one, not a kept word nor a product of
/// the quaternion units (`ijk`).
fn is_word(token: &str) -> bool {
    token.len() >= 3
        && token.chars().all(|c| c.is_ascii_alphabetic())
        && token.chars().any(|c| c.is_ascii_lowercase())
        && !token.chars().all(|c| matches!(c, 'i' | 'j' | 'k'))
        && !KEPT.contains(&token)
}

fn is_function(token: &str) -> bool {
    all_names().any(|n| n == token)
}

/// `text` with its formulas, `code` spans, `{templates}` and quotations blanked out.
fn prose(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let formulas: Vec<_> = formula_spans(text).unwrap_or_default();
    let mut closing: Option<char> = None;
    for (i, c) in text.char_indices() {
        let in_formula = formulas
            .iter()
            .any(|(r, _)| (r.start.saturating_sub(1)..=r.end).contains(&i));
        if in_formula {
            out.push(' ');
            continue;
        }
        match (closing, c) {
            (Some(end), c) if c == end => {
                closing = None;
                out.push(' ');
            }
            (Some(_), _) => out.push(' '),
            (None, '`') => {
                closing = Some('`');
                out.push(' ');
            }
            (None, '{') => {
                closing = Some('}');
                out.push(' ');
            }
            (None, '"') => {
                closing = Some('"');
                out.push(' ');
            }
            (None, '“') => {
                closing = Some('”');
                out.push(' ');
            }
            (None, c) => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn words(text: &str) -> Vec<String> {
        english_words(text, &BTreeSet::from(["theta".to_string()]))
    }

    #[test]
    fn formulas_code_templates_quotations_and_glosses_are_not_english_words() {
        assert_eq!(words("회전각 $theta * cos(t)$입니다"), Vec::<String>::new());
        assert_eq!(
            words("`rot_z`와 {u}, cross를 쓰지 마세요"),
            Vec::<String>::new()
        );
        assert_eq!(
            words("쇼메이크(Shoemake)의 \"Rotation Vectors\""),
            Vec::<String>::new()
        );
        assert_eq!(words("LERP와 SLERP, theta, 90deg"), Vec::<String>::new());
        assert_eq!(words("Rz(θ), det S, P x"), Vec::<String>::new());
        assert_eq!(words("diag(2, 1, 1)과 ijk = −1"), Vec::<String>::new());
    }

    #[test]
    fn a_copy_of_the_english_is_full_of_english_words() {
        assert_eq!(words("the turn (set)"), ["the", "turn", "set"]);
        assert_eq!(words("점 x, corner y"), ["corner"]);
        assert_eq!(words("Euler θx"), ["Euler"]);
    }

    #[test]
    fn a_text_needs_a_korean_text_with_hangul_and_without_english_words() {
        let names = BTreeSet::new();
        let by = |en: &str, ko: &str| {
            Text::ByLanguage(
                [("en", en), ("ko", ko)]
                    .map(|(l, t)| (l.to_string(), t.to_string()))
                    .into(),
            )
        };
        let ko = |t: &Text| problem(t, Lang::Ko, &names);
        assert!(ko(&Text::Plain("the matrix".into())).is_some_and(|p| p.contains("no Korean")));
        assert_eq!(
            ko(&Text::Plain("Rz(θ)".into())),
            None,
            "a formula needs none"
        );
        assert!(ko(&by("the matrix", "the matrix")).is_some_and(|p| p.contains("Hangul")));
        assert!(ko(&by("the matrix", "행렬 matrix")).is_some_and(|p| p.contains("matrix")));
        assert_eq!(ko(&by("the matrix", "행렬")), None);
        assert_eq!(
            problem(&Text::Plain("the matrix".into()), Lang::En, &names),
            None
        );
    }
}
