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
