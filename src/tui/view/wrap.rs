//! Word wrapping of styled text to a width, breaking only at spaces (a word longer than
//! the width is cut), so that a formula and the punctuation after it stay together. Nor
//! does it break between a function name and its argument (`tan θ`, `cos² θ`) or inside a
//! bracket of a formula (`(1, 0, 0)`, `<v, 0>`, `[x, y]`; not prose in brackets), as long
//! as that group fits on one line.
//!
//! Hand-written rather than `textwrap`: textwrap wraps plain strings, and its words break
//! at every space, so a function name and its argument or a bracket of a formula would
//! need words of our own (its `Fragment` trait) made by the grouping below, which is the
//! bulk of this file, and styled pieces (a formula's colours) carried through each
//! word; textwrap would then only replace the first-fit loop of [`wrap`], while bringing
//! 25 crates new to the build with its default features (`smawk`, and ICU's line
//! segmenter with its data, whose rules allow a break after the `-` of `a-b`).

use ratatui::style::Style;
use ratatui::text::{Line, Span};
use unicode_width::UnicodeWidthStr;

/// A run of non-space text in pieces of one style each.
type Word = Vec<(String, Style)>;

fn width_of(word: &Word) -> usize {
    word.iter().map(|(t, _)| t.width()).sum()
}

/// The words of each paragraph; a `\n` in the text starts a new paragraph.
fn paragraphs(spans: &[Span<'_>]) -> Vec<Vec<Word>> {
    let mut paras = vec![Vec::new()];
    let mut word: Word = Vec::new();
    let flush = |word: &mut Word, paras: &mut Vec<Vec<Word>>| {
        if !word.is_empty()
            && let Some(p) = paras.last_mut()
        {
            p.push(std::mem::take(word));
        }
    };
    for span in spans {
        let mut piece = String::new();
        for c in span.content.chars() {
            if c == '\n' || c == ' ' || c == '\t' {
                if !piece.is_empty() {
                    word.push((std::mem::take(&mut piece), span.style));
                }
                flush(&mut word, &mut paras);
                if c == '\n' {
                    paras.push(Vec::new());
                }
            } else if !c.is_control() {
                piece.push(c);
            }
        }
        if !piece.is_empty() {
            word.push((piece, span.style));
        }
    }
    flush(&mut word, &mut paras);
    paras
}

/// Cuts a word into pieces at most `width` wide.
fn split_long(word: Word, width: usize) -> Vec<Word> {
    let mut out = Vec::new();
    let mut current: Word = Vec::new();
    let mut used = 0;
    for (text, style) in word {
        let mut buf = String::new();
        for c in text.chars() {
            let w = UnicodeWidthStr::width(c.encode_utf8(&mut [0; 4]) as &str);
            if used + w > width && used > 0 {
                if !buf.is_empty() {
                    current.push((std::mem::take(&mut buf), style));
                }
                out.push(std::mem::take(&mut current));
                used = 0;
            }
            buf.push(c);
            used += w;
        }
        if !buf.is_empty() {
            current.push((buf, style));
        }
    }
    if !current.is_empty() {
        out.push(current);
    }
    out
}

/// The names written before their argument with a space (`sin θ`, `det S`), which a line
/// break must not part from it.
const FUNCTION_NAMES: [&str; 13] = [
    "sin", "cos", "tan", "cot", "sec", "csc", "log", "exp", "det", "acos", "asin", "atan", "ln",
];

fn text_of(word: &Word) -> String {
    word.iter().map(|(t, _)| t.as_str()).collect()
}

/// True when `word` is a function name waiting for its argument (`cos`, `(sin²`, `2·tan`).
fn ends_in_function_name(word: &str) -> bool {
    let name = word.trim_end_matches(['²', '³']);
    let letters: String = name
        .chars()
        .rev()
        .take_while(|c| c.is_ascii_alphabetic())
        .collect::<Vec<_>>()
        .into_iter()
        .rev()
        .collect();
    let before = name[..name.len() - letters.len()].chars().next_back();
    FUNCTION_NAMES.contains(&letters.as_str()) && before.is_none_or(|c| !c.is_alphabetic())
}

/// How many brackets `word` opens and leaves open: `(`, `[`, and `<` written against what
/// follows it (`<v,`), less their closings (`)`, `]`, `>` against what precedes it).
fn brackets_opened(word: &str) -> i32 {
    let chars: Vec<char> = word.chars().collect();
    let mut depth = 0;
    for (i, c) in chars.iter().enumerate() {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => depth -= 1,
            '<' if i + 1 < chars.len() => depth += 1,
            '>' if i > 0 => depth -= 1,
            _ => {}
        }
    }
    depth
}

/// A paragraph's words in units that stay together: a function name with its argument
/// (`tan θ`, `cos θy cos θz`).
fn units(para: Vec<Word>) -> Vec<Vec<Word>> {
    let mut out: Vec<Vec<Word>> = Vec::new();
    let mut glue = false;
    for word in para {
        let text = text_of(&word);
        match out.last_mut() {
            Some(unit) if glue => unit.push(word),
            _ => out.push(vec![word]),
        }
        glue = ends_in_function_name(&text);
    }
    out
}

/// Units in groups that stay on one line when they fit: an open bracket up to its closing.
fn groups(units: Vec<Vec<Word>>) -> Vec<Vec<Vec<Word>>> {
    let mut out: Vec<Vec<Vec<Word>>> = Vec::new();
    let mut depth = 0;
    for unit in units {
        let opened: i32 = unit.iter().map(|w| brackets_opened(&text_of(w))).sum();
        match out.last_mut() {
            Some(group) if depth > 0 => group.push(unit),
            _ => out.push(vec![unit]),
        }
        depth = (depth + opened).max(0);
    }
    out
}

/// True for a word of a formula (`(1,`, `θ)`, `<v,`, `x'`), not of prose in brackets: no
/// Hangul and no run of four or more letters (`(it builds`, `(강의 자료에는`).
fn looks_like_formula(word: &str) -> bool {
    let mut letters = 0;
    for c in word.chars() {
        if ('\u{AC00}'..='\u{D7A3}').contains(&c) {
            return false;
        }
        letters = if c.is_ascii_alphabetic() {
            letters + 1
        } else {
            0
        };
        if letters >= 4 {
            return false;
        }
    }
    true
}

/// The width of words set with one space between them.
fn together(words: &[&Word]) -> usize {
    words.iter().map(|w| width_of(w)).sum::<usize>() + words.len().saturating_sub(1)
}

/// Lines being filled to a width.
struct Filler {
    width: usize,
    lines: Vec<Line<'static>>,
    line: Vec<Span<'static>>,
    used: usize,
}

impl Filler {
    /// Starts a new line when `w` more cells (after a space) would not fit on this one.
    fn room_for(&mut self, w: usize) {
        if self.used > 0 && self.used + 1 + w > self.width {
            self.lines.push(Line::from(std::mem::take(&mut self.line)));
            self.used = 0;
        }
    }

    fn word(&mut self, word: Word) {
        for piece in split_long(word, self.width) {
            let w = width_of(&piece);
            self.room_for(w);
            if self.used > 0 {
                self.line.push(Span::raw(" "));
                self.used += 1;
            }
            self.used += w;
            self.line
                .extend(piece.into_iter().map(|(t, s)| Span::styled(t, s)));
        }
    }

    /// Words kept on one line when they fit on one, else set one by one, each function name
    /// still on the line of the word after it when the two fit.
    fn together(&mut self, words: Vec<Word>) {
        let w = together(&words.iter().collect::<Vec<_>>());
        if words.len() > 1 && w <= self.width {
            self.room_for(w);
        }
        let widths: Vec<usize> = words.iter().map(width_of).collect();
        for (i, word) in words.into_iter().enumerate() {
            if let Some(next) = widths.get(i + 1)
                && ends_in_function_name(&text_of(&word))
                && widths[i] + 1 + next <= self.width
            {
                self.room_for(widths[i] + 1 + next);
            }
            self.word(word);
        }
    }
}

/// `spans` wrapped to `width` cells; each `\n` breaks the line.
pub fn wrap(spans: &[Span<'_>], width: usize) -> Vec<Line<'static>> {
    let mut f = Filler {
        width: width.max(1),
        lines: Vec::new(),
        line: Vec::new(),
        used: 0,
    };
    for para in paragraphs(spans) {
        for group in groups(units(para)) {
            let all: Vec<&Word> = group.iter().flatten().collect();
            let formula = all.iter().all(|w| looks_like_formula(&text_of(w)));
            if group.len() > 1 && formula && together(&all) <= f.width {
                f.together(group.into_iter().flatten().collect());
            } else {
                for unit in group {
                    f.together(unit);
                }
            }
        }
        f.lines.push(Line::from(std::mem::take(&mut f.line)));
        f.used = 0;
    }
    f.lines
}

/// Plain text wrapped to `width`.
pub fn wrap_plain(text: &str, style: Style, width: usize) -> Vec<Line<'static>> {
    wrap(&[Span::styled(text.to_string(), style)], width)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn texts(lines: &[Line]) -> Vec<String> {
        lines.iter().map(|l| l.to_string()).collect()
    }

    #[test]
    fn wraps_at_spaces_and_keeps_styled_words_whole() {
        let bold = Style::new().add_modifier(ratatui::style::Modifier::BOLD);
        let spans = [
            Span::raw("turn by "),
            Span::styled("θ", bold),
            Span::raw(". Then the point moves"),
        ];
        assert_eq!(
            texts(&wrap(&spans, 10)),
            ["turn by θ.", "Then the", "point", "moves"]
        );
        assert_eq!(
            texts(&wrap(&[Span::raw("abcdefghij")], 4)),
            ["abcd", "efgh", "ij"]
        );
        assert_eq!(texts(&wrap(&[Span::raw("a\n\nb")], 4)), ["a", "", "b"]);
        assert_eq!(texts(&wrap(&[Span::raw("")], 0)), [""]);
        assert_eq!(texts(&wrap(&[Span::raw("θθθ")], 1)), ["θ", "θ", "θ"]);
    }

    #[test]
    fn never_parts_a_function_name_from_its_argument() {
        let spans = [Span::raw("이므로 tan θ = y / (x' − x)입니다")];
        assert_eq!(
            texts(&wrap(&spans, 10)),
            ["이므로", "tan θ = y", "/ (x' −", "x)입니다"]
        );
        assert_eq!(texts(&wrap(&[Span::raw("so sin² θ")], 6)), ["so", "sin² θ"]);
        assert_eq!(
            texts(&wrap(&[Span::raw("a cosine θ")], 8)),
            ["a cosine", "θ"]
        );
    }

    #[test]
    fn keeps_a_bracket_on_one_line_when_it_fits() {
        assert_eq!(
            texts(&wrap(&[Span::raw("the point (1, 0, 0) moves")], 14)),
            ["the point", "(1, 0, 0)", "moves"]
        );
        assert_eq!(
            texts(&wrap(&[Span::raw("q = <v, 0> and a < b")], 8)),
            ["q =", "<v, 0>", "and a <", "b"]
        );
        // Prose in brackets breaks as prose.
        assert_eq!(
            texts(&wrap(&[Span::raw("a (see the next step) b")], 12)),
            ["a (see the", "next step) b"]
        );
        // Longer than the width: it breaks at its spaces after all.
        assert_eq!(
            texts(&wrap(&[Span::raw("(1, 2, 3, 4)")], 6)),
            ["(1, 2,", "3, 4)"]
        );
    }

    /// Every prose text of every shipped lesson, wrapped at widths from 20 to 70: no line
    /// ends with a function name whose argument begins the next line (where the two fit on
    /// one line).
    #[test]
    fn no_lesson_line_ends_in_a_function_name() {
        let (lessons, _) = crate::lesson::load::parse_all(crate::lesson::load::embedded());
        let mut bad = Vec::new();
        for l in &lessons {
            for s in &l.lesson.steps {
                for lang in ["en", "ko"] {
                    let text = s.text.get(lang);
                    for width in (20..=70).step_by(5) {
                        let lines = texts(&wrap(&[Span::raw(text.to_string())], width));
                        for pair in lines.windows(2) {
                            let last = pair[0].split(' ').next_back().unwrap_or_default();
                            let next = pair[1].split(' ').next().unwrap_or_default();
                            let fits = last.width() + 1 + next.width() <= width;
                            if ends_in_function_name(last) && !next.is_empty() && fits {
                                bad.push(format!(
                                    "{} {} at {width}: {:?}",
                                    l.lesson.id, s.id, pair
                                ));
                            }
                        }
                    }
                }
            }
        }
        assert!(bad.is_empty(), "{}", bad.join("\n"));
    }
}
