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
    /// A roster's student with no progress file (`gimbal class --roster`, `ssh HOST class`).
    CLASS_NEVER_CONNECTED = "never connected" / "접속한 적 없음";
    /// `gimbal roster add-key`: done.
    ROSTER_ADDED = "key {fingerprint} added to '{id}' in {path}" / "'{id}' 학생에게 SSH 키를 더했습니다: {fingerprint} ({path})";
    /// `gimbal roster remove-key`: done.
    ROSTER_REMOVED = "key {fingerprint} removed from '{id}' in {path}" / "'{id}' 학생에게서 SSH 키를 뺐습니다: {fingerprint} ({path})";
    /// `gimbal roster`: an edit refused (the file is as it was).
    ROSTER_UNCHANGED = "{path} is not changed: {why}" / "{path} 파일은 바꾸지 않았습니다: {why}";
    /// `gimbal roster list`: the instructor's mark.
    ROSTER_INSTRUCTOR = "instructor" / "교수자";
    /// `gimbal roster list`: how many keys a student has.
    ROSTER_KEYS = "{n} keys" / "SSH 키 {n}개";
    /// `gimbal class --roster`: the roster cannot be used.
    CLASS_BAD_ROSTER = "the roster cannot be used: {why}" / "명단을 쓸 수 없습니다: {why}";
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
    /// `gimbal functions`: the heading of the functions.
    FUNCTIONS_HEADING = "Functions (in answers, the scratchpad, `gimbal eval` and lessons; aliases in brackets):" / "함수 (답, 계산 메모장, `gimbal eval`, 단원에서 씀; 괄호 안은 다른 이름):";
    /// `gimbal functions`: the heading of the operators.
    OPERATORS_HEADING = "Operators, from the loosest to the tightest:" / "연산자 (결합이 느슨한 것부터 단단한 것 순서):";
    OP_COMPARE = "a == b (or a = b), a != b (≠), <, <=, >, >=: comparisons; == is equal up to rounding" / "a == b (또는 a = b), a != b (≠), <, <=, >, >=: 비교, ==는 반올림 오차 안에서 같음";
    OP_ADD = "a + b, a - b (−): sums and differences of numbers, vectors, matrices, quaternions" / "a + b, a - b (−): 수, 벡터, 행렬, 사원수의 합과 차";
    OP_MUL = "a * b, a / b: products (a matrix times a matrix or a vector; quaternions by the Hamilton product) and division by a number" / "a * b, a / b: 곱(행렬 곱하기 행렬이나 벡터, 사원수는 해밀턴 곱)과 수로 나누기";
    OP_NEG = "-a: the negation" / "-a: 부호 바꾸기";
    OP_POW = "a ^ b: a power; M^-1 (M⁻¹) is `inverse(M)`, M^T (Mᵀ) is `transpose(M)`" / "a ^ b: 거듭제곱, M^-1 (M⁻¹)은 `inverse(M)`, M^T (Mᵀ)는 `transpose(M)`";
    OP_PART = "v.x, v.y, v.z, v.w, q.w: a component of a vector or quaternion" / "v.x, v.y, v.z, v.w, q.w: 벡터나 사원수의 성분";
    OP_BRACKETS = "[1, 2, 3]: a vector; [[1, 0], [0, 1]]: a matrix, row by row; (a): grouping" / "[1, 2, 3]: 벡터, [[1, 0], [0, 1]]: 행렬(행 단위), (a): 묶기";
    /// `gimbal functions`: the constants and the names a lesson may not take.
    CONSTANTS_LINE = "Constants: `pi` (π), `tau`, `e`, and the quaternion units i, j, k; 30deg (30°) is 30 degrees in radians." / "상수: `pi` (π), `tau`, `e`, 사원수 단위 i, j, k; 30deg (30°)는 30도를 라디안으로 쓴 값입니다.";
    RESERVED_LINE = "A lesson's `params`, `vars` and `defs` cannot take these names (`pi`, `tau`, `i`, `j`, `k`, and every function and alias, such as S, T, I, Rx); e can be taken." / "단원의 `params`, `vars`, `defs`는 이 이름을 쓸 수 없습니다(`pi`, `tau`, `i`, `j`, `k`, 그리고 S, T, I, Rx 같은 모든 함수 이름과 다른 이름). e는 쓸 수 있습니다.";
}
