//! The formulas a prose text writes, inside `$…$` or not: a hint such as "so the angle is
//! 2π − θ" or a label such as "2xz + 2wy, 2xz − 2wy" reads as formulas over the lesson's
//! names, so that `gimbal check` can tell whether one of them is an exercise's answer.
//!
//! A text is cut into words; a word is prose when it holds a name that is neither a name
//! of the lesson nor a function (`the`, `angle`, `is`), and a Korean word ends at its first
//! Hangul letter (`2π − θ입니다` is `2π − θ` and a particle). The runs of words between
//! prose words and the ends of sentences are the candidates; a run that does not parse is
//! split at its top-level `,`, `=`, `≈` and `→`. A run of single-letter names written
//! together is their product, as on paper (`2xz` is `2·x·z` when x and z are names).

use crate::expr::functions::lookup;
use crate::expr::lexer::greek_name;
use crate::expr::{BinOp, Expr, ExprKind, parse};

/// What a candidate may read: `names` are values (params, vars, defs, given data,
/// constants); functions of the language are known anyway.
pub struct Known<'a> {
    pub names: &'a dyn Fn(&str) -> bool,
}

impl Known<'_> {
    fn name(&self, n: &str) -> bool {
        (self.names)(n)
    }

    /// A name the way the parser reads it (`θ` is `theta`), or as single letters.
    fn word_name(&self, n: &str) -> bool {
        self.name(n) || lookup(n).is_some() || n == "deg" || self.letters(n).is_some()
    }

    /// `xz` as the names `x`, `z` when it is no name itself and every letter is one.
    fn letters(&self, n: &str) -> Option<Vec<String>> {
        if n.chars().count() < 2 || self.name(n) || lookup(n).is_some() {
            return None;
        }
        n.chars()
            .map(|c| {
                let s = greek_name(c).map_or_else(|| c.to_string(), str::to_string);
                self.name(&s).then_some(s)
            })
            .collect()
    }
}

/// Functions paper writes before their argument without brackets (`sin θ`, `√x` aside).
const PAPER: &[&str] = &[
    "sin", "cos", "tan", "asin", "acos", "atan", "sqrt", "exp", "ln", "log",
];

fn is_hangul(c: char) -> bool {
    matches!(c, '\u{1100}'..='\u{11FF}' | '\u{3130}'..='\u{318F}' | '\u{AC00}'..='\u{D7A3}')
}

fn ident_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_' || greek_name(c).is_some()
}

/// The names a word holds (`cos(θ),` holds `cos` and `θ`), Greek letters as the parser
/// names them; a name begins with a letter, so `2x` holds `x`.
fn names_in(word: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut push = |cur: &mut String| {
        let s = std::mem::take(cur);
        let name = s.trim_start_matches(|c: char| c.is_ascii_digit());
        if !name.is_empty() {
            out.push(name.to_string());
        }
    };
    for c in word.chars() {
        if ident_char(c) {
            cur.push(c);
        } else {
            push(&mut cur);
        }
    }
    push(&mut cur);
    out.into_iter()
        .map(|n| {
            let mut cs = n.chars();
            match (cs.next(), cs.next()) {
                (Some(c), None) => greek_name(c).map_or(n.clone(), str::to_string),
                _ => n,
            }
        })
        .collect()
}

/// The runs of formula-like words of `text`.
fn runs(text: &str, known: &Known<'_>) -> Vec<String> {
    let mut out = Vec::new();
    let mut run: Vec<&str> = Vec::new();
    let end = |run: &mut Vec<&str>, out: &mut Vec<String>| {
        if !run.is_empty() {
            out.push(applied(run));
            run.clear();
        }
    };
    for word in text.split(|c: char| c.is_whitespace() || c == '$') {
        if word.is_empty() {
            continue;
        }
        let (head, korean) = match word.find(is_hangul) {
            Some(i) => (&word[..i], true),
            None => (word, false),
        };
        // A function named without its brackets is prose ("entry (1, 2)", "the point"),
        // unless paper writes it so (`sin θ`).
        let bare = head.trim_matches(|c: char| !ident_char(c));
        let bare_function = !head.contains('(')
            && lookup(bare).is_some()
            && !PAPER.contains(&bare)
            && !known.name(bare);
        let prose = bare_function || names_in(head).iter().any(|n| !known.word_name(n));
        if prose {
            end(&mut run, &mut out);
            continue;
        }
        let sentence_end = head.ends_with(['.', ';', ':', '!', '?']) && !head.ends_with("..");
        let head = head.trim_end_matches(['.', ';', ':', '!', '?']);
        if !head.is_empty() {
            run.push(head);
        }
        if korean || sentence_end {
            end(&mut run, &mut out);
        }
    }
    end(&mut run, &mut out);
    out
}

/// The words of a run joined, a function written before its argument without brackets
/// applied to it as on paper (`sin θ` is `sin(θ)`, `cos 2θ` is `cos(2θ)`).
fn applied(run: &[&str]) -> String {
    let mut out = String::new();
    let mut i = 0;
    while i < run.len() {
        if !out.is_empty() {
            out.push(' ');
        }
        let w = run[i];
        let atom_len = |s: &str| {
            s.char_indices()
                .find(|&(_, c)| !(ident_char(c) || c == '.'))
                .map_or(s.len(), |(k, _)| k)
        };
        let unary = PAPER.contains(&w);
        if unary && let Some(next) = run.get(i + 1) {
            let n = atom_len(next);
            if n > 0 {
                out.push_str(&format!("{w}({}){}", &next[..n], &next[n..]));
                i += 2;
                continue;
            }
        }
        out.push_str(w);
        i += 1;
    }
    out
}

/// `s` cut at its top-level separators.
fn split_top(s: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let mut depth = 0i32;
    let mut start = 0;
    for (i, c) in s.char_indices() {
        match c {
            '(' | '[' | '<' => depth += 1,
            ')' | ']' | '>' => depth -= 1,
            ',' | '=' | '≈' | '→' if depth <= 0 => {
                out.push(&s[start..i]);
                start = i + c.len_utf8();
            }
            _ => {}
        }
    }
    out.push(&s[start..]);
    out
}

/// `s` without the brackets that open or close outside it (`(and (1, 3)` → `(1, 3)`).
fn balanced(s: &str) -> &str {
    let mut s = s.trim().trim_end_matches([',', '.']).trim();
    loop {
        let opens = s.matches('(').count();
        let closes = s.matches(')').count();
        if closes > opens && s.ends_with(')') {
            s = s[..s.len() - 1].trim_end();
        } else if opens > closes && s.starts_with('(') {
            s = s[1..].trim_start();
        } else {
            return s;
        }
    }
}

/// `e` with every run of single-letter names read as their product.
fn split_letters(e: &Expr, known: &Known<'_>) -> Expr {
    e.rewrite(&mut |n| {
        let ExprKind::Var(name) = &n.kind else {
            return None;
        };
        let letters = known.letters(name)?;
        let var = |s: &String| Expr {
            kind: ExprKind::Var(s.clone()),
            span: n.span,
        };
        let mut it = letters.iter();
        let first = var(it.next()?);
        Some(it.fold(first, |acc, s| Expr {
            kind: ExprKind::Binary(BinOp::Mul, Box::new(acc), Box::new(var(s))),
            span: n.span,
        }))
    })
}

/// Whether `e` is a bare number (`2`, `−1`): prose numbers ("entry (1, 2)", "a factor 2")
/// are too common to be read as formulas.
fn bare_number(e: &Expr) -> bool {
    match &e.kind {
        ExprKind::Number { .. } => true,
        ExprKind::Neg(inner) => bare_number(inner),
        _ => false,
    }
}

/// Every formula `text` writes: the source text of each and its parse, in which every
/// name is known. A list or matrix also gives its items (an entry shown is shown).
pub fn formulas_in(text: &str, known: &Known<'_>) -> Vec<(String, Expr)> {
    let mut out: Vec<(String, Expr)> = Vec::new();
    let mut add = |src: &str, e: Expr| {
        let mut items = vec![e];
        let mut i = 0;
        while i < items.len() {
            if let ExprKind::List(xs) = &items[i].kind {
                let xs = xs.clone();
                items.extend(xs);
            }
            i += 1;
        }
        for e in items {
            let all_known = e.variables().iter().all(|(n, _)| known.name(n));
            if all_known && !bare_number(&e) && !out.iter().any(|(_, o)| o == &e) {
                out.push((src.to_string(), e));
            }
        }
    };
    for run in runs(text, known) {
        let whole = balanced(&run);
        if let Ok(e) = parse(whole) {
            add(whole, split_letters(&e, known));
            continue;
        }
        for piece in split_top(&run) {
            let piece = balanced(piece);
            if let Ok(e) = parse(piece) {
                add(piece, split_letters(&e, known));
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::print;

    fn read(text: &str) -> Vec<String> {
        let names = |n: &str| ["x", "y", "z", "w", "theta", "dx", "ex", "pi"].contains(&n);
        formulas_in(text, &Known { names: &names })
            .into_iter()
            .map(|(_, e)| print(&e))
            .collect()
    }

    #[test]
    fn formulas_are_read_out_of_prose_in_both_languages() {
        assert_eq!(read("…so the angle is 2π − θ."), vec!["2 * π - θ"]);
        assert_eq!(read("따라서 각은 2π − θ입니다."), vec!["2 * π - θ"]);
        assert_eq!(
            read("translate(dx + ex, 0, 0)."),
            vec!["translate(dx + ex, 0, 0)"]
        );
        assert_eq!(read("Its second entry: so it is sin θ."), vec!["sin(θ)"]);
        assert_eq!(
            read("Then point(cos(θ), sin(θ), 0) is it"),
            vec!["point(cos(θ), sin(θ), 0)"]
        );
    }

    #[test]
    fn a_label_of_several_formulas_and_letters_written_together() {
        assert_eq!(
            read("2xz + 2wy, 2xz − 2wy"),
            vec!["2 * (x * z) + 2 * (w * y)", "2 * (x * z) - 2 * (w * y)"]
        );
        // A matrix gives its entries too.
        assert_eq!(read("[[x, 2xy], [0, 1]]").len(), 5);
    }

    #[test]
    fn prose_numbers_and_unknown_names_are_not_formulas() {
        assert!(read("entry (1, 2) has a factor 2").is_empty());
        assert!(read("the angle between q and r").is_empty());
    }
}
