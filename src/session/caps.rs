//! What the terminal and the environment allow, decided from plain values so that it
//! can be tested: UTF-8 or not, colours or not, a usable terminal or not.

use crate::text::{Lang, notice};

/// How the tutor should draw, from the environment.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Caps {
    /// Unicode text and Braille wireframes (else ASCII only).
    pub unicode: bool,
    /// Colours (off when `NO_COLOR` is set to anything non-empty).
    pub colors: bool,
    /// The language of lesson texts, from the locale (`en` when unknown, and always `en` in
    /// ASCII: other languages' scripts have no ASCII spelling).
    pub lang: String,
    /// The terminal's background, for colours that read on it.
    pub background: Background,
}

/// A terminal's background: the palette is written for dark ones, and recoloured for
/// light ones (see `view::theme::on_light`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Background {
    #[default]
    Dark,
    Light,
}

/// The background `COLORFGBG` names (`"0;15"`, or `"0;default;15"`: its last field is the
/// background's colour number): light for 7 (white) and 15 (bright white), else dark, and
/// dark when it is unset or unreadable (most terminals do not set it).
pub fn background(colorfgbg: Option<&str>) -> Background {
    match colorfgbg.and_then(|v| v.rsplit(';').next()?.trim().parse::<u8>().ok()) {
        Some(7 | 15) => Background::Light,
        _ => Background::Dark,
    }
}

/// The locale that decides the character set: the first non-empty of `LC_ALL`,
/// `LC_CTYPE`, `LANG` (POSIX order); `None` means the "C" locale.
pub fn locale(lc_all: Option<&str>, lc_ctype: Option<&str>, lang: Option<&str>) -> Option<String> {
    [lc_all, lc_ctype, lang]
        .into_iter()
        .flatten()
        .find(|v| !v.is_empty())
        .map(str::to_string)
}

/// Whether a locale name says UTF-8 (`en_US.UTF-8`, `C.utf8`).
pub fn is_utf8(locale: Option<&str>) -> bool {
    locale.is_some_and(|l| {
        let l = l.to_ascii_lowercase();
        l.contains("utf-8") || l.contains("utf8")
    })
}

/// The language part of a locale name: `ko_KR.UTF-8` → `ko`; `en` for `C`, `POSIX` or none.
pub fn language(locale: Option<&str>) -> String {
    let head: String = locale
        .unwrap_or("")
        .chars()
        .take_while(char::is_ascii_alphabetic)
        .collect::<String>()
        .to_ascii_lowercase();
    if head.len() == 2 || head.len() == 3 {
        head
    } else {
        "en".into()
    }
}

/// The language the texts are shown in: `asked` (`--lang`), else `GIMBAL_LANG`, else the
/// locale's for messages (the first non-empty of `LC_ALL`, `LC_MESSAGES`, `LANG`), `en`
/// when none says. `var` reads the environment (the process's, or an SSH client's).
pub fn chosen_language(asked: Option<&str>, var: impl Fn(&str) -> Option<String>) -> String {
    if let Some(l) = asked.filter(|l| !l.is_empty()) {
        return l.to_string();
    }
    if let Some(l) = var("GIMBAL_LANG").filter(|l| !l.trim().is_empty()) {
        return language(Some(l.trim()));
    }
    let messages = ["LC_ALL", "LC_MESSAGES", "LANG"]
        .into_iter()
        .filter_map(&var)
        .find(|v| !v.is_empty());
    language(messages.as_deref())
}

/// The language for a script (`gimbal replay`, `gimbal test`): `asked`, else
/// `GIMBAL_LANG`, else English — never the locale, so that a script's screens repeat.
pub fn script_language(asked: Option<&str>, var: impl Fn(&str) -> Option<String>) -> String {
    chosen_language(asked, |n| if n == "GIMBAL_LANG" { var(n) } else { None })
}

/// Whether `TERM` names a terminal the tutor cannot draw on.
pub fn is_dumb(term: Option<&str>) -> bool {
    matches!(term, Some("dumb"))
}

/// Why a `TERM=dumb` terminal is refused, for [`refusal`].
pub const DUMB: &str = notice::DUMB_TERMINAL.en;

/// The line that refuses a terminal the tutor cannot use, `why` saying what is wrong
/// with it (the local tutor and the SSH server say the same).
pub fn refusal(why: &str) -> String {
    refusal_in(Lang::En, why)
}

/// [`refusal`] in `lang`.
pub fn refusal_in(lang: Lang, why: &str) -> String {
    notice::NEEDS_TERMINAL.fill(lang, &[("why", &why)])
}

/// Whether `TERM` names a terminal whose character set has no box drawing or Braille
/// (the DEC VT terminals, the Linux console's default font): the tutor draws in ASCII.
pub fn ascii_terminal(term: Option<&str>) -> bool {
    matches!(
        term,
        Some("vt52" | "vt100" | "vt102" | "vt220" | "vt320" | "linux" | "ansi")
    )
}

impl Caps {
    /// From the values of the environment variables; `ascii` forces ASCII. The
    /// background is dark (see [`Caps::from_env`]).
    pub fn decide(ascii: bool, no_color: Option<&str>, locale: Option<&str>) -> Self {
        let unicode = !ascii && is_utf8(locale);
        Caps {
            unicode,
            colors: no_color.is_none_or(str::is_empty),
            lang: if unicode {
                language(locale)
            } else {
                "en".into()
            },
            background: Background::Dark,
        }
    }

    /// From this process's environment; the background is `chosen` (`--background`), else
    /// what `COLORFGBG` says.
    pub fn from_env(ascii: bool, chosen: Option<Background>) -> Self {
        Caps::from_vars(ascii, |n| std::env::var(n).ok(), chosen)
    }

    /// From the environment variables `var` gives (this process's, or those an SSH client
    /// sent): the locale, `NO_COLOR`, `COLORFGBG`, and `TERM` (ASCII for the terminals of
    /// [`ascii_terminal`]); the background is `chosen`, else what `COLORFGBG` says.
    pub fn from_vars(
        ascii: bool,
        var: impl Fn(&str) -> Option<String>,
        chosen: Option<Background>,
    ) -> Self {
        let (all, ctype, lang) = (var("LC_ALL"), var("LC_CTYPE"), var("LANG"));
        let loc = locale(all.as_deref(), ctype.as_deref(), lang.as_deref());
        let ascii = ascii || ascii_terminal(var("TERM").as_deref());
        let decided = Caps::decide(ascii, var("NO_COLOR").as_deref(), loc.as_deref());
        Caps {
            background: chosen.unwrap_or_else(|| background(var("COLORFGBG").as_deref())),
            // ASCII shows the English texts: other scripts have no ASCII spelling.
            lang: if decided.unicode {
                chosen_language(None, &var)
            } else {
                "en".into()
            },
            ..decided
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_locale_decides_unicode() {
        let l = locale(None, Some(""), Some("de_DE.UTF-8"));
        assert_eq!(l.as_deref(), Some("de_DE.UTF-8"));
        assert!(is_utf8(l.as_deref()));
        let c = locale(Some("C"), None, Some("en_US.UTF-8"));
        assert!(!is_utf8(c.as_deref()), "LC_ALL wins");
        assert!(!is_utf8(None));
        assert!(is_utf8(Some("C.utf8")));
        let caps = Caps::decide(false, None, Some("ko_KR.UTF-8"));
        assert_eq!(
            (caps.unicode, caps.colors, caps.lang.as_str()),
            (true, true, "ko")
        );
        let caps = Caps::decide(true, Some("1"), Some("en_US.UTF-8"));
        assert!(!caps.unicode && !caps.colors);
        // ASCII mode shows the English texts, whatever the locale's language.
        assert_eq!(Caps::decide(true, None, Some("ko_KR.UTF-8")).lang, "en");
        assert_eq!(Caps::decide(false, None, Some("ko_KR.eucKR")).lang, "en");
        assert!(
            Caps::decide(false, Some(""), None).colors,
            "an empty NO_COLOR is unset"
        );
        assert_eq!(language(Some("POSIX")), "en");
        assert_eq!(language(Some("C.UTF-8")), "en");
    }

    #[test]
    fn colorfgbg_names_a_light_background() {
        assert_eq!(background(Some("0;15")), Background::Light);
        assert_eq!(background(Some("0;default;7")), Background::Light);
        assert_eq!(background(Some("15;0")), Background::Dark);
        assert_eq!(background(Some("default;default")), Background::Dark);
        assert_eq!(background(Some("")), Background::Dark);
        assert_eq!(background(None), Background::Dark);
    }

    #[test]
    fn vt_terminals_draw_in_ascii() {
        let vars = |term: &'static str| {
            move |n: &str| match n {
                "TERM" => Some(term.to_string()),
                "LANG" => Some("en_US.UTF-8".to_string()),
                _ => None,
            }
        };
        assert!(!Caps::from_vars(false, vars("vt100"), None).unicode);
        assert!(!Caps::from_vars(false, vars("linux"), None).unicode);
        assert!(Caps::from_vars(false, vars("xterm-256color"), None).unicode);
        assert!(!ascii_terminal(None));
    }

    #[test]
    fn dumb_terminals() {
        assert!(is_dumb(Some("dumb")));
        assert!(!is_dumb(Some("xterm-256color")));
        assert!(!is_dumb(None));
    }
}
