"""Pictures of a file world: each level's plan side by side, rooms in their colours, walls,
landmarks, items and devices, and a demonstration's path drawn over them. Also as text."""

from __future__ import annotations

from collections.abc import Sequence

from PIL import Image, ImageColor, ImageDraw, ImageFont

from dialoguestl.domain.world.world import FileWorld, Position, WorldState

CELL = 40
MARGIN = 28
GAP = 24  # between levels
FLOOR = (244, 241, 234)
WALL = (70, 70, 78)
GRID = (205, 200, 190)
PATH = (30, 30, 30)
ROBOT = (20, 20, 20)


def _origin(world: FileWorld, level: int) -> tuple[int, int]:
    return MARGIN + level * (world.layout.width * CELL + GAP), MARGIN


def _box(world: FileWorld, position: Position, inset: int = 0) -> tuple[int, int, int, int]:
    left, top = _origin(world, position[0])
    x, y = left + position[1] * CELL, top + position[2] * CELL
    return x + inset, y + inset, x + CELL - inset, y + CELL - inset


def _centre(world: FileWorld, position: Position) -> tuple[int, int]:
    x0, y0, x1, y1 = _box(world, position)
    return (x0 + x1) // 2, (y0 + y1) // 2


def _tint(colour: str | None, amount: float) -> tuple[int, int, int]:
    """The room's colour, mixed with the floor's (``amount`` of the colour)."""
    rgb = ImageColor.getrgb(colour) if colour else (180, 180, 180)
    return tuple(round(c * amount + f * (1 - amount)) for c, f in zip(rgb[:3], FLOOR))


def draw(world: FileWorld, trace: Sequence[WorldState], current: bool = False) -> Image.Image:
    """The world in the trace's first state (``current``: its last), with the robot's path."""
    layout = world.layout
    state = trace[-1] if current else trace[0]
    size = (2 * MARGIN + layout.levels * layout.width * CELL + (layout.levels - 1) * GAP,
            2 * MARGIN + layout.height * CELL)
    image = Image.new("RGB", size, FLOOR)
    pen = ImageDraw.Draw(image)
    font = ImageFont.load_default(size=12)
    big = ImageFont.load_default(size=15)
    room_of = {cell: room for room in layout.rooms for cell in room.cells}
    for level in range(layout.levels):
        left, top = _origin(world, level)
        if layout.levels > 1:
            pen.text((left, top - 6), layout.level_things[level].english, fill=(60, 60, 60), font=big, anchor="ls")
        for x in range(layout.width):
            for y in range(layout.height):
                cell = (level, x, y)
                if cell not in layout.open:
                    pen.rectangle(_box(world, cell), fill=WALL)
                    continue
                room = room_of.get(cell)
                pen.rectangle(_box(world, cell), fill=_tint(room.colour, 0.55) if room else FLOOR, outline=GRID)
    for room in layout.rooms:  # each room's name once per level, in its first row
        for level in sorted({c[0] for c in room.cells}):
            cells = sorted((c for c in room.cells if c[0] == level), key=lambda c: (c[2], c[1]))
            x0, y0, _, _ = _box(world, cells[0])
            pen.text((x0 + 3, y0 + 2), room.name, fill=tuple(c * 11 // 20 for c in _tint(room.colour, 1.0)), font=font)
    devices = dict(state.devices)
    for device in layout.devices:
        cell = next(iter(device.cells))
        pen.rectangle(_box(world, cell, 6), fill=(250, 250, 250), outline=(40, 40, 40))
        pen.text(_centre(world, cell), f"{device.name}\n{devices[device.name]}", fill=(20, 20, 20), font=font,
                 anchor="mm", align="center")
    for name, cell in state.items:
        if cell is not None:
            pen.rectangle(_box(world, cell, 11), fill=(120, 80, 40), outline=(40, 40, 40))
            pen.text(_centre(world, cell), name[:2], fill=(255, 255, 255), font=font, anchor="mm")
    _path(world, pen, trace)
    for mark in layout.landmarks:  # over the path, so its number shows
        cell = next(iter(mark.cells))
        pen.regular_polygon((*_centre(world, cell), CELL // 2 - 8), 5, fill=(255, 255, 255), outline=(40, 40, 40))
        pen.text(_centre(world, cell), mark.name, fill=(20, 20, 20), font=big, anchor="mm")
    pen.ellipse(_box(world, state.robot, 9), fill=ROBOT)
    return image


def _path(world: FileWorld, pen: ImageDraw.ImageDraw, trace: Sequence[WorldState]) -> None:
    """Lines between the cells the robot visits on a level; a ring where it climbs."""
    for before, after in zip(trace, trace[1:]):
        if before.robot == after.robot:
            continue
        if before.robot[0] == after.robot[0]:
            pen.line([_centre(world, before.robot), _centre(world, after.robot)], fill=PATH, width=3)
        else:
            for cell in (before.robot, after.robot):
                pen.ellipse(_box(world, cell, 5), outline=PATH, width=2)


def ascii_art(world: FileWorld, trace: Sequence[WorldState]) -> str:
    """Each level as rows of characters: ``#`` wall, a room's mark (its name's first letter
    in lower case), ``.`` open floor, a landmark's name, ``*`` the path, ``@`` the robot now."""
    layout = world.layout
    state, visited = trace[-1], {s.robot for s in trace}
    marks: dict[Position, str] = {}
    for room in layout.rooms:
        for cell in room.cells:
            marks[cell] = room.name[0].lower()
    for mark in layout.landmarks:
        marks[next(iter(mark.cells))] = mark.name[0]
    for device in layout.devices:
        marks[next(iter(device.cells))] = device.name[0].upper()
    for name, cell in state.items:
        if cell is not None:
            marks[cell] = name[0].upper()
    rows = []
    for y in range(layout.height):
        parts = []
        for level in range(layout.levels):
            row = ""
            for x in range(layout.width):
                cell = (level, x, y)
                if cell == state.robot:
                    row += "@"
                elif cell not in layout.open:
                    row += "#"
                elif cell in visited and cell not in marks:
                    row += "*"
                else:
                    row += marks.get(cell, ".")
            parts.append(row)
        rows.append("   ".join(parts))
    if layout.levels > 1:
        header = "   ".join(t.english.ljust(layout.width) for t in layout.level_things)
        rows.insert(0, header.rstrip())
    return "\n".join(rows)
