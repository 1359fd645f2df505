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

use super::channel::Msg;
use super::data::DataDir;
use super::enrol::CodeSource;
use super::hooks::{Hooks, Typing};
use super::hub::Hub;
use super::limits::{AddressBook, Limits, Refusal, StudentBook};
use super::log::Log;
use super::roster::{self, Roster, Student, valid_id};
use crate::lesson::course::Course;
use crate::progress::{now, replace_file, rfc3339};

/// The server's settings.
#[derive(Debug, Clone)]
pub struct Settings {
    /// The limits.
    pub limits: Limits,
    /// Where the class code that enrols a new key comes from, when enrolment is on.
    pub enrol: Option<CodeSource>,
    /// Enrolment may make a new id (else only a roster id without a key is enrolled).
    pub enrol_new_ids: bool,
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

/// The roster last taken, and the file's modification time and length at the last read.
#[derive(Default)]
struct RosterCache {
    stamp: Option<(SystemTime, u64)>,
    /// Whether the file was read at all.
    read: bool,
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
    students: Mutex<StudentBook>,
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
            students: Mutex::new(StudentBook::new(&settings.limits)),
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

    /// A connection from `addr`: counted as pending, or refused by the per-address limit.
    pub fn connect(&self, addr: IpAddr) -> Result<(), Refusal> {
        lock(&self.addresses).connect(addr, Instant::now())
    }

    /// A connection from `addr` signed in as student `id`: no longer pending for the
    /// address, and counted for the student (refused when the student signed in too
    /// often in the last minute).
    pub fn signed_in(&self, addr: IpAddr, id: &str) -> Result<(), Refusal> {
        lock(&self.addresses).signed_in(addr);
        lock(&self.students).sign_in(id, Instant::now())
    }

    /// A connection from `addr` that never signed in ended; `failed` when it counts as a
    /// failed sign-in.
    pub fn ended_unsigned(&self, addr: IpAddr, failed: bool) {
        lock(&self.addresses).ended_unsigned(addr, failed, Instant::now());
    }

    /// How long `addr`'s enrolment door is still closed.
    pub fn waiting(&self, addr: IpAddr) -> Option<std::time::Duration> {
        lock(&self.addresses).waiting(addr, Instant::now())
    }

    /// Whether `typed` is the class code, for a client at `addr`: counted as a failure
    /// unless right; refused unchecked while the address waits. Blocking (the code file).
    pub fn check_code(&self, addr: IpAddr, typed: &str) -> Result<bool, Refusal> {
        lock(&self.addresses).try_code(addr, Instant::now())?;
        let right = self
            .code()
            .is_some_and(|code| super::enrol::code_matches(typed, &code));
        if right {
            lock(&self.addresses).code_right(addr);
        }
        Ok(right)
    }

    /// The class code now, when enrolment is open. Blocking (the code file).
    pub fn code(&self) -> Option<String> {
        self.settings.enrol.as_ref()?.code()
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

    /// Seat `number` is for student `id`; refused (with the number open) when the student
    /// has all the sessions allowed already.
    pub fn claim(&self, number: u64, id: &str) -> Result<(), usize> {
        let mut seats = lock(&self.seats);
        let most = self.settings.limits.per_student;
        let open = seats
            .values()
            .filter(|s| s.student.as_deref() == Some(id))
            .count();
        if open >= most {
            return Err(open);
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
    /// instructor's edits count without a restart). A roster that cannot be read, or is
    /// bad, keeps the last good one, and is logged with its place (never shown to a
    /// student). Blocking.
    pub fn roster(&self) -> Arc<Roster> {
        let path = self.data.roster();
        let stamp = std::fs::metadata(&path)
            .ok()
            .map(|m| (m.modified().unwrap_or(SystemTime::UNIX_EPOCH), m.len()));
        let mut cache = lock(&self.roster);
        if cache.stamp == stamp && cache.read {
            return cache.roster.clone();
        }
        cache.stamp = stamp;
        cache.read = true;
        match Roster::read(&path) {
            Ok(roster) => {
                self.log.line(format_args!(
                    "roster: {} students in {}",
                    roster.students.len(),
                    path.display()
                ));
                cache.roster = Arc::new(roster);
            }
            Err(e) => self.log.line(format_args!(
                "roster not taken, the last good one ({} students) is kept: {e}",
                cache.roster.students.len()
            )),
        }
        cache.roster.clone()
    }

    /// Takes `roster` (read and found good at start) as the roster.
    pub fn set_roster(&self, roster: Roster) {
        let path = self.data.roster();
        let stamp = std::fs::metadata(&path)
            .ok()
            .map(|m| (m.modified().unwrap_or(SystemTime::UNIX_EPOCH), m.len()));
        let mut cache = lock(&self.roster);
        *cache = RosterCache {
            stamp,
            read: true,
            roster: Arc::new(roster),
        };
    }

    /// Binds `key` to student `id` in the roster, named `name` when the roster has no name
    /// for the id: when `id` is a valid id with no key yet, not an instructor's, and on
    /// the roster (or enrolment may make new ids). The student as now enrolled, or the
    /// real reason for the log (the student is told only that the id cannot be
    /// enrolled). Blocking.
    pub fn enrol(&self, id: &str, name: &str, key: &PublicKey) -> Result<Student, String> {
        if !valid_id(id) {
            return Err(format!(
                "not an id (1 to {} of a-z, 0-9, '.', '_' and '-', starting with a letter or digit)",
                roster::MAX_ID
            ));
        }
        // One enrolment at a time: the file is read, edited and replaced whole.
        let _one = lock(&self.roster);
        let path = self.data.roster();
        let text = match crate::files::read_capped(&path, 4 << 20) {
            Ok(bytes) => {
                String::from_utf8(bytes).map_err(|_| "the roster is not UTF-8 text".to_string())?
            }
            Err(e) if e.is_not_found() => String::new(),
            Err(e) => return Err(format!("the roster cannot be read: {e}")),
        };
        let current = Roster::parse(&text)
            .map_err(|bad| format!("the roster is bad: {}", bad.in_file(&path)))?;
        if let Some(s) = current.by_key(key.key_data()) {
            return Err(format!("the key is enrolled already, as '{}'", s.id));
        }
        let existing = current.by_id(id);
        // An instructor's id is never taken by enrolment (the class code would open the
        // dashboard); the instructor adds their keys to the roster.
        if existing.is_some_and(|s| s.instructor) {
            return Err("it is an instructor's id".into());
        }
        if existing.is_some_and(|s| !s.keys.is_empty()) {
            return Err("it has a key already".into());
        }
        if existing.is_none() && !self.settings.enrol_new_ids {
            return Err("it is not on the roster (and --enrol-new-ids is off)".into());
        }
        let name = name.trim();
        let name = (existing.is_none_or(|s| s.name.is_none()) && !name.is_empty()).then_some(name);
        let line = key.to_openssh().map_err(|e| e.to_string())?;
        let edited = super::edit::add_key(&text, id, &line, name, Some(&rfc3339(now())), true)?;
        let roster = Roster::parse(&edited)
            .map_err(|bad| format!("the roster would be bad: {}", bad.what))?;
        let student = roster
            .by_id(id)
            .cloned()
            .ok_or_else(|| "the id is not in the edited roster".to_string())?;
        replace_file(&path, edited.as_bytes())
            .map_err(|e| format!("the roster cannot be written: {e}"))?;
        Ok(student)
    }
}
