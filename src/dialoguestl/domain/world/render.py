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
DOOR = (120, 72, 40)  # a closed door's frame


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
    for lift in layout.lifts or ():  # two arrows, up and down, at the right of each of its cells
        for cell in lift.cells:
            _, y = _centre(world, cell)
            x = _box(world, cell)[2] - 8
            for sign in (-1, 1):
                tip = y + sign * 14
                pen.polygon([(x - 5, tip - sign * 7), (x + 5, tip - sign * 7), (x, tip)], fill=(70, 70, 90))
    devices = dict(state.devices)
    for device in layout.devices:
        cell = next(iter(device.cells))
        if device.passable and devices[device.name] not in device.passable:  # a closed door: a bar across its cell
            pen.rectangle(_box(world, cell, 2), fill=DOOR)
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


# Symbols for the things of a world that no room's mark takes, tried in turn after a thing's
# own first choice; the characters of the picture itself are never among them.
_SYMBOLS = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789&%$!?+~^<>=/|"
_DRAWN = {"#": "wall", ".": "floor", "*": "the path", "@": "the robot now"}


def symbols(world: FileWorld) -> dict[str, str]:
    """Each landmark, item, device and lift's symbol in the text picture (by its name): its
    number, or its name's first letter in lower case, or '=' for a lift, unless a room's mark
    or another thing has it, else the first free one."""
    layout = world.layout
    taken = {room.mark for room in layout.rooms} | set(_DRAWN)
    out = {}
    things = [(mark, mark.name[0]) for mark in layout.landmarks]
    things += [(thing, thing.name[0].lower()) for thing in (*layout.items, *layout.devices)]
    things += [(lift, "=") for lift in layout.lifts or ()]
    for thing, first in things:
        symbol = next(c for c in (first, *_SYMBOLS) if c not in taken)
        taken.add(symbol)
        out[thing.name] = symbol
    return out


def ascii_art(world: FileWorld, trace: Sequence[WorldState]) -> str:
    """Each level as rows of characters, the trace's last state: ``#`` wall, ``.`` open floor,
    each room by its own mark, ``*`` the path, ``@`` the robot now, and landmarks, items (where
    they lie), devices and lifts by symbols no mark has; a legend under it says which is what."""
    layout = world.layout
    state, visited = trace[-1], {s.robot for s in trace}
    symbol = symbols(world)
    rooms: dict[Position, str] = {cell: room.mark for room in layout.rooms for cell in room.cells}
    things: dict[Position, str] = {}
    for lift in layout.lifts or ():
        things |= {cell: symbol[lift.name] for cell in lift.cells}
    for mark in layout.landmarks:
        things[next(iter(mark.cells))] = symbol[mark.name]
    for device in layout.devices:
        things[next(iter(device.cells))] = symbol[device.name]
    for name, cell in state.items:
        if cell is not None:
            things[cell] = symbol[name]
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
                elif cell in things:
                    row += things[cell]
                elif cell in visited:
                    row += "*"
                else:
                    row += rooms.get(cell, ".")
            parts.append(row)
        rows.append("   ".join(parts))
    if layout.levels > 1:
        header = "   ".join(t.english.ljust(layout.width) for t in layout.level_things)
        rows.insert(0, header.rstrip())
    devices = dict(state.devices)
    legend = [f"{room.mark} {room.english}" for room in layout.rooms]
    legend += [f"{symbol[mark.name]} {mark.english}" for mark in layout.landmarks]
    legend += [f"{symbol[item.name]} {item.english}" for item in layout.items]
    legend += [f"{symbol[device.name]} {device.english} ({devices[device.name]})" for device in layout.devices]
    legend += [f"{symbol[lift.name]} {lift.english}" for lift in layout.lifts or ()]
    legend += [f"{c} {meaning}" for c, meaning in _DRAWN.items()]
    return "\n".join([*rows, *_packed(legend, max(72, len(rows[-1])))])


def _packed(entries: Sequence[str], width: int) -> list[str]:
    """The entries in lines of at most ``width`` characters, none split."""
    lines = [""]
    for entry in entries:
        if lines[-1] and len(lines[-1]) + 2 + len(entry) > width:
            lines[-1] += ","
            lines.append("")
        lines[-1] += f", {entry}" if lines[-1] else entry
    return lines
