//! The dashboard's keys and what they do: it changes nothing but what it shows (the
//! selected student, their attempts or the list), and whether it ends.

use crossterm::event::{Event, KeyCode, KeyEventKind, KeyModifiers};

use super::Desk;

impl Desk {
    /// What a key does: ↑↓ (`k` `j`) select, Enter shows or hides the attempts, Esc goes
    /// back to the list, `q` and Ctrl-C leave, Ctrl-L redraws.
    pub(super) fn event(&mut self, event: Event) {
        let Event::Key(key) = event else { return };
        if key.kind == KeyEventKind::Release {
            return;
        }
        let ctrl = key.modifiers.contains(KeyModifiers::CONTROL);
        match key.code {
            KeyCode::Char('c') if ctrl => self.quit = true,
            KeyCode::Char('l') if ctrl => self.clear = true,
            KeyCode::Char('q') => self.quit = true,
            KeyCode::Up | KeyCode::Char('k') if !self.detail => self.step(-1),
            KeyCode::Down | KeyCode::Char('j') if !self.detail => self.step(1),
            KeyCode::Enter if !self.board.rows.is_empty() => self.detail = !self.detail,
            KeyCode::Esc => self.detail = false,
            _ => {}
        }
    }

    /// Moves the selection by `by` rows (within the list).
    fn step(&mut self, by: isize) {
        let last = self.board.rows.len().saturating_sub(1);
        let i = self.selected().saturating_add_signed(by).min(last);
        self.chosen = self.board.rows.get(i).map(|r| r.seat);
    }
}
