//! The command line's words for students and instructors: `gimbal list`, the table of
//! `gimbal class`. Machine formats (JSON, CSV) keep their English keys and columns.

crate::text::catalogue! {
    /// `gimbal list`'s first line.
    LIST_FILE = "progress file: {path}" / "진행 기록 파일: {path}";
    /// A lesson of `gimbal list` not started.
    NOT_STARTED = "not started" / "시작 전";
    /// A lesson of `gimbal list` started, not every step done.
    IN_PROGRESS = "in progress" / "진행 중";
    /// A lesson of `gimbal list` with every step done.
    DONE = "done" / "완료";
    /// Steps done of a lesson's steps.
    STEPS = "steps {done}/{total}" / "단계 {done}/{total}";
    /// Exercises solved of a lesson's exercises.
    SCORE = "score {solved}/{total}" / "점수 {solved}/{total}";
    /// The score of a lesson without exercises.
    NO_SCORE = "score -" / "점수 -";
    /// Solutions the student has seen in a lesson.
    SOLUTIONS_SHOWN = "{n} solution shown" / "풀이 {n}회 봄" | "{n} solutions shown" / "풀이 {n}회 봄";
    /// The lesson `c` on the map continues.
    RESUME_HERE = "resume here" / "여기서 이어서";
    /// `gimbal class`: the heading of the students' table's columns, in order.
    CLASS_STUDENT = "student" / "학생";
    CLASS_LESSON = "lesson" / "단원";
    CLASS_STATUS = "status" / "상태";
    CLASS_ALONE = "alone" / "혼자";
    CLASS_HINTS = "hints" / "힌트";
    CLASS_SOLUTION = "solution" / "풀이";
    CLASS_TRIES = "tries" / "시도";
    CLASS_ACTIVE = "active" / "학습";
    /// A student's status in a lesson, in the table (CSV and JSON write the key).
    CLASS_NOT_STARTED = "not_started" / "시작 전";
    CLASS_IN_PROGRESS = "in_progress" / "진행 중";
    CLASS_DONE = "done" / "완료";
    /// A student's active time in the table, in minutes.
    CLASS_MINUTES = "{n}m" / "{n}분";
    /// `gimbal class`: the heading of the exercises' table's columns, in order.
    CLASS_EXERCISE = "exercise" / "문제";
    CLASS_SOLVED = "solved" / "푼 학생";
    CLASS_MEDIAN = "median tries" / "시도 중앙값";
    CLASS_MISTAKES = "most common mistakes" / "흔한 실수";
    /// `gimbal reset` without an id, asking first: `{backup}` is the copy's path, `{keys}`
    /// the answers (`[y/N]`: `y` resets).
    RESET_ASK = "Forget all progress in {path}? (a copy is kept as {backup}) {keys}"
        / "{path}의 진행 기록을 모두 지울까요? (사본은 {backup}에 남습니다) {keys}";
    /// The question of [`RESET_ASK`] answered no.
    RESET_NOTHING = "nothing was reset" / "아무것도 지우지 않았습니다";
    /// `gimbal reset` without an id and without a terminal to ask on (this and the
    /// next three follow `gimbal reset: `).
    RESET_NEEDS_YES = "forgetting all progress needs a yes, and standard input is not a terminal to ask on; nothing was reset (run `gimbal reset --yes` to reset all lessons, or `gimbal reset ID` for one)"
        / "모든 진행 기록을 지우려면 확인이 필요한데, 표준 입력이 물어볼 터미널이 아닙니다. 아무것도 지우지 않았습니다(모든 단원은 `gimbal reset --yes`, 한 단원은 `gimbal reset ID`).";
    /// `gimbal reset ID` with an unknown id and a close one.
    RESET_NO_LESSON_BUT = "there is no lesson '{id}'; did you mean '{close}'?"
        / "'{id}' 단원은 없습니다. '{close}' 단원인가요?";
    /// `gimbal reset ID` with an unknown id.
    RESET_NO_LESSON = "there is no lesson '{id}' (gimbal list shows them)"
        / "'{id}' 단원은 없습니다(단원 목록은 `gimbal list`).";
    /// The copy made before a reset.
    RESET_BACKUP = "kept a copy of the progress before the reset in {path}"
        / "지우기 전의 진행 기록 사본을 {path}에 두었습니다";
    /// No copy could be made, so nothing was reset.
    RESET_NO_BACKUP = "no backup could be made, so nothing was reset: {error}"
        / "사본을 만들 수 없어서 아무것도 지우지 않았습니다: {error}";
    /// One lesson reset.
    RESET_ONE = "reset the progress of '{id}' in {path}" / "{path}에서 '{id}' 단원의 진행 기록을 지웠습니다";
    /// Every lesson reset.
    RESET_ALL = "reset all progress in {path}" / "{path}의 진행 기록을 모두 지웠습니다";
    /// `gimbal class --lesson ID` with an unknown id (after `gimbal class: `).
    CLASS_NO_LESSON = "no lesson '{id}'" / "'{id}' 단원은 없습니다";
    /// A progress file `gimbal class` cannot use (after `gimbal class: `).
    CLASS_SKIPPED = "{path} skipped: {reason}" / "{path} 건너뜀: {reason}";
}
