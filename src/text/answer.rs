//! The exercise panel: the answer being typed and its echo, the verdict's frame, hints,
//! the solution, the attempt counts, and the notices about answering.

crate::text::catalogue! {
    // --- The panel's heading ---
    /// The panel's title.
    EXERCISE = "Exercise" / "문제";
    /// The exercise panel taller than its rows: the answer line stays on top, the latest
    /// parts under this, and this says how many lines between were left out.
    EARLIER_LEFT_OUT = "{arrow} {n} earlier lines left out (the latest below)" / "{arrow} 앞의 {n}줄 생략 (최근 것은 아래)";
    /// The heading's note once solved; `{mark}` is a check mark.
    SOLVED = "solved {mark}" / "해결 {mark}";
    /// The heading's note: graded tries so far.
    TRIES = "{n} try" / "시도 {n}회" | "{n} tries" / "시도 {n}회";
    /// The heading's note: hints shown of all.
    HINTS_SHOWN = "hints {shown}/{all}" / "힌트 {shown}/{all}";
    /// The heading's note: tries before the solution may be shown.
    SOLUTION_AFTER = "solution after {n} try" / "시도 {n}회 후 풀이" | "solution after {n} tries" / "시도 {n}회 후 풀이";
    /// The heading's note: the key that shows the solution.
    SOLUTION_KEY = "S: solution" / "S: 풀이";

    // --- The answer and its echo ---
    /// Before anything is typed.
    START = "Enter: type your answer {dot} t: a hint {dot} ? all keys" / "Enter: 답 입력 {dot} t: 힌트 {dot} ?: 모든 단축키";
    /// Before the echo of what is typed.
    INTERPRETED_AS = "interpreted as " / "해석: ";
    /// The echo of an empty line.
    TYPE_AN_EXPRESSION = "type an expression; it is echoed here as it is read" / "식을 입력하면 읽은 그대로 여기에 보여 줍니다";
    /// Why what is typed does not parse; `{mark}` is a warning sign.
    NOT_COUNTED = "{mark} {message} (not counted)" / "{mark} {message} (시도로 세지 않음)";
    /// Where in the line a parse error is.
    AT_CHARACTER = "{message} (at character {n})" / "{message} ({n}번째 문자)";
    /// How the current cell of a grid reads.
    CELL_READS_AS = "row {row}, column {col} reads as " / "{row}행 {col}열: ";
    /// A cell of a grid that does not parse.
    CELL_ERROR = "row {row}, column {col}: {message}" / "{row}행 {col}열: {message}";
    /// The grid's keys when the current cell does not parse.
    CELL_KEYS = "Tab: next cell {dot} Ctrl-G: type it on one line" / "Tab: 다음 칸 {dot} Ctrl-G: 한 줄로 입력";
    /// A grid submitted with an empty cell.
    CELL_EMPTY = "row {row}, column {col} is empty: fill every cell (Tab moves on)" / "{row}행 {col}열이 비어 있습니다: 모든 칸을 채우십시오(Tab으로 다음 칸)";
    /// Submitting an empty line.
    TYPE_AN_ANSWER_FIRST = "type an answer first" / "먼저 답을 입력하십시오";

    // --- The verdict's frame ---
    /// A right answer; `{mark}` is a check mark.
    CORRECT_NEXT = "{mark} {message} ({key}: next step)" / "{mark} {message} ({key}: 다음 단계)";
    /// Above an answer that is not graded; `{mark}` is a warning sign.
    NOT_GRADED_HEADING = "{mark} Not graded, not counted:" / "{mark} 채점하지 않음, 시도로 세지 않음:";
    /// The words a reason for not grading begins with (`Not graded: this exercise asks…`),
    /// left out under [`NOT_GRADED_HEADING`], which already says them.
    NOT_GRADED_OPENING = "Not graded:" / "채점하지 않음:";
    /// A hint, `{i}` of `{n}`.
    HINT = "Hint {i}/{n}: {text}" / "힌트 {i}/{n}: {text}";
    /// The solution.
    SOLUTION = "Solution: {answer}" / "풀이: {answer}";
    /// The solution when its value cannot be shown.
    SEE_DERIVATION = "(see the lesson's derivation)" / "(레슨의 유도 과정을 보십시오)";

    // --- Notices about answering ---
    /// Switching to the grid for an answer that is not a matrix.
    NOT_A_MATRIX = "This answer is not a matrix: it is typed on one line." / "이 답은 행렬이 아니므로 한 줄로 입력합니다.";
    /// An exercise whose own answer fails; `{why}` is the fault.
    CANNOT_JUDGE = "This exercise cannot be judged here ({why}); nothing was counted. Please tell the lesson's author." / "이 문제는 여기서 채점할 수 없습니다({why}). 시도로 세지 않았습니다. 레슨 작성자에게 알려 주십시오.";
    /// A hint asked on a step without an exercise.
    NO_EXERCISE_NO_HINTS = "This step has no exercise, so no hints." / "이 단계에는 문제가 없어 힌트도 없습니다.";
    /// A hint asked of an exercise without hints.
    NO_HINTS = "This exercise has no hints." / "이 문제에는 힌트가 없습니다.";
    /// A hint asked after the last one.
    LAST_HINT = "That was the last hint." / "마지막 힌트였습니다.";
    /// The solution asked on a step without an exercise.
    NO_EXERCISE = "This step has no exercise." / "이 단계에는 문제가 없습니다.";
    /// The solution asked too early; `{hint}` is [`GIVES_A_HINT`] or nothing.
    SOLUTION_LATER = "Solution after {needed} graded tries: {left} more try first{hint}." / "풀이는 채점된 시도 {needed}번 뒤에 볼 수 있습니다: 먼저 {left}번 더 시도하십시오{hint}."
        | "Solution after {needed} graded tries: {left} more tries first{hint}." / "풀이는 채점된 시도 {needed}번 뒤에 볼 수 있습니다: 먼저 {left}번 더 시도하십시오{hint}.";
    /// The key that gives a hint, in [`SOLUTION_LATER`].
    GIVES_A_HINT = " ({key} gives a hint)" / "({key}: 힌트)";
    /// Under the last answer shown again when a student comes back to an exercise.
    FROM_BEFORE = "About your last answer, from before: {answer} (↑ puts it back in the box, and the earlier ones)." / "지난번에 마지막으로 입력한 답에 대한 판정입니다: {answer} (↑를 누르면 그 답과 그 전의 답을 입력 칸에 다시 불러옵니다).";
}
