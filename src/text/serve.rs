//! What the lab server (`gimbal serve`) says to a student on their terminal: enrolment,
//! the notices of a session, and the last line when it ends.

crate::text::catalogue! {
    /// Enrolment, at sign-in: what it is, for a key not on the roster.
    ENROL_WELCOME = "gimbal: this SSH key ({fingerprint}) is not on the class roster yet. To enrol it, type the class code your instructor gave you, your student id and your name."
        / "gimbal: 이 SSH 키({fingerprint})는 아직 수업 명단에 없습니다. 등록하려면 담당 교수자에게 받은 수업 코드와 학번, 이름을 입력하십시오.";
    /// Enrolment: the class code's prompt.
    CLASS_CODE = "Class code" / "수업 코드";
    /// Enrolment: the student id's prompt.
    STUDENT_ID = "Student id" / "학번";
    /// Enrolment: the name's prompt.
    YOUR_NAME = "Your name" / "이름";
    /// Enrolment: a wrong class code.
    WRONG_CODE = "gimbal: that is not the class code; ask your instructor for it."
        / "gimbal: 수업 코드가 맞지 않습니다. 담당 교수자에게 확인하십시오.";
    /// Enrolment: every refusal of an id, whatever the reason (it is logged).
    CANNOT_ENROL = "gimbal: that id cannot be enrolled: ask your instructor."
        / "gimbal: 그 학번은 등록할 수 없습니다. 담당 교수자에게 문의하십시오.";
    /// Enrolment: the address failed to sign in too often.
    ENROL_WAIT = "gimbal: too many failed sign-ins from your network: enrolment opens again in {secs} s."
        / "gimbal: 이 네트워크에서 로그인 실패가 너무 많습니다. {secs}초 뒤에 다시 등록할 수 있습니다.";
    /// Enrolment: the key is bound to `id`.
    ENROLLED = "This key is now {id}'s: next time it goes straight in."
        / "이제 이 SSH 키는 학번 {id}의 키입니다. 다음부터는 바로 들어갑니다.";
    /// Sign-in: none of the client's keys is on the roster (`first` is the first one's
    /// fingerprint, `example` a public key file's usual path).
    NO_KEY = "gimbal: none of your SSH keys is on this class's roster (the first was {first}). Send your instructor your public key (the .pub file, e.g. {example}) to be added."
        / "gimbal: 보내 준 SSH 키가 하나도 수업 명단에 없습니다(첫 SSH 키 {first}). 공개 키 파일(예: {example})을 담당 교수자에게 보내 명단에 올려 달라고 하십시오.";
    /// Sign-in: the client offered no key at all (`command` makes one).
    NO_KEY_AT_ALL = "gimbal: your SSH client offered no key. Make one ({command}) and send your instructor the public key file ({example}) to be added."
        / "gimbal: SSH 클라이언트가 SSH 키를 하나도 보내지 않았습니다. SSH 키를 만들고({command}) 공개 키 파일({example})을 담당 교수자에게 보내 명단에 올려 달라고 하십시오.";
    /// The student has every session allowed open already.
    SESSIONS_OPEN = "gimbal: you have {open} sessions open already (at most {most}); close one first."
        / "gimbal: 이미 접속이 {open}개 열려 있습니다(최대 {most}개). 하나를 닫고 다시 접속하십시오.";
    /// The student signed in too often in the last minute.
    TOO_MANY_SIGN_INS = "gimbal: you connected {n} times in the last minute; wait a minute and connect again."
        / "gimbal: 지난 1분 동안 {n}번 접속했습니다. 1분 기다린 뒤 다시 접속하십시오.";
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
