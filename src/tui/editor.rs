//! A one-line text editor: cursor movement, word and line deletion, paste. The editing
//! itself is `tui-input`'s; this adds the operations as data and a length limit.

use tui_input::{Input, InputRequest};

use crate::expr::lexer::MAX_INPUT_BYTES;

/// One editing operation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EditOp {
    /// Type a character at the cursor.
    Insert(char),
    /// One character left.
    Left,
    /// One character right.
    Right,
    /// One word left.
    WordLeft,
    /// One word right.
    WordRight,
    /// To the start of the line.
    Home,
    /// To the end of the line.
    End,
    /// Delete the character before the cursor.
    Backspace,
    /// Delete the character under the cursor.
    Delete,
    /// Delete the word before the cursor.
    DeleteWord,
    /// Delete from the start of the line to the cursor.
    DeleteToStart,
    /// Delete from the cursor to the end of the line.
    DeleteToEnd,
}

/// The text being typed and its cursor.
#[derive(Debug, Clone, Default)]
pub struct Editor {
    input: Input,
}

impl Editor {
    /// An empty editor.
    pub fn new() -> Self {
        Editor::default()
    }

    /// The text.
    pub fn value(&self) -> &str {
        self.input.value()
    }

    /// Replaces the text; the cursor goes to its end.
    pub fn set(&mut self, text: &str) {
        self.input = Input::new(clip(text).to_string());
    }

    /// Empties the editor.
    pub fn clear(&mut self) {
        self.input.reset();
    }

    /// Applies one operation; typing stops at the expression language's input limit.
    pub fn apply(&mut self, op: EditOp) {
        let request = match op {
            EditOp::Insert(c) => {
                if c.is_control() || self.value().len() + c.len_utf8() > MAX_INPUT_BYTES {
                    return;
                }
                InputRequest::InsertChar(c)
            }
            EditOp::Left => InputRequest::GoToPrevChar,
            EditOp::Right => InputRequest::GoToNextChar,
            EditOp::WordLeft => InputRequest::GoToPrevWord,
            EditOp::WordRight => InputRequest::GoToNextWord,
            EditOp::Home => InputRequest::GoToStart,
            EditOp::End => InputRequest::GoToEnd,
            EditOp::Backspace => InputRequest::DeletePrevChar,
            EditOp::Delete => InputRequest::DeleteNextChar,
            EditOp::DeleteWord => InputRequest::DeletePrevWord,
            EditOp::DeleteToStart => InputRequest::DeleteFromStart,
            EditOp::DeleteToEnd => InputRequest::DeleteTillEnd,
        };
        self.input.handle(request);
    }

    /// Inserts pasted text at the cursor; line breaks and tabs become spaces.
    pub fn paste(&mut self, text: &str) {
        for c in text.chars() {
            let c = if c.is_whitespace() { ' ' } else { c };
            self.apply(EditOp::Insert(c));
        }
    }

    /// The part of the text that shows in `width` cells with the cursor in view, and the
    /// cursor's column in it.
    pub fn window(&self, width: usize) -> (String, usize) {
        let width = width.max(1);
        let skip = self.input.visual_scroll(width);
        let mut out = String::new();
        let (mut at, mut used) = (0, 0);
        for c in self.value().chars() {
            let w = unicode_width::UnicodeWidthChar::width(c).unwrap_or(0);
            if at >= skip {
                if used + w > width {
                    break;
                }
                out.push(c);
                used += w;
            }
            at += w;
        }
        (
            out,
            self.input.visual_cursor().saturating_sub(skip).min(width),
        )
    }
}

/// `text` cut to the input limit at a character boundary.
fn clip(text: &str) -> &str {
    let mut end = text.len().min(MAX_INPUT_BYTES);
    while !text.is_char_boundary(end) {
        end -= 1;
    }
    &text[..end]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn typing_moving_and_deleting() {
        let mut e = Editor::new();
        for c in "cos(θ)".chars() {
            e.apply(EditOp::Insert(c));
        }
        e.apply(EditOp::Left);
        e.apply(EditOp::Backspace);
        assert_eq!(e.value(), "cos()");
        e.apply(EditOp::Home);
        e.apply(EditOp::Insert('-'));
        assert_eq!(e.value(), "-cos()");
        e.apply(EditOp::End);
        e.apply(EditOp::DeleteWord);
        e.apply(EditOp::DeleteToStart);
        assert_eq!(e.value(), "");
        e.paste("[[1,\n2]]\t");
        assert_eq!(e.value(), "[[1, 2]] ");
        e.apply(EditOp::Insert('\u{7}'));
        assert_eq!(e.value(), "[[1, 2]] ");
    }

    #[test]
    fn the_window_follows_the_cursor() {
        let mut e = Editor::new();
        e.set("abcdefghij");
        assert_eq!(e.window(4), ("ghij".to_string(), 4));
        e.apply(EditOp::Home);
        assert_eq!(e.window(4), ("abcd".to_string(), 0));
        assert_eq!(Editor::new().window(0), (String::new(), 0));
    }

    #[test]
    fn input_is_capped_at_the_language_limit() {
        let mut e = Editor::new();
        e.paste(&"θ".repeat(MAX_INPUT_BYTES));
        assert!(e.value().len() <= MAX_INPUT_BYTES);
        e.set(&"é".repeat(MAX_INPUT_BYTES));
        assert!(e.value().len() <= MAX_INPUT_BYTES);
    }
}
