//! Time as the progress file stores it: whole UNIX seconds.

use std::time::{SystemTime, UNIX_EPOCH};

/// Seconds since 1970-01-01T00:00:00Z. Signed, so a clock set before 1970 still
/// gives a value instead of an error.
pub type Timestamp = i64;

/// The current time from the system clock. Every recording method takes its time
/// as a parameter instead, so that tests stay deterministic; the app passes `now()`.
pub fn now() -> Timestamp {
    match SystemTime::now().duration_since(UNIX_EPOCH) {
        Ok(after) => i64::try_from(after.as_secs()).unwrap_or(i64::MAX),
        Err(before) => i64::try_from(before.duration().as_secs()).map_or(i64::MIN, |s| -s),
    }
}

#[cfg(test)]
mod tests {
    use super::now;

    #[test]
    fn now_is_after_2020() {
        assert!(now() > 1_577_836_800);
    }
}
