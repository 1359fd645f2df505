//! One rule for every tool of the student that evaluates what they type — the answer box,
//! the matrix grid and the scratchpad: while an exercise is open (not solved, and its
//! solution not shown for the numbers the student has), none of them computes what the
//! exercise asks the student to build. Refused, in what is typed:
//! - a function (or operation) the exercise does not take in its answer: what it forbids
//!   and what its lesson and step teach (`exercise::forbidden`, matched by
//!   `check::forbid::forbidden_uses`, aliases and notation included);
//! - a def of the lesson whose expansion uses one of those (`R` for `rot_z(θ)`);
//! - a name whose value is the answer: a def equal to it as a formula over the params
//!   (`answer_shown::equals_answer`, the check that hides live values as `?`), and the
//!   names of the live values the tutor hides.
//!
//! Which exercises are open is the caller's business (it reads the progress); this module
//! says what they refuse and why, in every language.

use crate::check::forbid::forbidden_uses;
use crate::expr::say::{say, say_n};
use crate::expr::{Expr, ExprKind};
use crate::text::open as t;
use crate::text::{Plural, Said};

use super::answer_shown::equals_answer;
use super::context::{Defs, sample_env};
use super::exercise::forbidden;
use super::given::{Seed, draw};
use super::schema::{Exercise, Lesson, Step};
use crate::expr::Env;

/// An exercise that is open, as the rule needs it.
#[derive(Debug, Clone)]
pub struct OpenExercise<'a> {
    pub lesson: &'a Lesson,
    pub step: &'a Step,
    pub exercise: &'a Exercise,
    /// The exercise on screen ("this exercise"); another is named by its step's title.
    pub on_screen: bool,
    /// Names the tutor hides as `?` because their value is this exercise's answer (the
    /// names of hidden live values, whatever decided them).
    pub hidden: Vec<String>,
}

/// The tool that evaluates what is typed: the refusal says what it does once solved.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tool {
    /// The answer box and the matrix grid: the answer is not graded.
    Answer,
    /// The scratchpad: the line is not computed.
    Scratchpad,
}

/// The defs a tool knows (the open lesson's), with the id of their lesson: only that
/// lesson's exercises can be answered through them.
#[derive(Debug, Clone, Copy)]
pub struct KnownDefs<'a> {
    pub lesson: &'a str,
    pub defs: &'a Defs,
}

/// Why `typed` may not be evaluated by `tool` while `open` are open, in every language;
/// `None` when it may. The first open exercise that refuses it is named. This is the one
/// place every tool asks.
pub fn refusal(
    open: &[OpenExercise<'_>],
    defs: Option<KnownDefs<'_>>,
    typed: &Expr,
    tool: Tool,
) -> Option<Said> {
    open.iter().find_map(|o| refusal_of(o, defs, typed, tool))
}

fn refusal_of(
    o: &OpenExercise<'_>,
    defs: Option<KnownDefs<'_>>,
    typed: &Expr,
    tool: Tool,
) -> Option<Said> {
    let banned = forbidden(o.lesson, o.step, o.exercise);
    let env = open_env(o);
    let used = uses(typed, &banned, &env);
    if !used.is_empty() {
        return Some(match tool {
            Tool::Answer => crate::check::forbid::not_graded(&used),
            Tool::Scratchpad => listed(t::SCRATCH_BUILDS, &used, o),
        });
    }
    let names: Vec<String> = typed.variables().into_iter().map(|(n, _)| n).collect();
    let mut answers: Vec<&str> = names
        .iter()
        .filter(|n| o.hidden.contains(n))
        .map(String::as_str)
        .collect();
    if let Some(defs) = defs.filter(|d| d.lesson == o.lesson.id).map(|d| d.defs) {
        for name in names.iter().filter(|n| defs.contains(n)) {
            let Ok(expanded) = defs.expand(&var(name)) else {
                continue;
            };
            let through = uses(&expanded, &banned, &env);
            if !through.is_empty() {
                let list = code_list(&through);
                return Some(say(
                    t::SCRATCH_THROUGH,
                    &[("name", &format!("`{name}`")), ("uses", &list)],
                    &[("exercise", &exercise_name(o))],
                ));
            }
            if !answers.contains(&name.as_str()) && equals_answer(o.lesson, defs, o.step, &expanded)
            {
                answers.push(name);
            }
        }
        // An operation between defs (`q1 * q2`, two quaternion defs) shows only once they
        // are expanded.
        if let Ok(whole) = defs.expand(typed) {
            let used = uses(&whole, &banned, &env);
            if !used.is_empty() {
                return Some(match tool {
                    Tool::Answer => crate::check::forbid::not_graded(&used),
                    Tool::Scratchpad => listed(t::SCRATCH_BUILDS, &used, o),
                });
            }
        }
    }
    if answers.is_empty() {
        return None;
    }
    Some(match tool {
        Tool::Answer => listed(t::ANSWER_IS_ANSWER, &answers, o),
        Tool::Scratchpad => listed(t::SCRATCH_ANSWER, &answers, o),
    })
}

/// The name `name` alone, to expand as a def.
fn var(name: &str) -> Expr {
    Expr {
        kind: ExprKind::Var(name.to_string()),
        span: Default::default(),
    }
}

/// The functions and operations of `banned` that `e` uses: the one call of the checker's
/// match, so that what it learns to match every tool refuses. `env` gives each name a value
/// of its type, from which a product's operand types are read.
fn uses(e: &Expr, banned: &[String], env: &Env) -> Vec<&'static str> {
    forbidden_uses(e, banned, env)
}

/// Every name a tool may read while `o` is open, with a value of its type: the lesson's
/// params and every var, and one draw of the exercise's data (any draw has the types of
/// every other) — `check::options::type_env` through `sample_env`, the lesson's every
/// var being what the scratchpad knows beyond the judge's names.
fn open_env(o: &OpenExercise<'_>) -> Env {
    let seed = Seed {
        secret: &[],
        student: "",
        lesson: &o.lesson.id,
        exercise: &o.exercise.id,
        variant: 0,
    };
    // No constraints: the draw reads no name.
    let data = draw(&o.exercise.given, &[], &Env::new(), &seed).unwrap_or_default();
    sample_env(o.lesson, &data)
}

/// `` `a`, `b` ``.
fn code_list(names: &[&str]) -> String {
    names
        .iter()
        .map(|n| format!("`{n}`"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// `msg` about `names` and the exercise `o`.
fn listed(msg: Plural, names: &[&str], o: &OpenExercise<'_>) -> Said {
    say_n(
        msg,
        names.len(),
        &[("names", &code_list(names))],
        &[("exercise", &exercise_name(o))],
    )
}

/// "this exercise", or the exercise named by its step's title and its lesson's.
fn exercise_name(o: &OpenExercise<'_>) -> Said {
    if o.on_screen {
        return t::THIS_EXERCISE.said();
    }
    Said::from_fn(|lang| {
        t::THAT_EXERCISE.fill(
            lang,
            &[
                ("step", &o.step.title.get(lang.code())),
                ("lesson", &o.lesson.title.get(lang.code())),
            ],
        )
    })
}

/// Every name the open exercises refuse, for the scratchpad to list: the functions (by
/// canonical name), then the defs that compute with them or equal an answer, then the
/// hidden names; each once.
pub fn refused_names(open: &[OpenExercise<'_>], defs: Option<KnownDefs<'_>>) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    let mut add = |n: &str| {
        if !out.iter().any(|m| m == n) {
            out.push(n.to_string());
        }
    };
    for o in open {
        let banned = forbidden(o.lesson, o.step, o.exercise);
        let env = open_env(o);
        for f in &banned {
            add(f);
        }
        if let Some(d) = defs.filter(|d| d.lesson == o.lesson.id) {
            for name in o.lesson.defs.keys() {
                let Ok(expanded) = d.defs.expand(&var(name)) else {
                    continue;
                };
                if !uses(&expanded, &banned, &env).is_empty()
                    || equals_answer(o.lesson, d.defs, o.step, &expanded)
                {
                    add(name);
                }
            }
        }
        for n in &o.hidden {
            add(n);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::parse;
    use crate::lesson::load::{Source, parse as load};
    use crate::lesson::skeleton;
    use crate::text::Lang;

    /// The skeleton lesson (def `R = rot_x(theta)`) with its exercise's answer `answer`
    /// and `extra` lines added to the exercise.
    fn lesson(answer: &str, extra: &str) -> (Lesson, Defs) {
        // The skeleton without its own forbids: each test says what its exercise refuses.
        let base: String = skeleton::lesson("x")
            .lines()
            .filter(|l| !l.starts_with("forbid = "))
            .map(|l| format!("{l}\n"))
            .collect();
        let text = base.replacen(
            "answer = \"vector(0, cos(theta), sin(theta))\"",
            &format!("answer = \"{answer}\"\n{extra}"),
            1,
        );
        assert_ne!(
            text, base,
            "the skeleton's answer is where each test puts its own"
        );
        let lesson = load(&Source {
            path: "x.toml".into(),
            text,
        })
        .expect("loads");
        let defs = Defs::new(&lesson.defs).expect("defs");
        (lesson, defs)
    }

    fn refused(lesson: &Lesson, defs: &Defs, typed: &str, tool: Tool, here: bool) -> Option<Said> {
        let step = &lesson.steps[0];
        let open = [OpenExercise {
            lesson,
            step,
            exercise: step.exercise.as_ref().unwrap(),
            on_screen: here,
            hidden: vec!["shown_as_q".into()],
        }];
        let known = KnownDefs {
            lesson: &lesson.id,
            defs,
        };
        refusal(&open, Some(known), &parse(typed).unwrap(), tool)
    }

    #[test]
    fn a_forbidden_function_is_refused_by_every_tool_with_why() {
        let (l, d) = lesson("rot_x(theta)", "forbid = [\"rot_x\"]");
        let scratch = refused(&l, &d, "rot_x(30deg) * 2", Tool::Scratchpad, true).unwrap();
        assert_eq!(
            scratch.en(),
            "`rot_x` is what this exercise asks you to build; the scratchpad computes it once you have solved it."
        );
        assert!(scratch.get(Lang::Ko).contains("이 문제에서 직접 만들어"));
        // Aliases count as the function; the answer box says it is not graded.
        let answer = refused(&l, &d, "Rx(1)", Tool::Answer, true).unwrap();
        assert!(answer.en().starts_with("Not graded"), "{}", answer.en());
        // A def computed with it, in the scratchpad (the answer box knows no defs).
        let through = refused(&l, &d, "R * vector(0, 1, 0)", Tool::Scratchpad, true).unwrap();
        assert!(
            through.en().starts_with("`R` is computed with `rot_x`"),
            "{}",
            through.en()
        );
        // Another exercise open is named by its step and lesson.
        let there = refused(&l, &d, "rot_x(1)", Tool::Scratchpad, false).unwrap();
        assert!(
            there
                .en()
                .contains("the exercise of “A first step” (A new lesson)"),
            "{}",
            there.en()
        );
        // What the exercise does not ask for is computed.
        assert_eq!(
            refused(&l, &d, "cos(30deg) * rot_y(1)", Tool::Scratchpad, true),
            None
        );
        assert_eq!(
            refused_names(&[], None),
            Vec::<String>::new(),
            "nothing open, nothing refused"
        );
    }

    #[test]
    fn a_name_whose_value_is_the_answer_is_refused() {
        // The answer written out: `R` equals it as a formula over θ, though the exercise
        // forbids nothing.
        let (l, d) = lesson(
            "[[1, 0, 0, 0], [0, cos(theta), -sin(theta), 0], [0, sin(theta), cos(theta), 0], [0, 0, 0, 1]]",
            "",
        );
        let said = refused(&l, &d, "R", Tool::Scratchpad, true).unwrap();
        assert_eq!(
            said.en(),
            "`R` is the answer of this exercise; the scratchpad computes it once you have solved it."
        );
        let hidden = refused(&l, &d, "shown_as_q + 1", Tool::Answer, true).unwrap();
        assert!(
            hidden.en().starts_with("Not graded: `shown_as_q`"),
            "{}",
            hidden.en()
        );
        let step = &l.steps[0];
        let open = [OpenExercise {
            lesson: &l,
            step,
            exercise: step.exercise.as_ref().unwrap(),
            on_screen: true,
            hidden: vec!["shown_as_q".into()],
        }];
        let known = Some(KnownDefs {
            lesson: &l.id,
            defs: &d,
        });
        assert_eq!(refused_names(&open, known), ["R", "shown_as_q"]);
        // Another lesson's defs do not answer this lesson's exercise.
        let other = Some(KnownDefs {
            lesson: "other",
            defs: &d,
        });
        assert_eq!(
            refusal(&open, other, &parse("R").unwrap(), Tool::Scratchpad),
            None
        );
    }
}
