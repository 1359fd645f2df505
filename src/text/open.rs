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
}
