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
    SOLUTIONS_SHOWN = "{n} solution shown" / "풀이 {n}번 봄" | "{n} solutions shown" / "풀이 {n}번 봄";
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
}
