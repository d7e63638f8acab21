#!/usr/bin/env python3
"""Compares two PNG images (8-bit RGB or RGBA, not interlaced, as rsvg-convert and Chromium write
them) pixel by pixel, with the standard library only.

usage: png_compare.py GOT.png REFERENCE.png [MAX_DIFFERENT_FRACTION]
A pixel differs when a channel differs by more than 48 (anti-aliasing and font hinting move edges by
a little). Exit 0 when the sizes agree and at most MAX_DIFFERENT_FRACTION (default 0.01) of the
pixels differ; otherwise 1, saying how many."""
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG file")
    at, idat, header = 8, b"", None
    while at < len(data):
        (length,) = struct.unpack(">I", data[at:at + 4])
        kind, body = data[at + 4:at + 8], data[at + 8:at + 8 + length]
        at += 12 + length
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            break
    width, height, depth, color, _, _, interlace = header
    if depth != 8 or color not in (2, 6) or interlace:
        raise ValueError(f"{path}: only 8-bit RGB/RGBA non-interlaced PNG is read (depth {depth}, colour {color})")
    channels = 3 if color == 2 else 4
    raw, stride = zlib.decompress(idat), width * channels
    rows, previous, at = [], bytearray(stride), 0
    for _ in range(height):
        kind, line = raw[at], bytearray(raw[at + 1:at + 1 + stride])
        at += 1 + stride
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            corner = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        rows.append(line)
        previous = line
    # Over white, as the pictures are shown.
    pixels = []
    for line in rows:
        for x in range(width):
            px = line[x * channels:(x + 1) * channels]
            if channels == 4:
                a = px[3]
                px = [(c * a + 255 * (255 - a)) // 255 for c in px[:3]]
            pixels.append(tuple(px[:3]))
    return width, height, pixels


def main():
    got, want = read_png(sys.argv[1]), read_png(sys.argv[2])
    limit = float(sys.argv[3]) if len(sys.argv) > 3 else 0.01
    if got[:2] != want[:2]:
        print(f"size {got[0]}x{got[1]}, the reference is {want[0]}x{want[1]}")
        return 1
    different = sum(1 for a, b in zip(got[2], want[2]) if max(abs(x - y) for x, y in zip(a, b)) > 48)
    fraction = different / max(1, len(got[2]))
    print(f"{different} of {len(got[2])} pixels differ ({fraction:.4%}, at most {limit:.2%} allowed)")
    return 0 if fraction <= limit else 1


if __name__ == "__main__":
    sys.exit(main())
