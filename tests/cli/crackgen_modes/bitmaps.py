#!/usr/bin/env python3
"""Grey 8-bit PNGs for crackgen's cutout tests, written with zlib only:
bitmaps.py KIND FILE [W H]. Kinds: bricks (mortar lines 2 px wide, every
other row offset by half a brick), planks (staggered boards), blank (all
white), black (all black), open_line (a line that encloses nothing), dots
(dark dots on white: one light region)."""
import struct
import sys
import zlib

KINDS = {
    "bricks": lambda x, y: 0 if y % 16 < 2 or (x + (16 if (y // 16) % 2 else 0)) % 32 < 2 else 255,
    "planks": lambda x, y: 0 if y % 16 < 2 or (x + 37 * (y // 16)) % 48 < 2 else 255,
    "blank": lambda x, y: 255,
    "black": lambda x, y: 0,
    "open_line": lambda x, y: 0 if x == 10 and y < 20 else 255,
    "dots": lambda x, y: 0 if (x % 8 < 2 and y % 8 < 2) else 255,
}


def png(name, w, h, pixel):
    raw = b"".join(b"\0" + bytes(pixel(x, y) for x in range(w)) for y in range(h))

    def chunk(t, d):
        return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xFFFFFFFF)

    with open(name, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


kind, name = sys.argv[1], sys.argv[2]
w, h = (int(sys.argv[3]), int(sys.argv[4])) if len(sys.argv) > 4 else (32, 32)
png(name, w, h, KINDS[kind])
