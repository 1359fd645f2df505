//! The expression language end to end: values of every function, operators, and errors.

use gimbal::expr::{Env, Value, evaluate};

fn val(s: &str) -> Value {
    evaluate(s, &Env::new()).unwrap_or_else(|e| panic!("{s}: {}", e.render(s).en()))
}

fn num(s: &str) -> f64 {
    match val(s) {
        Value::Scalar(x) => x,
        other => panic!("{s} gave {other:?}"),
    }
}

fn holds(s: &str) {
    assert_eq!(val(s), Value::Bool(true), "{s}");
}

fn err(s: &str) -> String {
    match evaluate(s, &Env::new()) {
        Ok(v) => panic!("{s} evaluated to {v:?}"),
        Err(e) => e.message.en().to_string(),
    }
}

#[test]
fn numbers_degrees_and_constants() {
    assert_eq!(num("2"), 2.0);
    assert_eq!(num("-0.5"), -0.5);
    assert_eq!(num("1e-3"), 1e-3);
    assert!((num("30deg") - std::f64::consts::PI / 6.0).abs() < 1e-15);
    assert_eq!(num("30°"), num("30deg"));
    assert_eq!(num("π"), std::f64::consts::PI);
    assert_eq!(num("2^10"), 1024.0);
    assert_eq!(num("-2^2"), -4.0);
    assert_eq!(num("7 - 2 - 1"), 4.0);
    assert_eq!(num("8 / 2 / 2"), 2.0);
}

#[test]
fn trig_and_scalar_functions() {
    holds("sin(30deg) == 0.5");
    holds("cos(60deg) == 0.5");
    holds("tan(45deg) == 1");
    holds("cot(45deg) == 1");
    holds("asin(1) == pi/2");
    holds("acos(0) == pi/2");
    holds("atan(1) == pi/4");
    holds("atan2(1, -1) == 3*pi/4");
    holds("sqrt(3)/2 == cos(30deg)");
    holds("abs(-2) == 2");
    holds("deg(pi) == 180");
    holds("rad(180) == pi");
    holds("exp(0) == 1");
    holds("norm(lerp(quat(0, 0, 0, 1), k, 0.5)) <= 1");
    holds("cos(0) <= 1");
    holds("sin(30deg) >= 0.5");
    holds("1 < 2");
    holds("2 > 1");
    assert_eq!(
        val("1 < 1 + 1e-15"),
        Value::Bool(false),
        "strictly less needs more than rounding"
    );
    assert_eq!(val("2 ≤ 1"), Value::Bool(false));
    assert_eq!(val("3 ≥ 2"), Value::Bool(true));
    // Not equal: the negation of `==`, with the same tolerance and types.
    holds("rot_x(30deg) * rot_y(30deg) != rot_y(30deg) * rot_x(30deg)");
    holds("quat(1, 0, 0, 0) * quat(0, 1, 0, 0) ≠ quat(0, 1, 0, 0) * quat(1, 0, 0, 0)");
    assert_eq!(
        val("0.1 + 0.2 != 0.3"),
        Value::Bool(false),
        "rounding is not a difference"
    );
    assert_eq!(val("[1, 2, 3] != [1, 2, 4]"), Value::Bool(true));
    holds("log(exp(2)) == 2");
}

#[test]
fn vectors_and_matrices() {
    assert_eq!(val("point(1, 2, 3)"), val("[1, 2, 3, 1]"));
    assert_eq!(val("vector(1, 2, 3)"), val("[1, 2, 3, 0]"));
    holds("vec3(point(1, 2, 3)) == [1, 2, 3]");
    holds("vec3(1, 2, 3) == [1, 2, 3]");
    holds("dot([1, 2, 3], [4, 5, 6]) == 32");
    holds("dot([1, 2, 3, 4], [1, 1, 1, 1]) == 10");
    holds("cross([1, 0, 0], [0, 1, 0]) == [0, 0, 1]");
    holds("norm([3, 4, 0]) == 5");
    holds("norm([1, 1, 1, 1]) == 2");
    holds("normalize([0, 3, 4]) == [0, 0.6, 0.8]");
    holds("normalize([0, 0, 2, 0]) == [0, 0, 1, 0]");
    holds("transpose([[1, 2, 3], [4, 5, 6], [7, 8, 9]]) == [[1, 4, 7], [2, 5, 8], [3, 6, 9]]");
    holds("det([[2, 0, 0], [0, 3, 0], [0, 0, 4]]) == 24");
    holds("det(identity(4)) == 1");
    holds("inverse([[2, 0, 0], [0, 4, 0], [0, 0, 1]]) == [[0.5, 0, 0], [0, 0.25, 0], [0, 0, 1]]");
    holds("inverse(translate(1, 2, 3)) == translate(-1, -2, -3)");
    holds("identity(3) == [[1, 0, 0], [0, 1, 0], [0, 0, 1]]");
    holds("mat3(rot_z(1)) == rodrigues([0, 0, 1], 1)");
    holds("mat4(identity(3)) == identity(4)");
    holds("entry(translate(7, 8, 9), 2, 4) == 8");
    holds("entry(mat3(rot_z(30deg)), 1, 2) == -0.5");
    holds("[[1, 2, 3], [4, 5, 6], [7, 8, 10]] * [1, 0, 0] == [1, 4, 7]");
    holds("[1, 2, 3].y == 2");
    holds("point(1, 2, 3).w == 1");
    holds("(2 * [1, 2, 3]) / 2 == [1, 2, 3]");
    holds(
        "[[1, 2, 3], [4, 5, 6], [7, 8, 10]] ^ -1 * [[1, 2, 3], [4, 5, 6], [7, 8, 10]] == identity(3)",
    );
    holds("rot_z(30deg) ^ 3 == rot_z(90deg)");
}

#[test]
fn transformations() {
    holds("translate(1, 2, 3) * point(0, 0, 0) == point(1, 2, 3)");
    holds("T([1, 2, 3]) * vector(1, 0, 0) == vector(1, 0, 0)");
    holds("scale(2, 3, 4) * point(1, 1, 1) == point(2, 3, 4)");
    holds("S(2) == scale(2, 2, 2)");
    holds("S([1, 2, 3]) == scale(1, 2, 3)");
    holds("shear_xy(45deg) * point(0, 1, 0) == point(1, 1, 0)");
    holds("H_xy(90deg) == identity(4)");
    holds("shear(1, 0, 0, 0, 0, 0) == shear_xy(45deg)");
    holds("rot_z(90deg) * point(1, 0, 0) == point(0, 1, 0)");
    holds("rot_x(90deg) * vector(0, 1, 0) == vector(0, 0, 1)");
    holds("Ry(90deg) * vector(0, 0, 1) == vector(1, 0, 0)");
    holds("Rz(1) == rot_z(1)");
    holds("euler(0.1, 0.2, 0.3) == Rz(0.3) * Ry(0.2) * Rx(0.1)");
    holds("euler([0.1, 0.2, 0.3]) == euler(0.1, 0.2, 0.3)");
    holds("to_euler(euler(0.1, 0.2, 0.3)) == [0.1, 0.2, 0.3]");
    holds("to_euler(mat3(euler(0.1, 0.2, 0.3))) == [0.1, 0.2, 0.3]");
    holds("about([1, 2, 0], rot_z(1)) == T(1, 2, 0) * rot_z(1) * T(-1, -2, 0)");
    holds("about(point(1, 2, 0), rot_z(1)) == about([1, 2, 0], rot_z(1))");
    holds("align([1, 2, 3]) * normalize(vector(1, 2, 3)) == vector(0, 0, 1)");
    holds("align([1, 2, 3]) == Ry(align_theta_y([1, 2, 3])) * Rx(align_theta_x([1, 2, 3]))");
    holds("mat3(rot_axis([1, 0, 0], [2, 1, 1], 0.5)) == rodrigues([1, 1, 1], 0.5)");
    holds("rodrigues([1, 0, 0], 0.3) == mat3(rot_x(0.3))");
    holds("sym([1, 2, 3]) * [1, 0, 0] == [1, 2, 3]");
    holds("skew([1, 2, 3]) * [4, 5, 6] == cross([1, 2, 3], [4, 5, 6])");
    holds(
        "identity(3) * cos(0.4) + sym([0, 0, 1]) * (1 - cos(0.4)) + skew([0, 0, 1]) * sin(0.4) == rodrigues([0, 0, 1], 0.4)",
    );
}

#[test]
fn quaternions() {
    holds("i * j == k");
    holds("j * i == -k");
    holds("i * i == quat(0, 0, 0, -1)");
    holds("i * j * k == quat(0, 0, 0, -1)");
    holds("quat([1, 2, 3], 4) == quat(1, 2, 3, 4)");
    holds("4 + i + 2*j + 3*k == quat(1, 2, 3, 4)");
    holds("i - 1 == quat(1, 0, 0, -1)");
    holds("1 - i == quat(-1, 0, 0, 1)");
    holds("quat_axis_angle([0, 0, 1], 90deg) == quat(0, 0, sin(45deg), cos(45deg))");
    holds(
        "quat_euler(0.1, 0.2, 0.3) == quat_axis_angle([0, 0, 1], 0.3) * quat_axis_angle([0, 1, 0], 0.2) * quat_axis_angle([1, 0, 0], 0.1)",
    );
    holds("quat_euler([0.1, 0.2, 0.3]) == quat_euler(0.1, 0.2, 0.3)");
    holds("to_matrix(quat_axis_angle([1, 1, 0], 0.7)) == rodrigues([1, 1, 0], 0.7)");
    holds("to_matrix4(quat_euler(0.1, 0.2, 0.3)) == euler(0.1, 0.2, 0.3)");
    holds("to_matrix_general(2 * quat_axis_angle([1, 0, 0], 1)) == 4 * mat3(rot_x(1))");
    holds("to_matrix_unit(quat_axis_angle([0, 1, 0], 1)) == mat3(rot_y(1))");
    holds("quat_from_matrix(rot_z(1)) == quat_axis_angle([0, 0, 1], 1)");
    holds("quat_from_matrix(mat3(rot_z(1))) == quat_axis_angle([0, 0, 1], 1)");
    holds("axis(quat_axis_angle([0, 3, 4], 1)) == [0, 0.6, 0.8]");
    holds("angle(quat_axis_angle([0, 3, 4], 1)) == 1");
    holds("conj(quat(1, 2, 3, 4)) == quat(-1, -2, -3, 4)");
    holds("quat(1, 2, 3, 4) * inverse(quat(1, 2, 3, 4)) == quat(0, 0, 0, 1)");
    holds("norm(quat(1, 1, 1, 1)) == 2");
    holds("normalize(quat(1, 1, 1, 1)) == quat(0.5, 0.5, 0.5, 0.5)");
    holds("dot(quat(1, 0, 0, 0), quat(1, 0, 0, 1)) == 1");
    holds("exp(quat(0, 0, pi/2, 0)) == k");
    holds("log(quat_axis_angle([1, 0, 0], 1)) == quat(0.5, 0, 0, 0)");
    holds("rotate(quat_axis_angle([0, 0, 1], 90deg), [1, 0, 0]) == [0, 1, 0]");
    holds("quat(1, 2, 3, 4).w == 4");
    holds("-quat(1, 2, 3, 4) == quat(-1, -2, -3, -4)");
    holds("6 + 2*i + 4*j + 5*k == quat(2, 4, 5, 6)");
    holds("quat(1, 2, 3, 4) - 1 == quat(1, 2, 3, 3)");
    holds("1 - quat(1, 2, 3, 4) == quat(-1, -2, -3, -3)");
    holds("quat(1, 2, 3, 4) + quat(1, 1, 1, 1) == quat(2, 3, 4, 5)");
    holds("quat(1, 2, 3, 4) ^ -1 == inverse(quat(1, 2, 3, 4))");
}

#[test]
fn interpolation() {
    holds("lerp(quat(0, 0, 0, 1), k, 0.5) == quat(0, 0, 0.5, 0.5)");
    holds("nlerp(quat(0, 0, 0, 1), k, 0.5) == normalize(quat(0, 0, 0.5, 0.5))");
    holds(
        "slerp(quat(0, 0, 0, 1), quat_axis_angle([0, 0, 1], 1), 0.5) == quat_axis_angle([0, 0, 1], 0.5)",
    );
    holds(
        "slerp_short(quat(0, 0, 0, 1), -quat_axis_angle([0, 0, 1], 1), 0.5) == quat_axis_angle([0, 0, 1], 0.5)",
    );
    holds("angle_between(quat(0, 0, 0, 1), quat_axis_angle([1, 0, 0], 1)) == 0.5");
    holds(
        "squad_tangent(quat_axis_angle([1, 0, 0], 0), quat_axis_angle([1, 0, 0], 1), quat_axis_angle([1, 0, 0], 2)) == quat_axis_angle([1, 0, 0], 1)",
    );
    holds("squad(quat(0, 0, 0, 1), k, quat(0, 0, 0, 1), k, 0) == quat(0, 0, 0, 1)");
    // Keys π/2 apart on the sphere: sin θ = 1 at the ends, 2 tan(θ/2) = 2 halfway.
    holds("lerp_speed(quat(0, 0, 0, 1), quat(1, 0, 0, 0), 0) == 1");
    holds("lerp_speed(quat(0, 0, 0, 1), quat(1, 0, 0, 0), 0.5) == 2");
    holds(
        "lerp_speed(quat(0, 0, 0, 1), quat(1, 0, 0, 0), 0.25) == 1/norm(lerp(quat(0, 0, 0, 1), quat(1, 0, 0, 0), 0.25))^2",
    );
    holds("lerp_speed(quat(0, 0, 0, 1), quat(0, 0, 0, 1), 0.3) == 0");
}

#[test]
fn variables_come_from_the_environment() {
    let env = Env::new()
        .with("theta", Value::Scalar(0.5))
        .with("q", Value::Quat(glam::DQuat::IDENTITY));
    assert_eq!(evaluate("θ * 2", &env).unwrap(), Value::Scalar(1.0));
    assert_eq!(evaluate("q.w", &env).unwrap(), Value::Scalar(1.0));
    let e = evaluate("thta", &env).unwrap_err();
    assert_eq!(
        e.message.en(),
        "variable 'thta' is not defined here — did you mean theta?"
    );
    let e = evaluate("y + 1", &env).unwrap_err();
    assert_eq!(
        e.message.en(),
        "variable 'y' is not defined here (the variables here are q, theta)"
    );
    assert_eq!(
        evaluate("theta(1)", &env).unwrap_err().message.en(),
        "'theta' is a variable, not a function: missing `*`? write theta * (…)"
    );
}

#[test]
fn type_errors_say_what_was_expected() {
    assert_eq!(
        err("rot_z(identity(4))"),
        "rot_z expects an angle, got a mat4"
    );
    assert_eq!(
        err("inverse([1, 2, 3])"),
        "inverse expects a number, a mat3, a mat4 or a quat, got a vec3"
    );
    assert_eq!(
        err("rot_axis([0, 0, 0], point(1, 0, 0), 1)"),
        "rot_axis expects a point (vec3) as argument 2, got a vec4"
    );
    assert_eq!(
        err("rot_z(1, 2)"),
        "rot_z takes 1 argument, got 2 (rot_z(scalar))"
    );
    assert_eq!(
        err("roz(1)"),
        "unknown function 'roz' — did you mean rot_z?"
    );
    assert_eq!(
        err("rot_z(1) * [1, 0, 0]"),
        "a mat4 multiplies a vec4: write point(x, y, z) or vector(x, y, z)"
    );
    assert_eq!(
        err("[1, 2, 3] * [1, 2, 3]"),
        "cannot multiply two vectors: use dot(a, b) or cross(a, b)"
    );
    assert_eq!(
        err("identity(3) + identity(4)"),
        "cannot add a mat3 and a mat4"
    );
    assert_eq!(
        err("identity(3) == identity(4)"),
        "cannot compare a mat3 with a mat4"
    );
    assert_eq!(err("identity(3).x"), "a mat3 has no component .x");
    assert_eq!(
        err("[1, 2, 3] < 4"),
        "'<' compares two numbers, not a vec3 and a scalar"
    );
    assert_eq!(
        err("1 < 2 < 3"),
        "'<' cannot be chained; compare two sides only"
    );
    assert_eq!(err("[1, 2, 3].w"), "a vec3 has no component .w");
    assert_eq!(err("sin"), "'sin' is a function: write sin(…)");
}

#[test]
fn degenerate_operations_are_named_not_nan() {
    assert_eq!(err("1/0"), "division by zero");
    assert_eq!(
        err("sqrt(-1)"),
        "sqrt: sqrt of -1 is undefined (it needs a number ≥ 0)"
    );
    assert_eq!(
        err("asin(2)"),
        "asin: asin of 2 is undefined (it needs a number in [-1, 1])"
    );
    assert_eq!(err("9^9^9^9"), "'^' gives a result too large to represent");
    assert_eq!(
        err("(-8)^(1/3)"),
        "'^': a negative number to a fractional power is undefined"
    );
    assert_eq!(
        err("normalize([0, 0, 0])"),
        "normalize: the vector is a zero vector, so it has no direction"
    );
    assert_eq!(
        err("rodrigues([0, 0, 0], 1)"),
        "rodrigues: the rotation axis is a zero vector, so it has no direction"
    );
    assert_eq!(
        err("inverse(quat(0, 0, 0, 0))"),
        "inverse: the zero quaternion <0, 0, 0, 0> has no inverse"
    );
    assert_eq!(
        err("axis(quat(0, 0, 0, 1))"),
        "axis: the identity rotation has no axis (every axis works for angle 0)"
    );
    assert!(err("inverse(scale(1, 0, 1))").starts_with("inverse: the matrix is singular"));
    assert!(err("log(quat(0, 0, 0, 2))").starts_with("log: log needs a unit quaternion"));
    assert!(
        err("slerp(quat(0, 0, 0, 1), quat(0, 0, 0, -1), 0.5)")
            .starts_with("slerp: the keys are antipodal")
    );
    assert!(
        err("lerp_speed(quat(0, 0, 0, 1), quat(0, 0, 0, -1), 0.5)")
            .starts_with("lerp_speed: keys 1 and 2 are antipodal")
    );
    assert!(err("cot(0)").starts_with("cot: cot θ is undefined"));
    assert_eq!(
        err("identity(5)"),
        "identity: identity(n) needs n = 3 or 4, got 5"
    );
    assert_eq!(
        err("exp(1000)"),
        "exp gives a result too large to represent"
    );
}

/// Numbers at the ends of the f64 range in messages: short and readable, and an
/// invertible matrix with huge entries is inverted, not called singular.
#[test]
fn messages_about_extreme_numbers_are_short_and_right() {
    let shear = err("shear_xy(5e-324)");
    assert_eq!(
        shear,
        "shear_xy: H_xy(θ) is undefined at θ = 2.82e-322° (cot θ has a pole where sin θ = 0): the shear is infinite"
    );
    assert!(holds_near(
        "inverse(scale(1e200, 1e200, 1e200)) * point(1e200, 0, 0)",
        "point(1, 0, 0)"
    ));
    let singular = err("inverse([[1e200, 1e200, 0], [1e200, 1e200, 0], [0, 0, 1]])");
    assert_eq!(
        singular,
        "inverse: the matrix is singular (determinant 0), so it has no inverse"
    );
    assert_eq!(
        err("inverse([[1, 2, 0], [2, 4, 0], [0, 0, 1]])"),
        "inverse: the matrix is singular (determinant 0), so it has no inverse"
    );
}

fn holds_near(a: &str, b: &str) -> bool {
    val(&format!("{a} == {b}")) == Value::Bool(true)
}
