//! Texts a student reads: English present, languages only `en` and `ko`, every `$…$`
//! formula parses, and what a formula says holds:
//!
//! - a formula that is an equation or its negation (`$det(S) == sx*sy*sz$`, `=`, `!=`,
//!   `≠`) is proved as a claim is, at samples of the params and vars (and the exercise's
//!   data, in an exercise's texts);
//! - any other formula must read only names the lesson has (params, vars, defs, the
//!   exercise's given data, constants), so a slip such as `$(1 - sz) * cz$` for a lesson
//!   without `cz` is found;
//! - a `{template}` names a given datum or a param of the lesson, and appears only in an
//!   exercise's texts (the prompt, hints, solution, feedback), the only ones filled in;
//! - a Korean text carries the same `$…$` formulas (in any order) and the same templates
//!   as its English text, so a translation cannot state another formula or a fixed number.

use std::collections::BTreeMap;

use super::*;
use crate::expr::ExprKind;
use crate::expr::ast::BinOp;
use crate::expr::suggest::closest;

/// The languages a text may be written in.
pub const LANGUAGES: &[&str] = &["en", "ko"];

/// Where texts are filled with templates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Templates {
    /// An exercise's texts: `{name}` of a given datum or a param is filled in.
    Filled,
    /// Any other text: shown as written, so `{name}` would reach the student literally.
    Literal,
}

/// The `{name}` templates of `s` (`{{` and `}}` are braces), in order.
pub fn templates(s: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let mut rest = s;
    while let Some(i) = rest.find(['{', '}']) {
        let tail = &rest[i..];
        if tail.starts_with("{{") || tail.starts_with("}}") {
            rest = &tail[2..];
            continue;
        }
        if let Some(t) = tail.strip_prefix('{')
            && let Some(end) = t.find('}')
        {
            let name = &t[..end];
            if !name.is_empty() && name.chars().all(|c| c.is_alphanumeric() || c == '_') {
                out.push(name);
                rest = &t[end + 1..];
                continue;
            }
        }
        rest = &tail[1..];
    }
    out
}

/// The formulas of `s` with their spacing removed, sorted (a translation may move them).
fn formula_set(s: &str) -> Vec<String> {
    let mut out: Vec<String> = formula_spans(s)
        .unwrap_or_default()
        .into_iter()
        .map(|(_, f)| f.chars().filter(|c| !c.is_whitespace()).collect())
        .collect();
    out.sort();
    out
}

impl Checker<'_> {
    /// The byte offset in the file of `needle` inside the string at `path` (the string's
    /// start when the needle is not found as written, e.g. after an escape).
    fn offset_in(&self, path: &[Key<'_>], needle: &str) -> Option<usize> {
        let span = self.doc.as_ref()?.span(path)?;
        let raw = self.loaded.source.text.get(span.clone())?;
        Some(span.start + raw.find(needle).unwrap_or(0))
    }

    /// A diagnostic at `needle` inside the string at `path`, else at the first textual
    /// occurrence of `fallback`.
    fn in_string_error(&mut self, path: &[Key<'_>], needle: &str, fallback: &str, message: String) {
        match self.offset_in(path, needle) {
            Some(at) => self.error_at(at, message),
            None => self.text_error(fallback, message),
        }
    }

    /// Every check of one text (see the module's note); `path` is where it is in the file.
    pub(super) fn text(&mut self, t: &Text, what: &str, path: &[Key<'_>], templates: Templates) {
        if !t.has_english() {
            self.path_error(
                path,
                what,
                format!("{what} has no English text (add en = \"…\")"),
            );
        }
        let by: Vec<(Option<&str>, &str)> = match t {
            Text::Plain(s) => vec![(None, s.as_str())],
            Text::ByLanguage(m) => m
                .iter()
                .map(|(l, s)| (Some(l.as_str()), s.as_str()))
                .collect(),
        };
        for (lang, s) in &by {
            let mut at: Vec<Key<'_>> = path.to_vec();
            if let Some(l) = lang {
                at.push(Key::Name(l));
                if !LANGUAGES.contains(l) {
                    let near = closest(l, LANGUAGES.iter().copied())
                        .unwrap_or(if l.starts_with('e') { "en" } else { "ko" });
                    let hint = format!(" — did you mean `{near}`?");
                    self.key_error(
                        &at,
                        s,
                        format!(
                            "{what}: unknown language `{l}`{hint} (texts are written in en and ko)"
                        ),
                    );
                    continue;
                }
            }
            // A formula is proved once, in English (a translation keeps the same formulas).
            let prove = lang.is_none_or(|l| l == "en");
            self.prose(s, what, &at, templates, prove);
        }
        if let Text::ByLanguage(m) = t
            && let (Some(en), Some(ko)) = (m.get("en"), m.get("ko"))
        {
            let mut at = path.to_vec();
            at.push(Key::Name("ko"));
            self.same_as_english(en, ko, what, &at);
        }
    }

    /// One language's string: its formulas and templates.
    fn prose(&mut self, s: &str, what: &str, at: &[Key<'_>], filled: Templates, prove: bool) {
        let spans = match formula_spans(s) {
            Ok(spans) => spans,
            Err(i) => {
                self.in_string_error(
                    at,
                    &s[i..],
                    s,
                    format!(
                        "{what}: unclosed '$' at character {}",
                        s[..i].chars().count() + 1
                    ),
                );
                return;
            }
        };
        for name in templates(s) {
            let known = self.given.iter().any(|g| g == name)
                || self.lesson.params.iter().any(|p| p.name == name);
            let message = match filled {
                Templates::Literal => format!(
                    "{what}: {{{name}}} is only filled in an exercise's prompt, hints, solution and feedback; here the student would read it as written (write {{{{ for a brace)"
                ),
                Templates::Filled if known => continue,
                Templates::Filled => {
                    let mut names: Vec<&str> = self.given.iter().map(String::as_str).collect();
                    names.extend(self.lesson.params.iter().map(|p| p.name.as_str()));
                    let hint = closest(name, names.iter().copied())
                        .map(|c| format!(" — did you mean {{{c}}}?"))
                        .unwrap_or_default();
                    format!(
                        "{what}: {{{name}}} is no given datum or param of this exercise{hint}, so the student would read it as written (templates: {})",
                        if names.is_empty() {
                            "none".to_string()
                        } else {
                            names.join(", ")
                        }
                    )
                }
            };
            self.in_string_error(at, &format!("{{{name}}}"), s, message);
        }
        for (_, f) in spans {
            let needle = format!("${f}$");
            // Templates inside a formula are filled with the first variant's data.
            let written = self.data.first().map_or_else(
                || f.to_string(),
                |d| d.render(f, crate::lesson::given::Written::Source),
            );
            let parsed = parse(&written);
            if let Err(e) = &parsed {
                self.in_string_error(
                    at,
                    &needle,
                    s,
                    format!(
                        "{what}: the formula ${f}$ does not parse: {}",
                        e.message.en()
                    ),
                );
                continue;
            }
            if !prove || !templates(&written).is_empty() {
                continue;
            }
            let Some(offset) = self.offset_in(at, &needle) else {
                continue;
            };
            // A formula placed at its `$`, as a claim is placed at its opening quote.
            let formula = Formula {
                text: written,
                span: offset..offset + needle.len(),
                parsed,
            };
            let what = format!("{what}: ${f}$");
            let equation = matches!(
                formula.parsed.as_ref().map(|e| &e.kind),
                Ok(ExprKind::Binary(BinOp::Eq | BinOp::NotEq, _, _))
            );
            if equation {
                self.claim(&formula, &what);
            } else {
                self.known_names(&formula, &what, true);
            }
        }
    }

    /// A Korean text states the English text's formulas and templates.
    fn same_as_english(&mut self, en: &str, ko: &str, what: &str, at: &[Key<'_>]) {
        let (fe, fk) = (formula_set(en), formula_set(ko));
        if fe != fk {
            let missing = difference(&fe, &fk);
            let extra = difference(&fk, &fe);
            self.path_error(
                at,
                ko,
                format!(
                    "{what}: the Korean text's formulas differ from the English text's (missing in Korean: {}; only in Korean: {}); a translation keeps every $…$ formula as it is",
                    listed(&missing),
                    listed(&extra)
                ),
            );
        }
        let count = |s: &str| {
            let mut m: BTreeMap<String, usize> = BTreeMap::new();
            for t in templates(s) {
                *m.entry(format!("{{{t}}}")).or_default() += 1;
            }
            m
        };
        let (te, tk) = (count(en), count(ko));
        let te: Vec<String> = te.keys().cloned().collect();
        let tk: Vec<String> = tk.keys().cloned().collect();
        if te != tk {
            self.path_error(
                at,
                ko,
                format!(
                    "{what}: the Korean text's templates differ from the English text's (missing in Korean: {}; only in Korean: {}); write each datum as its template, never as one student's number",
                    listed(&difference(&te, &tk)),
                    listed(&difference(&tk, &te))
                ),
            );
        }
    }
}

/// What `a` has that `b` has not (counting repeats).
fn difference(a: &[String], b: &[String]) -> Vec<String> {
    let mut rest: Vec<&String> = b.iter().collect();
    let mut out = Vec::new();
    for x in a {
        match rest.iter().position(|y| *y == x) {
            Some(i) => {
                rest.remove(i);
            }
            None => out.push(x.clone()),
        }
    }
    out
}

fn listed(xs: &[String]) -> String {
    if xs.is_empty() {
        "none".into()
    } else {
        xs.iter()
            .map(|x| {
                if x.starts_with('{') {
                    x.clone()
                } else {
                    format!("${x}$")
                }
            })
            .collect::<Vec<_>>()
            .join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn templates_are_names_in_braces() {
        assert_eq!(templates("A = {a_s}, {{x}} and {1, 2} {u}"), ["a_s", "u"]);
        assert_eq!(templates("{ }"), Vec::<&str>::new());
    }

    #[test]
    fn formulas_compare_as_sets_without_spacing() {
        assert_eq!(
            formula_set("$a + b$ then $c$"),
            formula_set("$c$ 다음 $a+b$")
        );
        assert_ne!(formula_set("$a + b$"), formula_set("$a - b$"));
        assert_eq!(
            difference(&["x".into(), "y".into()], &["y".into()]),
            vec!["x".to_string()]
        );
    }
}
