//! What the lab server (`gimbal serve`) says to a student on their terminal: enrolment,
//! the notices of a session, and the last line when it ends.

crate::text::catalogue! {
    /// Enrolment: the first lines, for a key not on the roster.
    ENROL_WELCOME = "gimbal: this SSH key (fingerprint {fingerprint}) is not on the class roster yet.\r\nEnrol it with the class code your instructor gave you, and your student id.\r\n(Esc cancels.)"
        / "gimbal: 이 SSH 키(지문 {fingerprint})는 아직 수업 명단에 없습니다.\r\n담당 교수자에게 받은 수업 코드와 학번으로 등록하십시오.\r\n(Esc: 취소)";
    /// Enrolment: the class code's prompt.
    CLASS_CODE = "Class code: " / "수업 코드: ";
    /// Enrolment: the student id's prompt.
    STUDENT_ID = "Student id: " / "학번: ";
    /// Enrolment: a wrong class code.
    WRONG_CODE = "gimbal: that is not the class code; ask your instructor for it."
        / "gimbal: 수업 코드가 맞지 않습니다. 담당 교수자에게 확인하십시오.";
    /// Enrolment: the key is bound to `id`.
    ENROLLED = "gimbal: this key is now {id}'s. Next time it goes straight in."
        / "gimbal: 이제 이 키는 학번 {id}의 키입니다. 다음부터는 바로 들어갑니다.";
    /// The student's progress file cannot be opened.
    PROGRESS_UNOPENED = "gimbal: your progress cannot be opened on the server; please tell your instructor."
        / "gimbal: 서버에서 진도 파일을 열 수 없습니다. 담당 교수자에게 알려 주십시오.";
    /// A minute before an idle session ends.
    IDLE_WARNING = "No key for a while: this session ends in {left} s unless you press one (your progress is saved)."
        / "한동안 입력이 없습니다: 아무것도 누르지 않으면 {left}초 뒤에 접속이 끝납니다(진도는 저장되어 있습니다).";
    /// Input above the session's rate was dropped.
    TOO_FAST = "Typing too fast: some keys were dropped (paste less at a time)."
        / "입력이 너무 빠릅니다: 입력 일부가 버려졌습니다(한 번에 조금씩 붙여 넣으십시오).";
    /// The farewell's part about progress: saved.
    SAVED = "your progress is saved" / "진도는 저장되었습니다";
    /// The farewell's part about progress: journalled, for the next session.
    KEPT = "your progress is kept and goes into your file at your next session"
        / "진도는 보관되어 있다가 다음 접속 때 파일에 들어갑니다";
    /// The farewell's part about progress: not all saved.
    NOT_SAVED = "some of your progress could not be saved (please tell your instructor)"
        / "진도 일부를 저장하지 못했습니다(담당 교수자에게 알려 주십시오)";
    /// The last line after the student quits or leaves.
    BYE = "gimbal: {progress} on the lab server. See you soon."
        / "gimbal: {progress}. 다음에 또 만나요.";
    /// The last line of an idle session.
    BYE_IDLE = "gimbal: the session ended after {minutes} minutes without a key; {progress}. Connect again to go on."
        / "gimbal: {minutes}분 동안 입력이 없어 접속을 끝냈습니다. {progress}. 다시 접속하면 이어서 할 수 있습니다.";
    /// The last line when the server stops.
    BYE_STOPPING = "gimbal: the lab server is stopping; {progress}. Connect again when it is back."
        / "gimbal: 실습 서버가 멈추는 중입니다. {progress}. 서버가 다시 켜지면 접속하십시오.";
    /// The last line after a bug ended the session.
    BYE_BUG = "gimbal: this session stopped because of a bug; {progress}. Please tell your instructor what you were doing."
        / "gimbal: 프로그램 오류로 이 접속이 멈췄습니다. {progress}. 무엇을 하던 중이었는지 담당 교수자에게 알려 주십시오.";
}
