//! What one address and one student may do. Before sign-in an address cannot be told
//! from the class behind it (a lab behind NAT shares one address), so nothing a signed-in
//! student does counts against it: only connections open at once that have not signed in
//! are capped, and only connections that end without signing in, and wrong class codes,
//! count as failures. Failures make the address's enrolment door wait (30 s, doubling
//! with each further failure); a key on the roster still signs in. After sign-in, the
//! limits count per student: sign-ins a minute, and sessions at once (in `shared`).
//! Pure bookkeeping over the times the server passes in, so that it can be tested without
//! a clock.
//!
//! Hand-written rather than `governor`'s keyed limiter: only the sign-ins a minute are a
//! rate, and there the refusal says how many sign-ins the last minute had (a sliding
//! window, exact), where governor's GCRA knows a steady rate with a burst and no count;
//! connections open at once are a count up and down, and the failures' door a doubling
//! wait: no rate limiter's job. Governor would also bring its own clock and four crates
//! new to the build (with its default features also `dashmap`, `quanta` and `rand`) for
//! one `VecDeque` per student.

use std::collections::{HashMap, VecDeque};
use std::net::IpAddr;
use std::time::{Duration, Instant};

/// The server's limits, each with a safe default (see `gimbal serve --help`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Limits {
    /// Tutor sessions open at once, over all students.
    pub sessions: usize,
    /// Tutor sessions open at once for one student.
    pub per_student: usize,
    /// Sign-ins of one student in any minute.
    pub connections_per_minute: usize,
    /// Connections from one address open at once that have not signed in yet.
    pub pending_per_address: usize,
    /// Failed sign-ins from one address before its enrolment door waits.
    pub failed_auths: u32,
    /// Input bytes per second of one session (more is dropped).
    pub input_rate: u32,
    /// Time without a key before a session is ended (warned a minute before).
    pub idle: Duration,
    /// Time a connection has to sign in (enrolment included).
    pub auth_timeout: Duration,
    /// Silence from a client after which it is asked whether it is alive; after three
    /// unanswered asks it is dropped.
    pub keepalive: Duration,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            sessions: 300,
            per_student: 3,
            connections_per_minute: 20,
            pending_per_address: 64,
            failed_auths: 10,
            input_rate: 4096,
            idle: Duration::from_secs(30 * 60),
            auth_timeout: Duration::from_secs(30),
            keepalive: Duration::from_secs(15),
        }
    }
}

/// How long the first wait after too many failures lasts; each failure after doubles it.
const FIRST_WAIT: Duration = Duration::from_secs(30);
/// The longest wait.
const LONGEST_WAIT: Duration = Duration::from_secs(60 * 60);
/// Failures older than this are forgotten (a waiting address keeps them until its wait
/// is over).
const FAILURE_MEMORY: Duration = Duration::from_secs(15 * 60);
const MINUTE: Duration = Duration::from_secs(60);

/// What one address did lately.
#[derive(Debug, Default)]
struct Record {
    /// Its connections open now that have not signed in.
    pending: usize,
    /// Its failures (a sign-in of someone else from the address does not forget them).
    failures: u32,
    /// When it last failed.
    last_failure: Option<Instant>,
}

/// Why something is refused.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Refusal {
    /// This many connections from the address are open without having signed in.
    Pending(usize),
    /// The student signed in this many times in the last minute.
    TooFast(usize),
    /// Too many failed sign-ins: wait this long.
    Waiting(Duration),
}

impl std::fmt::Display for Refusal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Refusal::Pending(n) => write!(f, "{n} connections from it are signing in already"),
            Refusal::TooFast(n) => write!(f, "{n} sign-ins in the last minute"),
            Refusal::Waiting(d) => write!(
                f,
                "too many failed sign-ins: enrolment refused for {} more seconds",
                d.as_secs().max(1)
            ),
        }
    }
}

/// Every address's record.
#[derive(Debug)]
pub struct AddressBook {
    pending_allowed: usize,
    failures_allowed: u32,
    records: HashMap<IpAddr, Record>,
}

impl AddressBook {
    /// A book for the per-address limits of `limits`.
    pub fn new(limits: &Limits) -> Self {
        AddressBook {
            pending_allowed: limits.pending_per_address.max(1),
            failures_allowed: limits.failed_auths.max(1),
            records: HashMap::new(),
        }
    }

    /// A connection from `addr` at `now`: counted as pending and let in, or refused.
    pub fn connect(&mut self, addr: IpAddr, now: Instant) -> Result<(), Refusal> {
        self.forget_old(now);
        let record = self.records.entry(addr).or_default();
        if record.pending >= self.pending_allowed {
            return Err(Refusal::Pending(record.pending));
        }
        record.pending += 1;
        Ok(())
    }

    /// A connection from `addr` signed in: no longer pending.
    pub fn signed_in(&mut self, addr: IpAddr) {
        if let Some(r) = self.records.get_mut(&addr) {
            r.pending = r.pending.saturating_sub(1);
        }
    }

    /// A connection from `addr` that never signed in ended at `now`; `failed` when it
    /// counts as a failure (one that tried a class code was counted then).
    pub fn ended_unsigned(&mut self, addr: IpAddr, failed: bool, now: Instant) {
        let record = self.records.entry(addr).or_default();
        record.pending = record.pending.saturating_sub(1);
        if failed {
            record.failures = record.failures.saturating_add(1);
            record.last_failure = Some(now);
        }
    }

    /// How long `addr` must still wait at `now` before its enrolment door opens again.
    pub fn waiting(&self, addr: IpAddr, now: Instant) -> Option<Duration> {
        let record = self.records.get(&addr)?;
        let last = record.last_failure?;
        if record.failures < self.failures_allowed {
            return None;
        }
        let until = last + backoff(record.failures - self.failures_allowed);
        (now < until).then(|| until - now)
    }

    /// A class code from `addr` is about to be checked at `now`: refused while the
    /// address waits, else counted as a failure at once (so that guesses in parallel
    /// count too), to be given back with [`AddressBook::code_right`].
    pub fn try_code(&mut self, addr: IpAddr, now: Instant) -> Result<(), Refusal> {
        if let Some(wait) = self.waiting(addr, now) {
            return Err(Refusal::Waiting(wait));
        }
        let record = self.records.entry(addr).or_default();
        record.failures = record.failures.saturating_add(1);
        record.last_failure = Some(now);
        Ok(())
    }

    /// The code [`AddressBook::try_code`] counted was right.
    pub fn code_right(&mut self, addr: IpAddr) {
        if let Some(r) = self.records.get_mut(&addr) {
            r.failures = r.failures.saturating_sub(1);
        }
    }

    /// Drops failures older than [`FAILURE_MEMORY`] (a waiting address keeps its failures
    /// until its wait is over), and the records left empty, so the book stays as small as
    /// the recent traffic.
    fn forget_old(&mut self, now: Instant) {
        let allowed = self.failures_allowed;
        self.records.retain(|_, r| {
            if let Some(last) = r.last_failure {
                let wait = if r.failures >= allowed {
                    backoff(r.failures - allowed)
                } else {
                    Duration::ZERO
                };
                if now.saturating_duration_since(last) >= FAILURE_MEMORY.max(wait) {
                    r.failures = 0;
                    r.last_failure = None;
                }
            }
            r.pending > 0 || r.failures > 0
        });
    }
}

/// Every student's sign-ins in the last minute.
#[derive(Debug)]
pub struct StudentBook {
    per_minute: usize,
    sign_ins: HashMap<String, VecDeque<Instant>>,
}

impl StudentBook {
    /// A book for the per-student limit of `limits`.
    pub fn new(limits: &Limits) -> Self {
        StudentBook {
            per_minute: limits.connections_per_minute.max(1),
            sign_ins: HashMap::new(),
        }
    }

    /// Student `id` signs in at `now`: counted, or refused.
    pub fn sign_in(&mut self, id: &str, now: Instant) -> Result<(), Refusal> {
        self.sign_ins.retain(|_, times| {
            while times.front().is_some_and(|t| now - *t >= MINUTE) {
                times.pop_front();
            }
            !times.is_empty()
        });
        let times = self.sign_ins.entry(id.to_string()).or_default();
        if times.len() >= self.per_minute {
            return Err(Refusal::TooFast(times.len()));
        }
        times.push_back(now);
        Ok(())
    }
}

/// The wait after `extra` failures beyond the allowed ones: 30 s, doubling, at most 1 h.
fn backoff(extra: u32) -> Duration {
    FIRST_WAIT
        .saturating_mul(1u32 << extra.min(16))
        .min(LONGEST_WAIT)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn limits(per_minute: usize, pending: usize, failures: u32) -> Limits {
        Limits {
            connections_per_minute: per_minute,
            pending_per_address: pending,
            failed_auths: failures,
            ..Limits::default()
        }
    }

    const A: IpAddr = IpAddr::V4(std::net::Ipv4Addr::new(127, 0, 0, 1));
    const B: IpAddr = IpAddr::V4(std::net::Ipv4Addr::new(127, 0, 0, 2));

    #[test]
    fn only_connections_not_signed_in_are_capped_per_address() {
        let t0 = Instant::now();
        let mut b = AddressBook::new(&limits(20, 2, 5));
        assert_eq!(b.connect(A, t0), Ok(()));
        assert_eq!(b.connect(A, t0), Ok(()));
        assert_eq!(b.connect(A, t0), Err(Refusal::Pending(2)));
        assert_eq!(b.connect(B, t0), Ok(()), "another address is not held back");
        b.signed_in(A);
        assert_eq!(
            b.connect(A, t0),
            Ok(()),
            "a signed-in connection frees its place"
        );
        // A class behind one address: 40 sign-ins in a row, each signed in at once.
        let mut b = AddressBook::new(&limits(20, 2, 5));
        for _ in 0..40 {
            assert_eq!(b.connect(A, t0), Ok(()));
            b.signed_in(A);
        }
        assert_eq!(b.waiting(A, t0), None);
    }

    #[test]
    fn failures_make_the_door_wait_longer_each_time_and_a_success_forgets_none() {
        let t0 = Instant::now();
        let mut b = AddressBook::new(&limits(20, 100, 2));
        b.connect(A, t0).unwrap();
        b.ended_unsigned(A, true, t0);
        assert_eq!(b.waiting(A, t0), None, "one failure is allowed");
        assert_eq!(b.try_code(A, t0), Ok(()));
        assert_eq!(b.waiting(A, t0), Some(FIRST_WAIT), "a wrong code counts");
        assert_eq!(b.try_code(A, t0), Err(Refusal::Waiting(FIRST_WAIT)));
        assert_eq!(b.try_code(B, t0), Ok(()));
        // Someone else signs in from A: the failures stay.
        b.connect(A, t0).unwrap();
        b.signed_in(A);
        assert_eq!(b.waiting(A, t0), Some(FIRST_WAIT));
        assert_eq!(b.connect(A, t0), Ok(()), "connections are still taken");
        let later = t0 + FIRST_WAIT;
        assert_eq!(b.try_code(A, later), Ok(()), "the wait is over");
        assert_eq!(b.waiting(A, later), Some(FIRST_WAIT * 2));
        // A right code gives its count back.
        let mut b = AddressBook::new(&limits(20, 100, 1));
        assert_eq!(b.try_code(A, t0), Ok(()));
        b.code_right(A);
        assert_eq!(b.waiting(A, t0), None);
        // A connection that tried a code is not counted again at its end.
        b.connect(A, t0).unwrap();
        b.ended_unsigned(A, false, t0);
        assert_eq!(b.waiting(A, t0), None);
    }

    #[test]
    fn sign_ins_are_counted_per_student_and_minute() {
        let t0 = Instant::now();
        let mut s = StudentBook::new(&limits(3, 64, 10));
        for _ in 0..3 {
            assert_eq!(s.sign_in("kim", t0), Ok(()));
        }
        assert_eq!(s.sign_in("kim", t0), Err(Refusal::TooFast(3)));
        assert_eq!(
            s.sign_in("prof", t0),
            Ok(()),
            "the instructor is not held back"
        );
        assert_eq!(s.sign_in("kim", t0 + MINUTE), Ok(()));
        assert_eq!(s.sign_ins.len(), 1, "old sign-ins are forgotten");
    }

    #[test]
    fn the_wait_is_capped_and_old_records_go() {
        assert_eq!(backoff(0), FIRST_WAIT);
        assert_eq!(backoff(40), LONGEST_WAIT);
        let t0 = Instant::now();
        let mut b = AddressBook::new(&limits(20, 100, 1));
        b.connect(A, t0).unwrap();
        b.ended_unsigned(A, true, t0);
        assert!(b.waiting(A, t0).is_some());
        assert!(b.waiting(A, t0 + LONGEST_WAIT * 2).is_none());
        b.forget_old(t0 + LONGEST_WAIT * 4);
        assert!(b.records.is_empty());
    }
}
