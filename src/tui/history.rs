//! The history of submitted lines, walked with ↑ and ↓ as in a shell.

/// Entries kept at most.
const LIMIT: usize = 200;

/// Lines submitted this session, oldest first, and where ↑/↓ stand.
#[derive(Debug, Clone, Default)]
pub struct History {
    entries: Vec<String>,
    /// Index of the entry shown, `None` when editing a new line.
    pos: Option<usize>,
    /// The new line typed before walking into the history.
    draft: String,
}

impl History {
    /// Remembers a submitted line (not an empty one, not the same as the last one).
    pub fn push(&mut self, line: &str) {
        self.pos = None;
        let line = line.trim();
        if line.is_empty() || self.entries.last().is_some_and(|l| l == line) {
            return;
        }
        if self.entries.len() == LIMIT {
            self.entries.remove(0);
        }
        self.entries.push(line.to_string());
    }

    /// The entry before the one shown (`current` is the line being edited).
    pub fn older(&mut self, current: &str) -> Option<&str> {
        let pos = match self.pos {
            None if self.entries.is_empty() => return None,
            None => {
                self.draft = current.to_string();
                self.entries.len() - 1
            }
            Some(p) => p.saturating_sub(1),
        };
        self.pos = Some(pos);
        self.entries.get(pos).map(String::as_str)
    }

    /// The entry after the one shown, or the draft past the newest.
    pub fn newer(&mut self) -> Option<&str> {
        let p = self.pos?;
        if p + 1 < self.entries.len() {
            self.pos = Some(p + 1);
            self.entries.get(p + 1).map(String::as_str)
        } else {
            self.pos = None;
            Some(&self.draft)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn walks_back_and_forth_and_restores_the_draft() {
        let mut h = History::default();
        assert_eq!(h.older("x"), None);
        h.push("a");
        h.push("b");
        h.push("b");
        h.push("  ");
        assert_eq!(h.older("draft"), Some("b"));
        assert_eq!(h.older("ignored"), Some("a"));
        assert_eq!(h.older("ignored"), Some("a"));
        assert_eq!(h.newer(), Some("b"));
        assert_eq!(h.newer(), Some("draft"));
        assert_eq!(h.newer(), None);
    }
}
