//! The input allowance of one session: a token bucket of bytes per second, so that a
//! client flooding its channel costs the server no more than a fast typist does. What
//! it drops is not dropped silently: the bucket tells when a burst of dropped input
//! begins (for the log, once a burst) and while it lasts (for the student's notice).
//!
//! Hand-written rather than `governor`'s limiter: its `check_n` takes or refuses a whole
//! batch, while a read from a channel is a batch whose first bytes must pass and only the
//! rest be dropped; it has no notion of a burst of drops; and it reads its own clock
//! (quanta) where this bucket takes the time it is given, as the tests do. The formula is
//! a few lines: tokens = min(rate, tokens + elapsed · rate), then the first
//! ⌊tokens⌋ bytes pass.

use std::time::{Duration, Instant};

/// Drops less than this apart belong to one burst.
pub const BURST_GAP: Duration = Duration::from_secs(1);

/// Bytes allowed per second, refilled continuously, holding at most one second's worth.
#[derive(Debug, Clone)]
pub struct Bucket {
    /// Bytes per second (and the most the bucket holds).
    rate: f64,
    /// Bytes that may pass now.
    tokens: f64,
    /// When `tokens` was last brought up to date.
    at: Instant,
    /// When a byte was last dropped.
    dropped: Option<Instant>,
}

/// What became of bytes offered to the bucket.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Taken {
    /// How many pass (the first ones; the rest are dropped).
    pub passed: usize,
    /// Input is being dropped: some of these bytes were, or some were less than
    /// [`BURST_GAP`] before.
    pub flooding: bool,
    /// These bytes began a burst: some were dropped, and none for [`BURST_GAP`] before.
    pub began: bool,
}

impl Bucket {
    /// A full bucket of `rate` bytes per second at `now`.
    pub fn new(rate: u32, now: Instant) -> Self {
        let rate = f64::from(rate.max(1));
        Bucket {
            rate,
            tokens: rate,
            at: now,
            dropped: None,
        }
    }

    /// What becomes of `len` bytes arriving at `now`.
    pub fn take(&mut self, len: usize, now: Instant) -> Taken {
        let elapsed = now.saturating_duration_since(self.at).as_secs_f64();
        self.tokens = (self.tokens + elapsed * self.rate).min(self.rate);
        self.at = now;
        // Both are at most `rate` (a u32), so the conversions are exact.
        let passed = (self.tokens.floor() as usize).min(len);
        self.tokens -= passed as f64;
        let recent = self
            .dropped
            .is_some_and(|t| now.saturating_duration_since(t) < BURST_GAP);
        let dropping = passed < len;
        if dropping {
            self.dropped = Some(now);
        }
        Taken {
            passed,
            flooding: dropping || recent,
            began: dropping && !recent,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_burst_passes_up_to_one_second_of_input_then_refills() {
        let t0 = Instant::now();
        let mut b = Bucket::new(100, t0);
        assert_eq!(b.take(60, t0).passed, 60);
        assert_eq!(b.take(60, t0).passed, 40, "only what is left passes");
        assert_eq!(b.take(10, t0).passed, 0);
        assert_eq!(b.take(100, t0 + Duration::from_millis(500)).passed, 50);
        // A long pause refills to one second's worth, no more.
        assert_eq!(b.take(1000, t0 + Duration::from_secs(60)).passed, 100);
    }

    #[test]
    fn typing_at_human_speed_always_passes_and_floods_nothing() {
        let t0 = Instant::now();
        let mut b = Bucket::new(64, t0);
        for i in 0..1000u64 {
            let taken = b.take(3, t0 + Duration::from_millis(100 * i));
            assert_eq!(
                taken,
                Taken {
                    passed: 3,
                    flooding: false,
                    began: false
                }
            );
        }
    }

    #[test]
    fn a_burst_begins_once_and_ends_a_gap_after_its_last_drop() {
        let t0 = Instant::now();
        let ms = |n| t0 + Duration::from_millis(n);
        let mut b = Bucket::new(100, t0);
        // Within the allowance: nothing is said.
        assert!(!b.take(100, t0).flooding);
        // A flood: the first drop begins the burst, the later ones go on with it.
        let first = b.take(50, ms(10));
        assert!(
            first.began && first.flooding && first.passed < 50,
            "{first:?}"
        );
        for n in 1..20 {
            let more = b.take(50, ms(10 + 50 * n));
            assert!(more.flooding && !more.began, "{n}: {more:?}");
        }
        // Right after it, keys that pass are still within the burst (the student is
        // still told); a gap later they are not.
        let last_drop = ms(10 + 50 * 19);
        let after = b.take(1, last_drop + BURST_GAP / 2);
        assert_eq!(
            (after.passed, after.flooding, after.began),
            (1, true, false)
        );
        let calm = b.take(1, last_drop + BURST_GAP);
        assert_eq!((calm.passed, calm.flooding, calm.began), (1, false, false));
        // The next flood is a new burst.
        assert!(b.take(1000, last_drop + BURST_GAP * 2).began);
    }
}
