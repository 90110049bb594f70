import pytest

from dialoguestl.dialogue import AnswerError, OracleUser, Question, ScriptedUser, TerminalUser, parse_answer
from dialoguestl.dialogue.users import NO_LIMIT, NOT_APPLICABLE
from dialoguestl.domain import load_domain
from dialoguestl.stl import parse

TARGET = parse("F[0,12](lampOn U[0,8] itemOnRobot(purpleCube))")


@pytest.fixture(scope="module")
def oracle():
    return OracleUser(TARGET, load_domain("paper"), {"lamp": "off"})


def test_order_from_nesting(oracle):
    lamp, cube = parse("lampOn"), parse("itemOnRobot(purpleCube)")
    assert oracle.ask(Question("order", "?", first=lamp, second=cube)) is True
    assert oracle.ask(Question("order", "?", first=cube, second=lamp)) is False


def test_time_from_the_operator_asked_about(oracle):
    assert oracle.ask(Question("time", "?", role="task", operator="F", operand=TARGET.arg)) == 12
    until = parse("lampOn U[0,t] itemOnRobot(purpleCube)")
    assert oracle.ask(Question("time", "?", operator="U", operand=until)) == 8
    # Nothing of the kind in the target: no delay.
    assert oracle.ask(Question("time", "?", operator="F", operand=parse("itemOnRobot(purpleCube)"))) == 0


def test_argument_and_paraphrase_and_label(oracle):
    assert oracle.ask(Question("argument", "?", atom="itemOnRobot", position=0)) == "purpleCube"
    phrase = oracle.ask(Question("paraphrase", "?", grounded=(parse("lampOn"),)))
    assert phrase == "the robot holds the purple cube"
    everything = (parse("lampOn"), parse("itemOnRobot(purpleCube)"))
    assert oracle.ask(Question("paraphrase", "?", grounded=everything)) == NOT_APPLICABLE  # "yeah": not the task
    good = ("up", "up", "left", "up", "up", "left", "up", "left", "lampOn", "right", "right", "right", "right", "pick:purpleCube")
    assert oracle.ask(Question("label", "?", demo=good)) is True
    lamp_off_again = good[:9] + ("lampOff",) + good[9:]
    assert oracle.ask(Question("label", "?", demo=lamp_off_again)) is False


def test_parse_answer():
    order = Question("order", "?")
    assert parse_answer(order, "Yes") is True and parse_answer(order, "n") is False
    with pytest.raises(AnswerError, match="yes or no"):
        parse_answer(order, "maybe")
    assert parse_answer(Question("time", "?"), "12 seconds") == 12
    with pytest.raises(AnswerError, match="whole number"):
        parse_answer(Question("time", "?"), "soon")
    for not_ascii in ("²", "١٢", "１２"):  # digits to str.isdigit, not to int()
        with pytest.raises(AnswerError, match="whole number"):
            parse_answer(Question("time", "?"), not_ascii)
    with pytest.raises(AnswerError, match="at most 100,000 seconds"):
        parse_answer(Question("time", "?"), "9" * 11)
    for too_long in ("9" * 13, "9" * 500):  # a whole number, only too large: say so
        with pytest.raises(AnswerError, match="at most 100,000 seconds"):
            parse_answer(Question("time", "?"), too_long)
    assert parse_answer(Question("time", "?"), "7 s") == 7
    which = Question("argument", "?", choices=("purpleCube", "greenCube"), choice_names=("purple cube", "green cube"))
    assert parse_answer(which, "green") == "greenCube"
    with pytest.raises(AnswerError, match="purple cube, green cube"):
        parse_answer(which, "red")
    unclear = Question("paraphrase", "?")
    assert parse_answer(unclear, " the lamp is on ") == "the lamp is on"
    assert parse_answer(unclear, "Not part of the task.") == NOT_APPLICABLE


def test_terminal_asks_again_with_a_hint():
    answers = iter(["soon", "twelve", "12"])
    shown = []
    user = TerminalUser(read=lambda prompt: next(answers), write=shown.append)
    assert user.ask(Question("time", "Within how many seconds?")) == 12
    assert shown == ["  (please give a whole number of seconds, e.g. 10 (or 'no limit', or 'does not apply'))"] * 2


def test_scripted_answers_in_order(tmp_path):
    path = tmp_path / "answers.json"
    path.write_text('["12", 8, true]')
    user = ScriptedUser.from_file(path)
    assert user.ask(Question("time", "?")) == 12
    assert user.ask(Question("time", "?")) == 8
    assert user.ask(Question("order", "?")) is True
    with pytest.raises(AnswerError, match="no answer left"):
        user.ask(Question("time", "?"))


def test_a_scripted_answer_that_does_not_fit_is_named_not_skipped(tmp_path):
    path = tmp_path / "answers.json"
    path.write_text('["12", "soon", "8"]')
    user = ScriptedUser.from_file(path)
    assert user.ask(Question("time", "Within how many seconds?")) == 12
    with pytest.raises(AnswerError, match=r"answer 2 \('soon'\) to: Within how many seconds\? — please give a whole"):
        user.ask(Question("time", "Within how many seconds?"))


def test_the_oracle_says_when_a_time_question_does_not_fit_its_task():
    world = load_domain("paper")
    oracle = OracleUser(parse("F[0,10]((fireOn -> F[0,5](fireOff)) & (fireOff -> F[0,5](itemOnRobot(key))))"), world)
    either = parse("fireOff | itemOnRobot(key)")  # a reading with one consequence for both
    assert oracle.ask(Question("time", "?", operator="F", operand=either)) == NOT_APPLICABLE
    assert oracle.ask(Question("time", "?", operator="G", operand=parse("fireOff"))) == NOT_APPLICABLE
    assert oracle.ask(Question("time", "?", operator="F", operand=parse("fireOff"))) == 5
    same_time = OracleUser(parse("F[0,5](fireOff & itemOnRobot(key))"), world)
    assert same_time.ask(Question("time", "?", operator="F", operand=parse("itemOnRobot(key)"))) == 0
    open_ended = OracleUser(parse("F[0,inf](itemOnRobot(key))"), world)
    assert open_ended.ask(Question("time", "?", role="task", operator="F", operand=parse("F[0,t](itemOnRobot(key))",
                                                                                        parameters={"t"}))) == NO_LIMIT


def test_no_limit_and_does_not_apply_are_answers_to_a_time_question():
    time = Question("time", "Within how many seconds?")
    for text in ("no limit", "Any time", "whenever", "no time limit."):
        assert parse_answer(time, text) == NO_LIMIT
    for text in ("does not apply", "Doesn't apply", "n/a", "not applicable"):
        assert parse_answer(time, text) == NOT_APPLICABLE


def test_the_oracle_knows_the_worlds_opposites():
    # the target says "not open"; a question about "closed" is about the same thing
    oracle = OracleUser(parse("F[0,20](chargerPlugged) & G[0,100](!doorOpen)"), load_domain("paper"))
    asked = Question("time", "?", operator="G", operand=parse("doorClosed"))
    assert oracle.ask(asked) == 100
    assert oracle.ask(Question("time", "?", operator="G", operand=parse("lampOff"))) == NOT_APPLICABLE


def test_a_reading_is_chosen_by_its_number_its_words_or_none():
    from dialoguestl.dialogue.users import NOT_APPLICABLE, OracleUser
    from dialoguestl.domain import load_domain
    from dialoguestl.stl import parse

    which = Question("reading", "Which of these do you mean?",
                     choices=("F[0,inf](robotIn(blue))", "F[0,inf](robotIn(green))", NOT_APPLICABLE),
                     choice_names=("Eventually the robot is in the blue room.",
                                   "Eventually the robot is in the green room.", "none of these"))
    assert parse_answer(which, "2") == "F[0,inf](robotIn(green))"
    assert parse_answer(which, "eventually the robot is in the blue room") == "F[0,inf](robotIn(blue))"
    assert parse_answer(which, "F[0,inf](robotIn(green))") == "F[0,inf](robotIn(green))"  # the page's button
    assert parse_answer(which, "none of these") == NOT_APPLICABLE
    with pytest.raises(AnswerError, match="please choose one of 1 to 3: 1. Eventually the robot is in the blue"):
        parse_answer(which, "7")
    cleanup = load_domain("cleanup")
    assert OracleUser(parse("F(robotIn(green))"), cleanup).ask(which) == "F[0,inf](robotIn(green))"
    assert OracleUser(parse("F(robotIn(red))"), cleanup).ask(which) == NOT_APPLICABLE
