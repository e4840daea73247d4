#!/usr/bin/env python3
"""crop_join.py - the same crop of several 8-bit RGB PNGs, side by side with a 4-pixel gap, as one PNG (docs/rings.md's pictures).

Usage: crop_join.py OUT.png X,Y,W,H IN.png...   (python3 standard library only)
"""
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        sys.exit("crop_join: %s: not a PNG" % path)
    pos, idat, width = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or colour != 2 or interlace:
                sys.exit("crop_join: %s: only 8-bit RGB, not interlaced" % path)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride = zlib.decompress(idat), width * 3
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - 3] if i >= 3 else 0
            b, c = prev[i], prev[i - 3] if i >= 3 else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return width, height, rows


def write_png(path, width, rows):
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    raw = b"".join(b"\x00" + bytes(r) for r in rows)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, len(rows), 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__.strip())
    x, y, w, h = (int(v) for v in sys.argv[2].split(","))
    gap = bytearray(b"\xff" * 12)
    out = [bytearray() for _ in range(h)]
    for k, path in enumerate(sys.argv[3:]):
        width, height, rows = read_png(path)
        if x + w > width or y + h > height:
            sys.exit("crop_join: %s: the crop leaves the %dx%d image" % (path, width, height))
        for j in range(h):
            out[j] += (gap if k else b"") + rows[y + j][3 * x:3 * (x + w)]
    write_png(sys.argv[1], len(out[0]) // 3, out)


if __name__ == "__main__":
    main()
