//! The scratchpad: typing, the history of lines, and evaluating a line with the open
//! lesson's names (what the open exercises refuse is refused here too).

use super::Scratch;
use crate::expr::names::resolve;
use crate::expr::notes::radian_notes;
use crate::expr::{Env, ExprError, eval, parse};
use crate::lesson::context::param_env;
use crate::lesson::open_rule::{Tool, refusal, refused_names};
use crate::text::{Lang, notice};
use crate::tui::action::Action;
use crate::tui::app::{App, Overlay, Sheet};
use crate::tui::ascii::ascii;
use crate::tui::formula::Glyphs;
use crate::tui::open::{known_defs, open_exercises};

/// Calculator results kept.
const LOG_LIMIT: usize = 50;

/// The scratchpad as it opens: with what the open exercises refuse, to list.
pub fn opened_scratchpad(app: &App) -> Scratch {
    let open = open_exercises(app);
    Scratch {
        refused: refused_names(&open, known_defs(app)),
        open: open.len(),
        ..Scratch::default()
    }
}

pub fn update(app: &mut App, action: Action) {
    let (glyphs, lang) = (app.config.glyphs, app.lang());
    let env = matches!(action, Action::Submit).then(|| lesson_env(app));
    // Asked of the one rule, before anything is computed (see `lesson::open_rule`).
    let refused = match &action {
        Action::Submit => match &app.overlay {
            Some(Overlay::Scratch(s)) => refused_line(app, s.editor.value().trim()),
            _ => None,
        },
        _ => None,
    };
    let App {
        overlay,
        calculations,
        ..
    } = app;
    let Some(Overlay::Scratch(s)) = overlay else {
        return;
    };
    match action {
        Action::Back => *overlay = None,
        Action::Edit(op) => s.editor.apply(op),
        Action::Paste(text) => s.editor.paste(&text),
        Action::History(by) => {
            let current = s.editor.value().to_string();
            let entry = if by < 0 {
                calculations.older(&current)
            } else {
                calculations.newer()
            };
            if let Some(text) = entry.map(str::to_string) {
                s.editor.set(&text);
            }
        }
        Action::Submit => {
            let line = s.editor.value().trim().to_string();
            let Some(env) = &env else { return };
            if line.is_empty() {
                return;
            }
            calculations.push(&line);
            let result = match refused {
                Some(why) => Err(why.get(lang).to_string()),
                None => calculate(&line, env, lang),
            };
            let result = result.map(|(v, notes)| {
                let text = v.pretty();
                let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
                lines.extend(
                    notes
                        .into_iter()
                        .map(|n| notice::SCRATCH_NOTE.fill(lang, &[("note", &n)])),
                );
                match glyphs {
                    Glyphs::Unicode => lines,
                    Glyphs::Ascii => lines.iter().map(|l| ascii(l)).collect(),
                }
            });
            if s.log.len() == LOG_LIMIT {
                s.log.drain(..1);
            }
            s.log.push((line, result));
            s.editor.clear();
        }
        _ => {}
    }
}

/// Why `line` is not computed while exercises are open, if it is not.
fn refused_line(app: &App, line: &str) -> Option<crate::text::Said> {
    let parsed = parse(line).ok()?;
    refusal(
        &open_exercises(app),
        known_defs(app),
        &parsed,
        Tool::Scratchpad,
    )
}

/// SQUAD's tangents as the explorer's formula names them, a1, a2, … (the selected
/// method's, else the first SQUAD's shown), where no name of that spelling is set.
fn set_tangents(env: &mut Env, x: &crate::tui::explorer::Explorer) {
    let tangents = |m| {
        x.tracks
            .get(m)
            .and_then(|t| t.sampled.as_ref().ok())
            .map(|s| s.spline.tangents())
            .filter(|a| !a.is_empty())
    };
    let shown = tangents(x.selected).or_else(|| x.methods.iter().find_map(|&m| tangents(m)));
    for (i, a) in shown.into_iter().flatten().enumerate() {
        let name = format!("a{}", i + 1);
        if env.get(&name).is_none() {
            env.set(name, crate::expr::Value::Quat(*a));
        }
    }
}

/// The names a calculation can use: the open lesson's params (at their values) and defs.
struct LessonEnv {
    env: Env,
    defs: Option<crate::lesson::context::Defs>,
}

fn lesson_env(app: &App) -> LessonEnv {
    match &app.sheet {
        Sheet::Lesson(view) => match app.courses.get(view.course) {
            Some(c) => {
                let mut env = param_env(&c.lesson.params, &view.values);
                // The explorer's keys as its screen names them, q1, q2, … (a lesson's own
                // name of that spelling wins): ordinary entries, like the params.
                let keys = view.explorer.as_ref().and_then(|x| x.keys.as_ref().ok());
                for (i, k) in keys.into_iter().flatten().enumerate() {
                    let name = format!("q{}", i + 1);
                    if env.get(&name).is_none() {
                        env.set(name, crate::expr::Value::Quat(*k));
                    }
                }
                if let Some(x) = &view.explorer {
                    set_tangents(&mut env, x);
                }
                LessonEnv {
                    env,
                    defs: c.defs.as_ref().ok().cloned(),
                }
            }
            None => LessonEnv {
                env: Env::new(),
                defs: None,
            },
        },
        Sheet::Explorer(f) => {
            // The free explorer's keys, as q1, q2, … (as on screen and in the lessons)
            let mut env = Env::new();
            for (i, k) in f.keys.iter().enumerate() {
                env.set(format!("q{}", i + 1), crate::expr::Value::Quat(k.quat()));
            }
            set_tangents(&mut env, &f.explorer);
            LessonEnv { env, defs: None }
        }
        Sheet::Map => LessonEnv {
            env: Env::new(),
            defs: None,
        },
    }
}

/// The value of `line`, and notes on what it may not mean as typed (`rot_z(90)` in radians).
/// Errors and notes are in `lang`.
fn calculate(
    line: &str,
    env: &LessonEnv,
    lang: Lang,
) -> Result<(crate::expr::Value, Vec<String>), String> {
    let render = |e: ExprError| e.render(line).get(lang).to_string();
    let parsed = parse(line).map_err(render)?;
    let names: Vec<String> = env
        .env
        .names()
        .map(str::to_string)
        .chain(env.defs.iter().flat_map(|d| d.names().map(str::to_string)))
        .collect();
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    let (parsed, read) = resolve(line, &parsed, &names);
    let notes = read
        .iter()
        .chain(&radian_notes(&parsed))
        .map(|n| n.get(lang).to_string())
        .collect();
    let (expanded, uses_defs) = match &env.defs {
        Some(d) => (
            d.expand(&parsed).map_err(render)?,
            parsed.variables().iter().any(|(n, _)| d.contains(n)),
        ),
        None => (parsed, false),
    };
    // An error inside a def's expansion has no place in the typed line: no caret then.
    eval(&expanded, &env.env).map(|v| (v, notes)).map_err(|e| {
        if uses_defs {
            e.message.get(lang).to_string()
        } else {
            render(e)
        }
    })
}
