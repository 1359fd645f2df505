//! The explorer's state: the keys (evaluated elsewhere), the methods shown, the shortest-path
//! setting, the method that turns the object, the clock, and the tracks sampled from them.

use crate::text::Said;
use glam::{DQuat, DVec3};

use super::clock::Clock;
use super::tracks::Tracks;
use crate::math::interp_path::Method;
use crate::tui::action::Action;
use crate::tui::wireframe::{Model, OrbitCamera};

/// The explorer's starting view: closer than a lesson's wireframe, so that the paths of
/// the marked point, which stay within about a unit of the origin, fill the panel.
pub fn default_camera() -> OrbitCamera {
    OrbitCamera::new(30f64.to_radians(), 20f64.to_radians(), 2.6)
}

/// One explorer, in a lesson step or on its own.
#[derive(Debug, Clone, PartialEq)]
pub struct Explorer {
    /// The methods shown, in order.
    pub methods: Vec<Method>,
    /// Keys negated where needed so that neighbours have a dot ≥ 0.
    pub shortest: bool,
    /// The method that turns the object and whose formula is shown.
    pub selected: Method,
    /// The marked point, in model space.
    pub point: DVec3,
    /// The object.
    pub model: Model,
    pub camera: OrbitCamera,
    pub clock: Clock,
    /// The keys, or why they cannot be computed.
    pub keys: Result<Vec<DQuat>, Said>,
    /// What the methods give on the keys.
    pub tracks: Tracks,
    /// The student asked for the formula (`m`): a small screen gives it room before the
    /// step's text, which `{` `}` still scroll.
    pub formula_asked: bool,
}

impl Explorer {
    /// Paused at the start, the last of `methods` turning the object.
    pub fn new(
        keys: Result<Vec<DQuat>, Said>,
        methods: Vec<Method>,
        shortest: bool,
        point: DVec3,
        model: Model,
    ) -> Self {
        let selected = methods.last().copied().unwrap_or(Method::Slerp);
        let tracks = Tracks::compute(keys.as_deref().unwrap_or(&[]), &methods, shortest, point);
        Explorer {
            clock: Clock::new(tracks.end),
            methods,
            shortest,
            selected,
            point,
            model,
            camera: default_camera(),
            keys,
            tracks,
            formula_asked: false,
        }
    }

    /// New keys (the clock keeps its place within the new range).
    pub fn set_keys(&mut self, keys: Result<Vec<DQuat>, Said>) {
        self.set_inputs(keys, self.point);
    }

    /// New keys and marked point; resampled only when they changed.
    pub fn set_inputs(&mut self, keys: Result<Vec<DQuat>, Said>, point: DVec3) {
        if keys != self.keys || point != self.point {
            self.keys = keys;
            self.point = point;
            self.resample();
        }
    }

    fn resample(&mut self) {
        let keys = self.keys.as_deref().unwrap_or(&[]);
        self.tracks = Tracks::compute(keys, &self.methods, self.shortest, self.point);
        self.clock.set_end(self.tracks.end);
    }

    /// Applies an explorer action at `fps` frames per second; false for any other action.
    pub fn act(&mut self, action: &Action, fps: u32) -> bool {
        match *action {
            Action::Tick => self.clock.tick(fps),
            Action::Play => self.clock.toggle(),
            Action::Frame(dir) => self.clock.step_frame(dir, fps),
            Action::Scrub(dir) => self.clock.scrub(dir),
            Action::Jump(to_end) => self.clock.jump(to_end),
            Action::Speed(dir) => self.clock.change_speed(dir),
            Action::ToggleShortest => {
                self.shortest = !self.shortest;
                self.resample();
            }
            Action::NextMethod => {
                self.formula_asked = true;
                let at = self.methods.iter().position(|m| *m == self.selected);
                let next = at.map_or(0, |i| (i + 1) % self.methods.len().max(1));
                if let Some(m) = self.methods.get(next) {
                    self.selected = *m;
                }
            }
            _ => return false,
        }
        true
    }

    /// The clock is running: the runtime should send ticks.
    pub fn playing(&self) -> bool {
        self.clock.playing
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::quat::from_axis_angle;

    fn explorer() -> Explorer {
        let keys = (0..4)
            .map(|i| from_axis_angle(DVec3::Z, f64::from(i)).unwrap())
            .collect();
        Explorer::new(
            Ok(keys),
            Method::ALL.to_vec(),
            true,
            DVec3::X,
            Model::by_name("cube").unwrap(),
        )
    }

    #[test]
    fn actions_drive_the_clock_and_the_settings() {
        let mut x = explorer();
        assert_eq!((x.selected, x.clock.end), (Method::Squad, 3.0));
        assert!(x.act(&Action::Play, 30) && x.playing());
        x.act(&Action::Tick, 30);
        assert!(x.clock.s > 0.0);
        x.act(&Action::NextMethod, 30);
        assert_eq!(x.selected, Method::Lerp);
        x.act(&Action::ToggleShortest, 30);
        assert!(!x.shortest);
        assert!(!x.act(&Action::Submit, 30));
        x.act(&Action::Jump(true), 30);
        x.set_keys(Ok(vec![DQuat::IDENTITY, DQuat::IDENTITY]));
        assert_eq!((x.clock.end, x.clock.s), (1.0, 1.0));
        x.set_keys(Err(Said::same("no keys")));
        assert!(x.tracks.tracks.iter().all(|t| t.sampled.is_err()));
    }
}
