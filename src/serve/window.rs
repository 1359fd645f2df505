//! The client's window size, with its changes coalesced: however many window-change
//! requests a client sends, the session is told once until it has taken the latest size,
//! and it applies at most one size a frame ([`Pacer`]), so a storm of changes costs one
//! redraw a frame, in bytes and CPU.

use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};
use std::time::{Duration, Instant};

/// The latest size a client asked for, shared by its connection and its session.
#[derive(Debug)]
pub struct Window {
    /// A change is waiting to be taken (the session has been told).
    waiting: AtomicBool,
    /// Columns in the high half, rows in the low half.
    size: AtomicU32,
}

fn pack(size: (u16, u16)) -> u32 {
    (u32::from(size.0) << 16) | u32::from(size.1)
}

impl Window {
    /// A window of `size` (columns, rows).
    pub fn new(size: (u16, u16)) -> Self {
        Window {
            waiting: AtomicBool::new(false),
            size: AtomicU32::new(pack(size)),
        }
    }

    /// The client's window is now `size`: true when the session must be told (no
    /// change was waiting already).
    pub fn set(&self, size: (u16, u16)) -> bool {
        self.size.store(pack(size), Ordering::SeqCst);
        !self.waiting.swap(true, Ordering::SeqCst)
    }

    /// The latest size; a change after this tells the session again.
    pub fn take(&self) -> (u16, u16) {
        self.waiting.store(false, Ordering::SeqCst);
        let packed = self.size.load(Ordering::SeqCst);
        ((packed >> 16) as u16, (packed & 0xffff) as u16)
    }
}

/// At most one new size a frame.
#[derive(Debug)]
pub struct Pacer {
    frame: Duration,
    last: Option<Instant>,
    wanted: bool,
}

impl Pacer {
    /// A pacer of one size every `frame`.
    pub fn new(frame: Duration) -> Self {
        Pacer {
            frame,
            last: None,
            wanted: false,
        }
    }

    /// A change came.
    pub fn want(&mut self) {
        self.wanted = true;
    }

    /// When a wanted change may be applied.
    pub fn due(&self) -> Option<Instant> {
        match (self.wanted, self.last) {
            (false, _) => None,
            (true, None) => Some(Instant::now()),
            (true, Some(last)) => Some(last + self.frame),
        }
    }

    /// Whether a wanted change is to be applied at `now` (then it is counted).
    pub fn ready(&mut self, now: Instant) -> bool {
        let ready = self.wanted && self.last.is_none_or(|last| now >= last + self.frame);
        if ready {
            self.wanted = false;
            self.last = Some(now);
        }
        ready
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_storm_of_changes_tells_once_and_the_latest_size_wins() {
        let w = Window::new((80, 24));
        assert!(w.set((100, 30)));
        for n in 0..10_000u16 {
            assert!(!w.set((100 + n % 50, 30)), "told once");
        }
        assert!(!w.set((120, 40)));
        assert_eq!(w.take(), (120, 40));
        assert!(w.set((90, 20)), "told again after the take");
        assert_eq!(w.take(), (90, 20));
    }

    #[test]
    fn at_most_one_size_a_frame() {
        let t0 = Instant::now();
        let frame = Duration::from_millis(33);
        let mut p = Pacer::new(frame);
        assert!(!p.ready(t0), "nothing wanted");
        p.want();
        assert!(p.ready(t0));
        p.want();
        assert!(!p.ready(t0 + frame / 2));
        assert_eq!(p.due(), Some(t0 + frame));
        assert!(p.ready(t0 + frame));
        assert_eq!(p.due(), None);
    }
}
