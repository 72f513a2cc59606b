#!/usr/bin/env python3
"""Generates maps/campus: a 1 km x 1 km building complex at 0.1 m per pixel.

Standard library only and deterministic: `python3 maps/make_campus.py [OUT_DIR]`
(default: this folder) rewrites campus.png (the ROS map image, 8-bit grey: free
254, occupied 0, unknown 205), campus.yaml and campus_preview.png (10x smaller)
byte for byte. The layout is described in maps/README.md.

The whole layout is drawn in integer decimetres (= pixels), world (0, 0) being
the lower-left corner of the free space, so no coordinate is ever rounded.
Everything random comes from SplitMix64 streams seeded per block, so changing
one block's rules does not reshuffle the others.

`--describe BX,BY` prints the rooms, hallways and doors of block (BX, BY) in
world metres, for planning a route through it.
"""
import os
import sys
import zlib
import struct

RES = 0.1                  # metres per pixel; all lengths below are in pixels (dm)
FREE, OCCUPIED, UNKNOWN = 254, 0, 205
EXTENT = 10000             # free space: x, y in [0, 1000 m)
FENCE = 3                  # the campus fence around it
MARGIN = 5                 # unknown outside the fence
BLOCKS = 10                # blocks per side
PITCH = EXTENT // BLOCKS   # 100 m from street centre to street centre
STREET = 120               # street width between two lots (12 m)
WALL = 2                   # interior walls
OUTER = 3                  # outer walls of a building
SEED = 20240514

MASK = (1 << 64) - 1


class Rng:
    """SplitMix64 (Steele, Lea and Flood 2014): a Weyl sequence and a mixer."""

    def __init__(self, *key):
        state = SEED
        for k in key:
            state = (state * 0x100000001B3 + k + 1) & MASK
        self.state = state
        for _ in range(3):
            self.next()

    def next(self):
        self.state = (self.state + 0x9E3779B97F4A7C15) & MASK
        z = self.state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
        return z ^ (z >> 31)

    def between(self, lo, hi):
        """Returns an integer in [lo, hi]."""
        return lo + self.next() % (hi - lo + 1)

    def chance(self, percent):
        """Returns True with probability percent / 100."""
        return self.next() % 100 < percent

    def pick(self, items):
        return items[self.next() % len(items)]


class Raster:
    """The map image as one bytearray, row 0 = lowest y; pixel (0, 0) at world (-8, -8) dm."""

    def __init__(self):
        self.off = FENCE + MARGIN
        self.width = self.height = EXTENT + 2 * self.off
        self.data = bytearray([UNKNOWN]) * (self.width * self.height)
        self.runs = {v: bytes([v]) * self.width for v in (FREE, OCCUPIED, UNKNOWN)}

    def fill(self, x0, y0, x1, y1, value):
        """Sets the pixels of world box [x0, x1) x [y0, y1) (decimetres)."""
        w = self.width
        c0, c1 = max(0, x0 + self.off), min(w, x1 + self.off)
        r0, r1 = max(0, y0 + self.off), min(self.height, y1 + self.off)
        if c0 >= c1 or r0 >= r1:
            return
        run = self.runs[value][:c1 - c0]
        data = self.data
        for r in range(r0, r1):
            data[r * w + c0:r * w + c1] = run

    def free(self, box):
        self.fill(*box, FREE)

    def block(self, box):
        self.fill(*box, OCCUPIED)


def overlaps(a, b, gap=0):
    return a[0] < b[2] + gap and b[0] < a[2] + gap and a[1] < b[3] + gap and b[1] < a[3] + gap


def metres(box):
    return "[%s]" % ", ".join("%.1f" % (v * RES) for v in box)


class Layout:
    """Collects what is drawn, for --describe."""

    def __init__(self):
        self.notes = {}

    def note(self, block, text):
        self.notes.setdefault(block, []).append(text)


# ---------------------------------------------------------------------------
# Buildings


class Frame:
    """A building's interior frame: u along its long axis, v across, from its inner corner."""

    def __init__(self, x0, y0, along_x):
        self.x0, self.y0, self.along_x = x0, y0, along_x

    def box(self, u0, v0, u1, v1):
        if self.along_x:
            return (self.x0 + u0, self.y0 + v0, self.x0 + u1, self.y0 + v1)
        return (self.x0 + v0, self.y0 + u0, self.x0 + v1, self.y0 + u1)


def furnish(raster, rng, frame, room, door_side, doors):
    """Puts desks, shelves, tables and cabinets into a room (u0, v0, u1, v1), clear of its doors."""
    u0, v0, u1, v1 = room
    w, d = u1 - u0, v1 - v0
    keep_clear = []
    for du0, du1 in doors:  # the way in: 1.5 m deep in front of each door
        if door_side == "lo":
            keep_clear.append((du0 - 6, v0, du1 + 6, v0 + 15))
        else:
            keep_clear.append((du0 - 6, v1 - 15, du1 + 6, v1))
    placed = []
    for _ in range(rng.between(0, 5)):
        kind = rng.pick(("shelf", "shelf", "desk", "desk", "table", "cabinet"))
        back = "hi" if door_side == "lo" else "lo"  # the wall opposite the door
        if kind == "shelf":  # against the back or a side wall
            if rng.chance(50):
                length = rng.between(8, max(8, min(30, w - 4)))
                a = rng.between(u0, max(u0, u1 - length))
                item = (a, v1 - 4, a + length, v1) if back == "hi" else (a, v0, a + length, v0 + 4)
            else:
                length = rng.between(8, max(8, min(30, d - 4)))
                a = rng.between(v0, max(v0, v1 - length))
                item = (u0, a, u0 + 4, a + length) if rng.chance(50) else (u1 - 4, a, u1, a + length)
        elif kind == "desk":  # 0.7 x 1.4 m against a wall
            if rng.chance(50):
                a = rng.between(u0, max(u0, u1 - 14))
                item = (a, v1 - 7, a + 14, v1) if back == "hi" else (a, v0, a + 14, v0 + 7)
            else:
                a = rng.between(v0, max(v0, v1 - 14))
                item = (u0, a, u0 + 7, a + 14) if rng.chance(50) else (u1 - 7, a, u1, a + 14)
        elif kind == "table":  # free standing, 1-1.6 x 1.6-2.4 m
            tw, td = rng.between(10, 16), rng.between(16, 24)
            if w < tw + 16 or d < td + 16:
                continue
            a, b = rng.between(u0 + 8, u1 - 8 - tw), rng.between(v0 + 8, v1 - 8 - td)
            item = (a, b, a + tw, b + td)
        else:  # a 0.5 m cabinet in a corner
            cu = u0 if rng.chance(50) else u1 - 5
            cv = v0 if rng.chance(50) else v1 - 5
            item = (cu, cv, cu + 5, cv + 5)
        item = (max(u0, item[0]), max(v0, item[1]), min(u1, item[2]), min(v1, item[3]))
        if item[0] >= item[2] or item[1] >= item[3]:
            continue
        if any(overlaps(item, k) for k in keep_clear) or any(overlaps(item, p, 7) for p in placed):
            continue
        placed.append(item)
        raster.block(frame.box(*item))


def lecture_hall(raster, rng, frame, room, door_side):
    """Rows of seats (0.5 m deep benches, 0.9 m apart) with an aisle on one side."""
    u0, v0, u1, v1 = room
    aisle_lo = rng.chance(50)
    a0, a1 = (u0 + 12, u1 - 4) if aisle_lo else (u0 + 4, u1 - 12)
    if door_side == "lo":
        rows = range(v0 + 20, v1 - 14, 14)
    else:
        rows = range(v1 - 25, v0 + 14, -14)
    for v in rows:
        raster.block(frame.box(a0, v, a1, v + 5))
    lectern = (u0 + (u1 - u0) // 2 - 6, v1 - 8, u0 + (u1 - u0) // 2 + 6, v1 - 4) \
        if door_side == "lo" else (u0 + (u1 - u0) // 2 - 6, v0 + 4, u0 + (u1 - u0) // 2 + 6, v0 + 8)
    raster.block(frame.box(*lectern))


def room_row(raster, rng, frame, layout, key, band, segment, hall_side):
    """Divides one band of a segment into rooms 3-6 m wide (some lecture halls, some
    service cores), each with a door onto the hallway on `hall_side`."""
    v0, v1 = band
    a, b = segment
    u = a
    while u < b:
        big = rng.chance(7) and b - u >= 100
        width = rng.between(80, 140) if big else rng.between(30, 60)
        if b - (u + width) < 30 + WALL:  # too little left for another room: take it
            width = b - u
        room = (u, v0, u + width, v1)
        u += width + WALL
        if not big and width <= 60 and rng.chance(4):
            layout.note(key, "service core %s (solid)" % metres(frame.box(*room)))
            continue  # stairs or a lift: left solid
        raster.free(frame.box(*room))
        ndoors = 2 if big or width > 90 else 1
        doors = []
        for i in range(ndoors):
            dw = rng.between(9, 12)
            lo = room[0] + 3 + i * (width // 2)
            hi = room[0] + (width // ndoors) * (i + 1) - 3 - dw
            du = rng.between(lo, max(lo, hi))
            doors.append((du, du + dw))
        opened = []
        for du0, du1 in doors:
            open_door = rng.chance(85) or (ndoors == 1 and width > 60)
            if hall_side == "hi":
                gap = (du0, v1, du1, v1 + WALL) if open_door else (du0, v1 + 1, du1, v1 + WALL)
            else:
                gap = (du0, v0 - WALL, du1, v0) if open_door else (du0, v0 - WALL, du1, v0 - 1)
            raster.free(frame.box(*gap))
            if open_door:
                opened.append((du0, du1))
        for du0, du1 in doors:  # noted at the middle of the doorway
            centre = frame.box(du0, v0 - WALL if hall_side == "lo" else v1, du1,
                               v0 if hall_side == "lo" else v1 + WALL)
            state = "open" if (du0, du1) in opened else "closed"
            layout.note(key, "room %s door %s at (%.2f, %.2f)" % (
                metres(frame.box(*room)), state, (centre[0] + centre[2]) * RES / 2,
                (centre[1] + centre[3]) * RES / 2))
        if big:
            lecture_hall(raster, rng, frame, room, hall_side)
        else:
            furnish(raster, rng, frame, room, hall_side, doors)


def building(raster, rng, layout, key, foot):
    """A building on footprint `foot` (x0, y0, x1, y1): outer walls, long hallways with
    double-loaded rows of rooms, cross hallways with entrances, doors."""
    x0, y0, x1, y1 = foot
    raster.block(foot)
    along_x = (x1 - x0) >= (y1 - y0)
    frame = Frame(x0 + OUTER, y0 + OUTER, along_x)
    length = (x1 - x0 if along_x else y1 - y0) - 2 * OUTER
    depth = (y1 - y0 if along_x else x1 - x0) - 2 * OUTER
    layout.note(key, "building %s, long axis %s" % (metres(foot), "x" if along_x else "y"))

    # Across: units of rooms | hallway | rooms, back to back.
    hall_w = rng.between(20, 30)
    room_d = rng.between(40, 70)
    unit = 2 * room_d + 2 * WALL + hall_w
    units = max(1, (depth + WALL) // (unit + WALL))
    spare = depth - (units * unit + (units - 1) * WALL)
    extra = [spare // (2 * units) + (1 if i < spare % (2 * units) else 0) for i in range(2 * units)]
    bands, halls = [], []
    v = 0
    for i in range(units):
        d_lo, d_hi = room_d + extra[2 * i], room_d + extra[2 * i + 1]
        bands.append(((v, v + d_lo), "hi"))
        v += d_lo + WALL
        halls.append((v, v + hall_w))
        v += hall_w + WALL
        bands.append(((v, v + d_hi), "lo"))
        v += d_hi + WALL

    # Along: segments between cross hallways about every 25-45 m.
    target = rng.between(250, 450)
    segments_n = max(1, (length + target // 2) // target)
    crosses = []
    for i in range(1, segments_n):
        cw = rng.between(20, 30)
        c = length * i // segments_n - cw // 2 + rng.between(-40, 40)
        crosses.append((c, c + cw))
    segments = []
    u = 0
    for c0, c1 in crosses:
        segments.append((u, c0 - WALL))
        u = c1 + WALL
    segments.append((u, length))

    for h0, h1 in halls:
        raster.free(frame.box(0, h0, length, h1))
        layout.note(key, "hallway %s" % metres(frame.box(0, h0, length, h1)))
    for c0, c1 in crosses:
        raster.free(frame.box(c0, 0, c1, depth))
        layout.note(key, "cross hallway %s" % metres(frame.box(c0, 0, c1, depth)))

    # Entrances: at both ends of every hallway; most are open, a closed one is a
    # 0.1 m recess in the outer wall (a locked door seen from outside).
    entrances = []
    for h0, h1 in halls:
        m, half = (h0 + h1) // 2, min(h1 - h0, 18) // 2
        entrances.append((-OUTER, m - half, 0, m + half, "end"))
        entrances.append((length, m - half, length + OUTER, m + half, "end"))
    for c0, c1 in crosses:
        m, half = (c0 + c1) // 2, min(c1 - c0, 18) // 2
        entrances.append((m - half, -OUTER, m + half, 0, "side"))
        entrances.append((m - half, depth, m + half, depth + OUTER, "side"))
    states = [rng.chance(75) for _ in entrances]
    if not any(states):
        states[0] = True
    for (u0, v0, u1, v1, where), is_open in zip(entrances, states):
        if is_open:
            gap = (u0, v0, u1, v1)
        elif where == "end":
            gap = (u0, v0, u0 + 1, v1) if u0 < 0 else (u1 - 1, v0, u1, v1)
        else:
            gap = (u0, v0, u1, v0 + 1) if v0 < 0 else (u0, v1 - 1, u1, v1)
        raster.free(frame.box(*gap))
        b = frame.box(u0, v0, u1, v1)
        layout.note(key, "entrance %s at (%.2f, %.2f)" % (
            "open" if is_open else "closed", (b[0] + b[2]) * RES / 2, (b[1] + b[3]) * RES / 2))

    for segment in segments:
        for band, hall_side in bands:
            room_row(raster, rng, frame, layout, key, band, segment, hall_side)


# ---------------------------------------------------------------------------
# Outdoors


def trees(raster, rng, area, avoid, spacing):
    """Tree trunks (0.6-0.9 m), benches and bins on a jittered grid over `area`, clear of
    the boxes in `avoid`."""
    x0, y0, x1, y1 = area
    for gy in range(y0 + spacing // 2, y1 - 10, spacing):
        for gx in range(x0 + spacing // 2, x1 - 10, spacing):
            x = gx + rng.between(-spacing // 4, spacing // 4)
            y = gy + rng.between(-spacing // 4, spacing // 4)
            kind = rng.between(0, 99)
            if kind < 25:  # a bench, 0.5 x 1.8 m, either way round
                item = (x, y, x + 18, y + 5) if rng.chance(50) else (x, y, x + 5, y + 18)
            elif kind < 35:  # a bin
                item = (x, y, x + 4, y + 4)
            elif kind < 92:
                t = rng.between(6, 9)
                item = (x, y, x + t, y + t)
            else:
                continue
            if item[0] < x0 or item[1] < y0 or item[2] > x1 or item[3] > y1:
                continue
            if any(overlaps(item, a) for a in avoid):
                continue
            raster.block(item)


def hedges(raster, rng, lot):
    """A hedge (0.4 m) around the lot, 1 m inside its edge, with gates of 3-5 m every
    10-22 m; returns the hedge boxes."""
    x0, y0, x1, y1 = lot
    boxes = []
    for side in range(4):
        lo, hi = (x0 + 10, x1 - 10) if side < 2 else (y0 + 10, y1 - 10)
        t = lo + rng.between(0, 60)  # a gate near every corner
        while t < hi - 40:
            length = min(rng.between(100, 220), hi - 40 - t)
            if length >= 20:
                if side == 0:
                    box = (t, y0 + 10, t + length, y0 + 14)
                elif side == 1:
                    box = (t, y1 - 14, t + length, y1 - 10)
                elif side == 2:
                    box = (x0 + 10, t, x0 + 14, t + length)
                else:
                    box = (x1 - 14, t, x1 - 10, t + length)
                raster.block(box)
                boxes.append(box)
            t += length + rng.between(30, 50)
    return boxes


def pavilions(raster, rng, area, avoid, count):
    """Up to `count` small solid outbuildings (kiosks, sheds: 3-7 m) in `area`, 3 m clear
    of the boxes in `avoid`; returns them."""
    x0, y0, x1, y1 = area
    placed = []
    for _ in range(8 * count):
        if len(placed) == count:
            break
        w, h = rng.between(30, 70), rng.between(30, 70)
        if x1 - x0 < w + 2 or y1 - y0 < h + 2:
            continue
        px, py = rng.between(x0, x1 - w), rng.between(y0, y1 - h)
        box = (px, py, px + w, py + h)
        if any(overlaps(box, a, 30) for a in avoid + placed):
            continue
        raster.block(box)
        placed.append(box)
    return placed


def plaza(raster, rng, layout, key, lot):
    """A courtyard: an arcade of pillars around it, a fountain, kiosks, planters, trees,
    benches and bins."""
    x0, y0, x1, y1 = lot
    inset = rng.between(20, 40)
    step = rng.between(40, 60)
    ax0, ay0, ax1, ay1 = x0 + inset, y0 + inset, x1 - inset, y1 - inset
    for x in range(ax0, ax1 - 5, step):
        raster.block((x, ay0, x + 6, ay0 + 6))
        raster.block((x, ay1 - 6, x + 6, ay1))
    for y in range(ay0, ay1 - 5, step):
        raster.block((ax0, y, ax0 + 6, y + 6))
        raster.block((ax1 - 6, y, ax1, y + 6))
    cx, cy = (x0 + x1) // 2 + rng.between(-80, 80), (y0 + y1) // 2 + rng.between(-80, 80)
    r = rng.between(20, 45)
    fountain = (cx - r, cy - r, cx + r, cy + r)
    raster.block(fountain)
    raster.free((cx - r, cy - r, cx - r + 4, cy - r + 4))  # chamfered corners
    raster.free((cx + r - 4, cy + r - 4, cx + r, cy + r))
    layout.note(key, "plaza %s, fountain %s" % (metres(lot), metres(fountain)))
    inner = (ax0 + 30, ay0 + 30, ax1 - 30, ay1 - 30)
    avoid = [fountain] + pavilions(raster, rng, inner, [fountain], rng.between(1, 3))
    for _ in range(rng.between(6, 12)):  # planters: low walls 0.4 m thick, 3-10 m long
        length = rng.between(30, 100)
        px, py = rng.between(inner[0], inner[2] - 100), rng.between(inner[1], inner[3] - 100)
        item = (px, py, px + length, py + 4) if rng.chance(50) else (px, py, px + 4, py + length)
        if not any(overlaps(item, a, 20) for a in avoid):
            raster.block(item)
            avoid.append(item)
    trees(raster, rng, (ax0 + 15, ay0 + 15, ax1 - 15, ay1 - 15),
          [(a[0] - 15, a[1] - 15, a[2] + 15, a[3] + 15) for a in avoid], rng.between(60, 90))


def parking(raster, rng, layout, key, lot):
    """A car park: rows of cars (1.8 x 4.5 m, 0.7 m apart) back to back, 6 m aisles, some
    gaps, a hedge around it."""
    x0, y0, x1, y1 = lot
    layout.note(key, "car park %s" % metres(lot))
    y = y0 + 60
    while y + 90 <= y1 - 60:
        for row_y in (y, y + 45):
            x = x0 + 40
            while x + 18 <= x1 - 40:
                if rng.chance(75):
                    raster.block((x, row_y, x + 18, row_y + 45))
                x += 25
        y += 90 + 60
    hedges(raster, rng, lot)


def lamp_posts(raster):
    """0.3 m posts every 25 m along both kerbs of every street."""
    for i in range(BLOCKS + 1):
        s = i * PITCH
        for kerb in (s - STREET // 2 + 8, s + STREET // 2 - 11):
            if kerb < 0 or kerb + 3 > EXTENT:
                continue
            for t in range(125, EXTENT, 250):
                raster.block((kerb, t, kerb + 3, t + 3))
                raster.block((t, kerb, t + 3, kerb + 3))


def lot_box(bx, by):
    return (bx * PITCH + STREET // 2, by * PITCH + STREET // 2,
            (bx + 1) * PITCH - STREET // 2, (by + 1) * PITCH - STREET // 2)


def building_lot(raster, rng, layout, key, lot, count):
    """One or two buildings on a lot, a hedge with gates around it, and a yard with
    sheds, trees, benches and bins."""
    x0, y0, x1, y1 = lot
    inner = (x0 + 40, y0 + 40, x1 - 40, y1 - 40)  # 3 m between the hedge and a building
    feet = []
    if count == 1:
        w, h = rng.between(600, inner[2] - inner[0]), rng.between(400, inner[3] - inner[1])
        fx, fy = rng.between(inner[0], inner[2] - w), rng.between(inner[1], inner[3] - h)
        feet.append((fx, fy, fx + w, fy + h))
    else:  # split across x or y with a walkway of 8-14 m
        split_x = rng.chance(50)
        walk = rng.between(80, 140)
        lo, hi = (inner[0], inner[2]) if split_x else (inner[1], inner[3])
        cut = (lo + hi) // 2 + rng.between(-40, 40)
        for a, b in ((lo, cut - walk // 2), (cut + walk // 2, hi)):
            if split_x:
                feet.append((a, inner[1] + rng.between(0, 80), b, inner[3] - rng.between(0, 80)))
            else:
                feet.append((inner[0] + rng.between(0, 80), a, inner[2] - rng.between(0, 80), b))
    for foot in feet:
        building(raster, rng, layout, key, foot)
    hedges(raster, rng, lot)
    yard = (x0 + 45, y0 + 45, x1 - 45, y1 - 45)
    clear = [(f[0] - 10, f[1] - 10, f[2] + 10, f[3] + 10) for f in feet]
    sheds = pavilions(raster, rng, yard, clear, rng.between(0, 3))
    trees(raster, rng, (x0 + 25, y0 + 25, x1 - 25, y1 - 25),
          [(f[0] - 30, f[1] - 30, f[2] + 30, f[3] + 30) for f in feet] +
          [(p[0] - 15, p[1] - 15, p[2] + 15, p[3] + 15) for p in sheds], rng.between(60, 90))


def campus(layout):
    raster = Raster()
    raster.block((-FENCE, -FENCE, EXTENT + FENCE, EXTENT + FENCE))
    raster.free((0, 0, EXTENT, EXTENT))
    for by in range(BLOCKS):
        for bx in range(BLOCKS):
            rng = Rng(bx, by)
            key = (bx, by)
            kind = rng.between(0, 99)
            lot = lot_box(bx, by)
            if kind < 70:
                building_lot(raster, rng, layout, key, lot, 1)
            elif kind < 82:
                building_lot(raster, rng, layout, key, lot, 2)
            elif kind < 92:
                plaza(raster, rng, layout, key, lot)
            else:
                parking(raster, rng, layout, key, lot)
    lamp_posts(raster)
    return raster


# ---------------------------------------------------------------------------
# Output


def png_chunk(tag, data):
    body = tag + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))


def write_png(path, width, height, rows):
    """Writes an 8-bit grey, non-interlaced PNG; `rows` yields the rows top first. A row
    equal to the one above is filtered with Up (all zeros), any other is stored unfiltered."""
    z = zlib.compressobj(9)
    parts = []
    previous = None
    zeros = b"\x02" + bytes(width)
    for row in rows:
        parts.append(z.compress(zeros if row == previous else b"\x00" + row))
        previous = row
    parts.append(z.flush())
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", ihdr) +
                png_chunk(b"IDAT", b"".join(parts)) + png_chunk(b"IEND", b""))


def image_rows(raster):
    w = raster.width
    for r in reversed(range(raster.height)):  # top image row = highest y
        yield bytes(raster.data[r * w:(r + 1) * w])


def preview_rows(raster, factor):
    """Rows of the map shrunk `factor` times: a pixel is occupied if any pixel it covers
    is, else free if any is free, else unknown (so 0.2 m walls stay visible)."""
    w = raster.width
    padded = -(-w // factor) * factor
    occ_table = bytes(1 if v == OCCUPIED else 0 for v in range(256))
    free_table = bytes(1 if v == FREE else 0 for v in range(256))
    out_table = bytes([UNKNOWN, FREE, OCCUPIED, OCCUPIED]) + bytes(252)
    rows = []
    for top in range(0, raster.height, factor):
        occ = free = 0
        for r in range(top, min(top + factor, raster.height)):
            line = bytes(raster.data[r * w:(r + 1) * w]) + bytes([UNKNOWN]) * (padded - w)
            occ |= int.from_bytes(line.translate(occ_table), "big")
            free |= int.from_bytes(line.translate(free_table), "big")
        occ_b, free_b = occ.to_bytes(padded, "big"), free.to_bytes(padded, "big")
        o = f = 0
        for k in range(factor):  # or over each group of `factor` columns
            o |= int.from_bytes(occ_b[k::factor], "big")
            f |= int.from_bytes(free_b[k::factor], "big")
        n = padded // factor
        rows.append(((o << 1) | f).to_bytes(n, "big").translate(out_table))
    return n, rows


def main():
    args = sys.argv[1:]
    describe = None
    if len(args) >= 2 and args[0] == "--describe":
        describe = tuple(int(v) for v in args[1].split(","))
        args = args[2:]
    out = args[0] if args else os.path.dirname(os.path.abspath(__file__))
    layout = Layout()
    raster = campus(layout)
    if describe is not None:
        for line in layout.notes.get(describe, []):
            print(line)
        return
    os.makedirs(out, exist_ok=True)
    write_png(os.path.join(out, "campus.png"), raster.width, raster.height, image_rows(raster))
    origin = -(FENCE + MARGIN) * RES
    with open(os.path.join(out, "campus.yaml"), "w") as f:
        f.write("image: campus.png\n")
        f.write("resolution: %.3f\n" % RES)
        f.write("origin: [%.3f, %.3f, 0.0]\n" % (origin, origin))
        f.write("negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    n, rows = preview_rows(raster, 10)
    write_png(os.path.join(out, "campus_preview.png"), n, len(rows), reversed(rows))


if __name__ == "__main__":
    main()
