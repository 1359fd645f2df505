//! The function table: every name the expression language knows, each calling the core
//! math library. A new function is one entry here.

use glam::{DMat3, DMat4, DVec3, DVec4};

use super::args::{ANGLE, AXIS, Args, MAT3, MAT4, NUM, POINT3, POINT4, Param, QUAT, VEC3, VEC4};
use super::say::say;
use super::value::Value;
use crate::math::interp_path::{Method, Spline};
use crate::math::{MathError, affine, axis, interp, interp_sample, matrix, quat, rotation};
use crate::text::expr as t;
use crate::text::{Msg, Said};

type Call = fn(&Args) -> Result<Value, Said>;

/// One accepted list of parameter types and what it computes.
pub struct Overload {
    pub params: &'static [Param],
    pub call: Call,
}

/// A named function with its aliases, a one-line description in every language (a
/// description that is a formula reads the same in both), and its overloads
/// (the first whose parameter types match the arguments is called).
pub struct Function {
    pub name: &'static str,
    pub aliases: &'static [&'static str],
    pub doc: Msg,
    pub overloads: &'static [Overload],
}

impl Function {
    /// `rot_z(angle)` or `inverse(mat3) | inverse(mat4) | inverse(quat)`.
    pub fn signature(&self) -> String {
        self.overloads
            .iter()
            .map(|o| {
                let ps: Vec<&str> = o.params.iter().map(|p| p.ty.name()).collect();
                format!("{}({})", self.name, ps.join(", "))
            })
            .collect::<Vec<_>>()
            .join(" | ")
    }
}

macro_rules! func {
    ($name:literal, [$($alias:literal),*], $doc:literal / $ko:literal, $([$($p:expr),*] => $call:expr),+ $(,)?) => {
        Function {
            name: $name,
            aliases: &[$($alias),*],
            doc: Msg { en: $doc, ko: $ko },
            overloads: &[$(Overload { params: &[$($p),*], call: $call }),+],
        }
    };
}

fn s(v: f64) -> Result<Value, Said> {
    Ok(Value::Scalar(v))
}

fn domain(name: &str, x: f64, ok: bool, why: Msg) -> Result<f64, Said> {
    if ok {
        Ok(x)
    } else {
        Err(say(
            t::DOMAIN,
            &[("name", &name), ("x", &super::value::fmt_num(x))],
            &[("why", &why.said())],
        ))
    }
}

/// `asin`/`acos` accept rounding just outside [−1, 1] and clamp it.
fn unit_interval(name: &str, x: f64) -> Result<f64, Said> {
    domain(name, x, x.abs() <= 1.0 + 1e-12, t::NEEDS_UNIT_INTERVAL).map(|x| x.clamp(-1.0, 1.0))
}

fn identity(n: f64) -> Result<Value, Said> {
    match n {
        3.0 => Ok(Value::Mat3(DMat3::IDENTITY)),
        4.0 => Ok(Value::Mat4(DMat4::IDENTITY)),
        _ => Err(t::IDENTITY_SIZE.with(&[("n", &super::value::fmt_num(n))])),
    }
}

/// Row `i`, column `j` (1-based, as a textbook counts) of a matrix value.
fn entry(m: Value, i: f64, j: f64) -> Result<Value, Said> {
    let n = m.shape().0;
    let index = |k: f64, what: Msg| {
        if k.fract() == 0.0 && k >= 1.0 && k <= n as f64 {
            Ok(k as usize - 1)
        } else {
            Err(what.with(&[("n", &n), ("k", &super::value::fmt_num(k))]))
        }
    };
    let (r, c) = (index(i, t::ROW_INDEX)?, index(j, t::COLUMN_INDEX)?);
    Ok(Value::Scalar(m.components()[r * n + c]))
}

fn xyz(p: DVec4) -> DVec3 {
    p.truncate()
}

/// Every function, in the order `help` lists them.
pub static FUNCTIONS: &[Function] = &[
    // Numbers and angles.
    func!("sin", [], "sine of an angle (radians)" / "각의 사인(라디안)", [ANGLE] => |a| s(a.num(0)?.sin())),
    func!("cos", [], "cosine of an angle (radians)" / "각의 코사인(라디안)", [ANGLE] => |a| s(a.num(0)?.cos())),
    func!("tan", [], "tangent of an angle (radians); undefined where cos = 0" / "각의 탄젠트(라디안), cos = 0인 곳에서는 정의되지 않음", [ANGLE] => |a| s(affine::tan(a.num(0)?)?)),
    func!("cot", [], "cotangent cos/sin; undefined where sin = 0" / "코탄젠트 cos/sin, sin = 0인 곳에서는 정의되지 않음", [ANGLE] => |a| s(affine::cot(a.num(0)?)?)),
    func!("asin", ["arcsin"], "inverse sine, in [-π/2, π/2]" / "역사인, [-π/2, π/2] 범위", [NUM] => |a| s(unit_interval("asin", a.num(0)?)?.asin())),
    func!("acos", ["arccos"], "inverse cosine, in [0, π]" / "역코사인, [0, π] 범위", [NUM] => |a| s(unit_interval("acos", a.num(0)?)?.acos())),
    func!("atan", ["arctan"], "inverse tangent, in (-π/2, π/2)" / "역탄젠트, (-π/2, π/2) 범위", [NUM] => |a| s(a.num(0)?.atan())),
    func!("atan2", [], "atan2(y, x): the angle of the point (x, y)" / "atan2(y, x): 점 (x, y)의 각", [NUM, NUM] => |a| s(a.num(0)?.atan2(a.num(1)?))),
    func!("sqrt", [], "square root of a number ≥ 0" / "0 이상인 수의 제곱근", [NUM] => |a| {
        let x = a.num(0)?;
        s(domain("sqrt", x, x >= 0.0, t::NEEDS_NON_NEGATIVE)?.sqrt())
    }),
    func!("abs", [], "|x|: the absolute value of a number, the length of a vector or quaternion" / "|x|: 수의 절댓값, 벡터나 사원수의 길이",
        [NUM] => |a| s(a.num(0)?.abs()),
        [VEC3] => |a| s(a.v3(0)?.length()),
        [VEC4] => |a| s(a.v4(0)?.length()),
        [QUAT] => |a| s(quat::norm(a.q(0)?))),
    func!("deg", ["degrees"], "radians to degrees" / "라디안을 도로", [NUM] => |a| s(a.num(0)?.to_degrees())),
    func!("rad", ["radians"], "degrees to radians (30deg is the same as rad(30))" / "도를 라디안으로 (30deg는 rad(30)과 같음)", [NUM] => |a| s(a.num(0)?.to_radians())),
    // Vectors and matrices.
    func!("point", [], "the point [x, y, z, 1]" / "점 [x, y, z, 1]", [NUM, NUM, NUM] => |a| Ok(Value::Vec4(DVec4::new(a.num(0)?, a.num(1)?, a.num(2)?, 1.0)))),
    func!("vector", [], "the direction [x, y, z, 0]" / "방향 [x, y, z, 0]", [NUM, NUM, NUM] => |a| Ok(Value::Vec4(DVec4::new(a.num(0)?, a.num(1)?, a.num(2)?, 0.0)))),
    func!("vec3", [], "the vector [x, y, z]; vec3(v) drops w of a vec4" / "벡터 [x, y, z]; vec3(v)는 4차원 벡터의 w를 뗌", [NUM, NUM, NUM] => |a| Ok(Value::Vec3(DVec3::new(a.num(0)?, a.num(1)?, a.num(2)?))),
        [VEC4] => |a| Ok(Value::Vec3(xyz(a.v4(0)?)))),
    func!("dot", [], "dot product of two vectors or two quaternions" / "두 벡터 또는 두 사원수의 내적",
        [VEC3, VEC3] => |a| s(a.v3(0)?.dot(a.v3(1)?)),
        [VEC4, VEC4] => |a| s(a.v4(0)?.dot(a.v4(1)?)),
        [QUAT, QUAT] => |a| s(quat::dot(a.q(0)?, a.q(1)?))),
    func!("cross", [], "cross product a × b" / "벡터곱(외적) a × b", [VEC3, VEC3] => |a| Ok(Value::Vec3(a.v3(0)?.cross(a.v3(1)?)))),
    func!("norm", ["length", "magnitude"], "length of a vector, |q| of a quaternion" / "벡터의 길이, 사원수의 |q|",
        [VEC3] => |a| s(a.v3(0)?.length()),
        [VEC4] => |a| s(a.v4(0)?.length()),
        [QUAT] => |a| s(quat::norm(a.q(0)?))),
    func!("normalize", ["normalise", "unit"], "the same direction with length 1" / "방향이 같고 길이가 1인 벡터",
        [VEC3] => |a| Ok(Value::Vec3(axis::unit(a.v3(0)?, "the vector")?)),
        [VEC4] => |a| {
            let v = a.v4(0)?;
            let n = v.length();
            if n > crate::math::error::ZERO_LENGTH { Ok(Value::Vec4(v / n)) } else { Err(MathError::ZeroVector { what: "the vector" }.into()) }
        },
        [QUAT] => |a| Ok(Value::Quat(quat::normalize(a.q(0)?)?))),
    func!("transpose", [], "the transpose Mᵀ" / "전치 행렬 Mᵀ",
        [MAT3] => |a| Ok(Value::Mat3(a.m3(0)?.transpose())),
        [MAT4] => |a| Ok(Value::Mat4(a.m4(0)?.transpose()))),
    func!("inverse", ["inv"], "M⁻¹ of a matrix, q⁻¹ = q*/|q|² of a quaternion, 1/x of a number" / "행렬의 역행렬 M⁻¹, 사원수의 역원 q⁻¹ = q*/|q|², 수의 역수 1/x",
        [NUM] => |a| {
            let x = a.num(0)?;
            if x == 0.0 { Err(t::ZERO_HAS_NO_INVERSE.said()) } else { s(1.0 / x) }
        },
        [MAT3] => |a| Ok(Value::Mat3(matrix::inverse3(a.m3(0)?)?)),
        [MAT4] => |a| Ok(Value::Mat4(matrix::inverse4(a.m4(0)?)?)),
        [QUAT] => |a| Ok(Value::Quat(quat::inverse(a.q(0)?)?))),
    func!("det", ["determinant"], "the determinant" / "행렬식",
        [MAT3] => |a| s(a.m3(0)?.determinant()),
        [MAT4] => |a| s(a.m4(0)?.determinant())),
    func!("identity", ["I"], "identity(3) or identity(4)" / "identity(3) 또는 identity(4)", [NUM] => |a| identity(a.num(0)?)),
    func!("entry", [], "entry(M, i, j): the entry in row i, column j, counted from 1" / "entry(M, i, j): i행 j열의 성분(1부터 셈)",
        [MAT3, NUM, NUM] => |a| entry(Value::Mat3(a.m3(0)?), a.num(1)?, a.num(2)?),
        [MAT4, NUM, NUM] => |a| entry(Value::Mat4(a.m4(0)?), a.num(1)?, a.num(2)?)),
    func!("mat3", ["linear"], "the upper-left 3x3 block of a 4x4 matrix" / "4x4 행렬의 왼쪽 위 3x3 블록", [MAT4] => |a| Ok(Value::Mat3(rotation::linear(a.m4(0)?)))),
    func!("mat4", ["homogeneous"], "a 3x3 matrix as a 4x4 homogeneous matrix" / "3x3 행렬을 4x4 동차 행렬로", [MAT3] => |a| Ok(Value::Mat4(rotation::homogeneous(a.m3(0)?)))),
    // Transformations (4x4 homogeneous).
    func!("translate", ["T", "translation"], "T(d): translation by (dx, dy, dz)" / "T(d): (dx, dy, dz)만큼 이동 변환",
        [NUM, NUM, NUM] => |a| Ok(Value::Mat4(affine::translation(DVec3::new(a.num(0)?, a.num(1)?, a.num(2)?)))),
        [VEC3] => |a| Ok(Value::Mat4(affine::translation(a.v3(0)?)))),
    func!("scale", ["S"], "S(s): scale by (sx, sy, sz), or by one factor" / "S(s): (sx, sy, sz) 또는 한 계수로 크기 변환",
        [NUM, NUM, NUM] => |a| Ok(Value::Mat4(affine::scale(DVec3::new(a.num(0)?, a.num(1)?, a.num(2)?)))),
        [VEC3] => |a| Ok(Value::Mat4(affine::scale(a.v3(0)?))),
        [NUM] => |a| Ok(Value::Mat4(affine::scale(DVec3::splat(a.num(0)?))))),
    func!("shear_xy", ["H_xy", "Hxy"], "H_xy(θ): x' = x + y·cot θ" / "H_xy(θ): x' = x + y·cot θ", [ANGLE] => |a| Ok(Value::Mat4(affine::shear_xy(a.num(0)?)?))),
    func!("shear", [], "shear(xy, xz, yx, yz, zx, zy): x' = x + xy·y + xz·z, …" / "shear(xy, xz, yx, yz, zx, zy): x' = x + xy·y + xz·z, …", [NUM, NUM, NUM, NUM, NUM, NUM] => |a| {
        Ok(Value::Mat4(affine::shear(affine::Shear { xy: a.num(0)?, xz: a.num(1)?, yx: a.num(2)?, yz: a.num(3)?, zx: a.num(4)?, zy: a.num(5)? })))
    }),
    func!("rot_x", ["Rx", "R_x"], "Rx(θ): rotation about the x axis" / "Rx(θ): x축 회전", [ANGLE] => |a| Ok(Value::Mat4(rotation::rot_x(a.num(0)?)))),
    func!("rot_y", ["Ry", "R_y"], "Ry(θ): rotation about the y axis" / "Ry(θ): y축 회전", [ANGLE] => |a| Ok(Value::Mat4(rotation::rot_y(a.num(0)?)))),
    func!("rot_z", ["Rz", "R_z"], "Rz(θ): rotation about the z axis" / "Rz(θ): z축 회전", [ANGLE] => |a| Ok(Value::Mat4(rotation::rot_z(a.num(0)?)))),
    func!("euler", [], "euler(θx, θy, θz) = Rz(θz) Ry(θy) Rx(θx)" / "euler(θx, θy, θz) = Rz(θz) Ry(θy) Rx(θx)",
        [ANGLE, ANGLE, ANGLE] => |a| Ok(Value::Mat4(rotation::euler(DVec3::new(a.num(0)?, a.num(1)?, a.num(2)?)))),
        [VEC3] => |a| Ok(Value::Mat4(rotation::euler(a.v3(0)?)))),
    func!("to_euler", [], "Euler angles [θx, θy, θz] of a rotation matrix (θx = 0 at gimbal lock)" / "회전 행렬의 오일러 각 [θx, θy, θz] (짐벌 락에서는 θx = 0)",
        [MAT3] => |a| Ok(Value::Vec3(rotation::to_euler(a.m3(0)?))),
        [MAT4] => |a| Ok(Value::Vec3(rotation::to_euler(rotation::linear(a.m4(0)?))))),
    func!("about", ["pivot"], "about(p, M) = T(p) M T(−p): M about the pivot p" / "about(p, M) = T(p) M T(−p): 고정점 p를 중심으로 한 M",
        [POINT3, MAT4] => |a| Ok(Value::Mat4(affine::about_pivot(a.v3(0)?, a.m4(1)?))),
        [POINT4, MAT4] => |a| Ok(Value::Mat4(affine::about_pivot(xyz(a.v4(0)?), a.m4(1)?)))),
    func!("align", [], "Ry(θy) Rx(θx): the rotation taking a direction to +z" / "Ry(θy) Rx(θx): 방향을 +z로 보내는 회전", [AXIS] => |a| Ok(Value::Mat4(axis::align(a.v3(0)?)?))),
    func!("align_theta_x", [], "θx of the alignment: turns the direction into the xz-plane" / "정렬의 θx: 방향을 xz 평면으로 돌림", [AXIS] => |a| s(axis::alignment_angles(a.v3(0)?)?.0)),
    func!("align_theta_y", [], "θy of the alignment: then turns it onto +z" / "정렬의 θy: 이어서 방향을 +z로 돌림", [AXIS] => |a| s(axis::alignment_angles(a.v3(0)?)?.1)),
    func!("rot_axis", [], "rot_axis(p0, p1, θ): rotation about the line p0→p1, by alignment" / "rot_axis(p0, p1, θ): 직선 p0→p1을 축으로 한 회전(정렬 이용)", [POINT3, POINT3, ANGLE] => |a| {
        Ok(Value::Mat4(axis::rot_axis(a.v3(0)?, a.v3(1)?, a.num(2)?)?))
    }),
    func!("rodrigues", [], "rodrigues(a, θ) = I cos θ + sym(a)(1 − cos θ) + skew(a) sin θ (3x3)" / "rodrigues(a, θ) = I cos θ + sym(a)(1 − cos θ) + skew(a) sin θ (3x3)", [AXIS, ANGLE] => |a| {
        Ok(Value::Mat3(axis::rodrigues(a.v3(0)?, a.num(1)?)?))
    }),
    func!("sym", ["Sym", "symmetric"], "sym(a) = a aᵀ" / "sym(a) = a aᵀ", [VEC3] => |a| Ok(Value::Mat3(axis::sym(a.v3(0)?)))),
    func!("skew", ["Skew"], "skew(a): skew(a) x = a × x" / "skew(a): skew(a) x = a × x", [VEC3] => |a| Ok(Value::Mat3(axis::skew(a.v3(0)?)))),
    // Quaternions.
    func!("quat", [], "quat(x, y, z, w) = <x, y, z, w>; quat(v, s) = <v, s>" / "quat(x, y, z, w) = <x, y, z, w>; quat(v, s) = <v, s>",
        [NUM, NUM, NUM, NUM] => |a| Ok(Value::Quat(quat::quat(a.num(0)?, a.num(1)?, a.num(2)?, a.num(3)?))),
        [VEC3, NUM] => |a| { let v = a.v3(0)?; Ok(Value::Quat(quat::quat(v.x, v.y, v.z, a.num(1)?))) }),
    func!("quat_axis_angle", ["quat_axis"], "<a sin(θ/2), cos(θ/2)>" / "<a sin(θ/2), cos(θ/2)>", [AXIS, ANGLE] => |a| Ok(Value::Quat(quat::from_axis_angle(a.v3(0)?, a.num(1)?)?))),
    func!("q_x", [], "q_x(θ) = quat_axis_angle([1, 0, 0], θ): the turn by θ about x, as the lessons write it" / "q_x(θ) = quat_axis_angle([1, 0, 0], θ): x축을 중심으로 θ만큼 도는 회전(단원의 표기)", [ANGLE] => |a| Ok(Value::Quat(quat::from_axis_angle(DVec3::X, a.num(0)?)?))),
    func!("q_y", [], "q_y(θ) = quat_axis_angle([0, 1, 0], θ): the turn by θ about y" / "q_y(θ) = quat_axis_angle([0, 1, 0], θ): y축을 중심으로 θ만큼 도는 회전", [ANGLE] => |a| Ok(Value::Quat(quat::from_axis_angle(DVec3::Y, a.num(0)?)?))),
    func!("q_z", [], "q_z(θ) = quat_axis_angle([0, 0, 1], θ): the turn by θ about z" / "q_z(θ) = quat_axis_angle([0, 0, 1], θ): z축을 중심으로 θ만큼 도는 회전", [ANGLE] => |a| Ok(Value::Quat(quat::from_axis_angle(DVec3::Z, a.num(0)?)?))),
    func!("quat_euler", [], "the quaternion of euler(θx, θy, θz) = qz qy qx" / "euler(θx, θy, θz)의 사원수 = qz qy qx",
        [ANGLE, ANGLE, ANGLE] => |a| Ok(Value::Quat(quat::from_euler(DVec3::new(a.num(0)?, a.num(1)?, a.num(2)?)))),
        [VEC3] => |a| Ok(Value::Quat(quat::from_euler(a.v3(0)?)))),
    func!("to_matrix", ["to_mat3"], "the 3x3 rotation matrix of q (any non-zero q)" / "q의 3x3 회전 행렬(0이 아닌 모든 q)", [QUAT] => |a| Ok(Value::Mat3(quat::to_mat3(a.q(0)?)?))),
    func!("to_matrix4", ["to_mat4"], "the 4x4 rotation matrix of q" / "q의 4x4 회전 행렬", [QUAT] => |a| Ok(Value::Mat4(rotation::homogeneous(quat::to_mat3(a.q(0)?)?)))),
    func!("to_matrix_general", [], "the lecture's general form (= |q|² R; diagonal x²−y²−z²+w², …)" / "강의의 일반형(= |q|² R; 대각 성분 x²−y²−z²+w², …)", [QUAT] => |a| Ok(Value::Mat3(quat::to_mat3_homogeneous(a.q(0)?)))),
    func!("to_matrix_unit", [], "the unit-quaternion reduction (diagonal 1 − 2y² − 2z², …)" / "단위 사원수로 줄인 형태(대각 성분 1 − 2y² − 2z², …)", [QUAT] => |a| Ok(Value::Mat3(quat::to_mat3_reduced(a.q(0)?)))),
    func!("quat_from_matrix", ["from_matrix"], "the unit quaternion (w ≥ 0) of a rotation matrix" / "회전 행렬의 단위 사원수(w ≥ 0)",
        [MAT3] => |a| Ok(Value::Quat(quat::from_mat3(a.m3(0)?)?)),
        [MAT4] => |a| Ok(Value::Quat(quat::from_mat3(rotation::linear(a.m4(0)?))?))),
    func!("axis", [], "the unit rotation axis v/|v| of q (none for the identity)" / "q의 단위 회전축 v/|v| (항등 회전에는 없음)", [QUAT] => |a| Ok(Value::Vec3(quat::to_axis_angle(a.q(0)?)?.0))),
    func!("angle", [], "the rotation angle 2·atan2(|v|, w) of q, in [0, 2π]" / "q의 회전각 2·atan2(|v|, w), [0, 2π] 범위", [QUAT] => |a| s(quat::angle(a.q(0)?))),
    func!("conj", ["conjugate"], "q* = <−v, s>" / "q* = <−v, s>", [QUAT] => |a| Ok(Value::Quat(quat::conj(a.q(0)?)))),
    func!("exp", [], "exp(<a θ, 0>) = <a sin θ, cos θ>" / "exp(<a θ, 0>) = <a sin θ, cos θ>", [QUAT] => |a| Ok(Value::Quat(quat::exp(a.q(0)?))),
        [NUM] => |a| s(a.num(0)?.exp())),
    func!("log", ["ln"], "log(<a sin θ, cos θ>) = <a θ, 0> (unit q only)" / "log(<a sin θ, cos θ>) = <a θ, 0> (단위 사원수만)", [QUAT] => |a| Ok(Value::Quat(quat::log(a.q(0)?)?)),
        [NUM] => |a| { let x = a.num(0)?; s(domain("log", x, x > 0.0, t::NEEDS_POSITIVE)?.ln()) }),
    func!("rotate", [], "rotate(q, v): the vector part of q <v, 0> q⁻¹" / "rotate(q, v): q <v, 0> q⁻¹의 벡터부", [QUAT, VEC3] => |a| Ok(Value::Vec3(quat::rotate(a.q(0)?, a.v3(1)?)?))),
    // Interpolation.
    func!("lerp", [], "(1 − t) q1 + t q2, not normalised" / "(1 − t) q1 + t q2, 정규화하지 않음", [QUAT, QUAT, NUM] => |a| Ok(Value::Quat(interp::lerp(a.q(0)?, a.q(1)?, a.num(2)?)))),
    func!("nlerp", [], "lerp, then normalised" / "선형 보간 후 정규화", [QUAT, QUAT, NUM] => |a| Ok(Value::Quat(interp::nlerp(a.q(0)?, a.q(1)?, a.num(2)?)?))),
    func!("slerp", [], "sin((1−t)θ)/sin θ q1 + sin(tθ)/sin θ q2, θ = acos(q1·q2); no flip" / "sin((1−t)θ)/sin θ q1 + sin(tθ)/sin θ q2, θ = acos(q1·q2); 부호를 뒤집지 않음", [QUAT, QUAT, NUM] => |a| Ok(Value::Quat(interp::slerp(a.q(0)?, a.q(1)?, a.num(2)?)?))),
    func!("slerp_short", [], "slerp along the shorter arc (q2 negated when q1·q2 < 0)" / "더 짧은 호를 따라가는 구면 선형 보간 (q1·q2 < 0이면 q2의 부호를 바꿈)", [QUAT, QUAT, NUM] => |a| Ok(Value::Quat(interp::slerp_short(a.q(0)?, a.q(1)?, a.num(2)?)?))),
    func!("squad", [], "squad(q1, q2, a1, a2, t) = slerp(slerp(q1,q2,t), slerp(a1,a2,t), 2t(1−t))" / "squad(q1, q2, a1, a2, t) = slerp(slerp(q1,q2,t), slerp(a1,a2,t), 2t(1−t))", [QUAT, QUAT, QUAT, QUAT, NUM] => |a| {
        Ok(Value::Quat(interp::squad(a.q(0)?, a.q(1)?, a.q(2)?, a.q(3)?, a.num(4)?)?))
    }),
    func!("squad_tangent", [], "q exp(−(log(q⁻¹ q_next) + log(q⁻¹ q_prev))/4)" / "q exp(−(log(q⁻¹ q_next) + log(q⁻¹ q_prev))/4)", [QUAT, QUAT, QUAT] => |a| {
        Ok(Value::Quat(interp::squad_tangent(a.q(0)?, a.q(1)?, a.q(2)?)?))
    }),
    func!("squad_tangent_printed", [], "the lecture's printed tangent q exp((−log(q⁻¹ q_prev) + log(q⁻¹ q_next))/4) (erratum E6)" / "강의에 인쇄된 접선 q exp((−log(q⁻¹ q_prev) + log(q⁻¹ q_next))/4) (정오표 E6)", [QUAT, QUAT, QUAT] => |a| {
        Ok(Value::Quat(interp::squad_tangent_printed(a.q(0)?, a.q(1)?, a.q(2)?)?))
    }),
    func!("squad_velocity", [], "q(t)⁻¹ q'(t) of squad(q1, q2, a1, a2, t): its velocity seen from the orientation" / "squad(q1, q2, a1, a2, t)의 q(t)⁻¹ q'(t): 자세에서 본 속도", [QUAT, QUAT, QUAT, QUAT, NUM] => |a| {
        Ok(Value::Quat(interp_sample::squad_velocity(a.q(0)?, a.q(1)?, a.q(2)?, a.q(3)?, a.num(4)?)?))
    }),
    func!("lerp_speed", [], "dθ/dt of LERP's orientation lerp/|lerp| at t ∈ [0, 1] (keys as given): sin θ / |lerp|²" / "t ∈ [0, 1]에서 LERP 자세 lerp/|lerp|의 dθ/dt (키는 주어진 그대로): sin θ / |lerp|²", [QUAT, QUAT, NUM] => |a| {
        let spline = Spline::new(&[a.q(0)?, a.q(1)?], Method::Lerp, false)?;
        s(interp_sample::angular_speed(&spline, a.num(2)?)?)
    }),
    func!("angle_between", [], "the angle θ = acos(q1·q2) between unit quaternions" / "단위 사원수 사이의 각 θ = acos(q1·q2)", [QUAT, QUAT] => |a| s(interp::angle_between(a.q(0)?, a.q(1)?))),
];

/// The function called `name` (or one of its aliases).
pub fn lookup(name: &str) -> Option<&'static Function> {
    FUNCTIONS
        .iter()
        .find(|f| f.name == name || f.aliases.contains(&name))
}

/// Every name and alias, for suggestions.
pub fn all_names() -> impl Iterator<Item = &'static str> {
    FUNCTIONS
        .iter()
        .flat_map(|f| std::iter::once(f.name).chain(f.aliases.iter().copied()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::text::Lang;

    #[test]
    fn every_description_is_korean_or_a_formula() {
        for name in all_names() {
            let Some(f) = lookup(name) else { continue };
            let (en, ko) = (f.doc.get(Lang::En), f.doc.get(Lang::Ko));
            let hangul = ko.chars().any(|c| ('가'..='힣').contains(&c));
            // A description with English prose (a word of four letters or more that is
            // not a name it quotes) has a Korean one.
            let prose = en
                .split(|c: char| !c.is_ascii_alphabetic())
                .any(|w| w.len() >= 4 && !ko.contains(w));
            assert!(hangul || !prose, "{name}: {ko:?}");
        }
    }
}
