//! The math layer's errors in every language: a function of the table that fails says
//! why in the student's language. The English is the error's own `Display`.

use crate::math::MathError;
use crate::math::error::short;
use crate::text::expr as t;
use crate::text::{Msg, Said};

use super::say::say;

/// The nouns the math layer names its inputs by, and how the catalogue says them.
const NOUNS: &[(&str, Msg)] = &[
    (
        "the axis p1 − p0 (the two points are the same)",
        t::NOUN_AXIS_OF_TWO_POINTS,
    ),
    ("the rotation axis", t::NOUN_THE_ROTATION_AXIS),
    ("rotation axis", t::NOUN_ROTATION_AXIS),
    ("an entry of the matrix", t::NOUN_MATRIX_ENTRY),
    ("an entry of the inverse", t::NOUN_INVERSE_ENTRY),
    ("direction to normalise", t::NOUN_DIRECTION_TO_NORMALISE),
    ("inverse", t::NOUN_INVERSE),
    ("rotation matrix", t::NOUN_ROTATION_MATRIX),
    (
        "the interpolation parameter",
        t::NOUN_INTERPOLATION_PARAMETER,
    ),
    ("a key orientation", t::NOUN_KEY_ORIENTATION),
    ("orientation", t::NOUN_ORIENTATION),
    ("the vector", t::NOUN_THE_VECTOR),
    ("the axis direction", t::NOUN_AXIS_DIRECTION),
];

/// A noun of the math layer in every language (a formula-like one the same in all).
fn noun(what: &str) -> Said {
    NOUNS
        .iter()
        .find(|(en, _)| *en == what)
        .map_or_else(|| Said::same(what), |(_, m)| m.said())
}

impl From<MathError> for Said {
    fn from(e: MathError) -> Said {
        use MathError::*;
        match e {
            ZeroVector { what } => say(t::MATH_ZERO_VECTOR, &[], &[("what", &noun(what))]),
            ZeroQuaternion { what } => say(t::MATH_ZERO_QUATERNION, &[], &[("what", &noun(what))]),
            SingularMatrix { det } => {
                let det = if det.is_finite() {
                    t::MATH_DETERMINANT.with(&[("x", &short(det))])
                } else {
                    t::MATH_DETERMINANT_RELATIVE.said()
                };
                say(t::MATH_SINGULAR, &[], &[("det", &det)])
            }
            ZeroScale { axis } => t::MATH_ZERO_SCALE.with(&[("axis", &axis)]),
            IdentityHasNoAxis => t::MATH_IDENTITY_NO_AXIS.said(),
            NotUnit { norm } => t::MATH_NOT_UNIT.with(&[("norm", &short(norm))]),
            LogOfMinusOne => t::MATH_LOG_OF_MINUS_ONE.said(),
            NotRotation => t::MATH_NOT_ROTATION.said(),
            AntipodalKeys { dot } => t::MATH_ANTIPODAL_KEYS.with(&[("dot", &short(dot))]),
            TooFewKeys {
                method,
                needed,
                got,
            } => t::MATH_TOO_FEW_KEYS.with(&[
                ("method", &method),
                ("needed", &needed),
                ("got", &got),
            ]),
            AntipodalNeighbours { index, dot } => t::MATH_ANTIPODAL_NEIGHBOURS.with(&[
                ("index", &(index + 1)),
                ("next", &(index + 2)),
                ("dot", &short(dot)),
            ]),
            NotFinite { what } => say(t::MATH_NOT_FINITE, &[], &[("what", &noun(what))]),
            NoKeys => t::MATH_NO_KEYS.said(),
            ShearUndefined { theta } => {
                t::MATH_SHEAR_UNDEFINED.with(&[("deg", &short(theta.to_degrees()))])
            }
            Pole {
                function,
                theta,
                zero,
            } => t::MATH_POLE.with(&[
                ("function", &function),
                ("deg", &short(theta.to_degrees())),
                ("zero", &zero),
            ]),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::text::Lang;

    #[test]
    fn the_english_is_the_errors_own_and_the_korean_is_korean() {
        let all = [
            MathError::ZeroVector { what: "the vector" },
            MathError::ZeroVector { what: "v" },
            MathError::ZeroQuaternion { what: "inverse" },
            MathError::SingularMatrix { det: 0.0 },
            MathError::SingularMatrix { det: f64::NAN },
            MathError::ZeroScale { axis: 'y' },
            MathError::IdentityHasNoAxis,
            MathError::NotUnit { norm: 2.0 },
            MathError::LogOfMinusOne,
            MathError::NotRotation,
            MathError::AntipodalKeys { dot: -1.0 },
            MathError::TooFewKeys {
                method: "SQUAD",
                needed: 4,
                got: 2,
            },
            MathError::AntipodalNeighbours {
                index: 1,
                dot: -1.0,
            },
            MathError::NotFinite {
                what: "an entry of the matrix",
            },
            MathError::NoKeys,
            MathError::ShearUndefined { theta: 0.0 },
            MathError::Pole {
                function: "tan",
                theta: std::f64::consts::FRAC_PI_2,
                zero: "cos θ",
            },
        ];
        for e in all {
            let said = Said::from(e.clone());
            assert_eq!(said.en(), e.to_string());
            let ko = said.get(Lang::Ko);
            assert!(ko.chars().any(|c| ('가'..='힣').contains(&c)), "{ko}");
        }
        // Every noun the math layer names is in the catalogue.
        for (en, _) in NOUNS {
            assert_ne!(noun(en).get(Lang::Ko), *en);
        }
    }
}
