//! What every connection of a server shares: the settings, the lessons (loaded once),
//! the class secret, the roster, the per-address limits, the open sessions and the hub
//! of the dashboards. Locks are
//! held only for bookkeeping, never across I/O or an `await`; the roster's methods read
//! and write files and are called off the async threads.

use std::collections::HashMap;
use std::net::IpAddr;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::mpsc::Sender;
use std::sync::{Arc, Mutex, MutexGuard, PoisonError};
use std::time::{Instant, SystemTime};

use russh::keys::PublicKey;

use super::data::DataDir;
use super::hooks::{Hooks, Typing};
use super::hub::Hub;
use super::limits::{AddressBook, Limits, Refusal};
use super::log::Log;
use super::roster::{self, Roster, valid_id};
use super::seat::Msg;
use crate::progress::{now, replace_file, rfc3339};
use crate::tui::course::Course;

/// The server's settings.
#[derive(Debug, Clone)]
pub struct Settings {
    /// The limits.
    pub limits: Limits,
    /// The class code that enrols a new key, when enrolment is on.
    pub enrol: Option<String>,
    /// The explorer's frames per second.
    pub fps: u32,
    /// A lesson opens only once its prerequisites are done.
    pub require_prereqs: bool,
}

/// An open session: whom it is for (once known) and how to tell it something.
struct Seat {
    student: Option<String>,
    tell: Sender<Msg>,
}

/// The roster as last read, and the file's modification time and length then.
#[derive(Default)]
struct RosterCache {
    stamp: Option<(SystemTime, u64)>,
    roster: Arc<Roster>,
}

/// Everything the connections share.
pub struct Shared {
    /// The settings.
    pub settings: Settings,
    /// The data directory.
    pub data: DataDir,
    /// The lessons, loaded once.
    pub courses: Arc<[Course]>,
    /// The lesson files that could not be loaded.
    pub load_errors: Vec<String>,
    /// The class secret, mixed into every student's exercise data.
    pub secret: Vec<u8>,
    /// The async runtime (session threads send through it).
    pub runtime: tokio::runtime::Handle,
    /// The lab's live state, for the instructors' dashboards.
    pub hub: Hub,
    /// The server's log.
    pub log: Log,
    /// How student sessions take what their students type.
    pub typing: Typing,
    addresses: Mutex<AddressBook>,
    seats: Mutex<HashMap<u64, Seat>>,
    roster: Mutex<RosterCache>,
    next: AtomicU64,
    stopping: AtomicBool,
}

/// A lock, also after a panic elsewhere poisoned it (the data are plain bookkeeping).
fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(PoisonError::into_inner)
}

impl Shared {
    /// The shared state of a server.
    pub fn new(
        settings: Settings,
        data: DataDir,
        lessons: (Vec<Course>, Vec<String>),
        secret: Vec<u8>,
        hooks: Hooks,
        runtime: tokio::runtime::Handle,
    ) -> Self {
        Shared {
            addresses: Mutex::new(AddressBook::new(&settings.limits)),
            settings,
            data,
            courses: lessons.0.into(),
            load_errors: lessons.1,
            secret,
            runtime,
            hub: Hub::default(),
            log: hooks.log,
            typing: hooks.typing,
            seats: Mutex::new(HashMap::new()),
            roster: Mutex::new(RosterCache::default()),
            next: AtomicU64::new(1),
            stopping: AtomicBool::new(false),
        }
    }

    /// A new connection's number, for the log.
    pub fn number(&self) -> u64 {
        self.next.fetch_add(1, Ordering::Relaxed)
    }

    /// A connection from `addr`: counted, or refused by the per-address limits.
    pub fn connect(&self, addr: IpAddr) -> Result<(), Refusal> {
        lock(&self.addresses).connect(addr, Instant::now())
    }

    /// A failed sign-in from `addr`.
    pub fn failed(&self, addr: IpAddr) {
        lock(&self.addresses).failed(addr, Instant::now());
    }

    /// A successful sign-in from `addr`.
    pub fn succeeded(&self, addr: IpAddr) {
        lock(&self.addresses).succeeded(addr);
    }

    /// Whether the server is stopping.
    pub fn stopping(&self) -> bool {
        self.stopping.load(Ordering::SeqCst)
    }

    /// A place for a new session (`number` is its connection's), told through `tell`;
    /// refused when the server is full or stopping.
    pub fn open_seat(&self, number: u64, tell: Sender<Msg>) -> Result<(), String> {
        let mut seats = lock(&self.seats);
        if self.stopping() {
            return Err("gimbal: the lab server is stopping; connect again later.".into());
        }
        if seats.len() >= self.settings.limits.sessions {
            return Err(format!(
                "gimbal: the lab server is full ({} sessions); try again in a few minutes.",
                self.settings.limits.sessions
            ));
        }
        seats.insert(
            number,
            Seat {
                student: None,
                tell,
            },
        );
        Ok(())
    }

    /// Seat `number` is for student `id`; refused when the student has all the sessions
    /// allowed already.
    pub fn claim(&self, number: u64, id: &str) -> Result<(), String> {
        let mut seats = lock(&self.seats);
        let most = self.settings.limits.per_student;
        let open = seats
            .values()
            .filter(|s| s.student.as_deref() == Some(id))
            .count();
        if open >= most {
            return Err(format!(
                "gimbal: you have {open} sessions open already (at most {most}); close one first."
            ));
        }
        if let Some(seat) = seats.get_mut(&number) {
            seat.student = Some(id.to_string());
        }
        Ok(())
    }

    /// Seat `number` (a dashboard) is woken by the hub when the lab changes: the flag
    /// to give back to `Hub::seen`, or `None` when the seat is not open.
    pub fn watch(&self, number: u64) -> Option<Arc<AtomicBool>> {
        let tell = lock(&self.seats).get(&number)?.tell.clone();
        Some(self.hub.watch(number, tell))
    }

    /// Seat `number`'s session has ended.
    pub fn close_seat(&self, number: u64) {
        lock(&self.seats).remove(&number);
    }

    /// How many sessions are open.
    pub fn seats_open(&self) -> usize {
        lock(&self.seats).len()
    }

    /// Stops taking sessions and tells every open one to end.
    pub fn stop_all(&self) {
        let seats = lock(&self.seats);
        self.stopping.store(true, Ordering::SeqCst);
        for seat in seats.values() {
            let _ = seat.tell.send(Msg::Stop);
        }
    }

    /// The roster, read again when the file changed since the last read (so the
    /// instructor's edits count without a restart). An unreadable file keeps the last
    /// roster read, and is logged. Blocking.
    pub fn roster(&self) -> Arc<Roster> {
        let path = self.data.roster();
        let stamp = std::fs::metadata(&path)
            .ok()
            .map(|m| (m.modified().unwrap_or(SystemTime::UNIX_EPOCH), m.len()));
        let mut cache = lock(&self.roster);
        if cache.stamp.is_some() && cache.stamp == stamp {
            return cache.roster.clone();
        }
        match Roster::read(&path) {
            Ok(roster) => {
                for p in &roster.problems {
                    self.log.line(format_args!("{}: {p}", path.display()));
                }
                self.log.line(format_args!(
                    "roster: {} students in {}",
                    roster.students.len(),
                    path.display()
                ));
                cache.roster = Arc::new(roster);
                cache.stamp = stamp;
            }
            Err(e) => self
                .log
                .line(format_args!("roster not read, the last one is kept: {e}")),
        }
        cache.roster.clone()
    }

    /// Binds `key` to student `id` in the roster (a block appended to the file), when `id`
    /// is a valid id that has no key yet; else why not, in a line for the student.
    /// Blocking.
    pub fn enrol(&self, id: &str, key: &PublicKey) -> Result<(), String> {
        if !valid_id(id) {
            return Err(format!(
                "a student id is 1 to {} of a-z, 0-9, '.', '_' and '-', starting with a letter or digit",
                roster::MAX_ID
            ));
        }
        // One enrolment at a time: the file is read, extended and replaced whole.
        let _one = lock(&self.roster);
        let path = self.data.roster();
        let text = match crate::files::read_capped(&path, 4 << 20) {
            Ok(bytes) => {
                String::from_utf8(bytes).map_err(|_| "the roster is not text".to_string())?
            }
            Err(e) if e.is_not_found() => String::new(),
            Err(e) => return Err(format!("the roster cannot be read: {e}")),
        };
        let current = Roster::parse(&text).map_err(|e| format!("the roster is broken: {e}"))?;
        if current.by_key(key.key_data()).is_some() {
            return Err("this key is enrolled already: connect again".into());
        }
        // An instructor's id is never taken by enrolment (the class code would open the
        // dashboard); the instructor adds their keys to the roster.
        if current.by_id(id).is_some_and(|s| s.instructor) {
            return Err(format!("'{id}' is not a student id: choose another one"));
        }
        if current.by_id(id).is_some_and(|s| !s.keys.is_empty()) {
            return Err(format!(
                "'{id}' has a key already: if it is yours, ask your instructor to add this key too"
            ));
        }
        let block = roster::enrolment_block(id, key, &rfc3339(now()))?;
        let mut text = text;
        text.push_str(&block);
        replace_file(&path, text.as_bytes())
            .map_err(|e| format!("the roster cannot be written: {e}"))
    }
}
