//! The class roster, `students.toml` in the data directory: who may sign in, by which
//! public keys. The instructor edits it; enrolment appends to it (a new block at the end,
//! so the instructor's comments and order stay as written). Blocks of one id merge: their
//! keys add up, the first name and instructor mark given count.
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

use russh::keys::PublicKey;
use russh::keys::ssh_key::public::KeyData;
use serde::Deserialize;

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
    id: String,
    #[serde(default)]
    name: Option<String>,
    #[serde(default)]
    keys: Vec<String>,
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
    /// The students, in the order of their first block.
    pub students: Vec<Student>,
    /// What was wrong with some entries (each was left out, or the key was).
    pub problems: Vec<String>,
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
    /// The roster in `text`; an error for text that is not a roster at all. Entries with
    /// a bad id, and keys that do not parse, are left out and named in `problems`.
    pub fn parse(text: &str) -> Result<Roster, String> {
        let file: RosterFile = toml::from_str(text).map_err(|e| e.to_string())?;
        let mut roster = Roster::default();
        for entry in file.student {
            if !valid_id(&entry.id) {
                roster.problems.push(format!(
                    "student id '{}' left out: an id is 1 to {MAX_ID} of a-z, 0-9, '.', '_', '-'",
                    crate::printable::line(&entry.id)
                ));
                continue;
            }
            let mut keys = Vec::new();
            for key in &entry.keys {
                match PublicKey::from_openssh(key.trim()) {
                    Ok(k) => keys.push(k.key_data().clone()),
                    Err(e) => roster
                        .problems
                        .push(format!("student '{}': a key left out ({e})", entry.id)),
                }
            }
            match roster.students.iter_mut().find(|s| s.id == entry.id) {
                Some(s) => {
                    s.keys.extend(keys);
                    s.name = s.name.take().or(entry.name);
                    s.instructor |= entry.instructor;
                }
                None => roster.students.push(Student {
                    id: entry.id,
                    name: entry.name,
                    instructor: entry.instructor,
                    keys,
                }),
            }
        }
        Ok(roster)
    }

    /// The roster at `path` (empty when there is no file).
    pub fn read(path: &Path) -> Result<Roster, String> {
        match crate::files::read_capped(path, MAX_BYTES) {
            Ok(bytes) => {
                let text = String::from_utf8(bytes)
                    .map_err(|_| format!("{}: not UTF-8 text", path.display()))?;
                Roster::parse(&text).map_err(|e| format!("{}: {e}", path.display()))
            }
            Err(e) if e.is_not_found() => Ok(Roster::default()),
            Err(e) => Err(format!("{}: {e}", path.display())),
        }
    }

    /// The student whose keys include `key`.
    pub fn by_key(&self, key: &KeyData) -> Option<&Student> {
        self.students.iter().find(|s| s.keys.contains(key))
    }

    /// The student of `id`.
    pub fn by_id(&self, id: &str) -> Option<&Student> {
        self.students.iter().find(|s| s.id == id)
    }
}

/// The block enrolment appends for `id` signing in with `key` at `when` (RFC 3339).
pub fn enrolment_block(id: &str, key: &PublicKey, when: &str) -> Result<String, String> {
    let line = key.to_openssh().map_err(|e| e.to_string())?;
    let quoted = |s: &str| toml::Value::String(s.to_string()).to_string();
    Ok(format!(
        "\n[[student]]\nid = {}\nkeys = [{}]\nenrolled = {when}\n",
        quoted(id),
        quoted(&line)
    ))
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
    fn keys_find_their_student_and_blocks_of_one_id_merge() {
        let (a, b) = (line(1), line(2));
        let text = format!(
            "[[student]]\nid = \"kim\"\nname = \"Kim\"\nkeys = [\"{a}\"]\n\n\
             [[student]]\nid = \"prof\"\ninstructor = true\n\n\
             [[student]]\nid = \"prof\"\nkeys = [\"{b}\"]\n"
        );
        let r = Roster::parse(&text).unwrap();
        assert!(r.problems.is_empty(), "{:?}", r.problems);
        assert_eq!(r.by_key(key(&a).key_data()).unwrap().id, "kim");
        let prof = r.by_key(key(&b).key_data()).unwrap();
        assert_eq!((prof.id.as_str(), prof.instructor), ("prof", true));
        assert_eq!(r.students.len(), 2);
    }

    #[test]
    fn bad_entries_are_left_out_and_named() {
        let text =
            "[[student]]\nid = \"../x\"\n\n[[student]]\nid = \"lee\"\nkeys = [\"nonsense\"]\n";
        let r = Roster::parse(text).unwrap();
        assert_eq!(r.students.len(), 1);
        assert!(r.students[0].keys.is_empty());
        assert_eq!(r.problems.len(), 2);
        assert!(Roster::parse("[[student]]\nid = \"a\"\nkey = \"typo\"\n").is_err());
    }

    #[test]
    fn an_enrolment_block_reads_back() {
        let a = line(1);
        let block = enrolment_block("kim", &key(&a), "2026-12-15T03:00:00Z").unwrap();
        let r = Roster::parse(&format!("# the class\n{block}")).unwrap();
        assert_eq!(r.by_key(key(&a).key_data()).unwrap().id, "kim");
    }
}
