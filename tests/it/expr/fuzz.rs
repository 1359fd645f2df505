//! Property tests of the expression language on 100,000 generated inputs: arbitrary
//! strings, strings of the language's own tokens (with and without spacing), and
//! generated expressions that mostly parse.
//!
//! For every input, `parse` then `eval` (with theta, q, v and M defined) does not panic,
//! terminates (the run finishing is the evidence: inputs are bounded by the length and
//! nesting limits), and gives a finite value or an error with a non-empty message whose
//! span lies inside the input on character boundaries (and renders). For every input that
//! parses, `print` is a fixpoint: the printed text parses to the same tree (spans aside),
//! which prints the same and evaluates to the same value or the same error message.

use gimbal::expr::functions::FUNCTIONS;
use gimbal::expr::lexer::MAX_INPUT_BYTES;
use gimbal::expr::{Env, Expr, ExprError, ExprKind, Value, eval, parse, print};
use glam::{DMat3, DQuat, DVec3};
use proptest::prelude::*;
use proptest::sample::select;
use proptest::test_runner::TestCaseError;

const CASES: u32 = 25_000;

fn env() -> Env {
    Env::new()
        .with("theta", Value::Scalar(0.5))
        .with("q", Value::Quat(DQuat::from_rotation_z(0.5)))
        .with("v", Value::Vec3(DVec3::new(1.0, 2.0, 3.0)))
        .with(
            "M",
            Value::Mat3(DMat3::from_cols(
                DVec3::new(2.0, 0.0, 1.0),
                DVec3::Y,
                DVec3::new(0.0, 3.0, 1.0),
            )),
        )
}

/// Every function name and alias of the table.
fn function_names() -> Vec<&'static str> {
    FUNCTIONS
        .iter()
        .flat_map(|f| std::iter::once(f.name).chain(f.aliases.iter().copied()))
        .collect()
}

/// Each name with each number of arguments one of its overloads takes.
fn function_arities() -> Vec<(&'static str, usize)> {
    let mut out = Vec::new();
    for f in FUNCTIONS {
        for o in f.overloads {
            if !out.contains(&(f.name, o.params.len())) {
                out.push((f.name, o.params.len()));
            }
        }
    }
    out
}

const VARIABLES: &[&str] = &[
    "theta", "θ", "q", "v", "M", "x", "y", "pi", "π", "tau", "i", "j", "k", "θ_x", "phi",
];

/// The alphabet of the grammar-ish strings: pieces of every kind of token, and some that
/// belong to none.
fn token() -> BoxedStrategy<String> {
    prop_oneof![
        3 => "[0-9]{1,3}",
        1 => "[0-9]{0,2}\\.[0-9]{0,2}",
        1 => "[0-9]{1,2}[eE][+-]?[0-9]{0,3}",
        1 => select(vec!["deg", "°", "1e308", "1e-320", "0", "0.0"]).prop_map(String::from),
        3 => select(vec!["+", "-", "*", "/", "^", "==", "=", "!=", "!", "≠", "−", "·", "×"]).prop_map(String::from),
        3 => select(vec!["(", ")", "[", "]", ",", "."]).prop_map(String::from),
        3 => select(function_names()).prop_map(String::from),
        3 => select(VARIABLES.to_vec()).prop_map(String::from),
        1 => select(vec![".x", ".y", ".z", ".w", ".xx"]).prop_map(String::from),
        1 => select(vec!["\0", "\u{1b}[2J", "\u{200d}", "\u{301}", "１", "😀", "ש", "\u{202e}", "$"])
            .prop_map(String::from),
    ]
    .boxed()
}

fn spacing() -> impl Strategy<Value = &'static str> {
    select(vec![
        "", "", "", " ", " ", "  ", "\t", "\n", "\u{a0}", "\u{3000}",
    ])
}

/// Expressions built from the grammar, with typed leaves so that many evaluate.
fn expression() -> BoxedStrategy<String> {
    let leaf = prop_oneof![
        "[0-9]{1,2}(\\.[0-9]{1,2})?(deg|°)?",
        "[0-9]e-?[0-9]{1,3}",
        select(VARIABLES.to_vec()).prop_map(String::from),
        select(vec![
            "[1, 2, 3]",
            "[0, 0, 0]",
            "[0.5, -1, 2, 1]",
            "point(1, 2, 3)",
            "[[1, 0, 0], [0, 2, 0], [0, 0, 3]]",
            "identity(4)",
            "rot_z(30deg)",
            "quat(0, 0, 0, 1)",
            "quat(0, 0, 0, 0)",
            "(1 == 1)",
            "1e308",
        ])
        .prop_map(String::from),
    ];
    let arities = function_arities();
    leaf.prop_recursive(5, 48, 4, move |inner| {
        let call = select(arities.clone()).prop_flat_map({
            let inner = inner.clone();
            move |(name, n)| {
                proptest::collection::vec(inner.clone(), n)
                    .prop_map(move |args| format!("{name}({})", args.join(", ")))
            }
        });
        prop_oneof![
            4 => (
                inner.clone(),
                select(vec!["+", "-", "*", "/", "^", "==", "!="]),
                inner.clone()
            )
                .prop_map(|(a, op, b)| format!("{a} {op} {b}")),
            2 => inner.clone().prop_map(|a| format!("({a})")),
            1 => inner.clone().prop_map(|a| format!("-{a}")),
            3 => call,
            1 => proptest::collection::vec(inner.clone(), 2..=5)
                .prop_map(|xs| format!("[{}]", xs.join(", "))),
            1 => (inner, select(vec![".x", ".y", ".z", ".w"]))
                .prop_map(|(a, c)| format!("({a}){c}")),
        ]
    })
    .boxed()
}

/// The same tree, spans aside.
fn same_tree(a: &Expr, b: &Expr) -> bool {
    use ExprKind::*;
    let all = |x: &[Expr], y: &[Expr]| {
        x.len() == y.len() && x.iter().zip(y).all(|(p, q)| same_tree(p, q))
    };
    match (&a.kind, &b.kind) {
        (
            Number {
                value: v1,
                text: t1,
                degrees: d1,
            },
            Number {
                value: v2,
                text: t2,
                degrees: d2,
            },
        ) => v1.to_bits() == v2.to_bits() && t1 == t2 && d1 == d2,
        (Var(x), Var(y)) => x == y,
        (Neg(x), Neg(y)) => same_tree(x, y),
        (Binary(o1, a1, b1), Binary(o2, a2, b2)) => {
            o1 == o2 && same_tree(a1, a2) && same_tree(b1, b2)
        }
        (
            Call {
                name: n1, args: x, ..
            },
            Call {
                name: n2, args: y, ..
            },
        ) => n1 == n2 && all(x, y),
        (List(x), List(y)) => all(x, y),
        (Field(x, f1), Field(y, f2)) => f1 == f2 && same_tree(x, y),
        _ => false,
    }
}

fn check_error(src: &str, e: &ExprError) -> Result<(), TestCaseError> {
    let s = e.span;
    prop_assert!(!e.message.en().is_empty(), "empty message for {:?}", src);
    prop_assert!(
        s.start <= s.end && s.end <= src.len(),
        "span {:?} outside {:?} ({} bytes): {}",
        s,
        src,
        src.len(),
        e.message.en()
    );
    prop_assert!(
        src.is_char_boundary(s.start) && src.is_char_boundary(s.end),
        "span {:?} splits a character of {:?}",
        s,
        src
    );
    let r = e.render(src).en().to_string();
    prop_assert!(r.contains(e.message.en()), "{}", r);
    Ok(())
}

/// The property, for one input.
fn check(src: &str) -> Result<(), TestCaseError> {
    let env = env();
    let ast = match parse(src) {
        Err(e) => return check_error(src, &e),
        Ok(ast) => ast,
    };
    let value = eval(&ast, &env);
    match &value {
        Ok(v) => prop_assert!(v.is_finite(), "{:?} gave {:?}", src, v),
        Err(e) => check_error(src, e)?,
    }
    let printed = print(&ast);
    match parse(&printed) {
        // Printing adds spaces around operators, so a long input can print longer than
        // the input limit; then it must be refused for that reason alone.
        Err(e) if printed.len() > MAX_INPUT_BYTES => {
            prop_assert!(
                e.message.en().starts_with("the input is too long"),
                "{}",
                e.message.en()
            )
        }
        Err(e) => prop_assert!(
            false,
            "{:?} prints as {:?}, which does not parse: {}",
            src,
            printed,
            e.message.en()
        ),
        Ok(again) => {
            prop_assert_eq!(print(&again), printed.clone(), "print of {:?}", src);
            prop_assert!(
                same_tree(&ast, &again),
                "{:?} prints as {:?}, a different tree",
                src,
                printed
            );
            match (&value, &eval(&again, &env)) {
                (Ok(a), Ok(b)) => prop_assert_eq!(a, b, "{:?} vs {:?}", src, printed),
                (Err(a), Err(b)) => {
                    prop_assert_eq!(
                        &a.message.en(),
                        &b.message.en(),
                        "{:?} vs {:?}",
                        src,
                        printed
                    )
                }
                (a, b) => prop_assert!(false, "{:?} gave {:?}, {:?} gave {:?}", src, a, printed, b),
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: CASES,
        failure_persistence: crate::common::run::regressions_beside(),
        ..ProptestConfig::default()
    })]

    #[test]
    fn arbitrary_strings(src in any::<String>()) {
        check(&src)?;
    }

    #[test]
    fn strings_of_tokens(src in proptest::collection::vec(token(), 0..40).prop_map(|t| t.concat())) {
        check(&src)?;
    }

    #[test]
    fn spaced_token_sequences(
        parts in proptest::collection::vec((token(), spacing()), 0..40)
    ) {
        let src: String = parts.iter().map(|(t, s)| format!("{t}{s}")).collect();
        check(&src)?;
    }

    #[test]
    fn generated_expressions(src in expression()) {
        check(&src)?;
    }
}

/// The generator of `generated_expressions` is worth its cases only if much of what it
/// makes parses and some of it evaluates: check that on a fixed sample.
#[test]
fn the_expression_generator_mostly_parses() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::{Config, TestRunner};
    let mut runner = TestRunner::new_with_rng(
        Config::default(),
        proptest::test_runner::TestRng::deterministic_rng(
            proptest::test_runner::RngAlgorithm::ChaCha,
        ),
    );
    let strategy = expression();
    let (mut parsed, mut evaluated) = (0, 0);
    for _ in 0..1000 {
        let src = strategy.new_tree(&mut runner).unwrap().current();
        if let Ok(ast) = parse(&src) {
            parsed += 1;
            if eval(&ast, &env()).is_ok() {
                evaluated += 1;
            }
        }
    }
    assert!(parsed > 800, "only {parsed} of 1000 parse");
    assert!(evaluated > 100, "only {evaluated} of 1000 evaluate");
}
