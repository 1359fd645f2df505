//! The command line run as a child process, as a student, an instructor or CI runs it:
//! output, exit codes, reports, the language, the progress and roster commands.

mod class_report;
mod commands;
mod korean;
mod list_reset;
mod output;
mod replay_size_cap;
mod reports;
mod roster;
mod tutor;
