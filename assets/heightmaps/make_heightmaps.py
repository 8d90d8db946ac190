#!/usr/bin/env python3
"""Regenerates the grayscale heightmaps in this folder (pure Python, no deps).

rolling_hills.png: 64 x 64, 8-bit; a smooth sum of three sinusoid pairs
normalized to 0..255 (black = 0 m, white = the world's height_scale_m).

hills.png: 231 x 151, 16-bit, one pixel per vertex of worlds/hills.yaml's
grid (46 m x 30 m at 0.2 m); four cos^2 hills and a gentle swell, white
HILLS_SCALE_M (the world's height_scale_m) above black, black HILLS_LO_M
below the swell's mean (so the world's heights are hills_height_m + 0.25 m). The steepest grade between neighbouring
vertices is about 21 deg (the hill on the straight line: 1.8 m high, 9 m in
radius), below the true map's 25 deg: nothing is lethal.

Image top is north, left is west (sim/heightfield.cc).
"""
import math
import os
import struct
import zlib


def write_gray_png(path, width, height, rows, bit_depth=8):
    if bit_depth == 16:
        raw = b"".join(b"\x00" + b"".join(struct.pack(">H", v) for v in r) for r in rows)
    else:
        raw = b"".join(b"\x00" + bytes(r) for r in rows)
    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bit_depth, 0, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def rolling_hills(n=64):
    vals = []
    for r in range(n):
        for c in range(n):
            u, v = c / (n - 1), r / (n - 1)
            h = (math.sin(2 * math.pi * (1.0 * u + 0.3)) * math.cos(2 * math.pi * (0.8 * v))
                 + 0.5 * math.sin(2 * math.pi * (2.1 * u + 1.3 * v))
                 + 0.25 * math.cos(2 * math.pi * (3.7 * v - 2.9 * u + 0.2)))
            vals.append(h)
    lo, hi = min(vals), max(vals)
    rows = [[round(255 * (vals[r * n + c] - lo) / (hi - lo)) for c in range(n)] for r in range(n)]
    return rows


HILLS_MIN_M = (-23.0, -15.0)  # worlds/hills.yaml terrain.min
HILLS_SIZE = (231, 151)       # vertices at 0.2 m
HILLS_LO_M = -0.25            # height at black
HILLS_SCALE_M = 2.5           # height of white above black


def _bump(x, y, cx, cy, h, r):
    d = math.hypot(x - cx, y - cy)
    return h * math.cos(math.pi * d / (2 * r)) ** 2 if d < r else 0.0


def hills_height_m(x, y):
    z = _bump(x, y, 0.0, 1.5, 1.8, 9.0)      # on the straight line
    z += _bump(x, y, -6.0, 12.0, 1.4, 7.0)   # north-west
    z += _bump(x, y, 9.0, -11.0, 1.2, 7.0)   # south-east
    z += _bump(x, y, -11.0, -9.0, 0.8, 6.0)  # south-west knoll
    z += 0.2 * math.sin(2 * math.pi * (x / 17.0 + 0.2)) * math.cos(2 * math.pi * y / 21.0)
    return z


def hills():
    w, h = HILLS_SIZE
    rows = []
    for r in range(h):
        y = HILLS_MIN_M[1] + 0.2 * (h - 1 - r)  # row 0 = north
        row = []
        for c in range(w):
            z = hills_height_m(HILLS_MIN_M[0] + 0.2 * c, y)
            row.append(max(0, min(65535, round(65535 * (z - HILLS_LO_M) / HILLS_SCALE_M))))
        rows.append(row)
    return rows


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    write_gray_png(os.path.join(here, "rolling_hills.png"), 64, 64, rolling_hills())
    write_gray_png(os.path.join(here, "hills.png"), HILLS_SIZE[0], HILLS_SIZE[1], hills(), bit_depth=16)
