//! The syntax tree of an expression, every node with the span it came from.

use super::error::Span;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BinOp {
    Add,
    Sub,
    /// `*`: the product of numbers, matrices, a matrix and a vector, or the Hamilton
    /// product of two quaternions.
    Mul,
    /// `a·b` where neither side is surely a number (see [`super::product`]): the dot
    /// product of two vectors or two quaternions; with a number on either side (known only
    /// when evaluated, `t·v`), the product. `2·v`, `cos(θ)·v` parse as [`BinOp::Mul`].
    Dot,
    /// `a×b` where neither side is surely a number: the cross product of two 3-vectors; with
    /// a number on either side, the product. `3×x` parses as [`BinOp::Mul`].
    Cross,
    Div,
    Pow,
    /// `==`: equal within tolerance.
    Eq,
    /// `!=`: not equal within tolerance (`a != b` is `not (a == b)`).
    NotEq,
    /// `<`, `<=`, `>`, `>=` between numbers, within tolerance: `a <= b` holds when a is at
    /// most b up to rounding, `a < b` when a is below b by more than rounding.
    Less,
    LessEq,
    Greater,
    GreaterEq,
}

impl BinOp {
    /// True for `==`, `!=` and the four orderings: the operators of a claim.
    pub fn is_comparison(self) -> bool {
        matches!(
            self,
            BinOp::Eq
                | BinOp::NotEq
                | BinOp::Less
                | BinOp::LessEq
                | BinOp::Greater
                | BinOp::GreaterEq
        )
    }

    pub fn symbol(self) -> &'static str {
        match self {
            BinOp::Add => "+",
            BinOp::Sub => "-",
            BinOp::Mul => "*",
            BinOp::Dot => "·",
            BinOp::Cross => "×",
            BinOp::Div => "/",
            BinOp::Pow => "^",
            BinOp::Eq => "==",
            BinOp::NotEq => "!=",
            BinOp::Less => "<",
            BinOp::LessEq => "<=",
            BinOp::Greater => ">",
            BinOp::GreaterEq => ">=",
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum ExprKind {
    /// A literal; `text` as typed (for precision), `degrees` when marked `deg`/`°`
    /// (then `value` is already in radians).
    Number {
        value: f64,
        text: String,
        degrees: bool,
    },
    Var(String),
    Neg(Box<Expr>),
    Binary(BinOp, Box<Expr>, Box<Expr>),
    Call {
        name: String,
        name_span: Span,
        args: Vec<Expr>,
    },
    /// `[a, b, c]`: a vector, or a matrix when its items are rows.
    List(Vec<Expr>),
    /// `e.x`, `e.y`, `e.z`, `e.w`.
    Field(Box<Expr>, String),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Expr {
    pub kind: ExprKind,
    pub span: Span,
}

impl Expr {
    /// Every variable name the expression reads, in order of first appearance.
    pub fn variables(&self) -> Vec<(String, Span)> {
        let mut out: Vec<(String, Span)> = Vec::new();
        self.walk(&mut |e| {
            if let ExprKind::Var(n) = &e.kind
                && !out.iter().any(|(m, _)| m == n)
            {
                out.push((n.clone(), e.span));
            }
        });
        out
    }

    /// Visit this node and all below it, parents first.
    pub fn walk(&self, f: &mut impl FnMut(&Expr)) {
        f(self);
        match &self.kind {
            ExprKind::Number { .. } | ExprKind::Var(_) => {}
            ExprKind::Neg(e) | ExprKind::Field(e, _) => e.walk(f),
            ExprKind::Binary(_, a, b) => {
                a.walk(f);
                b.walk(f);
            }
            ExprKind::Call { args, .. } | ExprKind::List(args) => {
                for a in args {
                    a.walk(f);
                }
            }
        }
    }

    /// A copy of the tree in which each node that `f` maps to `Some(replacement)` is
    /// replaced (and not visited further); every other node is copied with its children
    /// rewritten. Nodes are offered parents first, in the order of [`Expr::walk`].
    pub fn rewrite(&self, f: &mut impl FnMut(&Expr) -> Option<Expr>) -> Expr {
        if let Some(r) = f(self) {
            return r;
        }
        let kind = match &self.kind {
            ExprKind::Number { .. } | ExprKind::Var(_) => self.kind.clone(),
            ExprKind::Neg(e) => ExprKind::Neg(Box::new(e.rewrite(f))),
            ExprKind::Field(e, name) => ExprKind::Field(Box::new(e.rewrite(f)), name.clone()),
            ExprKind::Binary(op, a, b) => {
                let a = a.rewrite(f);
                ExprKind::Binary(*op, Box::new(a), Box::new(b.rewrite(f)))
            }
            ExprKind::Call {
                name,
                name_span,
                args,
            } => ExprKind::Call {
                name: name.clone(),
                name_span: *name_span,
                args: args.iter().map(|a| a.rewrite(f)).collect(),
            },
            ExprKind::List(items) => ExprKind::List(items.iter().map(|i| i.rewrite(f)).collect()),
        };
        Expr {
            kind,
            span: self.span,
        }
    }
}
