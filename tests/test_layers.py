"""The shape of the system: imports point only downward, and nothing above the domain
layer names the grid world."""

import ast
import re
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "src" / "dialoguestl"
ORDER = ["stl", "domain", "nl", "synth", "dialogue", "rl", "web", "cli"]  # cli starts the web server
# A thing's name as a word ("the door", "lampOn") or a camelCase part ("purpleCube",
# "GridWorld"), but not inside another word ("clamp").
GRID_WORDS = re.compile(
    r"(?<![A-Za-z])(?:lamp|cube|fire|door|charger|chair|water|wall|grid|paper|robotAt|itemOnRobot|itemAt)"
    r"|(?:Lamp|Cube|Fire|Door|Charger|Chair|Water|Wall|Grid|Paper)"
)


def _layer(path: Path) -> str:
    return path.relative_to(PACKAGE).parts[0].removesuffix(".py")


def _imported_layers(path: Path) -> set[str]:
    layers = set()
    for node in ast.walk(ast.parse(path.read_text())):
        names = [node.module or ""] if isinstance(node, ast.ImportFrom) else []
        if isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        for name in names:
            parts = name.split(".")
            if parts[0] == "dialoguestl" and len(parts) > 1:
                layers.add(parts[1])
    return layers


MODULES = [p for p in PACKAGE.rglob("*.py") if _layer(p) in ORDER]


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(PACKAGE)))
def test_imports_point_downward(path):
    layer = _layer(path)
    above = {other for other in _imported_layers(path) if other in ORDER and ORDER.index(other) > ORDER.index(layer)}
    assert not above, f"{path.name} ({layer}) imports from higher layers {above}"


GENERIC = [p for p in MODULES if _layer(p) in ORDER[2:6]] + [
    PACKAGE / "domain" / name for name in ("base.py", "demos.py", "benchmark.py")
] + list((PACKAGE / "stl").glob("*.py"))


@pytest.mark.parametrize("path", GENERIC, ids=lambda p: str(p.relative_to(PACKAGE)))
def test_generic_layers_do_not_name_the_grid_world(path):
    lines = path.read_text().splitlines()
    # Docstrings may name the grid world as an example; code, comments included, may not.
    for node in ast.walk(ast.parse("\n".join(lines))):
        body = getattr(node, "body", None)
        if isinstance(body, list) and body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
            if isinstance(body[0].value.value, str):
                for number in range(body[0].lineno - 1, body[0].end_lineno):
                    lines[number] = ""
    code = "\n".join(lines)
    found = sorted({m.group(0) for m in GRID_WORDS.finditer(code)})
    assert not found, f"{path.relative_to(PACKAGE)} names {found}"
