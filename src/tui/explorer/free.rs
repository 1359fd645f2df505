//! The free explorer, opened from the lesson map: keys the student sets — Euler angles
//! per key (`R = Rz(θz) Ry(θy) Rx(θx)`, turned with the keys in steps of 15° or 1°), or a
//! quaternion typed in the expression language for one key — and every method at once.

use glam::{DQuat, DVec3};

use super::state::Explorer;
use crate::expr::{Env, Value, evaluate};
use crate::math::interp_path::Method;
use crate::math::quat::from_euler;
use crate::text::{Said, ui};
use crate::tui::action::Action;
use crate::tui::editor::Editor;
use crate::tui::wireframe::Model;

/// The most keys the free explorer holds.
pub const MAX_KEYS: usize = 8;
/// The fewest: SQUAD needs four.
pub const MIN_KEYS: usize = 2;
/// A turn of an Euler angle, in degrees; and the fine turn.
pub const TURN_DEG: f64 = 15.0;
pub const FINE_TURN_DEG: f64 = 1.0;
/// The marked point: the top right corner of the F.
pub const POINT: DVec3 = DVec3::new(0.375, 0.625, 0.15);
/// The keys the free explorer starts with, as Euler angles `[θx, θy, θz]` in degrees: a
/// turn about z, a bend about x, and a last key that is the start's own rotation
/// stored as −q (a full turn, 360°), so that the shortest path matters.
const START: [[f64; 3]; 4] = [
    [0.0, 0.0, 0.0],
    [0.0, 0.0, 90.0],
    [90.0, 0.0, 90.0],
    [0.0, 0.0, 360.0],
];

/// One key: Euler angles, or a typed quaternion.
#[derive(Debug, Clone, PartialEq)]
pub enum FreeKey {
    /// `[θx, θy, θz]` in degrees.
    Euler([f64; 3]),
    /// The text typed and the quaternion it evaluated to.
    Typed { text: String, q: DQuat },
}

impl FreeKey {
    /// The key's quaternion: `qz qy qx` for Euler angles.
    pub fn quat(&self) -> DQuat {
        match self {
            FreeKey::Euler(a) => from_euler(DVec3::from_array(*a).map(f64::to_radians)),
            FreeKey::Typed { q, .. } => *q,
        }
    }
}

/// Which part of the free explorer takes the keys.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FreeFocus {
    /// Choose and turn the keys' Euler angles.
    Keys,
    /// Play, pause, scrub.
    Clock,
    /// Typing a quaternion for the selected key.
    Typing,
}

/// The free explorer's state.
#[derive(Debug, Clone)]
pub struct FreeView {
    pub keys: Vec<FreeKey>,
    /// The selected row: key `row / 3`, angle `row % 3` (x, y, z).
    pub row: usize,
    pub focus: FreeFocus,
    /// The quaternion being typed.
    pub editor: Editor,
    /// Why the last typed quaternion was not taken.
    pub error: Option<Said>,
    pub explorer: Explorer,
}

impl FreeView {
    /// The start: four keys, every method, the shortest path enforced, paused.
    pub fn new() -> Self {
        let keys: Vec<FreeKey> = START.iter().map(|a| FreeKey::Euler(*a)).collect();
        let quats = keys.iter().map(FreeKey::quat).collect();
        let model = Model::by_name("letter_f").unwrap_or_else(|| Model {
            name: "none",
            vertices: Vec::new(),
            edges: Vec::new(),
        });
        FreeView {
            keys,
            row: 0,
            focus: FreeFocus::Clock,
            editor: Editor::new(),
            error: None,
            explorer: Explorer::new(Ok(quats), Method::ALL.to_vec(), true, POINT, model),
        }
    }

    /// The selected key.
    pub fn key(&self) -> usize {
        (self.row / 3).min(self.keys.len().saturating_sub(1))
    }

    fn refresh(&mut self) {
        let quats = self.keys.iter().map(FreeKey::quat).collect();
        self.explorer.set_keys(Ok(quats));
    }

    /// Applies a free-explorer action (other than the clock's); false when it is none.
    pub fn act(&mut self, action: &Action) -> bool {
        match action {
            Action::SelectParam(by) => {
                let rows = 3 * self.keys.len() as i64;
                self.row = (self.row as i64 + i64::from(*by)).clamp(0, rows - 1) as usize;
            }
            Action::Turn { dir, fine } => {
                let by = if *fine { FINE_TURN_DEG } else { TURN_DEG } * f64::from(dir.signum());
                let (k, axis) = (self.key(), self.row % 3);
                let Some(key) = self.keys.get_mut(k) else {
                    return true;
                };
                // Turning a typed key starts from its Euler angles, zero.
                let mut angles = match key {
                    FreeKey::Euler(a) => *a,
                    FreeKey::Typed { .. } => [0.0; 3],
                };
                angles[axis] = (angles[axis] + by).clamp(-720.0, 720.0);
                *key = FreeKey::Euler(angles);
                self.refresh();
            }
            Action::AddKey(true) if self.keys.len() < MAX_KEYS => {
                let last = self
                    .keys
                    .last()
                    .cloned()
                    .unwrap_or(FreeKey::Euler([0.0; 3]));
                let next = match last {
                    FreeKey::Euler([x, y, z]) => FreeKey::Euler([x, y, z + 45.0]),
                    typed => typed,
                };
                self.keys.push(next);
                self.row = 3 * (self.keys.len() - 1);
                self.refresh();
            }
            Action::AddKey(false) if self.keys.len() > MIN_KEYS => {
                self.keys.pop();
                self.row = self.row.min(3 * self.keys.len() - 1);
                self.refresh();
            }
            Action::AddKey(_) => {}
            Action::TypeKey => {
                self.focus = FreeFocus::Typing;
                self.error = None;
                let text = match &self.keys[self.key()] {
                    FreeKey::Typed { text, .. } => text.clone(),
                    FreeKey::Euler(_) => String::new(),
                };
                self.editor.set(&text);
            }
            _ => return false,
        }
        true
    }

    /// Takes the typed text as the selected key if it is a non-zero quaternion.
    pub fn submit(&mut self) {
        let text = self.editor.value().trim().to_string();
        match evaluate(&text, &Env::new()) {
            Ok(Value::Quat(q)) if q.is_finite() && q.length() > 1e-12 => {
                let k = self.key();
                self.keys[k] = FreeKey::Typed { text, q };
                self.focus = FreeFocus::Keys;
                self.error = None;
                self.refresh();
            }
            Ok(Value::Quat(_)) => self.error = Some(ui::FREE_ZERO.said()),
            Ok(v) => {
                self.error = Some(ui::FREE_NOT_QUAT.with(&[
                    ("kind", &v.ty().name()),
                    ("example", &"quat_euler(0, 0, 90deg)"),
                    ("other", &"-quat(0, 0, 0, 1)"),
                ]));
            }
            Err(e) => self.error = Some(e.message),
        }
    }
}

impl Default for FreeView {
    fn default() -> Self {
        FreeView::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_turn_grow_shrink_and_can_be_typed() {
        let mut f = FreeView::new();
        assert_eq!(f.explorer.clock.end, 3.0);
        // The last key is a full turn: −q of the identity.
        assert!((f.keys[3].quat().w + 1.0).abs() < 1e-12);
        f.act(&Action::SelectParam(5));
        assert_eq!((f.key(), f.row % 3), (1, 2));
        f.act(&Action::Turn {
            dir: 1,
            fine: false,
        });
        assert_eq!(f.keys[1], FreeKey::Euler([0.0, 0.0, 105.0]));
        f.act(&Action::AddKey(true));
        assert_eq!((f.keys.len(), f.explorer.clock.end), (5, 4.0));
        for _ in 0..10 {
            f.act(&Action::AddKey(false));
        }
        assert_eq!(f.keys.len(), MIN_KEYS);
        f.act(&Action::TypeKey);
        assert_eq!(f.focus, FreeFocus::Typing);
        f.editor.set("[1, 2, 3]");
        f.submit();
        assert!(f.error.as_ref().is_some_and(|e| e.en().contains("a vec3")));
        f.editor.set("-quat(0, 0, 0, 1)");
        f.submit();
        assert_eq!(f.focus, FreeFocus::Keys);
        assert!(matches!(f.keys[f.key()], FreeKey::Typed { .. }));
    }
}
