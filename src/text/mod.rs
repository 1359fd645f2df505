//! The interface's own words, one catalogue per part of the program, in every language
//! the tutor speaks.
//!
//! A message is a [`Msg`]: its English and Korean texts side by side, written with the
//! [`catalogue!`] macro. Both texts are required fields, so a message without Korean does
//! not compile; `tests` below hold that every Korean text is Korean (Hangul, no English
//! words beyond the names the interface keeps, such as key names) and names the same
//! `{placeholders}` as the English one.
//!
//! Layers below the interface (`expr`, `check`, `lesson`) do not know the student's
//! language: they return a [`Said`], the sentence in every language, and the screen picks
//! one. This module depends on nothing else in the crate, so every layer may use it.
//!
//! English rules of number and article live here, not in the code that calls: a count is
//! said with a [`Plural`], whose forms each language writes whole.

pub mod particle;
mod said;

pub use said::Said;

/// The English words a Korean text may keep: key names, the interpolation methods, file
/// formats and the program's own name (the catalogues' tests and the Korean screens'
/// check hold Korean texts to this).
pub const KEPT_WORDS: &[&str] = &[
    "Enter",
    "Esc",
    "Tab",
    "Shift",
    "Ctrl",
    "Alt",
    "Space",
    "Backspace",
    "Delete",
    "Home",
    "End",
    "PgUp",
    "PgDn",
    "PgUp/Dn",
    "F1",
    "LERP",
    "SLERP",
    "SQUAD",
    "TOML",
    "JSON",
    "CSV",
    "SSH",
    "gimbal",
    "deg",
    "rad",
    "NaN",
    "ASCII",
    "UTF",
    "TERM",
    "LANG",
];

/// A language of the interface.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Lang {
    #[default]
    En,
    Ko,
}

impl Lang {
    /// Every language, in the order [`Said`] keeps its texts.
    pub const ALL: [Lang; 2] = [Lang::En, Lang::Ko];

    /// The language of a code (`"ko"`, `"ko_KR.UTF-8"`); English for any other.
    pub fn of(code: &str) -> Lang {
        if code.get(..2).is_some_and(|p| p.eq_ignore_ascii_case("ko")) {
            Lang::Ko
        } else {
            Lang::En
        }
    }

    /// The two-letter code, as lesson texts and progress files write it.
    pub fn code(self) -> &'static str {
        match self {
            Lang::En => "en",
            Lang::Ko => "ko",
        }
    }

    fn index(self) -> usize {
        self as usize
    }
}

/// One message in every language. `{name}` in a text is a placeholder that
/// [`Msg::with`] fills.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Msg {
    pub en: &'static str,
    pub ko: &'static str,
}

impl Msg {
    /// The text in `lang`, placeholders unfilled.
    pub const fn get(self, lang: Lang) -> &'static str {
        match lang {
            Lang::En => self.en,
            Lang::Ko => self.ko,
        }
    }

    /// The message in every language, for a layer that does not know the student's.
    pub fn said(self) -> Said {
        Said::from_fn(|lang| self.get(lang).to_string())
    }

    /// The text in `lang` with each `{name}` replaced by its value; in Korean a particle pair
    /// after it (`{path}은(는)`) takes the value's form ([`particle::resolve`]).
    pub fn fill(self, lang: Lang, args: &[(&str, &dyn std::fmt::Display)]) -> String {
        let filled = fill(self.get(lang), args);
        match lang {
            Lang::Ko => particle::resolve(&filled),
            Lang::En => filled,
        }
    }

    /// [`Msg::fill`] in every language.
    pub fn with(self, args: &[(&str, &dyn std::fmt::Display)]) -> Said {
        Said::from_fn(|lang| self.fill(lang, args))
    }
}

/// A message about a count, written whole for one and for more than one (Korean writes
/// both the same; English `1 try`, `2 tries`). `{n}` is the count.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Plural {
    pub one: Msg,
    pub other: Msg,
}

impl Plural {
    /// The form for `n`, with `{n}` and the other placeholders filled.
    pub fn fill(self, lang: Lang, n: usize, args: &[(&str, &dyn std::fmt::Display)]) -> String {
        let form = if n == 1 { self.one } else { self.other };
        let mut all: Vec<(&str, &dyn std::fmt::Display)> = vec![("n", &n)];
        all.extend_from_slice(args);
        form.fill(lang, &all)
    }

    /// [`Plural::fill`] in every language.
    pub fn with(self, n: usize, args: &[(&str, &dyn std::fmt::Display)]) -> Said {
        Said::from_fn(|lang| self.fill(lang, n, args))
    }
}

/// `text` with each `{name}` of `args` replaced by its value; other braces are kept.
fn fill(text: &str, args: &[(&str, &dyn std::fmt::Display)]) -> String {
    let mut out = String::with_capacity(text.len() + 16);
    let mut rest = text;
    while let Some(open) = rest.find('{') {
        out.push_str(&rest[..open]);
        let after = &rest[open + 1..];
        let named = after.find('}').and_then(|close| {
            let name = &after[..close];
            args.iter()
                .find(|(n, _)| *n == name)
                .map(|(_, v)| (close, v.to_string()))
        });
        match named {
            Some((close, value)) => {
                out.push_str(&value);
                rest = &after[close + 1..];
            }
            None => {
                out.push('{');
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

/// Declares a catalogue: each `NAME = "English" / "Korean";` becomes a `pub const NAME: Msg`;
/// `NAME = "one" / "하나" | "other" / "여럿";` (a count's two forms) a `pub const NAME: Plural`;
/// and `all()` lists every text for the catalogue's tests.
macro_rules! catalogue {
    ($( $(#[$doc:meta])* $name:ident = $en:literal / $ko:literal $(| $en2:literal / $ko2:literal)? ;)+) => {
        $( $crate::text::catalogue!(@one $(#[$doc])* $name, $en, $ko $(, $en2, $ko2)?); )+

        /// Every text of this catalogue, by name (a plural's two forms under one name).
        #[cfg(test)]
        pub fn all() -> Vec<(&'static str, $crate::text::Msg)> {
            let all: &[&[(&'static str, $crate::text::Msg)]] = &[$(
                &[
                    (stringify!($name), $crate::text::Msg { en: $en, ko: $ko }),
                    $( (stringify!($name), $crate::text::Msg { en: $en2, ko: $ko2 }), )?
                ],
            )+];
            all.concat()
        }
    };
    (@one $(#[$doc:meta])* $name:ident, $en:literal, $ko:literal) => {
        $(#[$doc])*
        pub const $name: $crate::text::Msg = $crate::text::Msg { en: $en, ko: $ko };
    };
    (@one $(#[$doc:meta])* $name:ident, $en1:literal, $ko1:literal, $en:literal, $ko:literal) => {
        $(#[$doc])*
        pub const $name: $crate::text::Plural = $crate::text::Plural {
            one: $crate::text::Msg { en: $en1, ko: $ko1 },
            other: $crate::text::Msg { en: $en, ko: $ko },
        };
    };
}
pub(crate) use catalogue;

pub mod answer;
pub mod board;
pub mod check;
pub mod cli;
pub mod expr;
pub mod keys;
pub mod notice;
pub mod open;
pub mod serve;
pub mod ui;

/// Every catalogue's messages, for the tests that hold the Korean texts to their rules.
#[cfg(test)]
fn every_message() -> Vec<(&'static str, Msg)> {
    [
        answer::all(),
        board::all(),
        check::all(),
        cli::all(),
        expr::all(),
        keys::all(),
        notice::all(),
        open::all(),
        serve::all(),
        ui::all(),
    ]
    .concat()
}

#[cfg(test)]
mod tests;
