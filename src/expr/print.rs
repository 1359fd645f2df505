//! Printing a syntax tree back as text: the "interpreted as …" echo of an answer.
//! Parentheses appear only where precedence needs them; `theta` prints as `θ`,
//! degree literals as `30°`.

use super::ast::{BinOp, Expr, ExprKind};
use super::lexer::greek_for;

/// How tightly an expression binds when printed: 1 (`==`) … 6 (a primary).
pub fn precedence(e: &Expr) -> u8 {
    match &e.kind {
        ExprKind::Binary(op, ..) if op.is_comparison() => 1,
        ExprKind::Binary(BinOp::Add | BinOp::Sub, ..) => 2,
        ExprKind::Binary(BinOp::Mul | BinOp::Dot | BinOp::Cross | BinOp::Div, ..) => 3,
        ExprKind::Neg(_) => 4,
        ExprKind::Binary(BinOp::Pow, ..) => 5,
        _ => 6,
    }
}

/// A name with Greek spelled as the letter: `theta_x` → `θ_x`.
pub fn display_name(name: &str) -> String {
    let (head, tail) = match name.find('_') {
        Some(i) => (&name[..i], &name[i..]),
        None => (name, ""),
    };
    match greek_for(head) {
        Some(g) => format!("{g}{tail}"),
        None => name.to_string(),
    }
}

/// The expression as canonical text.
pub fn print(e: &Expr) -> String {
    let wrap = |child: &Expr, min: u8| {
        if precedence(child) < min {
            format!("({})", print(child))
        } else {
            print(child)
        }
    };
    match &e.kind {
        ExprKind::Number { text, degrees, .. } => {
            if *degrees {
                format!("{text}°")
            } else {
                text.clone()
            }
        }
        ExprKind::Var(n) => display_name(n),
        ExprKind::Neg(inner) => format!("-{}", wrap(inner, 4)),
        ExprKind::Binary(op, a, b) => {
            let p = precedence(e);
            let (lmin, rmin) = match op {
                BinOp::Pow => (p + 1, p - 1), // right-associative; -x as exponent is fine
                // `==` does not chain: both sides of a comparison in a comparison keep
                // their parentheses.
                BinOp::Eq | BinOp::NotEq => (p + 1, p + 1),
                // Left-associative: a right operand of the same precedence keeps its
                // parentheses, so `a * (b * c)` is not echoed as `(a * b) * c` (which
                // rounds differently, and fails differently for `v * (M * v)`).
                _ => (p, p + 1),
            };
            format!("{} {} {}", wrap(a, lmin), op.symbol(), wrap(b, rmin))
        }
        ExprKind::Call { name, args, .. } => {
            let a: Vec<String> = args.iter().map(print).collect();
            format!("{name}({})", a.join(", "))
        }
        ExprKind::List(items) => {
            let a: Vec<String> = items.iter().map(print).collect();
            format!("[{}]", a.join(", "))
        }
        // A whole number keeps its parentheses: `(1).x` printed as `1.x` would read as `1.`
        // then `x`. (`1.5.x`, `1..x`, `1e5.x` and `30°.x` read back as they are.)
        ExprKind::Field(inner, f) => match &inner.kind {
            ExprKind::Number {
                text,
                degrees: false,
                ..
            } if text.bytes().all(|b| b.is_ascii_digit()) => format!("({text}).{f}"),
            _ => format!("{}.{f}", wrap(inner, 6)),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::parse;

    fn round(s: &str) -> String {
        print(&parse(s).unwrap())
    }

    #[test]
    fn prints_canonically() {
        assert_eq!(round("((1+2))*3"), "(1 + 2) * 3");
        assert_eq!(round("1-(2-3)"), "1 - (2 - 3)");
        assert_eq!(round("(1-2)-3"), "1 - 2 - 3");
        assert_eq!(round("-x^2"), "-x ^ 2");
        assert_eq!(round("(-x)^2"), "(-x) ^ 2");
        assert_eq!(round("2^3^2"), "2 ^ 3 ^ 2");
        assert_eq!(round("(2^3)^2"), "(2 ^ 3) ^ 2");
        assert_eq!(round("rot_z(30deg)*[1,0,0,1]"), "rot_z(30°) * [1, 0, 0, 1]");
        assert_eq!(round("cos(θ)+theta_x"), "cos(θ) + θ_x");
        assert_eq!(round("(a+b).x"), "(a + b).x");
        assert_eq!(round("a+(b+c)"), "a + (b + c)");
        assert_eq!(round("a*(b*c)"), "a * (b * c)");
        assert_eq!(round("a*(b/c)"), "a * (b / c)");
        assert_eq!(round("a*b*c"), "a * b * c");
        assert_eq!(round("(a==b)==(c==d)"), "(a == b) == (c == d)");
        assert_eq!(round("(1).x"), "(1).x");
        assert_eq!(round("(30deg).x"), "30°.x");
        assert_eq!(round("(1.5).x"), "1.5.x");
        assert_eq!(round("1..x"), "1..x");
    }
}
