//! The rules every catalogue's Korean texts keep: they are Korean (Hangul, and no English
//! words except the names the interface keeps: keys, methods, formats), and they name the
//! same placeholders as the English texts.

use std::collections::BTreeSet;

use super::{KEPT_WORDS, Lang, Msg, Plural, every_message, fill};

fn has_hangul(s: &str) -> bool {
    s.chars().any(|c| ('\u{AC00}'..='\u{D7A3}').contains(&c))
}

/// The `{name}` placeholders of a text.
fn placeholders(s: &str) -> BTreeSet<&str> {
    let mut out = BTreeSet::new();
    let mut rest = s;
    while let Some(open) = rest.find('{') {
        let after = &rest[open + 1..];
        match after.find('}') {
            Some(close) => {
                out.insert(&after[..close]);
                rest = &after[close + 1..];
            }
            None => break,
        }
    }
    out
}

/// The words (runs of ASCII letters, three or more, or joined by `/`) of a text outside its placeholders
/// and its `code` spans.
fn words(s: &str) -> Vec<String> {
    let mut plain = String::new();
    let (mut depth, mut code) = (0, false);
    for c in s.chars() {
        match c {
            '{' => depth += 1,
            '}' => depth -= 1,
            '`' => code = !code,
            _ if depth == 0 && !code => plain.push(c),
            _ => plain.push(' '),
        }
    }
    plain
        .split(|c: char| !c.is_ascii_alphabetic() && c != '/')
        .filter(|w| w.split('/').any(|part| part.len() >= 3)) // not keys like `a/d`
        .map(str::to_string)
        .collect()
}

/// A Korean particle written straight after a `{placeholder}` (`{n}는`), where the right
/// form (`은`/`는`, `이`/`가`, `을`/`를`, `과`/`와`, `으로`/`로`) depends on the value filled in.
fn particle_after_placeholder(ko: &str) -> Option<String> {
    const PARTICLES: [&str; 11] = [
        "으로", "이나", "은", "는", "이", "가", "을", "를", "와", "과", "로",
    ];
    let mut rest = ko;
    while let Some(close) = rest.find('}') {
        let after = &rest[close + 1..];
        for p in PARTICLES {
            if let Some(tail) = after.strip_prefix(p) {
                let ends = tail
                    .chars()
                    .next()
                    .is_none_or(|c| c.is_whitespace() || ".,)]:;".contains(c));
                if ends {
                    return Some(p.to_string());
                }
            }
        }
        rest = after;
    }
    None
}

#[test]
fn every_korean_text_is_korean_with_the_english_placeholders() {
    let mut problems = Vec::new();
    for (name, Msg { en, ko }) in every_message() {
        if placeholders(en) != placeholders(ko) {
            problems.push(format!("{name}: placeholders differ: {en:?} / {ko:?}"));
        }
        if let Some(p) = particle_after_placeholder(ko) {
            problems.push(format!(
                "{name}: the particle {p:?} follows a placeholder, but it depends on the value's last sound: {ko:?}"
            ));
        }
        if words(en).is_empty() {
            continue; // no words to translate (a symbol, a number format)
        }
        if !has_hangul(ko) {
            problems.push(format!("{name}: no Hangul in {ko:?}"));
        }
        for w in words(ko) {
            if !KEPT_WORDS.contains(&w.as_str()) {
                problems.push(format!("{name}: English word {w:?} in {ko:?}"));
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

/// Values a placeholder may take on screen: numbers, angles, names, Hangul, formulas.
const SAMPLE_VALUES: [&str; 9] = [
    "90",
    "30°",
    "2",
    "0.5",
    "cos",
    "q",
    "회전",
    "각",
    "quat(1, 0, 0, 0)",
];

#[test]
fn every_korean_particle_after_a_value_takes_the_value_s_form() {
    let mut problems = Vec::new();
    for (name, msg) in every_message() {
        let names: Vec<&str> = placeholders(msg.ko).into_iter().collect();
        for value in SAMPLE_VALUES {
            let args: Vec<(&str, &dyn std::fmt::Display)> = names
                .iter()
                .map(|n| (*n, &value as &dyn std::fmt::Display))
                .collect();
            let shown = msg.fill(Lang::Ko, &args);
            if let Some(pair) = ["은(는)", "이(가)", "을(를)", "와(과)", "과(와)", "(으)로"]
                .into_iter()
                .find(|p| shown.contains(p))
            {
                problems.push(format!(
                    "{name}: {pair} left on screen with {value:?}: {shown:?}"
                ));
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn a_particle_pair_is_resolved_when_a_message_is_filled() {
    let m = Msg {
        en: "{text} is not a number",
        ko: "{text}은(는) 수가 아닙니다",
    };
    assert_eq!(m.fill(Lang::Ko, &[("text", &"90")]), "90은 수가 아닙니다");
    assert_eq!(m.fill(Lang::Ko, &[("text", &"2")]), "2는 수가 아닙니다");
    assert_eq!(m.fill(Lang::En, &[("text", &"2")]), "2 is not a number");
}

#[test]
fn a_particle_after_a_placeholder_is_found() {
    assert_eq!(
        particle_after_placeholder("키 {i}는 틀렸습니다"),
        Some("는".into())
    );
    assert_eq!(particle_after_placeholder("{a}와 {b}"), Some("와".into()));
    assert_eq!(particle_after_placeholder("{i}번 키는 틀렸습니다"), None);
    assert_eq!(particle_after_placeholder("{n}개 중 {total}개"), None);
}

#[test]
fn placeholders_are_filled_by_name_and_other_braces_kept() {
    let m = Msg {
        en: "{n} of {total} in {x",
        ko: "{total}개 중 {n}개 {x",
    };
    assert_eq!(
        m.fill(Lang::En, &[("n", &2), ("total", &5)]),
        "2 of 5 in {x"
    );
    assert_eq!(
        m.fill(Lang::Ko, &[("n", &2), ("total", &5)]),
        "5개 중 2개 {x"
    );
    assert_eq!(fill("{unknown} {n}", &[("n", &"a")]), "{unknown} a");
}

#[test]
fn a_count_takes_its_form_in_each_language() {
    let tries = Plural {
        one: Msg {
            en: "{n} try",
            ko: "{n}번 시도",
        },
        other: Msg {
            en: "{n} tries",
            ko: "{n}번 시도",
        },
    };
    assert_eq!(tries.fill(Lang::En, 1, &[]), "1 try");
    assert_eq!(tries.fill(Lang::En, 3, &[]), "3 tries");
    assert_eq!(tries.with(3, &[]).get(Lang::Ko), "3번 시도");
}

#[test]
fn language_codes_and_locales_name_the_language() {
    assert_eq!(Lang::of("ko"), Lang::Ko);
    assert_eq!(Lang::of("ko_KR.UTF-8"), Lang::Ko);
    assert_eq!(Lang::of("en_US.UTF-8"), Lang::En);
    assert_eq!(Lang::of(""), Lang::En);
    assert_eq!(Lang::Ko.code(), "ko");
}

/// The glossary's (docs/GLOSSARY-ko.md) one word for one thing, in the interface's texts as
/// in the lessons': the worked solution is 풀이 (never 해답); a 키 alone is a key frame, so a
/// key a student signs in with is an "SSH 키"; no text opens with the calque "그것은".
#[test]
fn every_korean_text_keeps_the_glossary_s_one_word_for_one_thing() {
    let mut problems = Vec::new();
    for (name, Msg { en, ko }) in every_message() {
        if ko.contains("해답") {
            problems.push(format!(
                "{name}: 해답 for the solution (the glossary's term is 풀이): {ko:?}"
            ));
        }
        if ko.contains("그것은") {
            problems.push(format!("{name}: the calque 그것은: {ko:?}"));
        }
        let about_ssh_keys = en.contains("SSH key")
            || en.contains("key {fingerprint}")
            || en.contains("{n} keys") && name.starts_with("ROSTER");
        if about_ssh_keys && ko.contains('키') && !ko.contains("SSH 키") {
            problems.push(format!(
                "{name}: an SSH key is an SSH 키 (키 alone is a key frame): {ko:?}"
            ));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}
