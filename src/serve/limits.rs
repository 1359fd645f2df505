//! What one address may do: connections per minute, and failed sign-ins before it must
//! wait (a wait that doubles with each further failure). Pure bookkeeping over the times
//! the server passes in, so that it can be tested without a clock.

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
    /// New connections from one address in any minute.
    pub connections_per_minute: usize,
    /// Failed sign-ins from one address before it must wait.
    pub failed_auths: u32,
    /// Input bytes per second of one session (more is dropped).
    pub input_rate: u32,
    /// Time without a key before a session is ended (warned a minute before).
    pub idle: Duration,
    /// Time a connection has to sign in.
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
/// Failures older than this are forgotten.
const FAILURE_MEMORY: Duration = Duration::from_secs(15 * 60);
const MINUTE: Duration = Duration::from_secs(60);

/// What one address did lately.
#[derive(Debug, Default)]
struct Record {
    /// Its connections in the last minute.
    connections: VecDeque<Instant>,
    /// Its failed sign-ins since the last success (within [`FAILURE_MEMORY`]).
    failures: u32,
    /// When it last failed.
    last_failure: Option<Instant>,
}

/// Why a connection is turned away.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Refusal {
    /// More than the allowed connections in the last minute.
    TooFast,
    /// Too many failed sign-ins: wait this long.
    Waiting(Duration),
}

impl std::fmt::Display for Refusal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Refusal::TooFast => write!(f, "too many connections in the last minute"),
            Refusal::Waiting(d) => write!(
                f,
                "too many failed sign-ins: refused for {} more seconds",
                d.as_secs().max(1)
            ),
        }
    }
}

/// Every address's record.
#[derive(Debug)]
pub struct AddressBook {
    per_minute: usize,
    failures_allowed: u32,
    records: HashMap<IpAddr, Record>,
}

impl AddressBook {
    /// A book for the per-address limits of `limits`.
    pub fn new(limits: &Limits) -> Self {
        AddressBook {
            per_minute: limits.connections_per_minute.max(1),
            failures_allowed: limits.failed_auths.max(1),
            records: HashMap::new(),
        }
    }

    /// A connection from `addr` at `now`: counted and let in, or refused.
    pub fn connect(&mut self, addr: IpAddr, now: Instant) -> Result<(), Refusal> {
        self.forget_old(now);
        let allowed = self.failures_allowed;
        let record = self.records.entry(addr).or_default();
        if let (true, Some(last)) = (record.failures >= allowed, record.last_failure) {
            let wait = backoff(record.failures - allowed);
            let until = last + wait;
            if now < until {
                return Err(Refusal::Waiting(until - now));
            }
        }
        if record.connections.len() >= self.per_minute {
            return Err(Refusal::TooFast);
        }
        record.connections.push_back(now);
        Ok(())
    }

    /// A failed sign-in from `addr` at `now`.
    pub fn failed(&mut self, addr: IpAddr, now: Instant) {
        let record = self.records.entry(addr).or_default();
        record.failures = record.failures.saturating_add(1);
        record.last_failure = Some(now);
    }

    /// A successful sign-in from `addr`: its failures are forgotten.
    pub fn succeeded(&mut self, addr: IpAddr) {
        if let Some(record) = self.records.get_mut(&addr) {
            record.failures = 0;
            record.last_failure = None;
        }
    }

    /// Drops connections older than a minute and failures older than
    /// [`FAILURE_MEMORY`] (a waiting address keeps its failures until its wait is over),
    /// and the records left empty, so the book stays as small as the recent traffic.
    fn forget_old(&mut self, now: Instant) {
        let allowed = self.failures_allowed;
        self.records.retain(|_, r| {
            while r.connections.front().is_some_and(|t| now - *t >= MINUTE) {
                r.connections.pop_front();
            }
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
            !r.connections.is_empty() || r.failures > 0
        });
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

    fn book(per_minute: usize, failures: u32) -> AddressBook {
        AddressBook::new(&Limits {
            connections_per_minute: per_minute,
            failed_auths: failures,
            ..Limits::default()
        })
    }

    const A: IpAddr = IpAddr::V4(std::net::Ipv4Addr::new(127, 0, 0, 1));
    const B: IpAddr = IpAddr::V4(std::net::Ipv4Addr::new(127, 0, 0, 2));

    #[test]
    fn connections_per_minute_per_address() {
        let t0 = Instant::now();
        let mut b = book(3, 5);
        for _ in 0..3 {
            assert_eq!(b.connect(A, t0), Ok(()));
        }
        assert_eq!(b.connect(A, t0), Err(Refusal::TooFast));
        assert_eq!(b.connect(B, t0), Ok(()), "another address is not held back");
        assert_eq!(
            b.connect(A, t0 + MINUTE),
            Ok(()),
            "a minute later it may again"
        );
    }

    #[test]
    fn failures_make_an_address_wait_longer_each_time() {
        let t0 = Instant::now();
        let mut b = book(100, 2);
        b.failed(A, t0);
        assert_eq!(b.connect(A, t0), Ok(()), "one failure is allowed");
        b.failed(A, t0);
        assert_eq!(b.connect(A, t0), Err(Refusal::Waiting(FIRST_WAIT)));
        assert_eq!(b.connect(B, t0), Ok(()));
        let later = t0 + FIRST_WAIT;
        assert_eq!(b.connect(A, later), Ok(()), "the wait is over");
        b.failed(A, later);
        assert_eq!(b.connect(A, later), Err(Refusal::Waiting(FIRST_WAIT * 2)));
        b.succeeded(A);
        assert_eq!(
            b.connect(A, later),
            Ok(()),
            "a success forgets the failures"
        );
    }

    #[test]
    fn the_wait_is_capped_and_old_records_go() {
        assert_eq!(backoff(0), FIRST_WAIT);
        assert_eq!(backoff(40), LONGEST_WAIT);
        let t0 = Instant::now();
        let mut b = book(100, 1);
        b.connect(A, t0).unwrap();
        b.failed(A, t0);
        assert!(b.connect(A, t0 + LONGEST_WAIT * 2).is_ok());
        b.forget_old(t0 + LONGEST_WAIT * 4);
        assert!(b.records.is_empty());
    }
}
