//! The roster file edited in place (`gimbal roster add-key` and `remove-key`, and
//! enrolment): the instructor's comments, order and layout stay as written, and an edit
//! whose result would not be a good roster is refused (see `roster`).

use russh::keys::PublicKey;
use toml_edit::{Array, ArrayOfTables, DocumentMut, Item, Table, value};

use super::roster::{Roster, valid_id};

/// The roster's `[[student]]` blocks, made when there are none.
fn students(doc: &mut DocumentMut) -> Result<&mut ArrayOfTables, String> {
    if !doc.contains_key("student") {
        doc["student"] = Item::ArrayOfTables(ArrayOfTables::new());
    }
    doc["student"]
        .as_array_of_tables_mut()
        .ok_or_else(|| "'student' is not a list of [[student]] blocks".to_string())
}

/// The text parsed for editing.
fn document(text: &str) -> Result<DocumentMut, String> {
    // Only a good roster is edited (its problems are named with their place).
    Roster::parse(text).map_err(|bad| format!("{}:{}: {}", bad.at.0, bad.at.1, bad.what))?;
    text.parse::<DocumentMut>()
        .map_err(|e| e.message().to_string())
}

/// The edited text, when it is a good roster.
fn checked(doc: &DocumentMut) -> Result<String, String> {
    let text = doc.to_string();
    Roster::parse(&text).map_err(|bad| bad.what)?;
    Ok(text)
}

/// `text` with the key `line` added to student `id` (a new block at the end when
/// `create` and there is none; else refused), `name` written when the block has none,
/// and `enrolled` (an RFC 3339 time) stamped.
pub fn add_key(
    text: &str,
    id: &str,
    line: &str,
    name: Option<&str>,
    enrolled: Option<&str>,
    create: bool,
) -> Result<String, String> {
    if !valid_id(id) {
        return Err(format!(
            "'{}' is not a student id",
            crate::printable::line(id)
        ));
    }
    let key = PublicKey::from_openssh(line.trim())
        .map_err(|e| format!("not an OpenSSH public key ({e})"))?;
    // The key's own line, without what a .pub file may have around it.
    let line = key.to_openssh().map_err(|e| e.to_string())?;
    let mut doc = document(text)?;
    let blocks = students(&mut doc)?;
    let at = blocks
        .iter()
        .position(|t| t.get("id").and_then(Item::as_str) == Some(id));
    let block = match at {
        Some(i) => blocks.get_mut(i).ok_or("no such block")?,
        None if create => {
            let mut t = Table::new();
            t["id"] = value(id);
            blocks.push(t);
            let last = blocks.len() - 1;
            blocks.get_mut(last).ok_or("no such block")?
        }
        None => return Err(format!("no student '{id}' on the roster")),
    };
    if let (Some(name), false) = (name, block.contains_key("name")) {
        block["name"] = value(name);
    }
    if !block.contains_key("keys") {
        block["keys"] = value(Array::new());
    }
    let keys = block["keys"]
        .as_array_mut()
        .ok_or_else(|| format!("student '{id}': keys is not a list"))?;
    keys.push(line.as_str());
    if let Some(when) = enrolled
        && let Ok(when) = when.parse::<toml_edit::Datetime>()
    {
        block["enrolled"] = value(when);
    }
    checked(&doc)
}

/// `text` without the key `line`; and whose key it was.
pub fn remove_key(text: &str, line: &str) -> Result<(String, String), String> {
    let key = PublicKey::from_openssh(line.trim())
        .map_err(|e| format!("not an OpenSSH public key ({e})"))?;
    let mut doc = document(text)?;
    let mut found = None;
    for block in students(&mut doc)?.iter_mut() {
        let id = block
            .get("id")
            .and_then(Item::as_str)
            .unwrap_or_default()
            .to_string();
        let Some(keys) = block.get_mut("keys").and_then(Item::as_array_mut) else {
            continue;
        };
        let before = keys.len();
        keys.retain(|v| {
            v.as_str()
                .and_then(|s| PublicKey::from_openssh(s.trim()).ok())
                .is_none_or(|k| k.key_data() != key.key_data())
        });
        if keys.len() != before {
            found = Some(id);
            break;
        }
    }
    match found {
        Some(id) => Ok((checked(&doc)?, id)),
        None => Err("that key is not on the roster".into()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use russh::keys::PrivateKey;
    use russh::keys::ssh_key::private::Ed25519Keypair;

    fn line(seed: u8) -> String {
        let private = PrivateKey::from(Ed25519Keypair::from_seed(&[seed; 32]));
        private.public_key().to_openssh().unwrap()
    }

    const ROSTER: &str = "# the class of 2026\n[[student]]\nid = \"kim\" # 김민수\nname = \"Kim\"\n\n[[student]]\nid = \"lee\"\n";

    #[test]
    fn a_key_is_added_keeping_the_comments_and_refused_when_it_would_make_a_bad_roster() {
        let added = add_key(
            ROSTER,
            "lee",
            &format!("{} lee@laptop", line(1)),
            Some("Lee"),
            None,
            false,
        )
        .unwrap();
        assert!(added.starts_with("# the class of 2026\n"), "{added}");
        assert!(added.contains("id = \"kim\" # 김민수"), "{added}");
        let r = Roster::parse(&added).unwrap();
        let lee = r.by_id("lee").unwrap();
        assert_eq!((lee.keys.len(), lee.name.as_deref()), (1, Some("Lee")));
        // The same key again, to anyone: refused.
        let again = add_key(&added, "kim", &line(1), None, None, false).unwrap_err();
        assert!(
            again.contains("'kim'") && again.contains("'lee'"),
            "{again}"
        );
        assert!(add_key(ROSTER, "park", &line(2), None, None, false).is_err());
        let park = add_key(
            ROSTER,
            "park",
            &line(2),
            None,
            Some("2026-12-25T03:00:00Z"),
            true,
        )
        .unwrap();
        assert!(park.contains("enrolled = 2026-12-25T03:00:00Z"), "{park}");
        assert!(add_key(ROSTER, "Bad Id", &line(2), None, None, true).is_err());
        assert!(add_key(ROSTER, "lee", "ssh-ed25519 nonsense", None, None, false).is_err());
        assert!(
            add_key(
                "[[student]]\nid = \"x\"\nid = \"y\"\n",
                "x",
                &line(2),
                None,
                None,
                false
            )
            .is_err()
        );
    }

    #[test]
    fn a_key_is_removed_from_whoever_has_it() {
        let added = add_key(ROSTER, "lee", &line(1), None, None, false).unwrap();
        let (removed, id) = remove_key(&added, &line(1)).unwrap();
        assert_eq!(id, "lee");
        assert!(
            Roster::parse(&removed)
                .unwrap()
                .by_id("lee")
                .unwrap()
                .keys
                .is_empty()
        );
        assert!(removed.starts_with("# the class of 2026\n"));
        assert!(remove_key(ROSTER, &line(3)).is_err());
    }
}
