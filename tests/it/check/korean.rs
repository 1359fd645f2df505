//! The checker's verdicts in Korean: every built-in diagnosis, the wrong entries, the
//! notes, the not-gradable answers and a parse error come out as Korean sentences from the
//! catalogue (the texts themselves are held to their rules by the catalogue's own test;
//! this holds the wiring), while the English stays the English.

use gimbal::check::diagnose::ALL;
use gimbal::check::{AnswerKind, FeedbackRule, JudgeOptions, Status, Verdict, judge};
use gimbal::expr::{Env, Value, parse};
use gimbal::text::{Lang, Said};

fn opts(kind: AnswerKind) -> JudgeOptions {
    JudgeOptions {
        kind,
        seed: 1,
        points: 16,
        ..JudgeOptions::default()
    }
}

fn run(typed: &str, expected: &str, o: &JudgeOptions) -> Verdict {
    judge(
        typed,
        &parse(expected).expect("the expected answer parses"),
        o,
    )
    .expect("the expected answer evaluates")
}

fn has_hangul(s: &str) -> bool {
    s.chars().any(|c| ('가'..='힣').contains(&c))
}

/// A Korean text: Hangul, and none of the English sentence's words of four letters or
/// more (formulas, calls such as `sin(θ/2)` and the program's name aside, which both
/// languages keep).
fn assert_korean(ko: &str, en: &str) {
    assert!(has_hangul(ko), "no Hangul in {ko:?}");
    for word in en.split(|c: char| !c.is_ascii_alphabetic()) {
        let english =
            word.len() >= 4 && word != "gimbal" && word.chars().all(|c| c.is_ascii_lowercase());
        assert!(
            !english || !ko.contains(word) || ko.contains(&format!("{word}(")),
            "English word {word:?} in {ko:?}"
        );
    }
}

#[test]
fn every_diagnosis_is_said_in_korean() {
    let v = opts(AnswerKind::Value);
    let r = opts(AnswerKind::Rotation);
    let m = "[[1, 2, 3], [0, 1, 4], [5, 6, 0]]";
    let cases = [
        (
            "transpose([[1, 2, 3], [0, 1, 4], [5, 6, 0]])",
            m,
            &v,
            "transpose",
        ),
        (
            "inverse([[1, 2, 3], [0, 1, 4], [5, 6, 0]])",
            m,
            &v,
            "inverse",
        ),
        (
            "conj(quat(1, 2, 3, 4))",
            "quat(1, 2, 3, 4)",
            &v,
            "conjugate",
        ),
        ("-quat(1, 2, 3, 4)", "quat(1, 2, 3, 4)", &v, "negated"),
        (
            "scale(2, 1, 1) * rot_z(-30deg)",
            "scale(2, 1, 1) * rot_z(30deg)",
            &v,
            "sign",
        ),
        ("rot_z(-30deg)", "rot_z(30deg)", &v, "rotation_transposed"),
        (
            "point(1, 0, 0)",
            "vector(1, 0, 0)",
            &v,
            "point_for_direction",
        ),
        (
            "vector(2, 2, 3)",
            "translate(1, 0, 0) * point(1, 2, 3)",
            &v,
            "direction_for_point",
        ),
        (
            "conj(quat(0, 0, 3, 4))",
            "inverse(quat(0, 0, 3, 4))",
            &v,
            "conjugate_for_inverse",
        ),
        ("-[1, 2, 3]", "[1, 2, 3]", &v, "reversed_vector"),
        ("rot_z(30)", "rot_z(30deg)", &v, "degrees_as_radians"),
        ("rot_x(0.5deg)", "rot_x(0.5)", &v, "radians_as_degrees"),
        ("[3, 4, 0]", "normalize([3, 4, 0])", &v, "scalar_multiple"),
        ("[0, -12/7, 6/7]", "[0, 6/7, -3/7]", &v, "opposite_multiple"),
        (
            "rot_x(1) * rot_z(1)",
            "rot_z(1) * rot_x(1)",
            &v,
            "reversed_order",
        ),
        (
            "quat_axis_angle([0, 1, 0], 1)",
            "quat_axis_angle([0, 1, 0], 0.5)",
            &r,
            "half_angle",
        ),
        (
            "quat(0.9, 0.1, 0.2, 0.3)",
            "quat(0.1, 0.2, 0.3, 0.9)",
            &v,
            "scalar_first",
        ),
    ];
    for d in ALL {
        assert!(
            cases.iter().any(|c| c.3 == d.code()),
            "no case for {}",
            d.code()
        );
    }
    for (typed, expected, o, code) in cases {
        let verdict = run(typed, expected, o);
        let d = verdict.diagnosis.expect("a diagnosis");
        assert_eq!(d.code(), code, "{typed}");
        let (en, ko) = (verdict.message.en(), verdict.message.get(Lang::Ko));
        // The English is the sentence of old: the wrong entries, then the diagnosis.
        assert!(
            en.starts_with("Not right") && en.ends_with(d.message().en),
            "{en}"
        );
        assert!(
            ko.starts_with("틀렸습니다") && ko.ends_with(d.message().ko),
            "{ko}"
        );
        assert_korean(ko, en);
    }
}

#[test]
fn wrong_entries_are_named_for_the_answer_kind() {
    let v = opts(AnswerKind::Value);
    let vector = run("[1, 0, 0]", "[1, 2, 3]", &v).message;
    assert_eq!(vector.en(), "Not right: components 2 and 3 are wrong.");
    assert_eq!(vector.get(Lang::Ko), "틀렸습니다. 틀린 성분: 2 및 3.");
    let matrix = run("identity(3)", "[[1, 2, 0], [0, 1, 0], [0, 0, 1]]", &v).message;
    assert_eq!(matrix.en(), "Not right: entry (1, 2) is wrong.");
    assert_eq!(matrix.get(Lang::Ko), "틀렸습니다. 틀린 성분: (1, 2).");
    let number = run("2", "3", &v).message;
    assert_eq!(number.get(Lang::Ko), "틀렸습니다.");
}

#[test]
fn notes_and_answers_not_graded_are_korean() {
    let v = opts(AnswerKind::Value);
    let r = opts(AnswerKind::Rotation);
    let digits = run("0.866", "cos(30deg)", &v);
    assert_eq!(digits.status, Status::Correct);
    assert_eq!(digits.message.get(Lang::Ko), "정답입니다.");
    assert_eq!(
        digits.notes[0].get(Lang::Ko),
        "입력한 자릿수까지 맞습니다. 더 정확한 값은 0.866025입니다"
    );
    let negated = run(
        "-quat_axis_angle([0, 0, 1], 1)",
        "quat_axis_angle([0, 0, 1], 1)",
        &r,
    );
    assert_eq!(negated.status, Status::Correct);
    assert_eq!(
        negated.notes[0].get(Lang::Ko),
        "−q는 q와 같은 회전입니다: 둘 다 정답입니다."
    );
    let few = run("0.9", "cos(30deg)", &v);
    assert_eq!(few.status, Status::Invalid);
    assert_korean(few.message.get(Lang::Ko), few.message.en());
    let kind = run("[1, 2, 3]", "quat(1, 2, 3, 4)", &v);
    assert_eq!(
        kind.message.get(Lang::Ko),
        "답은 사원수 형태여야 하는데 입력한 값은 3차원 벡터 형태입니다."
    );
    let forbidden = JudgeOptions {
        forbidden: vec!["transpose".into()],
        ..opts(AnswerKind::Value)
    };
    let banned = run("transpose(identity(3))", "identity(3)", &forbidden);
    assert_eq!(banned.status, Status::Invalid);
    assert!(banned.message.get(Lang::Ko).starts_with("채점하지 않음: "));
}

#[test]
fn a_parse_error_is_a_korean_caret_display() {
    let v = run("1 + * 2", "3", &opts(AnswerKind::Value));
    assert_eq!(v.status, Status::Invalid);
    assert_eq!(v.message.en(), "1 + * 2\n  ^ missing operand after '+'");
    assert_eq!(
        v.message.get(Lang::Ko),
        "1 + * 2\n  ^ '+' 뒤에 피연산자가 없습니다"
    );
    // After Hangul the caret sits under the character, counted in columns.
    let hangul = run("각 + 1", "3", &opts(AnswerKind::Value));
    let ko = hangul.message.get(Lang::Ko);
    assert!(ko.starts_with("각 + 1\n^^ 알 수 없는 문자 '각'"), "{ko}");
}

#[test]
fn a_formula_counterexample_and_the_lessons_feedback_are_said_per_language() {
    let o = JudgeOptions {
        vars: vec![gimbal::check::VarSpec {
            name: "t".into(),
            domain: gimbal::check::Domain::Scalar { lo: -1.0, hi: 1.0 },
        }],
        ..opts(AnswerKind::Formula)
    };
    let differs = run("[t, 0, 0]", "[t, t, 1]", &o).message;
    assert!(
        differs
            .en()
            .starts_with("Your formula differs from the answer at t = ")
    );
    let ko = differs.get(Lang::Ko);
    assert!(
        ko.starts_with("t = ") && ko.ends_with("(틀린 성분: 2 및 3)."),
        "{ko}"
    );
    let feedback = JudgeOptions {
        env: Env::new().with("theta", Value::Scalar(0.5)),
        feedback: vec![FeedbackRule {
            when: parse("rot_z(-theta)").expect("parses"),
            message: Said::from_fn(|lang| match lang {
                Lang::En => "Turn the other way.".into(),
                Lang::Ko => "반대 방향으로 돌리십시오.".into(),
            }),
        }],
        ..opts(AnswerKind::Value)
    };
    let v = run("rot_z(-theta)", "rot_z(theta)", &feedback);
    assert_eq!(v.rule, Some(0));
    assert!(v.message.en().ends_with("are wrong. Turn the other way."));
    let ko = v.message.get(Lang::Ko);
    assert!(
        ko.starts_with("틀렸습니다.") && ko.ends_with(" 반대 방향으로 돌리십시오."),
        "{ko}"
    );
    assert!(!ko.contains("Turn"), "{ko}");
}
