//! Where a value is in a lesson file: the byte span of the value at a key path
//! (`params[1].min`), from a second parse of the TOML that keeps every span. Used for
//! messages about values the typed schema holds without positions (numbers, tests).

use std::ops::Range;

use toml::Spanned;
use toml::de::{DeTable, DeValue};

/// One step of a key path: a table key or an array index.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Key<'a> {
    Name(&'a str),
    Index(usize),
}

/// A lesson file parsed with every span kept.
pub struct Document<'a>(Spanned<DeTable<'a>>);

impl<'a> Document<'a> {
    /// `None` when the text is not TOML.
    pub fn parse(text: &'a str) -> Option<Self> {
        DeTable::parse(text).ok().map(Document)
    }

    /// The value at `path` (`None` when there is no such value): its byte span, and the
    /// table it is, when it is one.
    fn value_at(&self, path: &[Key<'_>]) -> Option<(Range<usize>, Option<&DeTable<'a>>)> {
        let mut at = self.0.span();
        let mut table = Some(self.0.get_ref());
        let mut array: Option<&[Spanned<DeValue<'_>>]> = None;
        for key in path {
            let found = match (*key, table, array) {
                (Key::Name(name), Some(t), _) => t
                    .iter()
                    .find(|(k, _)| &**k.get_ref() == name)
                    .map(|(_, v)| v),
                (Key::Index(i), _, Some(a)) => a.get(i),
                _ => None,
            }?;
            at = found.span();
            (table, array) = match found.get_ref() {
                DeValue::Table(t) => (Some(t), None),
                DeValue::Array(a) => (None, Some(&a[..])),
                _ => (None, None),
            };
        }
        Some((at, table))
    }

    /// The byte span of the value at `path` (`None` when there is no such value).
    pub fn span(&self, path: &[Key<'_>]) -> Option<Range<usize>> {
        self.value_at(path).map(|(at, _)| at)
    }

    /// The byte span of the last key of `path` (`vars.t` → the `t` before `=`), for
    /// messages about a name rather than its value; `None` when there is no such key.
    pub fn key_span(&self, path: &[Key<'_>]) -> Option<Range<usize>> {
        let (Key::Name(last), parent) = path.split_last()? else {
            return None;
        };
        let (_, table) = self.value_at(parent)?;
        table?
            .iter()
            .find(|(k, _)| &**k.get_ref() == *last)
            .map(|(k, _)| k.span())
    }
}

/// The byte span of the value at `path` in the TOML `text` (`None` when the text does not
/// parse or has no such value).
pub fn span(text: &str, path: &[Key<'_>]) -> Option<Range<usize>> {
    Document::parse(text)?.span(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_are_found_through_tables_and_arrays() {
        let text = "a = 1\n[[params]]\nname = \"t\"\nmin = 2\n[[params]]\nmin = 30\n[s]\nx = [4, { y = 5 }]\n";
        let at = |path: &[Key<'_>]| span(text, path).map(|r| &text[r]);
        assert_eq!(at(&[Key::Name("a")]), Some("1"));
        assert_eq!(
            at(&[Key::Name("params"), Key::Index(1), Key::Name("min")]),
            Some("30")
        );
        assert_eq!(
            at(&[
                Key::Name("s"),
                Key::Name("x"),
                Key::Index(1),
                Key::Name("y")
            ]),
            Some("5")
        );
        assert_eq!(at(&[Key::Name("params"), Key::Index(2)]), None);
        assert_eq!(at(&[Key::Name("a"), Key::Name("b")]), None);
        assert_eq!(span("a = ", &[Key::Name("a")]), None);
        let doc = Document::parse(text).unwrap();
        let key = doc.key_span(&[Key::Name("s"), Key::Name("x")]).unwrap();
        assert_eq!(
            (&text[key.clone()], key.start),
            ("x", text.find("x =").unwrap())
        );
        assert_eq!(doc.key_span(&[Key::Name("s"), Key::Name("nope")]), None);
    }
}
