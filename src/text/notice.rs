//! The tutor's notices: the status line's sentences after a key (a step with nothing to
//! do, a lesson finished, a reset, the language switched), and what the tutor says when
//! it stops.

crate::text::catalogue! {
    /// F2 on a step without a wireframe or an explorer.
    NO_PICTURE = "This step has no picture: its text is all there is."
        / "이 단계에는 그림이 없습니다. 본문만 있습니다.";
    /// `s` on a step whose values have no symbolic form.
    NO_SYMBOLIC = "This step gives no symbolic form: the numbers are all there is."
        / "이 단계에는 기호 형태가 없습니다. 수치만 볼 수 있습니다.";
    /// `a`/`Enter` on a step without an exercise.
    NO_EXERCISE_NEXT = "This step has no exercise: press n for the next step."
        / "연습 문제가 없는 단계입니다. 다음 단계: n";
    /// `Ctrl-N` on a step without an exercise.
    NO_EXERCISE = "This step has no exercise." / "연습 문제가 없는 단계입니다.";
    /// `Ctrl-N` on an exercise whose data are the same for every student.
    SAME_DATA = "This exercise has the same data for everyone: there is no other variant."
        / "이 문제는 모두에게 같은 수를 냅니다. 다른 변형이 없습니다.";
    /// `Ctrl-N` before the exercise is solved or its solution shown.
    SOLVE_FIRST = "Solve this one first (or see its solution); then Ctrl-N gives new numbers."
        / "먼저 이 문제를 풀거나 풀이를 보세요. 그다음 Ctrl-N으로 새 수를 받습니다.";
    /// `Ctrl-N` done: `{variant}` is the new variant, counted from 1.
    NEW_NUMBERS = "New numbers (variant {variant}): the exercise stays solved."
        / "새 수입니다(변형 {variant}). 이 문제는 푼 것으로 남습니다.";
    /// A parameter key on a step that turns none.
    NO_PARAMS = "This step has no parameters to turn." / "이 단계에는 돌릴 매개변수가 없습니다.";
    /// A parameter turned past its lowest value.
    AT_LOWEST = "{label} is at its lowest value, {value}."
        / "{label}: 최솟값 {value}입니다.";
    /// A parameter turned past its highest value.
    AT_HIGHEST = "{label} is at its highest value, {value}."
        / "{label}: 최댓값 {value}입니다.";
    /// The last step of a lesson done, with the next lesson selected on the map.
    LESSON_DONE = "Well done: “{title}” is finished. Next: “{next}” (Enter)."
        / "잘했습니다. “{title}” 완료, 다음은 “{next}” (Enter)";
    /// The last step of the last lesson done.
    COURSE_DONE = "You reached the end of “{title}”, the last lesson. Well done!"
        / "마지막 단원 “{title}”까지 마쳤습니다. 잘했습니다!";
    /// `p` on the first step.
    FIRST_STEP = "This is the first step." / "첫 단계입니다.";
    /// A step opened whose values cannot all be computed.
    VALUES_BROKEN = "Some values of this step cannot be computed; the lesson may need fixing (gimbal check)."
        / "이 단계의 값 일부를 계산할 수 없습니다. 단원 점검이 필요합니다(`gimbal check`).";
    /// A lesson's progress reset from the map.
    RESET_DONE = "The progress of “{title}” was reset." / "“{title}” 진행 기록을 지웠습니다.";
    /// A lesson that opens only after its prerequisites (`--require-prereqs`): `{names}` are
    /// the lessons not done yet, joined by [`AND`].
    LOCKED = "“{title}” opens once {names} is done: the lessons are taken in order in this class."
        / "“{title}” 단원은 {names} 단원을 마치면 열립니다(이 수업은 차례대로 배웁니다)."
        | "“{title}” opens once {names} are done: the lessons are taken in order in this class."
        / "“{title}” 단원은 {names} 단원을 마치면 열립니다(이 수업은 차례대로 배웁니다).";
    /// Two names of a list (`“A” and “B”`); longer lists repeat it.
    AND = "{a} and {b}" / "{a} 및 {b}";
    /// `L` on the map in ASCII mode.
    KOREAN_NEEDS_UNICODE = "Korean needs a Unicode (UTF-8) terminal; in ASCII mode the lessons are in English."
        / "한국어는 유니코드(UTF-8) 터미널에서만 보입니다. ASCII 모드에서는 단원이 영어로 나옵니다.";
    /// `L` on the map, now Korean.
    NOW_KOREAN = "Lessons in Korean, next time too (L: English)."
        / "이제 한국어입니다. 다음에도 그대로(L: 영어).";
    /// `L` on the map, now English.
    NOW_ENGLISH = "Lessons in English, next time too (L: Korean)."
        / "이제 영어입니다. 다음에도 그대로(L: 한국어).";
    /// A note under a scratchpad result (`{note}` says what the input may not mean).
    SCRATCH_NOTE = "note: {note}" / "참고: {note}";
    /// The status line when a save failed (`{error}` is the system's reason).
    NOT_SAVED = "Progress not saved yet (it is kept and tried again): {error}"
        / "진행 기록을 아직 저장하지 못했습니다(보관 중, 다시 시도): {error}";
    /// Printed when the tutor stops: `{path}` is the progress file, `{unsaved}` one of the
    /// two notes below or nothing.
    GOODBYE = "gimbal: your progress is in {path}{unsaved}. See you soon."
        / "gimbal: 진행 기록은 {path}에 있습니다{unsaved}. 다음에 또 만나요.";
    /// In [`GOODBYE`] when another program held the file: `{journal}` keeps the work.
    LOCKED_FILE = " (the file was locked by another program: this session's work is kept in {journal} and goes into the file at your next session)"
        / " (다른 프로그램이 파일을 잠가 두어서, 이번 세션의 기록은 {journal}에 두었다가 다음 세션에 파일에 넣습니다)";
    /// In [`GOODBYE`] when a save failed.
    PARTLY_UNSAVED = " (some of it could not be saved!)" / " (일부는 저장하지 못했습니다!)";
    /// The tutor asked to open another student's progress file (`--student`).
    OTHER_STUDENT = "{path} is the progress of student '{owner}', not '{asked}': use your own file (--progress), or leave out --student"
        / "{path}은(는) '{asked}' 학생이 아니라 '{owner}' 학생의 진행 기록입니다. 자기 파일을 쓰거나(`--progress`) `--student`를 빼세요.";
    /// The terminal's size cannot be read at start.
    NO_SIZE = "cannot read the terminal's size: {error}" / "터미널 크기를 읽을 수 없습니다: {error}";
    /// The terminal reports a size no screen has.
    HUGE_SIZE = "the terminal says it is {width}x{height}, larger than any screen ({limit} columns or rows at most); set its size (stty cols 80 rows 24) and start again"
        / "터미널이 알려 온 크기가 어떤 화면보다도 큽니다({width}x{height}, 가로와 세로 최대 {limit}칸). 크기를 정하고(`stty cols 80 rows 24`) 다시 시작하세요.";
    /// The terminal cannot be drawn on.
    CANNOT_USE_TERMINAL = "gimbal: cannot use the terminal: {error}" / "gimbal: 터미널을 쓸 수 없습니다: {error}";
    /// Raw mode or the alternate screen cannot be set up.
    CANNOT_SET_UP_TERMINAL = "gimbal: cannot set up the terminal: {error}"
        / "gimbal: 터미널을 준비할 수 없습니다: {error}";
    /// After a panic, on standard error, the terminal restored.
    CRASHED = "gimbal stopped because of a bug: {info}\nYour progress up to your last action is saved in {path}.\nPlease report this with what you were doing."
        / "gimbal이 버그로 멈췄습니다: {info}\n마지막 동작까지의 진행 기록은 {path}에 저장되어 있습니다.\n무엇을 하던 중이었는지 함께 알려 주세요.";
    /// The tutor refused a terminal: `{why}` is one of the two reasons below.
    NEEDS_TERMINAL = "gimbal: the tutor needs an interactive terminal ({why})."
        / "gimbal: 이 튜터는 대화형 터미널에서만 돌아갑니다({why}).";
    /// Why a `TERM=dumb` terminal is refused.
    DUMB_TERMINAL = "TERM=dumb cannot draw the tutor" / "`TERM=dumb` 터미널에는 화면을 그릴 수 없습니다";
    /// Why the tutor does not start in a pipe.
    NOT_A_TERMINAL = "standard input and output are not a terminal"
        / "표준 입력과 출력이 터미널이 아닙니다";
    /// After a refusal of the local tutor: what works without a terminal.
    WITHOUT_TERMINAL = "Without one, use: gimbal list (your progress), gimbal eval EXPR (the calculator),\ngimbal check / gimbal test (lessons), gimbal replay --keys FILE (the tutor, scripted)."
        / "터미널 없이는 이것들을 쓰세요: `gimbal list` (진행 기록), `gimbal eval EXPR` (계산기),\n`gimbal check` / `gimbal test` (단원 점검), `gimbal replay --keys FILE` (튜터를 스크립트로).";
}
