//! The instructor's dashboard in `gimbal serve`: who is connected, where, who is stuck.

crate::text::catalogue! {
    /// The title bar.
    TITLE = " gimbal {dot} lab dashboard {dot} {n} connected {dot} {stuck} stuck"
        / " gimbal {dot} 실습 현황 {dot} 접속 {n}명 {dot} 막힘 {stuck}명";
    /// Column: the student's id.
    STUDENT = "Student" / "학번";
    /// Column: the roster's name.
    NAME = "Name" / "이름";
    /// Column: the address connected from.
    FROM = "From" / "접속 주소";
    /// Column: connected for how long.
    FOR = "For" / "시간";
    /// Column: lesson and step.
    WHERE = "Where" / "위치";
    /// Heading of the list.
    CONNECTED = "Connected" / "접속한 학생";
    /// The list when empty.
    NOBODY = "No student is connected." / "접속한 학생이 없습니다.";
    /// A student on the lesson map.
    ON_THE_MAP = "on the map" / "단원 목록";
    /// A student's place: lesson, step number and title.
    PLACE = "{lesson} {dot} step {step}/{steps} {title}" / "{lesson} {dot} {step}/{steps}단계 {title}";
    /// An answer without a known mistake.
    NO_DIAGNOSIS = "no diagnosis" / "진단 없음";
    /// Heading of who is stuck.
    STUCK = "Stuck" / "막힌 학생";
    /// What "stuck" means.
    STUCK_NOTE = "{tries}+ wrong tries on one exercise in {minutes} min"
        / "한 문제에서 {minutes}분 안에 {tries}번 이상 틀림";
    /// A stuck student's line.
    STUCK_LINE = "{id} {dot} {place} {dot} {wrong} wrong, last {answer}"
        / "{id} {dot} {place} {dot} {wrong}번 틀림, 마지막 답 {answer}";
    /// The selected stuck student's mistake, in full (after Enter).
    STUCK_ON = "Stuck: {wrong} wrong tries, at {place}" / "막힘: {wrong}번 틀림, 위치: {place}";
    /// The last wrong answer, in full (after Enter).
    LAST_ANSWER = "Last answer: {answer}" / "마지막 답: {answer}";
    /// Heading of the attempts when the student has left.
    ATTEMPTS = "Recent attempts" / "최근 시도";
    /// The note when the selected student has left.
    LEFT = "that student has left" / "그 학생은 나갔습니다";
    /// Heading of a student's attempts.
    ATTEMPTS_OF = "Recent attempts of {who}" / "{who}의 최근 시도";
    /// Their order.
    NEWEST_FIRST = "newest first" / "최근 것부터";
    /// No attempt yet.
    NO_ATTEMPT = "No graded attempt yet." / "채점된 시도가 아직 없습니다.";
    /// An attempt's line.
    ATTEMPT = "{ago} ago {dot} {place} {dot} {answer}" / "{ago} 전 {dot} {place} {dot} {answer}";
    /// The keys in the list.
    KEYS_LIST = " ↑↓: select   Enter: attempts   q: leave (read-only)"
        / " ↑↓: 선택   Enter: 시도 보기   q: 나가기 (읽기 전용)";
    /// The keys in a student's attempts.
    KEYS_DETAIL = " Enter/Esc: back   q: leave (read-only)" / " Enter 또는 Esc: 돌아가기   q: 나가기 (읽기 전용)";
    /// A duration in seconds.
    SECONDS = "{n} s" / "{n}초";
    /// A duration in minutes.
    MINUTES = "{n} min" / "{n}분";
    /// A duration in hours and minutes.
    HOURS = "{h} h {m}" / "{h}시간 {m}분";
    /// The last line when the dashboard ends.
    CLOSED = "gimbal: the dashboard is closed." / "gimbal: 실습 현황을 닫았습니다.";
}
