//! Filling a catalogue message whose values are themselves sentences in every language
//! (a type's name, a token's description): each language takes its own text of them.

use std::fmt::Display;

use crate::text::{Lang, Msg, Plural, Said};

/// `msg` in each language, with `args` as they are and each of `said` in that language.
pub fn say(msg: Msg, args: &[(&str, &dyn Display)], said: &[(&str, &Said)]) -> Said {
    Said::from_fn(|lang| msg.fill(lang, &all(lang, args, said).as_args()))
}

/// [`say`] for a count: the form of `plural` for `n`.
pub fn say_n(
    plural: Plural,
    n: usize,
    args: &[(&str, &dyn Display)],
    said: &[(&str, &Said)],
) -> Said {
    Said::from_fn(|lang| plural.fill(lang, n, &all(lang, args, said).as_args()))
}

/// The arguments of one language, owned so that they can be lent as `&dyn Display`.
struct Filled<'a> {
    plain: Vec<(&'a str, &'a dyn Display)>,
    texts: Vec<(&'a str, &'a str)>,
}

impl<'a> Filled<'a> {
    fn as_args(&self) -> Vec<(&'a str, &dyn Display)> {
        let mut out = self.plain.clone();
        out.extend(self.texts.iter().map(|(n, t)| (*n, t as &dyn Display)));
        out
    }
}

fn all<'a>(
    lang: Lang,
    args: &[(&'a str, &'a dyn Display)],
    said: &[(&'a str, &'a Said)],
) -> Filled<'a> {
    Filled {
        plain: args.to_vec(),
        texts: said.iter().map(|(n, s)| (*n, s.get(lang))).collect(),
    }
}

/// `items` joined with ", " and the last two with [`crate::text::expr::OR`] (`a, b or c`).
pub fn or_list(items: &[Said]) -> Said {
    match items.split_last() {
        None => Said::default(),
        Some((last, [])) => last.clone(),
        Some((last, init)) => {
            let head = init
                .iter()
                .fold(Said::default(), |acc, s| acc.then(", ", s));
            say(crate::text::expr::OR, &[], &[("a", &head), ("b", last)])
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::text::expr::{TYPE_QUAT, TYPE_VEC3, UNEXPECTED};

    #[test]
    fn each_language_takes_its_own_text_of_a_value() {
        let what = TYPE_QUAT.said();
        let s = say(UNEXPECTED, &[], &[("what", &what)]);
        assert_eq!(s.en(), "unexpected a quat");
        assert_eq!(s.get(Lang::Ko), "예상하지 못한 사원수");
        let l = or_list(&[Said::same("1"), Said::same("2"), TYPE_VEC3.said()]);
        assert_eq!(l.en(), "1, 2 or a vec3");
        assert_eq!(l.get(Lang::Ko), "1, 2 또는 3차원 벡터");
        assert_eq!(or_list(&[Said::same("x")]).get(Lang::Ko), "x");
    }
}
