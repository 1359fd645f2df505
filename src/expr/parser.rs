//! A recursive-descent parser with precedence climbing and a nesting limit.
//!
//! ```text
//! expr    := sum (('==' | '=' | '!=' | '<' | …) sum)?
//! sum     := product (('+' | '-') product)*
//! product := unary (('*' | '·' | '×' | '/') unary | unary)*   (the second: a number right
//!            before a name, '(' or '√': 2x, 3π/4, 2(x+1); a call before a name or a call:
//!            cos(a)cos(b), sin(θ) x)
//! unary   := '-' unary | power
//! power   := root ('^' unary | '^T' | superscript)?  (right-associative; -x^2 = -(x^2))
//! root    := '√' primary ('.' name)* | postfix
//! postfix := primary ('.' name | 'ᵀ' | '⁻¹')*
//! primary := number | name | name '(' args ')' | '(' expr ')' | '[' args ']'
//!          | '|' expr '|' | '‖' expr '‖'
//! ```
//! This reads what the formula printer writes: `√x` is `sqrt(x)`, `Rᵀ` and `R^T` are
//! `transpose(R)`, `R⁻¹` is `inverse(R)`, `x²` is `x^2`, `|x|` is `abs(x)` (the length of a
//! vector or quaternion), `‖v‖` is `norm(v)`. `a·b` and `a×b` are read by
//! [`super::product`]: a dot or cross product, or a product next to a number. The parser
//! never splits a name (`2xz` is `2·xz`; `expr::names` reads it against the step's names).
//! Other operands side by side (`x y`, `x cos(t)`, `2 x`) are an error that asks "missing
//! `*`?"; so is `√x²`, which reads two ways.
//!
//! The syntax tree is at most [`MAX_DEPTH`] levels deep: every bracket, call, unary minus
//! and `^` is a level, and so is every operator of a chain (`a + b + c` is `(a + b) + c`)
//! and every `.x` access, so that evaluating, printing or dropping a tree never runs out
//! of stack however the 4096 bytes of input are spent.

use super::ast::{BinOp, Expr, ExprKind};
use super::error::{ExprError, Span, quote};
use super::functions::lookup;
use super::lexer::{Tok, Token, lex};
use super::product::product;
use super::say::say;
use crate::text::expr as t;

/// Deepest nesting of parentheses, brackets, calls and operators accepted.
pub const MAX_DEPTH: usize = 64;

/// Parse a whole expression.
pub fn parse(src: &str) -> Result<Expr, ExprError> {
    let tokens = lex(src)?;
    if tokens.is_empty() {
        return Err(ExprError::new(
            t::INPUT_EMPTY.said(),
            Span::new(0, src.len()),
        ));
    }
    let mut p = Parser {
        src,
        tokens,
        pos: 0,
        depth: 0,
        bars: Bars::default(),
    };
    let e = p.expr()?;
    if let Some(t) = p.peek() {
        let t = t.clone();
        return Err(p.trailing(&e, &t));
    }
    Ok(e)
}

struct Parser<'a> {
    src: &'a str,
    tokens: Vec<Token>,
    pos: usize,
    depth: usize,
    bars: Bars,
}

/// Which bars are open at the current bracket level: a `|` there closes `|…|` (and `‖`
/// closes `‖…‖`). Parentheses, brackets and calls start a level with none open.
#[derive(Debug, Clone, Copy, Default)]
struct Bars {
    single: bool,
    double: bool,
}

impl Bars {
    /// Whether `t` closes a bar that is open.
    fn closes(self, t: &Tok) -> bool {
        (self.single && *t == Tok::Bar) || (self.double && *t == Tok::DoubleBar)
    }
}

impl Parser<'_> {
    fn peek(&self) -> Option<&Token> {
        self.tokens.get(self.pos)
    }

    fn peek_tok(&self) -> Option<&Tok> {
        self.peek().map(|t| &t.tok)
    }

    fn next(&mut self) -> Option<Token> {
        let t = self.tokens.get(self.pos).cloned();
        self.pos += 1;
        t
    }

    fn end_span(&self) -> Span {
        Span::new(self.src.len(), self.src.len())
    }

    /// The source text of a span, shortened for a message.
    fn snippet(&self, span: Span) -> String {
        quote(self.src.get(span.start..span.end).unwrap_or("…"))
    }

    /// "missing `*`?" for two operands side by side; "missing parentheses?" when the
    /// first is a function name (`sin x`), and "no space" for `30 deg`.
    fn missing_star(&self, before: &Expr, next: &Token, or_comma: bool) -> ExprError {
        // A function without parentheses (`sin x`) and `30 deg` are named whole; a missing
        // `*` points at the gap: the operand that follows without an operator.
        let span = before.span.to(next.span);
        let gap = next.span;
        let typed = |s: Span| {
            self.src
                .get(s.start..s.end)
                .filter(|t| t.chars().count() <= 24)
        };
        let after_next = self
            .tokens
            .iter()
            .position(|t| t.span == next.span)
            .and_then(|k| self.tokens.get(k + 1))
            .map(|t| &t.tok);
        let called = after_next == Some(&Tok::LParen);
        match (&before.kind, &next.tok) {
            (ExprKind::Var(name), _) if is_function_name(name) => {
                let arg = match next.tok {
                    Tok::Number { .. } | Tok::Ident(_) if !called => {
                        typed(next.span).unwrap_or("…")
                    }
                    _ => "…",
                };
                return ExprError::new(
                    t::MISSING_PARENTHESES.with(&[("name", name), ("arg", &arg)]),
                    span,
                );
            }
            (ExprKind::Number { degrees: false, .. }, Tok::Ident(d)) if d == "deg" && !called => {
                let n = typed(before.span).unwrap_or("30");
                return ExprError::new(t::DEGREES_WITH_SPACE.with(&[("n", &n)]), span);
            }
            _ => {}
        }
        let ask = if or_comma {
            t::MISSING_STAR_OR_COMMA
        } else {
            t::MISSING_STAR
        };
        ExprError::new(
            ask.with(&[
                ("before", &self.snippet(before.span)),
                ("after", &self.snippet(next.span)),
            ]),
            gap,
        )
    }

    fn enter(&mut self, span: Span) -> Result<(), ExprError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(ExprError::new(
                t::NESTED_TOO_DEEPLY.with(&[("max", &MAX_DEPTH)]),
                span,
            ));
        }
        Ok(())
    }

    fn leave(&mut self) {
        self.depth -= 1;
    }

    /// One more operator of a chain (`+`, `*`, `.x`, …): a level of the tree, like a bracket.
    fn enter_chain(&mut self, span: Span) -> Result<(), ExprError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(ExprError::new(
                t::CHAINED_TOO_LONG.with(&[("max", &MAX_DEPTH)]),
                span,
            ));
        }
        Ok(())
    }

    /// The error for a token left over after a complete expression.
    fn trailing(&self, before: &Expr, t: &Token) -> ExprError {
        match &t.tok {
            Tok::Number { .. }
            | Tok::Ident(_)
            | Tok::LParen
            | Tok::LBracket
            | Tok::Root
            | Tok::Bar
            | Tok::DoubleBar => self.missing_star(before, t, false),
            Tok::Superscript(_) | Tok::Transpose => ExprError::new(
                say(
                    t::CANNOT_FOLLOW,
                    &[("before", &self.snippet(before.span))],
                    &[("mark", &t.tok.describe())],
                ),
                t.span,
            ),
            Tok::RParen => ExprError::new(t::UNMATCHED_PAREN.said(), t.span),
            Tok::RBracket => ExprError::new(t::UNMATCHED_BRACKET.said(), t.span),
            Tok::Comma => ExprError::new(t::COMMA_OUTSIDE_BRACKETS.said(), t.span),
            other => ExprError::new(
                say(t::UNEXPECTED, &[], &[("what", &other.describe())]),
                t.span,
            ),
        }
    }

    fn expr(&mut self) -> Result<Expr, ExprError> {
        let lhs = self.sum()?;
        if let Some(op) = self.peek_tok().and_then(comparison) {
            let t = self.next();
            let rhs = self.operand_after(t, Self::sum)?;
            if self.peek_tok().and_then(comparison).is_some() {
                let span = self.peek().map_or(self.end_span(), |t| t.span);
                return Err(ExprError::new(
                    t::CHAINED_COMPARISON.with(&[("op", &op.symbol())]),
                    span,
                ));
            }
            return Ok(binary(op, lhs, rhs));
        }
        Ok(lhs)
    }

    /// Parse the right operand of the operator token `op`, naming it when missing.
    fn operand_after(
        &mut self,
        op: Option<Token>,
        rule: fn(&mut Self) -> Result<Expr, ExprError>,
    ) -> Result<Expr, ExprError> {
        let op_span = op.as_ref().map_or(self.end_span(), |t| t.span);
        let closing = self.peek_tok().is_some_and(|t| self.bars.closes(t));
        let missing = closing
            || matches!(
                self.peek_tok(),
                None | Some(
                    Tok::RParen
                        | Tok::RBracket
                        | Tok::Comma
                        | Tok::EqEq
                        | Tok::NotEq
                        | Tok::Less
                        | Tok::LessEq
                        | Tok::Greater
                        | Tok::GreaterEq
                        | Tok::Plus
                        | Tok::Star
                        | Tok::MidDot
                        | Tok::Times
                        | Tok::Slash
                        | Tok::Caret
                )
            );
        // `|a − |b||`: the bar after the operator opens a second pair, not the first's end.
        let nested = closing
            && self
                .tokens
                .get(self.pos + 1)
                .is_some_and(|t| starts_operand(&t.tok) || matches!(t.tok, Tok::Minus));
        if nested {
            let bar = self.peek().map_or(op_span, |t| t.span);
            return Err(ExprError::new(t::BAR_INSIDE_BARS.said(), bar));
        }
        if missing {
            let what = op.map_or(t::OPERATOR.said(), |t| t.tok.describe());
            return Err(ExprError::new(
                say(t::MISSING_OPERAND_AFTER, &[], &[("what", &what)]),
                op_span,
            ));
        }
        rule(self)
    }

    fn sum(&mut self) -> Result<Expr, ExprError> {
        let mut lhs = self.product()?;
        let mut chain = 0;
        while let Some(op) = match self.peek_tok() {
            Some(Tok::Plus) => Some(BinOp::Add),
            Some(Tok::Minus) => Some(BinOp::Sub),
            _ => None,
        } {
            let t = self.next();
            self.enter_chain(t.as_ref().map_or(self.end_span(), |t| t.span))?;
            chain += 1;
            let rhs = self.operand_after(t, Self::product)?;
            lhs = binary(op, lhs, rhs);
        }
        self.depth -= chain;
        Ok(lhs)
    }

    fn product(&mut self) -> Result<Expr, ExprError> {
        let mut lhs = self.unary()?;
        let mut chain = 0;
        // The operand just read ends a call `f(…)`: a name or a call after it is a product.
        let mut after_call = self.ends_call(&lhs);
        loop {
            if after_call && matches!(self.peek_tok(), Some(Tok::Ident(_))) {
                let span = self.peek().map_or(self.end_span(), |t| t.span);
                self.enter_chain(span)?;
                chain += 1;
                let rhs = self.unary()?;
                after_call = self.ends_call(&rhs);
                lhs = binary(BinOp::Mul, lhs, rhs);
                continue;
            }
            let op = match self.peek_tok() {
                Some(Tok::Star) => BinOp::Mul,
                // Decided with the right operand: `2·v` is a product, `a·x` a dot product.
                Some(Tok::MidDot) => BinOp::Dot,
                Some(Tok::Times) => BinOp::Cross,
                Some(Tok::Slash) => BinOp::Div,
                _ if self.implicit_product() => {
                    let span = self.peek().map_or(self.end_span(), |t| t.span);
                    self.enter_chain(span)?;
                    chain += 1;
                    let rhs = self.unary()?;
                    after_call = self.ends_call(&rhs);
                    lhs = binary(BinOp::Mul, lhs, rhs);
                    continue;
                }
                _ => break,
            };
            let t = self.next();
            self.enter_chain(t.as_ref().map_or(self.end_span(), |t| t.span))?;
            chain += 1;
            let rhs = self.operand_after(t, Self::unary)?;
            after_call = self.ends_call(&rhs);
            let op = match op {
                BinOp::Dot | BinOp::Cross => product(op == BinOp::Cross, &lhs, &rhs),
                _ => op,
            };
            lhs = binary(op, lhs, rhs);
        }
        self.depth -= chain;
        Ok(lhs)
    }

    /// Whether `e` is a call written `f(…)` (not a mark such as `Rᵀ` or `|x|`), so that a
    /// name or a call right after it is a product: `cos(a)cos(b)`, `sin(θ) x`.
    fn ends_call(&self, e: &Expr) -> bool {
        let ExprKind::Call {
            name, name_span, ..
        } = &e.kind
        else {
            return false;
        };
        let written = self.src.get(name_span.start..name_span.end);
        written.is_some_and(|w| crate::expr::lexer::spelled(w) == *name)
            && self.src[..e.span.end].ends_with(')')
    }

    /// A number literal followed with no space by a name, `(` or `√` (`2x`, `3π`,
    /// `2(x + 1)`, `2√3`): a product, as written on paper.
    fn implicit_product(&self) -> bool {
        let (Some(prev), Some(next)) = (
            self.pos.checked_sub(1).and_then(|i| self.tokens.get(i)),
            self.peek(),
        ) else {
            return false;
        };
        matches!(prev.tok, Tok::Number { .. })
            && matches!(next.tok, Tok::Ident(_) | Tok::LParen | Tok::Root)
            && prev.span.end == next.span.start
    }

    fn unary(&mut self) -> Result<Expr, ExprError> {
        if self.peek_tok() == Some(&Tok::Minus) {
            let t = self.next();
            let span = t.as_ref().map_or(self.end_span(), |t| t.span);
            self.enter(span)?;
            let inner = self.operand_after(t, Self::unary)?;
            self.leave();
            let span = span.to(inner.span);
            return Ok(Expr {
                kind: ExprKind::Neg(Box::new(inner)),
                span,
            });
        }
        self.power()
    }

    fn power(&mut self) -> Result<Expr, ExprError> {
        let base = self.root()?;
        match self.peek_tok() {
            Some(Tok::Caret) => {
                // `R^T`: the ASCII spelling of the transpose `Rᵀ`.
                let transpose = matches!(
                    (self.tokens.get(self.pos + 1), self.tokens.get(self.pos + 2)),
                    (Some(Token { tok: Tok::Ident(t), .. }), next)
                        if t == "T" && next.is_none_or(|n| n.tok != Tok::LParen)
                );
                let t = self.next();
                if transpose {
                    let mark = self.next().map_or(self.end_span(), |m| m.span);
                    let span = t.map_or(mark, |t| t.span).to(mark);
                    return Ok(mark_call("transpose", span, base));
                }
                self.enter(base.span)?;
                let exp = self.operand_after(t, Self::unary)?;
                self.leave();
                Ok(binary(BinOp::Pow, base, exp))
            }
            Some(Tok::Superscript(text)) => {
                let text = text.clone();
                let span = self.next().map_or(self.end_span(), |t| t.span);
                Ok(binary(BinOp::Pow, base, exponent(&text, span)))
            }
            _ => Ok(base),
        }
    }

    /// `√x`, `√(x + 1)`, `√v.x`, or a postfix expression. A power or a postfix mark right
    /// after the operand (`√x²`, `√Rᵀ`) reads two ways and is refused.
    fn root(&mut self) -> Result<Expr, ExprError> {
        if self.peek_tok() != Some(&Tok::Root) {
            return self.postfix();
        }
        let t = self.next();
        let span = t.as_ref().map_or(self.end_span(), |t| t.span);
        if self.peek().is_none() {
            return Err(ExprError::new(
                t::MISSING_OPERAND_AFTER.with(&[("what", &"'√'")]),
                span,
            ));
        }
        self.enter(span)?;
        let operand = self.primary()?;
        let operand = self.fields(operand, false)?;
        self.leave();
        if let Some(next) = self.peek()
            && matches!(next.tok, Tok::Superscript(_) | Tok::Transpose | Tok::Caret)
        {
            let x = self
                .src
                .get(operand.span.start..operand.span.end)
                .unwrap_or("x");
            let mark = match next.tok {
                Tok::Caret => "^…",
                _ => self.src.get(next.span.start..next.span.end).unwrap_or("²"),
            };
            return Err(ExprError::new(
                t::ROOT_READS_TWO_WAYS.with(&[("x", &x), ("mark", &mark)]),
                next.span,
            ));
        }
        let full = span.to(operand.span);
        Ok(Expr {
            kind: ExprKind::Call {
                name: "sqrt".into(),
                name_span: span,
                args: vec![operand],
            },
            span: full,
        })
    }

    fn postfix(&mut self) -> Result<Expr, ExprError> {
        let e = self.primary()?;
        self.fields(e, true)
    }

    /// `e.x`, and with `marks` also `eᵀ` and `e⁻¹`, chained left to right.
    fn fields(&mut self, mut e: Expr, marks: bool) -> Result<Expr, ExprError> {
        let mut chain = 0;
        loop {
            match self.peek_tok() {
                Some(Tok::Dot) => {}
                Some(Tok::Transpose) if marks => {
                    let mark = self.next().map_or(self.end_span(), |t| t.span);
                    self.enter_chain(mark)?;
                    chain += 1;
                    e = mark_call("transpose", mark, e);
                    continue;
                }
                Some(Tok::Superscript(text)) if marks && text == "-1" => {
                    let mark = self.next().map_or(self.end_span(), |t| t.span);
                    self.enter_chain(mark)?;
                    chain += 1;
                    e = mark_call("inverse", mark, e);
                    continue;
                }
                _ => break,
            }
            let dot = self.next().map_or(self.end_span(), |t| t.span);
            self.enter_chain(dot)?;
            chain += 1;
            match self.next() {
                Some(Token {
                    tok: Tok::Ident(name),
                    span,
                }) => {
                    let span = e.span.to(span);
                    e = Expr {
                        kind: ExprKind::Field(Box::new(e), name),
                        span,
                    };
                }
                _ => {
                    return Err(ExprError::new(t::COMPONENT_NAME_EXPECTED.said(), dot));
                }
            }
        }
        self.depth -= chain;
        Ok(e)
    }

    /// `|e|` or `‖e‖` after its opening bar `open`: `abs` (a number's absolute value, a
    /// vector's length) or `norm`.
    fn bars(&mut self, open: Token) -> Result<Expr, ExprError> {
        let (double, name, bar) = match open.tok {
            Tok::DoubleBar => (true, "norm", "'‖'"),
            _ => (false, "abs", "'|'"),
        };
        if self.peek_tok() == Some(&open.tok) {
            return Err(ExprError::new(t::ONE_BAR_EACH_SIDE.said(), open.span));
        }
        if self.peek().is_none() {
            return Err(ExprError::new(
                t::UNCLOSED_BAR.with(&[("bar", &bar)]),
                open.span,
            ));
        }
        self.enter(open.span)?;
        let outer = self.bars;
        if double {
            self.bars.double = true;
        } else {
            self.bars.single = true;
        }
        let inner = self.expr();
        self.bars = outer;
        let inner = inner?;
        self.leave();
        match self.next() {
            Some(close) if close.tok == open.tok => Ok(Expr {
                span: open.span.to(close.span),
                kind: ExprKind::Call {
                    name: name.into(),
                    name_span: open.span,
                    args: vec![inner],
                },
            }),
            Some(other) if starts_operand(&other.tok) => {
                Err(self.missing_star(&inner, &other, false))
            }
            Some(other) => Err(ExprError::new(
                say(
                    t::UNCLOSED_BAR_FOUND,
                    &[("bar", &bar)],
                    &[("found", &other.tok.describe())],
                ),
                other.span,
            )),
            None => Err(ExprError::new(
                t::UNCLOSED_BAR.with(&[("bar", &bar)]),
                open.span,
            )),
        }
    }

    /// Parses with no bars open (inside parentheses, brackets and calls), then restores them.
    fn unbarred<T>(
        &mut self,
        f: impl FnOnce(&mut Self) -> Result<T, ExprError>,
    ) -> Result<T, ExprError> {
        let outer = std::mem::take(&mut self.bars);
        let r = f(self);
        self.bars = outer;
        r
    }

    fn primary(&mut self) -> Result<Expr, ExprError> {
        let Some(t) = self.next() else {
            return Err(ExprError::new(t::ENDS_TOO_EARLY.said(), self.end_span()));
        };
        match t.tok {
            Tok::Number {
                value,
                text,
                degrees,
            } => {
                let value = if degrees { value.to_radians() } else { value };
                Ok(Expr {
                    kind: ExprKind::Number {
                        value,
                        text,
                        degrees,
                    },
                    span: t.span,
                })
            }
            Tok::Ident(name) => {
                if self.peek_tok() == Some(&Tok::LParen) {
                    self.next();
                    self.enter(t.span)?;
                    let (args, close) = self.unbarred(|p| p.items(Tok::RParen, "')'", t.span))?;
                    self.leave();
                    return Ok(Expr {
                        kind: ExprKind::Call {
                            name,
                            name_span: t.span,
                            args,
                        },
                        span: t.span.to(close),
                    });
                }
                Ok(Expr {
                    kind: ExprKind::Var(name),
                    span: t.span,
                })
            }
            Tok::LParen => {
                self.enter(t.span)?;
                match self.peek_tok() {
                    Some(Tok::RParen) => {
                        return Err(ExprError::new(t::EMPTY_PARENTHESES.said(), t.span));
                    }
                    None => return Err(ExprError::new(unclosed_paren(), t.span)),
                    _ => {}
                }
                let inner = self.unbarred(Self::expr)?;
                self.leave();
                match self.next() {
                    Some(Token {
                        tok: Tok::RParen,
                        span,
                    }) => Ok(Expr {
                        kind: inner.kind,
                        span: t.span.to(span),
                    }),
                    Some(other) if starts_operand(&other.tok) => {
                        Err(self.missing_star(&inner, &other, false))
                    }
                    Some(Token {
                        tok: Tok::Comma,
                        span,
                    }) => Err(ExprError::new(t::COMMA_IN_PARENTHESES.said(), span)),
                    Some(other) => Err(ExprError::new(
                        say(
                            t::UNCLOSED_FOUND,
                            &[("open", &"'('"), ("close", &"')'")],
                            &[("found", &other.tok.describe())],
                        ),
                        other.span,
                    )),
                    None => Err(ExprError::new(unclosed_paren(), t.span)),
                }
            }
            Tok::LBracket => {
                self.enter(t.span)?;
                let (items, close) = self.unbarred(|p| p.items(Tok::RBracket, "']'", t.span))?;
                self.leave();
                if items.is_empty() {
                    return Err(ExprError::new(t::EMPTY_VECTOR.said(), t.span.to(close)));
                }
                Ok(Expr {
                    kind: ExprKind::List(items),
                    span: t.span.to(close),
                })
            }
            Tok::Bar | Tok::DoubleBar if self.bars.closes(&t.tok) => {
                Err(ExprError::new(t::BAR_INSIDE_BARS.said(), t.span))
            }
            Tok::Bar | Tok::DoubleBar => self.bars(t),
            Tok::Root => Err(ExprError::new(
                t::MISSING_OPERAND_AFTER.with(&[("what", &"'√'")]),
                t.span,
            )),
            Tok::RParen => Err(ExprError::new(t::UNMATCHED_PAREN.said(), t.span)),
            Tok::RBracket => Err(ExprError::new(t::UNMATCHED_BRACKET.said(), t.span)),
            Tok::Comma => Err(ExprError::new(t::UNEXPECTED_COMMA.said(), t.span)),
            ref other => Err(ExprError::new(
                say(
                    t::MISSING_OPERAND_BEFORE,
                    &[],
                    &[("what", &other.describe())],
                ),
                t.span,
            )),
        }
    }

    /// Comma-separated expressions up to the closing token; returns them and its span.
    fn items(
        &mut self,
        close: Tok,
        close_name: &str,
        open: Span,
    ) -> Result<(Vec<Expr>, Span), ExprError> {
        let mut items = Vec::new();
        if self.peek_tok() == Some(&close) {
            let span = self.next().map_or(open, |t| t.span);
            return Ok((items, span));
        }
        let opener = if close == Tok::RParen { "'('" } else { "'['" };
        loop {
            if self.peek().is_none() {
                return Err(ExprError::new(
                    t::UNCLOSED.with(&[("open", &opener), ("close", &close_name)]),
                    open,
                ));
            }
            if self.peek_tok() == Some(&Tok::Comma) {
                let span = self.peek().map_or(open, |t| t.span);
                return Err(ExprError::new(
                    t::MISSING_ITEM_BEFORE.with(&[("what", &"','")]),
                    span,
                ));
            }
            items.push(self.expr()?);
            match self.next() {
                Some(Token {
                    tok: Tok::Comma, ..
                }) => {
                    if self.peek_tok() == Some(&close) {
                        let span = self.peek().map_or(open, |t| t.span);
                        return Err(ExprError::new(
                            t::MISSING_ITEM_BEFORE.with(&[("what", &close_name)]),
                            span,
                        ));
                    }
                }
                Some(Token { tok, span }) if tok == close => return Ok((items, span)),
                Some(other) if starts_operand(&other.tok) => {
                    return Err(match items.last() {
                        Some(last) => self.missing_star(last, &other, true),
                        None => ExprError::new(t::UNEXPECTED_ITEM.said(), other.span),
                    });
                }
                Some(other) => {
                    return Err(ExprError::new(
                        say(
                            t::COMMA_OR_CLOSE_EXPECTED,
                            &[("close", &close_name)],
                            &[("found", &other.tok.describe())],
                        ),
                        other.span,
                    ));
                }
                None => {
                    return Err(ExprError::new(
                        t::UNCLOSED.with(&[("open", &opener), ("close", &close_name)]),
                        open,
                    ));
                }
            }
        }
    }
}

/// A function's own name or a longer alias (not the one-letter aliases `T`, `S`, `R`, `I`,
/// `q`, which are as likely to be a lesson's variables).
/// "unclosed '(': missing ')'".
fn unclosed_paren() -> crate::text::Said {
    t::UNCLOSED.with(&[("open", &"'('"), ("close", &"')'")])
}

fn is_function_name(name: &str) -> bool {
    name.len() > 1 && lookup(name).is_some()
}

/// The comparison a token stands for.
fn comparison(t: &Tok) -> Option<BinOp> {
    Some(match t {
        Tok::EqEq => BinOp::Eq,
        Tok::NotEq => BinOp::NotEq,
        Tok::Less => BinOp::Less,
        Tok::LessEq => BinOp::LessEq,
        Tok::Greater => BinOp::Greater,
        Tok::GreaterEq => BinOp::GreaterEq,
        _ => return None,
    })
}

fn starts_operand(t: &Tok) -> bool {
    matches!(
        t,
        Tok::Number { .. } | Tok::Ident(_) | Tok::LParen | Tok::LBracket | Tok::Root
    )
}

/// A postfix mark (`ᵀ`, `⁻¹`, `^T`) as the call it stands for, spanning its operand and `mark`.
fn mark_call(name: &str, mark: Span, operand: Expr) -> Expr {
    let span = operand.span.to(mark);
    Expr {
        kind: ExprKind::Call {
            name: name.into(),
            name_span: mark,
            args: vec![operand],
        },
        span,
    }
}

/// A superscript exponent's text (`"2"`, `"-3"`, `"n"`) as the expression it stands for.
fn exponent(text: &str, span: Span) -> Expr {
    let leaf = |digits: &str| Expr {
        kind: match digits.parse::<f64>() {
            Ok(value) => ExprKind::Number {
                value,
                text: digits.to_string(),
                degrees: false,
            },
            Err(_) => ExprKind::Var(digits.to_string()),
        },
        span,
    };
    match text.strip_prefix('-') {
        Some(digits) => Expr {
            kind: ExprKind::Neg(Box::new(leaf(digits))),
            span,
        },
        None => leaf(text),
    }
}

fn binary(op: BinOp, lhs: Expr, rhs: Expr) -> Expr {
    let span = lhs.span.to(rhs.span);
    Expr {
        kind: ExprKind::Binary(op, Box::new(lhs), Box::new(rhs)),
        span,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(s: &str) -> String {
        parse(s).unwrap_err().message.en().to_string()
    }

    #[test]
    fn precedence_and_associativity() {
        let e = parse("-x^2").unwrap();
        assert!(matches!(e.kind, ExprKind::Neg(_)));
        let e = parse("2^3^2").unwrap();
        let ExprKind::Binary(BinOp::Pow, _, rhs) = e.kind else {
            panic!()
        };
        assert!(matches!(rhs.kind, ExprKind::Binary(BinOp::Pow, _, _)));
        let e = parse("1 - 2 - 3").unwrap();
        let ExprKind::Binary(BinOp::Sub, lhs, _) = e.kind else {
            panic!()
        };
        assert!(matches!(lhs.kind, ExprKind::Binary(BinOp::Sub, _, _)));
        assert!(matches!(
            parse("a + b == c").unwrap().kind,
            ExprKind::Binary(BinOp::Eq, _, _)
        ));
    }

    #[test]
    fn calls_lists_fields() {
        let e = parse("rot_z(30deg) * [1, 2, 3, 1]").unwrap();
        let ExprKind::Binary(BinOp::Mul, a, b) = e.kind else {
            panic!()
        };
        assert!(matches!(a.kind, ExprKind::Call { ref name, .. } if name == "rot_z"));
        assert!(matches!(b.kind, ExprKind::List(ref v) if v.len() == 4));
        assert!(matches!(parse("q.w").unwrap().kind, ExprKind::Field(_, ref f) if f == "w"));
        assert!(
            matches!(parse("f()").unwrap().kind, ExprKind::Call { ref args, .. } if args.is_empty())
        );
    }

    #[test]
    fn precise_messages() {
        assert_eq!(err("1 +"), "missing operand after '+'");
        assert_eq!(err("1 + * 2"), "missing operand after '+'");
        assert_eq!(err("(1 + 2"), "unclosed '(': missing ')'");
        assert_eq!(err("1 + 2)"), "unmatched ')'");
        assert_eq!(err(""), "the input is empty");
        assert_eq!(err("   "), "the input is empty");
        assert_eq!(err("2 x"), "missing `*`? '2' is followed directly by 'x'");
        assert_eq!(err("x y"), "missing `*`? 'x' is followed directly by 'y'");
        assert!(err("x cos(t)").starts_with("missing `*`?"));
        assert!(err("[1 2, 3]").starts_with("missing `*` or ','?"));
        assert_eq!(err("[1, , 2]"), "missing item before ','");
        assert_eq!(err("[1, 2,]"), "missing item before ']'");
        assert_eq!(
            err("a == b == c"),
            "'==' cannot be chained; compare two sides only"
        );
        assert_eq!(err("* 2"), "missing operand before '*'");
        assert_eq!(
            err("sin x"),
            "missing parentheses? 'sin' is a function: write sin(x)"
        );
        assert_eq!(
            err("(cos 30deg)"),
            "missing parentheses? 'cos' is a function: write cos(30deg)"
        );
        assert_eq!(
            err("30 deg"),
            "for degrees write 30deg, with no space before 'deg'"
        );
        assert!(err("30 deg(1)").starts_with("missing `*`?"));
        assert_eq!(
            err("sin cos(t)"),
            "missing parentheses? 'sin' is a function: write sin(…)"
        );
        assert_eq!(err("2 π"), "missing `*`? '2' is followed directly by 'π'");
        assert_eq!(err("("), "unclosed '(': missing ')'");
        assert_eq!(err("sin("), "unclosed '(': missing ')'");
        assert_eq!(err("[1,"), "unclosed '[': missing ']'");
        assert_eq!(err("(1]"), "unclosed '(': expected ')', found ']'");
        assert_eq!(
            err("(1, 2)"),
            "unexpected ',' inside '( )': write a vector in brackets, as [1, 2, 3]"
        );
        assert_eq!(
            err("1, 2"),
            "unexpected ',': write a vector in brackets, as [1, 2, 3]"
        );
        assert!(err(&"(".repeat(100_000)).contains("too long"));
        assert!(
            err(&format!("{}1{}", "(".repeat(100), ")".repeat(100))).contains("nested too deeply")
        );
        assert!(err(&"-".repeat(200)).contains("nested too deeply"));
    }

    /// The tree of `s` printed back canonically.
    fn canon(s: &str) -> String {
        crate::expr::print(&parse(s).unwrap())
    }

    #[test]
    fn the_printers_notation_reads_back() {
        for (typed, read) in [
            ("√3/2", "sqrt(3) / 2"),
            ("1/√3", "1 / sqrt(3)"),
            ("√(x + 1)", "sqrt(x + 1)"),
            ("√v.x", "sqrt(v.x)"),
            ("-√x", "-sqrt(x)"),
            ("2√3", "2 * sqrt(3)"),
            ("Rᵀ", "transpose(R)"),
            ("R^T * R", "transpose(R) * R"),
            ("(a + b)ᵀ", "transpose(a + b)"),
            ("M⁻¹", "inverse(M)"),
            ("Rᵀ⁻¹", "inverse(transpose(R))"),
            ("R⁻¹.x", "inverse(R).x"),
            ("x²", "x ^ 2"),
            ("x⁻²", "x ^ -2"),
            ("xⁿ", "x ^ n"),
            ("2θ²", "2 * θ ^ 2"),
            ("(√x)²", "sqrt(x) ^ 2"),
            ("|[3, 4, 0]|", "abs([3, 4, 0])"),
            ("|a| + |b|", "abs(a) + abs(b)"),
            ("|a − (|b|)|", "abs(a - abs(b))"),
            ("|f(|x|)|", "abs(f(abs(x)))"),
            ("‖v‖", "norm(v)"),
            ("‖v − |x|·w‖", "norm(v - abs(x) * w)"),
            ("3pi/4", "3 * π / 4"),
            ("3π/4", "3 * π / 4"),
            ("2x", "2 * x"),
            ("2xz", "2 * xz"),
            ("cos(a)cos(b)", "cos(a) * cos(b)"),
            ("cos(a) cos(b) x", "cos(a) * cos(b) * x"),
            ("Rx(a)Ry(b)", "Rx(a) * Ry(b)"),
            ("2sin(θ)cos(θ)", "2 * sin(θ) * cos(θ)"),
            ("2(x + 1)", "2 * (x + 1)"),
            ("-2x", "-2 * x"),
            ("2x·z", "2 * x · z"),
            ("2·x", "2 * x"),
            ("a×b·c", "a × b · c"),
            ("30°x", "30° * x"),
            ("2e", "2 * e"),
            ("a = b", "a == b"),
        ] {
            assert_eq!(canon(typed), read, "{typed}");
        }
    }

    #[test]
    fn notation_mistakes_are_named() {
        assert_eq!(err("√x²"), "'√x²' reads two ways: write √(x²) or (√x)²");
        assert_eq!(err("√Rᵀ"), "'√Rᵀ' reads two ways: write √(Rᵀ) or (√R)ᵀ");
        assert_eq!(err("√"), "missing operand after '√'");
        assert!(err("|a − |b||").contains("put the inner pair in parentheses"));
        assert!(err("||v||").contains("one bar on each side"));
        assert_eq!(err("|x"), "unclosed '|': missing its closing '|'");
        assert_eq!(err("|x + |"), "missing operand after '+'");
        assert_eq!(err("‖v"), "unclosed '‖': missing its closing '‖'");
        assert!(err("|x|y").starts_with("missing `*`?"));
        assert!(err("Rᵀx").starts_with("missing `*`?"));
        assert!(err("cos(a)(b)").starts_with("missing `*`?"));
        assert_eq!(err("ᵀ"), "missing operand before 'ᵀ'");
        // A missing `*` points at the operand after the gap, wherever it is.
        let e = parse("a + b*c d").unwrap_err();
        assert_eq!(e.span, Span::new(8, 9));
    }

    #[test]
    fn spans_point_at_the_problem() {
        let e = parse("1 + 2 +").unwrap_err();
        assert_eq!(e.span, Span::new(6, 7));
        let e = parse("sin(x").unwrap_err();
        assert_eq!(e.span, Span::new(0, 3));
    }
}
