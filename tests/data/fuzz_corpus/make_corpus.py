#!/usr/bin/env python3
"""Regenerates the fuzz seed corpus (one folder per target of tests/fuzz) from the
bundled test files and a few hand-made inputs. Run from this folder."""
import gzip
import json
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.dirname(HERE)
REPO = os.path.dirname(os.path.dirname(DATA))
SPLIT = b"\n@@@@\n"


def read(path):
    with open(path, "rb") as f:
        return f.read()


def write(target, name, data):
    os.makedirs(os.path.join(HERE, target), exist_ok=True)
    with open(os.path.join(HERE, target, name), "wb") as f:
        f.write(data)


def npy(descr, shape, payload, version=1):
    shape_text = "(" + ", ".join(str(d) for d in shape) + ("," if len(shape) == 1 else "") + ")"
    d = "{'descr': '%s', 'fortran_order': False, 'shape': %s, }" % (descr, shape_text)
    prefix = 10 if version == 1 else 12
    pad = (64 - (prefix + len(d) + 1) % 64) % 64
    header = (d + " " * pad + "\n").encode()
    length = struct.pack("<H", len(header)) if version == 1 else struct.pack("<I", len(header))
    return b"\x93NUMPY" + bytes([version, 0]) + length + header + payload


def main():
    small_yaml = read(os.path.join(DATA, "maps/small.yaml")).replace(b"small.pgm", b"map.img")
    rgba_yaml = read(os.path.join(DATA, "maps/small_rgba.yaml")).replace(b"small_rgba.png", b"map.img")
    corridor_yaml = read(os.path.join(REPO, "maps/corridor.yaml")).replace(b"corridor.pgm", b"map.img")
    small_pgm = read(os.path.join(DATA, "maps/small.pgm"))
    rgba_png = read(os.path.join(DATA, "maps/small_rgba.png"))
    corridor_png = read(os.path.join(REPO, "maps/corridor.png"))
    ascii_pgm = b"P2\n# tiny\n3 2\n15\n0 15 7\n15 0 3\n"
    wide_pgm = b"P5\n2 2\n65535\n" + bytes([0, 0, 255, 255, 128, 0, 1, 2])

    write("map_yaml", "small", small_yaml + SPLIT + small_pgm)
    write("map_yaml", "rgba", rgba_yaml + SPLIT + rgba_png)
    write("map_yaml", "corridor_png", corridor_yaml + SPLIT + corridor_png)
    write("map_yaml", "raw_negate", small_yaml.replace(b"negate: 0", b"negate: true\nmode: raw") + SPLIT + ascii_pgm)

    write("image", "small.pgm", small_pgm)
    write("image", "ascii.pgm", ascii_pgm)
    write("image", "wide.pgm", wide_pgm)
    write("image", "rgba.png", rgba_png)
    write("image", "corridor.png", corridor_png)

    wean = read(os.path.join(DATA, "maps/wean_crop.dat"))
    write("wean_map", "wean_crop.dat", wean)
    write("wean_map", "wean_crop.dat.gz", gzip.compress(wean, mtime=0))

    intel = read(os.path.join(DATA, "logs/intel_excerpt.log"))
    wean_log = read(os.path.join(DATA, "logs/wean_excerpt.log"))
    sonar = (b"SONAR 0.2618 3 1.5 -1 2.25 0.25 0 0 0.2 0.1 0.26 0 0.25 -0.26 12.5 sim 12.5\n"
             b"ROBOTLASER1 0 -1.5708 3.14159 1.5708 8 0.01 0 3 1 2 nan 0 0 0 0 0 0 0 0 0 0 0.5 0.1 0.3 1.0 sim 1.0\n"
             b"TRUEPOS 1 2 0.5 0 0 0 3.0 sim 3.0\nPARAM robot_name sim\nSYNC 1 2\n")
    write("carmen_line", "intel", intel)
    write("carmen_line", "sonar_robotlaser", sonar)
    write("wean_line", "wean", wean_log)
    write("log_file", "intel.log", intel)
    write("log_file", "wean.log", wean_log)
    write("log_file", "sonar.log.gz", gzip.compress(sonar, mtime=0))

    write("npy", "f4_3d", npy("<f4", (2, 2, 3), struct.pack("<12f", *range(12))))
    write("npy", "u1_1d", npy("|u1", (5,), bytes(range(5))))
    write("npy", "u2_v2", npy("<u2", (2, 2), struct.pack("<4H", 1, 2, 3, 65535), version=2))
    write("npy", "scalar", npy("<f4", (), struct.pack("<f", 1.5)))

    sidecar = {"format": "amloc-belief", "version": 1, "array": "b.npy", "dtype": "float32",
               "shape": [2, 2, 3], "origin_x": 0.5, "origin_y": -1.0, "xy_res": 0.25,
               "nx": 3, "ny": 2, "ntheta": 2, "theta_res": 3.141592653589793,
               "map_to_world": {"x": 1.0, "y": 2.0, "yaw": 0.1}, "map_file": "m.yaml",
               "total_mass": 1.0, "extra": {"step": 3}}
    values = struct.pack("<12f", *([1.0 / 12] * 12))
    write("belief", "small", json.dumps(sidecar, indent=1).encode() + SPLIT + npy("<f4", (2, 2, 3), values))

    write("robot_command", "all", b"# a comment\nSONAR 3\nGOTO 1.0 0.5\nvel 0.2 0.1\nSTOP\nPING\n\n")
    write("robot_command", "bad", b"SONAR 99\nGOTO 1\nVEL x 2\nJUMP\n")


if __name__ == "__main__":
    main()
