#!/usr/bin/env python3
"""Writes the bad-input folder of codes.csv (grids/style_codes_csv.h) and its
MANIFEST.tsv: file, should-load | should-fail, the diagnostic code, its line
and byte column (1-based). Run from anywhere: python3 generate.py"""
import os

HERE = os.path.dirname(os.path.abspath(__file__))
H = "CODE,INPUT,NAME,DESCRIPTION,EXAMPLE"
GOOD = "A1x,A1,wedge head,a Liu variant,永:2"
rows = []


def case(name, expect, code, text, line, column, note):
    with open(os.path.join(HERE, name), "w", encoding="utf-8", newline="") as f:
        f.write(text)
    rows.append("\t".join([name, expect, code, str(line), str(column), note]))


def col(line, field):
    """1-based byte column of field `field` (0-based) of a simple CSV line."""
    parts = line.split(",")
    return len(",".join(parts[:field]).encode("utf-8")) + (1 if field == 0 else 2)


case("good.csv", "should-load", "", H + "\n" + GOOD + "\n", 0, 0, "a declared list")
case("unknown-column.csv", "should-fail", "codes.unknown-column", "CODE,INPUT,NAME,COLOUR\nA1x,A1,x,red\n", 1, 17, "COLOUR")
case("missing-name.csv", "should-fail", "codes.missing-column", "CODE,INPUT\nA1x,A1\n", 1, 1, "no NAME column")
case("duplicate-column.csv", "should-fail", "codes.duplicate-column", "CODE,INPUT,NAME,CODE\nA1x,A1,x,A1y\n", 1, 17, "CODE twice")
case("field-count.csv", "should-fail", "codes.field-count", H + "\nA1x,A1,x\n", 2, 1, "three fields of five")
r = "A1X,A1,capital variant,,"
case("bad-code.csv", "should-fail", "codes.bad-code", H + "\n" + r + "\n", 2, 1, "upper-case variant")
r = "A1,A1,no variant,,"
case("no-variant.csv", "should-fail", "codes.bad-code", H + "\n" + r + "\n", 2, 1, "a base code is not a style code")
r = "A1x,A9,bad input,,"
case("bad-input.csv", "should-fail", "codes.bad-input", H + "\n" + r + "\n", 2, col(r, 1), "A9 is no phase-1 code")
r = "B1x,A1,wrong family,,"
case("input-mismatch.csv", "should-fail", "codes.input-mismatch", H + "\n" + r + "\n", 2, 1, "B1x under INPUT A1")
r = "A1x,A1,,,"
case("empty-name.csv", "should-fail", "codes.empty-name", H + "\n" + r + "\n", 2, col(r, 2), "NAME empty")
r = "A1x,A1,x,,永2"
case("bad-example.csv", "should-fail", "codes.bad-example", H + "\n" + r + "\n", 2, col(r, 4), "no colon before the stroke")
r = "A1x,A1,again,,"
case("duplicate-code.csv", "should-fail", "codes.duplicate-code", H + "\n" + GOOD + "\n" + r + "\n", 3, 1, "A1x twice")
case("empty-list.csv", "should-fail", "codes.empty", H + "\n", 1, 1, "a header and no code")
case("empty-file.csv", "should-fail", "csv.empty", "", 1, 1, "nothing at all")
with open(os.path.join(HERE, "bad-utf8.csv"), "wb") as f:
    f.write((H + "\nA1x,A1,").encode() + b"\xff\n")
rows.append("\t".join(["bad-utf8.csv", "should-fail", "csv.bad-utf8", "2", "8", "a lone 0xFF byte"]))
r = "A1x,A1,\"quoted, with a comma\",,永:2.1"
case("quoted-name.csv", "should-load", "", H + "\n" + r + "\n", 0, 0, "quoting as in grid.csv; stroke.segment example")
r = "A1x,A1,x"
case("optional-columns.csv", "should-load", "", "CODE,INPUT,NAME\n" + r + "\n", 0, 0, "DESCRIPTION and EXAMPLE are optional")

with open(os.path.join(HERE, "MANIFEST.tsv"), "w", encoding="utf-8") as f:
    f.write("# file\texpect\tdiagnostic code\tline\tcolumn (bytes, 1-based)\tnote\n")
    f.write("\n".join(rows) + "\n")
