//! A sentence in every language: what a layer that does not know the student's language
//! returns (an error of the expression language, a checker's verdict), for the screen to
//! pick from.

use super::Lang;

/// One text per language of [`Lang::ALL`].
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Said([String; Lang::ALL.len()]);

impl Said {
    /// The text `text(lang)` in each language.
    pub fn from_fn(mut text: impl FnMut(Lang) -> String) -> Said {
        Said(Lang::ALL.map(&mut text))
    }

    /// A text that reads the same in every language (a formula, a name, a number).
    pub fn same(text: impl Into<String>) -> Said {
        let text = text.into();
        Said::from_fn(|_| text.clone())
    }

    /// The text in `lang`.
    pub fn get(&self, lang: Lang) -> &str {
        &self.0[lang.index()]
    }

    /// The English text (for logs, JSON and author-facing reports).
    pub fn en(&self) -> &str {
        self.get(Lang::En)
    }

    /// Whether every language's text is empty.
    pub fn is_empty(&self) -> bool {
        self.0.iter().all(String::is_empty)
    }

    /// This text, then `sep`, then `other`, in each language; an empty side is left out
    /// with its separator.
    pub fn then(&self, sep: &str, other: &Said) -> Said {
        Said::from_fn(|lang| match (self.get(lang), other.get(lang)) {
            ("", b) => b.to_string(),
            (a, "") => a.to_string(),
            (a, b) => format!("{a}{sep}{b}"),
        })
    }

    /// Each language's text changed by `f` (given the language).
    pub fn map(&self, mut f: impl FnMut(Lang, &str) -> String) -> Said {
        Said::from_fn(|lang| f(lang, self.get(lang)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::text::Msg;

    #[test]
    fn each_language_keeps_its_own_text_and_joins_leave_out_empty_sides() {
        let a = Msg {
            en: "wrong",
            ko: "틀렸습니다",
        }
        .said();
        let b = Said::same("(1, 2)");
        let joined = a.then(": ", &b);
        assert_eq!(joined.get(Lang::En), "wrong: (1, 2)");
        assert_eq!(joined.get(Lang::Ko), "틀렸습니다: (1, 2)");
        assert_eq!(Said::default().then(" ", &b).get(Lang::Ko), "(1, 2)");
        assert!(Said::default().is_empty() && !b.is_empty());
        assert_eq!(a.en(), "wrong");
    }
}
