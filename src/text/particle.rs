//! Korean particles after a value: a Korean text writes the pair (`{path}은(는)`,
//! `{bar}이(가)`, `{near}을(를)`, `{a}와(과)`, `{f}(으)로`) and [`resolve`] keeps the form the
//! value's last sound takes, so the screen shows `90은`, `cos를`, `q와`, never `90은(는)`.
//!
//! The last sound is the one of the value as a Korean reader says it: a Hangul syllable's
//! final consonant (받침); a digit as read in Sino-Korean (0 영, 1 일, 3 삼, 6 육, 7 칠, 8 팔
//! end in a consonant; 2 이, 4 사, 5 오, 9 구 do not), a whole number ending in zeros by its
//! last unit (10 십, 100 백, 1000 천, 10000 만: all a consonant); a Latin letter by its name
//! (l 엘, m 엠, n 엔, r 알 end in a consonant); `°` as 도. Closing quotes and brackets are
//! looked through (`'cos'을(를)` → `'cos'를`). What cannot be read (a symbol) keeps the pair.

/// The pair forms and their two particles: (written, after a consonant, after a vowel).
const PAIRS: [(&str, &str, &str); 6] = [
    ("은(는)", "은", "는"),
    ("이(가)", "이", "가"),
    ("을(를)", "을", "를"),
    ("과(와)", "과", "와"),
    ("와(과)", "과", "와"),
    ("(으)로", "으로", "로"),
];

/// How a word ends, for the choice of particle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ending {
    /// A vowel: 는, 가, 를, 와, 로.
    Vowel,
    /// The consonant ㄹ: 은, 이, 을, 과, but 로.
    Rieul,
    /// Any other consonant: 은, 이, 을, 과, 으로.
    Consonant,
}

/// `s` with every particle pair replaced by the form its preceding word takes.
pub fn resolve(s: &str) -> String {
    if !PAIRS.iter().any(|(pair, _, _)| s.contains(pair)) {
        return s.to_string();
    }
    let mut out = String::with_capacity(s.len());
    let mut rest = s;
    'scan: while !rest.is_empty() {
        for (pair, consonant, vowel) in PAIRS {
            if let Some(tail) = rest.strip_prefix(pair) {
                let chosen = match ending(&out) {
                    Some(Ending::Vowel) => vowel,
                    Some(Ending::Rieul) if pair == "(으)로" => vowel,
                    Some(_) => consonant,
                    None => pair,
                };
                out.push_str(chosen);
                rest = tail;
                continue 'scan;
            }
        }
        let c = rest.chars().next().expect("not empty");
        out.push(c);
        rest = &rest[c.len_utf8()..];
    }
    out
}

/// How the text before a particle ends (`None` when it cannot be read).
pub fn ending(before: &str) -> Option<Ending> {
    let word = before.trim_end_matches(['\'', '"', '’', '”', ')', ']', '`']);
    let last = word.chars().next_back()?;
    match last {
        '가'..='힣' => Some(match (last as u32 - 0xAC00) % 28 {
            0 => Ending::Vowel,
            8 => Ending::Rieul,
            _ => Ending::Consonant,
        }),
        '0'..='9' => Some(number_ending(word)),
        '°' => Some(Ending::Vowel),
        'a'..='z' | 'A'..='Z' => Some(match last.to_ascii_lowercase() {
            'l' | 'r' => Ending::Rieul,
            'm' | 'n' => Ending::Consonant,
            _ => Ending::Vowel,
        }),
        'θ' | 'φ' | 'π' | 'ω' | 'α' | 'β' | 'δ' => Some(Ending::Vowel),
        _ => None,
    }
}

/// How a number written with digits ends when read: after a decimal point every digit is
/// read alone (its last digit); a whole number by its last non-zero digit, or by the unit of
/// its trailing zeros (십, 백, 천, 만: consonants); `0` is 영.
fn number_ending(word: &str) -> Ending {
    let tail: Vec<char> = word
        .chars()
        .rev()
        .take_while(|c| c.is_ascii_digit() || *c == '.')
        .collect();
    let whole_zeros = tail.iter().take_while(|c| **c == '0').count();
    let last = match tail.iter().find(|c| **c != '0' && **c != '.') {
        None => return Ending::Consonant, // 영
        // …영 after a decimal point; 십, 백, 천, 만 for a whole number
        Some(_) if whole_zeros > 0 => return Ending::Consonant,
        Some(d) => *d,
    };
    match last {
        '1' | '7' | '8' => Ending::Rieul,
        '3' | '6' => Ending::Consonant,
        _ => Ending::Vowel,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_particle_takes_the_form_of_the_last_sound() {
        assert_eq!(resolve("90은(는) 수가 아닙니다"), "90은 수가 아닙니다");
        assert_eq!(resolve("2은(는)"), "2는");
        assert_eq!(resolve("'cos'을(를) 쓰세요"), "'cos'를 쓰세요");
        assert_eq!(resolve("norm을(를)"), "norm을");
        assert_eq!(resolve("q와(과) p"), "q와 p");
        assert_eq!(resolve("회전과(와) 이동"), "회전과 이동");
        assert_eq!(resolve("x(으)로"), "x로");
        assert_eq!(resolve("1(으)로"), "1로");
        assert_eq!(resolve("3(으)로"), "3으로");
        assert_eq!(resolve("파일(으)로"), "파일로");
        assert_eq!(resolve("방향(으)로"), "방향으로");
        assert_eq!(resolve("(1, 2)이(가)"), "(1, 2)가");
        assert_eq!(resolve("30°이(가)"), "30°가");
    }

    #[test]
    fn numbers_are_read_as_a_korean_reader_says_them() {
        assert_eq!(resolve("10이(가)"), "10이");
        assert_eq!(resolve("100이(가)"), "100이");
        assert_eq!(resolve("0이(가)"), "0이");
        assert_eq!(resolve("0.5이(가)"), "0.5가");
        assert_eq!(resolve("2.0이(가)"), "2.0이");
        assert_eq!(resolve("12이(가)"), "12가");
        assert_eq!(resolve("17이(가)"), "17이");
    }

    #[test]
    fn what_cannot_be_read_keeps_the_pair_and_other_text_is_kept() {
        assert_eq!(resolve("→은(는)"), "→은(는)");
        assert_eq!(resolve("no pairs here (는)"), "no pairs here (는)");
        assert_eq!(resolve(""), "");
    }
}
