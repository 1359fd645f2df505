//! A panic in one session ends that session only: its work runs inside `catch_unwind`,
//! and the panic's message comes back as an error for the session to report.

use std::panic::{AssertUnwindSafe, catch_unwind};

/// Runs `work`; a panic in it is caught and returned as its message.
///
/// `AssertUnwindSafe` is sound here because a session that panicked is only stopped
/// (its progress saved, its terminal given back), never driven on.
pub fn guarded<T>(work: impl FnOnce() -> T) -> Result<T, String> {
    catch_unwind(AssertUnwindSafe(work)).map_err(|payload| {
        payload
            .downcast_ref::<&str>()
            .map(|s| (*s).to_string())
            .or_else(|| payload.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "a panic without a message".to_string())
    })
}

#[cfg(test)]
mod tests {
    use super::guarded;

    #[test]
    fn a_panic_is_caught_with_its_message_and_other_work_goes_on() {
        let mut n = 0;
        assert_eq!(
            guarded(|| std::panic::panic_any("boom")),
            Err::<(), _>("boom".into())
        );
        let formatted: Result<(), String> = guarded(|| panic!("bad {}", 7));
        assert_eq!(formatted, Err("bad 7".into()));
        assert_eq!(
            guarded(|| std::panic::panic_any(3u8)),
            Err::<(), _>("a panic without a message".into())
        );
        assert_eq!(
            guarded(|| {
                n += 1;
                n
            }),
            Ok(1)
        );
    }
}
