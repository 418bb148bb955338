#!/usr/bin/env python3
"""Draws chromaplan's application icon: the source of truth for assets/icons/*.png.

    python3 assets/icons/make_icon.py        # rewrites chromaplan-{16,32,48,64,128,256}.png

A dark rounded tile with a field-green band and three overlapping color discs (the
colors a robot learns: ball orange, goal yellow, beacon blue), drawn with 4x4
supersampling. Standard library only (zlib + struct), so it runs anywhere and gives the
same bytes every time. The GUI loads every size it finds (views/backend/glfw_context.cpp)
and the window manager picks one.
"""
import math
import os
import struct
import zlib

SIZES = (16, 32, 48, 64, 128, 256)
SS = 4  # supersamples per axis

BACKGROUND = (30, 34, 40)
FIELD = (46, 139, 60)
DISCS = (  # centre x, centre y, radius (fractions of the size), RGB, alpha
    (0.38, 0.40, 0.23, (255, 140, 20), 0.92),
    (0.62, 0.40, 0.23, (250, 215, 40), 0.80),
    (0.50, 0.60, 0.23, (60, 150, 255), 0.75),
)


def inside_rounded_square(x, y, radius):
    cx = min(max(x, radius), 1 - radius)
    cy = min(max(y, radius), 1 - radius)
    return (x - cx) ** 2 + (y - cy) ** 2 <= radius**2


def sample(x, y):
    """RGBA at (x, y) in [0, 1]^2, or None outside the tile."""
    if not inside_rounded_square(x, y, 0.18):
        return None
    c = FIELD if y > 0.72 else BACKGROUND
    if abs(y - 0.72) < 0.012:  # a white field line on the band's edge
        c = (235, 235, 235)
    for dx, dy, r, rgb, a in DISCS:
        if math.hypot(x - dx, y - dy) <= r:
            c = tuple(a * rgb[i] + (1 - a) * c[i] for i in range(3))
    return c


def render(n):
    rows = []
    for py in range(n):
        row = bytearray()
        for px in range(n):
            acc = [0.0, 0.0, 0.0]
            cover = 0
            for sy in range(SS):
                for sx in range(SS):
                    c = sample((px + (sx + 0.5) / SS) / n, (py + (sy + 0.5) / SS) / n)
                    if c is not None:
                        cover += 1
                        for i in range(3):
                            acc[i] += c[i]
            if cover == 0:
                row += bytes(4)
            else:
                row += bytes(round(acc[i] / cover) for i in range(3)) + bytes([round(255 * cover / SS**2)])
        rows.append(bytes(row))
    return rows


def write_png(path, n, rows):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    raw = b"".join(b"\x00" + r for r in rows)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", n, n, 8, 6, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    tmp = path + ".tmp"
    with open(tmp, "wb") as f:
        f.write(png)
    os.replace(tmp, path)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    for n in SIZES:
        write_png(os.path.join(here, f"chromaplan-{n}.png"), n, render(n))


if __name__ == "__main__":
    main()
