#!/usr/bin/env python3
"""Regenerates the grayscale heightmaps in this folder (pure Python, no deps).

rolling_hills.png: 64 x 64, 8-bit; a smooth sum of three sinusoid pairs
normalized to 0..255 (black = 0 m, white = the world's height_scale_m).
Image top is north, left is west (sim/heightfield.cc).
"""
import math
import os
import struct
import zlib


def write_gray_png(path, width, height, rows):
    raw = b"".join(b"\x00" + bytes(r) for r in rows)
    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0))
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


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    write_gray_png(os.path.join(here, "rolling_hills.png"), 64, 64, rolling_hills())
