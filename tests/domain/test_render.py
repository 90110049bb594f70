import numpy as np

from dialoguestl.domain import load_domain
from dialoguestl.domain.paper.render import CELL, MARGIN, picture_size


def test_picture_has_the_grid_size_and_draws_the_path():
    world = load_domain("paper")
    still = np.asarray(world.picture(world.replay([])))
    assert still.shape == (MARGIN + 7 * CELL, MARGIN + 9 * CELL, 3)
    assert picture_size(world) == (MARGIN + 9 * CELL, MARGIN + 7 * CELL)
    moved = np.asarray(world.picture(world.replay(["up", "up", "left"])))
    # The path passes through cell (3, 4), which is empty floor in the still picture.
    left, top = MARGIN + 3 * CELL, MARGIN + 4 * CELL
    cell_still = still[top : top + CELL, left : left + CELL]
    cell_moved = moved[top : top + CELL, left : left + CELL]
    assert (cell_still != cell_moved).any()
    red = (cell_moved[..., 0] > 180) & (cell_moved[..., 1] < 80)
    assert red.sum() > 50


def test_object_states_change_the_picture():
    world = load_domain("paper")
    off = np.asarray(world.picture(world.replay([], {"lamp": "off"})))
    on = np.asarray(world.picture(world.replay([], {"lamp": "on"})))
    lamp = (slice(MARGIN, MARGIN + CELL), slice(MARGIN, MARGIN + CELL))
    assert (off[lamp] != on[lamp]).any()
    rest = (slice(MARGIN + CELL, None), slice(None))
    assert (off[rest] == on[rest]).all()


def test_ascii_art():
    world = load_domain("paper")
    text = world.ascii_art(world.replay(["up", "up"], {"door": "open"}))
    rows = text.splitlines()
    assert rows[0].split() == [str(x) for x in range(9)]
    assert rows[1 + 5].split()[1:] == ["K", "F", ".", "R", ".", "#", ".", ".", "z"]
    assert rows[1 + 3].split()[1:][3] == "*" and rows[1 + 3].split()[1:][5] == "d"
    assert "R robot" in text


def test_the_current_picture_shows_the_world_at_the_end_of_the_trace():
    world = load_domain("paper")
    trace = world.replay(["up"] * 5 + ["left"] * 3 + ["lampOn"], {"lamp": "off"})
    at_start, now = np.asarray(world.picture(trace)), np.asarray(world.picture(trace, current=True))
    lamp = (slice(MARGIN, MARGIN + CELL), slice(MARGIN, MARGIN + CELL))
    assert (at_start[lamp] != now[lamp]).any()  # lit, and the robot stands at it
    start_cell = (slice(MARGIN + 5 * CELL, MARGIN + 6 * CELL), slice(MARGIN + 3 * CELL, MARGIN + 4 * CELL))
    assert _blue(at_start[start_cell]) > _blue(now[start_cell])  # the robot has left its start cell


def _blue(cell: np.ndarray) -> int:
    """Pixels of the robot's blue body."""
    return int(((cell[..., 2] > 150) & (cell[..., 0] < 120)).sum())
