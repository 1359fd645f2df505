//! What an open exercise refuses in the student's own tools (the answer box, the grid, the
//! scratchpad) and why: see `lesson::open_rule`.

crate::text::catalogue! {
    /// A line of the scratchpad that uses a function the open exercise asks the student to
    /// build; `{names}` lists them, `{exercise}` is [`THIS_EXERCISE`] or [`THAT_EXERCISE`].
    SCRATCH_BUILDS = "{names} is what {exercise} asks you to build; the scratchpad computes it once you have solved it." / "{names}: {exercise}에서 직접 만들어 보아야 하는 것입니다. 문제를 풀고 나면 계산 메모장에서 계산할 수 있습니다."
        | "{names} are what {exercise} asks you to build; the scratchpad computes them once you have solved it." / "{names}: {exercise}에서 직접 만들어 보아야 하는 것입니다. 문제를 풀고 나면 계산 메모장에서 계산할 수 있습니다.";
    /// A def of the lesson computed with such a function; `{uses}` lists them.
    SCRATCH_THROUGH = "{name} is computed with {uses}, which {exercise} asks you to build; the scratchpad computes it once you have solved it." / "{name}: 이 정의는 {uses}을(를) 써서 계산합니다. {uses}은(는) {exercise}에서 직접 만들어 보아야 하는 것입니다. 문제를 풀고 나면 계산 메모장에서 계산할 수 있습니다.";
    /// A name whose value is the open exercise's answer.
    SCRATCH_ANSWER = "{names} is the answer of {exercise}; the scratchpad computes it once you have solved it." / "{names}: {exercise}의 답입니다. 문제를 풀고 나면 계산 메모장에서 계산할 수 있습니다."
        | "{names} are the answer of {exercise}; the scratchpad computes them once you have solved it." / "{names}: {exercise}의 답입니다. 문제를 풀고 나면 계산 메모장에서 계산할 수 있습니다.";
    /// An answer that uses a name whose value is the answer.
    ANSWER_IS_ANSWER = "Not graded: {names} is the answer of {exercise}. Write it out from what the lesson derives." / "채점하지 않음: {names}: {exercise}의 답입니다. 레슨에서 유도한 대로 풀어 쓰십시오."
        | "Not graded: {names} are the answer of {exercise}. Write it out from what the lesson derives." / "채점하지 않음: {names}: {exercise}의 답입니다. 레슨에서 유도한 대로 풀어 쓰십시오.";
    /// The exercise on screen, in the sentences above.
    THIS_EXERCISE = "this exercise" / "이 문제";
    /// Another open exercise, by its step's and its lesson's titles.
    THAT_EXERCISE = "the exercise of “{step}” ({lesson})" / "{lesson} 단원 “{step}” 단계의 문제";
    /// The scratchpad's list of what it refuses while exercises are open.
    SCRATCH_REFUSES = "Until the open exercise is solved, the scratchpad refuses: {names}." / "열린 문제를 풀 때까지 계산 메모장에서 쓸 수 없는 것: {names}."
        | "Until the open exercises are solved, the scratchpad refuses: {names}." / "열린 문제들을 풀 때까지 계산 메모장에서 쓸 수 없는 것: {names}.";

    // --- What counts as solved (the exercise panel, the status line) ---
    /// The exercise heading's note for an exercise solved after its solution was shown.
    SOLVED_AFTER = "solved after the solution {mark}" / "풀이를 본 뒤 해결 {mark}";
    /// Under a shown solution of an exercise with its own numbers, while it is open.
    FRESH_OFFER = "Ctrl-N: fresh numbers. This exercise counts as solved once you solve them without the solution." / "Ctrl-N: 새 수치. 풀이를 보지 않고 새 수치로 풀면 이 문제를 푼 것으로 셉니다.";
    /// A note on a right answer to numbers whose solution was shown.
    NOT_COUNTED_SHOWN = "Right, but the solution of these numbers was shown, so it is not counted: Ctrl-N gives fresh numbers to solve on your own." / "맞았지만 이 수치의 풀이를 보았으므로 푼 것으로 세지 않습니다: Ctrl-N을 누르면 스스로 풀 새 수치가 나옵니다.";
    /// The status line once the solution of an exercise without numbers of its own is shown.
    SHOWN_COMPLETES = "Solution shown. This exercise has no other numbers to try, so it now counts as solved after the solution." / "풀이를 보았습니다. 이 문제는 바꿔 풀 수치가 없으므로 이제 '풀이를 본 뒤 해결'로 셉니다.";
    /// The status line once the solution of an exercise with numbers of its own is shown.
    SHOWN_OFFERS = "Solution shown. To count this exercise, solve fresh numbers: Ctrl-N." / "풀이를 보았습니다. 이 문제를 푼 것으로 세려면 새 수치로 푸십시오: Ctrl-N.";

    // --- The map and the end of a lesson ---
    /// The map's detail: how many exercises were solved after their solution.
    MAP_AFTER_SOLUTION = "{n} solved after the solution" / "풀이를 본 뒤 {n}개 해결" | "{n} solved after the solution" / "풀이를 본 뒤 {n}개 해결";
    /// The map's step list: a step whose exercise is solved.
    MAP_EXERCISE_SOLVED = "(solved)" / "(해결)";
    /// The map's step list: a step whose exercise was solved after its solution.
    MAP_EXERCISE_AFTER = "(after the solution)" / "(풀이 본 뒤 해결)";
    /// The map's step list: a step whose exercise is open.
    MAP_EXERCISE_OPEN = "(exercise)" / "(문제)";
    /// The end of a lesson reached with exercises still open (the map selects the first).
    LESSON_EXERCISES_OPEN = "“{title}” is not done: {n} exercise open (Enter opens it)." / "“{title}”: 아직 풀지 않은 문제 {n}개 (Enter: 그 문제 열기)"
        | "“{title}” is not done: {n} exercises open (Enter opens the first)." / "“{title}”: 아직 풀지 않은 문제 {n}개 (Enter: 첫 문제 열기)";
    /// The end of a lesson reached with steps not done (no exercise open).
    LESSON_STEPS_LEFT = "“{title}” is not done: {n} step left (Enter opens it)." / "“{title}”: 아직 마치지 않은 단계 {n}개 (Enter: 그 단계 열기)"
        | "“{title}” is not done: {n} steps left (Enter opens the first)." / "“{title}”: 아직 마치지 않은 단계 {n}개 (Enter: 첫 단계 열기)";
    /// `gimbal class`: the column of exercises solved neither way.
    CLASS_OPEN = "open" / "미해결";
}
