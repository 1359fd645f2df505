//! Text fields that are a plain string or a table by language (`{ en = "…", ko = "…" }`).

use std::borrow::Cow;
use std::collections::BTreeMap;

use schemars::{JsonSchema, Schema, SchemaGenerator};
use serde::{Deserialize, Deserializer};

/// Prose in one or more languages; English is required (the validator checks it).
#[derive(Debug, Clone, PartialEq, Deserialize, JsonSchema)]
#[serde(untagged)]
pub enum Text {
    Plain(String),
    ByLanguage(Languages),
}

/// A text's languages and their texts, sorted by language, read like a map (`get`,
/// `iter`) and written in a lesson as a table. A short list rather than a `BTreeMap`,
/// whose smallest node holds eleven entries (544 bytes for the two a text has): the
/// tutor keeps every lesson's texts, about a thousand of them.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Languages(Vec<(String, String)>);

impl Languages {
    /// The text in `lang`.
    pub fn get(&self, lang: &str) -> Option<&String> {
        self.0.iter().find(|(l, _)| l == lang).map(|(_, t)| t)
    }

    /// Whether there is a text in `lang`.
    pub fn contains_key(&self, lang: &str) -> bool {
        self.get(lang).is_some()
    }

    /// Each language and its text, in the order of the languages.
    pub fn iter(&self) -> impl Iterator<Item = (&String, &String)> {
        self.0.iter().map(|(l, t)| (l, t))
    }

    /// The texts, in the order of their languages.
    pub fn values(&self) -> impl Iterator<Item = &String> {
        self.0.iter().map(|(_, t)| t)
    }
}

/// As a map collects: sorted by language, a language given twice keeping its last text.
impl FromIterator<(String, String)> for Languages {
    fn from_iter<I: IntoIterator<Item = (String, String)>>(iter: I) -> Self {
        let map: BTreeMap<String, String> = iter.into_iter().collect();
        Languages(map.into_iter().collect())
    }
}

impl<const N: usize> From<[(String, String); N]> for Languages {
    fn from(entries: [(String, String); N]) -> Self {
        entries.into_iter().collect()
    }
}

/// Read as the table it is written as (a language given twice is the TOML parser's error).
impl<'de> Deserialize<'de> for Languages {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        BTreeMap::<String, String>::deserialize(d).map(|m| Languages(m.into_iter().collect()))
    }
}

/// The schema of the table (`lesson.schema.json` is unchanged).
impl JsonSchema for Languages {
    fn inline_schema() -> bool {
        <BTreeMap<String, String>>::inline_schema()
    }

    fn schema_name() -> Cow<'static, str> {
        <BTreeMap<String, String>>::schema_name()
    }

    fn schema_id() -> Cow<'static, str> {
        <BTreeMap<String, String>>::schema_id()
    }

    fn json_schema(generator: &mut SchemaGenerator) -> Schema {
        <BTreeMap<String, String>>::json_schema(generator)
    }
}

impl Default for Text {
    fn default() -> Self {
        Text::Plain(String::new())
    }
}

impl Text {
    /// The text in `lang`, falling back to English.
    pub fn get(&self, lang: &str) -> &str {
        match self {
            Text::Plain(s) => s,
            Text::ByLanguage(m) => m
                .get(lang)
                .or_else(|| m.get("en"))
                .map_or("", String::as_str),
        }
    }

    /// The English text.
    pub fn en(&self) -> &str {
        self.get("en")
    }

    /// True when English is present (a plain string counts as English).
    pub fn has_english(&self) -> bool {
        match self {
            Text::Plain(_) => true,
            Text::ByLanguage(m) => m.contains_key("en"),
        }
    }

    /// Every language's text, for checks that look at all of them.
    pub fn all(&self) -> Vec<&str> {
        match self {
            Text::Plain(s) => vec![s.as_str()],
            Text::ByLanguage(m) => m.values().map(String::as_str).collect(),
        }
    }
}

/// The `$…$` formula spans of a prose text: (byte range of the inner text, the inner text).
/// An unclosed `$` is reported as `Err(offset)`.
pub fn formula_spans(text: &str) -> Result<Vec<(std::ops::Range<usize>, &str)>, usize> {
    let mut out = Vec::new();
    let mut rest = 0;
    while let Some(open) = text[rest..].find('$') {
        let start = rest + open + 1;
        let Some(close) = text[start..].find('$') else {
            return Err(rest + open);
        };
        out.push((start..start + close, &text[start..start + close]));
        rest = start + close + 1;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn languages_fall_back_to_english() {
        let t: Text =
            toml::from_str::<BTreeMap<String, Text>>("t = { en = \"hi\", ko = \"안녕\" }").unwrap()
                ["t"]
                .clone();
        assert_eq!(t.get("ko"), "안녕");
        assert_eq!(t.get("fr"), "hi");
        assert!(t.has_english());
        assert!(!Text::ByLanguage(Languages::from([("ko".into(), "x".into())])).has_english());
    }

    #[test]
    fn formula_markup() {
        let s = "Turn by $theta$ about $[0, 0, 1]$.";
        let f = formula_spans(s).unwrap();
        assert_eq!(
            f.iter().map(|(_, t)| *t).collect::<Vec<_>>(),
            vec!["theta", "[0, 0, 1]"]
        );
        assert_eq!(&s[f[0].0.clone()], "theta");
        assert_eq!(formula_spans("a $b"), Err(2));
    }
}
