//! The byte decoder against the sequences real terminals send (xterm, tmux, PuTTY,
//! Windows Terminal, kitty), kept in `tests/fixtures/terminal_keys.txt`: each line's
//! bytes decode to the keys written beside them in the replay syntax.

use std::path::Path;
use std::time::{Duration, Instant};

use gimbal::tui::decode::Decoder;
use gimbal::tui::keysyntax::{self, Input};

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

#[test]
fn the_bytes_of_real_terminals_decode_to_their_keys() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/terminal_keys.txt");
    let fixtures = std::fs::read_to_string(&path).expect("the fixture file");
    let mut checked = 0;
    for (n, line) in fixtures.lines().enumerate() {
        if line.trim().is_empty() || line.starts_with('#') {
            continue;
        }
        let cols: Vec<&str> = line.split(" | ").collect();
        let [terminal, bytes, keys] = cols[..] else {
            panic!("line {}: terminal | bytes | keys: {line}", n + 1);
        };
        let expected: Vec<_> = keysyntax::parse(keys)
            .expect("valid keys")
            .into_iter()
            .map(|(_, input)| match input {
                Input::Event(e) => e,
                other => panic!("line {}: not a key: {other:?}", n + 1),
            })
            .collect();
        let now = Instant::now();
        let mut decoder = Decoder::new();
        let mut got = decoder.feed(&unescape(bytes), now);
        got.extend(decoder.expire(now + Duration::from_secs(1)));
        assert_eq!(got, expected, "line {}: {terminal} {bytes}", n + 1);
        // The same bytes one at a time, as a slow link delivers them.
        let mut decoder = Decoder::new();
        let mut one_by_one = Vec::new();
        for b in unescape(bytes) {
            one_by_one.extend(decoder.feed(&[b], now));
        }
        one_by_one.extend(decoder.expire(now + Duration::from_secs(1)));
        assert_eq!(
            one_by_one,
            expected,
            "line {}, byte by byte: {terminal} {bytes}",
            n + 1
        );
        checked += 1;
    }
    assert!(checked >= 80, "only {checked} fixtures");
}
