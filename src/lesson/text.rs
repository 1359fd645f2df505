//! Text fields that are a plain string or a table by language (`{ en = "…", ko = "…" }`).

use std::collections::BTreeMap;

use schemars::JsonSchema;
use serde::Deserialize;

/// Prose in one or more languages; English is required (the validator checks it).
#[derive(Debug, Clone, PartialEq, Deserialize, JsonSchema)]
#[serde(untagged)]
pub enum Text {
    Plain(String),
    ByLanguage(BTreeMap<String, String>),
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
        assert!(!Text::ByLanguage(BTreeMap::from([("ko".into(), "x".into())])).has_english());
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
