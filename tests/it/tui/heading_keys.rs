//! A panel's heading that names the keys leading to it tells the truth from wherever the
//! focus is (issue 17): pressing the keys the Parameters heading names ("Tab", "Shift-Tab",
//! "Esc", "Tab Tab") gives the parameters the keys, and the same for the explorer's
//! heading, at 80x24 and 120x40, in steps with and without an explorer or an answer.

use crate::common;

use gimbal::lesson::course::load;
use gimbal::tui::app::{App, Sheet};
use gimbal::tui::lesson::Focus;

fn fresh(script: &str) -> (tempfile::TempDir, App) {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let (courses, errors) = load(None);
    assert!(errors.is_empty(), "{errors:?}");
    let mut app = common::app_with(courses, &dir.path().join("p.toml"), common::config());
    common::keys(&mut app, script);
    (dir, app)
}

fn focus(app: &App) -> Focus {
    match &app.sheet {
        Sheet::Lesson(l) => l.focus,
        _ => panic!("not in a lesson"),
    }
}

/// The keys a heading names before `what` (`Parameters · Tab Tab: turn them`), in the
/// replay syntax; `None` when the heading names none (its panel has the keys).
fn named_keys(screen: &str, heading: &str, what: &str) -> Option<String> {
    let line = screen
        .lines()
        .find(|l| l.contains(&format!("{heading} · ")))?;
    let note = line.split(&format!("{heading} · ")).nth(1)?;
    let keys = note
        .split(&format!(": {what}"))
        .next()
        .filter(|_| note.contains(what))?;
    Some(
        keys.split(' ')
            .map(|k| if k == "Shift-Tab" { "BackTab" } else { k })
            .collect::<Vec<_>>()
            .join(" "),
    )
}

#[test]
fn the_keys_a_heading_names_lead_to_its_panel() {
    let mut checked = 0;
    for step in [
        "squad/explore",
        "squad/printed-motion",
        "squad/bend",
        "squad/even",
    ] {
        for (w, h) in [(80, 24), (120, 40)] {
            for tabs in 0..4 {
                let setup = format!("<open {step}>{}", " Tab".repeat(tabs));
                let (_d, app) = fresh(&setup);
                let screen = common::screen(&app, w, h);
                for (heading, what, target) in [
                    ("Parameters", "turn them", Focus::Params),
                    ("Explorer", "explorer", Focus::Explorer),
                ] {
                    let Some(keys) = named_keys(&screen, heading, what) else {
                        continue;
                    };
                    let (_e, mut moved) = fresh(&setup);
                    common::keys(&mut moved, &keys);
                    assert_eq!(
                        focus(&moved),
                        target,
                        "{step} {w}x{h} after {setup:?}: {heading} says {keys:?}\n{screen}"
                    );
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 20, "only {checked} headings named keys");
}

/// The case: in an explorer step with the explorer focused, Tab leads to the
/// camera, so the parameters' heading does not say Tab.
#[test]
fn with_the_explorer_focused_the_parameters_do_not_say_tab() {
    let (_d, app) = fresh("<open squad/explore> Esc");
    assert_eq!(focus(&app), Focus::Explorer);
    for (w, h) in [(80, 24), (120, 40)] {
        let screen = common::screen(&app, w, h);
        assert_eq!(
            named_keys(&screen, "Parameters", "turn them").as_deref(),
            Some("BackTab"),
            "{screen}"
        );
    }
}
