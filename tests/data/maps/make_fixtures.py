#!/usr/bin/env python3
"""Regenerates the hand-made map fixtures of this folder (standard library only)."""
import struct
import zlib


def write_png(path, width, height, color_type, rows):
    """Writes an 8-bit PNG; `rows` are lists of samples, top row first."""
    def chunk(tag, data):
        body = tag + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))
    raw = b"".join(b"\x00" + bytes(row) for row in rows)
    ihdr = struct.pack(">IIBBBBB", width, height, 8, color_type, 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) +
                chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


# 4 x 3 binary PGM: 0 occupied, 254 free, 205 unknown (p = 0.19608 > free_thresh 0.196).
with open("small.pgm", "wb") as f:
    f.write(b"P5\n# hand-made amloc test map\n4 3\n255\n")
    f.write(bytes([0, 254, 254, 205,
                   254, 254, 254, 254,
                   254, 0, 205, 254]))

# 3 x 2 RGBA PNG. Top: white, black, transparent white. Bottom: magenta-ish
# (mean 169.3, p 0.336: unknown), pure red (mean 85, p 0.667: occupied), pale blue
# (mean 220, p 0.137: free).
write_png("small_rgba.png", 3, 2, 6, [
    [255, 255, 255, 255, 0, 0, 0, 255, 255, 255, 255, 0],
    [254, 0, 254, 255, 255, 0, 0, 255, 200, 220, 240, 255],
])
