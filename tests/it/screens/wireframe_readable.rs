//! The wireframe reads as a student sees it: it keeps its rows while an answer is typed at
//! 80x24, fills its panel on a large terminal, and the ghost differs from the model in its
//! cells, not only in colour.

use crate::common;

use common::{app, keys, screen};
use gimbal::tui::wireframe::{Canvas, Mode, Model, OrbitCamera, Scene};
use glam::{DMat4, DVec3};
use ratatui::{buffer::Buffer, layout::Rect};

/// A wrong 4x4 answer typed in the grid: the tallest exercise panel of the reference lesson.
const WRONG_GRID: &str = r#"<open rotation-z/matrix> "0.866" Tab "0.5" Tab "0" Tab "0" Tab "-0.5" Tab "0.866" Tab "0" Tab "0" Tab "0" Tab "0" Tab "1" Tab "0" Tab "0" Tab "0" Tab "0" Tab "1" Enter"#;

fn is_braille(c: char) -> bool {
    ('\u{2801}'..='\u{28FF}').contains(&c)
}

/// The screen's rows as characters, the row of the wireframe's heading and the column
/// where the panel starts.
fn panel(script: &str, (w, h): (u16, u16)) -> (Vec<Vec<char>>, usize, usize) {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut a = app(&dir.path().join("progress.toml"));
    keys(&mut a, script);
    let rows: Vec<Vec<char>> = screen(&a, w, h)
        .lines()
        .map(|l| l.chars().collect())
        .collect();
    let (row, col) = rows
        .iter()
        .enumerate()
        .find_map(|(y, r)| {
            let text: String = r.iter().collect();
            let at = text.find("─ Wireframe")?;
            Some((y, text[..at].chars().count()))
        })
        .expect("a wireframe panel");
    (rows, row, col)
}

/// The rows below the heading that belong to the panel: up to the next heading across
/// its columns (the exercise's) or the status line.
fn panel_rows(rows: &[Vec<char>], heading: usize, col: usize) -> std::ops::Range<usize> {
    let end = (heading + 1..rows.len() - 1)
        .find(|&y| rows[y].iter().skip(col).any(|&c| c == '─'))
        .unwrap_or(rows.len() - 1);
    heading + 1..end
}

/// The first and last rows of `range` with Braille dots in the panel's columns.
fn drawn_span(rows: &[Vec<char>], range: std::ops::Range<usize>, col: usize) -> usize {
    let drawn: Vec<usize> = range
        .filter(|&y| rows[y].iter().skip(col).any(|&c| is_braille(c)))
        .collect();
    match (drawn.first(), drawn.last()) {
        (Some(a), Some(b)) => b - a + 1,
        _ => 0,
    }
}

#[test]
fn the_drawing_keeps_its_rows_with_the_answer_open_at_80x24() {
    let (rows, heading, col) = panel(WRONG_GRID, (80, 24));
    let text: Vec<String> = rows.iter().map(|r| r.iter().collect()).collect();
    let screen = text.join("\n");
    let range = panel_rows(&rows, heading, col);
    // The panel runs from its heading to the status line; the exercise sits under the text.
    assert!(
        range.len() + 1 >= usize::from(gimbal::tui::lesson::view::MIN_SCENE_ROWS),
        "{} rows:\n{screen}",
        range.len()
    );
    assert!(
        text.iter().any(|l| l.starts_with("─ ▶ Exercise")),
        "{screen}"
    );
    let span = drawn_span(&rows, range, col);
    assert!(span >= 12, "the drawing spans {span} rows:\n{screen}");
}

#[test]
fn the_drawing_spans_most_of_its_panel_at_200x60() {
    let (rows, heading, col) = panel("<open rotation-z/matrix> Esc", (200, 60));
    let range = panel_rows(&rows, heading, col);
    let panel_h = range.len();
    let span = drawn_span(&rows, range, col);
    let screen: Vec<String> = rows.iter().map(|r| r.iter().collect()).collect();
    assert!(
        panel_h >= 30 && span * 4 >= panel_h * 3,
        "the drawing spans {span} of {panel_h} rows:\n{}",
        screen.join("\n")
    );
}

/// The cells of `scene` drawn without colours on a 40x20 canvas.
fn cells(scene: &Scene, mode: Mode) -> Vec<String> {
    let mut canvas = Canvas::new(40, 20, mode);
    scene.draw(&OrbitCamera::default(), &mut canvas, false);
    let area = Rect::new(0, 0, 40, 20);
    let mut buf = Buffer::empty(area);
    canvas.render(area, &mut buf);
    buf.content()
        .iter()
        .map(|c| c.symbol().to_string())
        .collect()
}

#[test]
fn ghost_and_model_differ_in_their_cells_without_colour() {
    for name in ["cube", "letter_f", "plane"] {
        let model = Model::by_name(name).expect("a model");
        let alone = Scene::new(model.clone());
        // The ghost where the model was; the model itself moved far out of view.
        let ghost = Scene {
            ghost: true,
            transform: DMat4::from_translation(DVec3::new(0.0, 0.0, 1000.0)),
            ..Scene::new(model)
        };
        for mode in [Mode::Braille, Mode::Ascii] {
            let (a, g) = (cells(&alone, mode), cells(&ghost, mode));
            let inked = |s: &String| s != " ";
            let (model_cells, ghost_cells) = (
                a.iter().filter(|s| inked(s)).count(),
                g.iter().filter(|s| inked(s)).count(),
            );
            assert!(model_cells > 10 && ghost_cells > 10, "{name} {mode:?}");
            let same = a.iter().zip(&g).filter(|(x, y)| inked(x) && x == y).count();
            // Dotted against solid and doubled strokes: few cells look alike.
            assert!(
                same * 5 < ghost_cells,
                "{name} {mode:?}: {same} of {ghost_cells} ghost cells look like the model's"
            );
        }
    }
}

/// The columns of `rows` (from `col`, within `range`) that hold Braille dots.
fn drawn_columns(rows: &[Vec<char>], range: std::ops::Range<usize>, col: usize) -> usize {
    let width = rows.iter().map(Vec::len).max().unwrap_or(0);
    let drawn: Vec<usize> = (col..width)
        .filter(|&x| {
            range
                .clone()
                .any(|y| rows[y].get(x).is_some_and(|&c| is_braille(c)))
        })
        .collect();
    match (drawn.first(), drawn.last()) {
        (Some(a), Some(b)) => b - a + 1,
        _ => 0,
    }
}

/// At 60x18 every step with a wireframe shows a picture of at least 20x8 cells: beside
/// the text, or on its own page after F2 (which the key bar names); and something of
/// at least 10x5 cells is drawn in it.
#[test]
fn every_wireframe_is_at_least_20x8_at_60x18() {
    let (courses, errors) = gimbal::lesson::course::load(None);
    assert!(errors.is_empty(), "{errors:?}");
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut a = common::app_with(
        courses.clone(),
        &dir.path().join("p.toml"),
        common::config(),
    );
    for c in &courses {
        for s in c.lesson.steps.iter().filter(|s| s.wireframe.is_some()) {
            keys(&mut a, &format!("<open {}/{}>", c.lesson.id, s.id));
            if a.lesson()
                .is_some_and(|v| v.focus == gimbal::tui::lesson::Focus::Answer)
            {
                keys(&mut a, "Esc");
            }
            let mut text = screen(&a, 60, 18);
            if !text.contains("─ Wireframe") {
                let bar = text.lines().last().unwrap_or_default().to_string();
                assert!(bar.contains("F2 page"), "{}/{}: {bar}", c.lesson.id, s.id);
                keys(&mut a, "<F2>");
                text = screen(&a, 60, 18);
            }
            let rows: Vec<Vec<char>> = text.lines().map(|l| l.chars().collect()).collect();
            let (heading, col) = rows
                .iter()
                .enumerate()
                .find_map(|(y, r)| {
                    let line: String = r.iter().collect();
                    let at = line.find("─ Wireframe")?;
                    Some((y, line[..at].chars().count()))
                })
                .unwrap_or_else(|| panic!("{}/{}: no wireframe:\n{text}", c.lesson.id, s.id));
            let range = panel_rows(&rows, heading, col);
            let (panel_w, panel_h) = (60 - col, range.len());
            let (h, w) = (
                drawn_span(&rows, range.clone(), col),
                drawn_columns(&rows, range, col),
            );
            assert!(
                panel_w >= 20 && panel_h >= 8 && h >= 5 && w >= 10,
                "{}/{}: a {w}x{h} drawing in a {panel_w}x{panel_h} panel:\n{text}",
                c.lesson.id,
                s.id
            );
            // Back to the first page for the next step (F2 is counted modulo PAGE_CYCLE).
            while a.lesson().is_some_and(|v| v.page != 0) {
                keys(&mut a, "<F2>");
            }
        }
    }
}
