"""The drone world (Oh et al., 2019) scaled up: the same plan of six coloured rooms off one
corridor, stretched to ``side`` x ``side`` cells on ``floors`` floors, with a landmark on
each floor, for the planner's and DQN's benchmarks on big worlds.

    python benchmarks/worlds/scaled.py 60 5 > big.json   # then: dialoguestl world big.json
"""

from __future__ import annotations

import json
import sys

COLOURS = (("blue", "B"), ("green", "G"), ("orange", "O"), ("purple", "P"), ("red", "R"), ("yellow", "Y"))
# each floor's landmark: in which room (its colour), as the drone world has landmarks 1, 2, 3
LANDMARK_ROOMS = ("red", "blue", "yellow", "green", "purple", "orange", "red", "blue", "yellow")


def scaled_drone(side: int, floors: int) -> dict:
    """A world description: walls round the edge, three rooms above and three below a
    corridor across the middle, each room's doorway at its middle column."""
    width = (side - 4) // 3  # three rooms and two walls between them, inside the outer walls
    height = (side - 5) // 2  # rooms above and below: a wall, the corridor, a wall between
    rows = ["#" * side]
    tops, bottoms = COLOURS[:3], COLOURS[3:]
    doors = [1 + n * (width + 1) + width // 2 for n in range(3)]

    def band(rooms) -> str:
        row = "#" + "#".join(mark * width for _, mark in rooms) + "#"
        return row.ljust(side, "#")

    def wall_with_doors() -> str:
        return "".join("." if x in doors else "#" for x in range(side))

    rows += [band(tops)] * height
    rows.append(wall_with_doors())
    rows.append("#" + "." * (side - 2) + "#")
    corridor = len(rows) - 1
    rows.append(wall_with_doors())
    rows += [band(bottoms)] * height
    rows += ["#" * side] * (side - len(rows))
    centre = {name: (1 + n % 3 * (width + 1) + width // 2, (1 + height // 2) if n < 3 else (corridor + 2 + height // 2))
              for n, (name, _) in enumerate(COLOURS)}
    return {
        "format": "dialoguestl-world/1",
        "name": f"drone_{side}x{side}x{floors}",
        "about": f"The drone world's plan stretched to {side}x{side} cells on {floors} floors (benchmarks/worlds/scaled.py).",
        "untimed": True,
        "levels": floors,
        "map": rows,
        "nouns": {"room": ["room"], "level": ["floor", "level"], "landmark": ["landmark"]},
        "rooms": [{"name": name, "mark": mark, "english": f"{name} room", "colour": name} for name, mark in COLOURS],
        "landmarks": [{"name": n + 1, "at": [*centre[LANDMARK_ROOMS[n]], n + 1]} for n in range(floors)],
        "start": {"at": [side // 2, corridor, 1]},
        "atoms": {
            "robotIn": {"kind": "in_room", "holds": "the robot is in the {room}", "fails": "the robot is not in the {room}"},
            "robotOnFloor": {"kind": "on_level", "holds": "the robot is on {level}", "fails": "the robot is not on {level}"},
            "robotAtLandmark": {"kind": "at_landmark", "holds": "the robot is at {landmark}",
                                "fails": "the robot is not at {landmark}"},
        },
    }


if __name__ == "__main__":
    print(json.dumps(scaled_drone(int(sys.argv[1]), int(sys.argv[2])), indent=1))
