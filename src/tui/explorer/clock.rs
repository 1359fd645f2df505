//! The explorer's virtual clock. Time is the global parameter `s ∈ [0, end]` of the key
//! chain, and it moves only by actions — a tick while playing, a frame step, a scrub — never
//! by wall time, so a replay of the same actions shows the same frames.

/// Playback speeds, in units of s (segments) per second of animation.
pub const SPEEDS: [f64; 7] = [0.0625, 0.125, 0.25, 0.5, 1.0, 2.0, 4.0];
/// The speed a new clock plays at: half a segment per second.
pub const DEFAULT_SPEED: usize = 3;
/// How far one scrub moves s: a fiftieth of a segment.
pub const SCRUB_STEP: f64 = 0.02;

use crate::session::host::clamp_fps;

/// Where the animation is and how it moves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clock {
    /// The current s, in `[0, end]`.
    pub s: f64,
    /// The last s: the number of segments.
    pub end: f64,
    /// Ticks advance s.
    pub playing: bool,
    /// Index into [`SPEEDS`].
    pub speed: usize,
}

impl Clock {
    /// Paused at s = 0.
    pub fn new(end: f64) -> Self {
        Clock {
            s: 0.0,
            end: end.max(0.0),
            playing: false,
            speed: DEFAULT_SPEED,
        }
    }

    /// How far s moves in one frame at `fps` frames per second: speed / fps.
    pub fn frame_step(&self, fps: u32) -> f64 {
        self.speed_value() / f64::from(clamp_fps(fps))
    }

    /// One frame of playing at `fps`: s moves on by [`Clock::frame_step`]; at the end it
    /// stops there and pauses. Paused, a tick changes nothing.
    pub fn tick(&mut self, fps: u32) {
        if !self.playing {
            return;
        }
        self.s = on_grid(self.s + self.frame_step(fps));
        if self.s >= self.end {
            self.s = self.end;
            self.playing = false;
        }
    }

    /// Play or pause; playing from the end starts again at 0.
    pub fn toggle(&mut self) {
        self.playing = !self.playing;
        if self.playing && self.s >= self.end {
            self.s = 0.0;
        }
    }

    /// One frame (at `fps`) forwards (`1`) or back (`-1`), paused.
    pub fn step_frame(&mut self, dir: i32, fps: u32) {
        self.playing = false;
        self.move_by(f64::from(dir.signum()) * self.frame_step(fps));
    }

    /// Scrub forwards (`1`) or back (`-1`) by [`SCRUB_STEP`], paused.
    pub fn scrub(&mut self, dir: i32) {
        self.playing = false;
        self.move_by(f64::from(dir.signum()) * SCRUB_STEP);
    }

    /// To the start (`false`) or the end (`true`), paused.
    pub fn jump(&mut self, to_end: bool) {
        self.playing = false;
        self.s = if to_end { self.end } else { 0.0 };
    }

    /// Faster (`1`) or slower (`-1`), within [`SPEEDS`].
    pub fn change_speed(&mut self, dir: i32) {
        let top = SPEEDS.len() - 1;
        self.speed = match dir.signum() {
            1 => (self.speed + 1).min(top),
            -1 => self.speed.saturating_sub(1),
            _ => self.speed,
        };
    }

    /// A new number of segments: s stays where it was, within the new range.
    pub fn set_end(&mut self, end: f64) {
        self.end = end.max(0.0);
        self.s = self.s.clamp(0.0, self.end);
    }

    /// The playback speed in segments per second.
    pub fn speed_value(&self) -> f64 {
        SPEEDS[self.speed.min(SPEEDS.len() - 1)]
    }

    fn move_by(&mut self, ds: f64) {
        self.s = on_grid(self.s + ds).clamp(0.0, self.end);
    }
}

/// `s` with the rounding of summed steps taken off: a value within a billionth of a
/// whole number (a key) is that number, so the segment shown at a key is the same at
/// every frame rate (30 steps of 1/30 make 0.99999…, 10 steps of 1/10 make 1.00000…1).
fn on_grid(s: f64) -> f64 {
    let k = s.round();
    if (s - k).abs() < 1e-9 { k } else { s }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_keys_are_reached_exactly_at_every_frame_rate() {
        for fps in [7, 10, 24, 30, 60, 120] {
            for speed in 0..SPEEDS.len() {
                let mut c = Clock::new(3.0);
                c.speed = speed;
                c.toggle();
                let frames = (2.0 / c.frame_step(fps)).round();
                if (frames * c.frame_step(fps) - 2.0).abs() > 1e-12 {
                    continue; // this rate steps over the key
                }
                for _ in 0..frames as usize {
                    c.tick(fps);
                }
                assert_eq!(c.s, 2.0, "{fps} fps at {} keys/s", c.speed_value());
                assert_eq!(c.s.floor(), 2.0);
            }
        }
    }

    #[test]
    fn ticks_move_only_while_playing_and_stop_at_the_end() {
        let mut c = Clock::new(1.0);
        c.tick(10);
        assert_eq!(c.s, 0.0);
        c.toggle();
        c.tick(10);
        assert!((c.s - 0.05).abs() < 1e-15);
        for _ in 0..100 {
            c.tick(10);
        }
        assert_eq!((c.s, c.playing), (1.0, false));
        c.toggle();
        assert_eq!((c.s, c.playing), (0.0, true));
    }

    #[test]
    fn frames_scrubs_and_speeds_stay_in_range() {
        let mut c = Clock::new(3.0);
        c.toggle();
        c.step_frame(-1, 30);
        assert_eq!((c.s, c.playing), (0.0, false));
        c.scrub(1);
        assert!((c.s - SCRUB_STEP).abs() < 1e-15);
        for _ in 0..20 {
            c.change_speed(1);
        }
        assert_eq!(c.speed_value(), 4.0);
        c.jump(true);
        c.step_frame(1, 30);
        assert_eq!(c.s, 3.0);
        c.set_end(1.0);
        assert_eq!(c.s, 1.0);
        assert_eq!((clamp_fps(0), clamp_fps(500)), (1, 120));
        assert_eq!(Clock::new(-2.0).end, 0.0);
    }
}
