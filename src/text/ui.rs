//! The tutor's screens: status bar, panels, windows and notices.

crate::text::catalogue! {
    /// The status bar's mode where letters are commands (n next step, t hint).
    MODE_COMMANDS = "COMMANDS" / "명령";
    /// The status bar's mode where letters are typed into the answer.
    MODE_TYPING = "TYPING" / "입력";

    // The title bar.

    /// Title bar: the map's name.
    TITLE_MAP = "Lesson map" / "단원 목록";
    /// Title bar: the free explorer's name.
    TITLE_EXPLORER = "Interpolation explorer" / "보간 탐색기";
    /// Title bar, right end: the key to the help, never left out.
    TITLE_HELP = "? help" / "? 도움말";
    /// Title bar: the step after the lesson's title.
    TITLE_STEP = "Step {i}/{n}" / "{i}/{n}단계";

    // The map.

    /// Map: a lesson all done.
    STATUS_DONE = "done" / "완료";
    /// Map: a lesson begun.
    STATUS_IN_PROGRESS = "in progress" / "진행 중";
    /// Map: a lesson not begun.
    STATUS_NOT_STARTED = "not started" / "시작 전";
    /// Map: the lesson list's heading.
    MAP_LESSONS = "Lessons" / "단원";
    /// Map: the note beside the heading, over the scores.
    MAP_SOLVED = "exercises solved" / "푼 문제";
    /// Map: lesson files that did not load.
    MAP_LOAD_ERRORS = "{n} lesson file could not be loaded (gimbal check shows why):" / "단원 파일 {n}개를 불러오지 못했습니다 (까닭은 `gimbal check`가 보여 줍니다):"
        | "{n} lesson files could not be loaded (gimbal check shows why):" / "단원 파일 {n}개를 불러오지 못했습니다 (까닭은 `gimbal check`가 보여 줍니다):";
    /// Map: the load errors not listed.
    MAP_AND_MORE = "and {n} more" / "외 {n}개";
    /// Below the last lesson the map shows when more are below it: `↓ 3 more`.
    MAP_MORE_BELOW = "{arrow} {n} more below" / "{arrow} 아래에 {n}개 더";
    /// The last row of the explorer's readout when its lines do not all fit: `↓ 4 more lines`.
    READOUT_MORE_BELOW = "{arrow} {n} more lines below" / "{arrow} 아래에 {n}줄 더";
    /// The last row of a lesson's explorer readout cut short: F2 shows the explorer's page.
    READOUT_MORE_PAGE = "{arrow} {n} more lines: F2" / "{arrow} {n}줄 더: F2";
    /// The last row of the readout on the explorer's page, still cut short.
    READOUT_MORE_SCROLL = "{arrow} {n} more lines: ] scrolls" / "{arrow} {n}줄 더: ] 넘기기";
    /// The first row of the explorer's readout scrolled down (`]`).
    READOUT_MORE_ABOVE = "{arrow} {n} more lines above: [" / "{arrow} 위에 {n}줄 더: [";
    /// Map: no lesson loaded.
    MAP_NO_LESSONS = "There are no lessons to show." / "보여 줄 단원이 없습니다.";
    /// Map: the lesson's score.
    MAP_SCORE = "score {score}" / "점수 {score}";
    /// Map: solutions the student has looked at.
    MAP_REVEALED = "{n} solution shown" / "풀이 {n}회 봄" | "{n} solutions shown" / "풀이 {n}회 봄";
    /// Map: the step the lesson opens at.
    MAP_RESUME = "resume here" / "여기서 이어 하기";
    /// Map: the lesson's prerequisites.
    MAP_FIRST = "First: {names}" / "먼저: {names}";
    /// Map: after the prerequisites, when the class takes lessons in order.
    MAP_OPENS_LATER = " (opens once they are done)" / " (모두 마치면 열립니다)";

    // The reset question.

    /// Reset window: its title.
    CONFIRM_TITLE = "Reset the lesson?" / "단원을 초기화할까요?";
    /// Reset window: the question.
    CONFIRM_TEXT = "Forget all progress of “{title}”: steps done, tries, hints and solutions shown? This cannot be undone." / "“{title}”의 진행을 모두 지울까요? 마친 단계, 시도, 힌트, 본 풀이가 지워지며 되돌릴 수 없습니다.";
    /// Reset window: the keys.
    CONFIRM_KEYS = "y: reset    n or Esc: keep it" / "y: 초기화    n 또는 Esc: 유지";

    // The lesson's panels.

    /// Prose: more text both ways.
    PROSE_BOTH = "{ } scroll the text" / "{ } 본문 넘기기";
    /// Prose: more text above.
    PROSE_BACK = "{ scrolls back" / "{ 앞부분 보기";
    /// Prose: more text below.
    PROSE_MORE = "} shows more text" / "} 뒷부분 보기";
    /// Values panel: its heading.
    VALUES = "Values" / "값";
    /// Values panel: showing numbers.
    VALUES_NUMBERS = "numbers (s: symbolic)" / "숫자 (s: 기호)";
    /// Values panel: showing symbols.
    VALUES_SYMBOLIC = "symbolic (s: numbers)" / "기호 (s: 숫자)";
    /// Values panel: the exercise's answer, hidden.
    VALUES_HIDDEN = "  (shown once solved)" / "  (풀면 보입니다)";
    /// Values panel: values below the panel.
    VALUES_BELOW = "{n} more below: ] scrolls" / "아래에 {n}개 더: ] 넘기기";
    /// Values panel: values above the panel.
    VALUES_ABOVE = "{n} more above: [ scrolls" / "위에 {n}개 더: [ 넘기기";
    /// Parameters panel: its heading.
    PARAMS = "Parameters" / "매개변수";
    /// Parameters panel: the keys, when focused.
    PARAMS_KEYS = "←→ turn, ↑↓ choose" / "←→ 조절, ↑↓ 선택";
    /// Parameters panel: how to reach it.
    PARAMS_TAB = "{keys}: turn them" / "{keys}: 조절하기";
    /// Parameters panel with fewer rows than parameters: which are shown (↑↓ choose others).
    PARAMS_SHOWN = "{from}–{to} of {n}" / "{n}개 중 {from}–{to}";
    /// Wireframe panel: its heading.
    WIREFRAME = "Wireframe" / "와이어프레임";
    /// Wireframe and explorer panels: the camera's keys, when focused.
    CAMERA_KEYS = "←→↑↓ orbit, +/- zoom" / "←→↑↓ 회전, +/- 확대";
    /// Wireframe panel: how to reach the camera.
    CAMERA_TAB = "{keys}: camera" / "{keys}: 카메라";
    /// Wireframe panel: the scene could not be computed.
    CANNOT_DRAW = "cannot draw: {why}" / "그릴 수 없습니다: {why}";

    // The explorer.

    /// Explorer panel: its heading.
    EXPLORER = "Explorer" / "탐색기";
    /// Explorer panel: the clock's keys, when focused.
    EXPLORER_KEYS = "Space play, ←→ scrub, f shortest, m method" / "Space 재생, ←→ 감기, f 최단, m 방법";
    /// Explorer panel: how to reach it.
    EXPLORER_TAB = "{keys}: explorer" / "{keys}: 탐색기";
    /// Explorer legend: the length of LERP's quaternion.
    NORM_OF_LERP = "|q| of LERP" / "LERP의 |q|";
    /// Explorer readout: its heading.
    INTERPOLATION = "Interpolation" / "보간";
    /// Explorer readout: the keys flipped to the near hemisphere.
    SHORTEST_ON = "shortest path on" / "최단 경로 켬";
    /// Explorer readout: the keys as given.
    SHORTEST_OFF = "shortest path off" / "최단 경로 끔";
    /// Explorer readout: the clock runs.
    PLAYING = "playing" / "재생 중";
    /// Explorer readout: the clock stands.
    PAUSED = "paused" / "멈춤";
    /// Explorer readout: a method that cannot run on the keys.
    NO_PATH = "no path on these keys (below)" / "이 키로는 경로가 없습니다 (아래 참고)";
    /// Explorer: a step's key that is not a quaternion.
    KEY_NOT_QUAT = "key {i} is a {kind}, not a quaternion" / "{i}번 키는 사원수가 아니라 {kind}입니다";
    /// Explorer: a step's key that does not evaluate.
    KEY_ERROR = "key {i}: {why}" / "키 {i}: {why}";
    /// Free explorer: the keys' panel heading.
    FREE_KEYS = "Keys (R = Rz Ry Rx)" / "키 (R = Rz Ry Rx)";
    /// Free explorer: the keys' keys, when focused.
    FREE_KEYS_KEYS = "↑↓ angle, ←→ turn, Enter type q, a/d add/drop" / "↑↓ 각, ←→ 조절, Enter q 입력, a/d 추가/삭제";
    /// Free explorer: how to reach the keys.
    FREE_KEYS_TAB = "Tab: keys" / "Tab: 키";
    /// Free explorer: a key typed as a quaternion.
    FREE_TYPED = "(typed)" / "(입력함)";
    /// Free explorer: the number of keys.
    FREE_COUNT = "{n} keys (2 to {max}); SQUAD needs 4" / "키 {n}개 (2~{max}개), SQUAD는 4개 필요";
    /// Free explorer: a typed key of zero length.
    FREE_ZERO = "the zero quaternion is no rotation" / "영 사원수는 회전이 아닙니다";
    /// Free explorer: a typed key that is not a quaternion.
    FREE_NOT_QUAT = "that is a {kind}; a key is a quaternion, e.g. {example} or {other}" / "입력한 것은 {kind}입니다. 키는 사원수입니다. 예: {example} 또는 {other}";

    // Windows.

    /// Help window: its title.
    HELP_TITLE = "Keys: {context}" / "단축키: {context}";
    /// Help window: the lines below the window.
    HELP_MORE = "{n} more lines: ↓ or j" / "{n}줄 더: ↓ 또는 j";
    /// Scratchpad: its title.
    SCRATCH_TITLE = "Scratchpad" / "계산 메모장";
    /// Scratchpad: the lines that scrolled off its top (the list of refused names among them).
    SCRATCH_EARLIER = "{n} earlier line above" / "위로 지나간 줄 {n}개" | "{n} earlier lines above" / "위로 지나간 줄 {n}개";
    /// Scratchpad in a lesson: what it takes.
    SCRATCH_IN_LESSON = "Any expression; the lesson's parameters and defs are known, e.g. {example}." / "어떤 식이든 됩니다. 단원의 매개변수와 정의도 씁니다. 예: {example}";
    /// Scratchpad on the map: what it takes.
    SCRATCH_ANYWHERE = "Any expression, e.g. {example} or {other}." / "어떤 식이든 됩니다. 예: {example} 또는 {other}";
    /// The screen when the terminal is too small.
    TOO_SMALL = "The terminal is {w}x{h}; gimbal needs at least {min_w}x{min_h}. Make the window larger (or the font smaller). Ctrl-C quits." / "터미널이 {w}x{h}입니다. gimbal에는 적어도 {min_w}x{min_h} 크기가 필요합니다. 창을 키우거나 글꼴을 줄이세요. Ctrl-C로 끝냅니다.";
}
