//! Names as students write them on paper, read against the names a step defines: a
//! subscript typed without its underscore (`θx`, `thetax`) is `θ_x` when that variable
//! exists, and a run of single-letter names written together (`xz`) is their product
//! `x·z` — STACK's "insert stars" for single-letter variables. A name that exists is
//! never split or changed, and neither reading is taken when both are possible, when a
//! letter is a constant (`i`, `j`, `k`, `e`) or when a name of the step is one edit away
//! (then `xz` is more likely a typo of `xy` than a product).

use super::ast::{BinOp, Expr, ExprKind};
use super::env::CONSTANTS;
use super::functions::lookup;
use super::print::display_name;
use crate::text::Said;
use crate::text::expr as t;

/// How an undefined name is read.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Reading {
    /// The defined name with an underscore the student left out: `thetax` → `theta_x`.
    Subscript(String),
    /// The single-letter names whose product it is: `xz` → `x`, `z`.
    Product(Vec<String>),
}

/// A one-letter name: an ASCII letter, or a Greek letter spelled out (`theta`).
fn is_letter(name: &str) -> bool {
    (name.len() == 1 && name.bytes().all(|b| b.is_ascii_alphabetic()))
        || crate::expr::lexer::greek_for(name).is_some_and(|g| g != 'π')
}

/// The reading of `name` against the names `known` (the step's params, defs, given data
/// and variables), or `None` when it has none, or more than one.
pub fn reading(name: &str, known: &[&str]) -> Option<Reading> {
    if known.contains(&name) || CONSTANTS.contains(&name) || lookup(name).is_some() {
        return None;
    }
    let subscripts: Vec<&str> = known
        .iter()
        .copied()
        .filter(|k| k.contains('_') && k.replace('_', "") == name)
        .collect();
    let letters: Vec<&str> = known
        .iter()
        .copied()
        .filter(|k| is_letter(k) && !CONSTANTS.contains(k))
        .collect();
    // A longer name one edit away (`xy` for `xz`): a typo more likely than a product. (The
    // letters themselves are one edit from a run of two.)
    let near = |k: &str| !is_letter(k) && strsim::damerau_levenshtein(k, name) <= 1;
    let near = known.iter().any(|k| near(k));
    let split = super::suggest::split_names(name, &letters);
    match (subscripts.as_slice(), split) {
        ([one], None) => Some(Reading::Subscript((*one).to_string())),
        ([], Some(parts)) if !near => Some(Reading::Product(
            parts.into_iter().map(str::to_string).collect(),
        )),
        _ => None,
    }
}

/// `e` with every undefined name that has a [`reading`] rewritten to it, and for each a
/// note for the echo ("'θx' is read as θ_x"). `src` is the text `e` was parsed from.
pub fn resolve(src: &str, e: &Expr, known: &[&str]) -> (Expr, Vec<Said>) {
    let mut notes = Vec::new();
    let out = e.rewrite(&mut |node| {
        let ExprKind::Var(name) = &node.kind else {
            return None;
        };
        let read = reading(name, known)?;
        let typed = src
            .get(node.span.start..node.span.end)
            .map_or_else(|| display_name(name), str::to_string);
        let var = |n: &str| Expr {
            kind: ExprKind::Var(n.to_string()),
            span: node.span,
        };
        let (new, shown) = match read {
            Reading::Subscript(n) => (var(&n), display_name(&n)),
            Reading::Product(parts) => {
                let mut it = parts.iter();
                let first = var(it.next()?);
                let product = it.fold(first, |acc, p| Expr {
                    kind: ExprKind::Binary(BinOp::Mul, Box::new(acc), Box::new(var(p))),
                    span: node.span,
                });
                let shown: Vec<String> = parts.iter().map(|p| display_name(p)).collect();
                (product, shown.join("·"))
            }
        };
        let note = t::NAME_READ_AS.with(&[("typed", &typed), ("read", &shown)]);
        if !notes.contains(&note) {
            notes.push(note);
        }
        Some(new)
    });
    (out, notes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::{parse, print};

    fn read(s: &str, known: &[&str]) -> (String, Vec<String>) {
        let (e, notes) = resolve(s, &parse(s).unwrap(), known);
        (
            print(&e),
            notes.iter().map(|n| n.en().to_string()).collect(),
        )
    }

    #[test]
    fn a_subscript_without_its_underscore_is_the_variable() {
        let euler = ["theta_x", "theta_y", "theta_z"];
        assert_eq!(
            read("θx + thetay", &euler),
            (
                "θ_x + θ_y".into(),
                vec![
                    "'θx' is read as θ_x".into(),
                    "'thetay' is read as θ_y".into()
                ]
            )
        );
        // A name that exists is left alone; so is one with no reading.
        assert_eq!(read("θ_x", &euler).0, "θ_x");
        assert_eq!(read("thetaw", &euler).0, "thetaw");
        // Two readings (θ_x and θ·x): neither.
        assert_eq!(read("θx", &["theta_x", "theta", "x"]).0, "thetax");
    }

    #[test]
    fn single_letters_written_together_are_a_product() {
        let (e, notes) = read("2xz", &["x", "z"]);
        assert_eq!(e, "2 * (x * z)");
        assert_eq!(notes, ["'xz' is read as x·z"]);
        assert_eq!(read("xyz", &["x", "y", "z"]).0, "x * y * z");
        // A name that exists is never split; constants, unknown letters and near names stop it.
        assert_eq!(read("xz", &["x", "z", "xz"]).0, "xz");
        assert_eq!(read("xk", &["x"]).0, "xk");
        assert_eq!(read("xe", &["x", "e"]).0, "xe");
        assert_eq!(read("xw", &["x", "z"]).0, "xw");
        assert_eq!(read("xz", &["x", "z", "xy"]).0, "xz", "xy is one edit away");
        assert_eq!(
            read("tθ", &["t", "theta"]).0,
            "t * θ",
            "a Greek letter is a letter"
        );
        // A function's name is not a product of letters.
        assert_eq!(read("cos", &["c", "o", "s"]).0, "cos");
        let ko = resolve("xz", &parse("xz").unwrap(), &["x", "z"]).1;
        assert_eq!(ko[0].get(crate::text::Lang::Ko), "'xz'는 x·z로 읽습니다");
    }
}
