import pytest

from dialoguestl.dialogue import OracleUser, ScriptedUser, Session, SessionError
from dialoguestl.domain import DemoError, load_benchmark, load_domain
from dialoguestl.rl.planner import plan
from dialoguestl.stl import canonical, parse
from dialoguestl.synth import Candidate


@pytest.fixture(scope="module")
def paper_tasks(paper_tasks_file):
    return load_benchmark(paper_tasks_file)


def _learn(benchmark, task, sentence, user=None):
    user = user or OracleUser(task.target, benchmark.domain, task.overrides)
    return Session(benchmark.domain, sentence, task.positives, user, task.negatives, task.overrides).run()


def test_every_pre_paraphrase_sentence_gives_its_target(paper_tasks):
    wrong = []
    for task in paper_tasks.tasks:
        result = _learn(paper_tasks, task, task.sentences[0])
        if canonical(result.formula) != canonical(task.target):
            wrong.append((task.id, str(result.formula)))
        assert result.english.endswith(".")
    assert wrong == []


def test_questions_and_english(paper_tasks):
    task = next(t for t in paper_tasks.tasks if t.id == "task_4")
    result = _learn(paper_tasks, task, task.sentences[0])
    assert [e.question.text for e in result.exchanges] == [
        "Within how many seconds should the task be done?",
        "How many seconds after 'the door is open' may it take until 'the robot is plugged into the charger'? "
        "(0 if at the same time)",
    ]
    assert result.english == ("Within 8 seconds the door is open, and within 6 seconds after that the robot is "
                              "plugged into the charger.")
    assert result.interactions == 2


def test_times_in_the_sentence_are_not_asked(paper_tasks):
    task = next(t for t in paper_tasks.tasks if t.id == "task_2")
    result = _learn(paper_tasks, task, "Pick up the purple cube within 12 seconds")
    assert str(result.formula) == "F[0,12](itemOnRobot(purpleCube))" and result.interactions == 0


@pytest.mark.parametrize("task_id, sentence", [
    ("task_8", "Open the door within 8 seconds and keep it open until you hold the green cube, which must "
               "happen within 5 seconds"),
    ("task_8", "open door in 8s, keep open till holding green cube, 5s"),
    ("task_9", "Grab the green cube within 5 seconds, but first open the door within 8 seconds"),
])
def test_a_bound_belongs_to_what_its_operator_reaches_first(paper_tasks, task_id, sentence):
    # an until's bound is said with what it waits for; an eventually's, with what it brings
    # about first, wherever in the sentence that is
    task = next(t for t in paper_tasks.tasks if t.id == task_id)
    result = _learn(paper_tasks, task, sentence, ScriptedUser([]))
    assert canonical(result.formula) == canonical(task.target) and result.interactions == 0


@pytest.mark.parametrize(("sentence", "target"), [
    ("in the next 10 seconds open the door", "F[0,10](doorOpen)"),
    ("never open the door in the next 10 seconds", "G[0,10](!doorOpen)"),
])
def test_the_next_seconds_bound_an_eventually_or_an_always(sentence, target):
    # a window from now ("in the next 10 seconds") is a deadline or a duration, as the task needs
    world = load_domain("paper")
    formula = parse(target)
    demo = list(plan(world, formula, {"door": "closed"}).actions) if "F[" in target else ["up", "up"]
    result = Session(world, sentence, [demo], OracleUser(formula, world, {}), [], {}).run()
    assert canonical(result.formula) == canonical(formula) and result.interactions == 0


def test_a_time_the_demonstration_contradicts_is_asked_again(paper_tasks):
    task = next(t for t in paper_tasks.tasks if t.id == "task_2")  # the demonstration takes 7 seconds
    result = _learn(paper_tasks, task, "Pick up the purple cube immediately", ScriptedUser([5, 9]))
    assert [e.question.text for e in result.exchanges] == [
        "The sentence says 1 second, but positive demo 1 does not fit that (it needs at least 7). "
        "Within how many seconds should the task be done?",
        "You said 5 seconds, but positive demo 1 does not fit that (it needs at least 7). "
        "Within how many seconds should the task be done?",
    ]
    assert str(result.formula) == "F[0,9](itemOnRobot(purpleCube))"
    with pytest.raises(SessionError, match=r"^after 3 answers \(4, 5 and 3 seconds\) to 'Within how many seconds "
                                           r"should the task be done\?', positive demo 1 still does not fit the "
                                           r"time bound \(it needs at least 7\)"):
        _learn(paper_tasks, task, "Pick up the purple cube within 2 seconds", ScriptedUser([4, 5, 3]))


def test_a_time_kept_after_it_was_contradicted_is_not_asked_again(paper_tasks):
    # the person keeps 5 seconds though the demonstration takes 7: that rules the reading out
    # at once; no reading is asked the same words again, and the session says why it stops
    task = next(t for t in paper_tasks.tasks if t.id == "task_2")
    user = ScriptedUser([5, 5])
    with pytest.raises(SessionError, match=r"you kept 5 seconds for 'Within how many seconds should the task be "
                                           r"done\?', but positive demo 1 does not fit that \(it needs at least 7\)"):
        _learn(paper_tasks, task, "Pick up the purple cube within 2 seconds", user)
    assert user.used == 2  # both answers used, no third question


def test_an_ambiguous_cube_is_asked(paper_tasks):
    task = next(t for t in paper_tasks.tasks if t.id == "task_2")
    result = _learn(paper_tasks, task, "Pick up the cube")
    assert result.exchanges[0].question.text == "Which cube do you mean: purple cube or green cube?"
    assert result.exchanges[0].answer == "purpleCube"
    assert canonical(result.formula) == canonical(task.target)


def test_a_bare_noun_is_the_state_the_demonstration_brings_about(paper_tasks):
    task = next(t for t in paper_tasks.tasks if t.id == "task_4")  # the door starts closed; the demo opens it
    result = _learn(paper_tasks, task, "The door first, then the charger")
    assert canonical(result.formula) == canonical(task.target)
    condition = next(t for t in paper_tasks.tasks if t.id == "task_13")  # a condition keeps its own state
    result = _learn(paper_tasks, condition, "If the door is open, close it")
    assert canonical(result.formula) == canonical(condition.target)


def test_a_bare_noun_nothing_changes_is_going_to_it():
    from dialoguestl.rl.planner import plan

    world = load_domain("paper")
    target = parse("F[0,20](robotAt(5,3) & F[0,20](robotAt(8,1)))")  # the door stays closed all the way
    demo = list(plan(world, target, {}).actions)
    result = Session(world, "door, then 8,1", [demo], OracleUser(target, world)).run()
    assert canonical(result.formula) == canonical(target)


def test_a_negated_condition_is_the_opposite_state(paper_tasks):
    task = next(t for t in paper_tasks.tasks if t.id == "task_13")
    result = _learn(paper_tasks, task, "If the door is not closed, close it")
    assert canonical(result.formula) == canonical(task.target)  # doorOpen -> ..., not !doorClosed -> ...


def test_an_unclear_phrase_is_asked_again(paper_tasks):
    task = next(t for t in paper_tasks.tasks if t.id == "task_3")
    result = _learn(paper_tasks, task, "Zorp the blaze")
    assert result.exchanges[0].question.kind == "paraphrase"
    assert result.exchanges[0].answer == "the fire is out"
    assert str(result.formula) == "F[0,5](fireOff)"


def test_an_unclear_phrase_that_is_not_part_of_the_task_is_set_aside(paper_tasks):
    task = next(t for t in paper_tasks.tasks if t.id == "task_0")
    result = _learn(paper_tasks, task, "Please you never go into wall, in any time.")
    assert [(e.question.kind, e.answer) for e in result.exchanges][0] == ("paraphrase", "does not apply")
    assert str(result.formula) == "G[0,1000](!robotAtWall)"
    assert result.understanding.filler == ("go into in any time",)


def test_an_act_said_twice_in_a_row_is_one_act(paper_tasks):
    task = next(t for t in paper_tasks.tasks if t.id == "task_5")
    result = _learn(paper_tasks, task, "Head to the far corner, (7,4), then pick up the green cube")
    assert canonical(result.formula) == canonical(task.target)
    assert [e.question.kind for e in result.exchanges] == ["time", "time"]  # the corner is (7,4): not asked
    assert result.understanding.filler == ("head to the far corner",)


def test_order_is_asked_only_when_the_sentence_leaves_it_open(paper_tasks):
    task = next(t for t in paper_tasks.tasks if t.id == "task_5")
    kinds = [e.question.kind for e in _learn(paper_tasks, task, task.sentences[0]).exchanges]
    assert kinds == ["order", "time", "time"]
    kinds = [e.question.kind for e in _learn(paper_tasks, task, "Go to (7,4), then pick up the green cube").exchanges]
    assert kinds == ["time", "time"]


def test_a_label_question_tells_tied_candidates_apart(paper_tasks):
    task = next(t for t in paper_tasks.tasks if t.id == "task_16")  # F[0,5](fireOff & itemOnRobot(key))
    user = OracleUser(task.target, paper_tasks.domain, task.overrides)
    session = Session(paper_tasks.domain, task.sentences[0], task.positives, user, (), task.overrides)
    later = Candidate(parse("F[0,tau1](fireOff & F[0,tau2](itemOnRobot(key)))"), 5, 1.0)
    together = Candidate(parse("F[0,tau1](fireOff & itemOnRobot(key))"), 4, 1.0)
    assert session._disambiguate([later, together]) is together
    (exchange,) = session.exchanges
    assert exchange.question.kind == "label" and exchange.answer is False
    assert "fireOn" in exchange.question.demo  # the fire burns again before the key is taken
    assert exchange.question.picture.startswith("   0 1 2")


def test_bad_demonstrations_and_impossible_tasks():
    world = load_domain("paper")
    user = ScriptedUser([])
    with pytest.raises(DemoError, match="positive demo 1: step 1: 'pick:key'"):
        Session(world, "Pick up the key", [["pick:key"]], user)
    with pytest.raises(SessionError, match="at least one demonstration"):
        Session(world, "Pick up the key", [], user)
    # The demonstration never holds the key: no formula over "pick up the key" fits it.
    with pytest.raises(SessionError, match="is ruled out by positive demo 1"):
        Session(world, "Pick up the key", [["up", "up"]], ScriptedUser(["5"])).run()


def test_a_demonstration_may_go_on_a_few_steps_after_the_task_is_done(paper_tasks):
    task = next(t for t in paper_tasks.tasks if t.id == "task_2")
    demo = list(task.positives[0])
    world = paper_tasks.domain
    one_more = Session(world, "Pick up the purple cube", [demo + ["left"]],
                       OracleUser(task.target, world, task.overrides), overrides=task.overrides).run()
    assert one_more.formula == task.target
    assert one_more.notes == ["positive demo 1 goes on 1 step(s) after the task is done (left); those steps were "
                              "not counted against the task"]
    exact = Session(world, "Pick up the purple cube", [demo], OracleUser(task.target, world, task.overrides),
                    overrides=task.overrides).run()
    assert exact.notes == []
    with pytest.raises(SessionError, match=r"ruled out by the first 7 action\(s\) of positive demo 1: it already "
                                           r"does the task there, so the demonstration should end at that step"):
        Session(world, "Pick up the purple cube", [demo + ["left", "right"] * 3],
                OracleUser(task.target, world, task.overrides), overrides=task.overrides).run()


def test_before_may_also_be_only_first(paper_tasks):
    # the paper's "before" keeps the first until the second; when the answers say there is
    # no such bound, it is a sequence
    task = next(t for t in paper_tasks.tasks if t.id == "task_4")
    result = _learn(paper_tasks, task, "Before you plug into the charger, open the door.")
    assert canonical(result.formula) == canonical(task.target)
    task = next(t for t in paper_tasks.tasks if t.id == "task_6")
    assert canonical(_learn(paper_tasks, task, task.sentences[0]).formula) == canonical(task.target)


def test_a_question_that_does_not_apply_is_not_asked_again(paper_tasks):
    # "hold onto it" with no duration the task has: the reading without the hold, asked once
    task = next(t for t in paper_tasks.tasks if t.id == "task_2")
    result = _learn(paper_tasks, task, "Fetch the purple cube and hold onto it.")
    assert canonical(result.formula) == canonical(task.target)
    answers = [(e.question.text, e.answer) for e in result.exchanges]
    assert sum(a == "does not apply" for _, a in answers) == 1
    assert len({q for q, _ in answers}) == len(answers)


def test_a_condition_and_the_opposite_state_as_a_consequence():
    # the order "2 before 3" is about the second conditional's lampOff, not the first's
    domain = load_domain("paper")
    target = "F[0,10]((lampOff -> F[0,15](itemOnRobot(purpleCube))) & (lampOn -> F[0,15](lampOff)))"
    demo = [["up", "up", "up", "up", "up", "right", "pick:purpleCube"]]
    result = Session(domain, "If the lamp isn't on, pick up the purple cube; if it is on, turn it off.", demo,
                     OracleUser(parse(target), domain)).run()
    assert canonical(result.formula) == canonical(parse(target))


def test_a_bare_name_said_before_its_act_is_that_act(paper_tasks):
    # "fire first" (the fire named, its state brought about by the demonstration) then
    # "put out the fire": one act
    task = next(t for t in paper_tasks.tasks if t.id == "task_16")
    result = _learn(paper_tasks, task, "Okay, grab the key — no wait, fire first. Put out the fire, and then get the key.")
    assert canonical(result.formula) == canonical(task.target)


@pytest.mark.parametrize("sentence", ["pick up any cube", "grab either cube", "pick up one of the cubes"])
def test_any_of_several_things_is_a_choice_among_them(sentence):
    domain = load_domain("paper")
    target = parse("F[0,15](itemOnRobot(purpleCube) | itemOnRobot(greenCube))")
    demos = [["up", "up", "up", "up", "up", "right", "pick:purpleCube"],
             ["up", "up", "right", "right", "right", "right", "down", "pick:greenCube"]]
    result = Session(domain, sentence, demos, OracleUser(target, domain)).run()
    assert canonical(result.formula) == canonical(target)
    assert [e.question.kind for e in result.exchanges] == ["time"]  # which cube: not asked
