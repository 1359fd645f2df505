//! The checker: verdicts, precision, rotations, formulas, shapes and every diagnosis code.

use gimbal::check::{
    AnswerKind, Domain, FeedbackRule, JudgeOptions, Status, VarSpec, Verdict, judge,
};
use gimbal::expr::{Env, Value, parse};

fn opts(kind: AnswerKind) -> JudgeOptions {
    JudgeOptions {
        kind,
        seed: 1,
        points: 16,
        ..JudgeOptions::default()
    }
}

fn with_theta(kind: AnswerKind, theta: f64) -> JudgeOptions {
    JudgeOptions {
        env: Env::new().with("theta", Value::Scalar(theta)),
        ..opts(kind)
    }
}

fn formula(vars: &[(&str, Domain)]) -> JudgeOptions {
    JudgeOptions {
        vars: vars
            .iter()
            .map(|(n, d)| VarSpec {
                name: n.to_string(),
                domain: *d,
            })
            .collect(),
        ..opts(AnswerKind::Formula)
    }
}

fn run(typed: &str, expected: &str, o: &JudgeOptions) -> Verdict {
    judge(typed, &parse(expected).unwrap(), o).unwrap()
}

fn code(v: &Verdict) -> Option<&'static str> {
    v.diagnosis.map(|d| d.code())
}

const ANGLE: Domain = Domain::Scalar { lo: -3.0, hi: 3.0 };

#[test]
fn numbers_to_the_digits_typed() {
    let o = opts(AnswerKind::Value);
    let v = run("0.866", "cos(30deg)", &o);
    assert_eq!(v.status, Status::Correct);
    assert_eq!(
        v.notes.iter().map(|n| n.en()).collect::<Vec<_>>(),
        ["right to the digits you typed; more exactly 0.866025"]
    );
    // Typed as far as the value is shown: "more exactly" would repeat what was typed.
    assert_eq!(run("0.866025", "cos(30deg)", &o).notes, Vec::new());
    assert_eq!(run("sqrt(3)/2", "cos(30deg)", &o).status, Status::Correct);
    assert_eq!(run("cos(pi/6)", "cos(30deg)", &o).notes, Vec::new());
    let few = run("0.87", "cos(30deg)", &o);
    assert_eq!(few.status, Status::Invalid);
    assert!(
        few.message
            .en()
            .starts_with("Give at least 3 significant digits")
    );
    assert_eq!(
        run("0.5", "sin(30deg)", &o).status,
        Status::Correct,
        "exact short answers are fine"
    );
    assert_eq!(run("0.867", "cos(30deg)", &o).status, Status::Incorrect);
    assert_eq!(run("0.8660254", "cos(30deg)", &o).status, Status::Correct);
    assert_eq!(run("0.8661", "cos(30deg)", &o).status, Status::Incorrect);
    assert_eq!(run("0.86603", "cos(30deg)", &o).status, Status::Correct);
}

#[test]
fn points_and_quaternion_parts_are_judged_to_their_digits() {
    let o = opts(AnswerKind::Value);
    let p = "rot_z(30deg) * point(1.5, 0.5, 0)";
    assert_eq!(run("point(1.049, 1.183, 0)", p, &o).status, Status::Correct);
    assert_eq!(run("point(1.0, 1.2, 0)", p, &o).status, Status::Invalid);
    assert_eq!(
        run("point(1.049, 1.184, 0)", p, &o).status,
        Status::Incorrect
    );
    let q = "quat_axis_angle([0, 0, 1], 60deg)";
    assert_eq!(
        run("quat([0, 0, 0.5], 0.866)", q, &o).status,
        Status::Correct
    );
}

#[test]
fn matrices_name_their_wrong_entries() {
    let o = opts(AnswerKind::Value);
    let v = run(
        "[[0.866, 0.5, 0, 0], [0.5, 0.866, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]",
        "rot_z(30deg)",
        &o,
    );
    assert_eq!(v.status, Status::Incorrect);
    assert_eq!(v.wrong_entries, vec![(0, 1)]);
    assert!(
        v.message
            .en()
            .starts_with("Not right: entry (1, 2) is wrong."),
        "{}",
        v.message.en()
    );
    let ok = run(
        "[[0.866, -0.5, 0, 0], [0.5, 0.866, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]",
        "rot_z(30deg)",
        &o,
    );
    assert_eq!(ok.status, Status::Correct);
    let v = run("[1, 2, 4]", "[1, 2, 3]", &o);
    assert!(
        v.message
            .en()
            .starts_with("Not right: component 3 is wrong.")
    );
}

#[test]
fn a_3x3_for_a_4x4_is_recognised() {
    let o = opts(AnswerKind::Value);
    let right = run("mat3(rot_x(1))", "rot_x(1)", &o);
    assert_eq!(right.status, Status::Invalid);
    assert_eq!(
        right.message.en(),
        "Your 3x3 block is right, but this asks for the 4x4 homogeneous matrix: add the row and column [0, 0, 0, 1]."
    );
    let wrong = run("mat3(rot_x(-1))", "rot_x(1)", &o);
    assert!(
        wrong
            .message
            .en()
            .contains("its 3x3 block is also wrong (entries (2, 3) and (3, 2))"),
        "{}",
        wrong.message.en()
    );
    let t = run("identity(3)", "translate(1, 2, 3)", &o);
    assert!(t.message.en().contains("with the translation"));
    // The block's decimals are judged to the digits typed, as in a 4x4 answer.
    let typed = run(
        "[[0.866, 0, 0.5], [0, 1, 0], [-0.5, 0, 0.866]]",
        "rot_y(30deg)",
        &o,
    );
    assert!(
        typed.message.en().starts_with("Your 3x3 block is right"),
        "{}",
        typed.message.en()
    );
    let off = run(
        "[[0.867, 0, 0.5], [0, 1, 0], [-0.5, 0, 0.866]]",
        "rot_y(30deg)",
        &o,
    );
    assert!(
        off.message.en().contains("also wrong (entry (1, 1))"),
        "{}",
        off.message.en()
    );
}

#[test]
fn wrong_types_are_invalid_and_say_so() {
    let o = opts(AnswerKind::Value);
    let v = run("2", "[1, 2, 3]", &o);
    assert_eq!(v.status, Status::Invalid);
    assert_eq!(
        v.message.en(),
        "The answer should be a vec3; yours is a scalar (it looks like a number)."
    );
    let p = run("1 +", "1", &o);
    assert_eq!(p.status, Status::Invalid);
    assert_eq!(p.interpreted, None);
    assert!(p.message.en().ends_with("^ missing operand after '+'"));
    assert_eq!(run("1/0", "1", &o).status, Status::Invalid);
    assert_eq!(
        run("[0.1, 0.2, 0.3, 0.9]", "quat(0.1, 0.2, 0.3, 0.9)", &o).status,
        Status::Correct
    );
}

#[test]
fn interpreted_as_is_always_echoed() {
    let v = run(
        "rot_z( 30deg )*point(1,0,0)",
        "rot_z(30deg) * point(1, 0, 0)",
        &opts(AnswerKind::Value),
    );
    assert_eq!(
        v.interpreted.as_deref(),
        Some("rot_z(30°) * point(1, 0, 0)")
    );
    assert_eq!(v.status, Status::Correct);
}

#[test]
fn rotations_accept_q_and_minus_q_and_matrices() {
    let o = opts(AnswerKind::Rotation);
    let e = "quat_axis_angle([0, 0, 1], 90deg)";
    let v = run("-quat_axis_angle([0, 0, 1], 90deg)", e, &o);
    assert_eq!(v.status, Status::Correct);
    assert_eq!(
        v.notes.iter().map(|n| n.en()).collect::<Vec<_>>(),
        ["−q is the same rotation as q: both are right."]
    );
    assert_eq!(
        run("quat(0, 0, -0.7071, -0.7071)", e, &o).status,
        Status::Correct
    );
    assert_eq!(run("rot_z(90deg)", e, &o).status, Status::Correct);
    assert_eq!(run("mat3(rot_z(90deg))", e, &o).status, Status::Correct);
    assert_eq!(
        run("quat_axis_angle([0, 0, 1], 90deg)", "rot_z(90deg)", &o).status,
        Status::Correct
    );
    // A 3x3 and a 4x4 rotation matrix are the same answer; a translation is not.
    assert_eq!(
        run("mat3(rot_x(1))", "rot_x(1)", &o).status,
        Status::Correct
    );
    assert_eq!(
        run("rot_x(1)", "rodrigues([1, 0, 0], 1)", &o).status,
        Status::Correct
    );
    assert_eq!(
        run(
            "translate(1, 0, 0) * rot_x(1)",
            "rodrigues([1, 0, 0], 1)",
            &o
        )
        .status,
        Status::Incorrect
    );
    // As a plain value, −q is the negation.
    let val = run(
        "-quat_axis_angle([0, 0, 1], 90deg)",
        e,
        &opts(AnswerKind::Value),
    );
    assert_eq!(
        (val.status, code(&val)),
        (Status::Incorrect, Some("negated"))
    );
}

#[test]
fn formulas_are_compared_at_random_points() {
    let o = formula(&[("theta", ANGLE)]);
    assert_eq!(
        run("1 - 2*sin(theta/2)^2", "cos(theta)", &o).status,
        Status::Correct
    );
    assert_eq!(run("cos(θ)", "cos(theta)", &o).status, Status::Correct);
    let wrong = run("sin(theta)", "cos(theta)", &o);
    assert_eq!(wrong.status, Status::Incorrect);
    assert!(
        wrong
            .message
            .en()
            .starts_with("Your formula differs from the answer at θ = "),
        "{}",
        wrong.message.en()
    );
    let unknown = run("cos(y)", "cos(theta)", &o);
    assert_eq!(unknown.status, Status::Invalid);
    assert_eq!(
        unknown.message.en(),
        "'y' is not a variable of this exercise (its variables are θ)"
    );
    // A number right before a name is a product, as on paper; with a space it is not.
    assert_eq!(run("2theta", "2*theta", &o).status, Status::Correct);
    let star = run("2 theta", "2*theta", &o);
    assert_eq!(star.status, Status::Invalid);
    assert!(star.message.en().contains("missing `*`?"));
    let m = formula(&[("theta", ANGLE)]);
    assert_eq!(
        run(
            "[[cos(theta), -sin(theta), 0], [sin(theta), cos(theta), 0], [0, 0, 1]]",
            "mat3(rot_z(theta))",
            &m
        )
        .status,
        Status::Correct
    );
    // Points where the expected value is undefined are skipped.
    let cot = formula(&[("theta", Domain::Scalar { lo: -1.0, hi: 1.0 })]);
    assert_eq!(
        run("cos(theta)/sin(theta)", "cot(theta)", &cot).status,
        Status::Correct
    );
    // A typed formula undefined at every point is malformed, not wrong.
    let never = run(
        "cos(theta) * [1, 0, 0] * [0, 1, 0]",
        "cos(theta)",
        &formula(&[("theta", ANGLE)]),
    );
    assert_eq!(never.status, Status::Invalid, "{}", never.message.en());
    assert!(never.message.en().contains("cannot multiply two vectors"));
    // A typed formula undefined where the answer is defined is wrong there.
    let undefined = run("sqrt(theta)", "theta", &formula(&[("theta", ANGLE)]));
    assert_eq!(undefined.status, Status::Incorrect);
    assert!(
        undefined
            .message
            .en()
            .starts_with("Your formula is undefined at θ = ")
    );
    // A formula that evaluates nowhere (wrong arguments, wrong types) is invalid, not wrong.
    let f = formula(&[("theta", ANGLE)]);
    let arity = run(
        "point(cos(theta), sin(theta))",
        "point(cos(theta), sin(theta), 0)",
        &f,
    );
    assert_eq!(arity.status, Status::Invalid);
    assert!(
        arity.message.en().contains("takes 3 arguments"),
        "{}",
        arity.message.en()
    );
    let types = run(
        "point(theta, 0, 0) * point(theta, 0, 0)",
        "point(theta, 0, 0)",
        &f,
    );
    assert_eq!(types.status, Status::Invalid);

    // One undefined nowhere is not a formula: a wrong type is invalid, as for a value.
    let wrong_type = run(
        "about([1, 0, 0], quat_axis_angle([0, 0, 1], theta))",
        "rot_z(theta)",
        &formula(&[("theta", ANGLE)]),
    );
    assert_eq!(wrong_type.status, Status::Invalid);
    assert!(
        wrong_type.message.en().contains("about expects a mat4"),
        "{}",
        wrong_type.message.en()
    );
}

#[test]
fn rotation_rules_match_in_any_form_and_typed_quaternions_keep_their_digits() {
    let mut o = with_theta(AnswerKind::Rotation, 1.0);
    o.feedback = vec![FeedbackRule {
        when: parse("quat_axis_angle([0, 0, 1], theta)").unwrap(),
        message: gimbal::text::Said::same("Turns about z."),
    }];
    let expected = "rodrigues([1, 0, 0], theta)";
    for typed in [
        "rot_z(theta)",
        "mat3(rot_z(theta))",
        "-quat_axis_angle([0, 0, 1], theta)",
    ] {
        let v = run(typed, expected, &o);
        assert_eq!(v.status, Status::Incorrect, "{typed}");
        assert_eq!(v.rule, Some(0), "{typed}: {}", v.message.en());
    }
    let r = opts(AnswerKind::Rotation);
    assert_eq!(
        run("quat(0, 0, 0.5, 0.866)", "rot_z(60deg)", &r).status,
        Status::Correct
    );
    assert_eq!(
        run("quat(0, 0, -0.5, -0.866)", "mat3(rot_z(60deg))", &r).status,
        Status::Correct
    );
    assert_eq!(
        run("quat(0, 0, 0.5, 0.867)", "rot_z(60deg)", &r).status,
        Status::Incorrect
    );
    // Any non-zero multiple of q is the same rotation as its matrix.
    assert_eq!(
        run("quat(0, 0, 1, sqrt(3))", "rot_z(60deg)", &r).status,
        Status::Correct
    );
    let block = run(
        "[[0.866, -0.5, 0], [0.5, 0.866, 0], [0, 0, 1]]",
        "rot_z(30deg)",
        &opts(AnswerKind::Value),
    );
    assert!(
        block.message.en().starts_with("Your 3x3 block is right"),
        "{}",
        block.message.en()
    );
}

#[test]
fn lesson_feedback_rules_come_first() {
    let mut o = with_theta(AnswerKind::Value, 0.7);
    o.feedback = vec![
        FeedbackRule {
            when: parse("mat3(rot_z(theta))").unwrap(),
            message: gimbal::text::Said::same("Use the 4x4 form."),
        },
        FeedbackRule {
            when: parse("rot_z(-theta)").unwrap(),
            message: gimbal::text::Said::same("Check the sign of sin θ."),
        },
    ];
    let v = run("rot_z(-theta)", "rot_z(theta)", &o);
    assert_eq!(v.rule, Some(1));
    assert!(v.message.en().ends_with("Check the sign of sin θ."));
    assert_eq!(v.diagnosis, None);
}

#[test]
fn quaternion_mistakes_explain_matrix_answers_to_a_rotation() {
    let mut o = opts(AnswerKind::Rotation);
    o.feedback = vec![FeedbackRule {
        when: parse("quat_axis_angle([0, 0, 1], 1) * quat_axis_angle([1, 0, 0], 1)").unwrap(),
        message: gimbal::text::Said::same("Wrong order."),
    }];
    let expected = "quat_axis_angle([1, 0, 0], 1) * quat_axis_angle([0, 0, 1], 1)";
    for typed in ["rot_z(1) * rot_x(1)", "mat3(rot_z(1) * rot_x(1))"] {
        let v = run(typed, expected, &o);
        assert_eq!(v.status, Status::Incorrect, "{typed}");
        assert_eq!(v.rule, Some(0), "{typed}");
    }
    o.feedback.clear();
    let v = run("rot_z(1) * rot_x(1)", expected, &o);
    assert_eq!(code(&v), Some("reversed_order"));
    assert_eq!(
        run("rot_x(1) * rot_z(1)", expected, &o).status,
        Status::Correct
    );
}

#[test]
fn a_decimal_quaternion_is_judged_to_its_digits_against_a_matrix_rotation() {
    let mut o = opts(AnswerKind::Rotation);
    for typed in ["quat(-0.2588, 0, 0, 0.9659)", "quat(0.2588, 0, 0, -0.9659)"] {
        assert_eq!(
            run(typed, "rot_x(-30deg)", &o).status,
            Status::Correct,
            "{typed}"
        );
        assert_eq!(
            run(typed, "mat3(rot_x(-30deg))", &o).status,
            Status::Correct,
            "{typed}"
        );
    }
    assert_eq!(
        run("quat(0.2588, 0, 0, 0.9659)", "rot_x(-30deg)", &o).status,
        Status::Incorrect
    );
    // A matrix mistake still explains a quaternion answer.
    o.feedback = vec![FeedbackRule {
        when: parse("rot_x(30deg)").unwrap(),
        message: gimbal::text::Said::same("Other way."),
    }];
    assert_eq!(
        run("quat(0.2588, 0, 0, 0.9659)", "rot_x(-30deg)", &o).rule,
        Some(0)
    );
    // A matrix with a translation is no quaternion: compared as matrices, and wrong.
    assert_eq!(
        run("quat(0, 0, 0, 1)", "translate(1, 0, 0)", &o).status,
        Status::Incorrect
    );
}

fn diag(typed: &str, expected: &str, o: &JudgeOptions) -> Option<&'static str> {
    let v = run(typed, expected, o);
    assert_eq!(v.status, Status::Incorrect, "{typed}: {}", v.message.en());
    code(&v)
}

#[test]
fn every_built_in_diagnosis() {
    let v = opts(AnswerKind::Value);
    let r = opts(AnswerKind::Rotation);
    let m = "[[1, 2, 3], [0, 1, 4], [5, 6, 0]]";
    assert_eq!(
        diag("transpose([[1, 2, 3], [0, 1, 4], [5, 6, 0]])", m, &v),
        Some("transpose")
    );
    assert_eq!(
        diag("inverse([[1, 2, 3], [0, 1, 4], [5, 6, 0]])", m, &v),
        Some("inverse")
    );
    assert_eq!(
        diag("inverse(translate(1, 2, 3))", "translate(1, 2, 3)", &v),
        Some("inverse")
    );
    assert_eq!(
        diag("conj(quat(1, 2, 3, 4))", "quat(1, 2, 3, 4)", &v),
        Some("conjugate")
    );
    assert_eq!(
        diag("-quat(1, 2, 3, 4)", "quat(1, 2, 3, 4)", &v),
        Some("negated")
    );
    assert_eq!(diag("-[1, 2, 3]", "[1, 2, 3]", &v), Some("reversed_vector"));
    assert_eq!(
        diag(
            "-[[1, 2, 3], [3, 4, 5], [0, 0, 1]]",
            "[[1, 2, 3], [3, 4, 5], [0, 0, 1]]",
            &v
        ),
        Some("negated")
    );
    assert_eq!(
        diag("rot_z(-30deg)", "rot_z(30deg)", &v),
        Some("rotation_transposed")
    );
    assert_eq!(
        diag(
            "scale(2, 1, 1) * rot_z(-30deg)",
            "scale(2, 1, 1) * rot_z(30deg)",
            &v
        ),
        Some("sign")
    );
    assert_eq!(
        diag(
            "about([1, 2, 0], rot_z(-0.5))",
            "about([1, 2, 0], rot_z(0.5))",
            &v
        ),
        Some("sign")
    );
    assert_eq!(
        diag("rot_z(30)", "rot_z(30deg)", &v),
        Some("degrees_as_radians")
    );
    assert_eq!(diag("60", "pi/3", &v), Some("degrees_as_radians"));
    assert_eq!(
        diag("rot_x(0.5deg)", "rot_x(0.5)", &v),
        Some("radians_as_degrees")
    );
    assert_eq!(
        diag("[3, 4, 0]", "normalize([3, 4, 0])", &v),
        Some("scalar_multiple")
    );
    assert_eq!(
        diag("quat(0, 0, 2, 2)", "quat_axis_angle([0, 0, 1], 90deg)", &r),
        Some("scalar_multiple")
    );
    assert_eq!(
        diag("rot_x(1) * rot_z(1)", "rot_z(1) * rot_x(1)", &v),
        Some("reversed_order")
    );
    assert_eq!(
        diag(
            "quat_axis_angle([1, 0, 0], 1) * quat_axis_angle([0, 1, 0], 2)",
            "quat_axis_angle([0, 1, 0], 2) * quat_axis_angle([1, 0, 0], 1)",
            &r
        ),
        Some("reversed_order")
    );
    assert_eq!(
        diag(
            "quat_axis_angle([0, 1, 0], 1)",
            "quat_axis_angle([0, 1, 0], 0.5)",
            &r
        ),
        Some("half_angle")
    );
    assert_eq!(
        diag(
            "quat_axis_angle([0, 1, 0], 0.25)",
            "quat_axis_angle([0, 1, 0], 0.5)",
            &r
        ),
        Some("half_angle")
    );
    assert_eq!(
        diag("quat(0.9, 0.1, 0.2, 0.3)", "quat(0.1, 0.2, 0.3, 0.9)", &v),
        Some("scalar_first")
    );
    assert_eq!(
        diag("[1, 2, 5]", "[1, 2, 3]", &v),
        None,
        "an arbitrary mistake has no diagnosis"
    );
}

/// The core mistakes of issue 22, each named with its reason and never with the answer.
#[test]
fn core_mistakes_are_named() {
    let v = opts(AnswerKind::Value);
    let r = opts(AnswerKind::Rotation);
    // A point where a direction is asked, and the other way (the w entry).
    assert_eq!(
        diag(
            "translate(1, 2, 3) * point(1, 0, 0)",
            "translate(1, 2, 3) * vector(1, 0, 0)",
            &v
        ),
        Some("point_for_direction")
    );
    assert_eq!(
        diag("point(1, 0, 0)", "vector(1, 0, 0)", &v),
        Some("point_for_direction")
    );
    assert_eq!(
        diag(
            "rot_z(1) * vector(1, 2, 0)",
            "translate(1, 0, 0) * rot_z(1) * point(1, 2, 0)",
            &v
        ),
        Some("direction_for_point"),
        "a direction, which the move leaves alone"
    );
    assert_eq!(
        diag("[2, 2, 3, 0]", "translate(1, 0, 0) * point(1, 2, 3)", &v),
        Some("direction_for_point")
    );
    // The quaternion product in the wrong order: q p for p q, also for pure quaternions
    // (where q p is the conjugate of p q), and the matrix product.
    assert_eq!(
        diag(
            "quat(0, 1, 0, 0) * quat(1, 0, 0, 0)",
            "quat(1, 0, 0, 0) * quat(0, 1, 0, 0)",
            &v
        ),
        Some("reversed_order")
    );
    assert_eq!(
        diag(
            "quat(4, 5, 6, 2) * quat(1, 2, 3, 1)",
            "quat(1, 2, 3, 1) * quat(4, 5, 6, 2)",
            &v
        ),
        Some("reversed_order")
    );
    assert_eq!(
        diag(
            "rot_x(1) * translate(1, 2, 3)",
            "translate(1, 2, 3) * rot_x(1)",
            &v
        ),
        Some("reversed_order")
    );
    // The conjugate where the inverse of a non-unit quaternion is asked.
    let n = "quat(0, 0, 3 * sin(0.5), 3 * cos(0.5))";
    assert_eq!(
        diag(&format!("conj({n})"), &format!("inverse({n})"), &v),
        Some("conjugate_for_inverse")
    );
    assert_eq!(
        diag(&format!("conj({n})"), &format!("({n})^-1"), &v),
        Some("conjugate_for_inverse")
    );
    // For a unit quaternion the conjugate is the inverse: right, nothing to diagnose.
    let u = "quat_axis_angle([0, 0, 1], 1)";
    assert_eq!(
        run(&format!("conj({u})"), &format!("inverse({u})"), &v).status,
        Status::Correct
    );
    // The transpose of a rotation, typed as entries or as the turn the other way.
    assert_eq!(
        diag(
            "[[0, 1, 0], [-1, 0, 0], [0, 0, 1]]",
            "[[0, -1, 0], [1, 0, 0], [0, 0, 1]]",
            &v
        ),
        Some("rotation_transposed")
    );
    assert_eq!(
        diag("transpose(rot_y(0.4))", "rot_y(0.4)", &r),
        Some("rotation_transposed")
    );
    // Not for a matrix that is no rotation, nor one with a translation.
    assert_eq!(
        diag(
            "transpose(scale(1, 2, 3) * rot_z(1))",
            "scale(1, 2, 3) * rot_z(1)",
            &v
        ),
        Some("transpose")
    );
    assert_ne!(
        diag(
            "transpose(translate(1, 0, 0) * rot_z(1))",
            "translate(1, 0, 0) * rot_z(1)",
            &v
        ),
        Some("rotation_transposed")
    );
    // The reversed vector (a difference or cross product the wrong way round).
    assert_eq!(
        diag(
            "cross([0, 1, 0], [1, 0, 0])",
            "cross([1, 0, 0], [0, 1, 0])",
            &v
        ),
        Some("reversed_vector")
    );
    assert_eq!(
        diag("vector(-1, 2, -3)", "vector(1, -2, 3)", &v),
        Some("reversed_vector")
    );
    assert_eq!(diag("-2", "2", &v), Some("negated"));
    // Each message says the mistake and why in both languages, without an answer's value.
    for code in [
        "point_for_direction",
        "direction_for_point",
        "conjugate_for_inverse",
        "rotation_transposed",
        "reversed_vector",
    ] {
        let d = gimbal::check::Diagnosis::from_code(code).unwrap();
        let m = d.message();
        assert!(m.en.contains(':') || m.en.contains(','), "{code}: a reason");
        assert!(
            m.ko.chars().any(|c| ('가'..='힣').contains(&c)),
            "{code}: Korean"
        );
    }
}

#[test]
fn diagnoses_work_on_formulas_too() {
    let o = formula(&[("theta", ANGLE)]);
    assert_eq!(
        diag("rot_z(-theta)", "rot_z(theta)", &o),
        Some("rotation_transposed")
    );
    assert_eq!(
        diag(
            "point(cos(theta), -sin(theta), 0)",
            "rot_z(theta) * point(1, 0, 0)",
            &o
        ),
        Some("sign")
    );
    assert_eq!(
        diag(
            "rot_y(theta) * rot_x(theta)",
            "rot_x(theta) * rot_y(theta)",
            &o
        ),
        Some("reversed_order")
    );
    let q = formula(&[("theta", Domain::Scalar { lo: 0.1, hi: 3.0 })]);
    let r = JudgeOptions {
        kind: AnswerKind::Rotation,
        ..q
    };
    assert_eq!(
        diag(
            "quat([0, 0, sin(theta)], cos(theta))",
            "quat_axis_angle([0, 0, 1], theta)",
            &r
        ),
        Some("half_angle")
    );
    // Also over a range through θ = 0, where both are the identity.
    let through_zero = formula(&[("theta", Domain::Scalar { lo: -3.0, hi: 3.0 })]);
    assert_eq!(
        diag(
            "quat([0, 0, sin(theta)], cos(theta))",
            "quat_axis_angle([0, 0, 1], theta)",
            &through_zero
        ),
        Some("half_angle")
    );
}

#[test]
fn angles_modulo_a_period() {
    let mut o = opts(AnswerKind::Value);
    assert_eq!(run("-pi/2", "3*pi/2", &o).status, Status::Incorrect);
    o.period = Some(std::f64::consts::TAU);
    assert_eq!(run("-pi/2", "3*pi/2", &o).status, Status::Correct);
    assert_eq!(run("-1.571", "3*pi/2", &o).status, Status::Correct);
}

#[test]
fn a_broken_expected_answer_is_an_error_not_a_verdict() {
    assert!(judge("1", &parse("1/0").unwrap(), &opts(AnswerKind::Value)).is_err());
    assert!(
        judge(
            "1",
            &parse("sqrt(theta - 10)").unwrap(),
            &formula(&[("theta", ANGLE)])
        )
        .is_err()
    );
}

#[test]
fn decimals_inside_expressions_are_judged_to_their_digits() {
    let o = opts(AnswerKind::Value);
    assert_eq!(run("2 * 0.866", "sqrt(3)", &o).status, Status::Correct);
    assert_eq!(run("2 * 0.867", "sqrt(3)", &o).status, Status::Incorrect);
    assert_eq!(run("2 * 0.87", "sqrt(3)", &o).status, Status::Invalid);
    assert_eq!(
        run("0.707 * [1, 0, 1]", "normalize([1, 0, 1])", &o).status,
        Status::Correct
    );
    assert_eq!(
        run("0.707 * [1, 0, -1]", "normalize([1, 0, 1])", &o).status,
        Status::Incorrect
    );
    let q = run(
        "conj(quat(1.4142, 1, 1, 1)) / 5",
        "inverse(quat(sqrt(2), 1, 1, 1))",
        &o,
    );
    assert_eq!(q.status, Status::Correct);
    assert!(q.notes[0].en().starts_with("right to the digits you typed"));
}

#[test]
fn a_formula_undefined_at_an_isolated_point_is_right_with_a_note() {
    let o = formula(&[("t", Domain::Scalar { lo: 0.0, hi: 1.0 })]);
    let v = run("atan(t/(1 - t))", "atan2(t, 1 - t)", &o);
    assert_eq!(v.status, Status::Correct, "{}", v.message.en());
    assert!(
        v.notes
            .iter()
            .any(|n| n.en().contains("undefined at t = 1")),
        "{:?}",
        v.notes
    );
    // Undefined over a whole part of the range is wrong there, as before.
    let v = run("sqrt(t - 0.5)", "t", &o);
    assert_eq!(v.status, Status::Incorrect);
    // And a formula that is wrong beside its singular point is wrong.
    let v = run("atan(t/(1 - t)) + t", "atan2(t, 1 - t)", &o);
    assert_eq!(v.status, Status::Incorrect);
}

#[test]
fn a_negative_multiple_points_the_opposite_way() {
    let o = opts(AnswerKind::Value);
    let v = run("[0, -12/7, 6/7]", "[0, 6/7, -3/7]", &o);
    assert_eq!(code(&v), Some("opposite_multiple"));
    assert!(
        v.message.en().contains("opposite way"),
        "{}",
        v.message.en()
    );
    assert!(
        !v.message.en().contains("Right direction"),
        "{}",
        v.message.en()
    );
    assert_eq!(
        code(&run("[0, 12/7, -6/7]", "[0, 6/7, -3/7]", &o)),
        Some("scalar_multiple")
    );
    assert_eq!(
        code(&run("[0, -6/7, 3/7]", "[0, 6/7, -3/7]", &o)),
        Some("reversed_vector")
    );
}

#[test]
fn diagnoses_see_into_functions_that_are_products() {
    let o = opts(AnswerKind::Value);
    let v = run(
        "rot_x(0.3)*rot_y(0.5)*rot_z(0.7)",
        "euler(0.3, 0.5, 0.7)",
        &o,
    );
    assert_eq!(code(&v), Some("reversed_order"));
    let o = opts(AnswerKind::Rotation);
    let v = run(
        "quat_axis_angle([1,0,0],0.3)*quat_axis_angle([0,1,0],0.5)*quat_axis_angle([0,0,1],0.7)",
        "quat_euler(0.3, 0.5, 0.7)",
        &o,
    );
    assert_eq!(code(&v), Some("reversed_order"));
}

/// The wrong entries are named once, in words fitted to the answer's shape: none for a
/// number, components of a vector, entries of a matrix; a formula's counterexample names
/// them too.
#[test]
fn wrong_entries_are_named_in_words_fitted_to_the_shape() {
    let o = opts(AnswerKind::Value);
    assert_eq!(run("2", "3", &o).message.en(), "Not right.");
    assert_eq!(
        run("[1, 0, 0]", "[1, 2, 3]", &o).message.en(),
        "Not right: components 2 and 3 are wrong."
    );
    assert_eq!(
        run(
            "[[1, 0, 0], [0, 1, 0], [0, 0, 1]]",
            "[[1, 2, 0], [0, 1, 0], [0, 0, 1]]",
            &o
        )
        .message
        .en(),
        "Not right: entry (1, 2) is wrong."
    );
    let f = formula(&[("theta", ANGLE)]);
    let scalar = run("sin(theta)", "cos(theta)", &f).message.en().to_string();
    assert!(scalar.starts_with("Your formula differs"), "{scalar}");
    assert!(
        !scalar.contains("wrong") && !scalar.contains("(1, 1)"),
        "{scalar}"
    );
    let vector = run("[cos(theta), 0, 0]", "[cos(theta), sin(theta), 1]", &f)
        .message
        .en()
        .to_string();
    assert!(
        vector.ends_with("(components 2 and 3 are wrong)."),
        "{vector}"
    );
}
