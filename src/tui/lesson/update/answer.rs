//! Answering an exercise: typing, submitting (judged by the lesson layer), hints and
//! the solution. Graded attempts, hints and reveals are recorded; invalid input is not.

use super::tell;
use crate::check::{Status, Verdict};
use crate::lab::Graded;
use crate::lesson::context::param_env;
use crate::lesson::exercise::prepare;
use crate::lesson::open_rule::{Tool, refusal};
use crate::progress::Attempt;
use crate::text::Said;
use crate::text::answer as t;
use crate::tui::action::{Action, Effect};
use crate::tui::app::{App, GRADED_KEPT, Sheet};
use crate::tui::lesson::reveal_after;
use crate::tui::open::on_screen;

pub(super) fn update(app: &mut App, action: Action, fx: &mut Vec<Effect>) {
    let glyphs = app.config.glyphs;
    let Sheet::Lesson(view) = &mut app.sheet else {
        return;
    };
    let ids = app.courses.get(view.course).and_then(|c| {
        let ex = view.step_of(c)?.exercise.as_ref()?;
        Some((c.lesson.id.clone(), ex.id.clone()))
    });
    let Some(answer) = &mut view.answer else {
        view.focus = crate::tui::lesson::Focus::Params;
        return;
    };
    match action {
        Action::Back => view.focus = view.command_focus(),
        Action::Edit(op) => answer.edit(op, glyphs),
        Action::Paste(text) => answer.paste(&text, glyphs),
        Action::History(by) if !answer.use_grid => {
            let Some((lesson, exercise)) = ids else {
                return;
            };
            let log = app
                .store
                .progress()
                .exercise(&lesson, &exercise)
                .map_or(&[][..], |r| &r.log[..]);
            let history = app.answers.of(&lesson, &exercise, log);
            let current = answer.line.value().to_string();
            let entry = if by < 0 {
                history.older(&current)
            } else {
                history.newer()
            };
            if let Some(text) = entry.map(str::to_string) {
                answer.recall(&text, glyphs);
            }
        }
        Action::Cell(by) => {
            if let Some(g) = &mut answer.grid {
                g.step(by);
            }
        }
        Action::CellRow(by) => {
            if let Some(g) = &mut answer.grid {
                g.step_row(by);
            }
        }
        Action::ToggleGrid => {
            if answer.grid.is_some() {
                answer.toggle_grid(glyphs);
            } else {
                let text = t::NOT_A_MATRIX.get(app.lang());
                tell(app, text);
            }
        }
        Action::Hint => hint(app, fx),
        Action::Reveal => reveal(app, fx),
        Action::Submit => submit(app, fx),
        _ => {}
    }
}

/// Judges what is typed; records a graded attempt (and the step done when right).
fn submit(app: &mut App, fx: &mut Vec<Effect>) {
    let now = app.now();
    let refused = refused(app);
    let App {
        courses,
        sheet,
        store,
        answers,
        graded,
        ..
    } = app;
    let Sheet::Lesson(view) = sheet else { return };
    let Some(course) = courses.get(view.course) else {
        return;
    };
    let Some(step) = course.lesson.steps.get(view.step) else {
        return;
    };
    let (Some(ex), Some(answer)) = (&step.exercise, &mut view.answer) else {
        return;
    };
    let text = match answer.submission() {
        Ok(t) => t,
        Err(why) => {
            answer.verdict = Some(Verdict::new(Status::Invalid, None, why));
            return;
        }
    };
    let log = store
        .progress()
        .exercise(&course.lesson.id, &ex.id)
        .map_or(&[][..], |r| &r.log[..]);
    answers.of(&course.lesson.id, &ex.id, log).push(&text);
    if let Some(verdict) = refused {
        answer.verdict = Some(verdict);
        answer.mark_graded();
        return;
    }
    let env = param_env(&course.lesson.params, &view.values);
    let judged = match &course.defs {
        Ok(defs) => prepare(
            &course.lesson,
            step,
            defs,
            ex,
            &env,
            &view.data.with_params(&course.lesson.params, &view.values),
        )
        .and_then(|p| p.judge(&text))
        .map_err(|e| e.said()),
        // The lesson's defs (an author's fault, named in the author's words).
        Err(e) => Err(Said::same(e.clone())),
    };
    let verdict = judged.unwrap_or_else(|e| {
        Verdict::new(
            Status::Invalid,
            None,
            crate::expr::say::say(t::CANNOT_JUDGE, &[], &[("why", &e)]),
        )
    });
    let mut verdict = verdict;
    if verdict.status != Status::Invalid {
        let correct = verdict.status == Status::Correct;
        let record = store.progress().exercise(&course.lesson.id, &ex.id);
        // Solved counts only on numbers whose solution was not shown (see
        // `Progress::record_logged`, which decides the same).
        let counts = correct && !record.is_some_and(|r| r.solution_shown_for(r.variant));
        let logged = Attempt {
            at: now,
            typed: text.clone(),
            verdict: verdict.status,
            diagnosis: verdict.diagnosis.map(|d| d.code().to_string()),
            rule: verdict.rule.and_then(|r| u32::try_from(r + 1).ok()),
            rule_name: verdict
                .rule
                .and_then(|r| ex.feedback.get(r))
                .map(crate::lesson::schema::FeedbackRule::name),
            hints: record.map_or(0, |r| r.hints),
            variant: record.map_or(0, |r| r.variant),
        };
        if graded.len() >= GRADED_KEPT {
            graded.pop_front();
        }
        graded.push_back(Graded {
            course: view.course,
            step: view.step,
            exercise: ex.id.clone(),
            attempt: logged.clone(),
        });
        store.record_logged(&course.lesson.id, &ex.id, correct, logged);
        if counts {
            // The box keeps the keys: what is typed next is text, never a command.
            store.mark_step_done(&course.lesson.id, &step.id, now);
            answer.solved = true;
        } else if correct && !ex.given.is_empty() {
            verdict
                .notes
                .push(crate::text::open::NOT_COUNTED_SHOWN.said());
        }
        fx.push(Effect::Save);
    }
    // A whole answer was read (graded, or refused): what is typed next is a new one. Text
    // that does not parse is still being written, and typing goes on into it.
    if verdict.interpreted.is_some() {
        answer.mark_graded();
    }
    answer.verdict = Some(verdict);
}

/// The verdict on what is typed when the one rule of the student's tools refuses it (see
/// `lesson::open_rule`): not graded, not counted.
fn refused(app: &App) -> Option<Verdict> {
    let Sheet::Lesson(view) = &app.sheet else {
        return None;
    };
    let typed = view.answer.as_ref()?.submission().ok()?;
    let parsed = crate::expr::parse(&typed).ok()?;
    let open: Vec<_> = on_screen(app).into_iter().collect();
    let why = refusal(&open, None, &parsed, Tool::Answer)?;
    Some(Verdict::new(
        Status::Invalid,
        Some(crate::expr::print(&parsed)),
        why,
    ))
}

/// Shows the next hint and records it.
pub(super) fn hint(app: &mut App, fx: &mut Vec<Effect>) {
    let now = app.now();
    let Sheet::Lesson(view) = &mut app.sheet else {
        return;
    };
    let Some(course) = app.courses.get(view.course) else {
        return;
    };
    let ex = view.step_of(course).and_then(|s| s.exercise.as_ref());
    let (Some(ex), Some(answer)) = (ex, &mut view.answer) else {
        let text = t::NO_EXERCISE_NO_HINTS.get(app.lang());
        tell(app, text);
        return;
    };
    if answer.hints_shown >= ex.hints.len() {
        let msg = if ex.hints.is_empty() {
            t::NO_HINTS
        } else {
            t::LAST_HINT
        };
        let text = msg.get(app.lang());
        tell(app, text);
        return;
    }
    answer.hints_shown += 1;
    app.store.record_hint(&course.lesson.id, &ex.id, now);
    fx.push(Effect::Save);
}

/// Shows the solution when the lesson allows it, and records that it was shown.
pub(super) fn reveal(app: &mut App, fx: &mut Vec<Effect>) {
    let now = app.now();
    let Sheet::Lesson(view) = &mut app.sheet else {
        return;
    };
    let Some(course) = app.courses.get(view.course) else {
        return;
    };
    let ex = view.step_of(course).and_then(|s| s.exercise.as_ref());
    let (Some(ex), Some(answer)) = (ex, &mut view.answer) else {
        let text = t::NO_EXERCISE.get(app.lang());
        tell(app, text);
        return;
    };
    if answer.solution_shown {
        return;
    }
    let record = app.store.progress().exercise(&course.lesson.id, &ex.id);
    let attempts = record.map_or(0, |r| r.attempts);
    let solved = record.is_some_and(|r| r.solved);
    let needed = reveal_after(ex);
    if attempts < needed && !solved {
        let left = needed - attempts;
        let ctx = crate::tui::keys::context(app);
        let hint = crate::tui::keys::key_for(ctx, &Action::Hint, app.config.glyphs)
            .map_or_else(Said::default, |k| t::GIVES_A_HINT.with(&[("key", &k)]));
        let lang = app.lang();
        let text = crate::expr::say::say_n(
            t::SOLUTION_LATER,
            usize::try_from(left).unwrap_or(usize::MAX),
            &[("needed", &needed), ("left", &left)],
            &[("hint", &hint)],
        );
        tell(app, text.get(lang));
        return;
    }
    answer.solution_shown = true;
    // Shown, the exercise counts once fresh numbers are solved; one without numbers of its
    // own has none to offer, and is solved after the solution (its step done).
    let variant = record.map_or(0, |r| r.variant);
    let open = !solved && !record.is_some_and(|r| r.solved_after_solution);
    let completes = ex.given.is_empty();
    let step = view.step_of(course).map(|s| s.id.clone());
    app.store
        .record_solution_shown(&course.lesson.id, &ex.id, now, variant, completes);
    if let (true, Some(step)) = (completes, step) {
        app.store.mark_step_done(&course.lesson.id, &step, now);
    }
    fx.push(Effect::Save);
    if open {
        let said = if completes {
            crate::text::open::SHOWN_COMPLETES
        } else {
            crate::text::open::SHOWN_OFFERS
        };
        let text = said.get(app.lang());
        tell(app, text);
    }
}
