//! What the tutor draws: snapshots of its screens (English and Korean), the wireframe,
//! the explorer, ASCII mode, nothing cut silently, no answer on the screen. Snapshots
//! live in `screens/snapshots/`, named `it__screens__MODULE__NAME.snap`.

mod answer_not_on_screen;
mod ascii;
mod explorer;
mod korean;
mod korean_centrepieces;
mod korean_exercise;
mod korean_notices;
mod no_silent_cut;
mod pages;
mod tutor;
mod wireframe;
mod wireframe_readable;
