//! What the student can ask for. Keys become actions (see `keys`), and `update`
//! applies an action to the app state; nothing else changes it.

use super::editor::EditOp;

/// One thing to do, independent of the key that asked for it.
#[derive(Debug, Clone, PartialEq)]
pub enum Action {
    /// Save and leave the tutor.
    Quit,
    /// Clear the terminal and draw the whole screen again (after line noise or another
    /// program wrote over it).
    Redraw,
    /// Close the overlay, leave the answer, or go back to the lesson map.
    Back,
    /// Show the keys of the current context.
    Help,
    /// Open the calculator on the expression language.
    Scratchpad,
    /// In the map: show the lessons in the other language (English, Korean).
    SwitchLanguage,
    /// Move the selection in a list (lessons, steps) or scroll the help, by rows.
    Select(i32),
    /// In the map: from the lesson list into its steps (`true`) or back (`false`).
    StepList(bool),
    /// In the map: open the selected lesson (where it was left) or the selected step.
    Open,
    /// In the map: open the lesson the student was in last.
    Continue,
    /// From anywhere: open lesson `lesson` (an index into the courses) at `step`, or where
    /// it was left. Replay scripts ask for it by id (`<open LESSON/STEP>`).
    OpenAt { lesson: usize, step: Option<usize> },
    /// In the map: ask to reset the selected lesson's progress.
    AskReset,
    /// Answer the reset question.
    ConfirmReset(bool),
    /// The next step (`1`) or the previous one (`-1`).
    Step(i32),
    /// Choose the previous (`-1`) or next (`1`) parameter.
    SelectParam(i32),
    /// Turn the chosen parameter down (`-1`) or up (`1`), by its step or its fine step.
    Turn {
        /// `-1` or `1`.
        dir: i32,
        /// The fine step instead of the step.
        fine: bool,
    },
    /// Orbit the wireframe camera by steps of yaw and pitch.
    Orbit {
        /// Steps about the vertical axis, `-1`, `0` or `1`.
        yaw: i32,
        /// Steps up or down, `-1`, `0` or `1`.
        pitch: i32,
    },
    /// Move the camera closer (`true`) or away.
    Zoom(bool),
    /// The camera's starting view.
    ResetCamera,
    /// Switch the value panel between numbers and the lesson's symbolic forms.
    ToggleSymbolic,
    /// Next (`true`) or previous panel of the lesson view to take the keys.
    Focus(bool),
    /// Start typing the answer to the step's exercise.
    Answer,
    /// Show the next hint of the exercise.
    Hint,
    /// A fresh variant of the exercise's data, to practise again (once it is solved).
    NewVariant,
    /// Show the solution (allowed after the lesson's number of wrong attempts).
    Reveal,
    /// Scroll the value panel by entries.
    ScrollValues(i32),
    /// Scroll the prose by pages.
    ScrollProse(i32),
    /// Show the step's text alone (its picture alone where the screen is too narrow for
    /// both side by side), or go back.
    SwapPage,
    /// Edit the text being typed.
    Edit(EditOp),
    /// Insert pasted text.
    Paste(String),
    /// An older (`-1`) or newer (`1`) line from the history.
    History(i32),
    /// Move between the cells of a matrix answer: by `1`/`-1` in reading order.
    Cell(i32),
    /// Move a row up (`-1`) or down (`1`) in a matrix answer.
    CellRow(i32),
    /// Switch a matrix answer between the grid and one line.
    ToggleGrid,
    /// Submit the answer, or evaluate the calculator line.
    Submit,
    /// One frame of the explorer's clock: sent by the runtime at the frame rate while the
    /// explorer plays (never while paused), and by `<tick>` in a replay script.
    Tick,
    /// Play or pause the explorer.
    Play,
    /// The explorer one frame forwards (`1`) or back (`-1`), paused.
    Frame(i32),
    /// Scrub the explorer forwards (`1`) or back (`-1`), paused.
    Scrub(i32),
    /// The explorer to its start (`false`) or its end (`true`).
    Jump(bool),
    /// Play faster (`1`) or slower (`-1`).
    Speed(i32),
    /// Enforce the shortest path between keys, or use the keys as given.
    ToggleShortest,
    /// The next method turns the object and shows its formula.
    NextMethod,
    /// In the map: open the free explorer.
    FreeExplorer,
    /// In the free explorer: add a key after the last (`true`) or remove the last one.
    AddKey(bool),
    /// In the free explorer: type a quaternion for the selected key.
    TypeKey,
}

/// What `update` asks the outside world to do after an action.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Effect {
    /// Write the progress file (something was recorded).
    Save,
    /// The tutor should end.
    Quit,
    /// The terminal should be cleared and the whole screen drawn again.
    Redraw,
}
