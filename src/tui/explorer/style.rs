//! How each method is told apart: a colour, and — for NO_COLOR and for anyone who cannot
//! tell the colours apart — a glyph for its path and plot line and a letter for where it is now.
//! All of them are ASCII, so they draw in every terminal, and none is a character the
//! ASCII wireframe draws lines, crossings, the ghost or labels with (`- | / \\ + . x y z @`).

use ratatui::style::{Color, Modifier, Style};

use crate::math::interp_path::Method;

/// The glyph of a method's path points and plot line.
pub fn glyph(m: Method) -> char {
    match m {
        Method::Lerp => '~',
        Method::Slerp => 'o',
        Method::Squad => '*',
        Method::SquadPrinted => '%',
    }
}

/// The letter marking where the method's point is at the current s.
pub fn letter(m: Method) -> char {
    match m {
        Method::Lerp => 'L',
        Method::Slerp => 'S',
        Method::Squad => 'Q',
        Method::SquadPrinted => 'P',
    }
}

/// The glyph of LERP's `|q|` line in the plot.
pub const NORM_GLYPH: char = '.';

/// The mark of key `i` (from 0) on the paths: its number counted from 1, as the lessons
/// name the keys q1, q2, …; `#` from 10 on.
pub fn key_mark(i: usize) -> char {
    char::from_digit(i as u32 + 1, 10)
        .filter(|_| i < 9)
        .unwrap_or('#')
}

fn color(m: Method) -> Color {
    match m {
        Method::Lerp => Color::Yellow,
        Method::Slerp => Color::Cyan,
        Method::Squad => Color::Magenta,
        Method::SquadPrinted => Color::Green,
    }
}

/// The style of a method's path and plot line.
pub fn line(m: Method, colors: bool) -> Style {
    if colors {
        Style::new().fg(color(m))
    } else {
        Style::new()
    }
}

/// The style of a method's current point: bold, and reversed for the method that turns the object.
pub fn current(m: Method, selected: bool, colors: bool) -> Style {
    let style = line(m, colors).add_modifier(Modifier::BOLD);
    if selected {
        style.add_modifier(Modifier::REVERSED)
    } else {
        style
    }
}

/// The style of the key marks.
pub fn key(colors: bool) -> Style {
    let style = Style::new().add_modifier(Modifier::BOLD);
    if colors {
        style.fg(Color::Green)
    } else {
        style
    }
}

/// The style of LERP's `|q|` line.
pub fn norm(colors: bool) -> Style {
    line(Method::Lerp, colors).add_modifier(Modifier::DIM)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn methods_differ_without_colour() {
        let glyphs: std::collections::BTreeSet<char> = Method::ALL
            .iter()
            .flat_map(|&m| [glyph(m), letter(m)])
            .chain([NORM_GLYPH])
            .collect();
        assert_eq!(glyphs.len(), 2 * Method::ALL.len() + 1);
        assert!(glyphs.iter().all(char::is_ascii));
        assert!(
            glyphs
                .iter()
                .all(|c| !"-|/\\+.xyz@".contains(*c) || *c == NORM_GLYPH)
        );
        assert_eq!((key_mark(0), key_mark(8), key_mark(9)), ('1', '9', '#'));
    }
}
