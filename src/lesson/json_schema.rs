//! The JSON Schema of the lesson format, generated from the schema types, so editors can
//! complete and validate lesson keys (with a TOML language server such as taplo).
//! The repository keeps a copy in `lesson.schema.json`; a test keeps it current.

use super::schema::Lesson;

/// The schema as pretty-printed JSON.
pub fn lesson_schema() -> String {
    let schema = schemars::schema_for!(Lesson);
    serde_json::to_string_pretty(&schema).unwrap_or_else(|_| "{}".into()) + "\n"
}
