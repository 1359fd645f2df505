//! The explorer numbers its keys from 1, as the lessons do (q1, q2, …): the free
//! explorer's key list, its typing prompt, its scratchpad names, the clock line, the
//! formula and the marks on the paths.

use crate::common;

use gimbal::lesson::course::load;
use gimbal::tui::app::Sheet;

#[test]
fn the_free_explorer_numbers_its_keys_from_one() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let (courses, errors) = load(None);
    assert!(errors.is_empty(), "{errors:?}");
    let mut app = common::app_with(courses, &dir.path().join("p.toml"), common::config());
    common::keys(&mut app, "x");
    let screen = common::screen(&app, 120, 40);
    for line in [
        "q1 θx",
        "q4 θx",
        "q1 → q2, t 0.000",
        "p = slerp(q1, q2, t)",
        "a1 = ",
    ] {
        assert!(screen.contains(line), "no {line:?} in\n{screen}");
    }
    assert!(!screen.contains("q0"), "{screen}");
    // The scratchpad knows the keys by the same names.
    common::keys(&mut app, ": \"q1\" Enter \"q0\" Enter");
    let screen = common::screen(&app, 120, 40);
    assert!(screen.contains("<0, 0, 0, 1>"), "{screen}");
    assert!(screen.contains("variable 'q0' is not defined"), "{screen}");
    // Typing a key names it as the list does (the prompt starts its row).
    common::keys(&mut app, "Esc Tab Enter");
    let screen = common::screen(&app, 120, 40);
    assert!(screen.lines().any(|l| l.starts_with("q1 = ")), "{screen}");
}

/// Esc leaves the free explorer (and a lesson) for the map, and on the map it does not
/// end the tutor: an Esc too many loses nothing. `q` still quits there; the footer of the
/// explorer's keys says where Tab leads.
#[test]
fn esc_from_the_free_explorer_never_quits() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let (courses, errors) = load(None);
    assert!(errors.is_empty(), "{errors:?}");
    let mut app = common::app_with(courses, &dir.path().join("p.toml"), common::config());
    common::keys(&mut app, "x Tab");
    let footer = common::screen(&app, 80, 24)
        .lines()
        .last()
        .unwrap_or_default()
        .to_string();
    assert!(footer.contains("Tab explorer"), "{footer}");
    common::keys(&mut app, "Esc Esc Esc");
    assert!(matches!(app.sheet, Sheet::Map));
    assert!(!app.quit, "Esc on the map quit the tutor");
    common::keys(&mut app, "<open translation> Esc Esc Esc");
    assert!(matches!(app.sheet, Sheet::Map) && !app.quit);
    common::keys(&mut app, "q");
    assert!(app.quit, "q quits from the map");
}

/// Every text a student reads in `lesson`, in every language, with where it is (the
/// texts `gimbal check --require-lang` reads).
fn student_texts(lesson: &gimbal::lesson::schema::Lesson) -> Vec<(String, String)> {
    gimbal::lesson::validate::student_texts(lesson)
        .into_iter()
        .flat_map(|(what, text)| {
            text.all()
                .into_iter()
                .map(move |t| (what.clone(), t.to_string()))
        })
        .collect()
}

/// The key numbers a text names: `q3`, `q_3`, `a3`, `a_3`, `key 3`, `키 3` (a name that
/// is not part of a longer word: `sq1` or `q12` are not keys).
fn key_numbers(text: &str) -> Vec<u32> {
    let chars: Vec<char> = text.chars().collect();
    let mut out = Vec::new();
    for (i, _) in chars.iter().enumerate() {
        let rest: String = chars[i..].iter().take(6).collect();
        let before = i.checked_sub(1).map(|j| chars[j]);
        let word_start = !before.is_some_and(|c| c.is_alphanumeric() || c == '_');
        let digits = ["key ", "Key ", "키 ", "q_", "a_", "q", "a"]
            .iter()
            .find_map(|p| rest.strip_prefix(p))
            .filter(|_| word_start)
            .map(|tail| {
                tail.chars()
                    .take_while(char::is_ascii_digit)
                    .collect::<String>()
            });
        let Some(d) = digits.filter(|d| d.len() == 1) else {
            continue;
        };
        let after = chars.get(i + rest.find(&d).map_or(0, |k| rest[..k].chars().count()) + 1);
        if !after.is_some_and(|c| c.is_ascii_alphanumeric() || *c == '_') {
            out.extend(d.parse::<u32>().ok());
        }
    }
    out
}

/// The explorer labels keys 1 to N (its marks, its clock line, the formula under `m`),
/// so a lesson with an explorer names its keys q1 … qN, its tangents a1 … aN and its keys
/// "key 1" … "key N", in every language; no lesson names a key 0.
#[test]
fn no_lesson_numbers_a_key_from_zero_or_past_its_explorers_keys() {
    let (loaded, errors) = gimbal::lesson::load::parse_all(gimbal::lesson::load::embedded());
    assert_eq!(errors, vec![]);
    let mut problems = Vec::new();
    let mut checked = 0;
    for l in &loaded {
        let lesson = &l.lesson;
        let most = lesson
            .steps
            .iter()
            .filter_map(|s| s.explorer.as_ref())
            .map(|x| x.keys.len())
            .max();
        for (what, text) in student_texts(lesson) {
            for k in key_numbers(&text) {
                checked += 1;
                let past = most.is_some_and(|n| k as usize > n);
                if k == 0 || past {
                    problems.push(format!("{} {what}: key {k} in {text:?}", lesson.id));
                }
            }
        }
    }
    assert!(checked > 200, "only {checked} key names found");
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn the_key_name_reader_sees_what_the_lessons_write() {
    assert_eq!(key_numbers("q0 → q1, a_0 = q_0 exp"), [0, 1, 0, 0]);
    assert_eq!(key_numbers("Key 3 and 키 2는, bend key 4"), [3, 2, 4]);
    assert_eq!(key_numbers("sq1 q12 a1b θ_i q_i"), Vec::<u32>::new());
    assert_eq!(key_numbers("(−q3)·q4 < 0, log(q2⁻¹ q1)"), [3, 4, 2, 1]);
}

/// The SQUAD lesson's explorer step: its text and the explorer's clock line and marks
/// name the same keys, from 1 (issue 17).
#[test]
fn the_squad_lesson_and_its_explorer_number_the_keys_alike() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let (courses, errors) = load(None);
    assert!(errors.is_empty(), "{errors:?}");
    let mut app = common::app_with(courses, &dir.path().join("p.toml"), common::config());
    common::keys(&mut app, "<open squad/explore>");
    for (w, h) in [(80, 24), (120, 40)] {
        let screen = common::screen(&app, w, h);
        for line in ["q1 → q2 → q3 → q4", "q1 → q2, t 0.000", "key q2"] {
            assert!(screen.contains(line), "no {line:?} at {w}x{h} in\n{screen}");
        }
        assert!(!screen.contains("q0"), "{w}x{h}:\n{screen}");
    }
}
