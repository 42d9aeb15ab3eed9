#!/usr/bin/env python3
"""check_png.py FILE...: each FILE is a PNG of at least 320x240 that is not one flat colour
(a window that drew nothing). Prints the size; exit 1 naming the first bad file. Standard
library only: 8-bit RGB/RGBA PNGs, as Qt writes them."""
import struct
import sys
import zlib


def rows(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour = header[:4]
    if depth != 8 or colour not in (2, 6):
        raise ValueError(f"not 8-bit RGB(A) (depth {depth}, colour type {colour})")
    bpp = 3 if colour == 2 else 4
    raw, stride, prev, out = zlib.decompress(idat), width * bpp, bytearray(width * bpp), []
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        out.append(bytes(line))
        prev = line
    return width, height, bpp, out


def main():
    for path in sys.argv[1:]:
        try:
            width, height, bpp, lines = rows(path)
        except (OSError, ValueError, zlib.error, TypeError, struct.error) as e:
            sys.exit(f"{path}: {e}")
        colours = {line[i:i + 3] for line in lines[::8] for i in range(0, len(line), bpp * 8)}
        if width < 320 or height < 240 or len(colours) < 16:
            sys.exit(f"{path}: {width}x{height} with {len(colours)} colours: nothing drawn")
        print(f"{path}: {width}x{height} PNG, {len(colours)} colours in a sample")


if __name__ == "__main__":  # rows() is also used by docs/make-control-room-screenshots.py
    main()
