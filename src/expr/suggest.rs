//! "Did you mean …?" for misspelt names.

/// The closest of `candidates` to `name`, when it is close enough to be a likely typo.
pub fn closest<'a>(name: &str, candidates: impl Iterator<Item = &'a str>) -> Option<&'a str> {
    // Underscores and case are the commonest slips (`rotz`, `Rot_Z`): compare without them.
    let plain = |s: &str| s.to_lowercase().replace('_', "");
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
