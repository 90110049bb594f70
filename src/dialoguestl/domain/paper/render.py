"""Pictures of the grid world, like the paper's Figure 2: objects drawn recognisably,
and a demonstration's path drawn over the world. Also a terminal (ASCII) rendering."""

from __future__ import annotations

from collections.abc import Sequence

from PIL import Image, ImageDraw, ImageFont

from dialoguestl.domain.paper.world import GridState, GridWorld

CELL = 64
MARGIN = 24
FLOOR = (244, 241, 234)
GRID = (205, 200, 190)
ITEM_COLOURS = {"purpleCube": (142, 68, 173), "greenCube": (39, 174, 96)}


def picture_size(world: GridWorld) -> tuple[int, int]:
    return MARGIN + world.layout.width * CELL, MARGIN + world.layout.height * CELL


def draw(world: GridWorld, trace: Sequence[GridState], current: bool = False) -> Image.Image:
    """The world in the trace's first state (``current``: its last, for animation), with
    the robot's path over it (if it moves)."""
    state = trace[-1] if current else trace[0]
    image = Image.new("RGB", picture_size(world), FLOOR)
    pen = ImageDraw.Draw(image)
    font = ImageFont.load_default(size=13)
    layout = world.layout
    for x in range(layout.width):
        pen.text((MARGIN + x * CELL + CELL // 2, MARGIN // 2), str(x), fill=(90, 90, 90), font=font, anchor="mm")
    for y in range(layout.height):
        pen.text((MARGIN // 2, MARGIN + y * CELL + CELL // 2), str(y), fill=(90, 90, 90), font=font, anchor="mm")
    for x in range(layout.width):
        for y in range(layout.height):
            pen.rectangle(_box((x, y)), outline=GRID)
    for cell in layout.walls:
        _wall(pen, cell)
    for cell in layout.water:
        _water(pen, cell)
    painters = {"lamp": _lamp, "fire": _fire, "door": _door, "charger": _charger, "chair": _chair}
    on = {
        "lamp": state.lamp_on,
        "fire": state.fire_on,
        "door": state.door_open,
        "charger": state.charger_plugged,
        "chair": state.chair_occupied,
    }
    for thing, cell in layout.objects.items():
        painters[thing](pen, cell, on[thing])
    for item, cell in state.items:
        if cell is not None:
            _item(pen, item, cell)
    _path(pen, trace)
    _robot(pen, state)
    return image


def ascii_art(world: GridWorld, trace: Sequence[GridState]) -> str:
    """The world as text: one character a cell, the path as '*', then a legend."""
    state = trace[0]
    layout = world.layout
    grid = [["." for _ in range(layout.width)] for _ in range(layout.height)]
    for x, y in layout.walls:
        grid[y][x] = "#"
    for x, y in layout.water:
        grid[y][x] = "~"
    for step in trace[1:]:
        x, y = step.robot
        if grid[y][x] in ".#~":
            grid[y][x] = "*"
    letters = {
        "lamp": "L" if state.lamp_on else "l",
        "fire": "F" if state.fire_on else "f",
        "door": "D" if not state.door_open else "d",
        "charger": "Z" if state.charger_plugged else "z",
        "chair": "H",
    }
    for thing, (x, y) in layout.objects.items():
        grid[y][x] = letters[thing]
    for item, cell in state.items:
        if cell is not None:
            grid[cell[1]][cell[0]] = {"purpleCube": "P", "greenCube": "G", "key": "K"}.get(item, "I")
    x, y = state.robot
    grid[y][x] = "R"
    header = "   " + " ".join(str(x) for x in range(layout.width))
    rows = [f"{y:>2} " + " ".join(row) for y, row in enumerate(grid)]
    legend = (
        "R robot  L/l lamp on/off  F/f fire on/off  D/d door closed/open  Z/z charger plugged/unplugged\n"
        "H chair  K key  P purple cube  G green cube  # wall  ~ water  * path"
    )
    return "\n".join([header, *rows, legend])


def _box(cell, inset: int = 0) -> tuple[int, int, int, int]:
    x, y = cell
    left, top = MARGIN + x * CELL, MARGIN + y * CELL
    return left + inset, top + inset, left + CELL - inset, top + CELL - inset


def _centre(cell) -> tuple[int, int]:
    x, y = cell
    return MARGIN + x * CELL + CELL // 2, MARGIN + y * CELL + CELL // 2


def _wall(pen: ImageDraw.ImageDraw, cell) -> None:
    left, top, right, bottom = _box(cell)
    pen.rectangle((left, top, right, bottom), fill=(120, 110, 105))
    for row in range(4):
        y = top + row * CELL // 4
        pen.line((left, y, right, y), fill=(85, 78, 74), width=2)
        offset = (row % 2) * CELL // 4
        for x in range(left + offset, right, CELL // 2):
            pen.line((x, y, x, y + CELL // 4), fill=(85, 78, 74), width=2)


def _water(pen: ImageDraw.ImageDraw, cell) -> None:
    left, top, right, bottom = _box(cell)
    pen.rectangle((left, top, right, bottom), fill=(93, 173, 226))
    for row in (18, 34, 50):
        for x in range(left + 4, right - 12, 16):
            pen.arc((x, top + row - 6, x + 16, top + row + 6), 200, 340, fill=(235, 245, 251), width=2)


def _lamp(pen: ImageDraw.ImageDraw, cell, on: bool) -> None:
    cx, cy = _centre(cell)
    if on:
        for dx, dy in ((0, -26), (18, -18), (-18, -18), (24, 0), (-24, 0)):
            pen.line((cx + dx * 0.6, cy - 6 + dy * 0.6, cx + dx, cy - 6 + dy), fill=(241, 196, 15), width=3)
    bulb = (250, 215, 60) if on else (175, 175, 175)
    pen.ellipse((cx - 13, cy - 20, cx + 13, cy + 6), fill=bulb, outline=(90, 90, 90), width=2)
    pen.rectangle((cx - 7, cy + 6, cx + 7, cy + 14), fill=(110, 110, 110))
    pen.rectangle((cx - 12, cy + 18, cx + 12, cy + 24), fill=(80, 80, 80))
    pen.line((cx, cy + 14, cx, cy + 18), fill=(80, 80, 80), width=3)


def _fire(pen: ImageDraw.ImageDraw, cell, on: bool) -> None:
    cx, cy = _centre(cell)
    pen.line((cx - 20, cy + 22, cx + 20, cy + 14), fill=(120, 72, 40), width=6)
    pen.line((cx - 20, cy + 14, cx + 20, cy + 22), fill=(100, 60, 32), width=6)
    if on:
        outer = [(cx - 18, cy + 14), (cx - 20, cy - 4), (cx - 8, cy - 6), (cx - 6, cy - 24), (cx + 4, cy - 10),
                 (cx + 10, cy - 26), (cx + 20, cy - 2), (cx + 18, cy + 14)]
        inner = [(cx - 9, cy + 14), (cx - 10, cy + 2), (cx - 2, cy - 8), (cx + 4, cy + 2), (cx + 10, cy - 6), (cx + 9, cy + 14)]
        pen.polygon(outer, fill=(231, 76, 60))
        pen.polygon(inner, fill=(243, 156, 18))
    else:
        for i, dx in enumerate((-8, 2, 12)):
            pen.arc((cx + dx - 6, cy - 20 + i * 3, cx + dx + 6, cy - 4 + i * 3), 90, 270, fill=(150, 150, 150), width=2)


def _door(pen: ImageDraw.ImageDraw, cell, is_open: bool) -> None:
    left, top, right, bottom = _box(cell, 6)
    if is_open:
        pen.rectangle((left, top, right, bottom), fill=(60, 45, 35))
        pen.polygon([(left, top), (left + 16, top + 8), (left + 16, bottom + 6), (left, bottom)], fill=(160, 110, 60))
    else:
        pen.rectangle((left, top, right, bottom), fill=(160, 110, 60), outline=(100, 65, 30), width=3)
        pen.rectangle((left + 8, top + 8, right - 8, top + 24), outline=(100, 65, 30), width=2)
        pen.rectangle((left + 8, top + 30, right - 8, bottom - 8), outline=(100, 65, 30), width=2)
        pen.ellipse((right - 16, top + 24, right - 8, top + 32), fill=(241, 196, 15))


def _charger(pen: ImageDraw.ImageDraw, cell, plugged: bool) -> None:
    left, top, right, bottom = _box(cell, 12)
    pen.rounded_rectangle((left, top, right, bottom), radius=6, fill=(70, 75, 85))
    cx, cy = _centre(cell)
    bolt = [(cx + 3, cy - 16), (cx - 9, cy + 2), (cx - 1, cy + 2), (cx - 4, cy + 16), (cx + 9, cy - 3), (cx + 1, cy - 3)]
    pen.polygon(bolt, fill=(46, 204, 113) if plugged else (241, 196, 15))
    pen.line((cx, bottom, cx, bottom + 8), fill=(40, 40, 40), width=3)


def _chair(pen: ImageDraw.ImageDraw, cell, occupied: bool) -> None:
    cx, cy = _centre(cell)
    wood = (139, 90, 43)
    pen.rectangle((cx - 14, cy - 24, cx - 9, cy + 20), fill=wood)
    pen.rectangle((cx - 14, cy - 24, cx + 6, cy - 18), fill=wood)
    pen.rectangle((cx - 14, cy, cx + 16, cy + 6), fill=wood)
    pen.rectangle((cx + 11, cy + 6, cx + 16, cy + 20), fill=wood)
    if occupied:
        pen.ellipse((cx - 4, cy - 20, cx + 8, cy - 8), fill=(120, 120, 120))


def _item(pen: ImageDraw.ImageDraw, item: str, cell) -> None:
    cx, cy = _centre(cell)
    if item == "key":
        gold = (212, 172, 13)
        pen.ellipse((cx - 20, cy - 8, cx - 4, cy + 8), outline=gold, width=4)
        pen.line((cx - 4, cy, cx + 20, cy), fill=gold, width=4)
        pen.line((cx + 12, cy, cx + 12, cy + 8), fill=gold, width=3)
        pen.line((cx + 18, cy, cx + 18, cy + 6), fill=gold, width=3)
        return
    colour = ITEM_COLOURS.get(item, (128, 128, 128))
    dark = tuple(int(c * 0.65) for c in colour)
    light = tuple(min(255, int(c * 1.3) + 30) for c in colour)
    pen.polygon([(cx - 16, cy - 8), (cx - 8, cy - 16), (cx + 16, cy - 16), (cx + 8, cy - 8)], fill=light)
    pen.polygon([(cx + 8, cy - 8), (cx + 16, cy - 16), (cx + 16, cy + 8), (cx + 8, cy + 16)], fill=dark)
    pen.rectangle((cx - 16, cy - 8, cx + 8, cy + 16), fill=colour)


def _robot(pen: ImageDraw.ImageDraw, state: GridState) -> None:
    cx, cy = _centre(state.robot)
    body = (52, 101, 164)
    pen.line((cx, cy - 22, cx, cy - 14), fill=(60, 60, 60), width=2)
    pen.ellipse((cx - 3, cy - 26, cx + 3, cy - 20), fill=(231, 76, 60))
    pen.rounded_rectangle((cx - 15, cy - 14, cx + 15, cy + 6), radius=5, fill=body, outline=(30, 60, 100), width=2)
    pen.ellipse((cx - 9, cy - 8, cx - 3, cy - 2), fill="white")
    pen.ellipse((cx + 3, cy - 8, cx + 9, cy - 2), fill="white")
    pen.rectangle((cx - 11, cy + 7, cx + 11, cy + 20), fill=body)
    carried = [item for item, cell in state.items if cell is None]
    for i, item in enumerate(carried):
        colour = ITEM_COLOURS.get(item, (212, 172, 13))
        pen.rectangle((cx - 9 + i * 8, cy + 10, cx - 3 + i * 8, cy + 16), fill=colour)


def _path(pen: ImageDraw.ImageDraw, trace: Sequence[GridState]) -> None:
    cells = [state.robot for state in trace]
    if len(cells) < 2:
        return
    red = (200, 40, 40)
    points = [_centre(cell) for cell in cells]
    pen.line(points, fill=red, width=4, joint="curve")
    for before, after in zip(trace, trace[1:]):
        if before.robot == after.robot and before != after:  # an action on the spot: mark it
            cx, cy = _centre(after.robot)
            pen.ellipse((cx + 14, cy + 14, cx + 26, cy + 26), fill=red, outline="white", width=2)
    ex, ey = points[-1]
    pen.ellipse((ex - 7, ey - 7, ex + 7, ey + 7), outline=red, width=4)
