//! Hostile input: every entry of the table is something a student (or a cat on the
//! keyboard) can type, with the exact message it must get, where the span must point,
//! or the value it must evaluate to. For every entry the span lies inside the input on
//! character boundaries, `render` does not panic and stays short, and an `Ok` value is
//! finite.

use std::f64::consts::PI;

use gimbal::expr::lexer::MAX_INPUT_BYTES;
use gimbal::expr::parser::MAX_DEPTH;
use gimbal::expr::{Env, ExprError, Value, eval, parse};
use glam::{DMat3, DQuat, DVec3};

/// The variables every case sees.
fn env() -> Env {
    Env::new()
        .with("theta", Value::Scalar(0.5))
        .with("q", Value::Quat(DQuat::from_rotation_z(0.5)))
        .with("v", Value::Vec3(DVec3::new(1.0, 2.0, 3.0)))
        .with("M", Value::Mat3(DMat3::IDENTITY))
}

enum Want {
    /// This exact message.
    Err(&'static str),
    /// A message starting so (the rest names a number).
    ErrStarts(&'static str),
    /// This value, exactly.
    Ok(Value),
    /// A scalar within 1e-12 (relative) of this.
    Near(f64),
}

struct Case {
    input: String,
    want: Want,
    /// The source text the error span must cover, where it matters.
    at: Option<&'static str>,
}

fn err(input: impl Into<String>, message: &'static str) -> Case {
    Case {
        input: input.into(),
        want: Want::Err(message),
        at: None,
    }
}

fn err_at(input: impl Into<String>, message: &'static str, at: &'static str) -> Case {
    Case {
        input: input.into(),
        want: Want::Err(message),
        at: Some(at),
    }
}

fn starts(input: impl Into<String>, prefix: &'static str) -> Case {
    Case {
        input: input.into(),
        want: Want::ErrStarts(prefix),
        at: None,
    }
}

fn ok(input: impl Into<String>, value: Value) -> Case {
    Case {
        input: input.into(),
        want: Want::Ok(value),
        at: None,
    }
}

fn near(input: impl Into<String>, x: f64) -> Case {
    Case {
        input: input.into(),
        want: Want::Near(x),
        at: None,
    }
}

fn nested(n: usize, inner: &str) -> String {
    format!("{}{inner}{}", "(".repeat(n), ")".repeat(n))
}

fn cases() -> Vec<Case> {
    let too_deep = "the expression is nested too deeply (more than 64 levels)";
    let too_long_chain = "the expression is too long: more than 64 operations chained or nested";
    vec![
        // Nothing at all.
        err("", "the input is empty"),
        err("   \t\n  ", "the input is empty"),
        // Unbalanced brackets.
        err_at("(", "unclosed '(': missing ')'", "("),
        err_at(")", "unmatched ')'", ")"),
        err_at("[", "unclosed '[': missing ']'", "["),
        err_at("]", "unmatched ']'", "]"),
        err_at("(1 + 2", "unclosed '(': missing ')'", "("),
        err_at("1 + 2)", "unmatched ')'", ")"),
        err_at("[1, 2, 3", "unclosed '[': missing ']'", "["),
        err_at("[1, 2, 3]]", "unmatched ']'", "]"),
        err_at("(1]", "unclosed '(': expected ')', found ']'", "]"),
        err_at("sin(", "unclosed '(': missing ')'", "sin"),
        err_at("()", "empty parentheses", "("),
        err_at("[]", "an empty vector '[]'", "[]"),
        // Size and depth limits.
        err(
            "(".repeat(100_000),
            "the input is too long (100000 bytes; at most 4096)",
        ),
        err(
            "1+".repeat(500_000),
            "the input is too long (1000000 bytes; at most 4096)",
        ),
        err(
            format!("{}1", "-".repeat(10_000)),
            "the input is too long (10001 bytes; at most 4096)",
        ),
        ok(
            format!("1{}", " ".repeat(MAX_INPUT_BYTES - 1)),
            Value::Scalar(1.0),
        ),
        err(
            format!("1{}", " ".repeat(MAX_INPUT_BYTES)),
            "the input is too long (4097 bytes; at most 4096)",
        ),
        err_at(nested(100, "1"), too_deep, "("),
        ok(nested(60, "1 + 1"), Value::Scalar(2.0)),
        ok(nested(MAX_DEPTH, "1"), Value::Scalar(1.0)),
        err(nested(MAX_DEPTH + 1, "1"), too_deep),
        ok(format!("{}1", "-".repeat(MAX_DEPTH)), Value::Scalar(1.0)),
        err_at(format!("{}1", "-".repeat(4000)), too_deep, "-"),
        ok(format!("{}1", "1+".repeat(MAX_DEPTH)), Value::Scalar(65.0)),
        err_at(format!("1{}", "+1".repeat(2047)), too_long_chain, "+"),
        err_at(format!("1{}", "*1".repeat(2047)), too_long_chain, "*"),
        err_at(format!("q{}", ".x".repeat(2000)), too_long_chain, "."),
        // Overflow, division by zero, domains: named, never NaN or infinity.
        err_at(
            "9^9^9^9",
            "'^' gives a result too large to represent",
            "9^9^9",
        ),
        err("1/0", "division by zero"),
        err("0/0", "division by zero"),
        err("v / (1 - 1)", "division by zero"),
        err("0^-1", "division by zero (0 to a negative power)"),
        err(
            "sqrt(-1)",
            "sqrt: sqrt of -1 is undefined (it needs a number ≥ 0)",
        ),
        err(
            "acos(2)",
            "acos: acos of 2 is undefined (it needs a number in [-1, 1])",
        ),
        err(
            "(-8)^(1/3)",
            "'^': a negative number to a fractional power is undefined",
        ),
        err("1e308*10", "'*' gives a result too large to represent"),
        err("-1e308*10", "'*' gives a result too large to represent"),
        err("exp(710)", "exp gives a result too large to represent"),
        err_at("1e999", "the number '1e999' is too large", "1e999"),
        starts("cot(0)", "cot: cot θ is undefined"),
        starts(
            "inverse([[1,2,3],[4,5,6],[7,8,9]])",
            "inverse: the matrix is singular",
        ),
        // tan(90°) is finite in floating point (90° in radians is not exactly π/2, its
        // tangent about 1.633e16), but it is the pole: an error, as cot(0) is.
        err(
            "tan(90deg)",
            "tan: tan θ is undefined at θ = 90° (cos θ = 0, a pole)",
        ),
        // Dividing by a tiny number is not multiplying by its (infinite) reciprocal.
        ok("1e-300/1e-310", Value::Scalar(1e-300 / 1e-310)),
        err(
            "identity(3.5)",
            "identity: identity(n) needs n = 3 or 4, got 3.5",
        ),
        err(
            "rot_z(1)^1000",
            "a mat4 can only be raised to a whole power between -64 and 64",
        ),
        err(
            "i^100000",
            "a quat can only be raised to a whole power between -64 and 64",
        ),
        err("v ^ 2", "cannot raise a vec3 to a power"),
        err("(1 == 1) ^ 0.5", "cannot raise a bool to a power"),
        // Control characters, emoji, right-to-left and other odd Unicode.
        err_at("\0", "unexpected character U+0000", "\0"),
        err_at("1 + \u{7}", "unexpected character U+0007", "\u{7}"),
        err_at("\u{1b}[2J", "unexpected character U+001B", "\u{1b}"),
        err("x\u{7f}", "unexpected character U+007F"),
        err_at("1 + 😀", "unexpected character '😀'", "😀"),
        err("שלום", "unexpected character 'ש'"),
        err("\u{202e}1+2", "unexpected character U+202E"),
        err_at("e\u{301}", "unexpected character U+0301", "\u{301}"),
        err_at("a\u{200d}b", "unexpected character U+200D", "\u{200d}"),
        err("1\u{200b}+2", "unexpected character U+200B"),
        err_at(
            "１２",
            "unexpected character '１' (full-width; type '1' instead)",
            "１",
        ),
        err(
            "1 ＋ 2",
            "unexpected character '＋' (full-width; type '+' instead)",
        ),
        // Unicode spaces are spaces; Greek letters are names; ° marks degrees.
        ok("1\u{a0}+\u{3000}2\n", Value::Scalar(3.0)),
        ok("θ", Value::Scalar(0.5)),
        near("30°", PI / 6.0),
        err_at(
            "30 °",
            "a degree sign '°' goes right after a number, as in 30°",
            "°",
        ),
        // Matrices and vectors of the wrong shape.
        err_at(
            "[[1,2,3],[4,5]]",
            "matrix rows differ in length (row 1 has 3 entries, row 2 has 2)",
            "[4,5]",
        ),
        err("[[1,2],[3,4]]", "a matrix is 3x3 or 4x4; this one is 2x2"),
        err("[[1,2,3]]", "a matrix is 3x3 or 4x4; this one is 1x3"),
        err("[1,2,3,4,5]", "a vector has 3 or 4 entries; this one has 5"),
        err("[1, 2]", "a vector has 3 or 4 entries; this one has 2"),
        err("[v, v]", "a matrix is 3x3 or 4x4; this one is 2x3"),
        err_at(
            "[1, v]",
            "the entries of a vector are numbers and the rows of a matrix are vectors of one length; entry 2 is a vec3",
            "v",
        ),
        err_at(
            "[1 == 1, 1, 1]",
            "the entries of a vector are numbers and the rows of a matrix are vectors of one length; entry 1 is a bool",
            "1 == 1",
        ),
        err_at(
            "[point(1, 2, 3), v, v]",
            "the entries of a vector are numbers and the rows of a matrix are vectors of one length; entry 1 is a vec4",
            "point(1, 2, 3)",
        ),
        // Wrong types.
        err_at("rot_z(v)", "rot_z expects an angle, got a vec3", "v"),
        err("sin(M)", "sin expects an angle, got a mat3"),
        ok("inverse(4)", Value::Scalar(0.25)),
        err("inverse(0)", "inverse: 0 has no inverse (1/0)"),
        err_at(
            "cross(v, 1)",
            "cross expects a vec3 as argument 2, got a scalar",
            "1",
        ),
        err(
            "slerp(q, q, q)",
            "slerp expects a number as argument 3, got a quat",
        ),
        err(
            "rotate(v, q)",
            "rotate expects a quat as argument 1, got a vec3",
        ),
        err("det(v)", "det expects a mat3 or a mat4, got a vec3"),
        err(
            "normalize(1 == 1)",
            "normalize expects a vec3, a vec4 or a quat, got a bool",
        ),
        err_at(
            "dot(v, point(1, 2, 3))",
            "dot expects a vec3 as argument 2, got a vec4",
            "point(1, 2, 3)",
        ),
        err(
            "v * v",
            "cannot multiply two vectors: use dot(a, b) or cross(a, b)",
        ),
        err(
            "rot_z(1) * v",
            "a mat4 multiplies a vec4: write point(x, y, z) or vector(x, y, z)",
        ),
        err("1 - v", "cannot subtract a vec3 from a scalar"),
        err("v - (1 == 1)", "cannot subtract a bool from a vec3"),
        err("(1 == 1) + 1", "cannot add a bool and a scalar"),
        err("-(1 == 1)", "cannot negate a bool"),
        // Wrong arity.
        err("sin()", "sin takes 1 argument, got 0 (sin(scalar))"),
        err(
            "rot_z(1, 2)",
            "rot_z takes 1 argument, got 2 (rot_z(scalar))",
        ),
        err(
            "dot(v)",
            "dot takes 2 arguments, got 1 (dot(vec3, vec3) | dot(vec4, vec4) | dot(quat, quat))",
        ),
        err(
            "scale(1, 2)",
            "scale takes 1 or 3 arguments, got 2 (scale(scalar, scalar, scalar) | scale(vec3) | scale(scalar))",
        ),
        err(
            "quat(1, 2, 3)",
            "quat takes 2 or 4 arguments, got 3 (quat(scalar, scalar, scalar, scalar) | quat(vec3, scalar))",
        ),
        // Names.
        err_at(
            "roz(1)",
            "unknown function 'roz' — did you mean rot_z?",
            "roz",
        ),
        err(
            "thta",
            "variable 'thta' is not defined here — did you mean theta?",
        ),
        err_at(
            "y + 1",
            "variable 'y' is not defined here (the variables here are M, q, theta, v)",
            "y",
        ),
        err(
            "a".repeat(3000),
            "variable 'aaaaaaaaaaaaaaaaaaaa…' is not defined here (the variables here are M, q, theta, v)",
        ),
        err("sin", "'sin' is a function: write sin(…)"),
        err(
            "theta(2)",
            "'theta' is a variable, not a function: missing `*`? write theta * (…)",
        ),
        // Juxtaposition and other slips.
        err_at("2 x", "missing `*`? '2' is followed directly by 'x'", "x"),
        err_at(
            "x cos(t)",
            "missing `*`? 'x' is followed directly by 'cos'",
            "cos",
        ),
        err_at("2 π", "missing `*`? '2' is followed directly by 'π'", "π"),
        err_at(
            "sin x",
            "missing parentheses? 'sin' is a function: write sin(x)",
            "sin x",
        ),
        err(
            "30 deg",
            "for degrees write 30deg, with no space before 'deg'",
        ),
        err_at(
            "a === b",
            "'===' is not an operator here; write '==' (or '=') to compare",
            "===",
        ),
        err_at(
            "!a",
            "'!' is not an operator here; write '!=' for 'differs from'",
            "!",
        ),
        err(
            "a != b != c",
            "'!=' cannot be chained; compare two sides only",
        ),
        err(
            "a == b == c",
            "'==' cannot be chained; compare two sides only",
        ),
        err_at(
            "(1, 2, 3)",
            "unexpected ',' inside '( )': write a vector in brackets, as [1, 2, 3]",
            ",",
        ),
        err_at(
            "1, 2",
            "unexpected ',': write a vector in brackets, as [1, 2, 3]",
            ",",
        ),
        // Numbers with something missing or too much.
        err_at(
            "1..2",
            "'1..2' is not a number: it has more than one decimal point",
            "1..2",
        ),
        err(
            "1.2.3",
            "'1.2.3' is not a number: it has more than one decimal point",
        ),
        // `1e` is 1 times Euler's number, as `2x` is 2 times x.
        ok("1e", Value::Scalar(std::f64::consts::E)),
        err_at(
            "1e+",
            "'1e+' is not a number: the exponent after 'e' has no digits (as in 1e3)",
            "1e+",
        ),
        err_at(".", "missing operand before '.'", "."),
        err_at("..5", "missing operand before '.'", "."),
        // `--1` is valid: unary minus applies to a unary expression, twice here.
        ok("--1", Value::Scalar(1.0)),
        ok("2 - -1", Value::Scalar(3.0)),
        err_at("1 +* 2", "missing operand after '+'", "+"),
        err_at("1 + 2 +", "missing operand after '+'", "+"),
        err_at("* 2", "missing operand before '*'", "*"),
        // Commas.
        err_at("[1, 2, 3,]", "missing item before ']'", "]"),
        err_at("rot_z(1,)", "missing item before ')'", ")"),
        err_at("f(,)", "missing item before ','", ","),
        // Components.
        err("q.xx", "unknown component '.xx' (use .x, .y, .z or .w)"),
        err("[1,2,3].w", "a vec3 has no component .w"),
        err("(1).x", "a scalar has no component .x"),
        err_at(
            "q.",
            "expected a component name after '.' (x, y, z or w)",
            ".",
        ),
        ok("[1,2,3].z", Value::Scalar(3.0)),
    ]
}

#[test]
fn tan_has_a_pole_at_90_degrees_as_cot_has_at_0() {
    for (input, says) in [
        (
            "tan(90deg)",
            "tan θ is undefined at θ = 90° (cos θ = 0, a pole)",
        ),
        (
            "tan(-pi/2)",
            "tan θ is undefined at θ = -90° (cos θ = 0, a pole)",
        ),
        ("cot(0)", "cot θ is undefined at θ = 0° (sin θ = 0, a pole)"),
    ] {
        let e = parse(input).and_then(|a| eval(&a, &env())).unwrap_err();
        assert!(e.message.en().contains(says), "{input}: {}", e.message.en());
        assert!(
            !e.message.en().contains("shear"),
            "{input}: {}",
            e.message.en()
        );
    }
    // Close to the pole is a (large) number.
    let Ok(Value::Scalar(t)) = parse("tan(89.9999deg)").and_then(|a| eval(&a, &env())) else {
        panic!("tan(89.9999deg) did not give a number")
    };
    assert!(t.is_finite() && t > 1e5, "{t}");
}

fn check_span(input: &str, e: &ExprError) {
    let s = e.span;
    assert!(
        s.start <= s.end && s.end <= input.len(),
        "span {s:?} is outside the input of {} bytes",
        input.len()
    );
    assert!(
        input.is_char_boundary(s.start) && input.is_char_boundary(s.end),
        "span {s:?} splits a character"
    );
}

#[test]
fn hostile_inputs_get_the_messages_of_the_table() {
    let env = env();
    let table = cases();
    assert!(table.len() >= 60, "only {} cases", table.len());
    let mut failures = Vec::new();
    for case in &table {
        let src = case.input.as_str();
        let shown: String = src.chars().take(40).collect();
        let result = parse(src).and_then(|ast| eval(&ast, &env));
        match (&case.want, &result) {
            (Want::Err(m), Err(e)) if e.message.en() == *m => {}
            (Want::ErrStarts(m), Err(e)) if e.message.en().starts_with(m) => {}
            (Want::Ok(v), Ok(got)) if got == v => {}
            (Want::Near(x), Ok(Value::Scalar(got)))
                if (got - x).abs() <= 1e-12 * x.abs().max(1.0) => {}
            _ => {
                failures.push(format!("{shown:?}: got {result:?}"));
                continue;
            }
        }
        match &result {
            Ok(v) => assert!(v.is_finite(), "{shown:?} gave {v:?}"),
            Err(e) => {
                check_span(src, e);
                if let Some(at) = case.at {
                    assert_eq!(&src[e.span.start..e.span.end], at, "span of {shown:?}");
                }
                let r = e.render(src).en().to_string();
                assert!(r.contains(e.message.en()) && r.contains('^'), "{r}");
                // A window around the span, not the whole input: at most 2 lines of
                // about 110 columns besides the message.
                assert!(
                    r.chars().count() <= 230 + e.message.en().chars().count(),
                    "render of {shown:?} is {} characters",
                    r.chars().count()
                );
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn the_caret_sits_under_the_span() {
    for (src, under) in [
        ("1 +* 2", "  ^ "),
        ("１２ + ", "^^ "),    // two columns wide
        ("θ + 😀", "    ^^ "), // θ is one column, 😀 two
        ("a\u{200d}b", " ^ "), // the joiner shows as '?'
        ("[[1,2,3],[4,5]]", "         ^^^^^ "),
    ] {
        let e = parse(src)
            .and_then(|ast| eval(&ast, &env()))
            .expect_err(src);
        let r = e.render(src).en().to_string();
        let caret_line = r.lines().nth(1).unwrap();
        assert!(
            caret_line.starts_with(under) && !caret_line[under.len()..].starts_with('^'),
            "{src:?}:\n{r}"
        );
    }
}

#[test]
fn long_inputs_render_as_a_window() {
    let src = "1+".repeat(500_000);
    let e = parse(&src).unwrap_err();
    let r = e.render(&src).en().to_string();
    assert!(r.len() < 400, "{} bytes", r.len());
    assert!(r.starts_with('…') && r.lines().next().unwrap().ends_with('…'));
}
