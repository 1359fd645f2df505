//! `gimbal exercise LESSON/EXERCISE [--student ID] [--variant N] [--set PARAM=VALUE]…
//! [--json]`: an instructor's answer key — the rendered prompt, the data drawn for that
//! student and variant, and the expected answer (value and formula) at those values.

use std::path::Path;
use std::process::ExitCode;

use serde_json::json;

use super::args::Whom;
use super::output::{say, warn};
use crate::expr::{Value, eval, print};
use crate::lesson::context::{default_values, param_env};
use crate::lesson::course::load;
use crate::lesson::exercise::{SCRIPT_STUDENT, Student, instance, prepare};
use crate::lesson::given::Written;
use crate::lesson::schema::Kind;

/// What to print the key of.
pub struct KeyArgs<'a> {
    /// `LESSON/EXERCISE` (or `LESSON/STEP`).
    pub target: &'a str,
    pub variant: u32,
    /// `PARAM=VALUE`, the value in the param's own unit (degrees for an angle in degrees).
    pub sets: &'a [String],
    pub json: bool,
    pub whom: Whom,
}

pub fn run(lessons: Option<&Path>, args: &KeyArgs<'_>) -> ExitCode {
    match key(lessons, args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            warn(format!("gimbal exercise: {e}"));
            ExitCode::from(2)
        }
    }
}

fn key(lessons: Option<&Path>, args: &KeyArgs<'_>) -> Result<(), String> {
    let (courses, _) = load(lessons);
    let (lesson_id, id) = args
        .target
        .split_once('/')
        .ok_or("name the exercise as LESSON/EXERCISE (or LESSON/STEP)")?;
    let course = courses
        .iter()
        .find(|c| c.lesson.id == lesson_id)
        .ok_or_else(|| format!("no lesson '{lesson_id}'"))?;
    let lesson = &course.lesson;
    let step = lesson
        .steps
        .iter()
        .find(|s| {
            s.exercise.as_ref().is_some_and(|e| e.id == id) || (s.id == id && s.exercise.is_some())
        })
        .ok_or_else(|| format!("lesson '{lesson_id}' has no exercise '{id}'"))?;
    let ex = step.exercise.as_ref().ok_or("no exercise")?;
    let defs = course.defs.as_ref().map_err(String::clone)?;
    let mut shown = default_values(lesson);
    for set in args.sets {
        let (name, value) = set
            .split_once('=')
            .ok_or_else(|| format!("--set {set}: expected PARAM=VALUE"))?;
        let i = lesson
            .params
            .iter()
            .position(|p| p.name == name.trim())
            .ok_or_else(|| format!("--set {set}: '{name}' is not a param of this lesson"))?;
        shown[i] = value
            .trim()
            .parse()
            .map_err(|_| format!("--set {set}: '{value}' is not a number"))?;
    }
    let env = param_env(&lesson.params, &shown);
    let student = args.whom.asked.as_deref().unwrap_or(SCRIPT_STUDENT);
    let whom = Student {
        id: student,
        secret: &args.whom.secret,
    };
    let drawn = instance(lesson, defs, ex, &env, whom, args.variant).map_err(|e| e.to_string())?;
    let data = drawn.with_params(&lesson.params, &shown);
    let prepared = prepare(lesson, step, defs, ex, &env, &data).map_err(|e| e.to_string())?;
    let prompt = data.render(ex.prompt.en(), Written::Shown);
    let formula = print(&prepared.expected);
    let value = match ex.kind {
        Kind::Formula => None,
        _ => Some(eval(&prepared.expected, &data.env(&env)).map_err(|e| e.to_string())?),
    };
    let kind = match ex.kind {
        Kind::Value => "value",
        Kind::Formula => "formula",
        Kind::Rotation => "rotation",
    };
    if args.json {
        let given: serde_json::Map<String, serde_json::Value> = drawn
            .values
            .iter()
            .map(|(n, d)| (n.clone(), d.value.to_json()))
            .collect();
        say(json!({
            "lesson": lesson.id,
            "exercise": ex.id,
            "step": step.id,
            "student": student,
            "variant": args.variant,
            "prompt": prompt,
            "given": given,
            "kind": kind,
            "answer": value.as_ref().map_or_else(|| json!(formula), Value::to_json),
            "formula": formula,
        }));
    } else {
        say(format!(
            "{}/{} for student {student}, variant {}",
            lesson.id, ex.id, args.variant
        ));
        say(format!("prompt: {prompt}"));
        for (n, d) in &drawn.values {
            say(format!("given {n} = {}", d.shown));
        }
        say(format!("kind: {kind}"));
        if let Some(v) = value {
            say(format!("answer: {}", v.inline()));
        }
        say(format!("formula: {formula}"));
    }
    Ok(())
}
