//! The expression language's words: why a typed expression does not parse or evaluate,
//! with its did-you-mean suggestions and notes, shown under the answer with a caret.

crate::text::catalogue! {
    // --- Reading the characters (lexer) ---
    /// An input over the size limit.
    INPUT_TOO_LONG = "the input is too long ({bytes} bytes; at most {max})" / "입력이 너무 깁니다({bytes}바이트, 최대 {max}바이트)";
    /// A superscript that is not a whole number or n.
    NOT_AN_EXPONENT = "'{text}' is not an exponent: write a whole number or n as a superscript (x², y⁻¹, xⁿ), or use '^'" / "'{text}'은(는) 지수가 아닙니다: 위첨자로는 정수나 n만 씁니다(x², y⁻¹, xⁿ). 아니면 '^'를 쓰십시오";
    /// A lone `!`.
    BANG = "'!' is not an operator here; write '!=' for 'differs from'" / "'!'는 여기서 연산자가 아닙니다. '다르다'는 '!='로 씁니다";
    /// `===`.
    TRIPLE_EQUALS = "'===' is not an operator here; write '==' (or '=') to compare" / "'==='는 연산자가 아닙니다. 비교는 '=='(또는 '=')로 씁니다";
    /// A `°` not after a number.
    DEGREE_SIGN = "a degree sign '°' goes right after a number, as in 30°" / "도 기호 '°'는 30°처럼 숫자 바로 뒤에 씁니다";
    /// A character the language does not know; `{shown}` names it.
    UNEXPECTED_CHARACTER = "unexpected character {shown}" / "알 수 없는 문자 {shown}";
    /// A full-width form of an ASCII character, named in an unexpected-character message.
    FULL_WIDTH = "'{c}' (full-width; type '{ascii}' instead)" / "'{c}'(전각 문자입니다. 대신 '{ascii}'를 입력하십시오)";
    /// Hangul typed because the keyboard is still in Korean mode.
    HANGUL_TYPED = "'{c}': the keyboard is typing Hangul; switch to English input (한/영) and type it again" / "'{c}': 키보드가 한글 입력 상태입니다. 한/영 키로 영문 입력으로 바꾸고 다시 입력하십시오";
    /// `1e` without exponent digits.
    EXPONENT_WITHOUT_DIGITS = "{text} is not a number: the exponent after 'e' has no digits (as in 1e3)" / "{text}은(는) 수가 아닙니다: 'e' 뒤의 지수에 숫자가 없습니다(1e3처럼 씁니다)";
    /// `1e5.5`.
    EXPONENT_NOT_WHOLE = "{text} is not a number: an exponent is a whole number" / "{text}은(는) 수가 아닙니다: 지수는 정수입니다";
    /// `1.2.3`.
    TWO_DECIMAL_POINTS = "{text} is not a number: it has more than one decimal point" / "{text}은(는) 수가 아닙니다: 소수점이 둘 이상입니다";
    /// A number that does not read.
    NOT_A_NUMBER = "{text} is not a number" / "{text}은(는) 수가 아닙니다";
    /// A number beyond the floating-point range.
    NUMBER_TOO_LARGE = "the number {text} is too large" / "수 {text}이(가) 너무 큽니다";
    /// A superscript token, as a message names it.
    EXPONENT_TOKEN = "the exponent '{text}'" / "지수 '{text}'";

    // --- Reading the expression (parser) ---
    /// Nothing typed.
    INPUT_EMPTY = "the input is empty" / "입력이 비어 있습니다";
    /// `sin x`.
    MISSING_PARENTHESES = "missing parentheses? '{name}' is a function: write {name}({arg})" / "괄호가 빠졌습니까? '{name}'은(는) 함수입니다: {name}({arg})로 씁니다";
    /// `30 deg`.
    DEGREES_WITH_SPACE = "for degrees write {n}deg, with no space before 'deg'" / "도 단위는 {n}deg처럼 'deg' 앞에 빈칸 없이 씁니다";
    /// Two operands side by side.
    MISSING_STAR = "missing `*`? {before} is followed directly by {after}" / "`*`가 빠졌습니까? {before} 바로 뒤에 {after}이(가) 옵니다";
    /// Two operands side by side in a list.
    MISSING_STAR_OR_COMMA = "missing `*` or ','? {before} is followed directly by {after}" / "`*`나 ','가 빠졌습니까? {before} 바로 뒤에 {after}이(가) 옵니다";
    /// Brackets nested beyond the limit.
    NESTED_TOO_DEEPLY = "the expression is nested too deeply (more than {max} levels)" / "식이 너무 깊이 중첩되어 있습니다({max}단계 초과)";
    /// Operators chained beyond the limit.
    CHAINED_TOO_LONG = "the expression is too long: more than {max} operations chained or nested" / "식이 너무 깁니다: 이어지거나 중첩된 연산이 {max}개를 넘습니다";
    /// `x ² ²` and the like: a postfix mark after a complete expression.
    CANNOT_FOLLOW = "{mark} cannot follow {before} here: put what it applies to in parentheses" / "{mark}은(는) 여기서 {before} 뒤에 올 수 없습니다: 적용할 대상을 괄호로 묶으십시오";
    /// A `)` without its `(`.
    UNMATCHED_PAREN = "unmatched ')'" / "짝이 없는 ')'";
    /// A `]` without its `[`.
    UNMATCHED_BRACKET = "unmatched ']'" / "짝이 없는 ']'";
    /// A comma after a complete expression.
    COMMA_OUTSIDE_BRACKETS = "unexpected ',': write a vector in brackets, as [1, 2, 3]" / "예상하지 못한 ',': 벡터는 [1, 2, 3]처럼 대괄호로 씁니다";
    /// A token where none is expected; `{what}` names it.
    UNEXPECTED = "unexpected {what}" / "예상하지 못한 {what}";
    /// `a < b < c`.
    CHAINED_COMPARISON = "'{op}' cannot be chained; compare two sides only" / "'{op}'는 이어 쓸 수 없습니다. 두 변만 비교하십시오";
    /// `|a − |b||`.
    BAR_INSIDE_BARS = "a bar inside bars: put the inner pair in parentheses, as |a − (|b|)|" / "막대 안에 막대가 있습니다: |a − (|b|)|처럼 안쪽 쌍을 괄호로 묶으십시오";
    /// An operator with nothing after it; `{what}` names the operator.
    MISSING_OPERAND_AFTER = "missing operand after {what}" / "{what} 뒤에 피연산자가 없습니다";
    /// What a missing operand follows when the operator is not known.
    OPERATOR = "operator" / "연산자";
    /// `√x²`.
    ROOT_READS_TWO_WAYS = "'√{x}{mark}' reads two ways: write √({x}{mark}) or (√{x}){mark}" / "'√{x}{mark}'는 두 가지로 읽힙니다: √({x}{mark}) 또는 (√{x}){mark} 중 하나로 쓰십시오";
    /// `v.` with no component.
    COMPONENT_NAME_EXPECTED = "expected a component name after '.' (x, y, z or w)" / "'.' 뒤에는 성분 이름(x, y, z, w)이 와야 합니다";
    /// `||v||`.
    ONE_BAR_EACH_SIDE = "for a length write |v| or ‖v‖ (or norm(v)), with one bar on each side" / "길이는 |v| 또는 ‖v‖(또는 `norm(v)`)처럼 양쪽에 막대를 하나씩 씁니다";
    /// A bar never closed.
    UNCLOSED_BAR = "unclosed {bar}: missing its closing {bar}" / "{bar}이(가) 닫히지 않았습니다: 닫는 {bar}이(가) 없습니다";
    /// A bar closed by something else.
    UNCLOSED_BAR_FOUND = "unclosed {bar}: expected {bar}, found {found}" / "{bar}이(가) 닫히지 않았습니다: {bar}이(가) 올 자리에 {found}이(가) 있습니다";
    /// The input ends inside an expression.
    ENDS_TOO_EARLY = "the expression ends too early" / "식이 너무 일찍 끝납니다";
    /// `()`.
    EMPTY_PARENTHESES = "empty parentheses" / "빈 괄호";
    /// A bracket or parenthesis never closed; `{open}` and `{close}` name them.
    UNCLOSED = "unclosed {open}: missing {close}" / "{open}이(가) 닫히지 않았습니다: {close}이(가) 없습니다";
    /// A parenthesis closed by something else.
    UNCLOSED_FOUND = "unclosed {open}: expected {close}, found {found}" / "{open}이(가) 닫히지 않았습니다: {close}이(가) 올 자리에 {found}이(가) 있습니다";
    /// `(1, 2)`.
    COMMA_IN_PARENTHESES = "unexpected ',' inside '( )': write a vector in brackets, as [1, 2, 3]" / "'( )' 안의 ',': 벡터는 [1, 2, 3]처럼 대괄호로 씁니다";
    /// `[]`.
    EMPTY_VECTOR = "an empty vector '[]'" / "빈 벡터 '[]'";
    /// A comma where an operand should be.
    UNEXPECTED_COMMA = "unexpected ','" / "예상하지 못한 ','";
    /// An operator with nothing before it.
    MISSING_OPERAND_BEFORE = "missing operand before {what}" / "{what} 앞에 피연산자가 없습니다";
    /// `[1, , 2]`, `[1, 2, ]`.
    MISSING_ITEM_BEFORE = "missing item before {what}" / "{what} 앞에 항목이 없습니다";
    /// Something in a list that is not an item.
    UNEXPECTED_ITEM = "unexpected item" / "예상하지 못한 항목";
    /// A list item followed by something other than `,` or the closing bracket.
    COMMA_OR_CLOSE_EXPECTED = "expected ',' or {close}, found {found}" / "',' 또는 {close}이(가) 올 자리에 {found}이(가) 있습니다";

    // --- Evaluating (names) ---
    /// An operator whose result overflows.
    OVERFLOW_OPERATOR = "'{op}' gives a result too large to represent" / "'{op}'의 결과가 너무 커서 나타낼 수 없습니다";
    /// A function whose result overflows.
    OVERFLOW_FUNCTION = "{name} gives a result too large to represent" / "{name}의 결과가 너무 커서 나타낼 수 없습니다";
    /// Any other overflow.
    OVERFLOW = "the result is too large to represent" / "결과가 너무 커서 나타낼 수 없습니다";
    /// A function name used as a variable.
    IS_A_FUNCTION = "'{name}' is a function: write {name}(…)" / "'{name}'은(는) 함수입니다: {name}(…)로 씁니다";
    /// An unknown variable.
    UNDEFINED_VARIABLE = "variable {name} is not defined here" / "변수 {name}은(는) 여기서 정의되어 있지 않습니다";
    /// An unknown variable that reads as known ones written together.
    UNDEFINED_VARIABLE_SPLIT = "variable {name} is not defined here — did you mean {parts}? (names are never split: write the `*`)" / "변수 {name}은(는) 여기서 정의되어 있지 않습니다 — {parts}을(를) 뜻했습니까? (이름은 나누어 읽지 않으니 `*`를 쓰십시오)";
    /// An unknown variable close to a known one.
    UNDEFINED_VARIABLE_NEAR = "variable {name} is not defined here — did you mean {near}?" / "변수 {name}은(는) 여기서 정의되어 있지 않습니다 — {near}을(를) 뜻했습니까?";
    /// An unknown variable, with the names there are.
    UNDEFINED_VARIABLE_LIST = "variable {name} is not defined here (the variables here are {names})" / "변수 {name}은(는) 여기서 정의되어 있지 않습니다(여기서 쓸 수 있는 변수: {names})";
    /// A variable called like a function.
    NOT_A_FUNCTION = "'{name}' is a variable, not a function: missing `*`? write {name} * (…)" / "'{name}'은(는) 함수가 아니라 변수입니다: `*`가 빠졌습니까? {name} * (…)로 씁니다";
    /// An unknown function.
    UNKNOWN_FUNCTION = "unknown function {name}" / "알 수 없는 함수 {name}";
    /// An unknown function close to a known one.
    UNKNOWN_FUNCTION_NEAR = "unknown function {name} — did you mean {near}?" / "알 수 없는 함수 {name} — {near}을(를) 뜻했습니까?";
    /// A function called with a wrong number of arguments; the count is the last one it takes.
    ARGUMENT_COUNT = "{name} takes {takes} argument, got {got} ({signature})" / "{name}의 인수는 {takes}개인데 {got}개가 주어졌습니다({signature})"
        | "{name} takes {takes} arguments, got {got} ({signature})" / "{name}의 인수는 {takes}개인데 {got}개가 주어졌습니다({signature})";
    /// A function's only argument of a wrong type.
    ARGUMENT_TYPE = "{name} expects {wanted}, got {got}" / "{name}은(는) {wanted}을(를) 받는데 {got}이(가) 주어졌습니다";
    /// One argument of several of a wrong type.
    ARGUMENT_TYPE_AT = "{name} expects {wanted} as argument {pos}, got {got}" / "{name}은(는) {pos}번째 인수로 {wanted}을(를) 받는데 {got}이(가) 주어졌습니다";
    /// Between the last two of a list of alternatives.
    OR = "{a} or {b}" / "{a} 또는 {b}";
    /// What a function wants when no overload says.
    SOMETHING_ELSE = "something else" / "다른 값";

    // --- Evaluating (vectors and matrices) ---
    /// `[[1, 2, 3], [4, 5]]`.
    ROWS_DIFFER = "matrix rows differ in length (row 1 has {n} entries, row {k} has {m})" / "행렬의 행 길이가 다릅니다(1행은 성분 {n}개, {k}행은 {m}개)";
    /// A matrix of another size.
    MATRIX_SIZE = "a matrix is 3x3 or 4x4; this one is {rows}x{cols}" / "행렬은 3x3 또는 4x4입니다. 이 행렬은 {rows}x{cols}입니다";
    /// A vector of another length.
    VECTOR_SIZE = "a vector has 3 or 4 entries; this one has {n}" / "벡터의 성분은 3개 또는 4개입니다. 이 벡터는 {n}개입니다";
    /// A list entry of a wrong type.
    ENTRY_TYPE = "the entries of a vector are numbers and the rows of a matrix are vectors of one length; entry {k} is {ty}" / "벡터의 성분은 수이고 행렬의 행은 길이가 같은 벡터입니다. {k}번째 항목은 {ty}입니다";
    /// `.q`.
    UNKNOWN_COMPONENT = "unknown component {name} (use .x, .y, .z or .w)" / "알 수 없는 성분 {name}(.x, .y, .z, .w 중 하나를 쓰십시오)";
    /// `.w` of a vec3.
    NO_SUCH_COMPONENT = "{ty} has no component .{field}" / "{ty}에는 성분 .{field}이(가) 없습니다";

    // --- Evaluating (operators) ---
    /// `-(a == b)`.
    NEGATE_BOOL = "cannot negate a bool" / "참/거짓 값은 부호를 바꿀 수 없습니다";
    /// `a + b` of two types that do not add.
    CANNOT_ADD = "cannot add {a} and {b}" / "{a}에 {b}을(를) 더할 수 없습니다";
    /// `a - b` of two types that do not subtract.
    CANNOT_SUBTRACT = "cannot subtract {b} from {a}" / "{a}에서 {b}을(를) 뺄 수 없습니다";
    /// A product with a bool.
    MULTIPLY_BOOL = "cannot multiply a bool" / "참/거짓 값은 곱할 수 없습니다";
    /// `M * v` of a 4x4 matrix and a 3-vector.
    MAT4_TIMES_VEC3 = "a mat4 multiplies a vec4: write point(x, y, z) or vector(x, y, z)" / "4x4 행렬에는 4차원 벡터를 곱합니다: `point(x, y, z)`나 `vector(x, y, z)`로 쓰십시오";
    /// `M * v` of a 3x3 matrix and a 4-vector.
    MAT3_TIMES_VEC4 = "a mat3 multiplies a vec3 (use vec3(v) to drop w)" / "3x3 행렬에는 3차원 벡터를 곱합니다(`vec3(v)`로 w를 떼어 내십시오)";
    /// A product of matrices of two sizes.
    SIZES_DIFFER = "cannot multiply {a} by {b}: the sizes differ (use mat4(M) or mat3(M))" / "{a}에 {b}을(를) 곱할 수 없습니다: 크기가 다릅니다(`mat4(M)`이나 `mat3(M)`을 쓰십시오)";
    /// A product of two vectors.
    TWO_VECTORS = "cannot multiply two vectors: use dot(a, b) or cross(a, b)" / "두 벡터는 곱할 수 없습니다: `dot(a, b)`나 `cross(a, b)`를 쓰십시오";
    /// `q * v`.
    QUAT_TIMES_VECTOR = "to turn a vector by a quaternion, write rotate(q, v)" / "사원수로 벡터를 회전하려면 `rotate(q, v)`로 씁니다";
    /// An undefined name read as a defined one with its subscript (`θx` → θ_x) or as a
    /// product of single-letter names (`xz` → x·z), shown with the echo.
    NAME_READ_AS = "'{typed}' is read as {read}" / "'{typed}'은(는) {read}(으)로 읽습니다";
    /// `a·b` of two things that have no dot product, neither of them a number.
    DOT_OPERANDS = "'·' is the dot product of two vectors or two quaternions (or a product with a number), not of {a} and {b}; for another product write *" / "'·'는 두 벡터나 두 사원수의 내적(또는 수와의 곱)입니다. {a}와(과) {b}의 내적은 없습니다. 다른 곱은 *로 씁니다";
    /// `a×b` of two things that have no cross product, neither of them a number.
    CROSS_OPERANDS = "'×' is the cross product of two 3-vectors (or a product with a number), not of {a} and {b}; for another product write *" / "'×'는 두 3차원 벡터의 벡터곱(또는 수와의 곱)입니다. {a}와(과) {b}의 벡터곱은 없습니다. 다른 곱은 *로 씁니다";
    /// Any other product that is not defined.
    CANNOT_MULTIPLY = "cannot multiply {a} by {b}" / "{a}에 {b}을(를) 곱할 수 없습니다";
    /// `x / 0`.
    DIVISION_BY_ZERO = "division by zero" / "0으로 나누었습니다";
    /// A bool divided.
    DIVIDE_BOOL = "cannot divide a bool" / "참/거짓 값은 나눌 수 없습니다";
    /// A division by something other than a number.
    CANNOT_DIVIDE = "cannot divide {a} by {b}: only division by a number is defined" / "{a}을(를) {b}(으)로 나눌 수 없습니다: 수로 나누는 것만 정의됩니다";
    /// `==` of two types.
    CANNOT_COMPARE = "cannot compare {a} with {b}" / "{a}와(과) {b}은(는) 비교할 수 없습니다";
    /// `<` of non-numbers.
    COMPARES_NUMBERS = "'{op}' compares two numbers, not {a} and {b}" / "'{op}'는 두 수를 비교합니다. {a}와(과) {b}은(는) 비교할 수 없습니다";
    /// `x ^ v`.
    EXPONENT_TYPE = "the exponent of '^' is a number, got {ty}" / "'^'의 지수는 수여야 하는데 {ty}이(가) 주어졌습니다";
    /// `(-8) ^ 0.5`.
    NEGATIVE_FRACTIONAL_POWER = "'^': a negative number to a fractional power is undefined" / "'^': 음수의 분수 거듭제곱은 정의되지 않습니다";
    /// `0 ^ -1`.
    ZERO_NEGATIVE_POWER = "division by zero (0 to a negative power)" / "0으로 나누었습니다(0의 음수 거듭제곱)";
    /// A power of a vector or a bool.
    CANNOT_RAISE = "cannot raise {ty} to a power" / "{ty}은(는) 거듭제곱할 수 없습니다";
    /// A matrix or quaternion to a fractional or huge power.
    WHOLE_POWER_ONLY = "{ty} can only be raised to a whole power between -{max} and {max}" / "{ty}은(는) -{max}부터 {max}까지의 정수로만 거듭제곱할 수 있습니다";

    // --- The types of values and of parameters, as messages name them ---
    /// A number.
    TYPE_SCALAR = "a scalar" / "스칼라";
    /// A 3-vector.
    TYPE_VEC3 = "a vec3" / "3차원 벡터";
    /// A 4-vector.
    TYPE_VEC4 = "a vec4" / "4차원 벡터";
    /// A 3x3 matrix.
    TYPE_MAT3 = "a mat3" / "3x3 행렬";
    /// A 4x4 matrix.
    TYPE_MAT4 = "a mat4" / "4x4 행렬";
    /// A quaternion.
    TYPE_QUAT = "a quat" / "사원수";
    /// A comparison's value.
    TYPE_BOOL = "a bool" / "참/거짓 값";
    /// A parameter taking an angle.
    PARAM_ANGLE = "an angle" / "각도";
    /// A parameter taking a number.
    PARAM_NUMBER = "a number" / "수";
    /// A parameter taking an axis.
    PARAM_AXIS = "an axis (vec3)" / "축(3차원 벡터)";
    /// A parameter taking a point as a 3-vector.
    PARAM_POINT3 = "a point (vec3)" / "점(3차원 벡터)";
    /// A parameter taking a point as a 4-vector.
    PARAM_POINT4 = "a point (vec4)" / "점(4차원 벡터)";

    // --- Notes on an expression that evaluates ---
    /// A bare whole number as an angle.
    READ_AS_RADIANS = "{text} is read as radians; did you mean {text}deg?" / "{text}은(는) 라디안으로 읽습니다. {text}deg를 뜻했습니까?";

    // --- The math layer's errors, as a function's result names them ---
    /// A direction of zero length.
    MATH_ZERO_VECTOR = "{what} is a zero vector, so it has no direction" / "{what}: 영벡터라서 방향이 없습니다";
    /// The zero quaternion asked for an inverse, a direction, an axis.
    MATH_ZERO_QUATERNION = "the zero quaternion <0, 0, 0, 0> has no {what}" / "영 사원수 <0, 0, 0, 0>에는 {what}이(가) 없습니다";
    /// A singular matrix; `{det}` says how.
    MATH_SINGULAR = "the matrix is singular ({det}), so it has no inverse" / "특이 행렬이라서({det}) 역행렬이 없습니다";
    /// A singular matrix's determinant.
    MATH_DETERMINANT = "determinant {x}" / "행렬식 {x}";
    /// A singular matrix with huge entries.
    MATH_DETERMINANT_RELATIVE = "its determinant is zero relative to the size of its entries" / "성분의 크기에 비해 행렬식이 0입니다";
    /// A zero scale factor.
    MATH_ZERO_SCALE = "scale factor {axis} is zero (or too close to zero to invert), so the scale cannot be undone" / "크기 변환 계수 {axis}이(가) 0이어서(또는 역수를 구할 수 없을 만큼 0에 가까워서) 크기 변환을 되돌릴 수 없습니다";
    /// The identity's axis.
    MATH_IDENTITY_NO_AXIS = "the identity rotation has no axis (every axis works for angle 0)" / "항등 회전에는 회전축이 없습니다(회전각 0에는 어느 축이든 맞습니다)";
    /// `log` of a quaternion that is not unit.
    MATH_NOT_UNIT = "log needs a unit quaternion, but |q| = {norm}; normalise it first" / "로그는 단위 사원수에만 정의되는데 |q| = {norm}입니다. 먼저 정규화하십시오";
    /// `log(−1)`.
    MATH_LOG_OF_MINUS_ONE = "log of <0, 0, 0, −1> is not unique: <a π, 0> works for every unit axis a" / "<0, 0, 0, −1>의 로그는 하나로 정해지지 않습니다: 모든 단위 축 a에 대해 <a π, 0>이 됩니다";
    /// A matrix that is not a rotation.
    MATH_NOT_ROTATION = "the matrix is not a rotation (its columns are not orthonormal with det 1)" / "회전 행렬이 아닙니다(열이 정규 직교이고 행렬식이 1이어야 합니다)";
    /// SLERP of q and −q.
    MATH_ANTIPODAL_KEYS = "the keys are antipodal (q1·q2 = {dot}): SLERP has no unique path; negate one key or use slerp_short" / "두 키가 정반대입니다(q1·q2 = {dot}): SLERP 경로가 하나로 정해지지 않습니다. 키 하나의 부호를 바꾸거나 `slerp_short`를 쓰십시오";
    /// Too few keys for a method.
    MATH_TOO_FEW_KEYS = "{method} needs at least {needed} key orientations, but there are {got}" / "{method}에는 키 자세가 {needed}개 이상 필요한데 {got}개뿐입니다";
    /// Neighbouring keys q and −q.
    MATH_ANTIPODAL_NEIGHBOURS = "keys {index} and {next} are antipodal (q·q' = {dot}): the same rotation, with no shorter way between them (LERP passes through zero, SLERP has no unique arc); negate one or enforce the shortest path" / "{index}번 키와 {next}번 키가 정반대입니다(q·q' = {dot}): 같은 회전이라 둘 사이에 더 짧은 길이 없습니다(LERP는 0을 지나고 SLERP는 호가 하나로 정해지지 않습니다). 하나의 부호를 바꾸거나 최단 경로를 강제하십시오";
    /// A NaN or infinity.
    MATH_NOT_FINITE = "{what} is not a finite number" / "{what}: 유한한 수가 아닙니다";
    /// No keys at all.
    MATH_NO_KEYS = "an interpolation needs at least one key orientation" / "보간에는 키 자세가 하나 이상 필요합니다";
    /// The shear at a pole of cot.
    MATH_SHEAR_UNDEFINED = "H_xy(θ) is undefined at θ = {deg}° (cot θ has a pole where sin θ = 0): the shear is infinite" / "H_xy(θ)는 θ = {deg}°에서 정의되지 않습니다(`sin θ = 0`인 곳에서 `cot θ`는 극을 가집니다): 밀림이 무한대입니다";
    /// tan or cot at a pole.
    MATH_POLE = "{function} θ is undefined at θ = {deg}° ({zero} = 0, a pole)" / "{function} θ는 θ = {deg}°에서 정의되지 않습니다({zero} = 0인 극)";
    /// The nouns the math layer names its inputs by.
    NOUN_AXIS_OF_TWO_POINTS = "the axis p1 − p0 (the two points are the same)" / "축 p1 − p0(두 점이 같습니다)";
    /// A rotation axis, with its article.
    NOUN_THE_ROTATION_AXIS = "the rotation axis" / "회전축";
    /// A rotation axis.
    NOUN_ROTATION_AXIS = "rotation axis" / "회전축";
    /// A matrix entry.
    NOUN_MATRIX_ENTRY = "an entry of the matrix" / "행렬의 성분";
    /// An entry of an inverse.
    NOUN_INVERSE_ENTRY = "an entry of the inverse" / "역행렬의 성분";
    /// What normalising needs.
    NOUN_DIRECTION_TO_NORMALISE = "direction to normalise" / "정규화할 방향";
    /// An inverse.
    NOUN_INVERSE = "inverse" / "역원";
    /// A rotation matrix.
    NOUN_ROTATION_MATRIX = "rotation matrix" / "회전 행렬";
    /// The parameter of an interpolation.
    NOUN_INTERPOLATION_PARAMETER = "the interpolation parameter" / "보간 매개변수";
    /// A key of an interpolation.
    NOUN_KEY_ORIENTATION = "a key orientation" / "키 자세";
    /// An orientation.
    NOUN_ORIENTATION = "orientation" / "자세";
    /// A vector.
    NOUN_THE_VECTOR = "the vector" / "벡터";
    /// An axis direction.
    NOUN_AXIS_DIRECTION = "the axis direction" / "축 방향";

    // --- The function table's own errors ---
    /// A function outside its domain; `{why}` says what it needs.
    DOMAIN = "{name} of {x} is undefined ({why})" / "{x}에서 {name}은(는) 정의되지 않습니다({why})";
    /// asin and acos.
    NEEDS_UNIT_INTERVAL = "it needs a number in [-1, 1]" / "[-1, 1] 범위의 수가 필요합니다";
    /// sqrt.
    NEEDS_NON_NEGATIVE = "it needs a number ≥ 0" / "0 이상의 수가 필요합니다";
    /// log of a number.
    NEEDS_POSITIVE = "it needs a number > 0" / "0보다 큰 수가 필요합니다";
    /// `identity(5)`.
    IDENTITY_SIZE = "identity(n) needs n = 3 or 4, got {n}" / "`identity(n)`의 n은 3 또는 4여야 하는데 {n}이(가) 주어졌습니다";
    /// `entry(M, 0, 1)`.
    ROW_INDEX = "the row must be a whole number from 1 to {n}, got {k}" / "행 번호는 1부터 {n}까지의 정수여야 하는데 {k}이(가) 주어졌습니다";
    /// `entry(M, 1, 9)`.
    COLUMN_INDEX = "the column must be a whole number from 1 to {n}, got {k}" / "열 번호는 1부터 {n}까지의 정수여야 하는데 {k}이(가) 주어졌습니다";
    /// `inverse(0)`.
    ZERO_HAS_NO_INVERSE = "0 has no inverse (1/0)" / "0에는 역원이 없습니다(1/0)";
}
