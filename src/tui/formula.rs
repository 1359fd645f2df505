//! The Unicode formula printer: an expression's syntax tree as a reader would write it.
//!
//! `theta` is `θ`, `x^2` is `x²`, `inverse(R)` is `R⁻¹`, `transpose(R)` is `Rᵀ`,
//! `sqrt(x)` is `√x`, `2 * b` is `2·b` (`2θ` for a number times a name; a product of two
//! names keeps its `*`, as `a·b` is their dot product), `dot(a, b)` is `a·b` and
//! `cross(a, b)` `a×b` when typed so (ASCII writes them `dot(a, b)`, `cross(a, b)`), `a - b` is
//! `a − b`, `a / b` is `a/b`, `30deg` is `30°`, and a matrix literal prints on several
//! lines in aligned brackets ([`block`]). With [`Glyphs::Ascii`] the same trees print in
//! plain ASCII (`theta`, `x^2`, `sqrt(x)`, `*`), for terminals without Unicode.

use std::cell::Cell;

use crate::expr::print::display_name;
use crate::expr::product::surely_number;
use crate::expr::{BinOp, Expr, ExprKind};

/// Which characters formulas are written with.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Glyphs {
    /// θ, ², √, ·, −, ⎡ ⎤.
    Unicode,
    /// Plain ASCII only.
    Ascii,
}

/// As in `expr::print`, except that postfix marks (`Rᵀ`) and `√x` bind like a power.
fn precedence(e: &Expr) -> u8 {
    match &e.kind {
        ExprKind::Call { name, args, .. } if postfix(name, args.len()).is_some() => 5,
        ExprKind::Call { name, args, .. } if name == "sqrt" && args.len() == 1 => 5,
        _ => crate::expr::print::precedence(e),
    }
}

/// Calls written as a postfix mark on their argument: `Rᵀ`, `R⁻¹`.
fn postfix(name: &str, arity: usize) -> Option<(&'static str, &'static str)> {
    match (name, arity) {
        ("transpose", 1) => Some(("ᵀ", "^T")),
        ("inverse", 1) => Some(("⁻¹", "^-1")),
        _ => None,
    }
}

/// The superscript form of an integer exponent's text, if every character has one.
fn superscript(text: &str) -> Option<String> {
    text.chars()
        .map(|c| match c {
            '0' => Some('⁰'),
            '1' => Some('¹'),
            '2' => Some('²'),
            '3' => Some('³'),
            '4' => Some('⁴'),
            '5' => Some('⁵'),
            '6' => Some('⁶'),
            '7' => Some('⁷'),
            '8' => Some('⁸'),
            '9' => Some('⁹'),
            '-' => Some('⁻'),
            'n' => Some('ⁿ'),
            _ => None,
        })
        .collect()
}

/// The exponent's text when it is a whole number, `-n`, or the name `n`.
fn simple_exponent(e: &Expr) -> Option<String> {
    match &e.kind {
        ExprKind::Number {
            text,
            degrees: false,
            ..
        } if text.chars().all(|c| c.is_ascii_digit()) => Some(text.clone()),
        // One minus only: `x^--2` stays `x^(−−2)` (it reads back one way).
        ExprKind::Neg(inner) => simple_exponent(inner)
            .filter(|t| t.bytes().all(|b| b.is_ascii_digit()))
            .map(|t| format!("-{t}")),
        ExprKind::Var(n) if n == "n" => Some("n".into()),
        _ => None,
    }
}

/// `θ` or `θ²`: what a number can stand right before (`2θ`, `2θ²`).
fn is_name_or_power_of_one(e: &Expr) -> bool {
    match &e.kind {
        ExprKind::Var(_) => true,
        ExprKind::Binary(BinOp::Pow, base, _) => matches!(base.kind, ExprKind::Var(_)),
        _ => false,
    }
}

/// The expression on one line.
pub fn inline(e: &Expr, glyphs: Glyphs) -> String {
    Printer {
        glyphs,
        juxtapose: true,
        bars: Cell::default(),
    }
    .expr(e)
}

/// The expression for a display: a matrix literal (a list of equally long lists) as
/// rows in aligned brackets, anything else as one line.
pub fn block(e: &Expr, glyphs: Glyphs) -> Vec<String> {
    Printer {
        glyphs,
        juxtapose: true,
        bars: Cell::default(),
    }
    .block(e)
}

/// What a typed answer was read as ("interpreted as …"): as [`block`], except that every
/// product shows its `·`, so `2x` typed is echoed `2·x` and the student sees the product.
pub fn echo(e: &Expr, glyphs: Glyphs) -> Vec<String> {
    Printer {
        glyphs,
        juxtapose: false,
        bars: Cell::default(),
    }
    .block(e)
}

/// [`echo`] on one line (a cell of a matrix answer).
pub fn echo_inline(e: &Expr, glyphs: Glyphs) -> String {
    Printer {
        glyphs,
        juxtapose: false,
        bars: Cell::default(),
    }
    .expr(e)
}

impl Printer {
    fn block(&self, e: &Expr) -> Vec<String> {
        let p = self;
        match matrix_rows(e) {
            Some(rows) => {
                let cells: Vec<Vec<String>> = rows
                    .iter()
                    .map(|r| r.iter().map(|c| p.expr(c)).collect())
                    .collect();
                bracket_rows(&cells, self.glyphs)
            }
            None => vec![p.expr(e)],
        }
    }
}

/// The rows of a matrix literal: at least two rows, all lists of the same length ≥ 1.
fn matrix_rows(e: &Expr) -> Option<Vec<&[Expr]>> {
    let ExprKind::List(rows) = &e.kind else {
        return None;
    };
    let rows: Vec<&[Expr]> = rows
        .iter()
        .map(|r| match &r.kind {
            ExprKind::List(items) => Some(items.as_slice()),
            _ => None,
        })
        .collect::<Option<_>>()?;
    let cols = rows.first()?.len();
    (rows.len() >= 2 && cols >= 1 && rows.iter().all(|r| r.len() == cols)).then_some(rows)
}

/// Cells laid out in right-aligned columns between bracket pieces, one string per row.
pub fn bracket_rows(cells: &[Vec<String>], glyphs: Glyphs) -> Vec<String> {
    let cols = cells.iter().map(Vec::len).max().unwrap_or(0);
    let width = |s: &str| unicode_width::UnicodeWidthStr::width(s);
    let widths: Vec<usize> = (0..cols)
        .map(|c| {
            cells
                .iter()
                .filter_map(|r| r.get(c))
                .map(|s| width(s))
                .max()
                .unwrap_or(0)
        })
        .collect();
    let last = cells.len().saturating_sub(1);
    cells
        .iter()
        .enumerate()
        .map(|(i, row)| {
            let (open, close) = bracket_pieces(i, last, glyphs);
            let body: Vec<String> = widths
                .iter()
                .enumerate()
                .map(|(c, w)| {
                    let s = row.get(c).map_or("", String::as_str);
                    format!("{}{s}", " ".repeat(w.saturating_sub(width(s))))
                })
                .collect();
            format!("{open} {} {close}", body.join("  "))
        })
        .collect()
}

/// The bracket characters for row `i` of rows `0..=last`.
pub fn bracket_pieces(i: usize, last: usize, glyphs: Glyphs) -> (&'static str, &'static str) {
    match (glyphs, i) {
        (Glyphs::Unicode, 0) if last == 0 => ("[", "]"),
        (Glyphs::Unicode, 0) => ("⎡", "⎤"),
        (Glyphs::Unicode, i) if i == last => ("⎣", "⎦"),
        (Glyphs::Unicode, _) => ("⎢", "⎥"),
        (Glyphs::Ascii, i) if i == 0 || i == last => ("[", "]"),
        (Glyphs::Ascii, _) => ("|", "|"),
    }
}

struct Printer {
    glyphs: Glyphs,
    /// A number right before a name is written `2θ` (formulas in the text), not `2·θ`
    /// (the echo of what was typed).
    juxtapose: bool,
    /// The bars open at the current bracket level (`|`, `‖`): a second pair inside them
    /// is written in parentheses, `|a − (|b|)|`, so that it reads back one way.
    bars: Cell<(bool, bool)>,
}

impl Printer {
    fn pick<'a>(&self, unicode: &'a str, ascii: &'a str) -> &'a str {
        match self.glyphs {
            Glyphs::Unicode => unicode,
            Glyphs::Ascii => ascii,
        }
    }

    fn wrap(&self, child: &Expr, min: u8) -> String {
        // In ASCII a dot or cross product is a call, `dot(a, b)`: it needs no parentheses.
        let call = self.glyphs == Glyphs::Ascii
            && matches!(child.kind, ExprKind::Binary(BinOp::Dot | BinOp::Cross, ..));
        if precedence(child) < min && !call {
            format!("({})", self.unbarred(|| self.expr(child)))
        } else {
            self.expr(child)
        }
    }

    /// Prints inside brackets, where no bars are open.
    fn unbarred(&self, f: impl FnOnce() -> String) -> String {
        let outer = self.bars.replace((false, false));
        let s = f();
        self.bars.set(outer);
        s
    }

    /// `arg` between bars (`double`: `‖`), in parentheses when the same bars are open.
    fn barred(&self, arg: &Expr, double: bool) -> String {
        let outer = self.bars.get();
        let open = if double { outer.1 } else { outer.0 };
        let bar = if double { "‖" } else { "|" };
        self.bars.set(if double {
            (outer.0, true)
        } else {
            (true, outer.1)
        });
        let inner = self.expr(arg);
        self.bars.set(outer);
        if open {
            format!("({bar}{inner}{bar})")
        } else {
            format!("{bar}{inner}{bar}")
        }
    }

    fn name(&self, n: &str) -> String {
        match self.glyphs {
            Glyphs::Unicode => display_name(n),
            Glyphs::Ascii => n.to_string(),
        }
    }

    fn expr(&self, e: &Expr) -> String {
        match &e.kind {
            ExprKind::Number { text, degrees, .. } => {
                if *degrees {
                    format!("{text}{}", self.pick("°", "deg"))
                } else {
                    text.clone()
                }
            }
            ExprKind::Var(n) => self.name(n),
            ExprKind::Neg(inner) => format!("{}{}", self.pick("−", "-"), self.wrap(inner, 4)),
            ExprKind::Binary(op, a, b) => self.binary(e, *op, a, b),
            ExprKind::Call { name, args, .. } => self.call(name, args),
            ExprKind::List(items) => {
                let a = self.unbarred(|| {
                    items
                        .iter()
                        .map(|i| self.expr(i))
                        .collect::<Vec<_>>()
                        .join(", ")
                });
                format!("[{a}]")
            }
            ExprKind::Field(inner, f) => format!("{}.{f}", self.wrap(inner, 6)),
        }
    }

    fn binary(&self, e: &Expr, op: BinOp, a: &Expr, b: &Expr) -> String {
        let p = precedence(e);
        match op {
            BinOp::Pow => {
                let base = self.wrap(a, 6);
                match (
                    self.glyphs,
                    simple_exponent(b).and_then(|t| superscript(&t)),
                ) {
                    (Glyphs::Unicode, Some(sup)) => format!("{base}{sup}"),
                    _ => format!("{base}^{}", self.wrap(b, 6)),
                }
            }
            BinOp::Mul => {
                let left = self.wrap(a, p);
                let right = self.wrap(b, p + 1);
                let juxtapose = self.juxtapose
                    && matches!(a.kind, ExprKind::Number { degrees: false, .. })
                    && is_name_or_power_of_one(b)
                    && self.glyphs == Glyphs::Unicode;
                // `·` next to a surely-number side only: `q1·q2` would read as a dot product.
                let dot = surely_number(a) || surely_number(b);
                if juxtapose {
                    format!("{left}{right}")
                } else if dot {
                    format!("{left}{}{right}", self.pick("·", "*"))
                } else {
                    format!("{left}*{right}")
                }
            }
            BinOp::Dot | BinOp::Cross => {
                let (mark, call) = match op {
                    BinOp::Dot => ("·", "dot"),
                    _ => ("×", "cross"),
                };
                match self.glyphs {
                    Glyphs::Unicode => {
                        format!("{}{mark}{}", self.wrap(a, p), self.wrap(b, p + 1))
                    }
                    Glyphs::Ascii => {
                        let args = self.unbarred(|| format!("{}, {}", self.expr(a), self.expr(b)));
                        format!("{call}({args})")
                    }
                }
            }
            BinOp::Div => format!("{}/{}", self.wrap(a, p), self.wrap(b, p + 1)),
            // Left-associative, as `expr::print`: `a + (b + c)` keeps its parentheses (it
            // rounds differently from `(a + b) + c`, and reads back as written).
            BinOp::Add => format!("{} + {}", self.wrap(a, p), self.wrap(b, p + 1)),
            BinOp::Sub => format!(
                "{} {} {}",
                self.wrap(a, p),
                self.pick("−", "-"),
                self.wrap(b, p + 1)
            ),
            BinOp::Eq
            | BinOp::NotEq
            | BinOp::Less
            | BinOp::Greater
            | BinOp::LessEq
            | BinOp::GreaterEq => {
                let (unicode, ascii) = match op {
                    BinOp::Eq => ("=", "="),
                    BinOp::NotEq => ("≠", "!="),
                    BinOp::Less => ("<", "<"),
                    BinOp::Greater => (">", ">"),
                    BinOp::LessEq => ("≤", "<="),
                    _ => ("≥", ">="),
                };
                format!(
                    "{} {} {}",
                    self.wrap(a, 2),
                    self.pick(unicode, ascii),
                    self.wrap(b, 2)
                )
            }
        }
    }

    fn call(&self, name: &str, args: &[Expr]) -> String {
        if let (Some((uni, ascii)), [arg]) = (postfix(name, args.len()), args) {
            return format!("{}{}", self.wrap(arg, 6), self.pick(uni, ascii));
        }
        match (name, args, self.glyphs) {
            ("sqrt", [arg], Glyphs::Unicode) => format!("√{}", self.wrap(arg, 6)),
            ("abs", [arg], _) => self.barred(arg, false),
            ("norm" | "length", [arg], Glyphs::Unicode) => self.barred(arg, true),
            _ => {
                let a = self.unbarred(|| {
                    args.iter()
                        .map(|x| self.expr(x))
                        .collect::<Vec<_>>()
                        .join(", ")
                });
                format!("{name}({a})")
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::parse;

    fn uni(s: &str) -> String {
        inline(&parse(s).unwrap(), Glyphs::Unicode)
    }

    fn ascii(s: &str) -> String {
        inline(&parse(s).unwrap(), Glyphs::Ascii)
    }

    #[test]
    fn greek_superscripts_roots_and_products() {
        assert_eq!(uni("x*cos(theta) - y*sin(theta)"), "x·cos(θ) − y·sin(θ)");
        assert_eq!(uni("x^2 + y^-1"), "x² + y⁻¹");
        assert_eq!(uni("(a+b)^2"), "(a + b)²");
        assert_eq!(uni("x^(1/2)"), "x^(1/2)");
        assert_eq!(uni("sqrt(2)/2"), "√2/2");
        assert_eq!(uni("sqrt(x + 1)"), "√(x + 1)");
        assert_eq!(uni("2*theta"), "2θ");
        assert_eq!(uni("2*(a+b)"), "2·(a + b)");
        assert_eq!(uni("(a + b)/(c - d)"), "(a + b)/(c − d)");
        assert_eq!(uni("-theta"), "−θ");
        assert_eq!(uni("rot_z(30deg)"), "rot_z(30°)");
        assert_eq!(uni("inverse(rot_z(theta))"), "rot_z(θ)⁻¹");
        // A product of two names keeps its `*`: `Rᵀ·R` and `p·q` would read as dot products.
        assert_eq!(uni("transpose(R) * R"), "Rᵀ*R");
        assert_eq!(uni("q1·q2 + norm(a×x)"), "q1·q2 + ‖a×x‖");
        assert_eq!(uni("a×x.x"), "a·x.x", "a product with a number");
        assert_eq!(ascii("q1·q2 + 2·(a×x)"), "dot(q1, q2) + 2*cross(a, x)");
        assert_eq!(uni("cos(t)*v + 2*(a*b)"), "cos(t)·v + 2·(a*b)");
        assert_eq!(uni("norm(v) + abs(x)"), "‖v‖ + |x|");
        // A pair of bars inside the same bars is put in parentheses (it reads back one way).
        assert_eq!(uni("abs(a - abs(b))"), "|a − (|b|)|");
        assert_eq!(uni("abs(abs(x))"), "|(|x|)|");
        assert_eq!(uni("abs(f(abs(x)))"), "|f(|x|)|");
        assert_eq!(uni("norm(v - abs(x) * w)"), "‖v − |x|·w‖");
        assert_eq!(ascii("abs(a - abs(b))"), "|a - (|b|)|");
        assert_eq!(uni("a == b"), "a = b");
        assert_eq!(uni("p*q != q*p"), "p*q ≠ q*p");
        assert_eq!(uni("a <= b"), "a ≤ b");
        assert_eq!(uni("a - (b - c)"), "a − (b − c)");
        assert_eq!(uni("x^n"), "xⁿ");
    }

    #[test]
    fn ascii_stays_ascii() {
        for s in [
            "x*cos(theta) - y*sin(theta)",
            "x^2 + sqrt(y)",
            "inverse(R) * transpose(R)",
            "30deg",
            "norm(v)",
        ] {
            let out = ascii(s);
            assert!(out.is_ascii(), "{out}");
        }
        assert_eq!(ascii("x^2 + sqrt(y)"), "x^2 + sqrt(y)");
        assert_eq!(ascii("inverse(R)"), "R^-1");
        assert_eq!(ascii("2*theta"), "2*theta");
        assert_eq!(ascii("a != b"), "a != b");
        assert_eq!(ascii("a >= b"), "a >= b");
    }

    #[test]
    fn matrices_print_in_aligned_brackets() {
        let e = parse("[[cos(theta), -sin(theta)], [sin(theta), cos(theta)]]").unwrap();
        assert_eq!(
            block(&e, Glyphs::Unicode),
            ["⎡ cos(θ)  −sin(θ) ⎤", "⎣ sin(θ)   cos(θ) ⎦"]
        );
        assert_eq!(
            block(
                &parse("[[1, 0, 0], [0, 1, 0], [0, 0, 1]]").unwrap(),
                Glyphs::Ascii
            ),
            ["[ 1  0  0 ]", "| 0  1  0 |", "[ 0  0  1 ]"]
        );
        assert_eq!(
            block(&parse("[1, 2, 3]").unwrap(), Glyphs::Unicode),
            ["[1, 2, 3]"]
        );
        assert_eq!(
            block(&parse("[[1, 2], [3]]").unwrap(), Glyphs::Unicode),
            ["[[1, 2], [3]]"]
        );
    }
}
