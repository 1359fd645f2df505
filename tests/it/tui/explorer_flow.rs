//! Issue 17's explorer and flow items, on the shipped lessons as a student meets them:
//! the formula and a plot with room at 80x24, the explorer kept when a step is left, Tab's
//! order, the answer history and last feedback across a restart, the key bar, the hint key
//! named for the context, a stale "not graded" block cleared, counterexamples in degrees.

use crate::common;

use gimbal::lesson::course::load;
use gimbal::tui::app::{App, Sheet};
use gimbal::tui::keys::{Context, context};
use std::path::Path;

fn shipped(progress: &Path) -> App {
    let (courses, errors) = load(None);
    assert!(errors.is_empty(), "{errors:?}");
    common::app_with(courses, progress, common::config())
}

fn fresh() -> (tempfile::TempDir, App) {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let app = shipped(&dir.path().join("p.toml"));
    (dir, app)
}

fn at(script: &str) -> (tempfile::TempDir, App) {
    let (dir, mut app) = fresh();
    common::keys(&mut app, script);
    (dir, app)
}

#[test]
fn m_shows_the_formula_at_80x24() {
    let (_d, mut app) = at("<open slerp/explore> Esc");
    let before = common::screen(&app, 80, 24);
    assert!(!before.contains("LERP = (1 − t) q1 + t q2"), "{before}");
    common::keys(&mut app, "m");
    let after = common::screen(&app, 80, 24);
    assert!(after.contains("LERP = (1 − t) q1 + t q2"), "{after}");
    assert!(after.contains("  LERP = <"), "{after}");
    insta::assert_snapshot!("explorer_formula_80x24", after);
    insta::assert_snapshot!("explorer_formula_120x40", common::screen(&app, 120, 40));
}

/// Rows of plotted lines between the plot's legend and its axis.
fn plot_rows(screen: &str) -> usize {
    let lines: Vec<&str> = screen.lines().collect();
    let legend = lines
        .iter()
        .rposition(|l| l.contains("dθ/ds: ~ LERP") || l.contains("~LERP oSLERP"))
        .expect("the plot's legend");
    let axis = lines
        .iter()
        .rposition(|l| l.contains("└──"))
        .expect("the plot's axis");
    axis - legend - 1
}

#[test]
fn the_plot_has_room_for_slerps_staircase_at_80x24() {
    let (_d, app) = at("<open squad/explore> Esc");
    let screen = common::screen(&app, 80, 24);
    assert!(plot_rows(&screen) >= 6, "{screen}");
    let big = common::screen(&app, 120, 40);
    assert!(plot_rows(&big) >= 10, "{big}");
}

fn readout(app: &App) -> String {
    common::screen(app, 80, 24)
}

#[test]
fn the_explorer_is_kept_when_the_step_is_left() {
    let set = "<open slerp/explore> Esc Right Right Right m f Up";
    let (_d, mut app) = at(set);
    let kept = |screen: &str| {
        screen.contains("s 0.060")
            && screen.contains("shortest path on")
            && screen.contains("paused 1/s")
            && screen.contains("LERP = (1 − t)")
    };
    assert!(kept(&readout(&app)), "{}", readout(&app));
    // Another step and back.
    common::keys(&mut app, "PgDn PgUp");
    assert!(kept(&readout(&app)), "{}", readout(&app));
    // The map and back, and another lesson in between.
    common::keys(&mut app, "Esc <open lerp> Esc <open slerp/explore>");
    assert!(kept(&readout(&app)), "{}", readout(&app));
    // Playing goes on playing.
    common::keys(&mut app, "Esc Space PgDn PgUp");
    assert!(app.playing());
    // The keys come from the lesson's sliders, which the lesson keeps too.
    let (_d, mut app) = at("<open slerp/explore> Esc BackTab Right");
    let turned = readout(&app);
    assert!(turned.contains("key 1: angle about z =   15°"), "{turned}");
    common::keys(&mut app, "Esc <open slerp/explore>");
    assert!(readout(&app).contains("key 1: angle about z =   15°"));
}

#[test]
fn the_free_explorer_is_kept_and_esc_never_quits() {
    let (_d, mut app) = at("x");
    if context(&app) != Context::FreeClock {
        common::keys(&mut app, "Tab");
    }
    common::keys(&mut app, "Right Right Right");
    let Sheet::Explorer(f) = &app.sheet else {
        panic!("the free explorer")
    };
    let s = f.explorer.clock.s;
    assert!(s > 0.0);
    common::keys(&mut app, "Esc Esc Esc");
    assert!(!app.quit && matches!(app.sheet, Sheet::Map));
    common::keys(&mut app, "x");
    let Sheet::Explorer(f) = &app.sheet else {
        panic!("the free explorer")
    };
    assert_eq!(f.explorer.clock.s, s);
}

#[test]
fn tab_goes_answer_parameters_explorer_camera() {
    let (_d, mut app) = at("<open slerp/explore>");
    let mut seen = vec![context(&app)];
    for _ in 0..4 {
        common::keys(&mut app, "Tab");
        seen.push(context(&app));
    }
    assert_eq!(
        seen,
        [
            Context::Answer,
            Context::Params,
            Context::Explorer,
            Context::Camera,
            Context::Answer
        ]
    );
    let screen = common::screen(&app, 80, 24);
    assert!(screen.contains("Parameters · Tab: turn them"), "{screen}");
}

#[test]
fn history_and_feedback_survive_a_restart() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let progress = dir.path().join("p.toml");
    let mut app = shipped(&progress);
    common::keys(
        &mut app,
        "<open slerp/short-speed> \"1\" Enter <C-u> \"2\" Enter",
    );
    drop(app);
    let mut app = shipped(&progress);
    common::keys(&mut app, "<open slerp/short-speed>");
    // The box starts empty; the verdict names the answer it was about, and ↑ puts it back.
    let screen = common::screen(&app, 80, 24);
    assert!(!screen.contains("› 2"), "{screen}");
    assert!(screen.contains("✗ Not right."), "{screen}");
    assert!(
        screen.contains("About your last answer, from before: 2"),
        "{screen}"
    );
    common::keys(&mut app, "Up");
    let last = common::screen(&app, 80, 24);
    assert!(last.contains("› 2"), "{last}");
    common::keys(&mut app, "Up");
    let older = common::screen(&app, 80, 24);
    assert!(older.contains("› 1"), "{older}");
    // Each exercise has its own history.
    common::keys(&mut app, "<open slerp/slerp-theta> Up");
    let other = common::screen(&app, 80, 24);
    assert!(!other.contains("› 1") && !other.contains("› 2"), "{other}");
}

#[test]
fn the_key_bar_says_what_tab_does_while_typing() {
    let (_d, app) = at("<open slerp/short-speed>");
    let screen = common::screen(&app, 80, 24);
    let bar = screen.lines().last().expect("a status bar");
    assert!(bar.contains("Tab panel"), "{bar}");
    assert!(!bar.contains('…'), "{bar}");
}

#[test]
fn the_hint_key_is_named_for_the_context() {
    let (_d, app) = at("<open slerp/short-speed> <C-s>");
    let typing = common::screen(&app, 80, 24);
    assert!(typing.contains("(Ctrl-T gives a hint)"), "{typing}");
    let (_d, app) = at("<open slerp/short-speed> Esc S");
    let commands = common::screen(&app, 80, 24);
    assert!(commands.contains("(t gives a hint)"), "{commands}");
}

#[test]
fn a_not_graded_block_goes_when_the_text_changes() {
    let (_d, mut app) = at("<open slerp/short-speed> \"angle_between(i, j)\" Enter");
    assert!(common::screen(&app, 80, 24).contains("Not graded, not counted"));
    // Moving the cursor keeps it: it is still about this text.
    common::keys(&mut app, "Left");
    assert!(common::screen(&app, 80, 24).contains("Not graded, not counted"));
    common::keys(&mut app, "End \"+1\"");
    let screen = common::screen(&app, 80, 24);
    assert!(!screen.contains("Not graded"), "{screen}");
    assert!(
        screen.contains("interpreted as angle_between(i, j) + 1"),
        "{screen}"
    );
}

#[test]
fn a_counterexample_is_given_in_degrees() {
    let (_d, app) = at("<open axis-rotations/rz-entry-formula> \"point(1, theta, 0)\" Enter");
    let screen = common::screen(&app, 120, 40);
    let at = screen
        .split("differs from the answer at θ = ")
        .nth(1)
        .expect("a counterexample");
    let value = at.split(':').next().unwrap_or_default();
    assert!(value.ends_with('°'), "{screen}");
}

#[test]
fn a_matrix_built_from_drawn_data_opens_a_grid_and_the_text_keeps_lines() {
    let (_d, app) = at("<open translation/t-matrix>");
    assert_eq!(context(&app), Context::Grid);
    let screen = common::screen(&app, 80, 24);
    let text = screen
        .lines()
        .skip(1)
        .take_while(|l| !l.contains("} shows more text"))
        .count();
    assert!(text >= 2, "{screen}");
}

#[test]
fn a_reset_lesson_opens_as_new() {
    let (_d, mut app) = at(
        "<open slerp/explore> Esc Right m BackTab Right Esc <open slerp/short-speed> \"1\" Enter Esc Esc",
    );
    let slerp = app
        .courses
        .iter()
        .position(|c| c.lesson.id == "slerp")
        .expect("the SLERP lesson");
    app.map.selected = slerp;
    common::keys(&mut app, "r y <open slerp/explore>");
    let screen = readout(&app);
    assert!(screen.contains("s 0.000"), "{screen}");
    assert!(screen.contains("key 1: angle about z =    0°"), "{screen}");
    common::keys(&mut app, "<open slerp/short-speed> Up");
    let screen = readout(&app);
    assert!(!screen.contains("› 1") && !screen.contains("✗"), "{screen}");
}

/// Issue 27: the scratchpad knows what the explorer's screen names: its keys q1, q2 and
/// the step's params (a1, a2), and its first line is whole.
#[test]
fn the_scratchpad_knows_the_explorers_names() {
    let (_d, app) = at("<open slerp/explore> Esc : q 1 Enter a 2 Enter");
    let screen = common::screen(&app, 80, 24);
    let Some(gimbal::tui::app::Overlay::Scratch(s)) = &app.overlay else {
        panic!("the scratchpad is open: {screen}")
    };
    assert!(
        s.log.iter().all(|(_, r)| r.is_ok()),
        "{:?}\n{screen}",
        s.log
    );
}

/// Issue 27: SQUAD's formula writes `r = slerp(a1, a2, t)`; the scratchpad knows those
/// tangents too, as the explorer computes them.
#[test]
fn the_scratchpad_knows_squads_tangents() {
    let (_d, app) = at("<open squad/explore> Esc : a 2 Enter a 4 Enter");
    let screen = common::screen(&app, 80, 24);
    let Some(gimbal::tui::app::Overlay::Scratch(s)) = &app.overlay else {
        panic!("the scratchpad is open: {screen}")
    };
    assert_eq!(s.log.len(), 2, "{:?}", s.log);
    assert!(
        s.log.iter().all(|(_, r)| r.is_ok()),
        "{:?}\n{screen}",
        s.log
    );
}

#[test]
fn a_notice_wider_than_the_screen_is_read_whole_above_the_last_row() {
    // Three wrong tries, then the solution: the notice says what now counts, in full.
    let (_d, app) =
        at("<open shear/angle> \"py*tan(theta)\" Enter \"px\" Enter \"py\" Enter <C-s>");
    for (w, h) in [(80, 24), (60, 18)] {
        let screen = common::screen(&app, w, h);
        let rows: Vec<&str> = screen.lines().collect();
        let last = rows.len() - 1;
        let notice: String = rows[last - 2..]
            .iter()
            .map(|r| r.trim())
            .collect::<Vec<_>>()
            .join(" ");
        assert!(notice.contains("• Solution shown."), "{w}x{h}:\n{screen}");
        assert!(
            notice.contains("counts as solved after the solution.") && !notice.contains('…'),
            "{w}x{h}:\n{screen}"
        );
        assert_eq!(rows.len(), usize::from(h), "{screen}");
    }
}
