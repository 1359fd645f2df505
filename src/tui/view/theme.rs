//! Styles and symbols. Colours are the 16 basic ones, never a fixed background or
//! foreground for plain text; they are chosen for a dark background and replaced for a
//! light one (`on_light`, with `--background light` or `COLORFGBG`); without colours
//! (`NO_COLOR`) every meaning is still carried by a symbol or bold.

use std::borrow::Cow;

use ratatui::style::{Color, Modifier, Style};
use ratatui::symbols::border;
use unicode_width::UnicodeWidthChar;

use crate::text::{Lang, Msg};
use crate::tui::ascii::{self, ascii};
use crate::tui::formula::Glyphs;

/// How the app draws text.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Theme {
    /// Colours allowed.
    pub colors: bool,
    /// Unicode or ASCII.
    pub glyphs: Glyphs,
    /// The language of the interface's words (English in ASCII).
    pub lang: Lang,
}

/// The colour that reads on a light background in place of `c`, which the palette chose
/// for a dark one: each light (bright) colour becomes its normal one, cyan becomes blue
/// (cyan on white is faint in most palettes), white and grey become black and dark grey.
/// Backgrounds are left alone (the black-on-yellow of a changed entry reads on both).
pub fn on_light(c: Color) -> Color {
    match c {
        Color::Cyan | Color::LightCyan | Color::LightBlue => Color::Blue,
        Color::LightRed => Color::Red,
        Color::LightGreen => Color::Green,
        Color::LightYellow => Color::Yellow,
        Color::LightMagenta => Color::Magenta,
        Color::White => Color::Black,
        Color::Gray => Color::DarkGray,
        other => other,
    }
}

/// Borders in plain ASCII.
const ASCII_BORDER: border::Set = border::Set {
    top_left: "+",
    top_right: "+",
    bottom_left: "+",
    bottom_right: "+",
    vertical_left: "|",
    vertical_right: "|",
    horizontal_top: "-",
    horizontal_bottom: "-",
};

impl Theme {
    /// A catalogue message in the interface's language.
    pub fn say(&self, msg: Msg) -> &'static str {
        msg.get(self.lang)
    }

    fn color(&self, c: Color, base: Style) -> Style {
        if self.colors { base.fg(c) } else { base }
    }

    /// Plain text.
    pub fn plain(&self) -> Style {
        Style::new()
    }

    /// The title bar: reversed.
    pub fn bar(&self) -> Style {
        Style::new().add_modifier(Modifier::REVERSED)
    }

    /// A section heading.
    pub fn heading(&self) -> Style {
        Style::new().add_modifier(Modifier::BOLD)
    }

    /// The heading of the panel that takes the keys.
    pub fn focused(&self) -> Style {
        self.color(Color::Cyan, Style::new().add_modifier(Modifier::BOLD))
    }

    /// Secondary text.
    pub fn dim(&self) -> Style {
        Style::new().add_modifier(Modifier::DIM)
    }

    /// A formula in prose.
    pub fn formula(&self) -> Style {
        self.color(Color::Cyan, Style::new())
    }

    /// Right, done.
    pub fn good(&self) -> Style {
        self.color(Color::Green, Style::new().add_modifier(Modifier::BOLD))
    }

    /// Wrong.
    pub fn bad(&self) -> Style {
        self.color(Color::Red, Style::new().add_modifier(Modifier::BOLD))
    }

    /// Not graded, a warning (magenta: yellow text fades on a light background).
    pub fn caution(&self) -> Style {
        self.color(Color::Magenta, Style::new().add_modifier(Modifier::BOLD))
    }

    /// A key name in hints.
    pub fn key(&self) -> Style {
        self.color(Color::Cyan, Style::new().add_modifier(Modifier::BOLD))
    }

    /// The selected row of a list.
    pub fn selected(&self) -> Style {
        Style::new().add_modifier(Modifier::REVERSED)
    }

    /// A hint or the solution.
    pub fn hint(&self) -> Style {
        self.color(Color::Magenta, Style::new())
    }

    /// Borders of windows.
    pub fn border(&self) -> border::Set<'static> {
        match self.glyphs {
            Glyphs::Unicode => border::PLAIN,
            Glyphs::Ascii => ASCII_BORDER,
        }
    }

    /// The horizontal rule of section headings.
    pub fn rule(&self) -> &'static str {
        self.pick("─", "-")
    }

    /// `unicode` or `ascii`, by the glyphs in use.
    pub fn pick(&self, unicode: &'static str, ascii: &'static str) -> &'static str {
        match self.glyphs {
            Glyphs::Unicode => unicode,
            Glyphs::Ascii => ascii,
        }
    }

    /// Text from a lesson, in ASCII when the terminal needs it.
    pub fn text<'a>(&self, s: &'a str) -> Cow<'a, str> {
        match self.glyphs {
            Glyphs::Ascii if !s.is_ascii() => Cow::Owned(ascii(s)),
            _ => Cow::Borrowed(s),
        }
    }

    /// What an editor shows as drawn, and the cursor's column in it, from the editor's
    /// window (its text and the cursor's column there): in ASCII a pasted `θ` is drawn as
    /// `theta`, and the cursor stays after what it was after.
    pub fn typed(&self, shown: &str, at: usize) -> (String, usize) {
        match self.glyphs {
            Glyphs::Ascii if !shown.is_ascii() => {
                let (mut col, mut end) = (0, 0);
                for (i, c) in shown.char_indices() {
                    if col >= at {
                        break;
                    }
                    col += c.width().unwrap_or(0);
                    end = i + c.len_utf8();
                }
                (ascii(shown), ascii(&shown[..end]).len())
            }
            _ => (shown.to_string(), at),
        }
    }

    /// A key's name in a hint: `→` / `Right` (see [`ascii::key`]).
    pub fn key_name<'a>(&self, k: &'a str) -> Cow<'a, str> {
        match self.glyphs {
            Glyphs::Ascii if !k.is_ascii() => Cow::Owned(ascii::key(k)),
            _ => Cow::Borrowed(k),
        }
    }

    /// Between the items of one line (`1 try · hints 0/2`): `·` / `-`.
    pub fn dot(&self) -> &'static str {
        self.pick("·", "-")
    }

    /// Marks a selection or the focus: `▶` / `>`.
    pub fn pointer(&self) -> &'static str {
        self.pick("▶", ">")
    }

    /// Done (a lesson, a step, a solved exercise): `✓` / `+`.
    pub fn check(&self) -> &'static str {
        self.pick("✓", "+")
    }

    /// A correct answer: `✓` / `OK` (in ASCII not the `+` of "done").
    pub fn correct(&self) -> &'static str {
        self.pick("✓", "OK")
    }

    /// Wrong: `✗` / `x`.
    pub fn cross(&self) -> &'static str {
        self.pick("✗", "x")
    }

    /// Warning: `⚠` / `!`.
    pub fn warning(&self) -> &'static str {
        self.pick("⚠", "!")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn in_ascii_the_cursor_stays_after_what_it_was_after() {
        let ascii = Theme {
            colors: false,
            glyphs: Glyphs::Ascii,
            lang: Lang::En,
        };
        assert_eq!(ascii.typed("2θ + x", 2), ("2theta + x".into(), 6));
        assert_eq!(ascii.typed("2θ + x", 0), ("2theta + x".into(), 0));
        assert_eq!(ascii.typed("2θ", 9), ("2theta".into(), 6));
        assert_eq!(ascii.typed("ab", 1), ("ab".into(), 1));
        let unicode = Theme {
            colors: false,
            glyphs: Glyphs::Unicode,
            lang: Lang::En,
        };
        assert_eq!(unicode.typed("2θ", 1), ("2θ".into(), 1));
    }

    #[test]
    fn in_ascii_done_and_correct_have_their_own_marks() {
        let ascii = Theme {
            colors: false,
            glyphs: Glyphs::Ascii,
            lang: Lang::En,
        };
        assert_ne!(ascii.check(), ascii.correct());
        assert!(ascii.correct().is_ascii() && ascii.check().is_ascii());
    }

    #[test]
    fn on_light_the_faint_colours_are_replaced_and_the_rest_kept() {
        use Color::*;
        let reads_on_white = [Reset, Black, Red, Green, Yellow, Blue, Magenta, DarkGray];
        for c in reads_on_white {
            assert_eq!(on_light(c), c);
        }
        let faint = [
            Cyan,
            Gray,
            White,
            LightRed,
            LightGreen,
            LightYellow,
            LightBlue,
            LightMagenta,
            LightCyan,
        ];
        for c in faint {
            assert!(
                reads_on_white.contains(&on_light(c)),
                "{c:?} → {:?}",
                on_light(c)
            );
        }
        assert_eq!(on_light(Cyan), Blue);
    }
}
