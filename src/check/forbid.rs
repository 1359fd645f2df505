//! Functions an exercise does not take in its answer: the ones it asks the student to
//! build (STACK's "forbidden words"). A name is matched after resolution, so an alias
//! (`H_xy` for `shear_xy`) and the notation that stands for a function (`M⁻¹` and `M^-1`
//! for `inverse`, `Mᵀ` for `transpose`, `√x` for `sqrt`, `|v|` for `abs`) count as it.

use crate::expr::functions::lookup;
use crate::expr::{BinOp, Expr, ExprKind};
use crate::text::Said;

/// The canonical name of a function of the table, for one named by an alias or itself.
pub fn canonical(name: &str) -> Option<&'static str> {
    lookup(name).map(|f| f.name)
}

/// The forbidden functions `e` uses, by canonical name, each once, in order of appearance.
/// `forbidden` holds canonical names.
pub fn forbidden_uses(e: &Expr, forbidden: &[String]) -> Vec<&'static str> {
    let mut found: Vec<&'static str> = Vec::new();
    e.walk(&mut |node| {
        let used = match &node.kind {
            ExprKind::Call { name, .. } => canonical(name),
            // `x^-1` is the inverse too.
            ExprKind::Binary(BinOp::Pow, _, exponent) if is_minus_one(exponent) => {
                canonical("inverse")
            }
            _ => None,
        };
        if let Some(name) = used
            && forbidden.iter().any(|f| f == name)
            && !found.contains(&name)
        {
            found.push(name);
        }
    });
    found
}

fn is_minus_one(e: &Expr) -> bool {
    match &e.kind {
        ExprKind::Neg(inner) => {
            matches!(inner.kind, ExprKind::Number { value, degrees: false, .. } if value == 1.0)
        }
        ExprKind::Number { value, .. } => *value == -1.0,
        _ => false,
    }
}

/// Why an answer that uses `names` is not graded, naming what each computes so that the
/// student knows what to write out instead.
pub fn not_graded(names: &[&str]) -> Said {
    let each = Said::from_fn(|lang| {
        names
            .iter()
            .map(|n| match lookup(n) {
                Some(f) => format!("{n} ({})", f.doc.get(lang)),
                None => (*n).to_string(),
            })
            .collect::<Vec<_>>()
            .join(", ")
    });
    crate::expr::say::say(crate::text::check::NOT_GRADED, &[], &[("names", &each)])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::parse;

    fn uses(s: &str, forbidden: &[&str]) -> Vec<&'static str> {
        let f: Vec<String> = forbidden.iter().map(|s| s.to_string()).collect();
        forbidden_uses(&parse(s).unwrap(), &f)
    }

    #[test]
    fn names_aliases_and_notation_count_as_the_function() {
        assert_eq!(uses("shear_xy(60deg)", &["shear_xy"]), ["shear_xy"]);
        assert_eq!(uses("H_xy(60deg) * Hxy(1)", &["shear_xy"]), ["shear_xy"]);
        for inverse in ["inverse(M)", "inv(M)", "M⁻¹", "M^-1", "M^(-1)"] {
            assert_eq!(uses(inverse, &["inverse"]), ["inverse"], "{inverse}");
        }
        assert_eq!(uses("Mᵀ * M^T", &["transpose"]), ["transpose"]);
        assert_eq!(uses("√2 + |v|", &["sqrt", "abs"]), ["sqrt", "abs"]);
        // Other functions and other powers are fine.
        assert!(uses("rot_z(theta) * M^2 * M^-2", &["inverse", "shear_xy"]).is_empty());
        assert!(uses("[[1, cot(theta)], [0, 1]]", &["shear_xy"]).is_empty());
    }

    #[test]
    fn the_message_says_what_to_write_out() {
        let said = not_graded(&["shear_xy"]);
        let m = said.en();
        assert!(m.starts_with("Not graded"), "{m}");
        let ko = said.get(crate::text::Lang::Ko);
        assert!(
            ko.starts_with("채점하지 않음") && ko.contains("shear_xy"),
            "{ko}"
        );
        assert!(m.contains("shear_xy (H_xy(θ): x' = x + y·cot θ)"), "{m}");
        let inverse = not_graded(&["inverse"]);
        let ko = inverse.get(crate::text::Lang::Ko);
        assert!(ko.contains("inverse (행렬의 역행렬 M⁻¹"), "{ko}");
    }
}
