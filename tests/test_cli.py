import json
import subprocess
import sys
from pathlib import Path

from dialoguestl.cli import main

EXAMPLE = Path(__file__).parent.parent / "examples" / "running_example.json"
RUNNING = "F[0,15](lampOn & F[0,10](itemOnRobot(purpleCube)))"


def test_formula_report(capsys):
    assert main(["formula", RUNNING, "--signals", str(EXAMPLE)]) == 0
    out = capsys.readouterr().out
    assert "canonical   F[0,15](F[0,10](itemOnRobot(purpleCube)) & lampOn)" in out
    assert "Within 15 seconds the lamp is on, and within 10 seconds after that the robot holds the purple cube." in out
    assert "satisfied   yes" in out


def test_formula_json_has_robustness_per_step(capsys):
    assert main(["formula", "F[0,3](lampOn)", "--signals", str(EXAMPLE), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["satisfied"] is False
    assert report["robustness"][:2] == [-6.0, -5.0]
    assert len(report["robustness"]) == 15


def test_malformed_formula_is_one_line_with_caret(capsys):
    assert main(["formula", "F[0,15](lampOn &"]) == 2
    err = capsys.readouterr().err.splitlines()
    assert err[0] == "dialoguestl: formula: formula ends early; expected '!', '(', 'F', 'G', 'false', 'true' or a name at position 17"
    assert err[2].index("^") == 2 + len("F[0,15](lampOn &")


def test_missing_signal_and_missing_file(capsys, tmp_path):
    assert main(["formula", "F[0,3](doorOpen)", "--signals", str(EXAMPLE)]) == 2
    assert capsys.readouterr().err == "dialoguestl: no signal for atom 'doorOpen'\n"
    assert main(["formula", "a", "--signals", str(tmp_path / "none.json")]) == 2
    assert "does not exist" in capsys.readouterr().err
    bad = tmp_path / "bad.json"
    bad.write_text("{")
    assert main(["formula", "a", "--signals", str(bad)]) == 2
    assert "is not valid JSON" in capsys.readouterr().err


def test_module_entry_point_runs():
    result = subprocess.run(
        [sys.executable, "-m", "dialoguestl", "formula", "G[0,5](!robotAtWall)"], capture_output=True, text=True
    )
    assert result.returncode == 0, result.stderr
    assert "english     Throughout the first 5 seconds robotAtWall does not hold." in result.stdout


def test_check_paper_tasks(capsys, paper_tasks_file):
    assert main(["check", str(paper_tasks_file)]) == 0
    out = capsys.readouterr().out
    assert "17 tasks: 17 OK, 0 FAIL" in out
    assert "task_6   sequence     OK      F[0,12](lampOn U[0,8] itemOnRobot(purpleCube))" in out


def test_check_failing_and_malformed(capsys, tmp_path):
    bench = tmp_path / "bench.json"
    task = {"id": "t", "type": "single", "target": "F[0,2](fireOff)", "sentences": ["Turn off the fire"],
            "demos": {"positive": [["left", "left", "fireOff"]]}}
    bench.write_text(json.dumps({"world": "paper", "tasks": [task]}))
    assert main(["check", str(bench)]) == 1
    out = capsys.readouterr().out
    assert "FAIL" in out and "positive demo 1 violates the target" in out
    bench.write_text(json.dumps({"world": "paper", "tasks": [dict(task, target="F[0,2](")]}))
    assert main(["check", str(bench)]) == 2
    assert capsys.readouterr().err.startswith("dialoguestl: task 't': field 'target': formula ends early")


def test_render_png_and_ascii(capsys, tmp_path):
    demo = tmp_path / "demo.json"
    demo.write_text(json.dumps(["left", "left", "fireOff"]))
    out = tmp_path / "world.png"
    assert main(["render", "--state", "fire=on", "--demo", str(demo), "-o", str(out)]) == 0
    from PIL import Image

    assert Image.open(out).size == (600, 472)
    assert capsys.readouterr().out == f"wrote {out}\n"
    assert main(["render", "--state", "fire=off", "--demo", str(demo), "--ascii"]) == 0
    rows = capsys.readouterr().out.splitlines()
    assert rows[1 + 5] == " 5 K f * R . # . . z"  # the path runs left from the robot to the fire


def test_render_errors_are_one_line(capsys, tmp_path):
    demo = tmp_path / "demo.json"
    demo.write_text(json.dumps(["up", "pick:key"]))
    assert main(["render", "--demo", str(demo), "--ascii"]) == 2
    assert capsys.readouterr().err == "dialoguestl: step 2: 'pick:key' at (3, 4): the key is at (0, 5)\n"
    assert main(["render"]) == 2
    assert "give -o OUT.png, or --ascii" in capsys.readouterr().err
    assert main(["render", "--world", str(tmp_path / "none.json"), "--ascii"]) == 2
    assert "is neither a built-in domain" in capsys.readouterr().err


def test_signals_example_agrees_with_the_world(capsys):
    example = json.loads(EXAMPLE.read_text())
    from dialoguestl.domain import load_domain

    world = load_domain("paper")
    signals = world.signals(world.replay(example["demonstration"], {"lamp": "off"}), list(map(_atom, example["signals"])))
    assert {k: v.tolist() for k, v in signals.items()} == example["signals"]


def _atom(text):
    from dialoguestl.stl import parse

    return parse(text)


def test_formula_on_a_demo_uses_the_worlds_phrases(capsys):
    demo = Path(__file__).parent.parent / "examples" / "running_example_demo.json"
    assert main(["formula", RUNNING, "--state", "lamp=off", "--demo", str(demo)]) == 0
    out = capsys.readouterr().out
    assert "english     Within 15 seconds the lamp is on, and within 10 seconds after that the robot holds the purple cube." in out
    assert "satisfied   yes" in out


def test_parse_prints_clauses_connectives_and_order(capsys):
    assert main(["parse", "Before picking up the cube, turn on the lamp within 15 seconds"]) == 0
    out = capsys.readouterr().out
    assert "clause 0    'picking up the cube' -> itemOnRobot(?)" in out
    assert "ask: Which cube do you mean: purple cube or green cube?" in out
    assert "connective  'before': before (U) between clause 1 and clause 0, certain" in out
    assert "time        'within 15 seconds': within 15 seconds (clause 1)" in out


def test_parse_json(capsys):
    assert main(["parse", "Turn off fire, then get key", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert [c["atom"] for c in data["clauses"]] == ["fireOff", "itemOnRobot(key)"]
    assert data["connectives"][0]["kind"] == "then" and data["order"] == [[0, 1]]


def test_parse_rejects_empty_and_long_sentences(capsys):
    assert main(["parse", "  "]) == 2
    assert capsys.readouterr().err == "dialoguestl: the task is empty\n"
    assert main(["parse", "a" * 600]) == 2
    assert "at most 500" in capsys.readouterr().err


DEMO = Path(__file__).parent.parent / "examples" / "running_example_demo.json"
RUNNING_SENTENCE = "Turn on the lamp and then pick up the purple cube"


def test_learn_with_the_oracle(capsys):
    assert main(["learn", RUNNING_SENTENCE, "--state", "lamp=off", "--demo", str(DEMO), "--user", f"oracle:{RUNNING}"]) == 0
    out = capsys.readouterr().out
    assert "Q: Within how many seconds should the task be done?\nA: 15" in out
    assert f"formula       {RUNNING}" in out
    assert "english       Within 15 seconds the lamp is on, and within 10 seconds after that the robot holds" in out
    assert "ruled out" in out and "by the order: lampOn before itemOnRobot(purpleCube)" in out


def test_learn_scripted_json(capsys, tmp_path):
    answers = tmp_path / "answers.json"
    answers.write_text('["15", "10"]')
    assert main(["learn", RUNNING_SENTENCE, "--state", "lamp=off", "--demo", str(DEMO), "--user", f"scripted:{answers}",
                 "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["formula"] == RUNNING and result["interactions"] == 2
    assert [q["answer"] for q in result["questions"]] == [15, 10]


def test_learn_in_a_terminal_asks_again_on_a_bad_answer(tmp_path):
    process = subprocess.run(
        [sys.executable, "-m", "dialoguestl", "learn", RUNNING_SENTENCE, "--state", "lamp=off", "--demo", str(DEMO)],
        input="soon\n15\n10\n", capture_output=True, text=True, timeout=120,
    )
    assert process.returncode == 0, process.stderr
    assert "(please give a whole number of seconds, e.g. 10 (or 'no limit', or 'does not apply'))" in process.stdout
    assert f"formula       {RUNNING}" in process.stdout


def test_learn_errors_are_one_line(capsys, tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('["up", "pick:key"]')
    assert main(["learn", "pick up the key", "--demo", str(bad), "--user", "oracle:F[0,5](itemOnRobot(key))"]) == 2
    assert capsys.readouterr().err == "dialoguestl: positive demo 1: step 2: 'pick:key' at (3, 4): the key is at (0, 5)\n"
    assert main(["learn", "pick up the key", "--demo", str(DEMO), "--user", "wizard"]) == 2
    assert "expected terminal, scripted:FILE or oracle:FORMULA" in capsys.readouterr().err
    assert main(["learn", "pick up the key", "--demo", str(DEMO), "--user", "oracle:F[0,5](itemOnRobot(key)"]) == 2
    assert "formula ends early" in capsys.readouterr().err


def test_a_failed_learn_tells_the_questions_and_answers_that_led_there(capsys):
    """The oracle's task is none the sentence can say: each answer rules a reading out, and
    when none is left the exchanges are printed before the one error line."""
    argv = ["learn", RUNNING_SENTENCE, "--state", "lamp=off", "--demo", str(DEMO), "--user", "oracle:F[0,15](fireOff)"]
    assert main(argv) == 2
    captured = capsys.readouterr()
    assert captured.out.startswith("Q: Within how many seconds should the task be done?\nA: 15\nQ: ")
    assert "A: does not apply" in captured.out
    assert captured.err.count("\n") == 1 and "does not apply, you said, so the task is not" in captured.err
    assert main([*argv, "--json"]) == 2
    told = json.loads(capsys.readouterr().out)
    assert told["formula"] is None and told["questions"][0]["answer"] == 15 and "does not apply" in told["error"]


def test_bench_writes_json_and_markdown(capsys, tmp_path, paper_tasks_file):
    tasks = json.loads(paper_tasks_file.read_text())
    small = {"world": "paper", "tasks": [tasks["tasks"][2], tasks["tasks"][6], tasks["tasks"][7]]}
    small["tasks"][0]["sentences"] = ["Grab the purple block", "Zzzz the qqqq"]
    small["tasks"][2]["sentences"] = []  # demonstrations only: not in the table
    bench = tmp_path / "bench.json"
    bench.write_text(json.dumps(small))
    out_json, out_md = tmp_path / "report.json", tmp_path / "report.md"
    assert main(["bench", str(bench), "--json", str(out_json), "--markdown", str(out_md)]) == 0
    text = capsys.readouterr().out
    assert "#EFs" in text and "#UIs" in text and "overall" in text
    report = json.loads(out_json.read_text())
    rows = report["sentences"]
    assert [r["correct"] for r in rows] == [True, True, True]
    assert {"task", "sentence", "predicted", "correct", "enumerated", "interactions", "questions", "seconds"} <= set(rows[0])
    for row in rows:  # each question with the oracle's answer
        assert [e["question"] for e in row["exchanges"]] == row["questions"]
        assert all({"kind", "question", "answer"} == set(e) for e in row["exchanges"])
    assert any(row["exchanges"] for row in rows)
    assert report["overall"]["sentences"] == 3 and report["overall"]["success_rate"] == 1.0
    assert {"sentences", "success_rate", "mean_enumerated", "mean_interactions", "median_seconds", "mean_seconds"} <= set(
        report["tasks"][0])
    assert report["load_seconds"] >= 0 and [t["task"] for t in report["tasks"]] == ["task_2", "task_6"]
    assert out_md.read_text().startswith("| task | type |")
    for task in small["tasks"]:
        task["sentences"] = []
    bench.write_text(json.dumps(small))
    assert main(["bench", str(bench)]) == 2
    assert capsys.readouterr().err == f"dialoguestl: {bench}: the benchmark has no sentences to run\n"


def test_plan_prints_the_shortest_sequence_or_a_proof(capsys):
    assert main(["plan", "F[0,5](fireOff)"]) == 0
    assert capsys.readouterr().out.startswith("3 actions: left left fireOff")
    assert main(["plan", "F[0,3](itemOnRobot(purpleCube))"]) == 1
    captured = capsys.readouterr()
    assert captured.out == "" and captured.err.startswith("dialoguestl: no plan exists within the horizon of 3 steps")
    assert main(["plan", "F[0,3](itemOnRobot(purpleCube))", "--json"]) == 1  # why, in the JSON and on stderr
    captured = capsys.readouterr()
    assert json.loads(captured.out)["why"].startswith("no plan exists") and captured.err.count("\n") == 1
    assert main(["plan", "F[0,3](flying)"]) == 2
    assert "unknown atom 'flying'" in capsys.readouterr().err


def test_policy_trains_and_writes_model_and_pictures(capsys, tmp_path):
    model = tmp_path / "fire.zip"
    assert main(["policy", "F[0,5](fireOff)", "--steps", "800", "--seed", "1", "-o", str(model), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert model.exists() and Path(report["learning_curve"]).exists() and Path(report["path_picture"]).exists()
    assert report["optimum_length"] == 3 and report["episodes"] > 0
    from PIL import Image

    assert Image.open(report["path_picture"]).size == (600, 472)


def test_serve_refuses_an_unknown_world_in_one_line(capsys):
    assert main(["serve", "--world", "nowhere.json"]) == 2
    assert capsys.readouterr().err == ("dialoguestl: world 'nowhere.json' is neither a built-in domain (paper, "
                                       "cleanup, drone) nor a file\n")


def test_commands_that_need_no_language_or_learning_do_not_load_them():
    """`dialoguestl --help`, `formula`, `check`, `render` and `plan` start at once: they
    import neither the language models nor PyTorch."""
    heavy = ("torch", "spacy", "sentence_transformers", "sklearn", "stable_baselines3", "transformers")
    script = ("import sys\nfrom dialoguestl.cli import main\nfor argv in {argvs!r}:\n    main(argv)\n"
              "print(sorted(m for m in {heavy!r} if m in sys.modules))")
    argvs = [["--help"], ["formula", RUNNING], ["check", "benchmarks/paper/tasks.json"], ["render", "--ascii"],
             ["plan", "F[0,5](fireOff)"]]
    done = subprocess.run([sys.executable, "-c", script.format(argvs=argvs, heavy=heavy)], capture_output=True,
                          text=True, cwd=Path(__file__).parent.parent)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip().splitlines()[-1] == "[]"


def test_policy_stops_once_the_greedy_policy_is_optimal(capsys, tmp_path):
    model = tmp_path / "fire.zip"
    assert main(["policy", "F[0,5](fireOff)", "--steps", "30000", "-o", str(model), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["satisfied"] and report["episode_length"] == report["optimum_length"] == 3
    assert report["stopped_early"] and report["steps"] < 30_000 / 5


def test_policy_goes_on_when_the_planner_gives_up(capsys, tmp_path, monkeypatch):
    from dialoguestl.rl import planner, train

    monkeypatch.setattr(train, "plan", lambda *args, **kwargs: planner.Plan(None, 10, 5, False, "time limit"))
    assert main(["policy", "F[0,5](fireOff)", "--steps", "30000", "-o", str(tmp_path / "m.zip"), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["planner"] == "stopped at its time limit" and report["optimum_length"] is None
    assert report["satisfied"] and report["stopped_early"]  # after 4 satisfying evaluations in a row


class _Terminal:
    """stderr as a terminal: what a progress bar writes there."""

    def __init__(self):
        import io

        self.written = io.StringIO()

    def isatty(self):
        return True

    def write(self, text):
        return self.written.write(text)

    def flush(self):
        pass


def test_progress_shows_at_a_terminal_and_never_under_json_or_in_a_pipe(capsys, monkeypatch):
    """The planner's search (and bench's and sweep's work) shows a bar on stderr at a terminal
    once it runs longer than a moment (here: at once), none under --json, none in a pipe."""
    from dialoguestl import cli
    from dialoguestl.rl import planner

    monkeypatch.setattr(cli, "PROGRESS_DELAY", 0)
    monkeypatch.setattr(cli, "PROGRESS_INTERVAL", 0)
    monkeypatch.setattr(planner, "PROGRESS_EVERY", 1)
    assert main(["plan", "F[0,5](fireOff)"]) == 0  # (capsys's stderr is no terminal)
    assert capsys.readouterr().err == ""
    terminal = _Terminal()
    monkeypatch.setattr(sys, "stderr", terminal)
    assert main(["plan", "F[0,5](fireOff)"]) == 0
    assert "states" in terminal.written.getvalue() and "plans of at least" in terminal.written.getvalue()
    assert capsys.readouterr().out.startswith("3 actions: left left fireOff")
    terminal.written.truncate(0)
    assert main(["plan", "F[0,5](fireOff)", "--json"]) == 0
    assert terminal.written.getvalue() == "" and json.loads(capsys.readouterr().out)["actions"] == ["left", "left",
                                                                                                   "fireOff"]
    with cli._progress("sentences") as update:
        update(1, 4)
    assert "1/4" in terminal.written.getvalue()
