//! The input allowance of one session: a token bucket of bytes per second, so that a
//! client flooding its channel costs the server no more than a fast typist does.

use std::time::Instant;

/// Bytes allowed per second, refilled continuously, holding at most one second's worth.
#[derive(Debug, Clone)]
pub struct Bucket {
    /// Bytes per second (and the most the bucket holds).
    rate: f64,
    /// Bytes that may pass now.
    tokens: f64,
    /// When `tokens` was last brought up to date.
    at: Instant,
}

impl Bucket {
    /// A full bucket of `rate` bytes per second at `now`.
    pub fn new(rate: u32, now: Instant) -> Self {
        let rate = f64::from(rate.max(1));
        Bucket {
            rate,
            tokens: rate,
            at: now,
        }
    }

    /// How many of `len` bytes, arriving at `now`, may pass (the rest are dropped).
    pub fn take(&mut self, len: usize, now: Instant) -> usize {
        let elapsed = now.saturating_duration_since(self.at).as_secs_f64();
        self.tokens = (self.tokens + elapsed * self.rate).min(self.rate);
        self.at = now;
        // Both are at most `rate` (a u32), so the conversions are exact.
        let allowed = (self.tokens.floor() as usize).min(len);
        self.tokens -= allowed as f64;
        allowed
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[test]
    fn a_burst_passes_up_to_one_second_of_input_then_refills() {
        let t0 = Instant::now();
        let mut b = Bucket::new(100, t0);
        assert_eq!(b.take(60, t0), 60);
        assert_eq!(b.take(60, t0), 40, "only what is left passes");
        assert_eq!(b.take(10, t0), 0);
        assert_eq!(b.take(100, t0 + Duration::from_millis(500)), 50);
        // A long pause refills to one second's worth, no more.
        assert_eq!(b.take(1000, t0 + Duration::from_secs(60)), 100);
    }

    #[test]
    fn typing_at_human_speed_always_passes() {
        let t0 = Instant::now();
        let mut b = Bucket::new(64, t0);
        for i in 0..1000u64 {
            assert_eq!(b.take(3, t0 + Duration::from_millis(100 * i)), 3);
        }
    }
}
