"""Every construction the language layer must read, on the paper domain."""

import pytest


def atoms(result):
    return [clause.top.text for clause in result.clauses]


def relations(result):
    return [(k.kind, k.operator, k.first, k.second) for k in result.connectives]


def test_order_inversion(read):
    result = read("Before picking up the purple cube, turn on the lamp")
    assert atoms(result) == ["itemOnRobot(purpleCube)", "lampOn"]
    assert relations(result) == [("before", "U", 1, 0)]  # lamp U cube
    assert result.order == ((1, 0),) and result.order_known


def test_conditional_with_a_pronoun(read):
    result = read("If the gate is open, close it")
    assert atoms(result) == ["doorOpen", "doorClosed"]
    assert result.clauses[1].text == "close the gate"
    assert relations(result) == [("if", "->", 0, 1)]


def test_trailing_condition(read):
    result = read("Close the gate, if it is open")
    assert atoms(result) == ["doorClosed", "doorOpen"]
    assert relations(result) == [("if", "->", 1, 0)]


def test_condition_without_a_comma(read):
    assert atoms(read("If the gate is open close it")) == ["doorOpen", "doorClosed"]


@pytest.mark.parametrize("sentence", ["Should the gate be open, close it", "If you find the gate open, close it",
                                      "When you see the gate open, close it"])
def test_conditions_by_inversion_or_by_finding(read, sentence):
    result = read(sentence)
    assert atoms(result) == ["doorOpen", "doorClosed"]
    assert relations(result) == [("if", "->", 0, 1)]


def test_a_question_before_an_order_is_a_condition(read):
    result = read("gate open? close it")
    assert atoms(result) == ["doorOpen", "doorClosed"]
    assert relations(result) == [("if", "->", 0, 1)]


@pytest.mark.parametrize("sentence", ["Could you open the door? thanks", "Can you open the door?"])
def test_a_request_put_as_a_question_is_not_a_condition(read, sentence):
    result = read(sentence)
    assert atoms(result) == ["doorOpen"] and relations(result) == []


def test_else_as_if_it_is_not(read):
    result = read("When the fire is on put it out, and if it is not, pick up the key")
    assert atoms(result) == ["fireOn", "fireOff", "itemOnRobot(key)"]
    assert relations(result) == [("if", "->", 0, 1), ("else", "->", 0, 2)]


def test_when_you_get_to_a_place_is_once(read):
    result = read("When you get to (7,4), take the green cube")
    assert atoms(result) == ["robotAt(7,4)", "itemOnRobot(greenCube)"]
    assert relations(result) == [("once", "&", 0, 1)]


def test_a_causative_participle_stays_in_its_clause(read):
    result = read("Have the fire put out before you grab the key")
    assert atoms(result) == ["fireOff", "itemOnRobot(key)"]
    assert relations(result) == [("before", "U", 0, 1)]


def test_should_without_a_second_clause_is_not_a_condition(read):
    assert relations(read("Should you open the door")) == []


def test_not_until_is_before(read):
    result = read("Do not pick up the key until the fire is out")
    assert atoms(result) == ["itemOnRobot(key)", "fireOff"]
    assert not result.clauses[0].negated
    assert relations(result) == [("before", "U", 1, 0)]  # fire out U key
    assert result.order == ((1, 0),)


@pytest.mark.parametrize("sentence", ["The purple cube may only be picked up after the lamp is on",
                                      "Only after turning on the lamp, pick up the purple cube",
                                      "Pick up the purple cube only once the lamp is on"])
def test_only_after_is_before(read, sentence):
    result = read(sentence)
    lamp = atoms(result).index("lampOn")
    assert relations(result) == [("before", "U", lamp, 1 - lamp)]  # lamp U cube


def test_after_without_only_stays_after(read):
    assert relations(read("Pick up the purple cube after turning on the lamp"))[0][:2] == ("after", "&")


@pytest.mark.parametrize("sentence", ["Do not pick up the key before putting out the fire",
                                      "Never take the key before the fire is out"])
def test_not_before_is_before_the_other_way_round(read, sentence):
    result = read(sentence)
    assert atoms(result) == ["itemOnRobot(key)", "fireOff"]
    assert not result.clauses[0].negated and result.adverbs == ()
    assert relations(result) == [("before", "U", 1, 0)]  # fire out U key


def test_beforehand_puts_its_clause_first(read):
    result = read("Grab the key, but put out the fire beforehand")
    assert atoms(result) == ["itemOnRobot(key)", "fireOff"]
    assert relations(result) == [("before", "U", 1, 0)]


def test_a_named_thing_a_pronoun_picks_up_is_not_a_task(read):
    result = read("The fire, put it out")
    assert atoms(result) == ["fireOff"] and result.filler == ("the fire",)


@pytest.mark.parametrize("sentence", ["Switch on the lamp, or if you prefer, light the fire",
                                      "I do not care whether you turn on the lamp or light the fire"])
def test_a_choice_in_many_words(read, sentence):
    result = read(sentence)
    assert atoms(result) == ["lampOn", "fireOn"] and not any(c.negated for c in result.clauses)
    assert relations(result) == [("or", "|", 0, 1)]


def test_a_condition_after_and_belongs_to_the_order_after_it(read):
    result = read("Put out the fire if it is on, and if it is off, grab the key")
    assert atoms(result) == ["fireOff", "fireOn", "fireOff", "itemOnRobot(key)"]
    assert relations(result) == [("if", "->", 1, 0), ("if", "->", 2, 3)]


@pytest.mark.parametrize("sentence", [
    "When the fire is on, put it out; when it is off, take the key",
    # a second condition read as the first one's state is its opposite
    "If the fireplace is burning, put it out, and if it's already out just grab the key instead.",
])
def test_conditions_in_two_sentences_stay_two_conditionals(read, sentence):
    result = read(sentence)
    assert atoms(result) == ["fireOn", "fireOff", "fireOff", "itemOnRobot(key)"]
    assert relations(result) == [("if", "->", 0, 1), ("if", "->", 2, 3)]


def test_a_check_names_what_the_condition_is_about(read):
    result = read("Check the fire: if it is on, put it out")
    assert atoms(result) == ["fireOn", "fireOff"] and relations(result) == [("if", "->", 0, 1)]


@pytest.mark.parametrize("sentence", ["Water is dangerous, so never go into it", "The lamp is off, so turn it on"])
def test_a_reason_given_is_not_a_task(read, sentence):
    result = read(sentence)
    assert len(result.clauses) == 1 and result.filler == (sentence.split(",")[0].lower(),)


@pytest.mark.parametrize(("sentence", "expected"), [
    ("Walk over to the purple cube and pick it up", ["itemOnRobot(purpleCube)"]),
    ("If the door is open, walk over and shut it", ["doorOpen", "doorClosed"]),
    ("Go to (7,4) and pick up the green cube", ["robotAt(7,4)", "itemOnRobot(greenCube)"]),
])
def test_going_to_what_the_next_order_acts_on_is_part_of_it(read, sentence, expected):
    assert atoms(read(sentence)) == expected


def test_a_warning_is_a_prohibition(read):
    result = read("Watch out for water and avoid walking into it")
    assert atoms(result) == ["robotAtWater"] and result.clauses[0].negated


@pytest.mark.parametrize(("sentence", "expected"), [
    ("There is a purple cube in the room; please pick it up", "itemOnRobot(purpleCube)"),
    ("The fire is burning; extinguish it", "fireOff"),
])
def test_how_things_are_is_not_a_task(read, sentence, expected):
    result = read(sentence)
    assert atoms(result) == [expected] and result.filler == (sentence.split(";")[0].lower(),)


def test_a_statement_in_a_condition_stays(read):
    result = read("If there is a fire burning, put it out; if there is not, grab the key")
    assert atoms(result) == ["fireOn", "fireOff", "itemOnRobot(key)"]
    assert relations(result) == [("if", "->", 0, 1), ("else", "->", 0, 2)]


def test_a_list_of_alternatives_after_a_colon(read):
    result = read("One of the following: turn on the lamp, or light the fire")
    assert atoms(result) == ["lampOn", "fireOn"] and relations(result) == [("or", "|", 0, 1)]


def test_a_bound_after_opening_filler_is_the_whole_task(read):
    (bound,) = read("You have 5 seconds to put out the fire and take the key").times
    assert (bound.seconds, bound.kind, bound.edge) == (5, "within", True)


@pytest.mark.parametrize("sentence", ["Don't pick up the key without putting out the fire first",
                                      "Make sure the fire is out by the time you pick up the key",
                                      "Pick up the key, having first put out the fire"])
def test_a_prerequisite_in_other_words(read, sentence):
    result = read(sentence)
    assert sorted(atoms(result)) == ["fireOff", "itemOnRobot(key)"] and not any(c.negated for c in result.clauses)
    (relation,) = result.connectives
    assert relation.kind == "before" and atoms(result)[relation.first] == "fireOff"


@pytest.mark.parametrize("sentence", ["Provided the door is open, close it", "Given that the door is open, close it",
                                      "If it turns out the door is open, close it"])
def test_a_condition_in_other_words(read, sentence):
    result = read(sentence)
    assert atoms(result) == ["doorOpen", "doorClosed"] and relations(result) == [("if", "->", 0, 1)]


@pytest.mark.parametrize("sentence", ["If you can, put out the fire before picking up the key",
                                      "I would appreciate it if you put out the fire before picking up the key",
                                      "Would it be possible for you to put out the fire before grabbing the key?"])
def test_a_polite_if_is_not_a_condition(read, sentence):
    result = read(sentence)
    assert atoms(result) == ["fireOff", "itemOnRobot(key)"] and relations(result) == [("before", "U", 0, 1)]


def test_an_else_phrase_may_repeat_the_condition(read):
    result = read("Put the fire out if it's burning; if it's not burning, get the key")
    assert atoms(result) == ["fireOff", "fireOn", "itemOnRobot(key)"] and result.filler == ("burning",)
    assert relations(result) == [("if", "->", 1, 0), ("else", "->", 1, 2)]


def test_a_negator_in_the_third_person(read):
    result = read("It is important that the robot avoids colliding with walls at all times")
    assert atoms(result) == ["robotAtWall"] and result.clauses[0].negated


def test_until_keeps_its_meaning_without_a_negation(read):
    result = read("Keep the lamp on until you pick up the purple cube")
    assert relations(result)[0][:2] == ("until", "U") and relations(result)[0][2:] == (0, 1)


def test_if_else(read):
    result = read("If fire is on, turn off the fire, else pick up the key")
    assert atoms(result) == ["fireOn", "fireOff", "itemOnRobot(key)"]
    assert relations(result) == [("if", "->", 0, 1), ("else", "->", 0, 2)]
    result = read("When the fire burns put it out, otherwise grab the key")
    assert atoms(result) == ["fireOn", "fireOff", "itemOnRobot(key)"]
    assert [k.kind for k in result.connectives] == ["if", "else"]


@pytest.mark.parametrize(
    ("sentence", "atom", "operator"),
    [
        ("Never walk into water", "robotAtWater", "G"),
        ("Don't bump into walls", "robotAtWall", None),
        ("avoid hitting the wall", "robotAtWall", None),
        ("Always don\u2019t hit into walls", "robotAtWall", "G"),
        ("stay away from the water at all times", "robotAtWater", "G"),
        ("Keep the robot away from any water", "robotAtWater", None),
        ("walls are off limits", "robotAtWall", None),
    ],
)
def test_negation_scope(read, sentence, atom, operator):
    result = read(sentence)
    assert atoms(result) == [atom]
    assert result.clauses[0].negated
    assert [a.operator for a in result.adverbs] == ([operator] if operator else [])


def test_polarity_is_not_a_different_atom(read):
    assert atoms(read("turn the light off")) == ["lampOff"]
    assert atoms(read("turn the light on")) == ["lampOn"]
    assert atoms(read("the lamp is lit")) == ["lampOn"]
    assert atoms(read("put out the fire")) == ["fireOff"]


@pytest.mark.parametrize(
    "sentence",
    [
        "please pick up the purple cube",
        "Remember to pick up the purple cube",
        "make sure to pick up the purple cube, thanks",
        "you pick up the purple cube",
        "Could you please grab the violet block for me",
    ],
)
def test_filler_around_a_task(read, sentence):
    assert atoms(read(sentence)) == ["itemOnRobot(purpleCube)"]


def test_you_can_either(read):
    result = read("You can either sit on the chair or pick up the purple cube")
    assert atoms(result) == ["robotSittingOnChair", "itemOnRobot(purpleCube)"]
    assert relations(result) == [("or", "|", 0, 1)]


def test_telegraphic_text(read):
    result = read("go to 7 4 take green cube")
    assert atoms(result) == ["robotAt(7,4)", "itemOnRobot(greenCube)"]
    assert result.order == ((0, 1),)
    assert atoms(read("fire off then key")) == ["fireOff", "itemOnRobot(key)"]


@pytest.mark.parametrize(
    ("sentence", "kind", "order"),
    [
        ("Open the door and charge yourself", "and", ()),
        ("Open the door then charge yourself", "then", ((0, 1),)),
        ("Open the door and then charge yourself", "then", ((0, 1),)),
        ("First open the door, then charge yourself", "then", ((0, 1),)),
        ("Open the door before you charge yourself", "before", ((0, 1),)),
        ("Charge yourself after you open the door", "after", ((1, 0),)),
        ("Once the door is open, charge yourself", "once", ((0, 1),)),
        ("Open the door or charge yourself", "or", ()),
        ("Either open the door or charge yourself", "or", ()),
        ("When the door is open, charge yourself", "if", ((0, 1),)),
        ("Keep the door open until you charge yourself", "until", ((0, 1),)),
        ("Open the door unless you charge yourself", "if", ((1, 0),)),  # if you do not charge, open the door
        ("Open the door while you charge yourself", "while", ()),
    ],
)
def test_connectives(read, sentence, kind, order):
    result = read(sentence)
    assert [c.top.name for c in result.clauses] == (
        ["doorOpen", "chargerPlugged"] if "after" not in sentence else ["chargerPlugged", "doorOpen"]
    )
    assert [k.kind for k in result.connectives] == [kind]
    assert result.order == order
    if "unless" in sentence:
        assert [c.negated for c in result.clauses] == [False, True]
    assert result.order_known == (kind != "and")


def test_first_then_settles_the_order_of_and(read):
    result = read("Turn on the lamp first and pick up the purple cube")
    assert result.order == ((0, 1),) and result.order_known


@pytest.mark.parametrize(("sentence", "operator"), [("eventually open the door", "F"), ("always keep off the walls", "G")])
def test_temporal_adverbs(read, sentence, operator):
    assert [a.operator for a in read(sentence).adverbs] == [operator]


@pytest.mark.parametrize("sentence", [
    "Open the door within 8 seconds and keep it open until you hold the green cube, which must happen within 5 seconds",
    "Open the door in 8 seconds. Keep it open until you hold the green cube. Do it in 5 seconds.",
])
def test_a_clause_about_the_one_before_gives_it_its_bound(read, sentence):
    # a relative clause that names nothing, or an order only to do what was said: no task
    result = read(sentence)
    assert [c.top.text for c in result.clauses] == ["doorOpen", "itemOnRobot(greenCube)"]
    assert [(t.seconds, t.clause) for t in result.times] == [(8, 0), (5, 1)]


@pytest.mark.parametrize(("sentence", "atoms", "times"), [
    ("within 10 seconds check the fire and if it is on put it out", ["fireOn", "fireOff"], [(10, None)]),
    ("Take a look at the door, and if it's standing open, close it up.", ["doorOpen", "doorClosed"], []),
    ("If the door is open, close it. Check it in the first 10 seconds.", ["doorOpen", "doorClosed"], [(10, None)]),
    ("Check the door: if it is open, close it", ["doorOpen", "doorClosed"], []),
])
def test_a_check_before_a_condition_is_no_task(read, sentence, atoms, times):
    # the condition says what the check finds; a bound said with the check is the task's
    result = read(sentence)
    assert [c.top.text for c in result.clauses] == atoms
    assert [(t.seconds, t.clause) for t in result.times] == times


@pytest.mark.parametrize("sentence", [
    "within 5 seconds have the fire off and the key in your hand at the same time",
    "fire off + key in hand together, 5s",
])
def test_at_the_same_time_joins_with_while(read, sentence):
    result = read(sentence)
    assert [k.kind for k in result.connectives] == ["while"] and result.order_known


def test_bounds_of_a_clause_said_with_words_around_it(read):
    # on its own before a connective (after a remark): the clause before's
    result = read("Reach cell (7,4), where the green cube lies, within 10 seconds, and pick up the green cube "
                  "within 4 seconds")
    assert [(t.seconds, t.clause) for t in result.times] == [(10, 0), (4, 1)]
    # a bare duration said with the state of the clause before again: how long it lasts
    result = read("grab purple cube within 12s, hold it 25s")
    assert [(t.seconds, t.kind, t.clause) for t in result.times] == [(12, "within", 0), (25, "for", 0)]


def test_conditions_said_without_commas(read):
    # "and" sets a condition off from the order before it: its order is the one after it;
    # "make it stop": "it" is what is made to stop, not the one who acts
    result = read("if it is on put it out in 5 seconds and if it is off pick up the key. look at the fire first")
    assert [(k.kind, k.first, k.second) for k in result.connectives if k.kind == "if"] == [("if", 0, 1), ("if", 2, 3)]
    result = read("Look at the fire in ten seconds. If it burns, make it stop in ten seconds.")
    assert [c.top.text for c in result.clauses] == ["fireOn", "fireOff"]


def test_a_bound_with_at_most_after_it_is_a_deadline(read):
    result = read("take the green cube, 4 seconds tops")
    assert [(t.seconds, t.kind) for t in result.times] == [(4, "within")]


@pytest.mark.parametrize(("sentence", "atom", "seconds"), [
    ("Don't forget to put out the fire, and make sure it's done within 5 seconds", "fireOff", 5),
    ("Don't let fifteen seconds go by without picking up the purple cube", "itemOnRobot(purpleCube)", 15),
])
def test_a_reminder_is_an_order_not_a_negation(read, sentence, atom, seconds):
    result = read(sentence)
    assert [(c.top.text, c.negated) for c in result.clauses] == [(atom, False)]
    assert [(t.seconds, t.clause) for t in result.times] == [(seconds, 0)]


def test_immediately_is_a_one_step_deadline(read):
    result = read("open the door immediately")
    assert [(t.seconds, t.kind) for t in result.times] == [(1, "within")]


def test_time_bounds(read):
    result = read("Open the door within 8 seconds and then charge yourself in 6 s")
    assert [(t.seconds, t.kind, t.clause) for t in result.times] == [(8, "within", 0), (6, "within", 1)]
    result = read("Never walk into water for one thousand five hundred seconds")
    assert [(t.seconds, t.kind) for t in result.times] == [(1500, "for")]


@pytest.mark.parametrize(
    ("sentence", "atom"),
    [
        ("grab the violet block", "itemOnRobot(purpleCube)"),
        ("take the green box", "itemOnRobot(greenCube)"),
        ("pick up the green square", "itemOnRobot(greenCube)"),
        ("fetch the purple cuboid", "itemOnRobot(purpleCube)"),
        ("get the key", "itemOnRobot(key)"),
        ("go to (2,3)", "robotAt(2,3)"),
        ("put the key at location 6 1", "itemAt(key,6,1)"),
    ],
)
def test_parameters_from_words(read, sentence, atom):
    assert atoms(read(sentence)) == [atom]


def test_missing_parameters_say_what_to_ask(read):
    clause = read("pick up the cube").clauses[0]
    assert clause.top.text == "itemOnRobot(?)" and clause.top.atom is None
    (slot,) = clause.slots
    assert slot.value is None and slot.choices == ("purpleCube", "greenCube")
    assert slot.question == "Which cube do you mean: purple cube or green cube?"
    clause = read("pick up the thing").clauses[0]
    assert clause.slots[0].choices == ("key", "purpleCube", "greenCube")
    go = read("go there").clauses[0]
    assert go.top.name == "robotAt" and [s.question for s in go.slots] == ["Which x do you mean?", "Which y do you mean?"]


def test_pronoun_after_a_mention(read):
    result = read("walk to the green cube and pick it up")
    assert result.clauses[-1].top.text == "itemOnRobot(greenCube)"


def test_unclear_phrases_are_marked(read):
    result = read("bop the flurble")
    assert result.clauses[0].unclear


def test_json_form(read):
    data = read("Turn on the lamp before picking up the purple cube").to_json()
    assert [c["atom"] for c in data["clauses"]] == ["lampOn", "itemOnRobot(purpleCube)"]
    assert data["connectives"][0]["operator"] == "U"
    assert data["clauses"][0]["confidence"] > 0.5
    assert isinstance(data["clauses"][0]["runners_up"], list)


def test_a_clause_set_aside_joins_its_neighbours(read):
    result = read("Open the door, then turn on the lamp, and after that pick up the key")
    aside = result.without([1])
    assert atoms(aside) == ["doorOpen", "itemOnRobot(key)"]
    assert relations(aside) == [("then", "&", 0, 1)]
    assert aside.order == ((0, 1),) and aside.filler == ("turn on the lamp",)


@pytest.mark.parametrize(
    ("sentence", "header", "expected"),
    [
        ("Do one of three things: sit down on the chair, open the door, or pick up the key",
         "do one of 3 things", ["robotSittingOnChair", "doorOpen", "itemOnRobot(key)"]),
        ("Grab any one of the items: the key or the green cube", "grab any one of the items",
         ["itemOnRobot(key)", "itemOnRobot(greenCube)"]),
        ("Get to one of these cells: 2,2 or 6,4 or 8,0", "get to one of these cells",
         ["robotAt(2,2)", "robotAt(6,4)", "robotAt(8,0)"]),
    ],
)
def test_a_clause_that_announces_a_list_is_not_a_task(read, sentence, header, expected):
    result = read(sentence)
    assert atoms(result) == expected and result.filler[-1].endswith(header.split()[-1])
    assert {k.kind for k in result.connectives} == {"or"}


def test_a_thing_and_its_state_borrow_no_verb(read):
    result = read("pick up the purple cube, or sit on the chair, or lamp on")
    assert [c.text for c in result.clauses][-1] == "lamp on" and atoms(result)[-1] == "lampOn"


@pytest.mark.parametrize("sentence", ["lamp on, fire out, any order", "Two things, in any order: lamp on, fire out"])
def test_a_list_in_any_order_has_no_order(read, sentence):
    result = read(sentence)
    assert atoms(result) == ["lampOn", "fireOff"]
    assert relations(result) == [("and", "&", 0, 1)] and result.order == () and result.order_known


@pytest.mark.parametrize("sentence", [
    "Open the door and do not close it until you have picked up the green cube",
    "Before taking the green cube, open the door, and don't close it until the cube is in your hands",
])
def test_not_undoing_a_state_until_something_keeps_it_until_then(read, sentence):
    result = read(sentence)
    assert atoms(result) == ["doorOpen", "itemOnRobot(greenCube)"] or atoms(result) == ["itemOnRobot(greenCube)", "doorOpen"]
    (relation,) = result.connectives
    assert relation.operator == "U" and atoms(result)[relation.first] == "doorOpen"


@pytest.mark.parametrize(("sentence", "second"), [
    ("pick up the green cube, then put the cube down at (2,2)", "itemAt(greenCube,2,2)"),
    ("pick up the purple cube, then the other cube", "itemOnRobot(greenCube)"),
    ("pick up the purple cube, then a cube", "itemOnRobot(?)"),
])
def test_which_thing_a_determiner_picks(read, sentence, second):
    assert atoms(read(sentence))[1] == second


def test_the_one_who_acts_is_the_robot_not_a_thing(read):
    result = read("Turn the lamp on and keep it on until it picks up the purple cube")
    assert atoms(result) == ["lampOn", "itemOnRobot(purpleCube)"]
    assert relations(result) == [("until", "U", 0, 1)]


@pytest.mark.parametrize(("sentence", "expected"), [
    ("Turn on the lamp and then stay right there at the lamp for 5 seconds", ["lampOn", "robotAt(0,0)"]),
    ("Pick up the green cube and then stay where you are for 5 seconds", ["itemOnRobot(greenCube)", "robotAt(7,4)"]),
    ("Grab the green cube, then don't move off its cell for five seconds", ["itemOnRobot(greenCube)", "robotAt(7,4)"]),
    ("Douse the fire and then wait there for 6 seconds", ["fireOff", "robotAt(1,5)"]),
])
def test_staying_somewhere_after_a_task_is_being_at_that_place(read, sentence, expected):
    result = read(sentence)
    assert atoms(result) == expected and result.clauses[1].persists
    assert [(t.seconds, t.kind, t.clause) for t in result.times] == [(int(sentence.split()[-2].replace("five", "5")), "for", 1)]


@pytest.mark.parametrize(("sentence", "expected"), [
    ("Open the door first, charge after", ["doorOpen", "chargerPlugged"]),  # 'charge': tagged a noun
    ("so um, that fire - just shut it off for me", ["fireOff"]),  # 'that fire': no noun phrase in the parse
    ("fire off first, keep it off, then key", ["fireOff", "itemOnRobot(key)"]),  # 'fire': tagged a verb
])
def test_telegraphic_orders_keep_their_words(read, sentence, expected):
    assert atoms(read(sentence)) == expected


@pytest.mark.parametrize(("sentence", "negated"), [
    ("You must not douse the fire, light the lamp, or charge yourself at any time", [True, True, True]),
    ("at no point should the door get opened or the charger get plugged in", [True, True]),
    ("Hands off the key and the purple cube, always", [True, True]),
    ("don't touch the water and go to the lamp", [True, False]),  # with 'and': an order of its own
])
def test_a_negation_before_alternatives_denies_each(read, sentence, negated):
    assert [c.negated for c in read(sentence).clauses] == negated


@pytest.mark.parametrize(("sentence", "expected", "aside"), [
    ("It is kinda dark in here - just turn on the lamp", ["lampOn"], "the lamp is kinda dark in here"),
    ("There is a green cube at (7,4); go there and pick it up", ["robotAt(7,4)", "itemOnRobot(greenCube)"],
     "there is a green cube at ( 7,4 )"),
    ("See to it that the lamp is on, then pick up the purple cube", ["lampOn", "itemOnRobot(purpleCube)"], None),
])
def test_how_things_are_before_an_order_is_not_a_task(read, sentence, expected, aside):
    result = read(sentence)
    assert atoms(result) == expected and (aside is None or aside in result.filler)


def test_a_condition_the_classifier_cannot_read_is_kept(read):
    result = read("The fire - if it is going, turn it off")
    assert atoms(result) == ["fireOn", "fireOff"] and relations(result) == [("if", "->", 0, 1)]


def test_and_after_at_the_end_is_afterwards(read):
    assert relations(read("Please open door and after you take green cube")) == [("then", "&", 0, 1)]


def test_keeping_it_that_way_keeps_the_state_before(read):
    result = read("So, uh, get the door open first, yeah? And keep it that way till you've picked up the green cube")
    assert atoms(result) == ["doorOpen", "itemOnRobot(greenCube)"] and relations(result) == [("until", "U", 0, 1)]


def test_a_locative_negator_in_any_tense(read):
    result = read("I'd appreciate it if you stayed clear of the walls the whole time")
    assert atoms(result) == ["robotAtWall"] and result.clauses[0].negated


def test_a_pronoun_reading_that_leaves_a_parameter_open_counts_less(read):
    result = read("if there is no fire, grab the purple cube, but if it is burning, put it out")
    assert atoms(result)[-1] == "fireOff"


def test_one_who_has_something_is_the_robot(read):
    result = read("The robot, whenever it has the key, must keep out of the water")
    assert atoms(result) == ["itemOnRobot(key)", "robotAtWater"] and relations(result) == [("if", "->", 0, 1)]


def test_dropping_a_thing_is_putting_it_somewhere(read):
    # where: the dialogue takes it from the act beside it (tests/dialogue/test_shapes.py)
    assert atoms(read("Carry the green cube to cell 2,3 and drop it")) == ["itemAt(greenCube,2,3)", "itemAt(greenCube,?,?)"]


def test_a_list_header_before_filler_and_a_colon(read):
    result = read("Four things, in this order please: fire on, lamp on, door open, charger plugged in")
    assert atoms(result) == ["fireOn", "lampOn", "doorOpen", "chargerPlugged"]


def test_to_a_place_with_no_verb_is_going_there(read):
    result = read("to the charger first, then open the door")
    assert atoms(result) == ["robotAt(8,5)", "doorOpen"] and result.order == ((0, 1),)


def test_staying_away_from_a_thing_is_not_being_at_its_place(read):
    result = read("Stay away from the green cube and the purple cube")
    assert atoms(result) == ["robotAt(7,4)", "robotAt(4,0)"] and all(c.negated for c in result.clauses)


@pytest.mark.parametrize(("sentence", "expected"), [
    ("so, grab the key, and the lamp has to stay off the whole time", ["itemOnRobot(key)", "lampOff"]),
    ("Until you sit down on the chair, the lamp stays off.", ["robotSittingOnChair", "lampOff"]),
])
def test_a_thing_that_stays_off_is_its_state_not_a_place_to_avoid(read, sentence, expected):
    result = read(sentence)
    assert atoms(result) == expected and not any(c.negated for c in result.clauses)


def test_the_walls_stay_away_from_them_is_still_a_place_to_avoid(read):
    result = read("The walls, stay away from them")
    assert atoms(result) == ["robotAtWall"] and result.clauses[0].negated


def test_a_hyphen_inside_a_word_does_not_split_and_corners_are_places(read):
    result = read("Move to the upper-right corner cell, then wade into some water")
    assert atoms(result) == ["robotAt(8,0)", "robotAtWater"]


@pytest.mark.parametrize("sentence", [
    "so uh, first thing, turn the lamp on, and then after that, um, grab the purple cube",
    "you need to do two things, turning the lamp on and taking the purple cube, in any order",
])
def test_a_clause_naming_no_particular_thing_is_no_task(read, sentence):
    assert atoms(read(sentence)) == ["lampOn", "itemOnRobot(purpleCube)"]


def test_informal_and(read):
    result = read("stay out of the water n off the walls")
    assert atoms(result) == ["robotAtWater", "robotAtWall"] and relations(result)[0][0] == "and"


@pytest.mark.parametrize(("sentence", "expected", "kinds"), [
    ("Fire on: put it out. Else: get key.", ["fireOn", "fireOff", "itemOnRobot(key)"], ["if", "else"]),
    ("Lamp on? Turn it off. Lamp off? Start the fire.", ["lampOn", "lampOff", "lampOff", "fireOn"], ["if", "if"]),
    ("lamp off -> turn it on, else -> sit on chair", ["lampOff", "lampOn", "robotSittingOnChair"], ["if", "else"]),
    ("green cube in hand -> don't step on the door cell", ["itemOnRobot(greenCube)", "robotAt(5,3)"], ["if"]),
    ("fire off -> lamp on -> purple cube", ["fireOff", "lampOn", "itemOnRobot(purpleCube)"], ["then", "then"]),
])
def test_a_state_set_off_before_an_order_is_its_condition(read, sentence, expected, kinds):
    result = read(sentence)
    assert atoms(result) == expected and [r[0] for r in relations(result)] == kinds


@pytest.mark.parametrize("sentence", [
    "If fire is burning you turn off it, if not you take the key.",
    "If the fire is lit it should be extinguished; if not, the key should be picked up.",
    "if the fire's on, put it out, but if it's not, uh, just go grab the key",
    "in case the fire is burning, you put it out, in other case you take the key",
])
def test_the_order_after_a_condition_and_its_else(read, sentence):
    result = read(sentence)
    assert atoms(result) == ["fireOn", "fireOff", "itemOnRobot(key)"]
    assert [r[0] for r in relations(result)] == ["if", "else"]


@pytest.mark.parametrize(("sentence", "atom", "seconds"), [
    ("charge, stay connected 5 sec", "chargerPlugged", 5),
    ("sit down and remain seated for 4 seconds", "robotSittingOnChair", 4),
    ("wait at the lamp for like 6 seconds", "robotAt(0,0)", 6),
])
def test_staying_in_the_state_just_reached(read, sentence, atom, seconds):
    result = read(sentence)
    assert atoms(result) == [atom] and result.clauses[0].persists
    assert [(t.seconds, t.kind) for t in result.times] == [(seconds, "for")]


def test_staying_right_where_you_are(read):
    result = read("Pick up the key and then stay right where you are for 5 seconds")
    assert atoms(result) == ["itemOnRobot(key)", "robotAt(0,5)"] and result.clauses[1].persists


@pytest.mark.parametrize(("sentence", "expected"), [
    ("first you go at the chair, after you take the purple cube", ["robotAt(0,1)", "itemOnRobot(purpleCube)"]),
    ("First the door you open, after you charge yourself.", ["doorOpen", "chargerPlugged"]),
])
def test_first_a_after_b_is_a_then_b(read, sentence, expected):
    result = read(sentence)
    assert atoms(result) == expected and relations(result) == [("then", "&", 0, 1)]


def test_after_you_a_do_b_still_comes_after(read):
    result = read("first open the door, after you take the key pick up the green cube")
    assert relations(result)[-1] == ("after", "&", 1, 2)


def test_a_request_asked_as_a_question_is_no_condition(read):
    result = read("ok so the fire's out right now, um, could you light it and also grab the violet cube? whichever order")
    assert atoms(result) == ["fireOn", "itemOnRobot(purpleCube)"] and result.any_order


def test_any_one_of_the_following(read):
    result = read("Do any one of the following: sit on the chair, put out the fire, step into water, or open the door.")
    assert len(result.clauses) == 4 and {r[0] for r in relations(result)} == {"or"}


@pytest.mark.parametrize(("sentence", "expected"), [
    ("whenever u have the key stay out of water", ["itemOnRobot(key)", "robotAtWater"]),
    ("when the lamp is on never touch the water", ["lampOn", "robotAtWater"]),
])
def test_a_condition_ends_where_a_prohibition_begins(read, sentence, expected):
    result = read(sentence)
    assert atoms(result) == expected and relations(result) == [("if", "->", 0, 1)] and result.clauses[1].negated


def test_a_thing_then_a_colon_then_how_it_is_not_to_be(read):
    result = read("lamp: never on. door: never opened.")
    assert atoms(result) == ["lampOn", "doorOpen"] and all(c.negated for c in result.clauses)


def test_a_subordinate_clause_with_nothing_before_it_belongs_to_the_clause_before(read):
    result = read("no entering in water before the lamp is turned on, you must turn it on")
    assert atoms(result) == ["robotAtWater", "lampOn"]
    assert [(k.kind, k.first, k.second, k.denied) for k in result.connectives] == [("before", 1, 0, True)]


def test_what_an_until_waits_for_is_the_task_said_before(read):
    result = read("Could you pick up the green cube, making sure the door stays shut until you've got it?")
    assert atoms(result) == ["itemOnRobot(greenCube)", "doorClosed"] and relations(result) == [("until", "U", 1, 0)]


def test_unless_in_which_case_is_a_condition_with_an_else(read):
    result = read("Pick up the key unless the fire is burning, in which case extinguish it.")
    assert atoms(result) == ["itemOnRobot(key)", "fireOn", "fireOff"] and not result.clauses[1].negated
    assert sorted(relations(result)) == [("else", "->", 1, 0), ("if", "->", 1, 2)]


@pytest.mark.parametrize(("sentence", "expected"), [
    ("Okay, charge yourself — no wait, I mean, first open the door, and then go plug into the charger.",
     ["doorOpen", "chargerPlugged"]),
    ("Okay, get the green — no wait, sorry, open the gate first, and then, yeah, go snag the green cube.",
     ["doorOpen", "itemOnRobot(greenCube)"]),
    ("The fire: if it's burning, put it out. Otherwise — no wait, let me say it right — if it's already out, grab "
     "the key.", ["fireOn", "fireOff", "fireOff", "itemOnRobot(key)"]),
])
def test_what_the_speaker_takes_back_is_no_task(read, sentence, expected):
    assert atoms(read(sentence)) == expected


def test_informal_spellings_with_digits(read):
    result = read("turn fire off b4 grabbing key")
    assert atoms(result) == ["fireOff", "itemOnRobot(key)"] and relations(result) == [("before", "U", 0, 1)]


@pytest.mark.parametrize(("sentence", "denied"), [
    ("put out the fire, dont pick up the key until its out", True),
    ("Extinguish the fire, and before it is done you don't take the key.", True),
    ("Okay so, get the green cube — but make sure the door gets opened before you grab it.", False),
])
def test_what_a_before_waits_for_is_the_task_said_before(read, sentence, denied):
    result = read(sentence)
    assert len(result.clauses) == 2
    assert [(k.kind, k.denied) for k in result.connectives] == [("before", denied)]


def test_when_that_is_done_is_a_time_not_a_condition(read):
    assert relations(read("Open the door, and when that is done plug in the charger")) == [("once", "&", 0, 1)]


def test_an_until_clause_that_ends_in_got_it(read):
    result = read("Go get the green block, and, like, until you've actually got it, don't step on any walls, okay?")
    assert atoms(result) == ["itemOnRobot(greenCube)", "robotAtWall"]
    # kept off the walls until then (a place to keep away from stays negated: not "walls after")
    assert [(k.kind, k.first, k.second) for k in result.connectives] == [("until", 1, 0)]
    assert result.clauses[1].negated


@pytest.mark.parametrize("sentence", [
    "Lamp switch on and door open, both of them, any order you like.",
    "switch the lamp on and open the door, i do not mind which you do first",
])
def test_more_ways_to_leave_the_order_open(read, sentence):
    result = read(sentence)
    assert atoms(result) == ["lampOn", "doorOpen"] and result.any_order


def test_staying_off_with_no_place_after_it_is_a_state(read):
    result = read("Extinguish the fire and it must stay off during 30 seconds.")
    assert atoms(result) == ["fireOff"] and [(t.seconds, t.kind) for t in result.times] == [(30, "for")]
    assert read("lamp on. stay off (2,2).").clauses[1].negated


def test_a_filler_inside_a_condition_does_not_end_it(read):
    result = read("Um, so if the gate is, like, open, go ahead and close it, yeah.")
    assert atoms(result) == ["doorOpen", "doorClosed"] and relations(result) == [("if", "->", 0, 1)]


def test_the_else_phrase_ends_before_the_consequents_then(read):
    result = read("So, um, if the fire's on, snuff it out — but if it's not on, then, uh, just go pick up the key instead.")
    assert [r[0] for r in relations(result)] == ["if", "else"]


@pytest.mark.parametrize("sentence", [
    "Sit on the chair and remain sit, no standing up.",
    "Could you go sit down on the chair and, um, just stay seated there, don't get back up.",
])
def test_a_kept_state_said_again_is_kept_not_kept_until(read, sentence):
    result = read(sentence)
    assert atoms(result) == ["robotSittingOnChair"] and result.clauses[0].persists and not result.connectives


def test_a_condition_of_only_its_verb_says_the_last_state_again(read):
    result = read("When you are not on charger, connect to it; when you already are, take the green cube.")
    assert atoms(result) == ["chargerPlugged", "chargerPlugged", "chargerPlugged", "itemOnRobot(greenCube)"]
    assert [c.negated for c in result.clauses] == [True, False, False, False]
    assert atoms(read("If the fire's on, turn it off; if it's off, pick up the key"))[2] == "fireOff"


def test_what_need_not_be_done_is_no_task(read):
    result = read("Go over to the green block's spot, you don't need to pick it up, then move to (2,2)")
    assert atoms(result) == ["robotAt(7,4)", "robotAt(2,2)"]


@pytest.mark.parametrize(("sentence", "expected"), [
    ("Flick the light on first, then go get the purple block, it's dark over there.", ["lampOn", "itemOnRobot(purpleCube)"]),
    ("For forty seconds, stay off the walls and don't let the light come on, the baby's asleep.", ["robotAtWall", "lampOn"]),
    ("Could you drop the key off at the light in the corner? I always look for it there.", ["itemAt(key,0,0)"]),
    ("Keep the light on till you've sat down in the armchair, so you don't trip.", ["lampOn", "robotSittingOnChair"]),
    ("Turn on the lamp because it is getting dark", ["lampOn"]),
    ("Stay away from those puddles the whole time, you'll short circuit if you get wet.", ["robotAtWater"]),
    ("keep off the walls at all times - my husband built those himself and I'd hate to see them scuffed",
     ["robotAtWall"]),  # the remark goes on after "and", with a subject of its own
])
def test_a_remark_beside_the_orders_is_no_task(read, sentence, expected):
    result = read(sentence)
    assert atoms(result) == expected
    assert result.filler  # said, and reported as set aside


def test_a_remark_takes_its_adverbs_with_it(read):
    result = read("Could you drop the key off at the light in the corner? I always look for it there.")
    assert not result.adverbs


@pytest.mark.parametrize("sentence", ["If the lamp is on, you will turn it off", "pick up the key, then you will open the door",
                                      "so you gotta do two things, sit in the chair and kill the fire"])
def test_an_order_said_with_a_subject_is_no_remark(read, sentence):
    assert len(read(sentence).clauses) == 2


def test_not_touching_both_of_them_is_touching_neither(read):
    result = read("Leave both blocks alone")  # each named in turn, each left alone
    assert [c.top.text for c in result.clauses] == ["itemOnRobot(purpleCube)", "itemOnRobot(greenCube)"]
    assert all(c.negated for c in result.clauses)
    result = read("do not touch either block")
    assert result.clauses[0].negated and result.clauses[0].slots[0].source == "any"
    assert set(result.clauses[0].slots[0].choices) == {"purpleCube", "greenCube"}


def test_a_pronoun_in_a_second_condition_is_the_first_conditions_thing(read):
    result = read("Check the light: if it's on, go have a seat, and if it's off, turn it on for me.")
    assert atoms(result) == ["lampOn", "robotSittingOnChair", "lampOff", "lampOn"]
    assert atoms(read("if the lamp is on sit in the chair, if not turn it on"))[2] == "lampOn"


def test_a_condition_of_you_are_then_an_order(read):
    result = read("if ur not plugged in go charge, if you are go to the top left corner")
    assert atoms(result) == ["chargerPlugged", "chargerPlugged", "chargerPlugged", "robotAt(0,0)"]
    assert [c.negated for c in result.clauses] == [True, False, False, False]


def test_checking_a_thing_and_if_is_the_condition(read):
    result = read("Take a look at the door, and if it's standing open, close it up.")
    assert atoms(result) == ["doorOpen", "doorClosed"]
    assert atoms(read("if the doors open get the green cube, otherwise get the purple one"))[0] == "doorOpen"


@pytest.mark.parametrize("sentence", ["go to any corner", "The robot should reach one of the four corners",
                                      "Just go stand in a corner, any corner's fine"])
def test_any_of_the_places_a_word_names(read, sentence):
    result = read(sentence)
    assert len(result.clauses) == 1
    assert set(result.clauses[0].top.alternatives) == {(0, 0), (8, 0), (0, 6), (8, 6)}


def test_the_corner_alone_still_asks_which(read):
    clause = read("go to the corner").clauses[0]
    assert not clause.top.alternatives and clause.top.atom is None


@pytest.mark.parametrize(("sentence", "expected"), [
    ("pick up green cube dont go in the water at all", ["itemOnRobot(greenCube)", "robotAtWater"]),
    ("grab the key never sit on the chair", ["itemOnRobot(key)", "robotSittingOnChair"]),
])
def test_a_negator_after_a_whole_order_begins_another(read, sentence, expected):
    result = read(sentence)
    assert atoms(result) == expected
    assert [c.negated for c in result.clauses] == [False, True]


@pytest.mark.parametrize("sentence", ["Grab the purple block and hang on to it for half a minute",
                                      "pick up purple cube and hold it dont drop it for 30s",
                                      "The purple cube should end up in the robot's hand and stay there for 30 seconds"])
def test_holding_on_to_it_keeps_it(read, sentence):
    result = read(sentence)
    assert atoms(result) == ["itemOnRobot(purpleCube)"] and result.clauses[0].persists
    assert [t.seconds for t in result.times] == [30]


def test_staying_there_after_picking_up_is_staying_at_the_place(read):
    assert atoms(read("Pick up the key and then stay right where you are for 5 seconds")) == ["itemOnRobot(key)", "robotAt(0,5)"]


def test_or_so_after_a_number_is_filler(read):
    result = read("Open the gate and leave it open for fifteen seconds or so")
    assert atoms(result) == ["doorOpen"] and [t.seconds for t in result.times] == [15]


@pytest.mark.parametrize("sentence", [
    "Switch the light on and also pop over to the bottom right corner, whichever you get to first.",
    "sit down and turn off the fire, you decide which comes first",
    "open the door and grab the key, i really do not care about which one is first",
])
def test_indifference_and_order_leave_the_order_open(read, sentence):
    result = read(sentence)
    assert len(result.clauses) == 2 and result.any_order and result.order_known


def test_a_cell_said_with_any_order_is_still_a_task(read):
    result = read("go to 2,2 and to 6,4, order up to you")
    assert atoms(result) == ["robotAt(2,2)", "robotAt(6,4)"] and result.any_order


def test_next_to_says_where_not_when(read):
    result = read("Go over to the square at four, three and then open the door next to it.")
    assert atoms(result) == ["robotAt(4,3)", "doorOpen"]


def test_it_plugged_in_is_the_one_who_acts(read):
    result = read("The robot should not step into any puddle until it is plugged into the charger.")
    assert sorted(atoms(result)) == ["chargerPlugged", "robotAtWater"]


def test_what_the_speaker_needs_a_thing_for_is_a_remark(read):
    result = read("Leave the fire going until you've got the key in hand, I need the light to find it.")
    assert atoms(result) == ["fireOn", "itemOnRobot(key)"]
    assert atoms(read("I need the lamp on")) == ["lampOn"]


def test_a_kept_state_said_again_as_never_keeps_its_always(read):
    result = read("Grab the purple block, then go switch the lamp on, and, uh, the door, leave it shut, don't open it at any point.")
    assert atoms(result)[-1] == "doorClosed" and "G" in result.clauses[-1].adverbs


def test_kept_away_until_is_not_read_as_b_before_a(read):
    result = read("stay out of the water until you are sitting")
    assert result.clauses[0].negated and relations(result)[0][0] == "until"
    assert not read("do not pick up the key until the fire is out").clauses[0].negated  # the paper's: fire before key


def test_a_locative_negator_before_a_preposition_and_a_place(read):
    result = read("Sit down on chair, and never enter to the water during this.")
    assert atoms(result) == ["robotSittingOnChair", "robotAtWater"] and result.clauses[1].negated


def test_after_then_an_order_is_afterwards(read):
    assert relations(read("You take violet cube and after switch on the lamp"))[0][0] == "then"
    assert relations(read("after you pick up the key, open the door"))[0][0] == "after"
    assert [k.kind for k in read("please you take green cube, after go to the (2,3), after make lamp on").connectives] == [
        "then", "then"]


def test_a_time_bound_after_a_comma_at_the_end_of_a_sentence_is_its_clauses(read):
    result = read("First go to square (3, 0), within 8 seconds. Then put out the fire, within 20 seconds.")
    assert [(t.seconds, t.clause) for t in result.times] == [(8, 0), (20, 1)]


@pytest.mark.parametrize("sentence", ["1. Go to the fire. 2. Switch it off.", "Step one: go to the fire. Step two: switch it off."])
def test_the_numbers_of_a_list_of_steps_are_no_part_of_it(read, sentence):
    assert atoms(read(sentence))[-1] == "fireOff" and not any(c.text[0].isdigit() for c in read(sentence).clauses)


def test_a_state_with_a_word_of_when_is_no_statement(read):
    result = read("At some point the fire is off, and after that it's always off for twenty seconds.")
    assert atoms(result) == ["fireOff"] and set(result.clauses[0].adverbs) == {"F", "G"}


@pytest.mark.parametrize(("sentence", "expected", "kinds"), [
    ("Eventually the lamp should be on, after that at some point you sit in the chair, and only after that do you get up "
     "again.", ["lampOn", "robotSittingOnChair", "robotStandingUp"], ["then", "then"]),  # "only after that": then
    ("Would you be so good as to go over to the lamp, or to the chair, or perhaps to the door, dear? Any one of them will "
     "do.", ["robotAt(0,0)", "robotAt(0,1)", "robotAt(5,3)"], ["or", "or"]),  # "any one of them will do": a remark
])
def test_structure_words_of_loose_and_wordy_speakers(read, sentence, expected, kinds):
    result = read(sentence)
    assert atoms(result) == expected
    assert [k.kind for k in result.connectives] == kinds


def test_as_long_as_not_yet_is_until(read):
    result = read("Eventually turn the fire off, and keep it off as long as you haven't got the key yet.")
    assert ("until" in [k.kind for k in result.connectives])


def test_a_permission_only_after_may_only_forbid_until(read):
    result = read("You may sit on the chair only after the lamp is on")
    assert [(k.kind, k.denied) for k in result.connectives] == [("before", True)]
    assert [(k.kind, k.denied) for k in read("Sit on the chair only after the lamp is on").connectives] == [("before", False)]


def test_a_thing_said_with_a_is_any_of_them(read):
    slot = read("pick up a cube").clauses[0].slots[0]
    assert slot.source == "any" and set(slot.choices) == {"purpleCube", "greenCube"}


@pytest.mark.parametrize(("sentence", "expected"), [
    ("fire on? put out. else grab key", ["fireOn", "fireOff", "itemOnRobot(key)"]),
    ("if the lamp is on, switch off", ["lampOn", "lampOff"]),
])
def test_an_order_with_no_object_after_a_condition_acts_on_its_thing(read, sentence, expected):
    assert atoms(read(sentence)) == expected


@pytest.mark.parametrize(("sentence", "expected"), [
    ("I'd be ever so grateful if you would put out the fire and then fetch the key, please.", ["fireOff", "itemOnRobot(key)"]),
    ("I'd be ever so grateful if, should the fire be burning, you would kindly turn it off.", ["fireOn", "fireOff"]),
    ("Would you be so kind as to close the gate, should you find it open?", ["doorClosed", "doorOpen"]),
])
def test_a_wordy_polite_request_is_no_condition(read, sentence, expected):
    result = read(sentence)
    assert atoms(result) == expected
    assert [k.kind for k in result.connectives] == (["then"] if "fetch" in sentence else ["if"])


def test_within_the_next_is_a_window_from_now(read):
    # a deadline for what is to be done, a duration for what is to hold (the session decides)
    result = read("put out that fire, dear, within the next five seconds if you can manage it")
    assert atoms(result) == ["fireOff"] and [(t.seconds, t.kind) for t in result.times] == [(5, "window")]


def test_until_a_number_of_seconds_is_a_window_from_now(read):
    # as a German speaker says "bis": by then for what is to be done, till then for what is to hold
    result = read("Put out the Fire until 20 Seconds, please.")
    assert atoms(result) == ["fireOff"] and [(t.seconds, t.kind) for t in result.times] == [(20, "window")]


def test_more_informal_and_non_native_spellings(read):
    result = read("stay outta the water at all times k? thx")
    assert atoms(result) == ["robotAtWater"] and result.clauses[0].negated
    result = read("You open gate before of picking green cube.")
    assert atoms(result) == ["doorOpen", "itemOnRobot(greenCube)"] and relations(result)[0][0] == "before"


def test_leaving_a_thing_where_it_is_is_not_touching_it(read):
    result = read("Until the fire has been extinguished, leave the key where it is.")
    assert atoms(result) == ["fireOff", "itemOnRobot(key)"]  # not the key until then: the fire out before the key
    assert [(k.kind, k.first, k.second, k.denied) for k in result.connectives] == [("before", 0, 1, True)]


@pytest.mark.parametrize("sentence", ["Make sure the gate is open, and then take the key",
                                      "the gate is open within 10 seconds, and then take the key"])
def test_a_state_said_as_what_is_to_be_is_a_task(read, sentence):
    assert atoms(read(sentence)) == ["doorOpen", "itemOnRobot(key)"]


def test_a_state_said_before_an_order_is_why(read):
    assert atoms(read("Look, the gate is open, close it")) == ["doorClosed"]


def test_steps_numbered_on_one_line(read):
    result = read("1) open the gate 2) never pick up the key")
    assert atoms(result) == ["doorOpen", "itemOnRobot(key)"]
    assert result.clauses[1].negated


def test_a_pronoun_after_a_place_it_was_carried_to_is_the_thing(read):
    result = read("carry the key to the top left corner. drop it there")
    assert result.clauses[-1].text == "drop the key there"


@pytest.mark.parametrize(("sentence", "expected"), [
    ("if gate open take the key, if closed open it", ["doorOpen", "itemOnRobot(key)", "doorClosed", "doorOpen"]),
    ("check the gate within 10 seconds. if open close it", ["doorOpen", "doorClosed"])])
def test_a_condition_said_by_its_state_alone(read, sentence, expected):
    result = read(sentence)
    assert atoms(result) == expected
    assert all(kind == "if" for kind, *_ in relations(result))


def test_if_so_after_seeing_whether(read):
    result = read("I'd like you to see whether the fire is lit within 20 seconds; if so, put it out, and if not, grab the key")
    assert atoms(result) == ["fireOn", "fireOff", "itemOnRobot(key)"]
    assert [k.kind for k in result.connectives] == ["if", "else"]


def test_terse_orders_one_after_another(read):
    result = read("grab green cube open gate then grab purple cube")
    assert atoms(result) == ["itemOnRobot(greenCube)", "doorOpen", "itemOnRobot(purpleCube)"]


def test_how_a_verb_leaves_a_thing_is_no_new_order(read):
    result = read("leave the gate open the whole time")
    assert atoms(result) == ["doorOpen"] and "G" in result.clauses[0].adverbs


@pytest.mark.parametrize(("sentence", "expected"), [
    ("sit on the chair and stay there", "robotSittingOnChair"),  # a state of the one who acts, at a place
    ("pick up the key and stay there", "robotAt(0,5)"),  # an item names where it lay: the robot stays there
    ("go to the chair and stay there", "robotAt(0,1)")])
def test_staying_there_after_a_state_of_ones_own(read, sentence, expected):
    result = read(sentence)
    assert atoms(result)[-1] == expected and result.clauses[-1].persists


@pytest.mark.parametrize("sentence", ["Would you mind checking the gate within 10 seconds and, if it's open, shutting it?",
                                      "The robot has to check the gate within 10 seconds, and if it's open, have it closed."])
def test_a_check_said_politely_or_as_a_duty_is_no_task(read, sentence):
    result = read(sentence)
    assert atoms(result) == ["doorOpen", "doorClosed"]
    assert [(t.seconds, t.clause) for t in result.times] == [(10, None)]


def test_a_destination_after_a_list_is_each_ones(read):
    result = read("bring the key, the purple cube or the green cube to (3,5)")
    assert atoms(result) == ["itemAt(key,3,5)", "itemAt(purpleCube,3,5)", "itemAt(greenCube,3,5)"]
    assert [k.kind for k in result.connectives] == ["or", "or"]


def test_after_it_with_no_verb_agreeing_is_afterwards(read):
    result = read("Robot should open door, after it go plug at charger.")
    assert atoms(result) == ["doorOpen", "chargerPlugged"] and relations(result)[0][:1] == ("then",)


@pytest.mark.parametrize("sentence", ["Take the green cube and do not step in water before you have it.",
                                      "Robot must take green cube and not step on water before it have it."])
def test_what_is_had_is_a_thing_not_a_place(read, sentence):
    result = read(sentence)
    assert atoms(result) == ["itemOnRobot(greenCube)", "robotAtWater"]
    assert [(k.kind, k.denied) for k in result.connectives] == [("before", True)]


def test_a_pronoun_for_what_a_noun_is_of_is_the_thing(read):
    result = read("get hold of the key within 30 seconds and hang onto it for 10 seconds")
    assert atoms(result) == ["itemOnRobot(key)"] and result.clauses[0].persists


def test_a_list_after_a_header_with_its_actor_borrows_its_verb(read):
    result = read("The robot has to reach one of these: the top-right corner, the chair's cell, or the charger's cell.")
    assert atoms(result) == ["robotAt(8,0)", "robotAt(0,1)", "robotAt(8,5)"]
    assert [k.kind for k in result.connectives] == ["or", "or"]


def test_make_sure_a_state_after_a_condition_is_its_consequence(read):
    result = read("check the lamp; if it's on, make sure it's off within 20 seconds")
    assert atoms(result) == ["lampOn", "lampOff"] and relations(result) == [("if", "->", 0, 1)]


def test_what_to_keep_in_mind_is_no_task(read):
    result = read("First, keep in mind where the walls are. Second, do not hit any of them, ever.")
    assert atoms(result) == ["robotAtWall"] and result.clauses[0].negated


def test_what_is_let_be_is_the_state(read):
    result = read("Open the door in eight seconds. Do not let it close until you have the green block.")
    assert atoms(result) == ["doorOpen", "itemOnRobot(greenCube)"] and relations(result)[0][0] == "until"
    assert atoms(read("never let the gate be open")) == ["doorOpen"]


def test_reached_then_never_the_opposite_again_is_kept(read):
    result = read("Make sure the fire is off within 10 seconds, and don't let it be on again at any point "
                  "in the 15 seconds after that.")
    assert atoms(result) == ["fireOff"] and result.clauses[0].persists and "G" not in result.clauses[0].adverbs
    assert [(t.seconds, t.kind) for t in result.times] == [(10, "within"), (15, "window")]


def test_an_always_after_a_trailing_condition_is_the_orders(read):
    result = read("Don't sit on the chair while the fire is lit, at any point in the next forty-five seconds.")
    assert atoms(result) == ["robotSittingOnChair", "fireOn"]
    assert "G" in result.clauses[0].adverbs and "G" not in result.clauses[1].adverbs


def test_the_if_after_a_verb_of_finding_out_opens_what_is_checked(read):
    result = read("figure out if you're plugged in. If you're not, go plug in; if you already are, fetch the green cube.")
    assert atoms(result) == ["chargerPlugged", "chargerPlugged", "chargerPlugged", "itemOnRobot(greenCube)"]
    assert result.clauses[0].negated and relations(result) == [("if", "->", 0, 1), ("if", "->", 2, 3)]


def test_either_before_a_noun_in_a_list_says_any_of_them(read):
    result = read("pick up the key or either cube")
    assert atoms(result) == ["itemOnRobot(key)", "itemOnRobot(?)"]
    assert result.clauses[1].text == "pick up either cube"


def test_a_hedge_after_it_is_does_not_end_the_condition(read):
    result = read("Check the door: if it's open, close it. If it's, uh, already closed, then just go fetch the green block.")
    assert atoms(result) == ["doorOpen", "doorClosed", "doorClosed", "itemOnRobot(greenCube)"]
    assert relations(result) == [("if", "->", 0, 1), ("if", "->", 2, 3)]
    result = read("Please make sure that the lamp is turned on, and once it is, go ahead and pick up the purple cube")
    assert atoms(result) == ["lampOn", "itemOnRobot(purpleCube)"]


@pytest.mark.parametrize("sentence", [
    "Open the gate and then plug into the charger: the gate within 8 seconds, the charger within 6 seconds after",
    "Open the gate and plug into the charger - opening it in 8 seconds and plugging in within 6 seconds of that"])
def test_the_tasks_said_again_with_their_bounds_are_bounds(read, sentence):
    result = read(sentence)
    assert atoms(result) == ["doorOpen", "chargerPlugged"]
    assert [(t.seconds, t.clause) for t in result.times] == [(8, 0), (6, 1)]


@pytest.mark.parametrize(("sentence", "expected"), [
    ("walk to the gate, open the gate within 5 seconds", ["doorOpen"]),  # (the walk is the way there)
    ("pick up the key, pick up the purple cube within 10 seconds", ["itemOnRobot(key)", "itemOnRobot(purpleCube)"])])
def test_a_new_task_after_a_comma_is_not_a_restatement(read, sentence, expected):
    result = read(sentence)
    assert atoms(result) == expected
    assert [t.clause for t in result.times] == [len(expected) - 1]  # the bound stays the last task's


def test_a_check_among_restated_bounds_is_the_whole_tasks(read):
    result = read("Shut the gate if it is open, checking within 10 seconds and shutting it within 5 seconds")
    assert atoms(result) == ["doorClosed", "doorOpen"]
    assert sorted((t.seconds, t.clause) for t in result.times) == [(5, 0), (10, None)]


@pytest.mark.parametrize("sentence", ["The key shall be picked up within 10 seconds.",
                                      "The robot ought to pick up the key within 10 seconds."])
def test_the_modals_of_a_specification_are_orders(read, sentence):
    assert atoms(read(sentence)) == ["itemOnRobot(key)"]


def test_neither_nor_denies_both(read):
    result = read("for 30 seconds the robot shall neither sit on the chair nor take the key")
    assert atoms(result) == ["robotSittingOnChair", "itemOnRobot(key)"]
    assert all(clause.negated for clause in result.clauses)


def test_a_state_joined_to_a_passive_is_its_subjects(read):
    result = read("the gate must be opened within 8 seconds and must remain open until the key is in your hand")
    assert atoms(result) == ["doorOpen", "itemOnRobot(key)"] and relations(result)[0][0] == "until"


def test_a_check_in_the_passive_before_if_so_is_the_condition(read):
    result = read("within 10 seconds, it shall be verified whether the lamp is on; if so, it shall be switched off")
    assert atoms(result) == ["lampOn", "lampOff"] and relations(result) == [("if", "->", 0, 1)]


def test_an_order_left_open_in_words_that_make_no_clause(read):
    assert read("switch on the lamp and sit on the chair, doesn't matter which one first").order_known


def test_so_you_have_to_is_an_order_not_a_purpose(read):
    result = read("so you gotta open the gate, and then sit on the chair")
    assert atoms(result) == ["doorOpen", "robotSittingOnChair"]


def test_a_bound_in_more_seconds(read):
    result = read("open the gate within 8 seconds, and then plug into the charger within six more seconds")
    assert [(t.seconds, t.clause) for t in result.times] == [(8, 0), (6, 1)]


@pytest.mark.parametrize("sentence", [
    "If the lamp is on, switch it off; if it is off, sit on the chair. Look within 10 seconds, and do whichever it is within 5 seconds.",
    "Switch off the lamp if it is on, or sit on the chair if it is off - look within 10 seconds, and 5 seconds for whichever one applies."])
def test_a_bound_for_whichever_consequence_is_each_ones(read, sentence):
    result = read(sentence)
    consequences = [k.second for k in result.connectives if k.kind == "if"]
    assert sorted(t.clause for t in result.times if t.seconds == 5) == sorted(consequences)
    assert [t.clause for t in result.times if t.seconds == 10] == [None]
    assert "or" not in [k.kind for k in result.connectives]  # whichever holds, its order is done


def test_an_or_between_conditionals_on_unrelated_states_stays_a_choice(read):
    result = read("switch off the lamp if it is on, or sit on the chair if the gate is open")
    assert "or" in [k.kind for k in result.connectives]


@pytest.mark.parametrize("sentence", ["Within 20 seconds do one of these, I'm not fussed which: sit on the chair, "
                                      "put the fire out, or open the gate.",
                                      "Sit on the chair, put the fire out, or open the gate, i do not care which."])
def test_indifference_to_which_is_no_task_and_denies_nothing(read, sentence):
    result = read(sentence)
    assert atoms(result) == ["robotSittingOnChair", "fireOff", "doorOpen"]
    assert not any(clause.negated for clause in result.clauses) and [k.kind for k in result.connectives] == ["or", "or"]


def test_staying_said_after_once_there_keeps_the_task_before(read):
    result = read("sit down on the chair, and once you are down, stay put")
    assert atoms(result) == ["robotSittingOnChair"] and result.clauses[0].persists


def test_a_hedge_after_an_auxiliary_does_not_end_the_clause(read):
    result = read("keep the gate shut until you have, uh, picked up the key")
    assert atoms(result) == ["doorClosed", "itemOnRobot(key)"] and relations(result)[0][0] == "until"


def test_a_state_of_things_to_reach_is_no_place(read):
    result = read("get yourself to a point where the lamp is on and you are sitting on the chair at the same moment")
    assert atoms(result) == ["lampOn", "robotSittingOnChair"] and relations(result)[0][0] == "while"


def test_terse_conditions_on_a_thing_checked_and_said_by_a_participle(read):
    result = read("within 10 seconds check the lamp, if on switch off, if off sit on the chair")
    assert atoms(result) == ["lampOn", "lampOff", "lampOff", "robotSittingOnChair"]
    result = read("if sitting on chair stand up, if standing get the purple cube")
    assert atoms(result) == ["robotSittingOnChair", "robotStandingUp", "robotStandingUp", "itemOnRobot(purpleCube)"]
    assert relations(result) == [("if", "->", 0, 1), ("if", "->", 2, 3)]


@pytest.mark.parametrize(("sentence", "expected"), [
    ("pick up the block over by the charging station", "itemOnRobot(greenCube)"),  # the cube nearer the charger
    ("grab the cube that sits in the top row", "itemOnRobot(purpleCube)"),
    ("pick up the key lying right beside the fire", "itemOnRobot(key)"),
    ("turn off the fire at the bottom left, next to the key", "fireOff")])
def test_where_a_thing_is_tells_which_it_is_and_is_no_task(read, sentence, expected):
    result = read(sentence)
    assert atoms(result) == [expected]


@pytest.mark.parametrize(("sentence", "expected"), [
    ("bring the key to the chair", "itemAt(key,0,1)"),  # where to take it, not where it is
    ("drop the green cube at the chair", "itemAt(greenCube,0,1)")])
def test_a_place_after_a_verb_of_putting_is_where_it_goes(read, sentence, expected):
    assert atoms(read(sentence)) == [expected]


def test_what_is_looked_at_is_the_thing_not_where_it_is(read):
    result = read("take a look at the fireplace near the bottom-left corner; in case it's lit, put it out")
    assert atoms(result) == ["fireOn", "fireOff"] and relations(result) == [("if", "->", 0, 1)]


def test_a_place_named_alone_in_a_list_of_steps_is_where_to_go(read):
    result = read("top-left corner within 12s, then lamp on within 15s")
    assert atoms(result) == ["robotAt(0,0)", "lampOn"]


def test_from_there_is_no_place_to_go(read):
    result = read("get to the top right corner, and then from there switch on the lamp")
    assert atoms(result) == ["robotAt(8,0)", "lampOn"]


def test_once_done_it_is_the_task_before(read):
    result = read("close the gate, and once you've done it, make sure it stays shut")
    assert atoms(result) == ["doorClosed"] and result.clauses[0].persists


def test_the_order_left_open_after_a_stop(read):
    result = read("switch the lamp on and sit on the chair; which one first, it doesn't matter")
    assert atoms(result) == ["lampOn", "robotSittingOnChair"] and result.order_known


def test_a_chain_of_arrows_is_steps_one_after_another(read):
    result = read("lamp off -> sit on chair -> stand up -> open gate")
    assert atoms(result) == ["lampOff", "robotSittingOnChair", "robotStandingUp", "doorOpen"]
    assert [k.kind for k in result.connectives] == ["then"] * 3
    result = read("lamp off -> turn it on, else -> sit on chair")
    assert [k.kind for k in result.connectives] == ["if", "else"]


def test_terse_conditions_with_bounds_in_brackets(read):
    result = read("within 10s: fire on -> put out (5s); fire off -> grab key (5s)")
    assert atoms(result) == ["fireOn", "fireOff", "fireOff", "itemOnRobot(key)"]
    assert sorted((t.seconds, t.clause) for t in result.times if t.seconds == 5) == [(5, 1), (5, 3)]
    assert atoms(read("check fire (10s); if on -> off (10s)")) == ["fireOn", "fireOff"]


@pytest.mark.parametrize("sentence", ["fire off within 10s, stays off 20s",
                                      "put out the fire, and then make sure it keeps off for 20 seconds"])
def test_stays_off_said_of_a_thing_is_its_state_lasting(read, sentence):
    result = read(sentence)
    assert atoms(result) == ["fireOff"] and result.clauses[0].persists


def test_one_before_a_place_is_any_of_them_and_which_is_free(read):
    result = read("go in 12 seconds to one corner of the room, which corner is not important")
    assert len(result.clauses) == 1 and result.clauses[0].top.name == "robotAt"
    assert len(result.clauses[0].top.alternatives) == 4


@pytest.mark.parametrize("sentence", ["Fetch the purple-colored cube", "take the purple coloured block"])
def test_an_items_colour_said_as_coloured_names_it(read, sentence):
    """Once a rewrite of its own ("purple-colored" as "purple"), now read as typed."""
    best = read(sentence).clauses[0].atoms[0]
    assert (best.name, best.args) == ("itemOnRobot", ("purpleCube",))
