//! The keys: each binding's line in the help window, each context's title there, and the
//! short labels the status bar shows beside the keys (`↑↓ choose`, `n/p step`).

crate::text::catalogue! {
    // The help window's titles: one per context, and the tables several contexts share.

    /// Help title: the lesson list of the map.
    CTX_MAP = "Lesson map" / "단원 목록";
    /// Help title: the step list of the map.
    CTX_MAP_STEPS = "Lesson map: steps" / "단원 목록: 단계";
    /// Help title: the question whether to reset a lesson.
    CTX_CONFIRM = "Reset a lesson" / "단원 초기화";
    /// Help title: a lesson, turning parameters.
    CTX_PARAMS = "Lesson: parameters" / "단원: 매개변수";
    /// Help title: a lesson, playing the explorer.
    CTX_EXPLORER = "Lesson: explorer" / "단원: 탐색기";
    /// Help title: a lesson, orbiting the camera.
    CTX_CAMERA = "Lesson: camera" / "단원: 카메라";
    /// Help title: the free explorer, setting the keys.
    CTX_FREE_KEYS = "Explorer: keys" / "탐색기: 키";
    /// Help title: the free explorer, playing.
    CTX_FREE_CLOCK = "Explorer: playing" / "탐색기: 재생";
    /// Help title: the free explorer, typing a quaternion for a key.
    CTX_KEY_ENTRY = "Explorer: typing a key" / "탐색기: 키의 사원수 입력";
    /// Help title: typing an answer on one line.
    CTX_ANSWER = "Answer" / "답";
    /// Help title: typing a matrix answer cell by cell.
    CTX_GRID = "Answer: matrix grid" / "답: 행렬 칸";
    /// Help title: the help window itself.
    CTX_HELP = "Help" / "도움말";
    /// Help title: the calculator.
    CTX_SCRATCH = "Scratchpad" / "계산 메모장";
    /// Help title: the keys every lesson context shares.
    SHARED_LESSON = "Lesson" / "단원";
    /// Help title: the keys both parts of the free explorer share.
    SHARED_EXPLORER = "Explorer" / "탐색기";
    /// Help title: the line editor's keys.
    SHARED_EDITING = "Editing" / "편집";
    /// Help title: the keys that work everywhere.
    SHARED_EVERYWHERE = "Everywhere" / "어디서나";

    // Help lines.

    /// Help: Ctrl-C, q.
    SAVE_AND_QUIT = "save and quit" / "저장하고 종료";
    /// Help: Ctrl-L.
    REDRAW = "draw the whole screen again (if it looks garbled)" / "화면 전체를 다시 그리기 (깨져 보일 때)";
    /// Help: the map's ↑.
    PREVIOUS_LESSON = "previous lesson" / "이전 단원";
    /// Help: the map's ↓.
    NEXT_LESSON = "next lesson" / "다음 단원";
    /// Help: the map's Enter.
    OPEN_LESSON = "open the lesson where you left it" / "멈춘 곳에서 단원 열기";
    /// Help: the map's →.
    CHOOSE_STEP = "choose a step of the lesson" / "단원의 단계 고르기";
    /// Help: the map's c.
    CONTINUE = "continue the lesson you were in last" / "마지막으로 보던 단원 이어 하기";
    /// Help: the map's r.
    ASK_RESET = "reset the lesson's progress (asks first)" / "단원의 진행 초기화 (먼저 묻습니다)";
    /// Help: the map's x.
    FREE_EXPLORER = "the interpolation explorer: LERP, SLERP, SQUAD on your keys" / "보간 탐색기: 직접 정한 키로 LERP, SLERP, SQUAD";
    /// Help: `:`.
    SCRATCHPAD = "scratchpad (calculator)" / "계산 메모장 (계산기)";
    /// Help: the map's L.
    SWITCH_LANGUAGE = "lessons in English or Korean (kept for next time)" / "영어 또는 한국어로 보기 (다음에도 유지)";
    /// Help: `?`, F1.
    THIS_HELP = "this help" / "이 도움말";
    /// Help: the step list's ↑, the lesson's p.
    PREVIOUS_STEP = "previous step" / "이전 단계";
    /// Help: the step list's ↓, the lesson's n.
    NEXT_STEP = "next step" / "다음 단계";
    /// Help: the step list's Enter.
    OPEN_AT_STEP = "open the lesson at this step" / "이 단계에서 단원 열기";
    /// Help: the step list's ←.
    BACK_TO_LESSONS = "back to the lessons" / "단원 목록으로";
    /// Help: y in the reset question.
    CONFIRM_YES = "yes, forget this lesson's progress" / "예, 이 단원의 진행을 지웁니다";
    /// Help: n in the reset question.
    CONFIRM_NO = "no, keep it" / "아니요, 그대로 둡니다";
    /// Help: the lesson's Enter.
    ANSWER_EXERCISE = "answer the exercise" / "문제에 답하기";
    /// Help: the lesson's t.
    NEXT_HINT_TIP = "next hint (tip)" / "다음 힌트";
    /// Help: Ctrl-N.
    NEW_VARIANT = "new numbers (once solved or solution shown)" / "새 숫자 (푼 뒤·풀이 본 뒤)";
    /// Help: S, Ctrl-S.
    REVEAL = "show the solution (after enough tries)" / "풀이 보기 (충분히 시도한 뒤에)";
    /// Help: s.
    TOGGLE_SYMBOLIC = "numbers / symbolic form" / "숫자 / 기호 형태";
    /// Help: the lesson's Tab.
    NEXT_PANEL_ALL = "next panel: answer, parameters, explorer, camera" / "다음 패널: 답, 매개변수, 탐색기, 카메라";
    /// Help: Shift-Tab.
    PREVIOUS_PANEL = "previous panel" / "이전 패널";
    /// Help: +.
    CAMERA_CLOSER = "camera closer" / "카메라 가까이";
    /// Help: -.
    CAMERA_FARTHER = "camera farther" / "카메라 멀리";
    /// Help: 0.
    CAMERA_RESET = "camera to its starting view" / "카메라를 처음 시점으로";
    /// Help: ].
    VALUES_DOWN = "scroll the values (or the explorer's) down" / "값 목록(탐색기 수치)을 아래로";
    /// Help: [.
    VALUES_UP = "scroll the values (or the explorer's) up" / "값 목록(탐색기 수치)을 위로";
    /// Help: }.
    PROSE_DOWN = "scroll the text down" / "본문을 아래로";
    /// Help: {.
    PROSE_UP = "scroll the text up" / "본문을 위로";
    /// Help: F2 (and v) in a lesson.
    SWAP_PAGE = "other pages in turn: text alone, picture, explorer"
        / "다른 화면을 차례로: 본문만, 그림만, 탐색기";
    /// Help: Esc in a lesson or the free explorer.
    BACK_TO_MAP = "back to the lesson map" / "단원 목록으로 돌아가기";
    /// Help: ↑ among the parameters.
    PREVIOUS_PARAM = "previous parameter" / "이전 매개변수";
    /// Help: ↓ among the parameters.
    NEXT_PARAM = "next parameter" / "다음 매개변수";
    /// Help: ← among the parameters.
    TURN_DOWN = "turn down by a step" / "한 칸 줄이기";
    /// Help: → among the parameters.
    TURN_UP = "turn up by a step" / "한 칸 늘리기";
    /// Help: Shift-← among the parameters.
    TURN_DOWN_FINE = "turn down by a fine step" / "조금 줄이기";
    /// Help: Shift-→ among the parameters.
    TURN_UP_FINE = "turn up by a fine step" / "조금 늘리기";
    /// Help: the camera's ←.
    ORBIT_LEFT = "orbit left" / "왼쪽으로 돌기";
    /// Help: the camera's →.
    ORBIT_RIGHT = "orbit right" / "오른쪽으로 돌기";
    /// Help: the camera's ↑.
    ORBIT_UP = "orbit up" / "위로 돌기";
    /// Help: the camera's ↓.
    ORBIT_DOWN = "orbit down" / "아래로 돌기";
    /// Help: the explorer's Space.
    PLAY_PAUSE = "play / pause" / "재생 / 일시 정지";
    /// Help: the explorer's ←.
    SCRUB_BACK = "scrub back" / "뒤로 감기";
    /// Help: the explorer's →.
    SCRUB_FORWARD = "scrub forward" / "앞으로 감기";
    /// Help: the explorer's Shift-←.
    FRAME_BACK = "one frame back" / "한 프레임 뒤로";
    /// Help: the explorer's Shift-→.
    FRAME_FORWARD = "one frame forward" / "한 프레임 앞으로";
    /// Help: the explorer's ↑.
    FASTER = "play faster" / "더 빠르게 재생";
    /// Help: the explorer's ↓.
    SLOWER = "play slower" / "더 느리게 재생";
    /// Help: Home in the explorer.
    FIRST_KEY = "to the first key" / "첫 키로";
    /// Help: End in the explorer.
    LAST_KEY = "to the last key" / "마지막 키로";
    /// Help: f.
    SHORTEST = "shortest path on / off (flip keys to the near hemisphere)" / "최단 경로 켜기 / 끄기 (키를 가까운 반구로 뒤집기)";
    /// Help: m.
    NEXT_METHOD = "next method: turns the object, shows its formula" / "다음 방법: 물체를 돌리고 그 공식을 보여 줍니다";
    /// Help: ↑ among the free explorer's angles.
    PREVIOUS_ANGLE = "previous angle" / "이전 각";
    /// Help: ↓ among the free explorer's angles.
    NEXT_ANGLE = "next angle" / "다음 각";
    /// Help: ← among the free explorer's angles.
    ANGLE_DOWN = "turn the angle down by 15°" / "각을 15° 줄이기";
    /// Help: → among the free explorer's angles.
    ANGLE_UP = "turn the angle up by 15°" / "각을 15° 늘리기";
    /// Help: Shift-← among the free explorer's angles.
    ANGLE_DOWN_FINE = "turn the angle down by 1°" / "각을 1° 줄이기";
    /// Help: Shift-→ among the free explorer's angles.
    ANGLE_UP_FINE = "turn the angle up by 1°" / "각을 1° 늘리기";
    /// Help: Enter on a key of the free explorer.
    TYPE_KEY = "type a quaternion for this key" / "이 키의 사원수 입력";
    /// Help: Tab in the free explorer.
    KEYS_OR_PLAYING = "keys / playing" / "키 / 재생";
    /// Help: a in the free explorer.
    ADD_KEY = "add a key at the end" / "끝에 키 추가";
    /// Help: d in the free explorer.
    DROP_KEY = "drop the last key" / "마지막 키 삭제";
    /// Help: F1 while typing.
    HELP_TYPING = "this help (? types a question mark)" / "이 도움말 (?는 물음표를 입력합니다)";
    /// Help: Enter while typing a key.
    TAKE_KEY = "take the quaternion for the key" / "이 사원수를 키로 쓰기";
    /// Help: Esc while typing a key.
    STOP_KEY = "stop typing (the key stays)" / "입력 멈추기 (키는 그대로)";
    /// Help: Enter in an answer.
    SUBMIT = "submit the answer (invalid input costs nothing)" / "답 제출 (잘못된 입력은 시도로 세지 않습니다)";
    /// Help: ↑ in an answer.
    OLDER_ANSWER = "older answer from the history" / "기록의 이전 답";
    /// Help: ↓ in an answer.
    NEWER_ANSWER = "newer answer" / "기록의 다음 답";
    /// Help: Ctrl-G in a one-line answer.
    GRID_OR_LINE = "matrix answers: grid / one line" / "행렬 답: 칸 / 한 줄";
    /// Help: Ctrl-T.
    NEXT_HINT = "next hint" / "다음 힌트";
    /// Help: PgDn in an answer.
    NEXT_STEP_TEXT_KEPT = "next step (the text is kept)" / "다음 단계 (입력은 남습니다)";
    /// Help: Tab in an answer.
    NEXT_PANEL = "next panel: parameters, explorer, camera" / "다음 패널: 매개변수, 탐색기, 카메라";
    /// Help: Esc in an answer.
    STOP_TYPING_TEXT_KEPT = "stop typing: letters are commands again (the text is kept)" / "입력 멈추기: 글자가 다시 명령이 됩니다 (입력은 남습니다)";
    /// Help: Enter in the matrix grid.
    SUBMIT_MATRIX = "submit the matrix (invalid input costs nothing)" / "행렬 제출 (잘못된 입력은 시도로 세지 않습니다)";
    /// Help: Tab in the grid.
    NEXT_CELL = "next cell" / "다음 칸";
    /// Help: Shift-Tab in the grid.
    PREVIOUS_CELL = "previous cell" / "이전 칸";
    /// Help: ↑ in the grid.
    CELL_ABOVE = "cell above" / "위 칸";
    /// Help: ↓ in the grid.
    CELL_BELOW = "cell below" / "아래 칸";
    /// Help: Ctrl-G in the grid.
    ONE_LINE = "type the whole matrix on one line" / "행렬 전체를 한 줄로 입력";
    /// Help: PgDn in the grid.
    NEXT_STEP_CELLS_KEPT = "next step (the cells are kept)" / "다음 단계 (칸은 남습니다)";
    /// Help: Esc in the grid.
    STOP_TYPING_CELLS_KEPT = "stop typing: letters are commands again (the cells are kept)" / "입력 멈추기: 글자가 다시 명령이 됩니다 (칸은 남습니다)";
    /// Help: ← in the editor.
    CURSOR_LEFT = "cursor left" / "커서 왼쪽";
    /// Help: → in the editor.
    CURSOR_RIGHT = "cursor right" / "커서 오른쪽";
    /// Help: Alt-← in the editor.
    WORD_LEFT = "word left" / "한 단어 왼쪽";
    /// Help: Alt-→ in the editor.
    WORD_RIGHT = "word right" / "한 단어 오른쪽";
    /// Help: Home in the editor.
    LINE_START = "start of the line" / "줄의 처음";
    /// Help: End in the editor.
    LINE_END = "end of the line" / "줄의 끝";
    /// Help: Backspace in the editor.
    DELETE_BEFORE = "delete before the cursor" / "커서 앞 글자 지우기";
    /// Help: Delete in the editor.
    DELETE_AT = "delete at the cursor" / "커서 위치 글자 지우기";
    /// Help: Ctrl-W in the editor.
    DELETE_WORD = "delete the word before" / "앞 단어 지우기";
    /// Help: Ctrl-U in the editor.
    DELETE_TO_START = "delete to the start" / "처음까지 지우기";
    /// Help: Ctrl-K in the editor.
    DELETE_TO_END = "delete to the end" / "끝까지 지우기";
    /// Help: ↑ in the help.
    SCROLL_UP = "scroll up" / "위로 넘기기";
    /// Help: ↓ in the help.
    SCROLL_DOWN = "scroll down" / "아래로 넘기기";
    /// Help: Esc in the help.
    CLOSE_HELP = "close the help" / "도움말 닫기";
    /// Help: Enter in the scratchpad.
    EVALUATE = "evaluate (lesson params and defs are known)" / "계산 (단원의 매개변수와 정의를 씁니다)";
    /// Help: ↑ in the scratchpad.
    OLDER_LINE = "older line" / "이전 줄";
    /// Help: ↓ in the scratchpad.
    NEWER_LINE = "newer line" / "다음 줄";
    /// Help: Esc in the scratchpad.
    CLOSE_SCRATCHPAD = "close the scratchpad" / "계산 메모장 닫기";

    // The status bar's short labels, one or two words beside the keys.

    /// Hint: Enter on the map.
    SHORT_OPEN = "open" / "열기";
    /// Hint: ↑↓ in a list.
    SHORT_CHOOSE = "choose" / "선택";
    /// Hint: → on the map.
    SHORT_STEPS = "steps" / "단계";
    /// Hint: r on the map, y in the question, 0 for the camera.
    SHORT_RESET = "reset" / "초기화";
    /// Hint: x on the map.
    SHORT_EXPLORER = "explorer" / "탐색기";
    /// Hint: `?`, F1.
    SHORT_HELP = "help" / "도움말";
    /// Hint: q on the map.
    SHORT_QUIT = "quit" / "종료";
    /// Hint: Enter in the step list.
    SHORT_OPEN_AT_STEP = "open at step" / "이 단계 열기";
    /// Hint: ← in the step list.
    SHORT_LESSONS = "lessons" / "단원";
    /// Hint: n in the question.
    SHORT_KEEP = "keep" / "유지";
    /// Hint: ←→ among the parameters and the free explorer's angles.
    SHORT_TURN = "turn" / "조절";
    /// Hint: ↑↓ among the parameters.
    SHORT_PARAM = "param" / "매개변수";
    /// Hint: n/p, PgUp/Dn.
    SHORT_STEP = "step" / "단계";
    /// Hint: the lesson's Enter.
    SHORT_ANSWER = "answer" / "답";
    /// Hint: Tab between panels.
    SHORT_PANEL = "panel" / "패널";
    /// Hint: Esc back to the map.
    SHORT_MAP = "map" / "목록";
    /// Hint: Space in the explorer.
    SHORT_PLAY = "play" / "재생";
    /// Hint: ←→ in the explorer.
    SHORT_SCRUB = "scrub" / "감기";
    /// Hint: f in the explorer.
    SHORT_SHORTEST = "shortest" / "최단";
    /// Hint: m in the explorer.
    SHORT_METHOD = "method" / "방법";
    /// Hint: ↑↓ among the free explorer's angles.
    SHORT_ANGLE = "angle" / "각";
    /// Hint: Enter on a free explorer's key.
    SHORT_TYPE_Q = "type q" / "q 입력";
    /// Hint: a/d in the free explorer.
    SHORT_ADD_DROP = "add/drop" / "추가/삭제";
    /// Hint: Enter on a typed key.
    SHORT_TAKE = "take" / "적용";
    /// Hint: Esc on a typed key.
    SHORT_CANCEL = "cancel" / "취소";
    /// Hint: the camera's arrows.
    SHORT_ORBIT = "orbit" / "회전";
    /// Hint: +/- for the camera.
    SHORT_ZOOM = "zoom" / "확대";
    /// Hint: Enter in an answer.
    SHORT_SUBMIT = "submit" / "제출";
    /// Hint: Ctrl-T in an answer.
    SHORT_HINT = "hint" / "힌트";
    /// Hint: F2, which swaps the text and the picture.
    SHORT_PAGE = "page" / "본문/그림";
    /// Hint: Esc in an answer.
    SHORT_COMMANDS = "commands" / "명령";
    /// Hint: Tab in the grid.
    SHORT_CELL = "cell" / "칸";
    /// Hint: ↑↓ in the help.
    SHORT_SCROLL = "scroll" / "넘기기";
    /// Hint: Esc in the help and the scratchpad.
    SHORT_CLOSE = "close" / "닫기";
    /// Hint: Enter in the scratchpad.
    SHORT_EVALUATE = "evaluate" / "계산";
    /// Hint: ↑↓ in the scratchpad.
    SHORT_HISTORY = "history" / "기록";
}
