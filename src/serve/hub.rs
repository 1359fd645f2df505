//! The lab as the instructor's dashboard sees it: who is connected, where each student
//! is, and their recent graded attempts, kept in memory from the events the student
//! sessions publish (connected, opened a step, graded an attempt, disconnected). No file
//! is read: a dashboard is woken when an event changes the state, and then asks for a
//! [`Board`] (a copy, so that no lock is held while it draws).
//!
//! Bounded: one row per open student session, [`KEPT_TRIES`] attempts per student, and
//! the attempts of a student with no session are dropped once they are older than
//! [`STUCK_WINDOW`]. A dashboard has at most one wake-up waiting in its inbox.

use std::collections::{BTreeMap, HashMap, VecDeque};
use std::net::SocketAddr;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::Sender;
use std::sync::{Arc, Mutex, MutexGuard, PoisonError};
use std::time::Instant;

use super::channel::Msg;
use crate::lab::{Board, Place, Row, STUCK_TRIES, STUCK_WINDOW, Stuck, Try};

/// The graded attempts kept per student (the newest).
pub const KEPT_TRIES: usize = 20;

/// What a student session tells the hub.
#[derive(Debug, Clone)]
pub enum Event {
    /// Session `seat` of student `id` (named `name` in the roster) from `peer` began.
    Connected {
        seat: u64,
        id: String,
        name: Option<String>,
        peer: SocketAddr,
        at: Instant,
    },
    /// Session `seat` is now at `place` (`None`: the map or the free explorer).
    Opened { seat: u64, place: Option<Place> },
    /// Session `seat` graded an attempt.
    Graded { seat: u64, attempt: Try },
    /// Session `seat` ended.
    Disconnected { seat: u64 },
}

/// An open session, as the hub keeps it.
struct Session {
    id: String,
    name: Option<String>,
    peer: SocketAddr,
    since: Instant,
    place: Option<Place>,
}

#[derive(Default)]
struct State {
    sessions: BTreeMap<u64, Session>,
    tries: HashMap<String, VecDeque<Try>>,
}

/// A dashboard to wake: its inbox, and whether a wake-up is waiting there already.
struct Watcher {
    seat: u64,
    tell: Sender<Msg>,
    waiting: Arc<AtomicBool>,
}

/// The hub the sessions publish to and the dashboards read.
#[derive(Default)]
pub struct Hub {
    state: Mutex<State>,
    watchers: Mutex<Vec<Watcher>>,
}

/// A lock, also after a panic elsewhere poisoned it (the data are plain bookkeeping).
fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(PoisonError::into_inner)
}

impl Hub {
    /// Takes in what a session tells, at `now`, and wakes the dashboards when it
    /// changed anything.
    pub fn publish(&self, event: Event, now: Instant) {
        let changed = {
            let mut state = lock(&self.state);
            let changed = state.apply(event);
            state.forget_old(now);
            changed
        };
        if changed {
            self.wake();
        }
    }

    /// Dashboard `seat` is woken through `tell` (with `Msg::Board`) when the state
    /// changes; it calls [`Hub::seen`] with the flag returned before reading the board.
    pub fn watch(&self, seat: u64, tell: Sender<Msg>) -> Arc<AtomicBool> {
        let waiting = Arc::new(AtomicBool::new(false));
        lock(&self.watchers).push(Watcher {
            seat,
            tell,
            waiting: waiting.clone(),
        });
        waiting
    }

    /// Dashboard `seat` is gone.
    pub fn unwatch(&self, seat: u64) {
        lock(&self.watchers).retain(|w| w.seat != seat);
    }

    /// The dashboard holding `waiting` took its wake-up: the next change wakes it again.
    pub fn seen(waiting: &AtomicBool) {
        waiting.store(false, Ordering::SeqCst);
    }

    /// The state at `now`, copied.
    pub fn board(&self, now: Instant) -> Board {
        lock(&self.state).board(now)
    }

    /// Sends each dashboard one wake-up, unless one is waiting in its inbox already.
    fn wake(&self) {
        for w in lock(&self.watchers).iter() {
            if !w.waiting.swap(true, Ordering::SeqCst) {
                let _ = w.tell.send(Msg::Board);
            }
        }
    }
}

impl State {
    /// Applies `event`; whether anything changed.
    fn apply(&mut self, event: Event) -> bool {
        match event {
            Event::Connected {
                seat,
                id,
                name,
                peer,
                at,
            } => {
                self.sessions.insert(
                    seat,
                    Session {
                        id,
                        name,
                        peer,
                        since: at,
                        place: None,
                    },
                );
                true
            }
            Event::Opened { seat, place } => match self.sessions.get_mut(&seat) {
                Some(s) if s.place != place => {
                    s.place = place;
                    true
                }
                _ => false,
            },
            Event::Graded { seat, attempt } => {
                let Some(s) = self.sessions.get(&seat) else {
                    return false;
                };
                let tries = self.tries.entry(s.id.clone()).or_default();
                if tries.len() >= KEPT_TRIES {
                    tries.pop_front();
                }
                tries.push_back(attempt);
                true
            }
            Event::Disconnected { seat } => self.sessions.remove(&seat).is_some(),
        }
    }

    /// Drops the attempts of students with no session once they no longer count.
    fn forget_old(&mut self, now: Instant) {
        let sessions = &self.sessions;
        self.tries.retain(|id, tries| {
            sessions.values().any(|s| &s.id == id)
                || tries
                    .back()
                    .is_some_and(|t| now.saturating_duration_since(t.at) < STUCK_WINDOW)
        });
    }

    fn board(&self, now: Instant) -> Board {
        let mut board = Board::default();
        for (&seat, s) in &self.sessions {
            let tries = self.tries.get(&s.id);
            let stuck = tries.and_then(|t| stuck(t, now));
            if let Some((_, expires)) = &stuck {
                board.expires = Some(board.expires.map_or(*expires, |e| e.min(*expires)));
            }
            board.rows.push(Row {
                seat,
                id: s.id.clone(),
                name: s.name.clone(),
                peer: s.peer,
                since: s.since,
                place: s.place,
                stuck: stuck.map(|(s, _)| s),
            });
            if let Some(t) = tries {
                board
                    .tries
                    .insert(s.id.clone(), t.iter().cloned().collect());
            }
        }
        board
    }
}

/// Whether `tries` (newest last) show a student stuck at `now`: on the exercise of the
/// newest wrong try that has [`STUCK_TRIES`] wrong tries within the window since its
/// last right one; with when that ends (its oldest counted try leaves the window).
fn stuck(tries: &VecDeque<Try>, now: Instant) -> Option<(Stuck, Instant)> {
    let recent = |t: &&Try| now.saturating_duration_since(t.at) < STUCK_WINDOW;
    let mut seen: Vec<&str> = Vec::new();
    for newest in tries.iter().rev().filter(recent).filter(|t| !t.correct) {
        if seen.contains(&newest.exercise.as_str()) {
            continue;
        }
        seen.push(&newest.exercise);
        let wrong: Vec<&Try> = tries
            .iter()
            .rev()
            .filter(recent)
            .filter(|t| t.exercise == newest.exercise)
            .take_while(|t| !t.correct)
            .collect();
        if let Some(third) = wrong.get(STUCK_TRIES - 1) {
            let stuck = Stuck {
                wrong: wrong.len(),
                last: newest.clone(),
            };
            return Some((stuck, third.at + STUCK_WINDOW));
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::text::Said;
    use std::time::Duration;

    fn place(step: usize) -> Place {
        Place { course: 0, step }
    }

    fn attempt(exercise: &str, correct: bool, typed: &str, at: Instant) -> Try {
        Try {
            exercise: exercise.into(),
            place: place(4),
            correct,
            typed: typed.into(),
            said: (!correct).then(|| Said::same("degrees as radians")),
            at,
        }
    }

    fn connect(hub: &Hub, seat: u64, id: &str, at: Instant) {
        hub.publish(
            Event::Connected {
                seat,
                id: id.into(),
                name: None,
                peer: SocketAddr::from(([127, 0, 0, 1], 4000 + seat as u16)),
                at,
            },
            at,
        );
    }

    fn grade(hub: &Hub, seat: u64, t: Try) {
        let at = t.at;
        hub.publish(Event::Graded { seat, attempt: t }, at);
    }

    #[test]
    fn three_wrong_tries_make_a_student_stuck_and_a_right_one_ends_it() {
        let hub = Hub::default();
        let t0 = Instant::now();
        connect(&hub, 1, "kim", t0);
        for (i, typed) in ["30", "0.5", "1/6"].iter().enumerate() {
            let at = t0 + Duration::from_secs(10 * i as u64 + 10);
            assert!(hub.board(at).rows[0].stuck.is_none(), "not yet at try {i}");
            grade(&hub, 1, attempt("rz/angle", false, typed, at));
        }
        let now = t0 + Duration::from_secs(40);
        let board = hub.board(now);
        let stuck = board.rows[0].stuck.as_ref().expect("stuck after 3 wrong");
        assert_eq!((stuck.wrong, stuck.last.typed.as_str()), (3, "1/6"));
        assert_eq!(
            board.expires,
            Some(t0 + Duration::from_secs(10) + STUCK_WINDOW)
        );
        // The first wrong try leaves the window: two are left.
        assert!(
            hub.board(t0 + STUCK_WINDOW + Duration::from_secs(11)).rows[0]
                .stuck
                .is_none()
        );
        grade(&hub, 1, attempt("rz/angle", true, "pi/6", now));
        assert!(hub.board(now).rows[0].stuck.is_none());
    }

    #[test]
    fn wrong_tries_count_per_exercise() {
        let hub = Hub::default();
        let t0 = Instant::now();
        connect(&hub, 1, "kim", t0);
        for (i, ex) in ["a", "b", "a", "b"].iter().enumerate() {
            grade(
                &hub,
                1,
                attempt(ex, false, "x", t0 + Duration::from_secs(i as u64)),
            );
        }
        assert!(hub.board(t0).rows[0].stuck.is_none());
        grade(
            &hub,
            1,
            attempt("b", false, "y", t0 + Duration::from_secs(5)),
        );
        let board = hub.board(t0 + Duration::from_secs(6));
        let stuck = board.rows[0].stuck.as_ref().unwrap();
        assert_eq!((stuck.last.exercise.as_str(), stuck.wrong), ("b", 3));
    }

    #[test]
    fn rows_follow_sessions_and_old_tries_are_forgotten() {
        let hub = Hub::default();
        let t0 = Instant::now();
        connect(&hub, 1, "kim", t0);
        connect(&hub, 2, "lee", t0);
        hub.publish(
            Event::Opened {
                seat: 2,
                place: Some(place(4)),
            },
            t0,
        );
        grade(&hub, 2, attempt("a", false, "x", t0));
        // An attempt from a seat the hub does not know counts nowhere.
        grade(&hub, 9, attempt("a", false, "x", t0));
        let board = hub.board(t0);
        assert_eq!(board.rows.len(), 2);
        assert_eq!(board.rows[1].place, Some(place(4)));
        assert_eq!(board.tries["lee"].len(), 1);
        assert!(!board.tries.contains_key("kim"));
        hub.publish(Event::Disconnected { seat: 2 }, t0);
        assert_eq!(hub.board(t0).rows.len(), 1);
        assert_eq!(lock(&hub.state).tries.len(), 1, "kept while recent");
        hub.publish(Event::Disconnected { seat: 1 }, t0 + STUCK_WINDOW);
        assert!(lock(&hub.state).tries.is_empty());
    }

    #[test]
    fn tries_are_bounded() {
        let hub = Hub::default();
        let t0 = Instant::now();
        connect(&hub, 1, "kim", t0);
        for i in 0..KEPT_TRIES + 5 {
            grade(&hub, 1, attempt("a", true, &i.to_string(), t0));
        }
        let board = hub.board(t0);
        assert_eq!(board.tries["kim"].len(), KEPT_TRIES);
        assert_eq!(board.tries["kim"][0].typed, "5");
    }

    #[test]
    fn a_dashboard_has_at_most_one_wake_up_waiting() {
        let hub = Hub::default();
        let (tell, inbox) = std::sync::mpsc::channel();
        let waiting = hub.watch(7, tell);
        let t0 = Instant::now();
        connect(&hub, 1, "kim", t0);
        connect(&hub, 2, "lee", t0);
        assert_eq!(inbox.try_iter().count(), 1);
        Hub::seen(&waiting);
        // Nothing changes: no wake-up.
        hub.publish(
            Event::Opened {
                seat: 1,
                place: None,
            },
            t0,
        );
        assert_eq!(inbox.try_iter().count(), 0);
        hub.publish(Event::Disconnected { seat: 1 }, t0);
        assert_eq!(inbox.try_iter().count(), 1);
        hub.unwatch(7);
        Hub::seen(&waiting);
        hub.publish(Event::Disconnected { seat: 2 }, t0);
        assert_eq!(inbox.try_iter().count(), 0);
    }
}
