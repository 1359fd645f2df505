//! The byte decoder against the sequences real terminals send (xterm, tmux, PuTTY,
//! Windows Terminal, kitty), kept in `tests/fixtures/terminal_keys.txt`: each line's
//! bytes decode to the keys written beside them in the replay syntax — whole, byte by
//! byte, and (a property) any run of them cut at any points; and any bytes at all leave
//! nothing waiting once their timeouts are over, with no paste above its cap.

use std::path::Path;
use std::time::{Duration, Instant};

use crossterm::event::Event;
use gimbal::session::decode::{Decoder, PASTE_MAX};
use gimbal::session::keysyntax::{self, Input};
use proptest::prelude::*;

/// The bytes of a fixture's escaped notation: `\e`, `\r`, `\t`, `\\`, `\xNN`.
fn unescape(s: &str) -> Vec<u8> {
    let mut out = Vec::new();
    let mut chars = s.chars();
    while let Some(c) = chars.next() {
        if c != '\\' {
            let mut b = [0; 4];
            out.extend_from_slice(c.encode_utf8(&mut b).as_bytes());
            continue;
        }
        match chars.next() {
            Some('e') => out.push(0x1b),
            Some('r') => out.push(b'\r'),
            Some('t') => out.push(b'\t'),
            Some('\\') => out.push(b'\\'),
            Some('x') => {
                let hex: String = chars.by_ref().take(2).collect();
                out.push(u8::from_str_radix(&hex, 16).expect("two hex digits after \\x"));
            }
            other => panic!("unknown escape \\{other:?} in {s}"),
        }
    }
    out
}

/// One fixture: where it is, the terminal, its bytes, the keys they are.
struct Fixture {
    line: usize,
    terminal: String,
    bytes: Vec<u8>,
    keys: Vec<Event>,
}

fn fixtures() -> Vec<Fixture> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/terminal_keys.txt");
    let text = std::fs::read_to_string(&path).expect("the fixture file");
    let mut out = Vec::new();
    for (n, line) in text.lines().enumerate() {
        if line.trim().is_empty() || line.starts_with('#') {
            continue;
        }
        let cols: Vec<&str> = line.split(" | ").collect();
        let [terminal, bytes, keys] = cols[..] else {
            panic!("line {}: terminal | bytes | keys: {line}", n + 1);
        };
        let keys = keysyntax::parse(keys)
            .expect("valid keys")
            .into_iter()
            .map(|(_, input)| match input {
                Input::Event(e) => e,
                other => panic!("line {}: not a key: {other:?}", n + 1),
            })
            .collect();
        out.push(Fixture {
            line: n + 1,
            terminal: terminal.to_string(),
            bytes: unescape(bytes),
            keys,
        });
    }
    out
}

/// Everything `chunks` decode to, each fed at the same instant, then the timeouts run out.
fn decode(chunks: &[&[u8]]) -> Vec<Event> {
    let now = Instant::now();
    let mut decoder = Decoder::new();
    let mut out = Vec::new();
    for c in chunks {
        out.extend(decoder.feed(c, now));
    }
    out.extend(decoder.expire(now + Duration::from_secs(3)));
    assert_eq!(decoder.deadline(), None, "nothing waits after its timeouts");
    out
}

#[test]
fn the_bytes_of_real_terminals_decode_to_their_keys() {
    let all = fixtures();
    for f in &all {
        let at = format!("line {}: {} {:?}", f.line, f.terminal, f.bytes);
        assert_eq!(decode(&[&f.bytes]), f.keys, "{at}");
        // One byte at a time, as a slow link may deliver them.
        let bytes: Vec<&[u8]> = f.bytes.chunks(1).collect();
        assert_eq!(decode(&bytes), f.keys, "{at}, byte by byte");
    }
    assert!(all.len() >= 80, "only {} fixtures", all.len());
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 500, failure_persistence: None, ..ProptestConfig::default() })]

    /// Keys one after another decode as each does alone, wherever the reads cut them (a
    /// lone ESC is left out: followed by a key, it is Alt).
    #[test]
    fn runs_of_keys_cut_anywhere_decode_to_the_same_keys(
        picks in prop::collection::vec(any::<prop::sample::Index>(), 1..12),
        cuts in prop::collection::vec(any::<prop::sample::Index>(), 0..8),
    ) {
        let all: Vec<Fixture> = fixtures().into_iter().filter(|f| f.bytes != b"\x1b").collect();
        let chosen: Vec<&Fixture> = picks.iter().map(|i| i.get(&all)).collect();
        let bytes: Vec<u8> = chosen.iter().flat_map(|f| f.bytes.clone()).collect();
        let expected: Vec<Event> = chosen.iter().flat_map(|f| f.keys.clone()).collect();
        let mut at: Vec<usize> = cuts.iter().map(|i| i.index(bytes.len() + 1)).collect();
        at.extend([0, bytes.len()]);
        at.sort_unstable();
        let chunks: Vec<&[u8]> = at.windows(2).map(|w| &bytes[w[0]..w[1]]).collect();
        prop_assert_eq!(decode(&chunks), expected);
    }

    /// Any bytes, in any reads: no panic, nothing left waiting, no paste above its cap.
    #[test]
    fn any_bytes_leave_nothing_waiting(
        chunks in prop::collection::vec(
            prop::collection::vec(
                prop_oneof![Just(0x1bu8), Just(b'['), Just(b'~'), Just(b'2'), Just(b'0'), any::<u8>()],
                0..300,
            ),
            0..8,
        ),
    ) {
        let chunks: Vec<&[u8]> = chunks.iter().map(Vec::as_slice).collect();
        for e in decode(&chunks) {
            if let Event::Paste(text) = e {
                // Each byte kept is at most one U+FFFD (3 bytes) when it is no UTF-8.
                prop_assert!(text.len() <= PASTE_MAX * 3, "{} bytes", text.len());
            }
        }
    }
}
