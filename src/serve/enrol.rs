//! Enrolment, inside SSH authentication: the class code, where it is kept, and how a
//! typed one is compared. The door itself is in `handler` (a key the roster does not know
//! is made to prove itself, then refused, so that the client tries its next keys; with
//! no known key the client falls back to keyboard-interactive, which asks the class code,
//! the student id and the name).
//!
//! The code is made by the server: four words of [`WORDS`] (8 bits each) and four digits
//! (13.3 bits), 45 bits in all, e.g. `owl-river-lamp-fig-7421`. It is kept in a file
//! (`--enrol-file FILE`, 0600, re-read at every use, so that deleting the file closes
//! enrolment without a restart) or given by `GIMBAL_ENROL_CODE`; never on the command
//! line, where every user of the host reads it in `ps`.

use std::path::PathBuf;

/// Where the class code comes from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum CodeSource {
    /// A file, read at every use (enrolment is closed while it is missing or empty).
    File(PathBuf),
    /// A fixed code (from `GIMBAL_ENROL_CODE`).
    Fixed(String),
}

/// The shortest code the server takes from an instructor (the server's own are longer).
pub const MIN_CODE: usize = 10;

/// The largest code file read.
const MAX_FILE: u64 = 4096;

impl CodeSource {
    /// The class code now, or `None` while enrolment is closed. Blocking (a file read).
    pub fn code(&self) -> Option<String> {
        match self {
            CodeSource::Fixed(code) => Some(code.clone()),
            CodeSource::File(path) => {
                let bytes = crate::files::read_capped(path, MAX_FILE).ok()?;
                let text = String::from_utf8(bytes).ok()?;
                let code = normalize(text.lines().next().unwrap_or(""));
                (!code.is_empty()).then_some(code)
            }
        }
    }

    /// Makes the file's code when the file is missing (0600): true when it was made now.
    /// A code that is there already must be [`MIN_CODE`] characters at least.
    pub fn prepare(&self) -> Result<bool, String> {
        let path = match self {
            CodeSource::Fixed(code) if normalize(code).len() < MIN_CODE => {
                return Err(format!(
                    "GIMBAL_ENROL_CODE is shorter than {MIN_CODE} characters: a class code must not be guessable"
                ));
            }
            CodeSource::Fixed(_) => return Ok(false),
            CodeSource::File(path) => path,
        };
        match crate::files::read_capped(path, MAX_FILE) {
            Ok(_) => match self.code() {
                Some(code) if code.len() >= MIN_CODE => Ok(false),
                _ => Err(format!(
                    "{}: the class code in it is shorter than {MIN_CODE} characters (delete the file and the server makes one)",
                    path.display()
                )),
            },
            Err(e) if e.is_not_found() => {
                let code = new_code()?;
                crate::progress::replace_file(path, format!("{code}\n").as_bytes())
                    .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
                Ok(true)
            }
            Err(e) => Err(format!("{}: {e}", path.display())),
        }
    }
}

/// A code as compared: trimmed, lowercase (a student may type `Owl-River`).
fn normalize(code: &str) -> String {
    code.trim().to_ascii_lowercase()
}

/// Whether `typed` is the class code `code` (compared in time independent of where they
/// differ, so the time taken does not tell how much of a guess was right).
pub fn code_matches(typed: &str, code: &str) -> bool {
    let (typed, code) = (normalize(typed), normalize(code));
    let (a, b) = (typed.as_bytes(), code.as_bytes());
    let mut diff = a.len() ^ b.len();
    for (i, x) in a.iter().enumerate() {
        diff |= usize::from(x ^ b.get(i).copied().unwrap_or(0));
    }
    diff == 0 && !b.is_empty()
}

/// A random number from the system.
fn random_u64() -> Result<u64, String> {
    let mut b = [0u8; 8];
    let mut filled = 0;
    while filled < b.len() {
        filled += rustix::rand::getrandom(&mut b[filled..], rustix::rand::GetRandomFlags::empty())
            .map_err(|e| format!("no random bytes for a class code: {e}"))?;
    }
    Ok(u64::from_le_bytes(b))
}

/// A new class code from the system's random bytes.
pub fn new_code() -> Result<String, String> {
    let draws = (0..5)
        .map(|_| random_u64())
        .collect::<Result<Vec<_>, _>>()?;
    let mut draws = draws.into_iter();
    Ok(make_code(&mut || draws.next().unwrap_or(0)))
}

/// A class code from `draw`: four words and a four-digit number, `-` between them.
pub fn make_code(draw: &mut impl FnMut() -> u64) -> String {
    let mut parts: Vec<String> = (0..4)
        .map(|_| WORDS[(draw() % WORDS.len() as u64) as usize].to_string())
        .collect();
    parts.push(format!("{:04}", draw() % 10_000));
    parts.join("-")
}

/// How [`make_code`] draws its words: 256 short English words, easy to type.
const WORDS: [&str; 256] = [
    "owl", "river", "lamp", "fig", "oak", "pine", "rose", "moss", "fern", "reed", "lake", "pond",
    "sea", "bay", "cove", "reef", "sand", "dune", "hill", "peak", "cliff", "rock", "stone", "clay",
    "iron", "gold", "tin", "jade", "ruby", "opal", "pearl", "salt", "corn", "rice", "bean", "pea",
    "plum", "pear", "lime", "kiwi", "date", "nut", "seed", "leaf", "root", "bark", "twig", "bud",
    "stem", "vine", "ivy", "sage", "mint", "dill", "basil", "thyme", "kale", "leek", "yam", "cat",
    "dog", "fox", "wolf", "bear", "deer", "elk", "moose", "hare", "mole", "frog", "toad", "newt",
    "crab", "clam", "squid", "seal", "whale", "shark", "trout", "carp", "eel", "bee", "ant",
    "moth", "wasp", "gnat", "crow", "dove", "hawk", "kite", "lark", "swan", "duck", "goose", "hen",
    "robin", "wren", "finch", "heron", "crane", "stork", "yak", "goat", "ram", "lamb", "mule",
    "pony", "colt", "calf", "sun", "moon", "star", "sky", "cloud", "rain", "snow", "hail", "mist",
    "fog", "wind", "storm", "dawn", "dusk", "noon", "day", "week", "year", "june", "july", "march",
    "red", "blue", "green", "pink", "gray", "black", "white", "tan", "teal", "navy", "cup", "mug",
    "jar", "pot", "pan", "bowl", "dish", "fork", "spoon", "knife", "plate", "tray", "box", "bag",
    "cap", "hat", "coat", "shoe", "boot", "sock", "belt", "ring", "bell", "drum", "harp", "horn",
    "flute", "lute", "piano", "book", "page", "pen", "ink", "map", "key", "lock", "door", "gate",
    "wall", "roof", "tile", "brick", "beam", "pole", "rope", "knot", "net", "ship", "boat", "raft",
    "oar", "sail", "mast", "dock", "port", "road", "path", "lane", "yard", "farm", "barn", "mill",
    "well", "chair", "desk", "bed", "sofa", "rug", "clock", "fan", "vase", "rake", "hoe", "axe",
    "saw", "drill", "nail", "bolt", "gear", "cog", "wheel", "cart", "sled", "ski", "apple",
    "mango", "lemon", "olive", "onion", "melon", "berry", "cocoa", "honey", "bread", "cake", "pie",
    "jam", "tea", "soup", "stew", "north", "south", "east", "west", "left", "right", "deep",
    "wide", "flat", "calm", "cool", "warm", "cold", "hot", "dry", "wet",
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_compare_whole_trimmed_and_without_case() {
        assert!(code_matches(
            "owl-river-lamp-fig-7421",
            "owl-river-lamp-fig-7421"
        ));
        assert!(code_matches(
            " Owl-River-lamp-fig-7421 ",
            "owl-river-lamp-fig-7421"
        ));
        assert!(!code_matches(
            "owl-river-lamp-fig-742",
            "owl-river-lamp-fig-7421"
        ));
        assert!(!code_matches(
            "owl-river-lamp-fig-74211",
            "owl-river-lamp-fig-7421"
        ));
        assert!(!code_matches("", "owl-river-lamp-fig-7421"));
        assert!(!code_matches("", ""));
    }

    #[test]
    fn a_made_code_has_45_bits_in_typeable_words() {
        let mut words = WORDS.to_vec();
        words.sort_unstable();
        words.dedup();
        assert_eq!(words.len(), 256, "the words are distinct");
        assert!(
            WORDS
                .iter()
                .all(|w| w.len() >= 3 && w.bytes().all(|b| b.is_ascii_lowercase()))
        );
        // 4 words of 8 bits and 10 000 numbers: 32 + 13.3 bits.
        assert!(4.0 * 8.0 + 10_000f64.log2() >= 40.0);
        let mut n = 0u64;
        let code = make_code(&mut || {
            n += 1;
            n
        });
        assert_eq!(
            code,
            format!("{}-{}-{}-{}-0005", WORDS[1], WORDS[2], WORDS[3], WORDS[4])
        );
        assert_ne!(new_code().unwrap(), new_code().unwrap());
    }

    #[test]
    fn the_file_is_made_read_again_and_deleting_it_closes_enrolment() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("code");
        let source = CodeSource::File(path.clone());
        assert_eq!(source.code(), None);
        assert_eq!(source.prepare(), Ok(true));
        let code = source.code().unwrap();
        assert_eq!(code.split('-').count(), 5, "{code}");
        assert_eq!(source.prepare(), Ok(false), "kept");
        std::fs::write(&path, "Another-Code-2026\n").unwrap();
        assert_eq!(source.code().as_deref(), Some("another-code-2026"));
        std::fs::write(&path, "short\n").unwrap();
        assert!(source.prepare().is_err());
        std::fs::remove_file(&path).unwrap();
        assert_eq!(source.code(), None);
        assert!(CodeSource::Fixed("owl-42".into()).prepare().is_err());
    }
}
