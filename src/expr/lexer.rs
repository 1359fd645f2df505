//! Turning source text into tokens, each with its byte span.

use unicode_width::UnicodeWidthChar;

use super::error::{ExprError, Span, quote};
use crate::text::Said;
use crate::text::expr as t;

/// Longest input accepted, in bytes.
pub const MAX_INPUT_BYTES: usize = 4096;

#[derive(Debug, Clone, PartialEq)]
pub enum Tok {
    /// A number literal; `degrees` when written `30deg` or `30°`. `text` is the digits as typed.
    Number {
        value: f64,
        text: String,
        degrees: bool,
    },
    /// A name, with Greek letters spelled out (`θ` → `theta`).
    Ident(String),
    Plus,
    Minus,
    Star,
    /// `·`: the dot product of two vectors or two quaternions, a product next to a number.
    MidDot,
    /// `×`: the cross product of two 3-vectors, a product next to a number.
    Times,
    Slash,
    Caret,
    LParen,
    RParen,
    LBracket,
    RBracket,
    Comma,
    Dot,
    EqEq,
    /// `!=` (or `≠`).
    NotEq,
    /// `<`, `<=` (or `≤`), `>`, `>=` (or `≥`): comparisons of two numbers.
    Less,
    LessEq,
    Greater,
    GreaterEq,
    /// `√`, the square root of the operand after it.
    Root,
    /// `|`, around a number (its absolute value) or a vector or quaternion (its length).
    Bar,
    /// `‖`, around a vector or quaternion (its length).
    DoubleBar,
    /// A superscript exponent as its ASCII text: `²` is `"2"`, `⁻¹` is `"-1"`, `ⁿ` is `"n"`.
    Superscript(String),
    /// `ᵀ`, the transpose of the operand before it.
    Transpose,
}

impl Tok {
    /// How the token reads in an error message.
    pub fn describe(&self) -> Said {
        Said::same(match self {
            Tok::Number { text, .. } => quote(text),
            Tok::Ident(n) => quote(n),
            Tok::Plus => "'+'".into(),
            Tok::Minus => "'-'".into(),
            Tok::Star => "'*'".into(),
            Tok::MidDot => "'·'".into(),
            Tok::Times => "'×'".into(),
            Tok::Slash => "'/'".into(),
            Tok::Caret => "'^'".into(),
            Tok::LParen => "'('".into(),
            Tok::RParen => "')'".into(),
            Tok::LBracket => "'['".into(),
            Tok::RBracket => "']'".into(),
            Tok::Comma => "','".into(),
            Tok::Dot => "'.'".into(),
            Tok::EqEq => "'=='".into(),
            Tok::NotEq => "'!='".into(),
            Tok::Less => "'<'".into(),
            Tok::LessEq => "'<='".into(),
            Tok::Greater => "'>'".into(),
            Tok::GreaterEq => "'>='".into(),
            Tok::Root => "'√'".into(),
            Tok::Bar => "'|'".into(),
            Tok::DoubleBar => "'‖'".into(),
            Tok::Superscript(text) => {
                return t::EXPONENT_TOKEN.with(&[("text", &superscript_of(text))]);
            }
            Tok::Transpose => "'ᵀ'".into(),
        })
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Token {
    pub tok: Tok,
    pub span: Span,
}

/// Greek letters students type, and the ASCII names they stand for.
const GREEK: &[(char, &str)] = &[
    ('α', "alpha"),
    ('β', "beta"),
    ('γ', "gamma"),
    ('δ', "delta"),
    ('θ', "theta"),
    ('φ', "phi"),
    ('ϕ', "phi"),
    ('ψ', "psi"),
    ('ω', "omega"),
    ('π', "pi"),
];

/// The Greek letter for an ASCII name, for pretty-printing (`theta` → `θ`).
pub fn greek_for(name: &str) -> Option<char> {
    GREEK.iter().find(|(_, n)| *n == name).map(|(c, _)| *c)
}

/// A name as the lexer spells it: Greek letters written out (`θ_x` → `theta_x`).
pub fn spelled(name: &str) -> String {
    name.chars()
        .map(|c| greek_name(c).map_or_else(|| c.to_string(), str::to_string))
        .collect()
}

/// The ASCII name of a Greek letter students type (`θ` → `theta`).
pub fn greek_name(c: char) -> Option<&'static str> {
    GREEK.iter().find(|(g, _)| *g == c).map(|(_, n)| *n)
}

/// Every superscript character the lessons and the formula printer use, and the ASCII
/// character it raises: ASCII mode writes a run of them after one `^` (`⁻¹` → `^-1`), and
/// the lexer reads the exponent ones (digits, `⁻`, `ⁿ`) as an exponent (`x²`, `y⁻¹`, `xⁿ`).
pub const SUPERSCRIPTS: &[(char, char)] = &[
    ('⁰', '0'),
    ('¹', '1'),
    ('²', '2'),
    ('³', '3'),
    ('⁴', '4'),
    ('⁵', '5'),
    ('⁶', '6'),
    ('⁷', '7'),
    ('⁸', '8'),
    ('⁹', '9'),
    ('⁺', '+'),
    ('⁻', '-'),
    ('ⁿ', 'n'),
    ('ⁱ', 'i'),
    ('ᵗ', 't'),
    ('ᵀ', 'T'),
];

/// The ASCII character an exponent's superscript character stands for (a digit, `-` or
/// `n`; the other superscripts are prose, and `ᵀ` is the transpose).
fn from_superscript(c: char) -> Option<char> {
    SUPERSCRIPTS
        .iter()
        .find(|(s, a)| *s == c && (a.is_ascii_digit() || *a == '-' || *a == 'n'))
        .map(|(_, a)| *a)
}

/// The superscript spelling of an exponent's ASCII text (`"-1"` → `⁻¹`), where every
/// character has one.
pub fn superscript_of(text: &str) -> String {
    text.chars()
        .map(|a| {
            SUPERSCRIPTS
                .iter()
                .find(|(_, b)| *b == a)
                .map_or(a, |(s, _)| *s)
        })
        .collect()
}

/// A Hangul letter or syllable: typed when a Korean keyboard is still in Hangul mode.
fn is_hangul(c: char) -> bool {
    matches!(c, '\u{1100}'..='\u{11FF}' | '\u{3130}'..='\u{318F}' | '\u{AC00}'..='\u{D7A3}')
}

fn is_ident_start(c: char) -> bool {
    c.is_ascii_alphabetic() || c == '_' || greek_name(c).is_some()
}

fn is_ident_continue(c: char) -> bool {
    is_ident_start(c) || c.is_ascii_digit()
}

/// Split `src` into tokens. Errors: input too long, a character that belongs to no token,
/// a malformed number.
pub fn lex(src: &str) -> Result<Vec<Token>, ExprError> {
    if src.len() > MAX_INPUT_BYTES {
        return Err(ExprError::new(
            t::INPUT_TOO_LONG.with(&[("bytes", &src.len()), ("max", &MAX_INPUT_BYTES)]),
            Span::new(src.floor_char_boundary(MAX_INPUT_BYTES), src.len()),
        ));
    }
    let mut out = Vec::new();
    let mut chars = src.char_indices().peekable();
    while let Some(&(i, c)) = chars.peek() {
        if c.is_whitespace() {
            chars.next();
            continue;
        }
        let single = |t: Tok| Token {
            tok: t,
            span: Span::new(i, i + c.len_utf8()),
        };
        let tok = match c {
            '+' => single(Tok::Plus),
            '-' | '−' => single(Tok::Minus),
            '*' => single(Tok::Star),
            '·' => single(Tok::MidDot),
            '×' => single(Tok::Times),
            '/' => single(Tok::Slash),
            '^' => single(Tok::Caret),
            '(' => single(Tok::LParen),
            ')' => single(Tok::RParen),
            '[' => single(Tok::LBracket),
            ']' => single(Tok::RBracket),
            ',' => single(Tok::Comma),
            '√' => single(Tok::Root),
            '|' => single(Tok::Bar),
            '‖' => single(Tok::DoubleBar),
            'ᵀ' => single(Tok::Transpose),
            c if from_superscript(c).is_some() => {
                let mut text = String::new();
                let mut end = i;
                while let Some(&(j, c)) = chars.peek() {
                    let Some(a) = from_superscript(c) else { break };
                    // One exponent: an optional minus, then digits or n.
                    if a == '-' && !text.is_empty() {
                        break;
                    }
                    text.push(a);
                    end = j + c.len_utf8();
                    chars.next();
                }
                let digits = text.strip_prefix('-').unwrap_or(&text);
                let whole = !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit());
                if !(whole || text == "n") {
                    return Err(ExprError::new(
                        t::NOT_AN_EXPONENT.with(&[("text", &&src[i..end])]),
                        Span::new(i, end),
                    ));
                }
                out.push(Token {
                    tok: Tok::Superscript(text),
                    span: Span::new(i, end),
                });
                continue;
            }
            '≤' => single(Tok::LessEq),
            '≠' => single(Tok::NotEq),
            '!' => {
                chars.next();
                if chars.peek().map(|&(_, c)| c) != Some('=') {
                    return Err(ExprError::new(t::BANG.said(), Span::new(i, i + 1)));
                }
                chars.next();
                out.push(Token {
                    tok: Tok::NotEq,
                    span: Span::new(i, i + 2),
                });
                continue;
            }
            '≥' => single(Tok::GreaterEq),
            '<' | '>' => {
                chars.next();
                let eq = chars.peek().map(|&(_, c)| c) == Some('=');
                if eq {
                    chars.next();
                }
                let tok = match (c, eq) {
                    ('<', false) => Tok::Less,
                    ('<', true) => Tok::LessEq,
                    (_, false) => Tok::Greater,
                    (_, true) => Tok::GreaterEq,
                };
                out.push(Token {
                    tok,
                    span: Span::new(i, i + 1 + usize::from(eq)),
                });
                continue;
            }
            // `=` and `==` both compare, as the formulas on screen write `a = b`.
            '=' => {
                chars.next();
                let mut end = i + 1;
                if chars.peek().map(|&(_, c)| c) == Some('=') {
                    chars.next();
                    end += 1;
                    if chars.peek().map(|&(_, c)| c) == Some('=') {
                        return Err(ExprError::new(t::TRIPLE_EQUALS.said(), Span::new(i, i + 3)));
                    }
                }
                out.push(Token {
                    tok: Tok::EqEq,
                    span: Span::new(i, end),
                });
                continue;
            }
            '.' if !src[i + 1..].starts_with(|c: char| c.is_ascii_digit()) => single(Tok::Dot),
            c if c.is_ascii_digit() || c == '.' => {
                let token = lex_number(src, i)?;
                while chars.peek().is_some_and(|&(j, _)| j < token.span.end) {
                    chars.next();
                }
                out.push(token);
                continue;
            }
            c if is_ident_start(c) => {
                let mut name = String::new();
                let mut end = i;
                while let Some(&(j, c)) = chars.peek() {
                    if !is_ident_continue(c) {
                        break;
                    }
                    match greek_name(c) {
                        Some(n) => name.push_str(n),
                        None => name.push(c),
                    }
                    end = j + c.len_utf8();
                    chars.next();
                }
                out.push(Token {
                    tok: Tok::Ident(name),
                    span: Span::new(i, end),
                });
                continue;
            }
            '°' => {
                return Err(ExprError::new(
                    t::DEGREE_SIGN.said(),
                    Span::new(i, i + c.len_utf8()),
                ));
            }
            c => {
                // A character that does not show as itself (control, zero-width, a
                // combining mark) is named by its code point; a full-width form of an
                // ASCII character (１, ＋) by the character to type instead.
                let invisible = c.is_control() || c.width().unwrap_or(0) == 0;
                let ascii = ('\u{FF01}'..='\u{FF5E}')
                    .contains(&c)
                    .then(|| char::from_u32(c as u32 - 0xFEE0))
                    .flatten();
                let shown = match ascii {
                    _ if invisible || c.is_whitespace() => {
                        Said::same(format!("U+{:04X}", c as u32))
                    }
                    Some(a) => t::FULL_WIDTH.with(&[("c", &c), ("ascii", &a)]),
                    None if is_hangul(c) => t::HANGUL_TYPED.with(&[("c", &c)]),
                    None => Said::same(format!("'{c}'")),
                };
                return Err(ExprError::new(
                    crate::expr::say::say(t::UNEXPECTED_CHARACTER, &[], &[("shown", &shown)]),
                    Span::new(i, i + c.len_utf8()),
                ));
            }
        };
        chars.next();
        out.push(tok);
    }
    Ok(out)
}

/// A number starting at byte `start`: digits, an optional fraction, an optional exponent,
/// and an optional degree mark (`deg` not followed by a name character, or `°`).
fn lex_number(src: &str, start: usize) -> Result<Token, ExprError> {
    let bytes = src.as_bytes();
    let mut i = start;
    let digits = |i: &mut usize| {
        while *i < bytes.len() && bytes[*i].is_ascii_digit() {
            *i += 1;
        }
    };
    digits(&mut i);
    if i < bytes.len() && bytes[i] == b'.' {
        i += 1;
        digits(&mut i);
    }
    let point = src[start..i].contains('.');
    let mut exponent = false;
    if i < bytes.len() && (bytes[i] == b'e' || bytes[i] == b'E') {
        let mut j = i + 1;
        let signed = j < bytes.len() && (bytes[j] == b'+' || bytes[j] == b'-');
        if signed {
            j += 1;
        }
        if j < bytes.len() && bytes[j].is_ascii_digit() {
            i = j;
            digits(&mut i);
            exponent = true;
        } else if signed {
            // `1e+`, `2E-)`: an exponent without digits. (`2e` is 2 then the constant e,
            // `2ex` is 2 then the name `ex`.)
            return Err(ExprError::new(
                t::EXPONENT_WITHOUT_DIGITS.with(&[("text", &quote(&src[start..j]))]),
                Span::new(start, j),
            ));
        }
    }
    // `1..2`, `1.2.3`, `1e5.5`: a second '.' not followed by a component name.
    if (point || exponent)
        && i < bytes.len()
        && bytes[i] == b'.'
        && !src[i + 1..].starts_with(is_ident_start)
    {
        let mut j = i;
        while j < bytes.len() && (bytes[j] == b'.' || bytes[j].is_ascii_digit()) {
            j += 1;
        }
        let why = if exponent {
            t::EXPONENT_NOT_WHOLE
        } else {
            t::TWO_DECIMAL_POINTS
        };
        return Err(ExprError::new(
            why.with(&[("text", &quote(&src[start..j]))]),
            Span::new(start, j),
        ));
    }
    let text = &src[start..i];
    let value: f64 = text.parse().map_err(|_| {
        ExprError::new(
            t::NOT_A_NUMBER.with(&[("text", &quote(text))]),
            Span::new(start, i),
        )
    })?;
    if !value.is_finite() {
        return Err(ExprError::new(
            t::NUMBER_TOO_LARGE.with(&[("text", &quote(text))]),
            Span::new(start, i),
        ));
    }
    let rest = &src[i..];
    let (degrees, end) = if let Some(after) = rest.strip_prefix("deg") {
        if after.starts_with(is_ident_continue) {
            (false, i)
        } else {
            (true, i + 3)
        }
    } else if rest.starts_with('°') {
        (true, i + '°'.len_utf8())
    } else {
        (false, i)
    };
    Ok(Token {
        tok: Tok::Number {
            value,
            text: text.to_string(),
            degrees,
        },
        span: Span::new(start, end),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn toks(s: &str) -> Vec<Tok> {
        lex(s).unwrap().into_iter().map(|t| t.tok).collect()
    }

    #[test]
    fn numbers_degrees_and_greek() {
        assert_eq!(
            toks("30deg 1.5e-3 θ_x .5°"),
            vec![
                Tok::Number {
                    value: 30.0,
                    text: "30".into(),
                    degrees: true
                },
                Tok::Number {
                    value: 1.5e-3,
                    text: "1.5e-3".into(),
                    degrees: false
                },
                Tok::Ident("theta_x".into()),
                Tok::Number {
                    value: 0.5,
                    text: ".5".into(),
                    degrees: true
                },
            ]
        );
        assert_eq!(toks("2degx")[1], Tok::Ident("degx".into()));
    }

    #[test]
    fn the_printers_notation() {
        assert_eq!(
            toks("√x |v| ‖q‖ Rᵀ x² y⁻¹ xⁿ a = b"),
            vec![
                Tok::Root,
                Tok::Ident("x".into()),
                Tok::Bar,
                Tok::Ident("v".into()),
                Tok::Bar,
                Tok::DoubleBar,
                Tok::Ident("q".into()),
                Tok::DoubleBar,
                Tok::Ident("R".into()),
                Tok::Transpose,
                Tok::Ident("x".into()),
                Tok::Superscript("2".into()),
                Tok::Ident("y".into()),
                Tok::Superscript("-1".into()),
                Tok::Ident("x".into()),
                Tok::Superscript("n".into()),
                Tok::Ident("a".into()),
                Tok::EqEq,
                Tok::Ident("b".into()),
            ]
        );
        assert_eq!(toks("x¹²")[1], Tok::Superscript("12".into()));
        assert_eq!(superscript_of("-12"), "⁻¹²");
        assert!(msg("x⁻").contains("not an exponent"));
        assert!(msg("x²ⁿ").contains("not an exponent"));
        assert!(msg("x⁻⁻¹").contains("not an exponent"));
    }

    #[test]
    fn hangul_input_is_named() {
        let m = msg("ㅅ");
        assert!(m.contains("Hangul") && m.contains("한/영"), "{m}");
        assert!(msg("1 + 가").contains("Hangul"));
        // In Korean the note says the same, and names the key the keyboard shows.
        let ko = lex("1 + 가").unwrap_err().message;
        assert_eq!(
            ko.get(crate::text::Lang::Ko),
            "알 수 없는 문자 '가': 키보드가 한글 입력 상태입니다. 한/영 키로 영문 입력으로 바꾸고 다시 입력하십시오"
        );
    }

    #[test]
    fn operators_and_spans() {
        let t = lex("a.x == -b").unwrap();
        assert_eq!(t[2].tok, Tok::Ident("x".into()));
        assert_eq!(t[3].tok, Tok::EqEq);
        assert_eq!(t[3].span, Span::new(4, 6));
    }

    #[test]
    fn bad_characters_are_named() {
        assert_eq!(
            lex("1 $ 2").unwrap_err().message.en(),
            "unexpected character '$'"
        );
        assert_eq!(
            lex("\u{7}").unwrap_err().message.en(),
            "unexpected character U+0007"
        );
        assert_eq!(toks("x = 1")[1], Tok::EqEq);
        assert!(
            lex(&"1".repeat(5000))
                .unwrap_err()
                .message
                .en()
                .contains("too long")
        );
        assert!(lex("1e999").unwrap_err().message.en().contains("too large"));
    }

    fn msg(s: &str) -> String {
        lex(s).unwrap_err().message.en().to_string()
    }

    #[test]
    fn malformed_numbers_are_named() {
        assert_eq!(
            msg("1e+"),
            "'1e+' is not a number: the exponent after 'e' has no digits (as in 1e3)"
        );
        // `2e` is 2 then the constant e; `2e-3` is still a number.
        assert_eq!(toks("2e")[1], Tok::Ident("e".into()));
        assert_eq!(toks("2e-3").len(), 1);
        assert_eq!(
            msg("2 * 1.5E-"),
            "'1.5E-' is not a number: the exponent after 'e' has no digits (as in 1e3)"
        );
        assert_eq!(
            msg("1..2"),
            "'1..2' is not a number: it has more than one decimal point"
        );
        assert_eq!(lex("1..2").unwrap_err().span, Span::new(0, 4));
        assert_eq!(
            msg("1e5.5"),
            "'1e5.5' is not a number: an exponent is a whole number"
        );
        // Still names and fields: `2ex` is 2 then `ex`, `1.5.x` is a component of 1.5.
        assert_eq!(toks("2ex")[1], Tok::Ident("ex".into()));
        assert_eq!(toks("1.5.x")[1], Tok::Dot);
    }

    #[test]
    fn odd_characters_are_named_clearly() {
        assert_eq!(
            msg("１２"),
            "unexpected character '１' (full-width; type '1' instead)"
        );
        assert_eq!(msg("a\u{200d}b"), "unexpected character U+200D");
        assert_eq!(msg("e\u{301}"), "unexpected character U+0301");
        assert_eq!(
            msg("a === b"),
            "'===' is not an operator here; write '==' (or '=') to compare"
        );
        assert_eq!(
            msg("°"),
            "a degree sign '°' goes right after a number, as in 30°"
        );
        // The span of an over-long input starts on a character boundary.
        let long = format!("a{}", "θ".repeat(2100));
        let e = lex(&long).unwrap_err();
        assert!(long.is_char_boundary(e.span.start));
    }
}
