//! The terminal backends a session draws through, innermost last: the size the adapter
//! gave (`given_size`), gaps filled instead of cursor moves (`gap_fill`), and short
//! escape codes for what ratatui's diff asks (`short_codes`).

pub mod gap_fill;
pub mod given_size;
pub mod short_codes;
