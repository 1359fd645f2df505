//! Korean particles after a lesson's values (issue 25): a Korean text never writes a particle
//! whose form depends on the value right after a `{template}` (`{u}는`); it writes the pair
//! (`{u}은(는)`), which the screen resolves from the value's last sound, or words it so that
//! no particle follows. Every lesson text, filled with numbers, angles, names and vectors.

use gimbal::lesson::load::{embedded, parse_all};
use gimbal::lesson::text::Text;
use gimbal::lesson::validate::student_texts;
use gimbal::text::particle::resolve;

const PAIRS: [&str; 6] = ["은(는)", "이(가)", "을(를)", "와(과)", "과(와)", "(으)로"];
/// Particles whose form depends on the last sound of the word before them.
const BARE: [&str; 10] = ["으로", "은", "는", "이", "가", "을", "를", "와", "과", "로"];
const VALUES: [&str; 8] = ["90", "30°", "2", "0.5", "(2, 3, 6)", "q", "cos", "60°"];

/// `ko` with every `{name}` (not `{{`) replaced by `value`.
fn filled(ko: &str, value: &str) -> String {
    let mut out = String::new();
    let mut rest = ko;
    while let Some(i) = rest.find('{') {
        out.push_str(&rest[..i]);
        let tail = &rest[i..];
        if let Some(t) = tail.strip_prefix("{{") {
            out.push('{');
            rest = t;
            continue;
        }
        match tail.find('}') {
            Some(end) => {
                out.push_str(value);
                rest = &tail[end + 1..];
            }
            None => {
                out.push_str(tail);
                rest = "";
            }
        }
    }
    out.push_str(rest);
    out
}

/// A value-dependent particle written straight after a template, if any.
fn bare_particle(ko: &str) -> Option<&'static str> {
    ko.match_indices('}').find_map(|(i, _)| {
        let after = &ko[i + 1..];
        BARE.into_iter().find(|p| {
            after.strip_prefix(p).is_some_and(|t| {
                t.chars()
                    .next()
                    .is_none_or(|c| c.is_whitespace() || ".,)]:;".contains(c))
            })
        })
    })
}

#[test]
fn no_particle_in_a_lesson_depends_on_a_value_it_does_not_see() {
    let (lessons, errors) = parse_all(embedded());
    assert!(errors.is_empty(), "{errors:?}");
    let mut problems = Vec::new();
    let mut texts = 0;
    for l in &lessons {
        for (at, text) in student_texts(&l.lesson) {
            let Text::ByLanguage(m) = text else { continue };
            let Some(ko) = m.get("ko") else { continue };
            texts += 1;
            if let Some(p) = bare_particle(ko) {
                problems.push(format!(
                    "{}, {at}: '{p}' right after a template: {ko}",
                    l.lesson.id
                ));
            }
            for v in VALUES {
                let shown = resolve(&filled(ko, v));
                if let Some(pair) = PAIRS.into_iter().find(|p| shown.contains(p)) {
                    problems.push(format!(
                        "{}, {at}: {pair} left with {v}: {shown}",
                        l.lesson.id
                    ));
                }
            }
        }
    }
    assert!(texts > 500, "only {texts} Korean texts");
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn the_check_sees_a_bare_particle_and_resolves_a_pair() {
    assert_eq!(bare_particle("u = {u}는 축입니다"), Some("는"));
    assert_eq!(bare_particle("{u}번 키, {n}개"), None);
    assert_eq!(resolve(&filled("{u}와(과) {v}", "90")), "90과 90");
    assert_eq!(resolve(&filled("{u}와(과) {v}", "q")), "q와 q");
}
