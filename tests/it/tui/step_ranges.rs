//! A step that narrows its params' ranges (`ranges`) turns them within those only, shows
//! them on its sliders, and brings a value from another step back inside when entered.

use crate::common;

use common::{keys, screen};

/// The θ value the lesson view holds (the shear's first param), in degrees.
fn theta(a: &gimbal::tui::app::App) -> f64 {
    a.lesson().expect("a lesson view").values[0]
}

#[test]
fn a_narrowed_step_turns_within_its_range_and_takes_values_back_inside() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut a = common::student_screens::app(dir.path(), common::config());
    // Towards 0° turns θ down to 20°, not to the lesson's 10°.
    keys(&mut a, "<open shear/flat> h h h h h h h h h h");
    assert_eq!(theta(&a), 20.0);
    let shot = screen(&a, 80, 24);
    assert!(shot.contains("20° … 90°"), "{shot}");
    // The next step turns θ within 40°..140°: entering it brings 20° up to 40° (Esc leaves
    // its answer box for the sliders).
    keys(&mut a, "n Esc");
    assert_eq!(theta(&a), 40.0);
    assert!(screen(&a, 80, 24).contains("40° … 140°"));
    keys(&mut a, "h");
    assert_eq!(theta(&a), 40.0, "the step's lowest value holds");
    keys(&mut a, "l");
    assert_eq!(theta(&a), 50.0);
}
