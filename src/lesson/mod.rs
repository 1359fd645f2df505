//! Lessons as TOML data: the schema, loading (embedded or from disk), validation
//! (`gimbal check`) and the lessons' scripted tests (`gimbal test`); and the lesson
//! runtime every front end shares: the loaded lessons (`course`), what a step shows at
//! the current parameter values (`live`) and the wireframe models (`model`).

pub mod answer_shown;
pub mod context;
pub mod course;
pub mod diagnostic;
pub mod exercise;
pub mod formula;
pub mod given;
pub mod invariants;
pub mod json_schema;
pub mod live;
pub mod load;
pub mod locate;
pub mod model;
pub mod open_rule;
pub mod prose_formulas;
pub mod report;
pub mod runner;
pub mod schema;
pub mod shortcuts;
pub mod skeleton;
pub mod source;
pub mod suite;
pub mod text;
pub mod validate;

pub use diagnostic::Diagnostic;
pub use load::{Loaded, Source};
pub use schema::Lesson;
