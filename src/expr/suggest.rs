//! "Did you mean …?" for misspelt names.

/// A name without case and underscores: the commonest slips (`rotz`, `Rot_Z`).
fn plain(s: &str) -> String {
    s.to_lowercase().replace('_', "")
}

/// The closest of `fitting` (the names that would take the arguments given) to `name`,
/// with a looser bound than [`closest`]: knowing the arguments fit is evidence too, so
/// `rotate_z(θ)` finds `rot_z` and `cros(a, b)` of two vectors finds `cross`, not `cos`.
pub fn closest_fitting<'a>(name: &str, fitting: impl Iterator<Item = &'a str>) -> Option<&'a str> {
    let name = plain(name);
    let bound = (name.chars().count() / 2).max(2);
    fitting
        .map(|c| (strsim::damerau_levenshtein(&name, &plain(c)), c))
        .filter(|(d, _)| *d <= bound)
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| c)
}

/// `name` read as several `known` names written together (`xz` → `x`, `z`), if it can be:
/// implicit products never split a name, so the message can say where the `*` go.
pub fn split_names<'a>(name: &str, known: &[&'a str]) -> Option<Vec<&'a str>> {
    // Longest parts first, so `thetax` is `theta`, `x` rather than `t`, `h`, … .
    let mut known: Vec<&str> = known.iter().copied().filter(|k| !k.is_empty()).collect();
    known.sort_by_key(|k| std::cmp::Reverse(k.len()));
    fn go<'a>(rest: &str, known: &[&'a str], out: &mut Vec<&'a str>) -> bool {
        if rest.is_empty() {
            return true;
        }
        for k in known {
            if let Some(tail) = rest.strip_prefix(*k) {
                out.push(k);
                if go(tail, known, out) {
                    return true;
                }
                out.pop();
            }
        }
        false
    }
    let mut out = Vec::new();
    (go(name, &known, &mut out) && out.len() >= 2).then_some(out)
}

/// The closest of `candidates` to `name`, when it is close enough to be a likely typo.
pub fn closest<'a>(name: &str, candidates: impl Iterator<Item = &'a str>) -> Option<&'a str> {
    let name = plain(name);
    candidates
        .map(|c| (strsim::damerau_levenshtein(&name, &plain(c)), c))
        .filter(|(d, c)| {
            // One letter off a one- or two-letter name is no evidence of a typo.
            let len = plain(c).chars().count();
            *d <= if len < 3 { 0 } else { (len / 3).max(1) }
        })
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fitting_names_and_splits() {
        assert_eq!(
            closest_fitting("cros", ["cross", "dot"].into_iter()),
            Some("cross")
        );
        assert_eq!(
            closest_fitting("rotate_z", ["rot_x", "rot_z", "sin"].into_iter()),
            Some("rot_z")
        );
        assert_eq!(closest_fitting("banana", ["rot_z"].into_iter()), None);
        assert_eq!(split_names("xz", &["x", "z"]), Some(vec!["x", "z"]));
        assert_eq!(
            split_names("thetax", &["t", "x", "theta"]),
            Some(vec!["theta", "x"])
        );
        assert_eq!(split_names("x", &["x"]), None);
        assert_eq!(split_names("xq", &["x"]), None);
    }

    #[test]
    fn suggests_near_names_only() {
        let names = ["rot_z", "rot_x", "rodrigues", "slerp"];
        assert_eq!(closest("roz", names.iter().copied()), Some("rot_z"));
        assert_eq!(closest("rot_zz", names.iter().copied()), Some("rot_z"));
        assert_eq!(
            closest("rodrigez", names.iter().copied()),
            Some("rodrigues")
        );
        assert_eq!(closest("banana", names.iter().copied()), None);
        assert_eq!(closest("y", ["q", "x"].into_iter()), None);
        assert_eq!(closest("Theta", ["theta"].into_iter()), Some("theta"));
    }
}
