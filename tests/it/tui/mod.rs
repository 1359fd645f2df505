//! The tutor's behaviour: keys, walks through lessons, the session host, the byte
//! decoder and backend, the panic hook, and the tutor in a real pseudo-terminal.

mod explorer_flow;
mod gap_fill;
mod heading_keys;
mod keys_from_one;
mod next_lesson;
mod panic_hook;
mod prerequisites;
mod props;
mod prose_pages;
mod real_terminal;
mod session;
mod step_ranges;
mod terminal_keys;
mod typing_is_text;
mod walks;
