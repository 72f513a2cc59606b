#!/usr/bin/env python3
"""Generates the simulated environments of this folder (standard library only).

Each map is a ROS map_server pair NAME.pgm + NAME.yaml at 0.05 m per pixel plus a
picture NAME.png; the office also gets office.rooms.yaml (room names, boxes and
doors). World coordinates are metres; the YAML origin places the map so that
(0, 0) is the lower-left corner of the free space named in maps/README.md.

Run from anywhere: `python3 maps/make_maps.py [OUT_DIR]` (default: this folder).
The output is deterministic, so regenerating gives byte-identical files.
`python3 maps/make_maps.py --office-variant N [OUT_DIR]` writes only office_vN
(and office_vN.rooms.yaml): the office floor with its doors, screens and furniture
drawn from seed N, under the same rules (every office alike from the corridor, the
bare floor point-symmetric, the furniture hidden behind the screen).
The 1 km campus (0.1 m per pixel, 10^8 pixels) has its own generator, make_campus.py.
"""
import os
import random
import struct
import sys
import zlib

RES = 0.05          # metres per pixel
MARGIN = 0.5        # metres of unknown space around the walls
FREE, OCCUPIED, UNKNOWN = 254, 0, 205


class Canvas:
    """An occupancy image in world coordinates; pixel (col, row) row 0 = lowest y."""

    def __init__(self, x_min, y_min, x_max, y_max):
        self.ox = x_min - MARGIN
        self.oy = y_min - MARGIN
        self.width = int(round((x_max - x_min + 2 * MARGIN) / RES))
        self.height = int(round((y_max - y_min + 2 * MARGIN) / RES))
        self.pixels = [[UNKNOWN] * self.width for _ in range(self.height)]

    def _span(self, a0, a1, origin, size):
        lo = max(0, int(round((a0 - origin) / RES)))
        hi = min(size, int(round((a1 - origin) / RES)))
        return range(lo, hi)

    def fill(self, x0, y0, x1, y1, value):
        """Sets every pixel whose centre lies in [x0, x1) x [y0, y1)."""
        for row in self._span(y0, y1, self.oy, self.height):
            line = self.pixels[row]
            for col in self._span(x0, x1, self.ox, self.width):
                line[col] = value

    def free(self, x0, y0, x1, y1):
        self.fill(x0, y0, x1, y1, FREE)

    def block(self, x0, y0, x1, y1):
        self.fill(x0, y0, x1, y1, OCCUPIED)

    def walls(self, thickness):
        """Turns unknown pixels within `thickness` metres (Chebyshev) of free space into walls."""
        t = int(round(thickness / RES))
        near = [[False] * self.width for _ in range(self.height)]
        # Separable dilation of the free mask: rows, then columns.
        rows = []
        for line in self.pixels:
            prefix = [0]
            for v in line:
                prefix.append(prefix[-1] + (v == FREE))
            rows.append([prefix[min(self.width, c + t + 1)] - prefix[max(0, c - t)] > 0
                         for c in range(self.width)])
        for col in range(self.width):
            prefix = [0]
            for row in range(self.height):
                prefix.append(prefix[-1] + rows[row][col])
            for row in range(self.height):
                near[row][col] = prefix[min(self.height, row + t + 1)] - prefix[max(0, row - t)] > 0
        for row in range(self.height):
            line = self.pixels[row]
            for col in range(self.width):
                if line[col] == UNKNOWN and near[row][col]:
                    line[col] = OCCUPIED

    def label(self, x, y, text, scale=4):
        """Draws `text` (capital letters) centred at (x, y) into picture pixels (returned copy)."""
        return (x, y, text, scale)


# A 3 x 5 bitmap font for the room letters in the pictures.
FONT = {
    "A": ["010", "101", "111", "101", "101"], "B": ["110", "101", "110", "101", "110"],
    "C": ["011", "100", "100", "100", "011"], "D": ["110", "101", "101", "101", "110"],
    "E": ["111", "100", "110", "100", "111"], "F": ["111", "100", "110", "100", "100"],
    "G": ["011", "100", "101", "101", "011"], "H": ["101", "101", "111", "101", "101"],
    "I": ["111", "010", "010", "010", "111"], "J": ["001", "001", "001", "101", "010"],
    "K": ["101", "101", "110", "101", "101"], "L": ["100", "100", "100", "100", "111"],
}


def write_pgm(path, canvas, comment):
    with open(path, "wb") as f:
        f.write(b"P5\n# " + comment.encode() + b"\n")
        f.write(("%d %d\n255\n" % (canvas.width, canvas.height)).encode())
        for row in reversed(range(canvas.height)):  # top image row = highest y
            f.write(bytes(canvas.pixels[row]))


def write_yaml(path, image, canvas):
    with open(path, "w") as f:
        f.write("image: %s\n" % image)
        f.write("resolution: %.3f\n" % RES)
        f.write("origin: [%.3f, %.3f, 0.0]\n" % (canvas.ox, canvas.oy))
        f.write("negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")


def write_png(path, canvas, labels=(), marks=()):
    """Grey map picture (unknown light grey), room letters in blue, marks in red."""
    colours = {FREE: (255, 255, 255), OCCUPIED: (0, 0, 0), UNKNOWN: (200, 200, 200)}
    rows = [[colours[v] for v in canvas.pixels[r]] for r in range(canvas.height)]

    def put(col, row, rgb):
        if 0 <= col < canvas.width and 0 <= row < canvas.height:
            rows[row][col] = rgb

    for x, y, text, scale in labels:
        cx = int((x - canvas.ox) / RES)
        cy = int((y - canvas.oy) / RES)
        width = len(text) * 4 * scale - scale
        left, top = cx - width // 2, cy + 5 * scale // 2
        for i, ch in enumerate(text):
            for gy, bits in enumerate(FONT[ch]):
                for gx, bit in enumerate(bits):
                    if bit == "1":
                        for dy in range(scale):
                            for dx in range(scale):
                                put(left + (4 * i + gx) * scale + dx, top - gy * scale - dy,
                                    (30, 60, 220))
    for x, y in marks:
        cx, cy = int((x - canvas.ox) / RES), int((y - canvas.oy) / RES)
        for dy in range(-3, 4):
            for dx in range(-3, 4):
                if abs(dx) == abs(dy) or dx == 0 or dy == 0:
                    put(cx + dx, cy + dy, (220, 30, 30))

    def chunk(tag, data):
        body = tag + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    raw = b"".join(b"\x00" + bytes(c for px in rows[r] for c in px)
                   for r in reversed(range(canvas.height)))
    ihdr = struct.pack(">IIBBBBB", canvas.width, canvas.height, 8, 2, 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) +
                chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def save(out, name, canvas, comment, labels=(), marks=()):
    write_pgm(os.path.join(out, name + ".pgm"), canvas, comment)
    write_yaml(os.path.join(out, name + ".yaml"), name + ".pgm", canvas)
    write_png(os.path.join(out, name + ".png"), canvas, labels, marks)


def corridor(out):
    """23 m x 4.5 m, doors closed (0.15 m recesses, mirror symmetric), one box on the south side."""
    c = Canvas(-0.2, -0.35, 23.2, 4.85)
    c.free(0, 0, 23, 4.5)
    for xc in (3.5, 7.5, 11.5, 15.5, 19.5):  # closed doors every 4 m, symmetric about x 11.5, y 2.25
        c.free(xc - 0.5, -0.15, xc + 0.5, 0)
        c.free(xc - 0.5, 4.5, xc + 0.5, 4.65)
    c.walls(0.2)
    c.block(13.1, 0, 13.9, 0.6)  # the single obstacle (a cabinet against the south wall)
    save(out, "corridor", c, "amloc corridor: 23 x 4.5 m, one obstacle at x 13.1-13.9 m south")


# Every office has the same screen: a partition 0.9 m inside the door, 2 m wide,
# with 0.9 m gaps to the side walls. Through the door it hides the back of the
# room, so from the corridor and the doorway all offices look alike (paper §4.1:
# "the robot must move into one of the offices"); tests/sim/office_map_test.cc
# checks that no corridor pose sees any furniture. Room-local metres: x right along
# the corridor, y away from it; the interior is 3.8 x 4.0, its door at x 1.45-2.35.
# A south room is the point image of a north one, so its local x is mirrored.
ROOM_W, ROOM_D, DOOR_W = 3.8, 4.0, 0.9
DOOR_LEFT = 1.45
SCREEN = (0.9, 0.9, 2.9, 1.05)

# Furniture per office, in the same local metres, all at y >= 2.5: beyond what the
# door shows past the screen (y < 2.4 next to the side walls).
ROOM_FURNITURE = {
    "A": [(0.0, 3.7, 1.6, 4.0), (2.9, 2.9, 3.8, 3.45)],
    "B": [(0.0, 3.1, 0.8, 4.0)],
    "C": [(2.2, 3.7, 3.8, 4.0), (0.0, 3.7, 1.2, 4.0)],
    "D": [(1.2, 3.25, 2.6, 3.6)],
    "E": [(3.0, 3.1, 3.8, 4.0), (0.0, 2.5, 0.6, 2.95)],
    "F": [(0.0, 3.4, 2.0, 4.0)],
    "G": [(3.2, 2.5, 3.8, 2.9), (0.0, 3.8, 3.8, 4.0)],
    "H": [(0.0, 2.9, 0.7, 3.3), (3.1, 2.9, 3.8, 3.3)],
    "I": [(2.6, 3.5, 3.8, 4.0)],
    "J": [(0.0, 2.5, 0.5, 2.85), (1.0, 3.75, 2.8, 4.0)],
    "K": [(0.0, 3.3, 1.0, 4.0), (2.8, 3.3, 3.8, 4.0)],
    "L": [(1.5, 3.5, 2.3, 3.75), (3.2, 2.5, 3.8, 2.75)],
}


def on_grid(v):
    """Rounds metres to the pixel grid, so a floor and its point image match pixel for pixel."""
    return round(round(v / RES) * RES, 4)


def hidden_from_door(px, py, door_left, screen):
    """Whether no straight line from room-local point (px, py) through the doorway misses
    the screen. Every viewpoint (the door's 0.15 m channel, the ring of a robot standing in
    it, reaching 0.2 m into the room) lies in a convex hull; the lines through (px, py) and
    the hull cross the screen's far face in an interval spanned by the hull's corners, so
    the point is hidden when every corner's line crosses that face on the screen (taken a
    pixel narrower each side: pixels, not the box, block)."""
    sx0, sy0, sx1, sy1 = screen
    if py <= sy1:
        return False
    d = door_left
    corners = [(d, -0.15), (d + DOOR_W, -0.15), (d + DOOR_W, 0.0), (d + DOOR_W - 0.05, 0.2),
               (d + 0.05, 0.2), (d, 0.0)]
    for cx, cy in corners:
        x = px + (cx - px) * (py - sy1) / (py - cy)
        if not sx0 + RES <= x <= sx1 - RES:
            return False
    return True


def random_furniture(rng, door_left, screen):
    """One or two boxes against the back or a side wall, each wholly hidden from the door,
    with 0.7 m of passage behind the screen and 0.5 m between boxes."""
    boxes = []
    for _ in range(rng.choice((1, 2))):
        for _ in range(500):
            w, depth = on_grid(rng.uniform(0.4, 1.6)), on_grid(rng.uniform(0.25, 0.6))
            wall = rng.choice(("back", "left", "right"))
            if wall == "back":
                x0 = on_grid(rng.uniform(0, ROOM_W - w))
                box = (x0, ROOM_D - depth, x0 + w, ROOM_D)
            else:
                y0 = on_grid(rng.uniform(screen[3] + 0.7, ROOM_D - w))
                x0 = 0.0 if wall == "left" else ROOM_W - depth
                box = (x0, y0, x0 + depth, y0 + w)
            if box[1] < screen[3] + 0.7 or box[3] > ROOM_D or box[2] > ROOM_W:
                continue
            if any(box[0] < b[2] + 0.5 and b[0] < box[2] + 0.5 and
                   box[1] < b[3] + 0.5 and b[1] < box[3] + 0.5 for b in boxes):
                continue
            points = [(box[0] - RES + i * RES, box[1] - RES + j * RES)
                      for i in range(int(round((box[2] - box[0]) / RES)) + 3)
                      for j in range(int(round((box[3] - box[1]) / RES)) + 3)]
            if all(hidden_from_door(x, y, door_left, screen) for x, y in points):
                boxes.append(tuple(round(v, 4) for v in box))
                break
    return boxes


def office_variant_layout(variant):
    """The door, screen and furniture of office variant `variant`, drawn from its seed."""
    rng = random.Random(variant)
    door_left = on_grid(rng.uniform(0.9, ROOM_W - DOOR_W - 0.9))
    # The screen overhangs the door by 0.3-0.6 m each side, leaving >= 0.6 m to the walls.
    left = on_grid(rng.uniform(0.3, min(0.6, door_left - 0.6)))
    right = on_grid(rng.uniform(0.3, min(0.6, ROOM_W - 0.6 - door_left - DOOR_W)))
    depth = on_grid(rng.uniform(0.7, 1.2))
    screen = (on_grid(door_left - left), depth, on_grid(door_left + DOOR_W + right),
              on_grid(depth + 0.15))
    furniture = {name: random_furniture(rng, door_left, screen) for name in ROOM_FURNITURE}
    return door_left, screen, furniture


def office(out, map_name="office", door_left=DOOR_LEFT, screen=SCREEN, furniture=None):
    """A 23.8 m corridor between two rows of six offices with 0.9 m doors (paper Fig. 2)."""
    furniture = ROOM_FURNITURE if furniture is None else furniture
    wall = 0.15
    length, rooms = 24.0, 6
    south_top = 4.0
    corr_lo, corr_hi = south_top + wall, south_top + wall + 2.0
    north_lo = corr_hi + wall
    c = Canvas(-0.2, -0.2, length + 0.2, north_lo + 4.2)
    c.free(0.1, corr_lo, length - 0.1, corr_hi)
    records = []
    for side, names in (("north", "ABCDEF"), ("south", "GHIJKL")):
        for i, name in enumerate(names):
            x0, x1 = 4 * i + 0.1, 4 * i + 3.9
            y0, y1 = (north_lo, north_lo + 4.0) if side == "north" else (0.0, south_top)
            c.free(x0, y0, x1, y1)
            left = door_left if side == "north" else ROOM_W - DOOR_W - door_left
            dx0, dx1 = x0 + left, x0 + left + DOOR_W  # the 0.9 m door
            if side == "north":
                c.free(dx0, corr_hi, dx1, north_lo)
                door_y = corr_hi + wall / 2
            else:
                c.free(dx0, south_top, dx1, corr_lo)
                door_y = south_top + wall / 2
            records.append((name, side, (x0, y0, x1, y1), ((dx0 + dx1) / 2, door_y)))
    c.walls(0.2)
    screens = []
    for name, side, (x0, y0, x1, y1), _ in records:

        def to_world(lx0, ly0, lx1, ly1, mirrored=False):
            if mirrored:  # the point image of a north room's box: local x from the east
                lx0, lx1 = ROOM_W - lx1, ROOM_W - lx0
            if side == "north":  # local y grows away from the corridor: upwards
                return (x0 + lx0, y0 + ly0, x0 + lx1, y0 + ly1)
            return (x0 + lx0, y1 - ly1, x0 + lx1, y1 - ly0)  # downwards; x still left to right

        screens.append(to_world(*screen, mirrored=side == "south"))
        c.block(*screens[-1])
        for box in furniture[name]:
            c.block(*to_world(*box))
    labels = [((b[0] + b[2]) / 2, (b[1] + b[3]) / 2, name, 6) for name, _, b, _ in records]
    save(out, map_name, c,
         "amloc %s: corridor 23.8 x 2 m, offices A-F north, G-L south" % map_name, labels)
    with open(os.path.join(out, map_name + ".rooms.yaml"), "w") as f:
        f.write("# Offices of %s.yaml, world frame, metres. box: [x_min, y_min, x_max, y_max]\n"
                % map_name)
        f.write("# of the room's free interior; door: centre of the 0.9 m doorway in the\n")
        f.write("# corridor wall; screen: the partition inside the door. corridor: the free\n")
        f.write("# box of the corridor.\n")
        f.write("map: %s.yaml\n" % map_name)
        f.write("corridor: [0.100, %.3f, %.3f, %.3f]\n" % (corr_lo, length - 0.1, corr_hi))
        f.write("door_width: 0.9\nrooms:\n")
        for (name, side, (x0, y0, x1, y1), (dx, dy)), screen in zip(records, screens):
            f.write("  - {name: %s, side: %s, box: [%.3f, %.3f, %.3f, %.3f], door: [%.3f, %.3f],"
                    " screen: [%.3f, %.3f, %.3f, %.3f]}\n"
                    % ((name, side, x0, y0, x1, y1, dx, dy) + screen))


W = 1.6  # hallway width of the artificial environments


def hallway_loop(out):
    """A rectangular loop with a crossbar (two T-junctions) and four look-alike alcoves."""
    c = Canvas(-1.8, -0.2, 17.8, 10.2)
    c.free(0, 0, 16, W)
    c.free(0, 10 - W, 16, 10)
    c.free(0, 0, W, 10)
    c.free(16 - W, 0, 16, 10)
    c.free(8 - W / 2, 0, 8 + W / 2, 10)  # crossbar
    for x in (3.4, 11.4):  # alcoves (1.2 m wide, 1 m deep) opening off the inner walls
        c.free(x, W, x + 1.2, W + 1.0)
        c.free(x, 10 - W - 1.0, x + 1.2, 10 - W)
    c.free(-1.6, 4.4, 0, 5.6)  # the one distinguishing feature: a niche on the west side
    c.walls(0.2)
    save(out, "hallway_loop", c, "amloc hallway_loop: 16 x 10 m loop, crossbar, alcoves")


def hallway_grid(out):
    """Three by three hallways (crosses, T-junctions, corners) with one dead end."""
    c = Canvas(-0.2, -0.2, 18.2, 12.2)
    for y in (0, 6 - W / 2, 12 - W):
        c.free(0, y, 18, y + W)
    for x in (0, 9 - W / 2, 18 - W):
        c.free(x, 0, x + W, 12)
    c.free(4.5 - W / 2, W, 4.5 + W / 2, 3.2)  # dead-end stub off the south hallway
    c.walls(0.2)
    save(out, "hallway_grid", c, "amloc hallway_grid: 18 x 12 m, 3 x 3 hallway junctions")


def hallway_tee(out):
    """A 30 m hallway with five look-alike side branches (T-junctions), one with an L end."""
    c = Canvas(-0.2, -3.6, 30.2, 5.2)
    c.free(0, 0, 30, W)
    for i, x in enumerate((4, 9, 15, 21, 26)):  # 3.4 m deep, alternating north and south
        if i % 2 == 0:
            c.free(x - W / 2, W, x + W / 2, W + 3.4)
        else:
            c.free(x - W / 2, -3.4, x + W / 2, 0)
    c.free(21 + W / 2, -3.4, 22.9, -1.8)  # the longer branch turns east at its end
    c.walls(0.2)
    save(out, "hallway_tee", c, "amloc hallway_tee: 30 m hallway, five side branches")


def main():
    args = sys.argv[1:]
    variant = None
    if args[:1] == ["--office-variant"]:
        if len(args) < 2 or not args[1].isdigit():
            sys.exit("usage: make_maps.py [--office-variant N] [OUT_DIR]")
        variant, args = int(args[1]), args[2:]
    out = args[0] if args else os.path.dirname(os.path.abspath(__file__))
    os.makedirs(out, exist_ok=True)
    if variant is not None:
        door_left, screen, furniture = office_variant_layout(variant)
        office(out, "office_v%d" % variant, door_left, screen, furniture)
        return
    corridor(out)
    office(out)
    hallway_loop(out)
    hallway_grid(out)
    hallway_tee(out)


if __name__ == "__main__":
    main()
