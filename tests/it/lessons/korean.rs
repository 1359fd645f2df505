//! Every text of every shipped lesson in Korean (issue 16, item 2): titles, summaries,
//! steps' titles and prose, prompts, hints, solutions and feedback, each with a Korean text
//! that is Hangul and keeps the English text's formulas (`$…$`, which `gimbal check` proves)
//! and templates (`{u}`: each student's own numbers) — the mathematics is written once.

use crate::common;

use gimbal::lesson::load::{embedded, parse_all};
use gimbal::lesson::text::{Text, formula_spans};

/// The `{name}` templates of a text, in order (`{{` and `}}` are braces, not templates).
fn templates(s: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = s;
    while let Some(i) = rest.find('{') {
        let tail = &rest[i..];
        if let Some(t) = tail.strip_prefix("{{") {
            rest = t;
            continue;
        }
        match tail[1..].find('}') {
            Some(end) => {
                out.push(tail[1..1 + end].to_string());
                rest = &tail[end + 2..];
            }
            None => break,
        }
    }
    out.sort();
    out
}

fn formulas(s: &str) -> Vec<String> {
    let mut f: Vec<String> = formula_spans(s)
        .unwrap_or_default()
        .into_iter()
        .map(|(_, f)| f.to_string())
        .collect();
    f.sort();
    f
}

/// What is wrong with `text`'s Korean, if anything.
fn korean_problem(text: &Text) -> Option<String> {
    let Text::ByLanguage(by) = text else {
        return Some(format!("no Korean: {:?}", text.en()));
    };
    let (Some(en), Some(ko)) = (by.get("en"), by.get("ko")) else {
        return Some(format!("no Korean: {:?}", text.en()));
    };
    if !ko.chars().any(|c| ('가'..='힣').contains(&c)) {
        return Some(format!("the Korean has no Hangul: {ko:?}"));
    }
    if formulas(en) != formulas(ko) {
        return Some(format!("the formulas differ: {en:?} / {ko:?}"));
    }
    if templates(en) != templates(ko) {
        return Some(format!("the templates differ: {en:?} / {ko:?}"));
    }
    None
}

#[test]
fn every_text_of_every_lesson_has_a_korean_text_with_the_same_mathematics() {
    let (loaded, errors) = parse_all(embedded());
    assert_eq!(errors, vec![]);
    let mut problems = Vec::new();
    let mut texts = 0;
    for l in &loaded {
        let lesson = &l.lesson;
        let mut fields: Vec<(String, &Text)> = vec![
            ("title".into(), &lesson.title),
            ("summary".into(), &lesson.summary),
        ];
        for s in &lesson.steps {
            fields.push((format!("step {} title", s.id), &s.title));
            fields.push((format!("step {} text", s.id), &s.text));
            if let Some(ex) = &s.exercise {
                fields.push((format!("{} prompt", ex.id), &ex.prompt));
                for (i, h) in ex.hints.iter().enumerate() {
                    fields.push((format!("{} hint {}", ex.id, i + 1), h));
                }
                if let Some(sol) = &ex.solution {
                    fields.push((format!("{} solution", ex.id), sol));
                }
                for (i, r) in ex.feedback.iter().enumerate() {
                    fields.push((format!("{} feedback {}", ex.id, i + 1), &r.message));
                }
            }
        }
        for (what, text) in fields {
            texts += 1;
            if let Some(p) = korean_problem(text) {
                problems.push(format!("{} {what}: {p}", lesson.id));
            }
        }
    }
    assert!(texts > 600, "only {texts} texts");
    assert!(
        problems.is_empty(),
        "{} texts without a right Korean text:\n{}",
        problems.len(),
        problems.join("\n")
    );
}

/// Every label of every shipped lesson (params' and shown values'), with where it is.
fn labels(lesson: &gimbal::lesson::schema::Lesson) -> Vec<(String, &Text)> {
    let params = lesson
        .params
        .iter()
        .filter_map(|p| Some((format!("param {}", p.name), p.label.as_ref()?)));
    let shown = lesson.steps.iter().flat_map(|s| {
        s.show
            .iter()
            .map(move |v| (format!("step {} show {:?}", s.id, v.label.en()), &v.label))
    });
    params.chain(shown).collect()
}

#[test]
fn every_label_with_words_has_a_short_korean_label_and_formulas_stay_as_they_are() {
    use unicode_width::UnicodeWidthStr;
    let (loaded, errors) = parse_all(embedded());
    assert_eq!(errors, vec![]);
    let (mut translated, mut formulas, mut problems) = (0, 0, Vec::new());
    for l in &loaded {
        // The check `gimbal check --require-lang ko` makes: a label with English words
        // (`pivot x`) has a Korean one without them; a formula (`Rz(θ)`) needs none.
        for d in gimbal::lesson::validate::require_language(l, gimbal::text::Lang::Ko) {
            problems.push(d.to_string());
        }
        for (what, label) in labels(&l.lesson) {
            let Text::ByLanguage(by) = label else {
                formulas += 1;
                continue;
            };
            translated += 1;
            let (en, ko) = (label.en(), label.get("ko"));
            // Hangul is two columns a syllable: the label must fit where the English does.
            if ko.width() > en.width() + 2 {
                problems.push(format!(
                    "{} {what}: {ko:?} is wider than {en:?}",
                    l.lesson.id
                ));
            }
            if !by.contains_key("ko") || !ko.chars().any(|c| ('가'..='힣').contains(&c)) {
                problems.push(format!("{} {what}: no Korean label", l.lesson.id));
            }
        }
    }
    assert!(
        translated >= 70 && formulas > 300,
        "{translated} translated, {formulas} formulas"
    );
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn the_template_and_formula_readers_see_what_the_lessons_write() {
    assert_eq!(templates("u = {u}, {{not}} and {theta}"), ["theta", "u"]);
    assert_eq!(formulas("it is $cos(t)$ and $a$"), ["a", "cos(t)"]);
    let missing = Text::Plain("English only".into());
    assert!(korean_problem(&missing).is_some());
}

#[test]
fn l_on_the_map_switches_the_lessons_to_korean_and_the_file_keeps_it() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("p.toml");
    let courses = gimbal::lesson::course::load(None).0;
    let mut a = common::app_with(courses.clone(), &path, common::config());
    assert!(common::screen(&a, 80, 24).contains("Homogeneous coordinates"));
    common::keys(&mut a, "L");
    assert_eq!(a.config.lang, "ko");
    let screen = common::screen(&a, 80, 24);
    assert!(screen.contains("동차 좌표"), "{screen}");
    drop(a);
    // The next session starts in Korean, from the file.
    let mut b = common::app_with(courses.clone(), &path, common::config());
    assert_eq!(b.config.lang, "en", "before the file's choice is applied");
    b.use_saved_language();
    assert_eq!(b.config.lang, "ko");
    common::keys(&mut b, "L");
    assert_eq!(b.config.lang, "en", "and back");
    // ASCII mode cannot show Hangul: it says so and stays English.
    let ascii = gimbal::tui::app::Config {
        glyphs: gimbal::tui::formula::Glyphs::Ascii,
        ..common::config()
    };
    let mut c = common::app_with(courses, &dir.path().join("q.toml"), ascii);
    common::keys(&mut c, "L");
    assert_eq!(c.config.lang, "en");
    let said = c
        .notice
        .as_ref()
        .map(|n| n.text.clone())
        .unwrap_or_default();
    assert!(said.contains("Unicode"), "{said}");
}
