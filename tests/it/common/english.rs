//! The English words left on a Korean screen, for the tests that hold the Korean
//! interface to having none.

use gimbal::text::KEPT_WORDS;

/// The functions of formulas written without brackets (`cot θ`), and the angle unit.
const MATH: &[&str] = &[
    "sin", "cos", "tan", "cot", "exp", "log", "det", "deg", "rad",
];

/// The English words of a screen: runs of three or more ASCII letters that are not kept
/// names, not functions of the expression language (`slerp(`, `rot_z`, `quat_euler`) and
/// not the functions of formulas.
pub fn english_words(screen: &str) -> Vec<String> {
    let chars: Vec<char> = screen.chars().collect();
    let mut words = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        if !chars[i].is_ascii_alphabetic() {
            i += 1;
            continue;
        }
        let start = i;
        while i < chars.len() && (chars[i].is_ascii_alphanumeric() || chars[i] == '_') {
            i += 1;
        }
        // A plot's `o` marks may run into a word (`ooS`): they are not letters of it.
        let word: String = chars[start..i].iter().collect();
        let word = word.trim_matches('o').to_string();
        // A name in backticks is code (`shear`, as a refusal lists it).
        let quoted = start > 0 && chars[start - 1] == '`';
        let code = word.contains('_') || chars.get(i) == Some(&'(') || quoted;
        let letters = word.chars().filter(char::is_ascii_alphabetic).count();
        // A kept name cut or overlapped in a plot or a picture (`SQU`) is that name.
        let kept = KEPT_WORDS.iter().any(|k| k.contains(word.as_str()));
        // The explorer's points are lettered L, S, Q, P in the picture (SLERP's line is
        // `o`s, the keys are numbered `1 2 3 …`); letters that meet there are marks, not a word.
        let marks = word
            .chars()
            .all(|c| "LSQPo".contains(c) || c.is_ascii_digit());
        if letters >= 3 && !code && !kept && !marks && !MATH.contains(&word.as_str()) {
            words.push(word);
        }
    }
    words
}
