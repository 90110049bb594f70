from dialoguestl.web.store import Store


def test_sessions_and_answers_survive_a_new_store_on_the_same_file(db):
    store = Store(db)
    created = store.create("paper", "Pick up the purple cube", {"lamp": "off"}, [{"actions": ["up"], "positive": True}])
    assert store.add_answer(created, {"kind": "time", "question": "Within how many seconds?", "answer": 12})
    created.status, created.result = "done", {"formula": "F[0,12](itemOnRobot(purpleCube))"}
    store.save_outcome(created)

    again = Store(db).get(created.id)
    assert again == created
    assert Store(db).list()[0] == {"id": created.id, "created": created.created, "sentence": "Pick up the purple cube",
                                   "status": "done", "formula": "F[0,12](itemOnRobot(purpleCube))"}
    assert Store(db).get(created.id + 1) is None


def test_a_policy_that_was_training_when_the_server_stopped_is_marked_interrupted(db):
    store = Store(db)
    number = store.create("paper", "Turn off the fire", {}, [{"actions": ["left"], "positive": True}]).id
    store.start_policy(number, 5_000)
    store.update_policy(number, done_steps=1_200)
    assert store.policy(number).status == "running"

    policy = Store(db).policy(number)
    assert (policy.status, policy.steps, policy.done_steps) == ("interrupted", 5_000, 1_200)


def test_answers_are_compare_and_set(db):
    store = Store(db)
    created = store.create("paper", "Pick up the purple cube", {}, [{"actions": ["up"], "positive": True}])
    stale = store.get(created.id)
    assert store.add_answer(created, {"kind": "time", "question": "Q1", "answer": 12})
    assert not store.add_answer(stale, {"kind": "time", "question": "Q1", "answer": 99})  # answered meanwhile
    assert not store.take_back(stale)
    stale.status, stale.result = "done", {"formula": "from the stale answers"}
    store.save_outcome(stale)  # an outcome of other answers is not stored
    kept = store.get(created.id)
    assert [a["answer"] for a in kept.answers] == [12] and kept.result is None
    assert store.take_back(kept) and store.get(created.id).answers == []
