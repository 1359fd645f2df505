//! Putting an app together: the lessons, the progress file, the drawing settings.

use std::path::{Path, PathBuf};

use super::app::{App, Config};
use super::caps::Caps;
use super::course::load;
use super::explorer::clock::clamp_fps;
use crate::progress::{Store, now};

/// The configuration for drawing with `caps`, stamping events with the system clock,
/// animating at `fps` frames per second.
pub fn config(caps: &Caps, fps: u32) -> Config {
    Config {
        glyphs: caps.glyphs(),
        wireframe: caps.wireframe(),
        colors: caps.colors,
        lang: caps.lang.clone(),
        clock: now,
        fps: clamp_fps(fps),
        background: caps.background,
    }
}

/// The app over the lessons in `lessons` (the shipped ones when `None`) and the
/// progress kept at `progress`. Fails only when the progress file cannot be used.
pub fn open(lessons: Option<&Path>, progress: PathBuf, config: Config) -> Result<App, String> {
    let (courses, errors) = load(lessons);
    let (store, warning) = Store::open(progress).map_err(|e| e.to_string())?;
    Ok(App::new(courses, errors, store, warning, config))
}
