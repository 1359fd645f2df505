//! The progress store against real files: round trips, locks, other processes, and
//! another user on a shared host.

mod second_user;
mod store;
