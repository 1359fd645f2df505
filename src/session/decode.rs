//! From the bytes a terminal sends to key events: UTF-8 text, control keys, CSI and SS3
//! keys with their modifiers (xterm's `ESC[1;5A`, `ESC[3~`, `ESC OP`, the Linux console's
//! `ESC[[A`, kitty's `ESC[99;5u`), Alt as a leading ESC, and bracketed paste. Keys decode
//! as crossterm decodes them in raw mode (an upper-case letter carries Shift, `\n` is
//! Ctrl-J), so the tutor reacts to them in the same way, whoever reads the bytes: the
//! local terminal's input thread, or a network channel.
//!
//! Unlike crossterm's parser, a bracketed paste cannot swallow the keyboard: a paste
//! ends at its end marker `ESC[201~`, at a Ctrl-C byte (terminals do not paste control
//! characters; the Ctrl-C is then a key), or `PASTE_TIMEOUT` after it began; and it keeps
//! at most `PASTE_MAX` bytes.
//!
//! The escape strings a terminal sends back to queries — OSC (`ESC ]`), DCS (`ESC P`),
//! APC (`ESC _`), PM (`ESC ^`) and SOS (`ESC X`), ended by ST (`ESC \`) or BEL — are
//! swallowed whole and never become keys (`ESC ] 0 ; q BEL` is not `q`). Like a paste,
//! a string cannot swallow the keyboard: it ends at a Ctrl-C byte (then a key), after
//! `STRING_MAX` bytes, or `STRING_TIMEOUT` after it began. A sequence cut off at the end of the bytes waits
//! `ESC_WAIT` for the rest (a lone ESC is then the Esc key). Time is given by the
//! caller, never read here: `deadline` says when the decoder wants to be woken.

use std::time::{Duration, Instant};

use crossterm::event::{Event, KeyCode, KeyEvent, KeyModifiers};

/// How long an unfinished escape sequence waits for its next byte.
pub const ESC_WAIT: Duration = Duration::from_millis(50);

/// The longest a bracketed paste may last before it is ended (whatever came is pasted).
pub const PASTE_TIMEOUT: Duration = Duration::from_secs(2);

/// The most bytes of one paste kept; the rest, up to its end, is dropped.
pub const PASTE_MAX: usize = 64 * 1024;

/// The most bytes of one escape string swallowed; after them, bytes are keys again.
pub const STRING_MAX: usize = 4096;

/// The longest an escape string may last before bytes are keys again.
pub const STRING_TIMEOUT: Duration = Duration::from_secs(1);

/// The longest escape sequence waited for; a longer one is dropped as noise.
const SEQUENCE_MAX: usize = 64;

const ESC: u8 = 0x1b;
const PASTE_END: &[u8] = b"\x1b[201~";

/// A bracketed paste being received.
#[derive(Debug)]
struct Paste {
    text: Vec<u8>,
    /// The bytes of what may be the end marker, not yet known to be text.
    held: usize,
    began: Instant,
}

impl Paste {
    fn push(&mut self, b: u8) {
        if self.text.len() < PASTE_MAX {
            self.text.push(b);
        }
    }

    /// Takes one byte; true when it completed the end marker.
    fn take(&mut self, b: u8) -> bool {
        if b == PASTE_END[self.held] {
            self.held += 1;
            return self.held == PASTE_END.len();
        }
        for &h in &PASTE_END[..self.held] {
            self.push(h);
        }
        self.held = 0;
        if b == PASTE_END[0] {
            self.held = 1;
        } else {
            self.push(b);
        }
        false
    }

    fn event(self) -> Option<Event> {
        let mut text = self.text;
        text.extend_from_slice(&PASTE_END[..self.held]);
        text.truncate(PASTE_MAX);
        (!text.is_empty()).then(|| Event::Paste(String::from_utf8_lossy(&text).into_owned()))
    }
}

/// An escape string (OSC, DCS, APC, PM, SOS) being swallowed.
#[derive(Debug)]
struct EscString {
    /// Its bytes so far.
    len: usize,
    /// The last byte was ESC (the start of ST, or of what ends the string).
    esc: bool,
    began: Instant,
}

/// What a byte did to an escape string.
enum StringByte {
    /// Swallowed.
    Inside,
    /// The string ended with this byte.
    Ended,
    /// The string ended before this byte, which is decoded again.
    EndedBefore,
}

impl EscString {
    fn take(&mut self, b: u8) -> StringByte {
        self.len += 1;
        match (self.esc, b) {
            (true, b'\\') => StringByte::Ended,
            // ESC and anything else: the string is cut, the ESC begins what follows.
            (true, _) => StringByte::EndedBefore,
            (false, ESC) => {
                self.esc = true;
                StringByte::Inside
            }
            // BEL ends an OSC; CAN and SUB cancel any string; Ctrl-C is a key.
            (false, 0x07 | 0x18 | 0x1a) => StringByte::Ended,
            (false, 0x03) => StringByte::EndedBefore,
            _ if self.len >= STRING_MAX => StringByte::Ended,
            _ => StringByte::Inside,
        }
    }
}

/// The decoder's state between reads.
#[derive(Debug, Default)]
pub struct Decoder {
    /// The start of a sequence (or of a UTF-8 character) whose rest has not come yet.
    pending: Vec<u8>,
    /// When the pending bytes arrived.
    pending_since: Option<Instant>,
    paste: Option<Paste>,
    string: Option<EscString>,
}

/// What the bytes at the start of a buffer are.
enum Parsed {
    Key(KeyEvent, usize),
    PasteStart(usize),
    /// The introducer of an escape string (its contents follow).
    StringStart(usize),
    /// Bytes that mean nothing to the tutor (focus reports, mouse, unknown keys).
    Skip(usize),
    Incomplete,
}

fn key(code: KeyCode, mods: KeyModifiers) -> KeyEvent {
    KeyEvent::new(code, mods)
}

/// A character as crossterm reports it: an upper-case letter with Shift.
fn char_key(c: char, mods: KeyModifiers) -> KeyEvent {
    let shift = if c.is_uppercase() {
        KeyModifiers::SHIFT
    } else {
        KeyModifiers::NONE
    };
    key(KeyCode::Char(c), mods | shift)
}

/// The modifiers of an xterm modifier parameter (1 + Shift 1, Alt 2, Ctrl 4, Meta 8).
fn modifiers(param: Option<u32>) -> KeyModifiers {
    let bits = param.unwrap_or(1).saturating_sub(1);
    let mut m = KeyModifiers::NONE;
    if bits & 1 != 0 {
        m |= KeyModifiers::SHIFT;
    }
    if bits & (2 | 8) != 0 {
        m |= KeyModifiers::ALT;
    }
    if bits & 4 != 0 {
        m |= KeyModifiers::CONTROL;
    }
    m
}

/// The key of one byte that is not ESC and not part of a multi-byte character.
fn single(b: u8) -> Option<KeyEvent> {
    let none = KeyModifiers::NONE;
    let ctrl = KeyModifiers::CONTROL;
    Some(match b {
        b'\r' => key(KeyCode::Enter, none),
        b'\t' => key(KeyCode::Tab, none),
        0x7f => key(KeyCode::Backspace, none),
        0 => key(KeyCode::Char(' '), ctrl),
        0x01..=0x1a => key(KeyCode::Char(char::from(b - 1 + b'a')), ctrl),
        0x1c..=0x1f => key(KeyCode::Char(char::from(b - 0x1c + b'4')), ctrl),
        0x20..=0x7e => char_key(char::from(b), none),
        _ => return None,
    })
}

/// A UTF-8 character at the start of `buf`: the key and its length.
fn utf8(buf: &[u8], mods: KeyModifiers) -> Parsed {
    let len = match buf[0] {
        0xc2..=0xdf => 2,
        0xe0..=0xef => 3,
        0xf0..=0xf4 => 4,
        _ => return Parsed::Skip(1),
    };
    let Some(bytes) = buf.get(..len) else {
        // A truncated character waits only if what came so far can start one.
        return match std::str::from_utf8(buf) {
            Err(e) if e.error_len().is_none() => Parsed::Incomplete,
            _ => Parsed::Skip(1),
        };
    };
    match std::str::from_utf8(bytes)
        .ok()
        .and_then(|s| s.chars().next())
    {
        Some(c) => Parsed::Key(char_key(c, mods), len),
        None => Parsed::Skip(1),
    }
}

/// One key (or paste start) at the start of `buf`.
fn parse(buf: &[u8]) -> Parsed {
    match buf[0] {
        ESC => escape(buf),
        b if b < 0x80 => match single(b) {
            Some(k) => Parsed::Key(k, 1),
            None => Parsed::Skip(1),
        },
        _ => utf8(buf, KeyModifiers::NONE),
    }
}

/// What follows an ESC.
fn escape(buf: &[u8]) -> Parsed {
    match buf.get(1) {
        None => Parsed::Incomplete,
        Some(b'[') => csi(buf),
        Some(b']' | b'P' | b'_' | b'^' | b'X') => Parsed::StringStart(2),
        Some(b'O') => match buf.get(2) {
            None => Parsed::Incomplete,
            Some(&f) => match final_key(f) {
                Some(code) => Parsed::Key(key(code, KeyModifiers::NONE), 3),
                None => Parsed::Skip(3),
            },
        },
        // ESC ESC: the first is the Esc key.
        Some(&ESC) => Parsed::Key(key(KeyCode::Esc, KeyModifiers::NONE), 1),
        Some(&b) if b < 0x80 => match single(b) {
            Some(k) => Parsed::Key(key(k.code, k.modifiers | KeyModifiers::ALT), 2),
            None => Parsed::Skip(2),
        },
        Some(_) => match utf8(&buf[1..], KeyModifiers::ALT) {
            Parsed::Key(k, n) => Parsed::Key(k, n + 1),
            Parsed::Skip(_) => Parsed::Skip(1),
            other => other,
        },
    }
}

/// The key of a CSI or SS3 sequence ending in `f` with no number before it.
fn final_key(f: u8) -> Option<KeyCode> {
    Some(match f {
        b'A' => KeyCode::Up,
        b'B' => KeyCode::Down,
        b'C' => KeyCode::Right,
        b'D' => KeyCode::Left,
        b'H' => KeyCode::Home,
        b'F' => KeyCode::End,
        b'P' => KeyCode::F(1),
        b'Q' => KeyCode::F(2),
        b'R' => KeyCode::F(3),
        b'S' => KeyCode::F(4),
        _ => return None,
    })
}

/// The key of `ESC[n~`.
fn tilde_key(n: u32) -> Option<KeyCode> {
    Some(match n {
        1 | 7 => KeyCode::Home,
        2 => KeyCode::Insert,
        3 => KeyCode::Delete,
        4 | 8 => KeyCode::End,
        5 => KeyCode::PageUp,
        6 => KeyCode::PageDown,
        11..=15 => KeyCode::F(u8::try_from(n - 10).ok()?),
        17..=21 => KeyCode::F(u8::try_from(n - 11).ok()?),
        23 | 24 => KeyCode::F(u8::try_from(n - 12).ok()?),
        _ => return None,
    })
}

/// The key of kitty's `ESC[code;mods u`.
fn unicode_key(code: u32, mods: KeyModifiers) -> Option<KeyEvent> {
    Some(match code {
        13 => key(KeyCode::Enter, mods),
        9 => key(KeyCode::Tab, mods),
        27 => key(KeyCode::Esc, mods),
        127 => key(KeyCode::Backspace, mods),
        c => char_key(char::from_u32(c)?, mods),
    })
}

/// A control sequence `ESC [ params final`.
fn csi(buf: &[u8]) -> Parsed {
    // The Linux console's F1–F5: ESC [ [ A … E.
    if buf.get(2) == Some(&b'[') {
        return match buf.get(3) {
            None => Parsed::Incomplete,
            Some(&f @ b'A'..=b'E') => {
                Parsed::Key(key(KeyCode::F(1 + f - b'A'), KeyModifiers::NONE), 4)
            }
            Some(_) => Parsed::Skip(4),
        };
    }
    let Some(end) = buf[2..].iter().position(|b| (0x40..=0x7e).contains(b)) else {
        return if buf.len() > SEQUENCE_MAX {
            Parsed::Skip(buf.len())
        } else {
            Parsed::Incomplete
        };
    };
    let len = 2 + end + 1;
    let body = &buf[2..2 + end];
    let fin = buf[2 + end];
    if !body.iter().all(|b| b.is_ascii_digit() || *b == b';') {
        // Private sequences (mouse `ESC[<…M`, `ESC[?…`): not keys.
        return Parsed::Skip(len);
    }
    let params: Vec<Option<u32>> = body
        .split(|b| *b == b';')
        .map(|p| std::str::from_utf8(p).ok().and_then(|s| s.parse().ok()))
        .collect();
    let first = params.first().copied().flatten();
    let mods = modifiers(params.get(1).copied().flatten());
    let code = match fin {
        b'~' => match first {
            Some(200) => return Parsed::PasteStart(len),
            Some(n) => tilde_key(n),
            None => None,
        },
        b'u' => {
            return match first.and_then(|c| unicode_key(c, mods)) {
                Some(k) => Parsed::Key(k, len),
                None => Parsed::Skip(len),
            };
        }
        b'Z' => return Parsed::Key(key(KeyCode::BackTab, KeyModifiers::SHIFT), len),
        f => final_key(f),
    };
    match code {
        Some(c) => Parsed::Key(key(c, mods), len),
        None => Parsed::Skip(len),
    }
}

impl Decoder {
    /// A decoder between keys: nothing pending, no paste.
    pub fn new() -> Self {
        Decoder::default()
    }

    /// The events of `bytes`, received at `now`.
    pub fn feed(&mut self, bytes: &[u8], now: Instant) -> Vec<Event> {
        let mut out = Vec::new();
        let mut buf = std::mem::take(&mut self.pending);
        buf.extend_from_slice(bytes);
        let mut i = 0;
        while i < buf.len() {
            if let Some(string) = &mut self.string {
                match string.take(buf[i]) {
                    StringByte::Inside => i += 1,
                    StringByte::Ended => {
                        i += 1;
                        self.string = None;
                    }
                    StringByte::EndedBefore => {
                        // The ESC before this byte (maybe of an earlier read) starts
                        // what follows.
                        if string.esc {
                            buf.insert(i, ESC);
                        }
                        self.string = None;
                    }
                }
                continue;
            }
            if let Some(paste) = &mut self.paste {
                let b = buf[i];
                i += 1;
                if b == 0x03 {
                    out.extend(self.end_paste());
                    out.push(Event::Key(key(KeyCode::Char('c'), KeyModifiers::CONTROL)));
                } else if paste.take(b) {
                    paste.held = 0;
                    out.extend(self.end_paste());
                }
                continue;
            }
            match parse(&buf[i..]) {
                Parsed::Key(k, n) => {
                    out.push(Event::Key(k));
                    i += n;
                }
                Parsed::PasteStart(n) => {
                    self.paste = Some(Paste {
                        text: Vec::new(),
                        held: 0,
                        began: now,
                    });
                    i += n;
                }
                Parsed::StringStart(n) => {
                    self.string = Some(EscString {
                        len: 0,
                        esc: false,
                        began: now,
                    });
                    i += n;
                }
                Parsed::Skip(n) => i += n,
                Parsed::Incomplete => {
                    self.pending = buf[i..].to_vec();
                    break;
                }
            }
        }
        self.pending_since = (!self.pending.is_empty()).then_some(now);
        out
    }

    fn end_paste(&mut self) -> Option<Event> {
        self.paste.take().and_then(Paste::event)
    }

    /// When the decoder wants `expire` to be called: an unfinished sequence's wait, a
    /// paste's or an escape string's timeout.
    pub fn deadline(&self) -> Option<Instant> {
        let pending = self.pending_since.map(|t| t + ESC_WAIT);
        let paste = self.paste.as_ref().map(|p| p.began + PASTE_TIMEOUT);
        let string = self.string.as_ref().map(|s| s.began + STRING_TIMEOUT);
        [pending, paste, string].into_iter().flatten().min()
    }

    /// The events of what has waited past its time by `now`: an unfinished sequence is
    /// taken as the key it starts (a lone ESC is the Esc key, ESC and a key is Alt and
    /// that key; the rest of a longer sequence, or half a character, is dropped);
    /// a paste past its timeout is ended with the text it has.
    pub fn expire(&mut self, now: Instant) -> Vec<Event> {
        let mut out = Vec::new();
        if self
            .paste
            .as_ref()
            .is_some_and(|p| now >= p.began + PASTE_TIMEOUT)
        {
            out.extend(self.end_paste());
        }
        if self
            .string
            .as_ref()
            .is_some_and(|s| now >= s.began + STRING_TIMEOUT)
        {
            self.string = None;
        }
        if self.pending_since.is_some_and(|t| now >= t + ESC_WAIT) {
            let pending = std::mem::take(&mut self.pending);
            self.pending_since = None;
            // An unfinished sequence's body, or half a character, is dropped.
            if pending.first() == Some(&ESC) {
                let k = match (pending.len(), pending.get(1).and_then(|&b| single(b))) {
                    (2, Some(k)) => key(k.code, k.modifiers | KeyModifiers::ALT),
                    _ => key(KeyCode::Esc, KeyModifiers::NONE),
                };
                out.push(Event::Key(k));
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ctrl_c() -> Event {
        Event::Key(key(KeyCode::Char('c'), KeyModifiers::CONTROL))
    }

    #[test]
    fn a_paste_start_without_an_end_lets_ctrl_c_through() {
        let now = Instant::now();
        let mut d = Decoder::new();
        assert_eq!(d.feed(b"\x1b[200~", now), vec![]);
        assert_eq!(d.feed(b"\x03", now), vec![ctrl_c()]);
        // Keys after it are keys again.
        let q = Event::Key(key(KeyCode::Char('q'), KeyModifiers::NONE));
        assert_eq!(d.feed(b"q", now), vec![q]);
    }

    #[test]
    fn a_paste_ends_at_its_marker_even_when_split() {
        let now = Instant::now();
        let mut d = Decoder::new();
        assert_eq!(d.feed(b"\x1b[200~[[1, 0],\x1b", now), vec![]);
        assert_eq!(d.feed(b"[201", now), vec![]);
        let pasted = Event::Paste("[[1, 0],".into());
        assert_eq!(
            d.feed(b"~x", now),
            vec![pasted, Event::Key(char_key('x', KeyModifiers::NONE))]
        );
    }

    #[test]
    fn a_paste_without_an_end_times_out_with_its_text() {
        let now = Instant::now();
        let mut d = Decoder::new();
        d.feed(b"\x1b[200~abc", now);
        assert_eq!(d.deadline(), Some(now + PASTE_TIMEOUT));
        assert_eq!(d.expire(now + PASTE_TIMEOUT / 2), vec![]);
        assert_eq!(
            d.expire(now + PASTE_TIMEOUT),
            vec![Event::Paste("abc".into())]
        );
        assert_eq!(d.deadline(), None);
        assert_eq!(d.feed(b"\x03", now), vec![ctrl_c()]);
    }

    #[test]
    fn a_paste_keeps_at_most_its_cap() {
        let now = Instant::now();
        let mut d = Decoder::new();
        d.feed(b"\x1b[200~", now);
        let big = vec![b'x'; PASTE_MAX + 1000];
        assert_eq!(d.feed(&big, now), vec![]);
        let out = d.feed(PASTE_END, now);
        assert_eq!(out, vec![Event::Paste("x".repeat(PASTE_MAX))]);
    }

    #[test]
    fn a_lone_esc_waits_then_is_the_esc_key() {
        let now = Instant::now();
        let mut d = Decoder::new();
        assert_eq!(d.feed(b"\x1b", now), vec![]);
        assert_eq!(d.deadline(), Some(now + ESC_WAIT));
        let esc = Event::Key(key(KeyCode::Esc, KeyModifiers::NONE));
        assert_eq!(d.expire(now + ESC_WAIT), vec![esc]);
        // A sequence split across reads is one key.
        assert_eq!(d.feed(b"\x1b[1;", now), vec![]);
        let up = Event::Key(key(KeyCode::Up, KeyModifiers::CONTROL));
        assert_eq!(d.feed(b"5A", now), vec![up]);
        assert_eq!(d.deadline(), None);
    }

    #[test]
    fn split_utf8_is_one_character() {
        let now = Instant::now();
        let mut d = Decoder::new();
        let theta = "θ".as_bytes();
        assert_eq!(d.feed(&theta[..1], now), vec![]);
        assert_eq!(
            d.feed(&theta[1..], now),
            vec![Event::Key(char_key('θ', KeyModifiers::NONE))]
        );
        // Bytes that are no UTF-8 are dropped.
        assert_eq!(d.feed(b"\xff\xfe", now), vec![]);
    }

    #[test]
    fn escape_strings_are_swallowed_whole_and_never_become_keys() {
        let now = Instant::now();
        let q = Event::Key(key(KeyCode::Char('q'), KeyModifiers::NONE));
        for string in [
            &b"\x1b]0;q\x07"[..],
            b"\x1bP+q\x1b\\",
            b"\x1b]11;rgb:0000/0000/0000\x1b\\",
            b"\x1b_Gq=1;OK\x1b\\",
            b"\x1b^qq\x1b\\",
            b"\x1bXqqq\x07",
        ] {
            let mut d = Decoder::new();
            assert_eq!(d.feed(string, now), vec![], "{string:?}");
            assert_eq!(d.feed(b"q", now), vec![q.clone()], "keys after it are keys");
            // Split anywhere, the same.
            for cut in 1..string.len() {
                let mut d = Decoder::new();
                let mut got = d.feed(&string[..cut], now);
                got.extend(d.feed(&string[cut..], now));
                got.extend(d.feed(b"q", now));
                assert_eq!(got, vec![q.clone()], "{string:?} cut at {cut}");
            }
        }
        // An ESC that does not end the string starts a key of its own.
        let mut d = Decoder::new();
        let up = Event::Key(key(KeyCode::Up, KeyModifiers::NONE));
        assert_eq!(d.feed(b"\x1b]0;q\x1b[A", now), vec![up.clone()]);
        let mut d = Decoder::new();
        assert_eq!(d.feed(b"\x1b]0;q\x1b", now), vec![]);
        assert_eq!(d.feed(b"[A", now), vec![up]);
    }

    #[test]
    fn an_escape_string_cannot_swallow_the_keyboard() {
        let now = Instant::now();
        let q = Event::Key(key(KeyCode::Char('q'), KeyModifiers::NONE));
        let mut d = Decoder::new();
        assert_eq!(d.feed(b"\x1b]0;title", now), vec![]);
        assert_eq!(d.feed(b"\x03", now), vec![ctrl_c()], "Ctrl-C is a key");
        let mut d = Decoder::new();
        let mut long = b"\x1bP".to_vec();
        long.extend(std::iter::repeat_n(b'x', STRING_MAX));
        assert_eq!(d.feed(&long, now), vec![]);
        assert_eq!(d.feed(b"q", now), vec![q.clone()], "past its bound");
        let mut d = Decoder::new();
        d.feed(b"\x1b]0;never ended", now);
        assert_eq!(d.deadline(), Some(now + STRING_TIMEOUT));
        assert_eq!(d.expire(now + STRING_TIMEOUT), vec![]);
        assert_eq!(d.feed(b"q", now), vec![q], "after its timeout");
    }

    #[test]
    fn noise_never_grows_the_pending_bytes() {
        let now = Instant::now();
        let mut d = Decoder::new();
        let mut noise = b"\x1b[".to_vec();
        noise.extend(std::iter::repeat_n(b'1', 10_000));
        d.feed(&noise, now);
        assert!(d.pending.len() <= SEQUENCE_MAX + 1);
    }
}
