#!/usr/bin/env python3
# Writes the tiny PNG and PGM seeds of image_fuzz into this folder (run by
# hand; the outputs are committed). The other seeds are copies of
# tests/data/brush/scans: bar*.jpg, bar.png, and from scans/bad bad-header.jpg,
# cmyk.jpg, truncated.jpg, text.png, huge-claim.{jpg,png,pgm} and empty.jpg
# (as "empty").
import os, struct, zlib

here = os.path.dirname(os.path.abspath(__file__))

def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff)

def png(name, w, h, depth, colour, rows, extra=b"", interlace=0):
    raw = b"".join(b"\x00" + r for r in rows)
    data = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, depth, colour, 0, 0, interlace))
    data += extra + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    open(os.path.join(here, name), "wb").write(data)

w, h = 6, 4
grey = [bytes((x * 40 + y * 10) % 256 for x in range(w)) for y in range(h)]
png("grey8.png", w, h, 8, 0, grey)
png("grey1.png", 8, 2, 1, 0, [b"\xa5", b"\x3c"])
png("grey16.png", 3, 2, 16, 0, [bytes([0, 0, 128, 0, 255, 255])] * 2)
png("rgb8.png", 3, 2, 8, 2, [bytes([255, 0, 0, 0, 255, 0, 0, 0, 255])] * 2)
png("rgba8.png", 2, 2, 8, 6, [bytes([0, 0, 0, 128, 255, 255, 255, 0])] * 2)
png("grey-alpha.png", 2, 2, 8, 4, [bytes([0, 255, 50, 10])] * 2)
png("palette.png", 4, 2, 2, 3, [b"\x1b", b"\xe4"],
    extra=chunk(b"PLTE", bytes([0, 0, 0, 255, 255, 255, 255, 0, 0, 0, 0, 255])) + chunk(b"tRNS", b"\xff\x80"))
png("gamma.png", 2, 1, 8, 0, [b"\x10\xf0"], extra=chunk(b"gAMA", struct.pack(">I", 45455)))
png("one-pixel.png", 1, 1, 8, 0, [b"\x00"])
png("bad-crc.png", 2, 1, 8, 0, [b"\x10\xf0"], extra=b"\x00\x00\x00\x01tEXtx\x00\x00\x00\x00")
png("wide-header.png", 65537, 1, 8, 0, [b"\x00" * 4])  # header too wide: refused

def pgm(name, header, pixels):
    open(os.path.join(here, name), "wb").write(header + pixels)

pgm("p5.pgm", b"P5\n6 4\n255\n", b"".join(grey))
pgm("p5-spaces.pgm", b"P5  2\t1 255 ", b"\x00\xff")
pgm("p5-truncated.pgm", b"P5\n4 4\n255\n", b"\x01\x02\x03")
pgm("p5-maxval.pgm", b"P5\n1 1\n65535\n", b"\x00\x01")
pgm("p5-comment.pgm", b"P5\n# made by hand\n1 1\n255\n", b"\x80")
