//! The checker's verdicts: whether an answer is right, which entries are wrong, the
//! mistake it recognises, and the notes on digits and on −q, as the exercise panel shows
//! them under the answer.

crate::text::catalogue! {
    // --- The verdict ---
    /// A right answer.
    CORRECT = "Correct." / "정답입니다.";
    /// A wrong number (no entries to name).
    NOT_RIGHT = "Not right." / "틀렸습니다.";
    /// A wrong vector or quaternion, naming its wrong components.
    WRONG_COMPONENTS = "Not right: component {list} is wrong." / "틀렸습니다. 틀린 성분: {list}."
        | "Not right: components {list} are wrong." / "틀렸습니다. 틀린 성분: {list}.";
    /// A wrong matrix, naming its wrong entries.
    WRONG_ENTRIES = "Not right: entry {list} is wrong." / "틀렸습니다. 틀린 성분: {list}."
        | "Not right: entries {list} are wrong." / "틀렸습니다. 틀린 성분: {list}.";
    /// Between the last two entries of a list of entries or of points.
    AND = "{a} and {b}" / "{a} 및 {b}";
    /// A formula answer that differs at a point (a number: no entries to name).
    FORMULA_DIFFERS = "Your formula differs from the answer at {point}: yours gives {value} there." / "{point}에서 답과 다릅니다. 입력한 식의 값은 {value}입니다.";
    /// A formula answer that differs at a point, in some components.
    FORMULA_DIFFERS_COMPONENTS = "Your formula differs from the answer at {point}: yours gives {value} there (component {list} is wrong)." / "{point}에서 답과 다릅니다. 입력한 식의 값은 {value}입니다(틀린 성분: {list})."
        | "Your formula differs from the answer at {point}: yours gives {value} there (components {list} are wrong)." / "{point}에서 답과 다릅니다. 입력한 식의 값은 {value}입니다(틀린 성분: {list}).";
    /// A formula answer that differs at a point, in some matrix entries.
    FORMULA_DIFFERS_ENTRIES = "Your formula differs from the answer at {point}: yours gives {value} there (entry {list} is wrong)." / "{point}에서 답과 다릅니다. 입력한 식의 값은 {value}입니다(틀린 성분: {list})."
        | "Your formula differs from the answer at {point}: yours gives {value} there (entries {list} are wrong)." / "{point}에서 답과 다릅니다. 입력한 식의 값은 {value}입니다(틀린 성분: {list}).";
    /// A formula answer undefined where the answer is defined; `{why}` is the error.
    FORMULA_UNDEFINED = "Your formula is undefined at {point} ({why}), where the answer is defined." / "입력한 식은 {point}에서 정의되지 않습니다({why}). 답은 그곳에서 정의됩니다.";

    // --- Not gradable ---
    /// More significant digits needed.
    MORE_DIGITS = "Give at least {n} significant digits (or an exact form like sqrt(3)/2)." / "유효숫자를 {n}자리 이상 입력하십시오(√3/2 같은 정확한 값도 됩니다).";
    /// A name in a formula answer that is not one of the exercise's variables.
    NOT_A_VARIABLE = "'{name}' is not a variable of this exercise (its variables are {names})" / "'{name}'은(는) 이 문제의 변수가 아닙니다(변수: {names})";
    /// The same, for an exercise without variables.
    NOT_A_VARIABLE_CONSTANT = "'{name}' is not a variable of this exercise (it has none: the answer is a constant)" / "'{name}'은(는) 이 문제의 변수가 아닙니다(이 문제에는 변수가 없으며 답은 상수입니다)";
    /// A 3x3 matrix typed for a 4x4 one, its block wrong too; `{entries}` names them.
    WANT_4X4_BLOCK_WRONG = "This asks for the 4x4 homogeneous matrix and you typed a 3x3 one; its 3x3 block is also wrong ({entries})." / "이 문제는 4x4 동차 행렬을 묻는데 3x3 행렬을 입력했습니다. 그 3x3 블록도 틀렸습니다({entries}).";
    /// The wrong entries of a 3x3 block, as a noun phrase.
    ENTRIES = "entry {list}" / "성분 {list}" | "entries {list}" / "성분 {list}";
    /// A right 3x3 block of a 4x4 rotation.
    WANT_4X4_LINEAR = "Your 3x3 block is right, but this asks for the 4x4 homogeneous matrix: add the row and column [0, 0, 0, 1]." / "3x3 블록은 맞지만 이 문제는 4x4 동차 행렬을 묻습니다: 행과 열 [0, 0, 0, 1]을 덧붙이십시오.";
    /// A right 3x3 block of a 4x4 matrix with a translation.
    WANT_4X4_AFFINE = "Your 3x3 block is right, but this asks for the 4x4 homogeneous matrix: add the fourth row and column, with the translation." / "3x3 블록은 맞지만 이 문제는 4x4 동차 행렬을 묻습니다: 이동을 담은 넷째 행과 열을 덧붙이십시오.";
    /// An answer of another type.
    WRONG_TYPE = "The answer should be {want}; yours is {got}." / "답은 {want} 형태여야 하는데 입력한 값은 {got} 형태입니다.";
    /// An answer of another type that is a number.
    WRONG_TYPE_NUMBER = "The answer should be {want}; yours is {got} (it looks like a number)." / "답은 {want} 형태여야 하는데 입력한 값은 {got} 형태입니다(수 하나로 보입니다).";
    /// An answer of another type that is a comparison.
    WRONG_TYPE_COMPARISON = "The answer should be {want}; yours is {got} (it is a comparison; drop the '==')." / "답은 {want} 형태여야 하는데 입력한 값은 {got} 형태입니다(비교식입니다. '=='를 빼십시오).";
    /// An answer that uses a function the exercise asks the student to build; `{names}`
    /// lists them with what each computes.
    NOT_GRADED = "Not graded: this exercise asks you to build it yourself, so the answer may not use {names}. Write it out from what the lesson derives." / "채점하지 않음: 이 문제는 직접 만들어 보는 문제이므로 답에 {names}을(를) 쓸 수 없습니다. 레슨에서 유도한 대로 풀어 쓰십시오.";

    // --- Notes ---
    /// −q for a rotation.
    NEGATED_QUATERNION = "−q is the same rotation as q: both are right." / "−q는 q와 같은 회전입니다: 둘 다 정답입니다.";
    /// An answer right to its digits, with the value more exactly.
    MORE_EXACTLY = "right to the digits you typed; more exactly {value}" / "입력한 자릿수까지 맞습니다. 더 정확한 값은 {value}입니다";
    /// A formula answer right except at isolated points, where it is undefined.
    UNDEFINED_AT_POINTS = "Your formula is undefined at {points}, where the answer is defined; it agrees everywhere else (also right beside it)." / "입력한 식은 {points}에서 정의되지 않지만 답은 정의됩니다. 그 밖의 모든 곳(그 바로 옆 포함)에서는 답과 같습니다."
        | "Your formula is undefined at {points}, where the answer is defined; it agrees everywhere else (also right beside them)." / "입력한 식은 {points}에서 정의되지 않지만 답은 정의됩니다. 그 밖의 모든 곳(그 바로 옆 포함)에서는 답과 같습니다.";

    // --- The expected answer (a fault of the exercise, for its author) ---
    /// The expected formula undefined at most points.
    EXPECTED_UNDEFINED = "the expected formula is undefined at most sample points ({n} of them usable)" / "정답 식이 대부분의 표본점에서 정의되지 않습니다(쓸 수 있는 점 {n}개)";
    /// The expected answer not evaluable.
    EXPECTED_NOT_EVALUABLE = "the expected answer could not be evaluated" / "정답을 계산할 수 없습니다";
    /// An exercise's answer formula, as its fault names it.
    THE_ANSWER = "the answer" / "정답";
    /// An exercise's period formula.
    THE_PERIOD = "the period" / "주기";
    /// One of an exercise's feedback rules.
    FEEDBACK_RULE = "feedback rule {n}" / "피드백 규칙 {n}";
    /// A period that is not a positive number.
    PERIOD_NOT_POSITIVE = "must be a positive number, got {value}" / "양수여야 하는데 {value}입니다";

    // --- Diagnoses: the mistake an answer makes ---
    /// `<w, x, y, z>` for `<x, y, z, w>`.
    SCALAR_FIRST = "The components are in the order w, x, y, z; gimbal writes quaternions <x, y, z, w>, scalar last." / "성분이 w, x, y, z 순서입니다. gimbal은 사원수를 스칼라부가 마지막인 <x, y, z, w>로 씁니다.";
    /// A point where a direction is asked.
    POINT_FOR_DIRECTION = "This has w = 1, a point, where a direction is asked: a direction (a difference of two points, an axis, a velocity) has w = 0, so that translations leave it alone." / "방향을 묻는데 w = 1인 점을 썼습니다. 방향(두 점의 차, 축, 속도)은 w = 0이어서 이동 변환이 바꾸지 않습니다.";
    /// A direction where a point is asked.
    DIRECTION_FOR_POINT = "This has w = 0, a direction, where a point is asked: a point has w = 1 (a point plus a direction is a point), and only then does a translation move it." / "점을 묻는데 w = 0인 방향을 썼습니다. 점은 w = 1이며(점에 방향을 더하면 점), 그래야 이동 변환이 점을 옮깁니다.";
    /// q* for q⁻¹ of a non-unit quaternion.
    CONJUGATE_FOR_INVERSE = "This is the conjugate where the inverse is asked: q⁻¹ = q*/|q|², and this q is not a unit quaternion, so q* is |q|² times too long." / "역원을 묻는데 켤레 사원수를 썼습니다. q⁻¹ = q*/|q|²이고 이 q는 단위 사원수가 아니므로, q*는 |q|²배만큼 깁니다.";
    /// Rᵀ for R.
    ROTATION_TRANSPOSED = "This turns the other way: it is the rotation transposed (Rᵀ = R⁻¹), as if its angle had the wrong sign; each sine is on the wrong side of the diagonal." / "반대 방향으로 돕니다. 회전 행렬을 전치한 것(Rᵀ = R⁻¹)으로, 각의 부호가 틀린 것과 같습니다. 사인 성분이 대각선의 반대쪽에 있습니다.";
    /// −v for a vector.
    REVERSED_VECTOR = "This vector points the opposite way: a difference taken as start − end instead of end − start, or a cross product with its factors swapped (b × a = −(a × b))." / "이 벡터는 반대 방향을 가리킵니다. 차를 끝 − 시작 대신 시작 − 끝으로 했거나, 벡터곱의 두 인수를 바꾸었습니다(b × a = −(a × b)).";
    /// −answer.
    NEGATED = "Every sign is off: something in the work runs the other way (a difference taken the wrong way round, a factor with the wrong sign, a turn by −θ for θ)." / "모든 부호가 틀렸습니다. 계산 어딘가가 반대로 되어 있습니다(차를 거꾸로 구했거나, 부호가 틀린 인수가 있거나, θ 대신 −θ만큼 돌렸습니다).";
    /// q*.
    CONJUGATE = "This is the conjugate q* of the answer: the vector part has the wrong sign." / "답의 켤레 사원수 q*입니다: 벡터부의 부호가 반대입니다.";
    /// θ → −θ.
    SIGN = "This is the answer with every angle negated (θ → −θ): for a rotation, the signs of the sines are flipped and it turns the wrong way." / "모든 각의 부호를 바꾼 답입니다(θ → −θ): 회전이라면 사인의 부호가 반대여서 반대 방향으로 돕니다.";
    /// The inverse.
    INVERSE = "This is the inverse of the answer (for a rotation: the turn by −θ, which is also its transpose)." / "답의 역원(행렬이면 역행렬)입니다. 회전이라면 −θ만큼 도는 회전이며, 이는 전치 행렬이기도 합니다.";
    /// The transpose.
    TRANSPOSE = "This is the transpose of the answer: rows and columns are swapped." / "답의 전치 행렬입니다: 행과 열이 바뀌었습니다.";
    /// A product in reverse order.
    REVERSED_ORDER = "The factors are in the reverse order: products of matrices and of quaternions do not commute." / "곱하는 순서가 반대입니다: 행렬의 곱과 사원수의 곱은 교환법칙이 성립하지 않습니다.";
    /// θ for θ/2 or the other way.
    HALF_ANGLE = "The angle is off by a factor of 2: a quaternion turning by θ is <a sin(θ/2), cos(θ/2)>." / "각이 2배 어긋났습니다: θ만큼 회전하는 사원수는 `<a sin(θ/2), cos(θ/2)>`입니다.";
    /// Degrees used as radians.
    DEGREES_AS_RADIANS = "An angle in degrees was used as radians: write 30deg (or 30°) for 30 degrees." / "도 단위 각을 라디안으로 썼습니다: 30도는 30deg(또는 30°)로 씁니다.";
    /// Radians read as degrees.
    RADIANS_AS_DEGREES = "An angle in radians was read as degrees: drop the deg mark." / "라디안 각을 도로 읽었습니다: deg 표시를 빼십시오.";
    /// A positive multiple.
    SCALAR_MULTIPLE = "Right direction, wrong length: this is a multiple of the answer. Did you forget to normalise?" / "방향은 맞지만 길이가 다릅니다: 답의 스칼라 배입니다. 정규화를 잊었습니까?";
    /// A negative multiple.
    OPPOSITE_MULTIPLE = "This points the opposite way: it is a negative multiple of the answer. Check the order of a cross product or a difference, and a sign." / "방향이 반대입니다: 답의 음수 배입니다. 벡터곱이나 뺄셈의 순서와 부호를 확인하십시오.";
}
