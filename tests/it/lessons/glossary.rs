//! The course's Korean glossary (docs/GLOSSARY-ko.md) is a term list the lessons are held to
//! (issue 25): where an English text says "orientation", its Korean text says 자세; no Korean
//! text uses a word the glossary refuses (해답, 켈레, …) except in a quotation of the lecture.

use gimbal::lesson::load::{embedded, parse_all};
use gimbal::lesson::text::Text;
use gimbal::lesson::validate::student_texts;

const GLOSSARY: &str = include_str!("../../../docs/GLOSSARY-ko.md");

/// The first two cells of each row of the table under `heading` (header and rule skipped).
fn table(heading: &str) -> Vec<(String, String)> {
    let Some(start) = GLOSSARY.find(heading) else {
        panic!("docs/GLOSSARY-ko.md has no section {heading:?}");
    };
    let section = &GLOSSARY[start + heading.len()..];
    let section = section.split("\n## ").next().unwrap_or_default();
    let rows: Vec<(String, String)> = section
        .lines()
        .filter(|l| l.starts_with('|'))
        .skip(2)
        .map(|l| {
            let cells: Vec<&str> = l.trim_matches('|').split('|').map(str::trim).collect();
            (
                cells[0].to_string(),
                cells.get(1).unwrap_or(&"").to_string(),
            )
        })
        .collect();
    assert!(rows.len() >= 5, "too few rows under {heading:?}: {rows:?}");
    rows
}

/// `s` without its `$…$` formulas and `code` spans.
fn prose(s: &str) -> String {
    let mut out = String::new();
    let mut skip_until = None;
    for c in s.chars() {
        match skip_until {
            Some(end) if c == end => skip_until = None,
            Some(_) => {}
            None if c == '$' || c == '`' => skip_until = Some(c),
            None => out.push(c),
        }
    }
    out
}

/// `s` without quotations ('…', "…", “…”): the lecture's own words may be quoted.
fn unquoted(s: &str) -> String {
    let mut out = String::new();
    let mut close = None;
    for c in s.chars() {
        match close {
            Some(end) if c == end => close = None,
            Some(_) => {}
            None => match c {
                '\'' => close = Some('\''),
                '"' => close = Some('"'),
                '“' => close = Some('”'),
                _ => out.push(c),
            },
        }
    }
    out
}

/// True when `word` starts a word of `text` (case ignored).
fn starts_a_word(text: &str, word: &str) -> bool {
    let text = text.to_lowercase();
    let word = word.to_lowercase();
    text.match_indices(&word).any(|(i, _)| {
        text[..i]
            .chars()
            .next_back()
            .is_none_or(|c| !c.is_alphanumeric())
    })
}

/// Every (lesson, place, English, Korean) of the shipped lessons with both languages.
fn pairs() -> Vec<(String, String, String, String)> {
    let (lessons, errors) = parse_all(embedded());
    assert!(errors.is_empty(), "{errors:?}");
    let mut out = Vec::new();
    for l in &lessons {
        for (at, text) in student_texts(&l.lesson) {
            if let Text::ByLanguage(m) = text
                && let (Some(en), Some(ko)) = (m.get("en"), m.get("ko"))
            {
                out.push((l.lesson.id.clone(), at, en.clone(), ko.clone()));
            }
        }
    }
    assert!(out.len() > 500, "only {} texts", out.len());
    out
}

#[test]
fn an_english_term_of_the_glossary_has_its_korean_term_beside_it() {
    let terms = table("## Checked terms");
    assert!(
        terms
            .iter()
            .any(|(en, ko)| en == "orientation" && ko == "자세")
    );
    let mut wrong = Vec::new();
    for (lesson, at, en, ko) in pairs() {
        for (term, korean) in &terms {
            if starts_a_word(&prose(&en), term) && !ko.contains(korean.as_str()) {
                wrong.push(format!("{lesson}, {at}: '{term}' without '{korean}': {ko}"));
            }
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn no_korean_text_uses_a_word_the_glossary_refuses() {
    let refused = table("## Words a Korean text does not use");
    assert!(refused.iter().any(|(w, _)| w == "해답"));
    let mut wrong = Vec::new();
    for (lesson, at, _, ko) in pairs() {
        for (word, instead) in &refused {
            if unquoted(&ko).contains(word.as_str()) {
                wrong.push(format!("{lesson}, {at}: '{word}' (write {instead}): {ko}"));
            }
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn the_checks_see_a_wrong_term_and_a_quotation() {
    assert!(starts_a_word("Two key orientations", "orientation"));
    assert!(!starts_a_word("reorientation", "orientation"));
    assert_eq!(prose("the $conj(q)$ of `q`"), "the  of ");
    assert!(!unquoted("강의 자료에는 '켈레 사원수'로 적혀").contains("켈레"));
    assert!(unquoted("켈레 사원수입니다").contains("켈레"));
}
