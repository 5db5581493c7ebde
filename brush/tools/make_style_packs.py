#!/usr/bin/env python3
"""Generates styles/yan/profiles.json and styles/liu/profiles.json.

One source of truth for the two hand-designed packs (HOUSE_STYLE "One source
of truth for tables"): each style code of seed 000 Figure 4.5 is described
here by knots along the stroke, (percent, half-thickness, angle, aspect,
deviation), and written out as stroke-profile ranges (docs/stroke-profile.md).

  half-thickness  px (400 frame), the footprint's half-width across travel
  angle           degrees, major axis relative to the travel direction
  aspect          minor / major of the contact ellipse
  deviation       px, brush centre offset to the writer's right of travel

Given the half-thickness t across travel, the semi-axes follow from
  t^2 = A^2 sin^2(angle) + B^2 cos^2(angle),  B = aspect * A.

Usage: python3 brush/tools/make_style_packs.py [repo-root]
The output is deterministic (sorted keys, fixed rounding).
"""
import json
import math
import os
import re
import sys

# Figure 4.5, in order, plus the base codes (defaults for unstyled segments),
# read from the one table: geometry/include/bifa/codes/style_codes.h.
def _read_code_table(name):
    header = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "geometry", "include", "bifa",
                          "codes", "style_codes.h")
    with open(header, encoding="utf-8") as f:
        text = f.read()
    body = re.search(name + r"\s*=\s*\{(.*?)\};", text, re.S)
    if not body:
        sys.exit("make_style_packs.py: no " + name + " in " + header)
    return re.findall(r'"([A-H][1-5][a-k]?)"', body.group(1))


STYLE_CODES = _read_code_table("kStyleCodes")
BASE_CODES = _read_code_table("kBaseCodes")


def k(p, t, angle=45.0, aspect=0.6, dev=0.0):
    return (p, t, angle, aspect, dev)


# Yan Zhen-Qing: handsome and dignified, wide strokes; round, pressed heads
# ("cang feng"), thick verticals, broad right-falling strokes (seed 000 §4.2).
# Each entry: description, knots. Thickness values are for Yan; the Liu pack
# derives from them below.
def yan_specs():
    s = {}
    # A1 horizontal: pressed head at 45 degrees, thinner body, pressed end.
    def horiz(head, body, tail, tail_end=7.0, start=None, dev_mid=0.0):
        ks = []
        ks.append(k(1, start if start is not None else head * 0.85, 50, 0.55, 1.5))
        ks.append(k(7, head, 45, 0.6, 1.0))
        ks.append(k(18, body * 1.05, 30, 0.7, 0.3))
        ks.append(k(50, body, 20, 0.75, dev_mid))
        ks.append(k(82, body * 1.05, 30, 0.7, 0.3))
        ks.append(k(92, tail, 45, 0.6, 1.2))
        ks.append(k(99, tail_end, 60, 0.55, 2.0))
        return ks
    s["A1a"] = ("standard horizontal: pressed head, even body, pressed end", horiz(11, 7.5, 9.5))
    s["A1b"] = ("long horizontal, the main stroke: slim body, strong head and end (Figure 4.7a)", horiz(12, 6.2, 11, 8))
    s["A1c"] = ("rising horizontal: pressed head, thinning towards the end", horiz(11, 7, 6.5, 4.5))
    s["A1d"] = ("left side free, right overlapped: pronounced head, plain end (Figure 4.7d)", horiz(12.5, 7.5, 8, 6))
    s["A1e"] = ("left side overlapped, right free: plain head, pronounced end (Figure 4.7d)", horiz(8.5, 7.5, 12, 9))
    s["A1f"] = ("short thick horizontal", horiz(10.5, 9, 10.5, 8))
    s["A1g"] = ("short horizontal, a supporting role: even, soft ends (Figure 4.7a)", horiz(9.5, 8, 9, 7))
    s["A1h"] = ("horizontal with a pointed entry", horiz(9, 7.5, 9.5, 7, start=3.5))
    s["A1i"] = ("horizontal tapering out at the end", horiz(11, 7.5, 6, 3))
    s["A1j"] = ("thin horizontal", horiz(9, 6, 8, 6))
    s["A1k"] = ("bowed horizontal (body shifted up)", horiz(11, 7.5, 9.5, dev_mid=-2.5))

    def vert(head, body, tail, tail_end, dev_mid=0.0, start=None, waist=None):
        return [k(1, start if start is not None else head * 0.85, -50, 0.55, -1.0),
                k(6, head, -45, 0.6, -1.0),
                k(16, body * 1.03, -25, 0.75, -0.3),
                k(50, waist if waist is not None else body, -15, 0.8, dev_mid),
                k(84, body, -20, 0.8, 0.0),
                k(93, tail, -30, 0.7, 0.5),
                k(99, tail_end, -40, 0.6, 0.5)]
    s["B1a"] = ("vertical with dew-drop end (chui lu): round bulb", vert(12.5, 10.5, 11.5, 9))
    s["B1b"] = ("vertical with hanging-needle end (xuan zhen): tapers to a point", vert(12.5, 10.5, 6, 1.5))
    s["B1c"] = ("thick vertical", vert(13.5, 12, 12, 10))
    s["B1d"] = ("slim vertical", vert(11, 8.5, 9, 7))
    s["B1e"] = ("vertical with a waist: thick ends, slim middle", vert(13, 10.5, 12, 9.5, waist=8.5))
    s["B1f"] = ("vertical bowed to the writer's right", vert(12.5, 10, 11, 8.5, dev_mid=3))
    s["B1g"] = ("vertical bowed to the writer's left", vert(12.5, 10, 11, 8.5, dev_mid=-3))
    s["B1h"] = ("short thick vertical", vert(12.5, 11.5, 12, 10))
    s["B1i"] = ("vertical with a short kick at the end", vert(12.5, 10.5, 12.5, 5))
    s["B1j"] = ("vertical with a pointed entry", vert(10, 10.5, 11, 8.5, start=4))
    s["B2a"] = ("vertical bending into a right angle: even, pressed corner and end", vert(12, 10, 11, 9))

    def fall(head, body, end, dev=0.0, hold=40):
        return [k(1, head * 0.85, -45, 0.55, -1.0), k(7, head, -40, 0.6, -0.5),
                k(hold, body, -15, 0.75, dev), k(80, (body + end) * 0.55, -10, 0.8, dev * 0.5),
                k(99, end, 0, 0.9, 0.0)]
    s["C1a"] = ("standard left-falling: pressed head, tapering out", fall(11, 9, 2))
    s["C1b"] = ("long left-falling, slim taper", fall(10.5, 8, 1.5, hold=30))
    s["C1c"] = ("thick left-falling", fall(12, 10.5, 2.5))
    s["C1d"] = ("short steep left-falling", fall(11, 10, 4, hold=50))
    s["C1e"] = ("vertical left-falling: holds its width before the sweep", fall(11.5, 10, 2, hold=60))
    s["C1f"] = ("flat left-falling", fall(10, 9, 3))
    s["C1g"] = ("thin left-falling", fall(9, 7, 1.5))
    s["C2a"] = ("left-falling with medium deviation", fall(11, 9.5, 2.5, dev=2))
    s["C2b"] = ("left-falling with medium deviation, slimmer", fall(10, 8.5, 3, dev=2))
    s["C3a"] = ("strongly curved left-falling", fall(11.5, 10, 2, dev=3.5))
    s["C3b"] = ("strongly curved left-falling, slimmer", fall(10, 8.5, 2.5, dev=3.5))

    def right(start, peak, peak_at=78, end=3.0, head=None, dev_mid=0.0):
        ks = [k(1, start, 30, 0.6, 0.0)]
        if head:
            ks.append(k(6, head, 40, 0.6, -0.5))
        ks += [k(40, (start + peak) * 0.5, 20, 0.7, dev_mid),
               k(peak_at, peak, 15, 0.7, 1.5),
               k(min(peak_at + 10, 95), peak * 0.8, 10, 0.6, 2.5),
               k(99, end, 0, 0.5, 3.0)]
        return ks
    s["D1a"] = ("standard right-falling: thin start, broad knife-like foot", right(4.5, 15))
    s["D1b"] = ("flatter right-falling", right(4.5, 13))
    s["D1c"] = ("wide right-falling (Figure 4.8)", right(5, 17.5))
    s["D1d"] = ("narrow right-falling (Figure 4.8)", right(4, 11))
    s["D1e"] = ("long right-falling, late foot", right(3.5, 15, peak_at=84))
    s["D1f"] = ("short right-falling", right(5, 12.5, peak_at=72))
    s["D1g"] = ("flat right-falling (ping na): thick from the start", right(7, 14))
    s["D1h"] = ("right-falling with a pressed head", right(5, 15, head=9))
    s["D1i"] = ("curved right-falling", right(4.5, 15, dev_mid=-2.5))
    s["D1j"] = ("reverse right-falling (long dot): rounded, no knife foot", right(5, 12, peak_at=70, end=8))

    def dot(start, peak, end, peak_at=60, dev=1.5):
        return [k(2, start, 40, 0.6, 0.0), k(peak_at, peak, 35, 0.65, dev), k(98, end, 30, 0.7, dev * 1.3)]
    s["E1a"] = ("imposing first dot (Figure 4.7b)", dot(5.5, 14, 11))
    s["E1b"] = ("modest later dot (Figure 4.7b)", dot(4.5, 11, 8.5))
    s["E1c"] = ("pointed dot", dot(5, 11.5, 5.5))
    s["E2a"] = ("left-facing dot", dot(5, 11.5, 7.5, dev=-1.5))
    s["E3a"] = ("long dot", dot(5.5, 12.5, 9, peak_at=70))
    s["E4a"] = ("small dot", dot(4, 9, 5.5))

    def rise(head, end, hold=15):
        return [k(2, head * 0.9, 45, 0.6, 0.5), k(hold, head, 40, 0.65, 0.5), k(99, end, 0, 0.9, 0.0)]
    s["F1a"] = ("rise: pressed head, sharp tip", rise(11.5, 1.5))
    s["F2a"] = ("short rise", rise(10.5, 2))
    s["F3a"] = ("slim rise", rise(9.5, 1.5))
    s["F4a"] = ("rising hook", rise(9, 2, hold=30))
    s["F5a"] = ("heavy rise", rise(12.5, 2))
    s["F5b"] = ("heavy rise, quick taper", rise(11.5, 1.5, hold=8))

    s["G1a"] = ("vertical arc with hook: even body, hook tapers out",
                [k(2, 11, -45, 0.6, -1.0), k(10, 11.5, -40, 0.6, -0.5), k(50, 10, -15, 0.8, 0.0),
                 k(86, 10.5, -20, 0.75, 0.0), k(99, 2.5, 0, 0.9, 0.0)])
    s["H1a"] = ("long arc with hook: swelling body, hook tapers out",
                [k(2, 9, -40, 0.6, -0.5), k(30, 9.5, -15, 0.8, 0.0), k(75, 11.5, -20, 0.75, 1.0),
                 k(90, 9.5, -20, 0.7, 0.5), k(99, 2, 0, 0.9, 0.0)])
    s["H1b"] = ("long arc with hook, slimmer",
                [k(2, 8, -40, 0.6, -0.5), k(30, 8.5, -15, 0.8, 0.0), k(75, 10, -20, 0.75, 1.0),
                 k(90, 8.5, -20, 0.7, 0.5), k(99, 2, 0, 0.9, 0.0)])
    for b in BASE_CODES:
        first = next(c for c in STYLE_CODES if c.startswith(b))
        desc, knots = s[first]
        s[b] = ("default for unstyled " + b + " segments (as " + first + ")", knots)
    return s


# Liu Gong-Quan: thin and tall, implying strength ("Yan's flesh, Liu's
# bones"): much thinner horizontals, firm verticals, crisp angular heads
# (narrower ellipse, steeper angle), slimmer right-falling feet.
def liu_from_yan(code, knots):
    family = code[0]
    scale = {"A": 0.55, "B": 0.72, "C": 0.62, "D": 0.62, "E": 0.68, "F": 0.62, "G": 0.68, "H": 0.65}[family]
    out = []
    for (p, t, angle, aspect, dev) in knots:
        sharp = p < 10 or p > 88
        out.append((p, max(1.2, t * scale * (1.1 if sharp and family in "AB" else 1.0)),
                    angle * 1.15 if abs(angle) > 25 else angle,
                    aspect * (0.75 if sharp else 0.9), dev * 0.7))
    return out


def axes(t, angle, aspect):
    a = math.radians(angle)
    major = t / math.sqrt(math.sin(a) ** 2 + (aspect * math.cos(a)) ** 2)
    return major, major * aspect


def ranges_from_knots(knots):
    ps = [kn[0] for kn in knots]
    bounds = [0.0] + [round((ps[i] + ps[i + 1]) / 2.0, 2) for i in range(len(ps) - 1)] + [100.0]
    out = []
    for i, (p, t, angle, aspect, dev) in enumerate(knots):
        major, minor = axes(t, angle, aspect)
        out.append({"from": bounds[i], "to": bounds[i + 1], "deviation": round(dev, 2),
                    "major": round(major, 2), "minor": round(minor, 2), "angle": round(angle, 1)})
    return out


def pack(name, description, brush, specs, transform=None):
    profiles = {}
    for code in sorted(specs):
        desc, knots = specs[code]
        if transform:
            knots = transform(code, knots)
        profiles[code] = {"description": desc, "orientation": "relative", "interpolation": "linear",
                          "ranges": ranges_from_knots(knots)}
    return {"$schema": "../../docs/stroke-profile.schema.json", "version": 1, "pack": name,
            "description": description, "brush": brush, "profiles": profiles}


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..")
    yan = yan_specs()
    missing = [c for c in STYLE_CODES + BASE_CODES if c not in yan]
    assert not missing, missing
    packs = {
        "yan": pack("yan", "Yan Zhen-Qing (seed 000 §4.2): handsome and dignified, wide strokes. "
                    "Generated by brush/tools/make_style_packs.py.",
                    {"stemRadius": 18, "bundleLength": 54, "minRadius": 0.35}, yan),
        "liu": pack("liu", "Liu Gong-Quan (seed 000 §6): thin and tall, implying strength. "
                    "Generated by brush/tools/make_style_packs.py.",
                    {"stemRadius": 12, "bundleLength": 48, "minRadius": 0.35}, yan, liu_from_yan),
    }
    for name, data in packs.items():
        path = os.path.join(root, "styles", name, "profiles.json")
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w", encoding="utf-8") as f:
            json.dump(data, f, indent=1, ensure_ascii=False, sort_keys=False)
            f.write("\n")


if __name__ == "__main__":
    main()
