#!/usr/bin/env python3
"""Writes the Liu-like test pack liu-x (issue 19): a pack that declares its
own style codes. It is Yan's pack with one variant Yan lacks, A1x ("wedge
head"): codes.csv is styles/yan/codes.csv plus A1x after A1k; grid.csv is
styles/yan/grid.csv with the first row concluding A1a concluding A1x
instead; profiles.json is Yan's plus A1x, a copy of A1a 20% thinner.
Run from anywhere: python3 generate.py"""
import json
import os

HERE = os.path.dirname(os.path.abspath(__file__))
YAN = os.path.join(HERE, "..", "..", "..", "..", "styles", "yan")

with open(os.path.join(YAN, "codes.csv"), encoding="utf-8") as f:
    lines = f.read().splitlines()
at = max(i for i, l in enumerate(lines) if l.startswith("A1"))
lines.insert(at + 1, "A1x,A1,wedge head,\"a Liu variant Yan lacks: a wedge-shaped head, slim body (test pack)\",永:1")
with open(os.path.join(HERE, "codes.csv"), "w", encoding="utf-8", newline="") as f:
    f.write("\n".join(lines) + "\n")

with open(os.path.join(YAN, "grid.csv"), encoding="utf-8") as f:
    grid = f.read().splitlines()
for i, l in enumerate(grid):
    if l.endswith(",A1a"):
        grid[i] = l[:-3] + "A1x"
        break
with open(os.path.join(HERE, "grid.csv"), "w", encoding="utf-8", newline="") as f:
    f.write("\n".join(grid) + "\n")

with open(os.path.join(YAN, "profiles.json"), encoding="utf-8") as f:
    profiles = json.load(f)
profiles["pack"] = "liu-x"
profiles["description"] = "Yan's profiles plus A1x (tests/data/inference/liu-x/generate.py)"
a1x = json.loads(json.dumps(profiles["profiles"]["A1a"]))
a1x["description"] = "wedge head: A1a 20% thinner"
for r in a1x["ranges"]:
    for k in ("major", "minor"):
        if k in r:
            r[k] = round(r[k] * 0.8, 3)
profiles["profiles"]["A1x"] = a1x
with open(os.path.join(HERE, "profiles.json"), "w", encoding="utf-8") as f:
    json.dump(profiles, f, ensure_ascii=False, indent=1, sort_keys=True)
    f.write("\n")

with open(os.path.join(HERE, "pack.json"), "w", encoding="utf-8") as f:
    f.write(json.dumps({"format": "bifa-style-pack/1", "name": "liu-x",
                        "description": "a Liu-like test pack that declares A1x, a code Yan lacks (issue 19)",
                        "version": "0.1.0", "master": "test", "grid": "grid.csv", "profiles": "profiles.json",
                        "codes": "codes.csv"}, ensure_ascii=False, indent=1) + "\n")
