//! Notes on an expression that evaluates but may not mean what was typed: an angle given
//! as a bare whole number such as `rot_z(90)` is read in radians (90 rad, not 90°).

use super::args::ANGLE;
use super::ast::{Expr, ExprKind};
use super::functions::lookup;
use crate::text::Said;

/// The smallest bare whole number taken for degrees typed without `deg`: below it (0 to 6)
/// radians are plausible (`rot_z(1)`), at 7 and above a whole number of radians is rare
/// and a number of degrees common (`rot_z(90)`, `rot_x(45)`).
pub const LIKELY_DEGREES: f64 = 7.0;

/// One note per angle argument written as a bare whole number ≥ [`LIKELY_DEGREES`] (or its
/// negative), e.g. "90 is read as radians; did you mean 90deg?". An argument is an angle
/// when every overload of the function with that many arguments takes an angle there.
pub fn radian_notes(e: &Expr) -> Vec<Said> {
    let mut notes = Vec::new();
    e.walk(&mut |node| {
        let ExprKind::Call { name, args, .. } = &node.kind else {
            return;
        };
        let Some(f) = lookup(name) else { return };
        for (i, arg) in args.iter().enumerate() {
            let mut overloads = f
                .overloads
                .iter()
                .filter(|o| o.params.len() == args.len())
                .peekable();
            let is_angle =
                overloads.peek().is_some() && overloads.all(|o| o.params[i].what == ANGLE.what);
            if let (true, Some(text)) = (is_angle, bare_whole(arg)) {
                notes.push(crate::text::expr::READ_AS_RADIANS.with(&[("text", &text)]));
            }
        }
    });
    notes
}

/// The text of a whole number typed without a unit (`90`, `-45`), when it is at least
/// [`LIKELY_DEGREES`] in size.
fn bare_whole(e: &Expr) -> Option<String> {
    match &e.kind {
        ExprKind::Number {
            text,
            value,
            degrees: false,
        } if text.bytes().all(|b| b.is_ascii_digit()) && *value >= LIKELY_DEGREES => {
            Some(text.clone())
        }
        ExprKind::Neg(inner) => bare_whole(inner).map(|t| format!("-{t}")),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::parse;

    fn notes(s: &str) -> Vec<String> {
        radian_notes(&parse(s).unwrap())
            .iter()
            .map(|n| n.en().to_string())
            .collect()
    }

    #[test]
    fn whole_degrees_without_a_unit_are_noted() {
        assert_eq!(
            notes("rot_z(90) * point(1, 0, 0)"),
            ["90 is read as radians; did you mean 90deg?"]
        );
        assert_eq!(
            notes("rot_x(-45)"),
            ["-45 is read as radians; did you mean -45deg?"]
        );
        assert_eq!(notes("quat_axis_angle([0, 0, 1], 30)").len(), 1);
        let ko = radian_notes(&parse("rot_z(90)").unwrap());
        assert_eq!(
            ko[0].get(crate::text::Lang::Ko),
            "90은 라디안으로 읽습니다. 90deg를 뜻했습니까?"
        );
        // Radians, degrees, small or fractional numbers, and non-angle arguments: no note.
        for quiet in [
            "rot_z(1)",
            "rot_z(90deg)",
            "rot_z(pi/2)",
            "rot_z(6)",
            "rot_z(7.5)",
            "sqrt(90)",
            "scale(10, 10, 10)",
        ] {
            assert!(notes(quiet).is_empty(), "{quiet}");
        }
    }
}
