//! What a student reads with an exercise open at 60x18, 80x24 and 120x40 (English, Korean,
//! ASCII without colour): F2 turns each step's pages (the explorer's own page with its
//! readout whole and the speed plot's legend, the text alone for a derivation, and back),
//! the explorer's readout scrolls, Rodrigues' (1 − cos θ) sym(a) has its symbolic form, a
//! value panel too short says what it leaves out, and an exercise panel too tall keeps the
//! answer line and the latest parts.

use crate::common;

use common::{app_with, config, keys, screen};
use gimbal::lesson::course::load;
use gimbal::tui::app::{App, Config};
use gimbal::tui::formula::Glyphs;
use gimbal::tui::lesson::Focus;
use gimbal::tui::wireframe::Mode;

const SIZES: [(u16, u16); 3] = [(60, 18), (80, 24), (120, 40)];

/// English, Korean, and ASCII without colours, by name.
fn looks() -> [(&'static str, Config); 3] {
    [
        ("en", config()),
        (
            "ko",
            Config {
                lang: "ko".into(),
                ..config()
            },
        ),
        (
            "ascii",
            Config {
                glyphs: Glyphs::Ascii,
                wireframe: Mode::Ascii,
                colors: false,
                ..config()
            },
        ),
    ]
}

fn app_after(config: Config, script: &str) -> (App, tempfile::TempDir) {
    let (courses, errors) = load(None);
    assert!(errors.is_empty(), "{errors:?}");
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut a = app_with(courses, &dir.path().join("progress.toml"), config);
    keys(&mut a, script);
    (a, dir)
}

/// The rows above the exercise panel's heading (all rows without one).
fn rows_above_exercise(text: &str) -> Vec<&str> {
    text.lines()
        .skip(1)
        .take_while(|l| {
            !l.contains("Exercise ·") && !l.contains("문제 ·") && !l.contains("Exercise -")
        })
        .collect()
}

#[test]
fn the_explorer_page_shows_the_readout_whole_and_the_plot_with_its_legend() {
    for (look, cfg) in looks() {
        for (w, h) in SIZES {
            let (a, _dir) = app_after(cfg.clone(), "<open lerp/explore> <F2>");
            assert_eq!(
                a.lesson().map(|v| v.focus),
                Some(Focus::Answer),
                "F2 keeps typing"
            );
            let text = screen(&a, w, h);
            let name = format!("explorer_page_{look}_{w}x{h}");
            // The legend names the glyphs, the formula and its numbers are there, and the
            // readout is cut nowhere: the exercise and the plot share the screen with it.
            assert!(
                text.contains("~LERP oSLERP") || text.contains("~ LERP  o SLERP"),
                "{name}: the legend\n{text}"
            );
            assert!(text.contains("SLERP = "), "{name}: the formula\n{text}");
            let speed = if look == "ascii" {
                "dtheta/ds:"
            } else {
                "dθ/ds:"
            };
            assert!(text.contains(speed), "{name}: the speeds\n{text}");
            assert!(
                !text.contains("more lines: F2"),
                "{name}: still cut\n{text}"
            );
            assert!(!text.contains("Wireframe"), "{name}\n{text}");
            insta::assert_snapshot!(name, text);
        }
    }
}

#[test]
fn the_lessons_page_names_f2_where_the_readout_is_cut() {
    let (a, _dir) = app_after(config(), "<open squad/explore>");
    let text = screen(&a, 60, 18);
    assert!(text.contains("↓ 24 more lines: F2"), "{text}");
    let (a, _dir) = app_after(
        Config {
            lang: "ko".into(),
            ..config()
        },
        "<open squad/explore>",
    );
    let text = screen(&a, 60, 18);
    assert!(text.contains("줄 더: F2"), "{text}");
}

#[test]
fn the_readout_scrolls_on_the_explorer_page_and_stops_at_its_ends() {
    let (mut a, _dir) = app_after(config(), "<open squad/explore> <F2> Esc ] ] ]");
    let text = screen(&a, 60, 18);
    assert!(text.contains("↑ 3 more lines above: ["), "{text}");
    assert!(text.contains("more lines: ] scrolls"), "{text}");
    // Scrolled past the end, the last lines are shown (as far as the narrowest readout
    // has lines: at 60x18 that is the end), and `[` back to the top shows the first.
    keys(&mut a, &"] ".repeat(40));
    let end = screen(&a, 60, 18);
    assert!(!end.contains("] scrolls"), "the end is shown\n{end}");
    assert!(end.contains("SQUAD = <"), "the last line\n{end}");
    keys(&mut a, &"[ ".repeat(40));
    assert!(!screen(&a, 60, 18).contains("above: ["), "back at the top");
    insta::assert_snapshot!("explorer_page_scrolled_en_60x18", text);
}

#[test]
fn f2_turns_the_pages_and_comes_back() {
    // An explorer step: both, the explorer's page, the text alone, both.
    for script in ["<open lerp/explore>", "<open rodrigues/vector-formula>"] {
        for (w, h) in [(60, 18), (80, 24)] {
            let (mut a, _dir) = app_after(config(), script);
            let first = screen(&a, w, h);
            let mut seen = Vec::new();
            for _ in 0..3 {
                keys(&mut a, "<F2>");
                seen.push(screen(&a, w, h));
                if seen.last() == Some(&first) {
                    break;
                }
            }
            assert_eq!(
                seen.last(),
                Some(&first),
                "{script} {w}x{h}: back to the first page"
            );
            assert!(
                seen.iter().any(|s| !s.contains("─ Parameters")
                    && !s.contains("─ Values")
                    && !s.contains("─ Interpolation")
                    && !s.contains("Wireframe")
                    && !s.contains("Explorer")),
                "{script} {w}x{h}: a page with the text alone:\n{}",
                seen.join("\n")
            );
        }
    }
}

/// The derivations of Rodrigues (lesson 09) and of quaternion → matrix (lesson 12), with
/// their exercises open: F2 from the answer box reaches the text alone, at least 8 rows of
/// it (or all of it), and typing still goes to the answer.
#[test]
fn the_derivations_read_with_the_exercise_open() {
    let steps = [
        "rodrigues/vector-formula",
        "rodrigues/closed-form",
        "quaternion-matrix/entries-22-33",
        "quaternion-matrix/pair-12",
        "quaternion-matrix/unit-reduction",
    ];
    for (look, cfg) in looks() {
        for (w, h) in [(60, 18), (80, 24)] {
            for step in steps {
                let (mut a, _dir) = app_after(cfg.clone(), &format!("<open {step}>"));
                assert_eq!(a.lesson().map(|v| v.focus), Some(Focus::Answer), "{step}");
                let mut best = 0;
                for _ in 0..3 {
                    let text = screen(&a, w, h);
                    let above = rows_above_exercise(&text);
                    let alone = !text.contains("─ Values")
                        && !text.contains("- Values")
                        && !text.contains("Parameters")
                        && !text.contains("Wireframe")
                        && !text.contains("매개변수");
                    if alone {
                        let filled = above.iter().filter(|l| !l.trim().is_empty()).count();
                        let whole =
                            !text.contains("shows more text") && !text.contains("뒷부분 보기");
                        assert!(
                            filled >= 8 || whole,
                            "{look} {w}x{h} {step}: {filled} rows of text\n{text}"
                        );
                        best = filled.max(1);
                    }
                    keys(&mut a, "<F2>");
                }
                assert!(
                    best > 0,
                    "{look} {w}x{h} {step}: no page with the text alone"
                );
                // Still typing: a letter goes to the answer (its line, or its grid's cell).
                keys(&mut a, "z");
                let answer = a.lesson().and_then(|v| v.answer.as_ref());
                let typed = answer.is_some_and(|ans| {
                    ans.line.value() == "z"
                        || ans
                            .grid
                            .as_ref()
                            .is_some_and(|g| g.cells.iter().any(|c| c.value() == "z"))
                });
                assert!(typed, "{look} {w}x{h} {step}: typed into the answer");
            }
        }
    }
}

#[test]
fn rodrigues_third_term_has_its_symbolic_form() {
    for (look, cfg) in looks() {
        for (w, h) in SIZES {
            let (a, _dir) = app_after(cfg.clone(), "<open rodrigues/closed-form> Esc s ]");
            let text = screen(&a, w, h);
            let name = format!("symbolic_sym_term_{look}_{w}x{h}");
            let form = if look == "ascii" {
                "(1 - cos theta) [  ax^2  ax ay  ax az ]"
            } else {
                "(1 − cos θ) ⎡   ax²  ax ay  ax az ⎤"
            };
            assert!(text.contains(form), "{name}\n{text}");
            assert!(
                !text.contains("0.041"),
                "{name}: numbers in the symbolic mode\n{text}"
            );
            insta::assert_snapshot!(name, text);
        }
    }
}

#[test]
fn a_value_panel_too_short_says_so_in_its_heading() {
    let (a, _dir) = app_after(config(), "<open rodrigues/closed-form> Esc s");
    let text = screen(&a, 60, 18);
    assert!(
        text.contains("─ Values · ↓ 3 more below: ] scrolls"),
        "{text}"
    );
    // With a row free under the values, it says it there, and the heading keeps its note.
    let text = screen(&a, 80, 24);
    assert!(text.contains("─ Values · symbolic (s: numbers)"), "{text}");
    assert!(text.contains("↓ 2 more below: ] scrolls"), "{text}");
}

#[test]
fn a_tall_exercise_panel_keeps_the_answer_line_and_the_latest_hints() {
    for (look, cfg) in looks() {
        let (a, _dir) = app_after(
            cfg,
            r#"<open rodrigues/vector-formula> "x" Enter <C-t> <C-t>"#,
        );
        let text = screen(&a, 60, 18);
        let name = format!("exercise_left_out_{look}_60x18");
        let answer = if look == "ascii" { "> x" } else { "› x" };
        assert!(
            text.lines().any(|l| l == answer),
            "{name}: the answer line\n{text}"
        );
        let (left_out, hint) = match look {
            "ko" => ("앞의 5줄 생략", "힌트 2/2"),
            "ascii" => ("6 earlier lines left out", "Hint 2/2"),
            _ => ("earlier lines left out", "Hint 2/2"),
        };
        assert!(text.contains(left_out), "{name}\n{text}");
        assert!(text.contains(hint), "{name}: the latest hint\n{text}");
        insta::assert_snapshot!(name, text);
    }
}
