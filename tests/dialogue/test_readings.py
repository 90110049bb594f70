"""The dialogue weighs the rules' reading against the scorer's readings of what the
sentence names: nothing said is dropped silently, a reading the demonstrations rule out
gives way to the next, and a question is asked when the best is not clearly ahead."""

import pytest

from dialoguestl.dialogue import OracleUser, ScriptedUser, Session, SessionError
from dialoguestl.domain import load_domain
from dialoguestl.nl import language_for
from dialoguestl.nl.reading import Role
from dialoguestl.nl.scorer import Reading
from dialoguestl.rl.planner import plan
from dialoguestl.stl import atoms, canonical, parse


@pytest.fixture(scope="module")
def cleanup():
    return load_domain("cleanup")


@pytest.fixture(scope="module")
def language(cleanup):
    return language_for(cleanup)


def session(world, language, sentence, target, user=None):
    walk = list(plan(world, parse(target)).actions)
    return Session(world, sentence, [walk], user or OracleUser(parse(target), world), language=language)


def test_a_reading_that_leaves_a_thing_said_unused_is_not_the_answer(cleanup, language):
    target = "F[0,inf](robotIn(blue) & F[0,inf](robotIn(green)))"
    talk = session(cleanup, language, "go through the blue room to the green room", target)
    by_rules = talk._read_by_rules(0.0)
    assert parse("robotIn(green)") not in atoms(by_rules.formula)  # the rules drop the goal after "through"
    result = session(cleanup, language, "go through the blue room to the green room", target).run()
    assert canonical(result.formula) == canonical(parse(target)) and result.interactions == 0


def test_when_the_rules_find_nothing_the_scorers_readings_are_tried(cleanup, language):
    target = "F[0,inf](robotIn(red) & F[0,inf](robotIn(green)))"
    sentence = "head to the red room head to the green room"  # (two steps with no connective)
    with pytest.raises(SessionError, match="no formula fits both the sentence and the demonstrations"):
        session(cleanup, language, sentence, target)._read_by_rules(0.0)
    result = session(cleanup, language, sentence, target).run()
    assert canonical(result.formula) == canonical(parse(target))


def test_a_thing_set_aside_is_said_in_the_result(cleanup, language):
    target = "F[0,inf](robotIn(red) & F[0,inf](robotIn(green)))"
    result = session(cleanup, language, "go from the blue room to the red room and then from the red room to the "
                                        "green room", target).run()
    assert canonical(result.formula) == canonical(parse(target))
    assert "'blue room' was read as where the robot starts" in result.notes


class Even:
    """A scorer that cannot tell two readings apart."""

    def __init__(self, *formulas):
        self.formulas = formulas

    def readings(self, lifted, domain, embedder, most=8):
        roles = tuple(Role.STEP for _ in lifted.mentions)
        return [Reading(parse(f), 1 / len(self.formulas), roles, ()) for f in self.formulas]


def test_a_question_is_asked_when_the_best_reading_is_not_clearly_ahead(cleanup, language, monkeypatch):
    both = "F[0,inf](robotIn(blue)) & F[0,inf](robotIn(green))"
    ordered = "F[0,inf](robotIn(blue) & F[0,inf](robotIn(green)))"
    monkeypatch.setattr(language.model, "scorer", Even(both, ordered))
    result = session(cleanup, language, "go through the blue room to the green room", ordered).run()
    asked = [e for e in result.exchanges if e.question.kind == "reading"]
    assert len(asked) == 1 and asked[0].question.text == "Which of these do you mean?"
    assert asked[0].question.choice_names[-1] == "none of these"
    assert canonical(result.formula) == canonical(parse(ordered))
    picked = session(cleanup, language, "go through the blue room to the green room", ordered,
                     ScriptedUser(["1"])).run()  # the first shown: the two in any order
    assert canonical(picked.formula) == canonical(parse(both))
    none = session(cleanup, language, "go through the blue room to the green room", ordered,
                   ScriptedUser(["none of these"])).run()  # then the rules' reading stands
    assert canonical(none.formula) == canonical(parse("F[0,inf](robotIn(blue))"))


class Aside:
    """A scorer that sets the second thing said aside as no part of the task, as sure of
    that as ``odds`` says, and that gives it a part when asked for the alternatives."""

    def __init__(self, kept, given, odds):
        self.kept, self.given, self.odds = kept, given, odds

    def readings(self, lifted, domain, embedder, most=8):
        return [Reading(parse(self.kept), 1.0, (Role.STEP, Role.NONE), (), (0.9, self.odds))]

    def alternatives(self, lifted, reading, mentions, domain, embedder, most=8):
        assert mentions == [1] and reading.roles[1] == Role.NONE
        return [Reading(parse(self.given), 1.0, (Role.STEP, Role.AVOID), (), (0.9, 0.3))]


def test_a_thing_set_aside_unsurely_is_asked_about_with_the_readings_that_give_it_a_part(cleanup, language, monkeypatch):
    kept, given = "F[0,inf](robotIn(blue))", "F[0,inf](robotIn(blue)) & G[0,inf](!robotIn(red))"
    sentence = "go to the blue room and at no point be in the red room"
    monkeypatch.setattr(language.model, "scorer", Aside(kept, given, odds=0.2))
    result = session(cleanup, language, sentence, given).run()
    [asked] = [e.question for e in result.exchanges if e.question.kind == "reading"]
    assert asked.text == "Is 'red room' part of the task? Which of these do you mean?"
    assert asked.choices[:2] == (str(parse(kept)), str(parse(given))) and asked.choice_names[-1] == "none of these"
    assert canonical(result.formula) == canonical(parse(given))
    aside = session(cleanup, language, sentence, given, ScriptedUser(["1"])).run()  # the first: set aside, as read
    assert canonical(aside.formula) == canonical(parse(kept))


def test_a_thing_the_scorer_is_sure_is_no_part_of_the_task_is_set_aside_unasked(cleanup, language, monkeypatch):
    kept, given = "F[0,inf](robotIn(blue))", "F[0,inf](robotIn(blue)) & G[0,inf](!robotIn(red))"
    monkeypatch.setattr(language.model, "scorer", Aside(kept, given, odds=0.8))
    result = session(cleanup, language, "go to the blue room, the red room is being painted", kept).run()
    assert not [e for e in result.exchanges if e.question.kind == "reading"]
    assert canonical(result.formula) == canonical(parse(kept))
    assert "'red room' was read as not part of the task" in result.notes


def test_readings_the_demonstrations_rule_out_are_said(cleanup, language, monkeypatch):
    wrong = "F[0,inf](robotIn(green) & F[0,inf](robotIn(blue)))"
    right = "F[0,inf](robotIn(blue) & F[0,inf](robotIn(green)))"
    monkeypatch.setattr(language.model, "scorer", Even(wrong, right))
    result = session(cleanup, language, "go through the blue room to the green room", right).run()
    assert canonical(result.formula) == canonical(parse(right)) and result.interactions == 0  # the only one left
    assert (str(parse(wrong)), "positive demo 1") in result.ruled_out


def test_where_the_robot_starts_is_set_aside_when_every_demonstration_starts_there(cleanup, language):
    target = "F[0,inf](robotIn(blue))"
    walk = list(plan(cleanup, parse(target), {"room": "red"}).actions)
    result = Session(cleanup, "you are in the red room, go to the blue room", [walk], OracleUser(parse(target), cleanup),
                     overrides={"room": "red"}, language=language).run()
    assert canonical(result.formula) == canonical(parse(target))
    assert "'red room' was read as where the robot starts" in result.notes


def test_no_question_is_asked_twice(cleanup, language):
    """Another reading may come to a question asked before: it is answered as it was."""
    class Counting(OracleUser):
        asked = []

        def ask(self, question):
            self.asked.append(question)
            return super().ask(question)

    world = load_domain("paper")
    target = parse("F[0,8](doorOpen & F[0,6](chargerPlugged))")
    user = Counting(target, world, {"door": "closed"})
    walk = list(plan(world, target, {"door": "closed"}).actions)
    Session(world, "First you open door, after you go to charger and make charging.", [walk], user,
            overrides={"door": "closed"}).run()
    assert len(user.asked) == len({(q.kind, q.text) for q in user.asked})
    assert not any(q.kind == "order" and q.first == q.second for q in user.asked)  # never "A before A?"


@pytest.mark.parametrize("where, sentence, right", [
    ("dev_paper_outside_6", "I'd be ever so grateful if you would make your way to the square at (7, 4) and pick up "
                            "the green cube, please.", True),
    ("bakery_dev", "get a tray whenevr but dont switch the oven on till u have it", True),
    ("dev_shapes_11", "Take the thing lying next to the fireplace and drop it on the door's cell.", False),
])
def test_the_same_words_are_never_asked_twice_not_even_about_other_things(where, sentence, right):
    """Two readings may ground the same phrases otherwise ('the square at (7, 4)': where the
    robot goes, or where the cube is): the second question is then put in the world's words
    for what it is about; two clauses that each say 'the thing' are each named in their
    question; a question the person saw is never put again."""
    from dialoguestl.domain import load_benchmark
    from tests.conftest import ROOT

    benchmark = load_benchmark(ROOT / "benchmarks" / f"{where}.json")
    [task] = [t for t in benchmark.tasks if sentence in t.sentences]
    result = Session(benchmark.domain, sentence, task.positives, OracleUser(task.target, benchmark.domain, task.overrides),
                     task.negatives, task.overrides).run()
    seen = [(e.question.kind, e.question.text) for e in result.exchanges]
    assert len(seen) == len(set(seen))
    if right:  # (the third is read wrongly still: only its questions are checked)
        assert canonical(result.formula) == canonical(task.target)


def test_when_the_rules_and_the_scorer_disagree_and_neither_is_clearly_ahead_the_person_is_asked(
        cleanup, language, monkeypatch):
    ordered = "F[0,inf](robotIn(blue) & F[0,inf](robotIn(red)))"
    monkeypatch.setattr(language.model, "scorer", Even("F[0,inf](robotIn(blue)) & F[0,inf](robotIn(red))",
                                                     "F[0,inf](robotIn(blue)) & F[0,inf](robotIn(red)) & "
                                                     "G[0,inf](!robotIn(yellow))"))
    result = session(cleanup, language, "go to the blue room then the red room", ordered).run()
    asked = [e.question for e in result.exchanges if e.question.kind == "reading"]
    assert len(asked) == 1 and str(parse(ordered)) in asked[0].choices  # the rules' reading is offered too
    assert canonical(result.formula) == canonical(parse(ordered))


@pytest.fixture(scope="module")
def bakery():
    from pathlib import Path

    return load_domain("benchmarks/worlds/bakery.json", Path(__file__).parent.parent.parent)


def test_in_a_timed_world_a_reading_takes_the_times_the_sentence_says(bakery):
    target = "F[0,15](G[0,30](ovenOn))"
    language = language_for(bakery)
    result = session(bakery, language, "ovn on in 15 secs n keep it on 30 secs", target).run()
    assert canonical(result.formula) == canonical(parse(target)) and not result.exchanges


def test_in_a_timed_world_a_bound_the_sentence_does_not_say_is_asked(bakery):
    target = "F[0,15](ovenOn & F[0,20](robotIn(shop)))"
    language = language_for(bakery)
    result = session(bakery, language, "oven on in 15 seconds, then over to the shop", target).run()
    assert canonical(result.formula) == canonical(parse(target))
    assert [e.question.kind for e in result.exchanges] == ["time"]


def test_the_oracle_answers_a_reading_question_in_a_timed_world_by_the_shape(bakery):
    from dialoguestl.dialogue.questions import Question
    from dialoguestl.dialogue.users import NOT_APPLICABLE

    user = OracleUser(parse("F[0,30](holding(cakebox)) & F[0,30](holding(flour))"), bakery)
    shapes = ("F[0,inf](holding(cakebox) & holding(flour))", "F[0,inf](holding(cakebox)) & F[0,inf](holding(flour))")
    question = Question("reading", "Which of these do you mean?", choices=(*shapes, NOT_APPLICABLE))
    assert user.ask(question) == shapes[1]


def test_a_state_the_rules_read_as_the_opposite_of_one_said_is_no_thing_the_lifting_missed():
    from pathlib import Path

    office = load_domain("benchmarks/worlds/office.json", Path(__file__).parent.parent.parent)
    target, start = parse("!coffeeOn U[0,inf] robotIn(lobby)"), {"room": "kitchen"}
    walk = list(plan(office, target, start).actions)
    sentence = "You are in the kitchenette. Do not switch on the coffee machine until you have reached the lobby."
    # (the rules read "not on" as coffeeOff, the lifting said coffeeOn: one thing, not one the lifting missed)
    result = Session(office, sentence, [walk], OracleUser(target, office, start), overrides=start,
                     language=language_for(office)).run()
    assert canonical(result.formula, office.complement) == canonical(target, office.complement)


@pytest.fixture(scope="module")
def postoffice():
    from pathlib import Path

    return load_domain("benchmarks/worlds/postoffice.json", Path(__file__).parent.parent.parent)


def test_a_thing_carried_there_and_never_put_down_is_read_by_the_next_lifting(postoffice):
    """The first lifting takes the crate to the archive; the demonstration never drops it,
    so every reading of it is ruled out and the lifting with no delivery is tried."""
    language = language_for(postoffice)
    sentence = "take the crate to the archive and keep it in your hands"
    lifted = language.lift(sentence)
    assert [str(m.atom) for m in lifted.mentions] == ["itemIn(crate,archive)"]
    assert [str(m.atom) for m in lifted.plain.mentions] == ["holding(crate)", "robotIn(archive)"]
    target = "F[0,inf](holding(crate) & robotIn(archive))"
    result = session(postoffice, language, sentence, target).run()
    assert canonical(result.formula) == canonical(parse(target))
    delivered = "F[0,inf](itemIn(crate, archive))"  # and where it is put down, the delivery
    result = session(postoffice, language, "carry the big crate into the archive", delivered).run()
    assert canonical(result.formula) == canonical(parse(delivered)) and result.interactions == 0


def test_an_atom_of_the_rules_over_things_the_lifting_names_is_nothing_it_missed(postoffice):
    """The rules may tie a place to the item ("never the sorting room": the sack not in it);
    the lifting names the sack and the sorting room too, so its reading is weighed."""
    language = language_for(postoffice)
    target = "F[0,inf](itemIn(sack, dock)) & G[0,inf](!(robotIn(sorting)))"
    result = session(postoffice, language, "mail sack take to loading dock, and sorting room never go inside",
                     target).run()
    assert canonical(result.formula) == canonical(parse(target))


@pytest.mark.parametrize("sentence", ["Please pick up spare key, take it go roof garden.",
                                      "Please take laundry basket by elevator go to roof garden."])
def test_a_thing_taken_with_a_verb_of_going_between_is_read_as_delivered(sentence):
    """The scorer's link between a thing held and a place gone to says whether it is taken
    there: these are deliveries (the flats' development set), not holding it, then being there."""
    from dialoguestl.domain import load_benchmark
    from tests.conftest import ROOT

    benchmark = load_benchmark(ROOT / "benchmarks" / "flats_dev.json")
    [task] = [t for t in benchmark.tasks if sentence in t.sentences]
    assert "itemIn" in str(task.target)
    result = Session(benchmark.domain, sentence, task.positives, OracleUser(task.target, benchmark.domain, task.overrides),
                     task.negatives, task.overrides).run()
    assert canonical(result.formula) == canonical(task.target)


def test_a_reading_the_scorer_is_sure_of_is_taken_before_the_rules_ask_anything():
    """The rules split "... and leave it there" into a clause of its own and asked whether
    it comes before the delivery (twice); the scorer is sure on the words alone that it is
    the delivery, and the demonstrations allow it: no question."""
    from dialoguestl.domain import load_benchmark
    from tests.conftest import ROOT

    benchmark = load_benchmark(ROOT / "benchmarks" / "carehome_dev.json")
    sentence = "pls take the meds tray up 2 rm 12 n leave it there, u got 1 min thx"
    [task] = [t for t in benchmark.tasks if sentence in t.sentences]
    user = OracleUser(task.target, benchmark.domain, task.overrides)
    talk = Session(benchmark.domain, sentence, task.positives, user, task.negatives, task.overrides)
    talk._read_by_rules(0.0)
    assert any(e.question.kind == "order" for e in talk.exchanges)  # (what the rules alone ask)
    result = Session(benchmark.domain, sentence, task.positives, user, task.negatives, task.overrides).run()
    assert canonical(result.formula) == canonical(task.target) and result.interactions == 0


def test_a_thing_said_that_the_lifting_did_not_take_leaves_the_reading_to_the_rules():
    """"then to landmark second": the lifting takes no landmark there, the grounder finds one;
    the scorer's reading, sure of the rest, is not taken unasked, and the rules read it."""
    from dialoguestl.domain import load_benchmark
    from tests.conftest import ROOT

    benchmark = load_benchmark(ROOT / "benchmarks" / "drone_dev_2.json")
    sentence = "Go to purple room, then to landmark second, then you go up in the floor three."
    language = language_for(benchmark.domain)
    lifted = language.lift(sentence)
    assert "robotAtLandmark" not in {m.atom.name for m in lifted.mentions}
    assert language.lifter.names_unlifted(lifted)
    assert not language.lifter.names_unlifted(language.lift("go to the purple room, then to landmark 2"))
    [task] = [t for t in benchmark.tasks if sentence in t.sentences]
    result = Session(benchmark.domain, sentence, task.positives, OracleUser(task.target, benchmark.domain),
                     task.negatives).run()
    assert canonical(result.formula) == canonical(task.target)


@pytest.mark.parametrize("sentence, target, place", [
    ("take the council laptop from the Jubilee Room to the Victoria Room", "F[0,inf](itemIn(laptop,victoria))",
     "jubilee"),
    ("go to the records office and pick up the ballot box", "F[0,inf](holding(ballot))", "records"),
    ("could you turn on the microphones in the council chamber", "F[0,inf](micsOn)", "chamber"),
])
def test_where_fetching_a_thing_or_switching_a_device_takes_the_robot_is_no_step_of_the_task(sentence, target, place):
    """The ballot box lies in the records office, the microphones are in the council chamber:
    being there is how the robot gets them, not a step the person asked for, and the result
    says where it went."""
    town = load_domain("benchmarks/worlds/townhall.json")
    result = session(town, language_for(town), sentence, target).run()
    assert canonical(result.formula) == canonical(parse(target))
    assert place not in str(result.formula)
    assert any("where the thing" in note for note in result.notes), result.notes


@pytest.mark.parametrize("task_id, sentence", [
    ("brew_8", "okay so the malt the sack of malt can you bring it over to the brew house thanks"),  # held first
    ("brew_19", "so first take the bottle crate up to the loading bay and then after um put the keg in the cold "
                "store the keg from the bar"),
])
def test_what_another_step_of_the_task_brings_about_is_no_step_of_its_own(task_id, sentence):
    """Bringing the malt to the brewhouse is holding it first, putting the keg in the cold
    store is being there holding it: the task is the deliveries (each thing said is in it)."""
    from dialoguestl.domain import load_benchmark
    from tests.conftest import ROOT

    benchmark = load_benchmark(ROOT / "benchmarks" / "brewery_dev.json")
    [task] = [t for t in benchmark.tasks if t.id == task_id]
    result = Session(benchmark.domain, sentence, task.positives, OracleUser(task.target, benchmark.domain),
                     task.negatives, task.overrides).run()
    assert canonical(result.formula) == canonical(task.target)
    assert "holding" not in str(result.formula)
