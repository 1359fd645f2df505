//! The expression language reads what the formula printer writes: for random expression
//! trees and for every formula of the shipped lessons (every `$…$` span of every text,
//! every `show` and every exercise answer), the Unicode form, the ASCII form and the
//! echo of an answer parse back to the same tree, and so to the same value.
//!
//! "The same tree" is compared through `expr::print` after one normalisation: `x^-1` and
//! `inverse(x)` are both printed `x⁻¹` (and read back as the second), and have the same value.

use gimbal::expr::{BinOp, Env, Expr, ExprKind, Span, Value, eval, parse, print};
use gimbal::lesson::load::{embedded, parse_all};
use gimbal::lesson::text::formula_spans;
use gimbal::tui::formula::{Glyphs, echo_inline, inline};
use proptest::prelude::*;

/// The tree with every `b^-1` written as `inverse(b)`, and every `dot(a, b)` as `a·b`
/// (`cross(a, b)` as `a×b`): ASCII writes the products as the calls.
fn normal(e: &Expr) -> Expr {
    let kind = match &e.kind {
        ExprKind::Call { name, args, .. }
            if args.len() == 2 && (name == "dot" || name == "cross") =>
        {
            let op = if name == "dot" {
                BinOp::Dot
            } else {
                BinOp::Cross
            };
            ExprKind::Binary(op, Box::new(normal(&args[0])), Box::new(normal(&args[1])))
        }
        ExprKind::Binary(BinOp::Pow, b, x)
            if matches!(&x.kind, ExprKind::Neg(one)
                if matches!(&one.kind, ExprKind::Number { text, degrees: false, .. } if text == "1")) =>
        {
            ExprKind::Call {
                name: "inverse".into(),
                name_span: e.span,
                args: vec![normal(b)],
            }
        }
        ExprKind::Neg(a) => ExprKind::Neg(Box::new(normal(a))),
        ExprKind::Binary(op, a, b) => {
            ExprKind::Binary(*op, Box::new(normal(a)), Box::new(normal(b)))
        }
        ExprKind::Call {
            name,
            name_span,
            args,
        } => ExprKind::Call {
            name: name.clone(),
            name_span: *name_span,
            args: args.iter().map(normal).collect(),
        },
        ExprKind::List(items) => ExprKind::List(items.iter().map(normal).collect()),
        ExprKind::Field(a, f) => ExprKind::Field(Box::new(normal(a)), f.clone()),
        other => other.clone(),
    };
    Expr { kind, span: e.span }
}

/// Every printed form of `e`: Unicode and ASCII as formulas are shown, the echo of a typed
/// answer, and the canonical text.
fn printed(e: &Expr) -> Vec<(&'static str, String)> {
    vec![
        ("unicode", inline(e, Glyphs::Unicode)),
        ("ascii", inline(e, Glyphs::Ascii)),
        ("echo", echo_inline(e, Glyphs::Unicode)),
        ("canonical", print(e)),
    ]
}

/// Each printed form of `e` parses, to the same tree; the error says which form and why.
fn reads_back(e: &Expr) -> Result<(), String> {
    let want = print(&normal(e));
    for (form, text) in printed(e) {
        let back = parse(&text)
            .map_err(|err| format!("{form} `{text}` of `{want}`: {}", err.message.en()))?;
        let got = print(&normal(&back));
        if got != want {
            return Err(format!(
                "{form} `{text}` reads back as `{got}`, not `{want}`"
            ));
        }
    }
    Ok(())
}

const SPAN: Span = Span { start: 0, end: 0 };

fn node(kind: ExprKind) -> Expr {
    Expr { kind, span: SPAN }
}

fn number(text: &str, degrees: bool) -> Expr {
    let value: f64 = text.parse().unwrap();
    node(ExprKind::Number {
        value: if degrees { value.to_radians() } else { value },
        text: text.into(),
        degrees,
    })
}

fn call(name: &str, args: Vec<Expr>) -> Expr {
    node(ExprKind::Call {
        name: name.into(),
        name_span: SPAN,
        args,
    })
}

/// The names the trees use (the Greek ones print as letters), and their values.
const VARS: &[(&str, f64)] = &[
    ("theta", 0.7),
    ("x", 1.3),
    ("y", -0.4),
    ("phi", 2.1),
    ("alpha", 0.3),
    ("theta_x", 0.9),
    ("a1", 1.1),
    ("n", 3.0),
    ("e", 2.5),
];

fn env() -> Env {
    let mut env = Env::new();
    for (name, v) in VARS {
        env.set(*name, Value::Scalar(*v));
    }
    env
}

fn leaf() -> impl Strategy<Value = Expr> {
    prop_oneof![
        (0u32..40).prop_map(|n| number(&n.to_string(), false)),
        prop::sample::select(vec!["0.5", "1.25", "2.5e-3", "1e5", ".5", "10"])
            .prop_map(|t| number(t, false)),
        (1u32..=12).prop_map(|n| number(&(n * 15).to_string(), true)),
        prop::sample::select(
            VARS.iter()
                .map(|(n, _)| *n)
                .chain(["pi"])
                .collect::<Vec<_>>()
        )
        .prop_map(|n| node(ExprKind::Var(n.into()))),
    ]
}

/// An exponent: the simple ones the printer writes as superscripts, and any expression.
fn exponent(inner: impl Strategy<Value = Expr> + Clone) -> impl Strategy<Value = Expr> {
    prop_oneof![
        (0u32..12).prop_map(|n| number(&n.to_string(), false)),
        (1u32..4).prop_map(|n| node(ExprKind::Neg(Box::new(number(&n.to_string(), false))))),
        Just(node(ExprKind::Var("n".into()))),
        inner,
    ]
}

/// A 4x4 matrix expression.
fn matrix(s: impl Strategy<Value = Expr> + Clone) -> impl Strategy<Value = Expr> {
    let rotation = (prop::sample::select(vec!["rot_x", "rot_y", "rot_z"]), s)
        .prop_map(|(f, a)| call(f, vec![a]));
    (rotation, 0usize..4).prop_map(|(m, how)| match how {
        0 => call("transpose", vec![m]),
        1 => call("inverse", vec![m]),
        2 => node(ExprKind::Binary(
            BinOp::Pow,
            Box::new(m),
            Box::new(node(ExprKind::Neg(Box::new(number("1", false))))),
        )),
        _ => m,
    })
}

/// Scalar-valued trees over every construct the printers write specially.
fn scalar() -> impl Strategy<Value = Expr> {
    leaf().prop_recursive(6, 80, 3, |inner| {
        let vector = (inner.clone(), inner.clone(), inner.clone())
            .prop_map(|(a, b, c)| node(ExprKind::List(vec![a, b, c])));
        prop_oneof![
            inner.clone().prop_map(|a| node(ExprKind::Neg(Box::new(a)))),
            (
                inner.clone(),
                inner.clone(),
                prop::sample::select(vec![BinOp::Add, BinOp::Sub, BinOp::Mul, BinOp::Div])
            )
                .prop_map(|(a, b, op)| node(ExprKind::Binary(
                    op,
                    Box::new(a),
                    Box::new(b)
                ))),
            (inner.clone(), exponent(inner.clone())).prop_map(|(a, b)| node(ExprKind::Binary(
                BinOp::Pow,
                Box::new(a),
                Box::new(b)
            ))),
            (
                prop::sample::select(vec!["sqrt", "abs", "sin", "cos", "inverse", "atan"]),
                inner.clone()
            )
                .prop_map(|(f, a)| call(f, vec![a])),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| call("atan2", vec![a, b])),
            (prop::sample::select(vec!["norm", "abs"]), vector.clone())
                .prop_map(|(f, v)| call(f, vec![v])),
            // The dot product `a·b` and the length of a cross product `‖a×b‖`.
            (vector.clone(), vector.clone(), any::<bool>()).prop_map(|(a, b, cross)| {
                let op = if cross { BinOp::Cross } else { BinOp::Dot };
                let product = node(ExprKind::Binary(op, Box::new(a), Box::new(b)));
                if cross {
                    call("norm", vec![product])
                } else {
                    product
                }
            }),
            (vector, prop::sample::select(vec!["x", "y", "z"]))
                .prop_map(|(v, f)| node(ExprKind::Field(Box::new(v), f.into()))),
            matrix(inner).prop_map(|m| call("det", vec![m])),
        ]
    })
}

/// A scalar, or a comparison of two as a claim states it.
fn tree() -> impl Strategy<Value = Expr> {
    prop_oneof![
        4 => scalar(),
        1 => (
            scalar(),
            scalar(),
            prop::sample::select(vec![BinOp::Eq, BinOp::NotEq, BinOp::LessEq, BinOp::Greater])
        )
            .prop_map(|(a, b, op)| node(ExprKind::Binary(op, Box::new(a), Box::new(b)))),
    ]
}

/// Two values the same up to rounding (`x^-1` against `1/x` may differ in the last bit).
fn same_value(a: &Value, b: &Value) -> bool {
    match (a, b) {
        (Value::Scalar(x), Value::Scalar(y)) => (x - y).abs() <= 1e-9 * 1f64.max(x.abs()),
        _ => a == b,
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12_000, failure_persistence: None, ..ProptestConfig::default() })]

    /// Random trees: every printed form reads back as the same tree and the same value.
    #[test]
    fn printed_trees_read_back(e in tree()) {
        prop_assert!(reads_back(&e).is_ok(), "{}", reads_back(&e).unwrap_err());
        let env = env();
        let want = eval(&e, &env);
        for (form, text) in printed(&e) {
            let got = eval(&parse(&text).unwrap(), &env);
            match (&want, &got) {
                (Ok(a), Ok(b)) => prop_assert!(same_value(a, b), "{form} `{text}`: {a:?} vs {b:?}"),
                (Err(_), Err(_)) => {}
                _ => prop_assert!(false, "{form} `{text}`: {want:?} vs {got:?}"),
            }
        }
    }
}

/// Every string anywhere in a TOML value.
fn strings<'a>(v: &'a toml::Value, out: &mut Vec<&'a str>) {
    match v {
        toml::Value::String(s) => out.push(s),
        toml::Value::Array(a) => a.iter().for_each(|x| strings(x, out)),
        toml::Value::Table(t) => t.values().for_each(|x| strings(x, out)),
        _ => {}
    }
}

#[test]
fn every_formula_of_the_shipped_lessons_reads_back() {
    let sources = embedded();
    let mut checked = 0;
    let mut failures = Vec::new();
    for source in &sources {
        let value: toml::Value = toml::from_str(&source.text).expect("a shipped lesson is TOML");
        let mut texts = Vec::new();
        strings(&value, &mut texts);
        for text in texts {
            for (_, src) in formula_spans(text).unwrap_or_default() {
                let Ok(e) = parse(src) else { continue };
                checked += 1;
                if let Err(why) = reads_back(&e) {
                    failures.push(format!("{}: ${src}$: {why}", source.path));
                }
            }
        }
    }
    let (loaded, errors) = parse_all(sources);
    assert!(errors.is_empty(), "{errors:?}");
    for l in &loaded {
        for step in &l.lesson.steps {
            let answers = step.exercise.iter().map(|x| &x.answer);
            // A label written as a formula (`Rz(θ)`, `a · x`) reads back as it is printed.
            for label in step.show.iter().flat_map(|s| s.label.all()) {
                let Ok(e) = parse(label) else { continue };
                checked += 1;
                if let Err(why) = reads_back(&e) {
                    failures.push(format!(
                        "{} {}: label `{label}`: {why}",
                        l.lesson.id, step.id
                    ));
                }
            }
            for f in step.show.iter().map(|s| &s.expr).chain(answers) {
                let Ok(e) = &f.parsed else { continue };
                checked += 1;
                if let Err(why) = reads_back(e) {
                    failures.push(format!("{} {}: `{}`: {why}", l.lesson.id, step.id, f.text));
                }
            }
        }
    }
    assert!(checked > 500, "only {checked} formulas found");
    assert!(
        failures.is_empty(),
        "{} of {checked}:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn the_normalisation_only_merges_inverse_and_minus_one_powers() {
    let p = |s: &str| print(&normal(&parse(s).unwrap()));
    assert_eq!(p("x^-1"), p("inverse(x)"));
    assert_ne!(p("x^-2"), p("inverse(x)^2"));
    assert_ne!(p("x^1"), p("x"));
}

/// The notation the prompts write reads in the answer box as they mean it: SQUAD's
/// `q3 = q_x({bd}) q_z(2·{sp})`, a product of two turns; `a·x`, the dot product.
#[test]
fn the_prompts_notation_reads_as_it_means() {
    let env = Env::new();
    let v = |s: &str| eval(&parse(s).unwrap(), &env).unwrap();
    assert_eq!(
        v("q_x(60°) q_z(2·45°)"),
        v("quat_axis_angle([1, 0, 0], 60deg) * quat_axis_angle([0, 0, 1], 90deg)")
    );
    assert_eq!(v("[1, 2, 3]·[0, 1, 0]"), Value::Scalar(2.0));
    assert_eq!(
        v("cos(0.5)cos(0.25)"),
        Value::Scalar(0.5f64.cos() * 0.25f64.cos())
    );
}
