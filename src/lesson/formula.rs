//! An expression written in a lesson: its text, where it is in the file, and its parse.

use std::ops::Range;

use serde::{Deserialize, Deserializer};

use crate::expr::{Expr, ExprError, parse};

/// An expression-language string from a lesson file. It is parsed when the lesson loads;
/// a parse error is kept (not raised) so that `gimbal check` can report every one.
#[derive(Debug, Clone, PartialEq)]
pub struct Formula {
    pub text: String,
    /// Byte range of the string (quotes included) in the lesson file.
    pub span: Range<usize>,
    pub parsed: Result<Expr, ExprError>,
}

impl Formula {
    /// A formula not from a file (span empty).
    pub fn new(text: &str) -> Self {
        Formula {
            text: text.to_string(),
            span: 0..0,
            parsed: parse(text),
        }
    }

    /// Byte offset in the file of a byte offset inside the text (past the opening quote).
    pub fn file_offset(&self, inner: usize) -> usize {
        if self.span.is_empty() {
            0
        } else {
            self.span.start + 1 + inner
        }
    }
}

impl<'de> Deserialize<'de> for Formula {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = toml::Spanned::<String>::deserialize(d)?;
        let span = s.span();
        let text = s.into_inner();
        let parsed = parse(&text);
        Ok(Formula { text, span, parsed })
    }
}

impl schemars::JsonSchema for Formula {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "Formula".into()
    }

    fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
        schemars::json_schema!({
            "type": "string",
            "description": "An expression in gimbal's expression language, e.g. \"rot_z(theta) * point(1, 0, 0)\""
        })
    }
}
