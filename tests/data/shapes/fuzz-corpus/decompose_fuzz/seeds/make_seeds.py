# Writes decompose_fuzz's seeds (decompose_fuzz_entry.h gives the format):
# grids of 4 px cells for the tracer (byte 0 even) and polygons for
# decompose (byte 0 odd). Run from this folder: python3 make_seeds.py
import struct

def grid(name, rows):
    h, w = len(rows), len(rows[0])
    bits = [c == '#' for r in rows for c in r]
    out = bytearray([0, w - 1, h - 1])
    for i in range(0, len(bits), 8):
        out.append(sum(1 << k for k, b in enumerate(bits[i:i + 8]) if b))
    open(name, 'wb').write(bytes(out))

def polygon(name, contours):
    out = bytearray([1])
    for k, c in enumerate(contours):
        if k:
            out += struct.pack('<hh', -32768, -32768)
        for x, y in c:
            out += struct.pack('<hh', int(x * 16), int(y * 16))
    open(name, 'wb').write(bytes(out))

grid('plus.bin', ['.....#.....', '.....#.....', '.....#.....', '###########', '.....#.....', '.....#.....', '.....#.....'])
grid('ring.bin', ['#######', '#.....#', '#.....#', '#.....#', '#######'])
grid('kou.bin', ['##########', '##......##', '##......##', '##......##', '##########'])
grid('ren.bin', ['....##....', '...####...', '..##..##..', '.##....##.', '##......##'])
grid('spiral.bin', ['#########', '........#', '#######.#', '#.....#.#', '#.###.#.#', '#.#...#.#', '#.#####.#', '#.......#', '#########'])
grid('empty.bin', ['.'])
grid('full.bin', ['####', '####', '####'])
polygon('bar.bin', [[(0, 0), (100, 0), (100, 10), (0, 10)]])
polygon('cross.bin', [[(45, 0), (55, 0), (55, 45), (100, 45), (100, 55), (55, 55), (55, 100), (45, 100), (45, 55), (0, 55), (0, 45), (45, 45)]])
polygon('bow-tie.bin', [[(0, 0), (100, 100), (100, 0), (0, 100)]])
polygon('ring-with-hole.bin', [[(0, 0), (100, 0), (100, 100), (0, 100)], [(20, 20), (20, 80), (80, 80), (80, 20)]])
polygon('repeated-points.bin', [[(0, 0), (0, 0), (50, 0), (50, 0), (50, 10), (0, 10), (0, 10)]])
