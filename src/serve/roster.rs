//! The class roster, `students.toml` in the data directory: who may sign in, by which
//! public keys. The instructor edits it (or `gimbal roster`); enrolment appends to it (a
//! new block at the end, so the instructor's comments and order stay as written).
//!
//! A roster is taken whole or not at all: an id given twice, one key under two ids (or
//! twice), a bad id, a key that does not parse or whose type the server cannot verify,
//! each makes the roster bad, named by `file:line:col` (and both places for a
//! duplicate), never merged silently. Keys the server verifies: ed25519, ECDSA P-256,
//! P-384 and P-521, and RSA (signed with rsa-sha2-256 or rsa-sha2-512).
//!
//! ```toml
//! [[student]]
//! id = "kim"
//! name = "Kim Min-jun"
//! keys = ["ssh-ed25519 AAAAC3Nza... kim@laptop"]
//!
//! [[student]]
//! id = "prof"
//! instructor = true
//! keys = ["ssh-ed25519 AAAAC3Nza... prof@office"]
//! ```

use std::path::Path;

use std::collections::HashMap;

use russh::keys::ssh_key::public::KeyData;
use russh::keys::{Algorithm, PublicKey};
use serde::Deserialize;
use toml::Spanned;

/// The roster's file name in the data directory.
pub const FILE: &str = "students.toml";

/// The largest roster read (a class of thousands with a few keys each fits many times).
const MAX_BYTES: u64 = 4 << 20;

/// The longest student id.
pub const MAX_ID: usize = 32;

/// One block of the file, as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Entry {
    id: Spanned<String>,
    #[serde(default)]
    name: Option<String>,
    #[serde(default)]
    keys: Vec<Spanned<String>>,
    #[serde(default)]
    instructor: bool,
    /// When enrolment bound the key: written by the server for the instructor to read,
    /// and accepted here so that the file stays valid.
    #[serde(default, rename = "enrolled")]
    _enrolled: Option<toml::value::Datetime>,
}

/// The file, as written.
#[derive(Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RosterFile {
    #[serde(default)]
    student: Vec<Entry>,
}

/// Why a roster is bad: the message, and where (line and column, from 1).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Bad {
    /// Line and column of the place.
    pub at: (usize, usize),
    /// What is wrong (it names the other place of a duplicate as `line:col`).
    pub what: String,
}

impl Bad {
    /// `file:line:col: what`.
    pub fn in_file(&self, path: &Path) -> String {
        format!(
            "{}:{}:{}: {}",
            path.display(),
            self.at.0,
            self.at.1,
            self.what
        )
    }
}

/// Line and column (from 1, the column in characters) of byte `offset` of `text`.
pub fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..text.floor_char_boundary(offset.min(text.len()))];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().unwrap_or("").chars().count() + 1;
    (line, col)
}

/// Whether the server verifies signatures of keys of `algorithm`.
pub fn verifiable(algorithm: &Algorithm) -> bool {
    matches!(
        algorithm,
        Algorithm::Ed25519 | Algorithm::Ecdsa { .. } | Algorithm::Rsa { .. }
    )
}

/// A student of the roster.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Student {
    /// The id progress is kept under (`progress/<id>.toml`) and exercises are drawn for.
    pub id: String,
    /// The name the instructor gave, if any.
    pub name: Option<String>,
    /// Marked `instructor = true`.
    pub instructor: bool,
    /// The public keys that sign in as this student.
    pub keys: Vec<KeyData>,
}

/// The roster, read.
#[derive(Debug, Clone, Default)]
pub struct Roster {
    /// The students, in the file's order.
    pub students: Vec<Student>,
}

/// Whether `id` can be a student id: 1 to 32 of lowercase ASCII letters, digits, `.`, `_`
/// and `-`, starting with a letter or digit (so it is a safe file name everywhere).
pub fn valid_id(id: &str) -> bool {
    let mut chars = id.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_lowercase() || c.is_ascii_digit())
        && id.len() <= MAX_ID
        && chars.all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || "._-".contains(c))
}

impl Roster {
    /// The roster in `text`, or why it is bad (the first problem, with its place).
    pub fn parse(text: &str) -> Result<Roster, Bad> {
        let file: RosterFile = toml::from_str(text).map_err(|e| Bad {
            at: line_col(text, e.span().map_or(0, |s| s.start)),
            // The message alone: the error's own text quotes the line, and a roster line
            // holds a classmate's name and key.
            what: e.message().trim().to_string(),
        })?;
        let mut roster = Roster::default();
        // Where each id and each key was first given.
        let mut ids: HashMap<String, (usize, usize)> = HashMap::new();
        let mut keys: HashMap<KeyData, ((usize, usize), String)> = HashMap::new();
        for entry in file.student {
            let at = line_col(text, entry.id.span().start);
            let id = entry.id.into_inner();
            if !valid_id(&id) {
                return Err(Bad {
                    at,
                    what: format!(
                        "student id '{}' is not an id: 1 to {MAX_ID} of a-z, 0-9, '.', '_', '-', starting with a letter or digit",
                        crate::printable::line(&id.chars().take(40).collect::<String>())
                    ),
                });
            }
            if let Some(first) = ids.get(&id) {
                return Err(Bad {
                    at,
                    what: format!(
                        "student id '{id}' is given twice: also at {}:{} (one block per student)",
                        first.0, first.1
                    ),
                });
            }
            ids.insert(id.clone(), at);
            let mut student_keys = Vec::new();
            for key in entry.keys {
                let key_at = line_col(text, key.span().start);
                let parsed = PublicKey::from_openssh(key.get_ref().trim()).map_err(|e| Bad {
                    at: key_at,
                    what: format!("student '{id}': not an OpenSSH public key ({e})"),
                })?;
                if !verifiable(&parsed.algorithm()) {
                    return Err(Bad {
                        at: key_at,
                        what: format!(
                            "student '{id}': a {} key, which this server cannot verify (use ed25519, ECDSA or RSA)",
                            parsed.algorithm()
                        ),
                    });
                }
                let data = parsed.key_data().clone();
                if let Some((first, other)) = keys.get(&data) {
                    return Err(Bad {
                        at: key_at,
                        what: format!(
                            "student '{id}': this key is also student '{other}''s at {}:{} (a key signs in as one student)",
                            first.0, first.1
                        ),
                    });
                }
                keys.insert(data.clone(), (key_at, id.clone()));
                student_keys.push(data);
            }
            roster.students.push(Student {
                id,
                name: entry.name,
                instructor: entry.instructor,
                keys: student_keys,
            });
        }
        Ok(roster)
    }

    /// The roster at `path` (empty when there is no file), or why not as
    /// `file:line:col: what`.
    pub fn read(path: &Path) -> Result<Roster, String> {
        match crate::files::read_capped(path, MAX_BYTES) {
            Ok(bytes) => {
                let text = String::from_utf8(bytes)
                    .map_err(|_| format!("{}: not UTF-8 text", path.display()))?;
                Roster::parse(&text).map_err(|bad| bad.in_file(path))
            }
            Err(e) if e.is_not_found() => Ok(Roster::default()),
            Err(e) => Err(format!("{}: {e}", path.display())),
        }
    }

    /// The student whose keys include `key`.
    pub fn by_key(&self, key: &KeyData) -> Option<&Student> {
        self.students.iter().find(|s| s.keys.contains(key))
    }

    /// The students (instructors left out), id and name, as the class report lists them.
    pub fn class_list(&self) -> Vec<(String, Option<String>)> {
        self.students
            .iter()
            .filter(|s| !s.instructor)
            .map(|s| (s.id.clone(), s.name.clone()))
            .collect()
    }

    /// The student of `id`.
    pub fn by_id(&self, id: &str) -> Option<&Student> {
        self.students.iter().find(|s| s.id == id)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use russh::keys::PrivateKey;
    use russh::keys::ssh_key::private::Ed25519Keypair;

    /// The public key line of the ed25519 key made from `seed`.
    fn line(seed: u8) -> String {
        let private = PrivateKey::from(Ed25519Keypair::from_seed(&[seed; 32]));
        private.public_key().to_openssh().unwrap()
    }

    fn key(line: &str) -> PublicKey {
        PublicKey::from_openssh(line).unwrap()
    }

    #[test]
    fn ids() {
        assert!(valid_id("kim"));
        assert!(valid_id("s2026-01.a_b"));
        assert!(!valid_id(""));
        assert!(!valid_id(".hidden"));
        assert!(!valid_id("Kim"));
        assert!(!valid_id("../etc"));
        assert!(!valid_id("a/b"));
        assert!(!valid_id(&"a".repeat(MAX_ID + 1)));
    }

    #[test]
    fn keys_find_their_student() {
        let (a, b) = (line(1), line(2));
        let text = format!(
            "[[student]]\nid = \"kim\"\nname = \"Kim\"\nkeys = [\"{a}\"]\n\n\
             [[student]]\nid = \"prof\"\ninstructor = true\nkeys = [\"{b}\"]\n"
        );
        let r = Roster::parse(&text).unwrap();
        assert_eq!(r.by_key(key(&a).key_data()).unwrap().id, "kim");
        let prof = r.by_key(key(&b).key_data()).unwrap();
        assert_eq!((prof.id.as_str(), prof.instructor), ("prof", true));
        assert_eq!(r.students.len(), 2);
    }

    #[test]
    fn a_duplicate_id_or_key_is_a_bad_roster_naming_both_places() {
        let (a, b) = (line(1), line(2));
        let twice = format!(
            "[[student]]\nid = \"alice\"\nkeys = [\"{a}\"]\n\n\
             [[student]]\nid = \"alice\"\ninstructor = true\nkeys = [\"{b}\"]\n"
        );
        let bad = Roster::parse(&twice).unwrap_err();
        assert_eq!(bad.at, (6, 6));
        assert!(bad.what.contains("also at 2:6"), "{}", bad.what);
        let shared = format!(
            "[[student]]\nid = \"alice\"\nkeys = [\"{a}\"]\n\n\
             [[student]]\nid = \"bob\"\nkeys = [\"{a}\"]\n"
        );
        let bad = Roster::parse(&shared).unwrap_err();
        assert_eq!(bad.at, (7, 9));
        assert!(bad.what.contains("'alice''s at 3:9"), "{}", bad.what);
        assert_eq!(
            bad.in_file(Path::new("students.toml")),
            format!("students.toml:7:9: {}", bad.what)
        );
    }

    #[test]
    fn bad_entries_make_a_bad_roster_that_never_quotes_its_lines() {
        let bad = Roster::parse("[[student]]\nid = \"../x\"\n").unwrap_err();
        assert_eq!(bad.at, (2, 6));
        let bad = Roster::parse("[[student]]\nid = \"lee\"\nkeys = [\"nonsense\"]\n").unwrap_err();
        assert_eq!(bad.at, (3, 9));
        let broken = "[[student]]\nid = \"lee\"\nname = \"Lee Secret 2026123\n";
        let bad = Roster::parse(broken).unwrap_err();
        assert_eq!(bad.at.0, 3, "{bad:?}");
        assert!(!bad.what.contains("Secret"), "{}", bad.what);
        assert!(Roster::parse("[[student]]\nid = \"a\"\nkey = \"typo\"\n").is_err());
    }

    #[test]
    fn a_key_type_the_server_cannot_verify_is_refused_with_its_line() {
        use russh::keys::ssh_key::public::{Ed25519PublicKey, SkEd25519};
        let sk = SkEd25519::new(Ed25519PublicKey([7; 32]), "ssh:");
        let line = PublicKey::from(KeyData::SkEd25519(sk))
            .to_openssh()
            .unwrap();
        let text = format!("# a security key\n[[student]]\nid = \"kim\"\nkeys = [\"{line}\"]\n");
        let bad = Roster::parse(&text).unwrap_err();
        assert_eq!(bad.at, (4, 9));
        assert!(bad.what.contains("cannot verify"), "{}", bad.what);
    }

    #[test]
    fn lines_and_columns() {
        assert_eq!(line_col("ab\ncd", 0), (1, 1));
        assert_eq!(line_col("ab\ncd", 4), (2, 2));
        assert_eq!(line_col("é\n", 1), (1, 1));
    }
}
