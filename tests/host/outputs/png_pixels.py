#!/usr/bin/env python3
"""Counts a PNG's pixels of given colours and where they lie, for the plan.html
browser test: standard library only (zlib), 8-bit RGB or RGBA, not interlaced.

usage: png_pixels.py FILE [RRGGBB ...]
prints "distinct N" (distinct colours), then per colour
"RRGGBB count N centroid X Y" (within 6 of each channel; centroid -1 -1 if none).
"""
import struct
import sys
import zlib


def read_png(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise SystemExit(f"{path}: not a PNG")
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or colour not in (2, 6) or interlace:
                raise SystemExit(f"{path}: only 8-bit RGB/RGBA, not interlaced (depth {depth}, colour type {colour})")
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        filt, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if filt == 1:
                line[i] = (line[i] + a) & 255
            elif filt == 2:
                line[i] = (line[i] + b) & 255
            elif filt == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif filt == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        previous = line
    return width, height, channels, rows


def main():
    width, height, channels, rows = read_png(sys.argv[1])
    wanted = [(h, tuple(int(h[i:i + 2], 16) for i in (0, 2, 4))) for h in sys.argv[2:]]
    found = {h: [0, 0, 0] for h, _ in wanted}
    distinct = set()
    for y, row in enumerate(rows):
        for x in range(width):
            r, g, b = row[x * channels:x * channels + 3]
            if len(distinct) < 100000:
                distinct.add((r, g, b))
            for h, (wr, wg, wb) in wanted:
                if abs(r - wr) <= 6 and abs(g - wg) <= 6 and abs(b - wb) <= 6:
                    found[h][0] += 1
                    found[h][1] += x
                    found[h][2] += y
    print(f"distinct {len(distinct)}")
    for h, _ in wanted:
        n, sx, sy = found[h]
        print(f"{h} count {n} centroid {sx / n if n else -1:.1f} {sy / n if n else -1:.1f}")


if __name__ == "__main__":
    main()
