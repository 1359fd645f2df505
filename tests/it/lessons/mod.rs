//! The lessons: `gimbal check` on broken ones, the shipped ones solved, checked and read
//! (curriculum, Korean texts, glossary, particles, each student's data, shortcuts), and
//! lesson files that are hostile or too big.

mod check;
mod curriculum;
mod exercise_data;
mod glossary;
mod hostile_files;
mod korean;
mod memory;
mod particles;
mod prompt_extremes;
mod replays;
mod shortcuts;
